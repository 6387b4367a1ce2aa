//! `shade_point` against the `f64` reference over the whole valid domain.

mod common;

use common::{U, excess, reference};
use phong::strategies::{scene, scene_with, signed_color, surface_point};
use proptest::prelude::*;

/// Slack on the cosines, in units of `U` (times the lengths involved): what an `f32`
/// evaluation of `N·L`, `N·H`, `R·V`, `-L·S` and `N·V` may be off by.
const SLACK: f64 = 8.0;
/// Then the result may be off by this many `U` of the magnitude.
const ULPS: f64 = 16.0;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200000))]
    #[test]
    fn measure(s in scene(1..=8), (p, n, albedo) in surface_point()) {
        let scene = s.scene();
        let (prim, sec) = phong::shade_point_split(&scene, &s.material, p, n, albedo);
        let r = reference(&scene, &s.material, p, n, albedo, None, SLACK);
        let mut worst: f64 = 0.0;
        for c in 0..3 {
            worst = worst.max(excess(prim[c], r.primary[c], r.magnitude[c]));
            worst = worst.max(excess(sec[c], r.secondary[c], r.magnitude[c]));
        }
        let m = f64::from_bits(MAX.load(std::sync::atomic::Ordering::Relaxed));
        if worst > m { MAX.store(worst.to_bits(), std::sync::atomic::Ordering::Relaxed); eprintln!("excess {worst:.3}: {prim:?} {sec:?} {:?} {:?} {:?} n={}", r.primary, r.secondary, r.magnitude, s.material.shininess); }
    }
}
static MAX: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
#[test]
fn zz_report() {
    std::thread::sleep(std::time::Duration::from_secs(0));
}

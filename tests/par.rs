//! `batch::par_shade` (feature `rayon`) is `batch::shade`, bit for bit, with the same errors.
#![cfg(feature = "rayon")]

use phong::batch;
use phong::strategies::{scene, surfaces};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn par_shade_is_shade((s, b) in scene(0..=8).prop_flat_map(|s| {
        let k = s.lights.len();
        (Just(s), surfaces(0..=20_000, k))
    })) {
        let n = b.len();
        let vis = b.visibility_slices();
        let surf = b.surfaces(vis.as_deref());
        let scene = s.scene();
        let mut a = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        let mut p = a.clone();
        let [a0, a1, a2] = &mut a;
        batch::shade(&scene, &s.material, &surf, [a0, a1, a2]).unwrap();
        let [p0, p1, p2] = &mut p;
        batch::par_shade(&scene, &s.material, &surf, [p0, p1, p2]).unwrap();
        for c in 0..3 {
            prop_assert!(a[c].iter().zip(&p[c]).all(|(x, y)| x.to_bits() == y.to_bits()));
        }
        // Errors before any thread starts, nothing written.
        let mut short = [vec![7.0; n + 1], vec![7.0; n + 1], vec![7.0; n + 1]];
        let [s0, s1, s2] = &mut short;
        prop_assert!(batch::par_shade(&scene, &s.material, &surf, [s0, s1, s2]).is_err());
        prop_assert!(short.iter().flatten().all(|&x| x == 7.0));
    }
}

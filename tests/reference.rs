//! `shade_point` against the `f64` reference over the whole valid domain: scenes of 1-8 lights of
//! every kind, shininess 0-128, both viewers, every specular model, one- and two-sided, with
//! non-negative colors and with OpenGL's signed ones.
//!
//! The documented bound (see `shade_point`): each channel lies within `2⁻¹⁹ · S` of the model
//! evaluated exactly with every cosine moved by at most `2⁻¹⁹` (scaled by the lengths involved),
//! `S` the sum of the magnitudes of the terms.

#![allow(clippy::needless_range_loop)]

mod common;

use common::{excess, reference, tolerance};
use phong::strategies::{scene, scene_with, signed_color, surface_point};
use proptest::prelude::*;

/// Slack on the cosines, in units of `2⁻²⁴`: `2⁻¹⁹`.
const SLACK: f64 = tolerance::SCALAR;
/// Then the result may be off by this many `2⁻²⁴` of the magnitude: `2⁻¹⁹ S`.
const ULPS: f64 = tolerance::SCALAR;

fn check(
    s: &phong::strategies::SceneSpec,
    p: glam::Vec3,
    n: glam::Vec3,
    albedo: glam::Vec3,
) -> Result<(), TestCaseError> {
    let scene = s.scene();
    let (prim, sec) = phong::shade_point_split(&scene, &s.material, p, n, albedo);
    let total = phong::shade_point(&scene, &s.material, p, n, albedo);
    prop_assert_eq!(total, prim + sec);
    let r = reference(&scene, &s.material, p, n, albedo, None, SLACK);
    for c in 0..3 {
        for (name, got, want) in [
            ("primary", prim[c], r.primary[c]),
            ("secondary", sec[c], r.secondary[c]),
            ("total", total[c], r.total()[c]),
        ] {
            let e = excess(got, want, r.magnitude[c]);
            prop_assert!(
                e <= ULPS,
                "{name}[{c}] = {got} outside {want:?} by {e:.1} ulps of S = {}",
                r.magnitude[c]
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    #[test]
    fn shade_point_is_within_the_bound(s in scene(1..=8), (p, n, albedo) in surface_point()) {
        check(&s, p, n, albedo)?;
    }

    /// OpenGL allows any finite color, negative included.
    #[test]
    fn shade_point_is_within_the_bound_for_signed_colors(s in scene_with(1..=8, signed_color()), (p, n, albedo) in surface_point()) {
        check(&s, p, n, albedo)?;
    }

    /// Points near the lights and lights near the surface: the hard part of the geometry.
    #[test]
    fn shade_point_is_within_the_bound_close_up(s in scene(1..=3), (p, n, albedo) in surface_point(), t in 0.0f32..1.0) {
        let mut s = s;
        for l in &mut s.lights {
            if let phong::Source::Point(q) = &mut l.source {
                *q = p + (*q - p) * t * t * 0.01;
            }
        }
        check(&s, p, n, albedo)?;
    }
}

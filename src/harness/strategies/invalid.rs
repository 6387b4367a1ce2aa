//! Strategies for parameters that validation must reject.

use glam::Vec3;
use proptest::prelude::*;

use super::scene::SceneSpec;
use crate::lanes::exponent::MAX_EXPONENT;
use crate::types::{Light, Material, Source, Spot, SpotEdge, Viewer};

/// A float that is NaN or infinite (callers that also reject negative values add those).
fn bad_float() -> impl Strategy<Value = f32> {
    prop_oneof![Just(f32::NAN), Just(f32::INFINITY), Just(f32::NEG_INFINITY)]
}

/// Materials with exactly one bad field: a non-finite color component, or a shininess that
/// is non-finite, negative or above 4096.
pub fn material() -> impl Strategy<Value = Material> {
    (
        super::material::material(),
        0usize..5,
        bad_float(),
        prop_oneof![
            bad_float(),
            -1000.0f32..-1e-6,
            super::values::float_in(4096.001f32..1e9)
        ],
    )
        .prop_map(|(mut m, field, bad, bad_n)| {
            match field {
                0 => m.emissive.x = bad,
                1 => m.ambient.y = bad,
                2 => m.diffuse.z = bad,
                3 => m.specular.x = bad,
                _ => m.shininess = bad_n,
            }
            m
        })
}

/// A valid spot, for the lights that have none when a spot field is to be made bad.
const SOME_SPOT: Spot = Spot {
    direction: Vec3::Z,
    cos_cutoff: 0.5,
    exponent: 1.0,
};

/// Lights with exactly one bad field: a non-finite position or color, a zero or non-finite
/// direction, a spot with a bad cutoff or exponent, an empty smooth edge.
pub fn light() -> impl Strategy<Value = Light> {
    (super::light::light(), 0usize..8, bad_float()).prop_map(|(mut l, field, bad)| {
        match field {
            0 => l.source = Source::Point(Vec3::new(0.0, bad, 0.0)),
            1 => l.source = Source::Directional(Vec3::ZERO),
            2 => l.diffuse.y = bad,
            3 => l.ambient.x = bad,
            4 => l.specular.z = bad,
            5 => {
                let s = l.spot.unwrap_or(SOME_SPOT);
                l.spot = Some(Spot {
                    cos_cutoff: -0.5,
                    ..s
                });
            }
            6 => {
                let s = l.spot.unwrap_or(SOME_SPOT);
                l.spot = Some(Spot {
                    exponent: MAX_EXPONENT + 1.0,
                    ..s
                });
            }
            _ => {
                let s = Spot {
                    direction: Vec3::X,
                    cos_cutoff: 0.8,
                    exponent: 1.0,
                };
                l.spot = Some(s);
                l.spot_edge = SpotEdge::Smooth { cos_inner: 0.7 };
            }
        }
        l
    })
}

/// Attenuation coefficients `(c1, c2, c3)` that
/// [`Attenuation::new`](crate::Attenuation::new) rejects: one non-finite or negative, or all
/// zero.
pub fn attenuation_coefficients() -> impl Strategy<Value = (f32, f32, f32)> {
    let bad = prop_oneof![bad_float(), -1e6f32..-1e-6];
    prop_oneof![
        (bad.clone(), 0.0f32..1.0, 0.0f32..1.0),
        (0.0f32..1.0, bad.clone(), 0.0f32..1.0),
        (0.0f32..1.0, 0.0f32..1.0, bad),
        Just((0.0, 0.0, 0.0)),
    ]
}

/// Scenes with one bad parameter: a bad light (anywhere in the list), a non-finite ambient,
/// a bad viewer, or a bad back material.
pub fn scene() -> impl Strategy<Value = SceneSpec> {
    (
        super::scene::scene(1..=8),
        0usize..4,
        light(),
        bad_float(),
        material(),
        any::<usize>(),
    )
        .prop_map(|(mut s, what, bad_light, bad, bad_back, at)| {
            match what {
                0 => {
                    let i = at % s.lights.len();
                    s.lights[i] = bad_light;
                }
                1 => s.ambient.y = bad,
                2 => {
                    s.viewer = if at % 2 == 0 {
                        Viewer::Infinite(Vec3::ZERO)
                    } else {
                        Viewer::Local(Vec3::new(bad, 0.0, 0.0))
                    };
                }
                _ => s.back = Some(bad_back),
            }
            s
        })
}

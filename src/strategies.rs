//! Proptest strategies for the crate's inputs (feature `proptest`, which needs `std`).
//!
//! For harnesses that check a renderer or a GPU shader against this crate: every strategy here
//! produces **valid** parameters only (they pass [`Scene::validate`], [`Material::validate`],
//! [`Surfaces::validate`]), except those under [`invalid`], which produce parameters that are
//! rejected. The crate's own property tests use them.
//!
//! ```
//! use proptest::prelude::*;
//! use phong::strategies::{scene, surface_point};
//!
//! proptest!(|(s in scene(1..=8), (p, n, albedo) in surface_point())| {
//!     let scene = s.scene();
//!     let c = phong::shade_point(&scene, &s.material, p, n, albedo);
//!     prop_assert!(c.is_finite());
//! });
//! ```

use std::vec::Vec;

use core::ops::RangeInclusive;

use glam::Vec3;
use proptest::prelude::*;

use crate::attenuation::Attenuation;
use crate::batch::Surfaces;
use crate::light::{Light, Source, Spot, SpotEdge};
use crate::material::Material;
use crate::scene::{Scene, Specular, Viewer};

/// Unit vectors, uniform on the sphere (`z` uniform in `[-1, 1]`, azimuth uniform), normalized
/// in `f32` so `|v| = 1` within an ulp.
pub fn unit_vector() -> impl Strategy<Value = Vec3> {
    (-1.0f32..=1.0, 0.0f32..core::f32::consts::TAU).prop_map(|(z, phi)| {
        let r = libm::sqrtf((1.0 - z * z).max(0.0));
        Vec3::new(r * libm::cosf(phi), r * libm::sinf(phi), z).normalize()
    })
}

/// Positions in the box `[-half, half]³`.
pub fn position(half: f32) -> impl Strategy<Value = Vec3> {
    let c = -half..=half;
    (c.clone(), c.clone(), c).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

/// Colors in `[0, 1]³`.
pub fn color() -> impl Strategy<Value = Vec3> + Clone {
    (0.0f32..=1.0, 0.0f32..=1.0, 0.0f32..=1.0).prop_map(|(r, g, b)| Vec3::new(r, g, b))
}

/// Colors in `[-1, 2]³`: OpenGL allows any finite color, negative ones included.
pub fn signed_color() -> impl Strategy<Value = Vec3> + Clone {
    (-1.0f32..=2.0, -1.0f32..=2.0, -1.0f32..=2.0).prop_map(|(r, g, b)| Vec3::new(r, g, b))
}

/// Exponents (shininess or spot) in `[0, MAX_EXPONENT]`: integers up to 128 (the squaring path)
/// and fractions (the polynomial path) equally, exponents above 128 (the polynomial path), with
/// the ends `0`, `128` and `4096` on their own.
pub fn exponent() -> impl Strategy<Value = f32> {
    prop_oneof![
        2 => (0u8..=128).prop_map(f32::from),
        2 => 0.0f32..=128.0,
        1 => 128.0f32..=crate::pow::MAX_EXPONENT,
        1 => Just(0.0f32),
        1 => Just(128.0f32),
        1 => Just(crate::pow::MAX_EXPONENT),
    ]
}

/// Materials: the lecture's form ([`Material::from_coefficients`]) and OpenGL's general form
/// with emission, colors in `[0, 1]`, shininess from [`exponent`].
pub fn material() -> impl Strategy<Value = Material> {
    prop_oneof![
        (
            color(),
            0.0f32..=1.0,
            0.0f32..=1.0,
            0.0f32..=1.0,
            exponent()
        )
            .prop_map(|(c, ka, kd, ks, n)| Material::from_coefficients(c, ka, kd, ks, n)),
        (color(), color(), color(), color(), exponent()).prop_map(|(e, a, d, s, n)| Material {
            emissive: e * 0.2,
            ambient: a,
            diffuse: d,
            specular: s,
            shininess: n,
        }),
    ]
}

/// Every kind of [`Attenuation`]: none, the lecture's clamped polynomial, GL's unclamped one
/// (`c1 >= 0.05`, so it stays bounded), from a range, windowed.
pub fn attenuation() -> impl Strategy<Value = Attenuation> {
    let c = || 0.0f32..=1.0;
    prop_oneof![
        Just(Attenuation::NONE),
        (0.05f32..=2.0, c(), c())
            .prop_filter_map("valid", |(a, b, q)| Attenuation::new(a, b, q).ok()),
        (0.05f32..=2.0, c(), c())
            .prop_filter_map("valid", |(a, b, q)| Attenuation::unclamped(a, b, q).ok()),
        (1.0f32..=4000.0).prop_filter_map("valid", |r| Attenuation::for_range(r).ok()),
        (0.5f32..=20.0).prop_filter_map("valid", |r| Attenuation::windowed(r).ok()),
    ]
}

/// Spot cones: any axis, cutoff 0-90°, exponent from [`exponent`].
pub fn spot() -> impl Strategy<Value = Spot> {
    (unit_vector(), 0.0f32..=90.0, exponent())
        .prop_filter_map("valid", |(d, c, e)| Spot::from_degrees(d, c, e).ok())
}

/// Lights of every kind: point lights in `[-4, 4]³` (so some are close to the surface points of
/// [`surface_point`]) and directional lights, each with or without per-light ambient, a spot
/// cone and a smooth edge. Colors from `color`.
pub fn light_with(color: impl Strategy<Value = Vec3> + Clone) -> impl Strategy<Value = Light> {
    let source = prop_oneof![
        position(4.0).prop_map(Source::Point),
        unit_vector().prop_map(|d| Source::Directional(d * 3.0)),
    ];
    let edge = prop_oneof![Just(None), (0.0f32..=1.0).prop_map(Some)];
    (
        source,
        prop_oneof![Just(Vec3::ZERO), color.clone()],
        color.clone(),
        color,
        attenuation(),
        proptest::option::of(spot()),
        edge,
    )
        .prop_map(
            |(source, ambient, diffuse, specular, attenuation, spot, edge)| {
                let spot_edge = match (spot, edge) {
                    // Put the inner cone a fraction `t` of the way from the cutoff to the axis.
                    (Some(s), Some(t)) if s.cos_cutoff < 1.0 => SpotEdge::Smooth {
                        cos_inner: (s.cos_cutoff + t.max(0.01) * (1.0 - s.cos_cutoff)).min(1.0),
                    },
                    _ => SpotEdge::Hard,
                };
                let spot_edge = match (spot, spot_edge) {
                    (Some(s), SpotEdge::Smooth { cos_inner }) if cos_inner <= s.cos_cutoff => {
                        SpotEdge::Hard
                    }
                    (_, e) => e,
                };
                Light {
                    source,
                    ambient,
                    diffuse,
                    specular,
                    attenuation,
                    spot,
                    spot_edge,
                }
            },
        )
}

/// [`light_with`] with colors in `[0, 1]`.
pub fn light() -> impl Strategy<Value = Light> {
    light_with(color())
}

/// An owned scene: what [`Scene`] borrows, plus the front material.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneSpec {
    /// The lights.
    pub lights: Vec<Light>,
    /// Global ambient.
    pub ambient: Vec3,
    /// The viewer.
    pub viewer: Viewer,
    /// The specular model.
    pub specular: Specular,
    /// Two-sided lighting.
    pub two_sided: bool,
    /// The back material.
    pub back: Option<Material>,
    /// The (front) material.
    pub material: Material,
}

impl SceneSpec {
    /// The [`Scene`] borrowing these lights.
    #[must_use]
    pub fn scene(&self) -> Scene<'_> {
        Scene {
            lights: &self.lights,
            ambient: self.ambient,
            viewer: self.viewer,
            specular: self.specular,
            two_sided: self.two_sided,
            back: self.back,
        }
    }
}

/// Viewers: local, in `[-6, 6]³`, or infinite, any direction.
pub fn viewer() -> impl Strategy<Value = Viewer> {
    prop_oneof![
        position(6.0).prop_map(Viewer::Local),
        unit_vector().prop_map(Viewer::Infinite),
    ]
}

/// Whole scenes with `lights` lights of every kind, both viewers, every specular model,
/// one- and two-sided, with and without a back material.
pub fn scene(lights: RangeInclusive<usize>) -> impl Strategy<Value = SceneSpec> {
    scene_with(lights, color())
}

/// [`scene`] with light and material colors from `color` (e.g. [`signed_color`]).
pub fn scene_with(
    lights: RangeInclusive<usize>,
    color: impl Strategy<Value = Vec3> + Clone,
) -> impl Strategy<Value = SceneSpec> {
    (
        proptest::collection::vec(light_with(color.clone()), lights),
        color,
        viewer(),
        prop_oneof![
            Just(Specular::BlinnPhong),
            Just(Specular::Phong),
            Just(Specular::NormalizedBlinnPhong)
        ],
        any::<bool>(),
        proptest::option::of(material()),
        material(),
    )
        .prop_map(
            |(lights, ambient, viewer, specular, two_sided, back, material)| SceneSpec {
                lights,
                ambient: ambient * 0.3,
                viewer,
                specular,
                two_sided,
                back,
                material,
            },
        )
}

/// One surface point: `(position in [-1, 1]³, unit normal, albedo in [0, 1]³)`.
pub fn surface_point() -> impl Strategy<Value = (Vec3, Vec3, Vec3)> {
    (position(1.0), unit_vector(), color())
}

/// An owned structure-of-arrays batch: what [`Surfaces`] borrows.
#[derive(Clone, Debug, PartialEq)]
pub struct SurfaceBatch {
    /// Positions `[x, y, z]`.
    pub position: [Vec<f32>; 3],
    /// Unit normals `[x, y, z]`.
    pub normal: [Vec<f32>; 3],
    /// Albedo `[r, g, b]`, if any.
    pub albedo: Option<[Vec<f32>; 3]>,
    /// Per-light visibility in `[0, 1]`, if any.
    pub visibility: Option<Vec<Vec<f32>>>,
}

impl SurfaceBatch {
    /// The number of points.
    #[must_use]
    pub fn len(&self) -> usize {
        self.position[0].len()
    }

    /// Whether there are no points.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Slices of the visibility arrays, to hand to [`SurfaceBatch::surfaces`].
    #[must_use]
    pub fn visibility_slices(&self) -> Option<Vec<&[f32]>> {
        self.visibility
            .as_ref()
            .map(|v| v.iter().map(Vec::as_slice).collect())
    }

    /// The [`Surfaces`] borrowing this batch (`visibility` from
    /// [`SurfaceBatch::visibility_slices`]).
    #[must_use]
    pub fn surfaces<'a>(&'a self, visibility: Option<&'a [&'a [f32]]>) -> Surfaces<'a> {
        let s = |a: &'a [Vec<f32>; 3]| [a[0].as_slice(), a[1].as_slice(), a[2].as_slice()];
        Surfaces {
            position: s(&self.position),
            normal: s(&self.normal),
            albedo: self.albedo.as_ref().map(s),
            visibility,
        }
    }

    /// Point `i`: `(position, normal, albedo)` (albedo white when there is none).
    #[must_use]
    pub fn point(&self, i: usize) -> (Vec3, Vec3, Vec3) {
        let g = |a: &[Vec<f32>; 3]| Vec3::new(a[0][i], a[1][i], a[2][i]);
        (
            g(&self.position),
            g(&self.normal),
            self.albedo.as_ref().map_or(Vec3::ONE, g),
        )
    }
}

/// Batches of `len` points from [`surface_point`], with or without albedo, with or without
/// visibility for `lights` lights.
pub fn surfaces(len: RangeInclusive<usize>, lights: usize) -> impl Strategy<Value = SurfaceBatch> {
    len.prop_flat_map(move |n| {
        (
            proptest::collection::vec(surface_point(), n),
            any::<bool>(),
            proptest::option::of(proptest::collection::vec(
                proptest::collection::vec(0.0f32..=1.0, n),
                lights,
            )),
        )
    })
    .prop_map(|(points, with_albedo, visibility)| {
        let col = |f: &dyn Fn(&(Vec3, Vec3, Vec3)) -> Vec3| {
            let v: Vec<Vec3> = points.iter().map(f).collect();
            [
                v.iter().map(|p| p.x).collect(),
                v.iter().map(|p| p.y).collect(),
                v.iter().map(|p| p.z).collect(),
            ]
        };
        SurfaceBatch {
            position: col(&|p| p.0),
            normal: col(&|p| p.1),
            albedo: with_albedo.then(|| col(&|p| p.2)),
            visibility,
        }
    })
}

/// Strategies for parameters that validation must reject.
pub mod invalid {
    use super::*;

    /// A float that is NaN, infinite, or (where `negative` is allowed to be bad) negative.
    fn bad_float() -> impl Strategy<Value = f32> {
        prop_oneof![Just(f32::NAN), Just(f32::INFINITY), Just(f32::NEG_INFINITY)]
    }

    /// Materials with exactly one bad field: a non-finite color component, or a shininess that
    /// is non-finite, negative or above 4096.
    pub fn material() -> impl Strategy<Value = Material> {
        (
            super::material(),
            0usize..5,
            bad_float(),
            prop_oneof![bad_float(), -1000.0f32..-1e-6, 4096.001f32..1e9],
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

    /// Lights with exactly one bad field: a non-finite position or color, a zero or non-finite
    /// direction, a spot with a bad cutoff or exponent, an empty smooth edge.
    pub fn light() -> impl Strategy<Value = Light> {
        (super::light(), 0usize..8, bad_float()).prop_map(|(mut l, field, bad)| {
            match field {
                0 => l.source = Source::Point(Vec3::new(0.0, bad, 0.0)),
                1 => l.source = Source::Directional(Vec3::ZERO),
                2 => l.diffuse.y = bad,
                3 => l.ambient.x = bad,
                4 => l.specular.z = bad,
                5 => {
                    let s = l.spot.unwrap_or(Spot {
                        direction: Vec3::Z,
                        cos_cutoff: 0.5,
                        exponent: 1.0,
                    });
                    l.spot = Some(Spot {
                        cos_cutoff: -0.5,
                        ..s
                    });
                }
                6 => {
                    let s = l.spot.unwrap_or(Spot {
                        direction: Vec3::Z,
                        cos_cutoff: 0.5,
                        exponent: 1.0,
                    });
                    l.spot = Some(Spot {
                        exponent: crate::pow::MAX_EXPONENT + 1.0,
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

    /// Attenuation coefficients `(c1, c2, c3)` that [`Attenuation::new`] rejects: one
    /// non-finite or negative, or all zero.
    pub fn attenuation_coefficients() -> impl Strategy<Value = (f32, f32, f32)> {
        let bad = prop_oneof![bad_float(), -1e6f32..-1e-6];
        prop_oneof![
            (bad.clone(), 0.0f32..1.0, 0.0f32..1.0).prop_map(|(a, b, c)| (a, b, c)),
            (0.0f32..1.0, bad.clone(), 0.0f32..1.0).prop_map(|(a, b, c)| (a, b, c)),
            (0.0f32..1.0, 0.0f32..1.0, bad).prop_map(|(a, b, c)| (a, b, c)),
            Just((0.0, 0.0, 0.0)),
        ]
    }

    /// Scenes with one bad parameter: a bad light (anywhere in the list), a non-finite ambient,
    /// a bad viewer, or a bad back material.
    pub fn scene() -> impl Strategy<Value = SceneSpec> {
        (
            super::scene(1..=8),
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
}

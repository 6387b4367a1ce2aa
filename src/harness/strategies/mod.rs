//! Proptest strategies for the crate's inputs (feature `proptest`, which needs `std`).
//!
//! For harnesses that check a renderer or a GPU shader against this crate: every strategy here
//! produces **valid** parameters only (they pass [`Scene::validate`](crate::Scene::validate),
//! [`Material::validate`](crate::Material::validate),
//! [`Surfaces::validate`](crate::batch::Surfaces::validate)), except those under [`invalid`],
//! which produce parameters that are rejected. The crate's own property tests use them.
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
//!
//! # A harness for a port, with the documented tolerance
//!
//! A harness checking its own implementation of the model (a GPU shader read back, a port to
//! another language) compares with [`crate::shade_point`] within [`crate::error_bound`]'s
//! [`reference`](crate::ErrorBound::reference) tolerance: the reference's documented bound at
//! that point (`2⁻¹⁹ · S` plus what the point's conditioning does with cosines `2⁻¹⁹` off), which
//! an implementation as careful as the reference meets with a wide margin and a sloppy one does
//! not (an `rsqrt` with two Newton steps, about `5e-6` off, fails it where `1e-4 · max(1, |c|)`
//! passes: `tests/bound.rs`). A failing case prints as the Rust that rebuilds it (the values' `Debug`),
//! to paste into a regression test.
//!
//! ```
//! use proptest::prelude::*;
//! use phong::glam::Vec3;
//! use phong::strategies::{SceneOptions, MaterialOptions, scene_from, color, surface_point};
//! use phong::PointInputs;
//!
//! /// The port under test (here: a stand-in that is the reference's own formula).
//! fn my_shader(scene: &phong::Scene, m: &phong::Material, p: Vec3, n: Vec3, c: Vec3) -> Vec3 {
//!     phong::shade_point(scene, m, p, n, c)
//! }
//!
//! // The port implements shininess up to 128 and GL's lights only: draw only those.
//! let options = SceneOptions {
//!     material: MaterialOptions { shininess: 0.0..=128.0, ..MaterialOptions::default() },
//!     ..SceneOptions::gl()
//! };
//! proptest!(|(s in scene_from(options.clone(), color()), (p, n, c) in surface_point())| {
//!     let scene = s.scene();
//!     let want = phong::shade_point(&scene, &s.material, p, n, c);
//!     let got = my_shader(&scene, &s.material, p, n, c);
//!     let tol = phong::error_bound(&scene, &s.material, p, n, c, &PointInputs::NONE).reference();
//!     prop_assert!((got - want).abs().cmple(tol).all(), "{got} vs {want}, tolerance {tol}");
//! });
//! ```

mod batch;
pub mod invalid;
mod light;
mod material;
mod scene;
mod values;

pub use batch::{SurfaceBatch, surfaces};
pub use light::{
    AttenuationKinds, LightOptions, attenuation, attenuation_of, gl_light, light, light_from,
    light_with, spot,
};
pub use material::{MaterialOptions, color_material, material, material_from};
pub use scene::{SceneOptions, SceneSpec, gl_scene, scene, scene_from, scene_with, viewer};
pub use values::{
    color, exponent, exponent_in, float_in, position, signed_color, surface_point, unit_vector,
};

//! The public values: what a scene, a light, a material, an attenuation and a normal matrix
//! are, a point's optional inputs ([`inputs`]), OpenGL-shaped constructors ([`gl`]), the
//! model's terms on their own ([`geometry`]), and the [`Error`] every validation returns.
//! Plain data with public fields, checked by their `validate` methods ([`checks`]), whose
//! `Debug` is the Rust that builds them ([`debug`]).
//!
//! Imports only [`crate::lanes`] (the lane forms of the geometry, the attenuation and the normal
//! transform are written on [`crate::Lane`]).

pub(crate) mod attenuation;
pub(crate) mod checks;
pub(crate) mod debug;
pub(crate) mod error;
pub(crate) mod float;
pub(crate) mod geometry;
pub(crate) mod gl;
pub(crate) mod inputs;
pub(crate) mod light;
pub(crate) mod material;
pub(crate) mod normal;
pub(crate) mod scene;

pub use attenuation::Attenuation;
pub use error::{Error, Param};
pub use geometry::{blinn_phong_specular, half_vector, lambert, phong_specular, reflect};
pub use gl::GlLight;
pub use inputs::PointInputs;
pub use light::{Light, Source, Spot, SpotEdge};
pub use material::Material;
pub use normal::NormalMatrix;
pub use scene::{ColorMaterial, Scene, Specular, Viewer};

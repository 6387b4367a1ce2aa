//! Shading math: the local illumination model, scalar and SIMD.
#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

#[cfg(feature = "std")]
extern crate std;

mod attenuation;
pub mod batch;
mod error;
mod float;
mod geometry;
pub mod lanes;
mod light;
mod material;
mod normal;
pub mod pow;
mod scene;
mod shade;
#[cfg(feature = "proptest")]
pub mod strategies;
mod vec3;

pub use attenuation::Attenuation;
pub use error::{Error, Param};
pub use geometry::{blinn_phong_specular, half_vector, lambert, phong_specular, reflect};
pub use glam;
pub use lanes::Lane;
pub use light::{Light, Source, Spot, SpotEdge};
pub use material::Material;
pub use normal::NormalMatrix;
pub use pow::Exponent;
pub use scene::{Scene, Specular, Viewer};
pub use shade::{shade_point, shade_point_split};
pub use vec3::Vec3x;
pub use wide;

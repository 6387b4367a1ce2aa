//! G-buffer decoding: the compact per-pixel formats a deferred renderer stores, turned into the
//! `f32` structure-of-arrays slices [`crate::batch::Surfaces`] takes ([`crate::encode`] writes
//! them).
//!
//! | what | formats | functions |
//! | --- | --- | --- |
//! | albedo, color | `RGBA8_SRGB`, `R8_SRGB` (the exact curve, by a table); `RGBA8_UNORM`, `R8_UNORM` (`c / 255`) | [`srgb_rgba8`], [`srgb8`], [`srgb8_of`]; [`rgba8`], [`unorm8`] |
//! | half floats | `R16F` (IEEE binary16) | [`f16_to_f32`], [`f16_of`] |
//! | normals | octahedral or sphere-map in `RG8_UNORM`, `RG16_UNORM`, `RG8_SNORM`, `RG16F`, `RG32F` ([`Rg`]), or `f32` pairs | [`octahedral_rg`], [`sphere_map_rg`]; [`octahedral_normals`], [`sphere_map_normals`]; lane forms [`octahedral`], [`sphere_map`] |
//! | positions | a depth buffer and the inverse projection, for OpenGL, Direct3D and Vulkan (Y-down) NDC, reverse-Z included ([`Ndc`]) | [`view_positions_ndc`], [`view_positions`]; lane form [`view_position`] |
//! | background | a depth buffer's pixels at the far plane | [`coverage`] (for [`crate::tiles::shade_covered`]) |
//!
//! ```
//! use phong::decode::{self, DepthRange, Rg};
//! use phong::glam::camera::rh::proj::opengl;
//!
//! // Half floats (as bits) to f32: 1.0, -2.0, 0.5.
//! let mut f = [0.0f32; 3];
//! decode::f16_to_f32(&[0x3c00, 0xc000, 0x3800], &mut f)?;
//! assert_eq!(f, [1.0, -2.0, 0.5]);
//!
//! // Octahedral normals: (0, 0) is +z, (1, 0) is +x; as f32 pairs or as RG8_SNORM texels.
//! let (mut x, mut y, mut z) = ([0.0f32; 2], [0.0f32; 2], [0.0f32; 2]);
//! decode::octahedral_normals([&[0.0, 1.0], &[0.0, 0.0]], [&mut x, &mut y, &mut z])?;
//! assert_eq!((x, y, z), ([0.0, 1.0], [0.0, 0.0], [1.0, 0.0]));
//! decode::octahedral_rg(Rg::Rg8Snorm(&[[0, 0], [127, 0]]), [&mut x, &mut y, &mut z])?;
//! assert_eq!((x, y, z), ([0.0, 1.0], [0.0, 0.0], [1.0, 0.0]));
//!
//! // 8-bit albedo: sRGB codes (the curve) and linear ones.
//! let mut a = [0.0f32; 2];
//! decode::srgb8(&[0, 255], &mut a)?;
//! assert_eq!(a, [0.0, 1.0]);
//! decode::unorm8(&[0, 255], &mut a)?;
//! assert_eq!(a, [0.0, 1.0]);
//!
//! // View-space positions of a 2 × 1 depth image under OpenGL's perspective projection
//! // (glam 0.34: `glam::camera::rh::proj::opengl::perspective`; 90° vertical field of view,
//! // aspect 2, near 0.1, far 100).
//! let proj = opengl::perspective(core::f32::consts::FRAC_PI_2, 2.0, 0.1, 100.0);
//! let (mut px, mut py, mut pz) = ([0.0f32; 2], [0.0f32; 2], [0.0f32; 2]);
//! let depth = [0.5f32, 0.99];
//! decode::view_positions(proj.inverse(), DepthRange::MinusOneToOne, 2, &depth, [&mut px, &mut py, &mut pz])?;
//! assert!(pz[0] < 0.0 && pz[1] < pz[0]); // in front of the eye (-z), the second farther
//! # Ok::<(), phong::Error>(())
//! ```
//!
//! Every function checks its slices' lengths first ([`Error`]`::LengthMismatch`, nothing
//! written) and never panics; per-pixel values are not checked (a NaN gives a NaN, in its own
//! pixel only; an octahedral texel always decodes to a unit vector). The lane functions
//! ([`octahedral`], [`sphere_map`], [`view_position`]) are the arithmetic of the slice
//! functions, on any [`crate::Lane`] type; they use the crate's unfused IEEE operations only,
//! so every lane type gives the same bits.
//!
//! [`Error`]: crate::Error

mod binary16;
mod color;
mod depth;
mod normals;

pub use binary16::{f16_of, f16_to_f32};
pub use color::{rgba8, srgb_rgba8, srgb8, srgb8_of, unorm8};
pub use depth::{DepthRange, Ndc, coverage, view_position, view_positions, view_positions_ndc};
pub use normals::{
    Rg, octahedral, octahedral_normals, octahedral_rg, sphere_map, sphere_map_normals,
    sphere_map_rg,
};

pub(crate) use depth::view_row;
pub(crate) use normals::{Octahedral, SphereMapSigned, rg_span};

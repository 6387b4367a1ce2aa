//! The lane types: `f32`, [`Single`] and `wide`'s `f32x4`, `f32x8`, `f32x16`, behind one trait.
//!
//! The lane backends live here, one file each: `f32` (`scalar.rs`), [`Single`] (`single.rs`:
//! one lane computed as the SIMD lanes compute, `batch::shade`'s lanes where there is no SIMD),
//! `wide` (`wide.rs`: the only
//! file that implements the trait on `wide`'s vector types; `width.rs` names the widest of them
//! for the build, and tests compare with them) and, on x86_64, the intrinsics lanes of the run-time
//! dispatch (`x86.rs`), with the dispatch level ([`dispatch`]) and what runs a kernel at a level
//! (`run.rs`). Everything else in the crate is written once, generic over [`Lane`], so the scalar path ([`crate::shade_point`]) and every SIMD width run the
//! same arithmetic in the same order.
//!
//! ```
//! use phong::wide::f32x8;
//! use phong::{Lane, Vec3x};
//!
//! // Eight reflection vectors at once, bit-identical to eight scalar calls.
//! let l = Vec3x::<f32x8>::load([&[0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7], &[1.0; 8], &[0.0; 8]]);
//! let n = Vec3x::<f32x8>::splat(phong::glam::Vec3::Y);
//! let r = Vec3x::reflect(l, n);
//! // `<f32x8 as Lane>::LANES`: the trait's constant (wide has an inherent `LANES` of its own).
//! for i in 0..<f32x8 as Lane>::LANES {
//!     assert_eq!(r.lane(i), phong::reflect(l.lane(i), n.lane(i)));
//! }
//! ```
//!
//! # Agreement between lane types, and between targets
//!
//! Every operation here except [`Lane::pow`] and [`Lane::pow_sq`] is IEEE-754 arithmetic with
//! round-to-nearest (`+ - * /`, `sqrt`, comparisons, selects), and [`Lane::mul_add`] is never
//! fused: it rounds the product, then the sum, for every lane type on every target, whether or
//! not the CPU has FMA. Rust never contracts `a * b + c` on its own, and `libm` is the same code
//! everywhere. So every lane type computes **bit-identical geometry on every target and CPU**
//! (x86_64 with or without FMA or AVX-512, aarch64, wasm32 with or without `simd128`, Cortex-M):
//! the same `L`, `V`, `H`, dot products, distances, attenuation factors, normal transforms and,
//! above all, the same decisions at the model's discontinuities (the `N·L > 0` gate, the spot cone
//! test, the two-sided facing test).
//!
//! Only `pow` differs between lane types: `f32` uses `libm::powf` (also with the `std` feature),
//! so the scalar reference ([`crate::shade_point`]) gives the same bits for the same inputs
//! everywhere; the SIMD types and [`Single`] use [`crate::pow`] (squaring for an integer
//! exponent, the polynomial otherwise), whose error bound is stated there, and flush what would
//! go subnormal.
//! The polynomial's Horner steps are the one place that may fuse (`wide`'s `mul_add`, fused where
//! the target has FMA), so for a non-integer exponent a SIMD lane's `pow`, and with it the
//! specular and spot terms, may differ in the last bits between targets and builds, always within
//! that bound. Integer exponents (squaring) have no multiply-add: the same bits everywhere.
//! The run-time dispatched kernels of x86_64 ([`crate::dispatch`]: AVX-512, AVX2 + FMA) are one
//! more pair of lane types, crate-private, with the same operations: their polynomial steps are
//! fused, everything else gives the `wide` lanes' bits (`tests/dispatch.rs` checks every level
//! against the baseline bit for bit with integer exponents).
//! `tests/determinism.rs` checks the reference's bits against a table recorded on x86_64, and
//! `ci/cross.sh` runs it on aarch64, wasm32 and a Cortex-M4F.

pub mod dispatch;
pub(crate) mod exponent;
pub(crate) mod lane;
pub mod pow;
pub(crate) mod run;
mod scalar;
pub(crate) mod simd;
mod single;
pub(crate) mod vec3;
mod wide;
mod width;
#[cfg(target_arch = "x86_64")]
pub(crate) mod x86;

pub use lane::Lane;
pub use single::Single;
pub use width::Widest;

pub(crate) use exponent::Exponent;
pub(crate) use lane::sealed::Sealed;
pub(crate) use pow::zero_if_tiny;
pub(crate) use run::{Body, Exec, On};
pub(crate) use vec3::Vec3x;
pub(crate) use width::{COMPACT, Fast};

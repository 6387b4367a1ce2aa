//! The few `f32` functions `core` lacks, from `libm` always.
//!
//! Also with the `std` feature: `std`'s `ln`, `exp` and `cos` call the platform's C library,
//! whose results differ between targets (glibc, musl, Apple's, the MSVC runtime, wasm's), and the
//! reference path ([`crate::Attenuation::for_range`], [`crate::Spot::from_degrees`]) must give
//! the same bits everywhere. `libm` is the same Rust code on every target.

pub(crate) fn ln(x: f32) -> f32 {
    libm::logf(x)
}

pub(crate) fn exp(x: f32) -> f32 {
    libm::expf(x)
}

pub(crate) fn cos(x: f32) -> f32 {
    libm::cosf(x)
}

//! The few `f32` functions `core` lacks: from `std` with the `std` feature, else from `libm`.

#[cfg(feature = "std")]
mod imp {
    pub(crate) fn ln(x: f32) -> f32 {
        x.ln()
    }
    pub(crate) fn exp(x: f32) -> f32 {
        x.exp()
    }
    pub(crate) fn cos(x: f32) -> f32 {
        x.cos()
    }
}

#[cfg(not(feature = "std"))]
mod imp {
    pub(crate) fn ln(x: f32) -> f32 {
        libm::logf(x)
    }
    pub(crate) fn exp(x: f32) -> f32 {
        libm::expf(x)
    }
    pub(crate) fn cos(x: f32) -> f32 {
        libm::cosf(x)
    }
}

pub(crate) use imp::*;

//! `Error`: what is wrong with a parameter, found before anything is computed or written.

use core::fmt;

/// Which parameter an [`Error`] is about: a name such as `"material.shininess"` and, for a light's
/// parameters, the light's index in [`crate::Scene::lights`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Param {
    /// The parameter, spelled as its field path (`"spot.exponent"`, `"attenuation.c2"`, ...).
    pub name: &'static str,
    /// The light it belongs to, if it belongs to one.
    pub light: Option<usize>,
}

impl Param {
    /// A parameter that belongs to no light.
    #[inline]
    #[must_use]
    pub const fn new(name: &'static str) -> Self {
        Param { name, light: None }
    }

    /// The same parameter, of light `index`.
    #[inline]
    #[must_use]
    pub const fn of_light(self, index: usize) -> Self {
        Param {
            name: self.name,
            light: Some(index),
        }
    }
}

impl fmt::Display for Param {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.light {
            Some(i) => write!(f, "lights[{i}].{}", self.name),
            None => f.write_str(self.name),
        }
    }
}

/// Bad input, one variant per kind. Every function that can reject its input returns this before
/// it computes or writes anything.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A parameter is NaN or infinite.
    NotFinite(Param),
    /// A parameter that must be `>= 0` is negative.
    Negative(Param),
    /// A parameter lies outside its range `[min, max]`.
    OutOfRange {
        /// The parameter.
        param: Param,
        /// Its value.
        value: f32,
        /// The smallest allowed value.
        min: f32,
        /// The largest allowed value.
        max: f32,
    },
    /// A direction is the zero vector (or so small that it cannot be normalized).
    ZeroVector(Param),
    /// Attenuation coefficients `c1 = c2 = c3 = 0`: `1 / 0` everywhere.
    ZeroAttenuation,
    /// A spot's smooth edge is empty: it needs `cos_cutoff < cos_inner`.
    EmptySpotEdge {
        /// The light.
        light: Option<usize>,
    },
    /// A matrix is singular: its determinant is zero or negligible against the size of its
    /// columns (`|det M| <= 2⁻²⁰ |m₀||m₁||m₂|`), so `M⁻ᵀ` does not exist or is mostly noise.
    SingularMatrix,
    /// A matrix has a NaN or infinite entry, or one so large that its cofactors overflow.
    NonFiniteMatrix,
    /// Two slices that must have the same length do not.
    LengthMismatch {
        /// The slice whose length is wrong, e.g. `"normal[1]"` or `"out[2]"`.
        slice: &'static str,
        /// The length of `position[0]`, which all the others must match.
        expected: usize,
        /// Its length.
        found: usize,
    },
    /// `visibility` has a slice count other than the number of lights.
    VisibilityCount {
        /// The number of lights.
        expected: usize,
        /// The number of visibility slices.
        found: usize,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Error::NotFinite(p) => write!(f, "{p} is not finite"),
            Error::Negative(p) => write!(f, "{p} is negative"),
            Error::OutOfRange {
                param,
                value,
                min,
                max,
            } => write!(f, "{param} is {value}, outside [{min}, {max}]"),
            Error::ZeroVector(p) => write!(f, "{p} is a zero vector"),
            Error::ZeroAttenuation => {
                f.write_str("attenuation coefficients are all zero (c1 + c2 d + c3 d² = 0)")
            }
            Error::EmptySpotEdge { light: Some(i) } => {
                write!(
                    f,
                    "lights[{i}]: smooth spot edge needs cos_cutoff < cos_inner"
                )
            }
            Error::EmptySpotEdge { light: None } => {
                f.write_str("smooth spot edge needs cos_cutoff < cos_inner")
            }
            Error::SingularMatrix => f.write_str("matrix is singular: no inverse transpose"),
            Error::NonFiniteMatrix => {
                f.write_str("matrix has a non-finite entry or overflows its cofactors")
            }
            Error::LengthMismatch {
                slice,
                expected,
                found,
            } => write!(
                f,
                "{slice} has length {found}, but position[0] has length {expected}"
            ),
            Error::VisibilityCount { expected, found } => write!(
                f,
                "visibility has {found} slices, but the scene has {expected} lights"
            ),
        }
    }
}

impl core::error::Error for Error {}

impl Error {
    /// The same error, attributed to light `index`.
    pub(crate) fn of_light(self, index: usize) -> Error {
        match self {
            Error::NotFinite(p) => Error::NotFinite(p.of_light(index)),
            Error::Negative(p) => Error::Negative(p.of_light(index)),
            Error::OutOfRange {
                param,
                value,
                min,
                max,
            } => Error::OutOfRange {
                param: param.of_light(index),
                value,
                min,
                max,
            },
            Error::ZeroVector(p) => Error::ZeroVector(p.of_light(index)),
            Error::EmptySpotEdge { .. } => Error::EmptySpotEdge { light: Some(index) },
            other => other,
        }
    }
}

/// `Ok(x)` if `x` is finite, else [`Error::NotFinite`].
#[inline]
pub(crate) fn finite(x: f32, p: Param) -> Result<f32, Error> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::NotFinite(p))
    }
}

/// `Ok(v)` if every component of `v` is finite, else [`Error::NotFinite`].
#[inline]
pub(crate) fn finite3(v: glam::Vec3, p: Param) -> Result<glam::Vec3, Error> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::NotFinite(p))
    }
}

/// `Ok(x)` if `x` is finite and in `[min, max]`.
#[inline]
pub(crate) fn in_range(x: f32, min: f32, max: f32, p: Param) -> Result<f32, Error> {
    let x = finite(x, p)?;
    if (min..=max).contains(&x) {
        Ok(x)
    } else {
        Err(Error::OutOfRange {
            param: p,
            value: x,
            min,
            max,
        })
    }
}

/// `Ok(x)` if `x` is finite and `>= 0`.
#[inline]
pub(crate) fn non_negative(x: f32, p: Param) -> Result<f32, Error> {
    let x = finite(x, p)?;
    if x >= 0.0 {
        Ok(x)
    } else {
        Err(Error::Negative(p))
    }
}

/// `Ok(v / |v|)` if `v` is finite and can be normalized, else the error.
#[inline]
pub(crate) fn direction(v: glam::Vec3, p: Param) -> Result<glam::Vec3, Error> {
    let v = finite3(v, p)?;
    crate::geometry::normalize_robust(v).ok_or(Error::ZeroVector(p))
}

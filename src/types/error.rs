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
    /// columns (`|det M| <= 2⁻²⁰ |m₀||m₁||m₂|`), so `M⁻ᵀ` does not exist or is mostly noise; or
    /// its columns' lengths span more than about `2¹⁰⁰`, so `M⁻ᵀ` does not fit `f32`.
    SingularMatrix,
    /// A matrix has a NaN or infinite entry, or one so large that its cofactors overflow.
    NonFiniteMatrix,
    /// Two slices that must have the same length do not.
    LengthMismatch {
        /// The slice whose length is wrong, e.g. `"normal[1]"` or `"out[2]"`.
        slice: &'static str,
        /// The length the others share (for an output slice: the number of points).
        expected: usize,
        /// Its length.
        found: usize,
    },
    /// A normal is not of unit length ([`crate::batch::Surfaces::check_unit_normals`]).
    NotUnitNormal {
        /// The point.
        index: usize,
        /// The normal's length.
        length: f32,
    },
    /// A light's visibility slice has another length than the points.
    VisibilityLength {
        /// The light (its index in [`crate::Scene::lights`] and in `visibility`).
        light: usize,
        /// The number of points.
        expected: usize,
        /// The length of its visibility slice.
        found: usize,
    },
    /// `visibility` has a slice count other than the number of lights.
    VisibilityCount {
        /// The number of lights.
        expected: usize,
        /// The number of visibility slices.
        found: usize,
    },
    /// An image's width is 0 ([`crate::tiles`]).
    ZeroWidth,
    /// The number of points is not a multiple of the image's width, so the points do not
    /// make whole rows ([`crate::tiles`]).
    NotRectangular {
        /// The number of points.
        len: usize,
        /// The width.
        width: usize,
    },
    /// A per-point value lies outside its range `[min, max]` or is NaN or infinite
    /// ([`crate::batch::Surfaces::with_specular`]'s slices).
    PointOutOfRange {
        /// The slice, e.g. `"specular_power"`.
        slice: &'static str,
        /// The point.
        index: usize,
        /// Its value.
        value: f32,
        /// The smallest allowed value.
        min: f32,
        /// The largest allowed value.
        max: f32,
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
            } => {
                write!(f, "{param} is ")?;
                write_outside(f, value, min, max)
            }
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
                "{slice} has length {found}, but the other slices have length {expected}"
            ),
            Error::NotUnitNormal { index, length } => {
                write!(f, "normal {index} has length ")?;
                write_f32(f, length)?;
                f.write_str(", not 1")
            }
            Error::VisibilityLength {
                light,
                expected,
                found,
            } => write!(
                f,
                "visibility[{light}] has length {found}, but there are {expected} points"
            ),
            Error::VisibilityCount { expected, found } => {
                let slices = if found == 1 { "slice" } else { "slices" };
                let lights = if expected == 1 { "light" } else { "lights" };
                write!(
                    f,
                    "visibility has {found} {slices}, but the scene has {expected} {lights}"
                )
            }
            Error::ZeroWidth => f.write_str("the image width is 0"),
            Error::NotRectangular { len, width } => write!(
                f,
                "{len} points do not make whole rows of width {width} ({len} is not a multiple of {width})"
            ),
            Error::PointOutOfRange {
                slice,
                index,
                value,
                min,
                max,
            } => {
                write!(f, "{slice}[{index}] is ")?;
                write_outside(f, value, min, max)
            }
        }
    }
}

impl core::error::Error for Error {}

/// Writes `value, outside [min, max]`.
fn write_outside(f: &mut fmt::Formatter<'_>, value: f32, min: f32, max: f32) -> fmt::Result {
    write_f32(f, value)?;
    f.write_str(", outside [")?;
    write_f32(f, min)?;
    f.write_str(", ")?;
    write_f32(f, max)?;
    f.write_str("]")
}

/// Writes `x` with up to 7 significant digits (`128`, `0.5`, `-1e-6`, `3.402823e38`), without
/// `core`'s float formatting, whose bounds checks the no-panic check cannot see through.
fn write_f32(f: &mut fmt::Formatter<'_>, x: f32) -> fmt::Result {
    if x.is_nan() {
        return f.write_str("NaN");
    }
    if x.is_sign_negative() {
        f.write_str("-")?;
    }
    let a = f64::from(x.abs());
    if a.is_infinite() {
        return f.write_str("inf");
    }
    if a == 0.0 {
        return f.write_str("0");
    }
    // a = m · 10^e with m in [1e6, 1e7): 7 significant digits.
    let mut e: i32 = 0;
    let mut m = a;
    while m >= 1e7 {
        m /= 10.0;
        e += 1;
    }
    while m < 1e6 {
        m *= 10.0;
        e -= 1;
    }
    let mut digits = (m + 0.5) as u64;
    if digits >= 10_000_000 {
        digits /= 10;
        e += 1;
    }
    // Drop trailing zeros.
    let mut n = 7;
    while n > 1 && digits.is_multiple_of(10) {
        digits /= 10;
        n -= 1;
    }
    // The value is digits · 10^(e + 7 - n); the leading digit's power is e + 6.
    let lead = e + 6;
    let shift = e + 7 - n;
    if (-5..7).contains(&lead) {
        if shift >= 0 {
            write!(f, "{digits}")?;
            zeros(f, shift.unsigned_abs())
        } else {
            // `point` digits after the decimal point; `digits` has `n <= 7` of them.
            let point = shift.unsigned_abs();
            if point >= n.unsigned_abs() {
                f.write_str("0.")?;
                zeros(f, point - n.unsigned_abs())?;
                write!(f, "{digits}")
            } else {
                let scale = pow10(point);
                write!(f, "{}.", digits / scale)?;
                padded(f, digits % scale, point)
            }
        }
    } else {
        let point = n.unsigned_abs().saturating_sub(1);
        let scale = pow10(point);
        write!(f, "{}", digits / scale)?;
        if point > 0 {
            f.write_str(".")?;
            padded(f, digits % scale, point)?;
        }
        write!(f, "e{lead}")
    }
}

/// `10^k` for `k < 7` (`1` otherwise: never zero, so dividing by it cannot fail).
fn pow10(k: u32) -> u64 {
    const POW10: [u64; 7] = [1, 10, 100, 1_000, 10_000, 100_000, 1_000_000];
    POW10.get(k as usize).copied().unwrap_or(1)
}

/// Writes `k` zeros.
fn zeros(f: &mut fmt::Formatter<'_>, k: u32) -> fmt::Result {
    for _ in 0..k {
        f.write_str("0")?;
    }
    Ok(())
}

/// Writes `v` with leading zeros to `width` digits.
fn padded(f: &mut fmt::Formatter<'_>, v: u64, width: u32) -> fmt::Result {
    let mut len = 1;
    let mut rest = v / 10;
    while rest > 0 {
        len += 1;
        rest /= 10;
    }
    zeros(f, width.saturating_sub(len))?;
    write!(f, "{v}")
}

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

#[cfg(test)]
mod tests {
    extern crate std;
    use std::string::ToString;

    use super::{Error, Param};

    fn show(x: f32) -> std::string::String {
        Error::OutOfRange {
            param: Param::new("p"),
            value: x,
            min: 0.0,
            max: 128.0,
        }
        .to_string()
        .trim_start_matches("p is ")
        .trim_end_matches(", outside [0, 128]")
        .to_string()
    }

    #[test]
    fn floats_are_written_like_display_does() {
        for (x, s) in [
            (128.0, "128"),
            (0.5, "0.5"),
            (-1.0, "-1"),
            (130.25, "130.25"),
            (1e-6, "1e-6"),
            (-0.001, "-0.001"),
            (1.5e-5, "0.000015"),
            (f32::MAX, "3.402823e38"),
            (f32::NAN, "NaN"),
            (f32::NEG_INFINITY, "-inf"),
            (0.1, "0.1"),
            (1234567.0, "1234567"),
            (12345678.0, "1.234568e7"),
            (-0.0, "-0"),
        ] {
            assert_eq!(show(x), s, "{x}");
        }
        // Seven significant digits read back within half a unit of the seventh.
        for x in [0.1f32, 0.2, 1.0 / 3.0, 2.0f32.sqrt(), 9.999_999e-9, 6.02e23] {
            let back: f32 = show(x).parse().unwrap();
            assert!((back - x).abs() <= x.abs() * 6e-7, "{x} -> {}", show(x));
        }
    }
}

//! The checks every validating function shares: a parameter finite, in its range, non-negative,
//! a direction that can be normalized, slices of the same length. Each returns the [`Error`]
//! that names what is wrong.

use super::error::{Error, Param};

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
    super::geometry::normalize_robust(v).ok_or(Error::ZeroVector(p))
}

/// `Ok` if `found == expected`, else [`Error::LengthMismatch`] naming `slice`: an output's
/// length against the input's.
pub(crate) fn expect_len(expected: usize, slice: &'static str, found: usize) -> Result<(), Error> {
    if found == expected {
        Ok(())
    } else {
        Err(Error::LengthMismatch {
            slice,
            expected,
            found,
        })
    }
}

/// The length the named slices share: the one most of them have (the first slice's on a tie),
/// or [`Error::LengthMismatch`] naming the first slice that differs from it. The one length
/// check of the crate: a slice is blamed only when the others outvote it.
pub(crate) fn same_length(slices: &[(&'static str, usize)]) -> Result<usize, Error> {
    let votes = |len: usize| slices.iter().filter(|s| s.1 == len).count();
    let mut best = slices.first().map_or(0, |s| s.1);
    for &(_, len) in slices {
        if votes(len) > votes(best) {
            best = len;
        }
    }
    match slices.iter().find(|s| s.1 != best) {
        Some(&(slice, found)) => Err(Error::LengthMismatch {
            slice,
            expected: best,
            found,
        }),
        None => Ok(best),
    }
}

/// The names of an entry point's three output slices `out`, for [`Error::LengthMismatch`].
pub(crate) const OUT: [&str; 3] = ["out[0]", "out[1]", "out[2]"];

/// Checks that the three output slices `out` have the points' length `n`, each named by `names`.
pub(crate) fn check_out(
    out: &[&mut [f32]; 3],
    names: [&'static str; 3],
    n: usize,
) -> Result<(), Error> {
    for (s, slice) in out.iter().zip(names) {
        expect_len(n, slice, s.len())?;
    }
    Ok(())
}

/// `s[from..from + w]`, or as much of it as there is (empty past the end): a window that
/// cannot panic, for the loops that read a checked input's rows or tails.
#[inline(always)]
pub(crate) fn span<T>(s: &[T], from: usize, w: usize) -> &[T] {
    let s = s.get(from..).unwrap_or(&[]);
    s.get(..w).unwrap_or(s)
}

//! [`Exponent`]: a shininess or spot exponent classified once for [`crate::Lane::pow`], and the
//! largest one the crate accepts ([`MAX_EXPONENT`]). Plain scalar data, below the lane types
//! that take it.

/// The largest shininess and spot exponent [`crate::Material::validate`] and
/// [`crate::Scene::validate`] accept: `4096` (OpenGL's range is `[0, 128]`; engines with glossier
/// "specular power" scales go higher).
///
/// Integers up to 128 take the squaring path; everything above takes the polynomial, whose
/// relative error `(8 + 5·|n·log2 x|)` ulp depends on `y = n·log2 x`, not on `n`: within
/// `2⁻¹⁶` for `|y| <= 49`, below `2⁻⁶⁴` absolute up to the flush at `|y| = 64`, so the batch
/// bound holds at any exponent up to this cap (`tests/pow.rs`, `tests/batch.rs` check it up to here).
pub const MAX_EXPONENT: f32 = 4096.0;

/// A shininess (or spot) exponent, classified once for [`Lane::pow`](crate::Lane::pow).
///
/// `n` is an integer in `0..=128`: squaring; anything else: `exp2`/`log2` polynomials.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exponent {
    value: f32,
    integer: Option<u8>,
    /// `2^(-64/n)` for an integer `n > 0` (else `0`: the squaring path alone reads it): bases
    /// below it have `x^n < 2⁻⁶⁴` and are flushed to 0 before squaring, so no intermediate
    /// leaves the normal range.
    floor: f32,
    /// `2^(-128/n)`: the same for [`pow_sq`](crate::pow::pow_sq)'s squared base.
    floor_sq: f32,
}

impl Exponent {
    /// The exponent 0.
    pub const ZERO: Exponent = Exponent {
        value: 0.0,
        integer: Some(0),
        floor: 0.0,
        floor_sq: 0.0,
    };

    /// Classifies `n` (any `f32`; the crate validates `n` in `[0, 128]` before it gets here).
    /// An exponent below `2⁻¹²⁶` counts as `0` (so `x^n = 1`, also at `x = 0`): `n/2` would
    /// otherwise round to zero in one path and not in another.
    #[inline]
    #[must_use]
    pub fn new(n: f32) -> Self {
        let n = if n.abs() < f32::MIN_POSITIVE { 0.0 } else { n };
        let integer = if (0.0..=128.0).contains(&n) && n == (n as u8) as f32 {
            Some(n as u8)
        } else {
            None
        };
        // Only the squaring path flushes (the polynomial has a floor of its own), so only an
        // integer exponent needs the floors; the scalar reference, which prepares an exponent
        // at every `shade_point` call, never reads them.
        let (floor, floor_sq) = match integer {
            Some(k) if k > 0 => (two_to_minus(64, k), two_to_minus(128, k)),
            _ => (0.0, 0.0),
        };
        Exponent {
            value: n,
            integer,
            floor,
            floor_sq,
        }
    }

    /// The exponent `n`.
    #[inline]
    #[must_use]
    pub fn value(&self) -> f32 {
        self.value
    }

    /// `n / 2`, the exponent of [`pow_sq`](crate::pow::pow_sq)'s base.
    #[inline]
    #[must_use]
    pub fn half(&self) -> f32 {
        self.value * 0.5
    }

    /// `Some(n)` where `n` is an integer in `0..=128` (the squaring path).
    #[inline]
    #[must_use]
    pub fn integer(&self) -> Option<u8> {
        self.integer
    }
}

/// `2^(-m/k)` for `k` in `1..=128`, as `libm::powf(2.0, -(m as f32) / k as f32)` gives it: an
/// exponent's flush floor. Where `k` divides `m` and the power is a normal number, its bits
/// directly (the power of two `powf` returns exactly, `tests` below check every `k`), so the
/// usual shininess (a power of two) costs no `powf`; `powf` otherwise. (`powf`, not `exp2f`:
/// the scalar path links `powf` anyway, 8 KiB budget on a Cortex-M4 for `shade_point`,
/// `ci/nopanic.sh`.)
fn two_to_minus(m: u32, k: u8) -> f32 {
    let k = u32::from(k);
    if k != 0 && m.is_multiple_of(k) && m / k <= 126 {
        f32::from_bits((127 - m / k) << 23)
    } else {
        libm::powf(2.0, -(m as f32) / k as f32)
    }
}

impl Exponent {
    /// `2^(-64/n)` (`0` for `n = 0`): the squaring path's flush floor (`crate::pow`).
    #[inline(always)]
    pub(crate) fn floor(&self) -> f32 {
        self.floor
    }

    /// `2^(-128/n)`: the flush floor of `pow_sq`'s squared base.
    #[inline(always)]
    pub(crate) fn floor_sq(&self) -> f32 {
        self.floor_sq
    }
}

#[cfg(test)]
mod tests {
    use super::Exponent;

    /// The floors are `powf`'s, bit for bit, for every integer exponent, with or without the
    /// shortcut for powers of two; the polynomial path has none.
    #[test]
    fn floors_are_powf_s() {
        for k in 1..=128_u8 {
            let n = f32::from(k);
            let e = Exponent::new(n);
            assert_eq!(
                e.floor().to_bits(),
                libm::powf(2.0, -64.0 / n).to_bits(),
                "n = {n}"
            );
            assert_eq!(
                e.floor_sq().to_bits(),
                libm::powf(2.0, -128.0 / n).to_bits(),
                "n = {n}"
            );
        }
        assert_eq!(Exponent::new(0.0).floor(), 0.0);
        assert_eq!(Exponent::new(32.5).floor_sq(), 0.0);
    }
}

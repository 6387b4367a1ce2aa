//! [`Single`]: one `f32` lane computed the way the SIMD lane types compute, the lanes of
//! [`crate::batch::shade`] on targets without SIMD.

use core::ops::{Add, Div, Mul, Neg, Sub};

use super::exponent::Exponent;
use super::lane::{Lane, sealed};

/// One `f32` lane with the SIMD lane types' `pow` and flush: the lane type of
/// [`crate::batch::shade`] (and of every dispatched entry point) on targets without SIMD
/// ([`crate::lanes::Widest`]: a Cortex-M4F, RISC-V without V, wasm32 without `simd128`).
///
/// `f32` is the scalar reference: its `pow` is `libm::powf` and it flushes nothing, so
/// [`crate::shade_point`] and `batch::shade_lanes::<f32>` give the same bits on every target.
/// `Single` is the fast path of those targets: `x^n` is [`crate::pow::pow`] (for an integer
/// `n`, at most 7 squarings and 7 products instead of `libm::powf`'s 160 instructions on a
/// Cortex-M4F; for other `n`, the polynomial), and a tiny weight is flushed as the SIMD kernels
/// flush it. Every other operation is `f32`'s, so the geometry is the reference's bit for bit
/// (the crate's contract for every lane type), and the results are the SIMD lanes' (each
/// lane of `wide::f32x4` computes exactly this, bit for bit, with integer exponents on every
/// target, and with any exponent where `wide`'s `mul_add` does not fuse), within
/// [`crate::pow`]'s bound of the reference.
///
/// ```
/// use phong::lanes::Single;
/// use phong::{Exponent, Lane};
///
/// let x = Single(0.9);
/// // Squaring for an integer exponent: 0.9^32 within (2·32 - 1)·2⁻²⁴ (the bound of `pow`).
/// let y = x.pow(&Exponent::new(32.0)).0;
/// let want = 0.9_f64.powi(32);
/// assert!((f64::from(y) - want).abs() <= want * 63.0 * 2f64.powi(-24));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd)]
#[repr(transparent)]
pub struct Single(pub f32);

impl From<f32> for Single {
    #[inline(always)]
    fn from(x: f32) -> Self {
        Single(x)
    }
}

impl From<Single> for f32 {
    #[inline(always)]
    fn from(x: Single) -> Self {
        x.0
    }
}

/// `Single`'s arithmetic operators: `f32`'s.
macro_rules! single_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl $tr for Single {
            type Output = Single;
            #[inline(always)]
            fn $f(self, o: Single) -> Single {
                Single(self.0 $op o.0)
            }
        }
    };
}
single_op!(Add, add, +);
single_op!(Sub, sub, -);
single_op!(Mul, mul, *);
single_op!(Div, div, /);

impl Neg for Single {
    type Output = Single;
    #[inline(always)]
    fn neg(self) -> Single {
        Single(-self.0)
    }
}

impl sealed::Sealed for Single {
    #[inline(always)]
    fn poly_mul_add(self, b: Self, c: Self) -> Self {
        // Unfused, as `f32`'s, and as `wide`'s `mul_add` on a target without a fused one.
        Single(self.0 * b.0 + c.0)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Single(<f32 as sealed::Sealed>::abs(self.0))
    }
    // `flush_weight`, `FLUSHES` and `pow_sq_zero_below`: the SIMD lanes' (the trait's defaults).
    #[inline(always)]
    fn load_full(src: &[f32], at: usize) -> Self {
        Single(<f32 as sealed::Sealed>::load_full(src, at))
    }
    #[inline(always)]
    fn store_full(self, dst: &mut [f32], at: usize) {
        <f32 as sealed::Sealed>::store_full(self.0, dst, at);
    }
    #[inline(always)]
    fn or(a: bool, b: bool) -> bool {
        a | b
    }
    #[inline(always)]
    fn mask_bits(m: bool) -> u32 {
        u32::from(m)
    }
    #[inline(always)]
    fn low_bytes(self, dst: &mut [u8]) {
        <f32 as sealed::Sealed>::low_bytes(self.0, dst);
    }
    #[inline(always)]
    fn split_exponent_normal(self) -> (Self, Self) {
        let (t, e) = <f32 as sealed::Sealed>::split_exponent_normal(self.0);
        (Single(t), Single(e))
    }
    #[inline(always)]
    fn half_exp2_from_shifted(self) -> Self {
        Single(<f32 as sealed::Sealed>::half_exp2_from_shifted(self.0))
    }
    #[inline(always)]
    fn pow_lanes(self, n: Self) -> Self {
        pow_lanes(self, n)
    }
}

impl Lane for Single {
    type Mask = bool;
    const LANES: usize = 1;

    #[inline(always)]
    fn splat(x: f32) -> Self {
        Single(x)
    }
    #[inline(always)]
    fn load(src: &[f32]) -> Self {
        Single(<f32 as Lane>::load(src))
    }
    #[inline(always)]
    fn store(self, dst: &mut [f32]) {
        <f32 as Lane>::store(self.0, dst);
    }
    #[inline(always)]
    fn lane(self, i: usize) -> f32 {
        <f32 as Lane>::lane(self.0, i)
    }
    #[inline(always)]
    fn mul_add(self, b: Self, c: Self) -> Self {
        Single(<f32 as Lane>::mul_add(self.0, b.0, c.0))
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        Single(<f32 as Lane>::max(self.0, o.0))
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        Single(<f32 as Lane>::min(self.0, o.0))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Single(<f32 as Lane>::sqrt(self.0))
    }
    #[inline(always)]
    fn gt(self, o: Self) -> bool {
        self.0 > o.0
    }
    #[inline(always)]
    fn ge(self, o: Self) -> bool {
        self.0 >= o.0
    }
    #[inline(always)]
    fn eq(self, o: Self) -> bool {
        self.0 == o.0
    }
    #[inline(always)]
    fn select(m: bool, t: Self, f: Self) -> Self {
        if m { t } else { f }
    }
    #[inline(always)]
    fn and(a: bool, b: bool) -> bool {
        a & b
    }
    #[inline(always)]
    fn not(m: bool) -> bool {
        !m
    }
    #[inline(always)]
    fn any(m: bool) -> bool {
        m
    }
    #[inline(always)]
    fn pow(self, n: &Exponent) -> Self {
        pow(self, n)
    }
    #[inline(always)]
    fn pow_sq(self, n: &Exponent) -> Self {
        pow_sq(self, n)
    }
}

// The `pow`s out of line: one copy each, called from every term that raises a cosine (a
// Cortex-M4F's code size, as `terms::clamp01` does for the one-lane clamp; the same bits).

/// [`crate::pow::pow`] on one lane, out of line.
#[inline(never)]
fn pow(x: Single, n: &Exponent) -> Single {
    super::pow::pow(x, n)
}

/// [`crate::pow::pow_sq`] on one lane, out of line.
#[inline(never)]
fn pow_sq(y: Single, n: &Exponent) -> Single {
    super::pow::pow_sq(y, n)
}

/// [`crate::pow::pow_lanes`] on one lane, out of line.
#[inline(never)]
fn pow_lanes(x: Single, n: Single) -> Single {
    super::pow::pow_lanes(x, n)
}

#[cfg(test)]
mod tests {
    use super::Single;
    use crate::lanes::lane::sealed::Sealed;
    use crate::lanes::{Exponent, Lane};

    /// Each operation is one lane of `wide::f32x4`'s, bit for bit, over values that reach the
    /// flush, the squaring path's floor, subnormals, zeros and both `pow` paths (`f32x4`'s
    /// `mul_add` is unfused in builds without FMA, the default; integer exponents everywhere).
    #[test]
    fn single_is_one_lane_of_f32x4() {
        use wide::f32x4;
        let xs = [
            0.0, -0.0, 1e-40, 1e-20, 2.3e-10, 0.01, 0.065, 0.5, 0.7070497, 0.9, 1.0, 1.5, 7.0,
        ];
        let fused = cfg!(any(target_feature = "fma", target_arch = "aarch64"));
        for n in [
            0.0_f32, 1.0, 2.0, 3.0, 5.0, 32.0, 64.0, 100.0, 128.0, 32.5, 0.4, 1000.0,
        ] {
            let e = Exponent::new(n);
            let integer = e.integer().is_some();
            for &x in &xs {
                let (s, v) = (Single(x), f32x4::splat(x));
                let pairs = [
                    (s.pow(&e).0, v.pow(&e).lane(0), integer || !fused),
                    (s.pow_sq(&e).0, v.pow_sq(&e).lane(0), integer || !fused),
                    (s.flush_weight().0, v.flush_weight().lane(0), true),
                    (
                        s.pow_lanes(Single(n)).0,
                        v.pow_lanes(f32x4::splat(n)).lane(0),
                        !fused,
                    ),
                ];
                for (k, (a, b, exact)) in pairs.into_iter().enumerate() {
                    if exact {
                        assert_eq!(a.to_bits(), b.to_bits(), "op {k}: x = {x:e}, n = {n}");
                    }
                }
                assert_eq!(
                    <Single as Sealed>::pow_sq_zero_below(&e).to_bits(),
                    <f32x4 as Sealed>::pow_sq_zero_below(&e).to_bits()
                );
            }
        }
        const { assert!(<Single as Sealed>::FLUSHES) };
        // `encode`'s scalar `c^(1/2.4)` is the reference's alone: `Single` takes the lanes' form.
        const { assert!(!<Single as Sealed>::REFERENCE && <f32 as Sealed>::REFERENCE) };
        const { assert!(!<f32x4 as Sealed>::REFERENCE) };
    }
}

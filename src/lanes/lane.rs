//! The [`Lane`] trait: the few operations the model needs, and its crate-private part
//! ([`sealed::Sealed`]: the kernels' loads and stores, the exponent split of the `pow` polynomial,
//! the subnormal flush).
//!
//! The module docs of [`crate::lanes`] say why every lane type computes bit-identical geometry.

use core::fmt::Debug;
use core::ops::{Add, Div, Mul, Neg, Sub};

use super::exponent::Exponent;

pub(crate) mod sealed {
    use super::TINY_WEIGHT;

    /// The crate-private part of [`super::Lane`]: not nameable outside the crate, so its methods
    /// are no part of the public API.
    pub trait Sealed: Copy {
        /// `self * b + c` for the `pow` polynomials' Horner steps alone ([`crate::pow`]): `wide`'s
        /// `mul_add` for the SIMD types (one rounding where the target has a fused multiply-add
        /// that `wide` uses, two elsewhere), always unfused (`self * b + c`, two roundings) for
        /// `f32`. The only operation in the crate whose rounding depends on the target.
        fn poly_mul_add(self, b: Self, c: Self) -> Self;

        /// `|self|` lane-wise, by clearing the sign bit (NaN stays NaN): for [`Self::flush_weight`].
        fn abs(self) -> Self;

        /// The SIMD kernels' flush of a tiny weight: `0` where `|self| < 2⁻³²`
        /// (`TINY_WEIGHT`), `self` elsewhere (NaN kept), for the SIMD types; the
        /// identity for `f32` (which overrides it), so the scalar reference is untouched. A weight
        /// (attenuation, spot factor, their product) that is either 0 or at least `2⁻³²` keeps
        /// every product the kernels form with it in the normal range (see the subnormal notes of
        /// `crate::pow`).
        #[inline(always)]
        fn flush_weight(self) -> Self
        where
            Self: super::Lane,
        {
            let tiny = Self::splat(TINY_WEIGHT).gt(self.abs());
            Self::select(tiny, Self::splat(0.0), self)
        }

        /// Lanes from `src[at..at + LANES]`, or all zeros if that is out of range: the load of a
        /// full lane group, with no partial path.
        fn load_full(src: &[f32], at: usize) -> Self;

        /// Writes the lanes to `dst[at..at + LANES]`, or nothing if that is out of range.
        fn store_full(self, dst: &mut [f32], at: usize);

        /// [`super::Lane::load`] from `src[at..]` (zeros past its end, all zeros for `at` past it).
        #[inline(always)]
        fn load_at(src: &[f32], at: usize) -> Self
        where
            Self: super::Lane,
        {
            Self::load(src.get(at..).unwrap_or(&[]))
        }

        /// [`super::Lane::store`] into `dst[at..]` (nothing for `at` past its end).
        #[inline(always)]
        fn store_at(self, dst: &mut [f32], at: usize)
        where
            Self: super::Lane,
        {
            self.store(dst.get_mut(at..).unwrap_or(&mut []));
        }

        /// Lane-wise `a || b`.
        fn or(
            a: <Self as super::Lane>::Mask,
            b: <Self as super::Lane>::Mask,
        ) -> <Self as super::Lane>::Mask
        where
            Self: super::Lane;

        /// Whether every lane of `m` is set.
        #[inline(always)]
        fn all(m: <Self as super::Lane>::Mask) -> bool
        where
            Self: super::Lane,
        {
            !Self::any(Self::not(m))
        }

        /// Whether `pow_sq` flushes small bases to 0 (the SIMD lanes and [`crate::lanes::Single`];
        /// not `f32`, whose `libm::powf` flushes nothing), so that the kernels test for it at all.
        const FLUSHES: bool = true;

        /// Whether this is the scalar reference's lane type, `f32` (`libm::powf`, no flush),
        /// where code that has a scalar form of its own (`crate::encode`'s `c^(1/2.4)`) takes it.
        /// The reference is the one lane type that flushes nothing, so this is `!FLUSHES`.
        const REFERENCE: bool = !Self::FLUSHES;

        /// The squared base below which [`super::Lane::pow_sq`] with the exponent `n` is
        /// exactly `+0` (`0`: no such base). The SIMD lanes' squaring path flushes bases below
        /// `Exponent::floor_sq` to 0 before it squares (`crate::pow`), so for an integer
        /// `n >= 1` any `y` below that floor gives `+0` (also for an odd `n`: `0^k · √0`); the
        /// polynomial's own flush is decided by its value, not by a threshold of `y`, and `f32`
        /// (`libm::powf`) flushes nothing: `0` for both.
        #[inline(always)]
        fn pow_sq_zero_below(n: &super::Exponent) -> f32 {
            match n.integer() {
                Some(k) if k > 0 => n.floor_sq(),
                _ => 0.0,
            }
        }

        /// The lanes of the mask `m` as bits: bit `i` set where lane `i` is.
        fn mask_bits(m: <Self as super::Lane>::Mask) -> u32
        where
            Self: super::Lane;

        /// The low byte of each lane's bits (`to_bits() as u8`) into `dst[..LANES]`, or as
        /// much of it as there is: [`crate::encode`]'s codes, narrowed on the lanes.
        fn low_bytes(self, dst: &mut [u8]);

        /// For finite `x > 0`: `(t, e)` with `x = (1 + t) · 2^e`, `1 + t` in `[√½, √2)` and `e` an
        /// integer (as `f32`); subnormal `x` included. Used by the polynomial `log2`; unspecified for
        /// zero, negative, infinite or NaN `x` (the caller masks those lanes).
        ///
        /// One definition for every lane type: a subnormal `x` (`x < 2⁻¹²⁶`) is scaled by
        /// `2²³` into the normal range, split by [`Self::split_exponent_normal`], and its
        /// exponent lowered by 23.
        #[inline(always)]
        fn split_exponent(self) -> (Self, Self)
        where
            Self: super::Lane,
        {
            let small = Self::splat(f32::MIN_POSITIVE).gt(self);
            let x = Self::select(small, self * Self::splat(super::TWO_23), self);
            let (t, e) = x.split_exponent_normal();
            let lift = Self::select(small, Self::splat(23.0), Self::splat(0.0));
            (t, e - lift)
        }

        /// `split_exponent` for normal `x` only (cheaper): a subnormal or zero `x` gives
        /// `e = -127` and some `t` in `[0, 1)`.
        fn split_exponent_normal(self) -> (Self, Self);

        /// For `self = k + 1.5·2^23` with `k` an integer in `[-126, 128]` (the rounding trick of
        /// `crate::pow`): `2^(k-1)`, a normal number for every such `k` (`2^127` at `k = 128`,
        /// so `crate::pow` reaches `2^y` for `y` just below 128 without `+∞`).
        fn half_exp2_from_shifted(self) -> Self;

        /// `self · 2^(k-1)` for `shifted = k + 1.5·2^23` as in
        /// [`Self::half_exp2_from_shifted`] (`k` the same integer, as `f32`) and `self` twice
        /// the polynomial's `2^f` (in `[√2, 2√2]`): the product with `half_exp2_from_shifted`,
        /// exact (a power of two, normal for every `k` in `[-126, 128]`).
        /// [`crate::lanes`]'s AVX-512 lanes may compute it with `vscalefps` instead.
        #[inline(always)]
        fn mul_half_exp2(self, shifted: Self, k: Self) -> Self
        where
            Self: super::Lane,
        {
            let _ = k;
            self * shifted.half_exp2_from_shifted()
        }

        /// `self^n` lane-wise with an exponent per lane (a per-point specular power), for
        /// `self >= 0` and `n` in `[0, MAX_EXPONENT]` (`0` or at least `2⁻¹²⁷`: the caller takes
        /// an exponent below `2⁻¹²⁶` as 0 before halving it): `crate::pow::pow_lanes` (the polynomial
        /// on every lane) for the SIMD types, `libm::powf` for `f32` (the scalar reference's
        /// `pow`).
        fn pow_lanes(self, n: Self) -> Self;
    }
}

/// A lane type: `f32` (one lane) or a `wide` SIMD vector of `f32` lanes.
///
/// The few operations the illumination model needs. Implemented for `f32` (the scalar
/// reference), [`crate::lanes::Single`] (one lane computed as the SIMD lanes compute),
/// [`wide::f32x4`], [`wide::f32x8`] and [`wide::f32x16`]; sealed, so the crate can add operations without breaking
/// anyone. See the module docs for why every lane type computes bit-identical geometry.
pub trait Lane:
    sealed::Sealed
    + Copy
    + Debug
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// The result of a lane-wise comparison: `bool` for `f32`, an all-ones/all-zeros lane mask
    /// for the SIMD types.
    type Mask: Copy + Debug + Send + Sync;

    /// Number of `f32` lanes.
    const LANES: usize;

    /// Every lane set to `x`.
    fn splat(x: f32) -> Self;

    /// Lanes from the first [`Self::LANES`](Lane::LANES) values of `src`; where `src` is shorter,
    /// the missing lanes are `0.0`. Never reads past `src`.
    fn load(src: &[f32]) -> Self;

    /// Writes the lanes to the first `min(LANES, dst.len())` values of `dst`. Never writes past `dst`.
    fn store(self, dst: &mut [f32]);

    /// Lane `i` (`0.0` if `i >= LANES`).
    fn lane(self, i: usize) -> f32;

    /// `self * b + c` lane-wise, **unfused**: the product is rounded, then the sum (two
    /// roundings), for every lane type on every target, with or without FMA. So the geometry is
    /// bit-identical across lane types and targets (see the module docs).
    fn mul_add(self, b: Self, c: Self) -> Self;

    /// `if self > o { self } else { o }` lane-wise (so `max(NaN, o) = o`, `max(-0, +0) = +0`).
    fn max(self, o: Self) -> Self;

    /// `if self < o { self } else { o }` lane-wise (so `min(NaN, o) = o`).
    fn min(self, o: Self) -> Self;

    /// Correctly rounded square root.
    fn sqrt(self) -> Self;

    /// Lane-wise `self > o` (false where either is NaN).
    fn gt(self, o: Self) -> Self::Mask;

    /// Lane-wise `self >= o` (false where either is NaN).
    fn ge(self, o: Self) -> Self::Mask;

    /// Lane-wise `self == o` (false where either is NaN).
    fn eq(self, o: Self) -> Self::Mask;

    /// Lane-wise `if m { t } else { f }`.
    fn select(m: Self::Mask, t: Self, f: Self) -> Self;

    /// Lane-wise `a && b`.
    fn and(a: Self::Mask, b: Self::Mask) -> Self::Mask;

    /// Lane-wise `!m`.
    fn not(m: Self::Mask) -> Self::Mask;

    /// Whether any lane of `m` is set.
    fn any(m: Self::Mask) -> bool;

    /// `x^n` lane-wise for finite `x >= 0`, with `0^0 = 1` as in IEEE `pow`.
    ///
    /// `f32` evaluates `libm::powf` (within 1 ulp; `libm`'s, also with the `std` feature, whose
    /// `powf` would call the platform's C library, which differs between targets); the SIMD types
    /// evaluate [`crate::pow::pow`], whose bound and whose behaviour outside `x >= 0` are stated
    /// there.
    fn pow(self, n: &Exponent) -> Self;

    /// `y^(n/2)` lane-wise for `y >= 0`: `x^n` given `y = x²`, so a caller that has the square
    /// of a cosine (`(N·H)² = (N·(L+V))² / |L+V|²`) needs no square root.
    ///
    /// `f32` evaluates `libm::powf(y, n/2)`; the SIMD types [`crate::pow::pow_sq`].
    fn pow_sq(self, n: &Exponent) -> Self;
}

/// `2⁻³²`: the SIMD kernels flush a light's weight (attenuation, spot factor, their product,
/// times visibility) below this to 0, so that no product they form with it is subnormal.
pub(crate) const TINY_WEIGHT: f32 = 2.328_306_4e-10;

/// `2^23`, to lift subnormals into the normal range.
pub(crate) const TWO_23: f32 = 8_388_608.0;
/// Bits of `√½` rounded down: offsetting by it puts the mantissa in `[√½, √2)`.
pub(crate) const SQRT_HALF_BITS: u32 = 0x3f35_04f3;
/// Bits of `1.5·2^23`, the shift of [`crate::pow`]'s rounding trick.
pub(crate) const SHIFT_BITS: u32 = 0x4b40_0000;

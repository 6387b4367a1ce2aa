//! The lane types: `f32` and `wide`'s `f32x4`, `f32x8`, `f32x16`, behind one trait.
//!
//! This is the only file that knows about `wide`. Everything else in the crate is written once,
//! generic over [`Lane`], so the scalar path ([`crate::shade_point`]) and every SIMD width run the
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
//! everywhere; the SIMD types use [`crate::pow`]'s polynomial, whose error bound is stated there.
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

use core::fmt::Debug;
use core::ops::{Add, Div, Mul, Neg, Sub};

use crate::pow::Exponent;

pub(crate) mod sealed {
    /// The crate-private part of [`super::Lane`]: not nameable outside the crate, so its methods
    /// are no part of the public API.
    pub trait Sealed: Copy {
        /// `self * b + c` for the `pow` polynomials' Horner steps alone ([`crate::pow`]): `wide`'s
        /// `mul_add` for the SIMD types (one rounding where the target has a fused multiply-add
        /// that `wide` uses, two elsewhere), always unfused (`self * b + c`, two roundings) for
        /// `f32`. The only operation in the crate whose rounding depends on the target.
        fn poly_mul_add(self, b: Self, c: Self) -> Self;

        /// The SIMD kernels' flush of a tiny weight: `0` where `|self| < 2⁻³²`
        /// (`TINY_WEIGHT`), `self` elsewhere (NaN kept), for the SIMD types; the
        /// identity for `f32`, so the scalar reference is untouched. A weight (attenuation, spot
        /// factor, their product) that is either 0 or at least `2⁻³²` keeps every product the
        /// kernels form with it in the normal range (see the subnormal notes of `crate::pow`).
        fn flush_weight(self) -> Self;

        /// Lanes from `src[at..at + LANES]`, or all zeros if that is out of range: the load of a
        /// full lane group, with no partial path.
        fn load_full(src: &[f32], at: usize) -> Self;

        /// Writes the lanes to `dst[at..at + LANES]`, or nothing if that is out of range.
        fn store_full(self, dst: &mut [f32], at: usize);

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

        /// For `self = k + 1.5·2^23` with `k` an integer in `[-127, 128]` (the rounding trick of
        /// `crate::pow`): `2^k`, where `k = -127` gives `0` and `k = 128` gives `+∞`.
        fn exp2_from_shifted(self) -> Self;

        /// `self^n` lane-wise with an exponent per lane (a per-point specular power), for
        /// `self >= 0` and `n` in `[0, MAX_EXPONENT]`: `crate::pow::pow_lanes` (the
        /// polynomial on every lane; provided, so every SIMD lane type has it), overridden by
        /// `f32` with `libm::powf` (the scalar reference's `pow`).
        #[inline(always)]
        fn pow_lanes(self, n: Self) -> Self
        where
            Self: super::Lane,
        {
            crate::pow::pow_lanes(self, n)
        }
    }
}

/// A lane type: `f32` (one lane) or a `wide` SIMD vector of `f32` lanes.
///
/// The few operations the illumination model needs. Implemented for `f32`, [`wide::f32x4`],
/// [`wide::f32x8`] and [`wide::f32x16`]; sealed, so the crate can add operations without breaking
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

impl sealed::Sealed for f32 {
    #[inline(always)]
    fn poly_mul_add(self, b: Self, c: Self) -> Self {
        self * b + c
    }
    #[inline(always)]
    fn flush_weight(self) -> Self {
        self
    }
    #[inline(always)]
    fn load_full(src: &[f32], at: usize) -> Self {
        src.get(at).copied().unwrap_or(0.0)
    }
    #[inline(always)]
    fn store_full(self, dst: &mut [f32], at: usize) {
        if let Some(d) = dst.get_mut(at) {
            *d = self;
        }
    }
    #[inline(always)]
    fn low_bytes(self, dst: &mut [u8]) {
        if let Some(d) = dst.first_mut() {
            *d = self.to_bits() as u8;
        }
    }
    #[inline(always)]
    fn split_exponent_normal(self) -> (Self, Self) {
        let i = self.to_bits().wrapping_sub(SQRT_HALF_BITS) as i32;
        let e = i >> 23;
        let m = f32::from_bits(self.to_bits().wrapping_sub((e << 23) as u32));
        (m - 1.0, e as f32)
    }
    #[inline(always)]
    fn exp2_from_shifted(self) -> Self {
        let k = self.to_bits().wrapping_sub(SHIFT_BITS) as i32;
        f32::from_bits(((k + 127) as u32) << 23)
    }
    #[inline(always)]
    fn pow_lanes(self, n: Self) -> Self {
        // As `Exponent::new`: an exponent below 2⁻¹²⁶ is 0.
        let n = if n.abs() < f32::MIN_POSITIVE { 0.0 } else { n };
        libm::powf(self, n)
    }
}

/// `2⁻³²`: the SIMD kernels flush a light's weight (attenuation, spot factor, their product,
/// times visibility) below this to 0, so that no product they form with it is subnormal.
pub(crate) const TINY_WEIGHT: f32 = 2.328_306_4e-10;

impl Lane for f32 {
    type Mask = bool;
    const LANES: usize = 1;

    #[inline(always)]
    fn splat(x: f32) -> Self {
        x
    }
    #[inline(always)]
    fn load(src: &[f32]) -> Self {
        src.first().copied().unwrap_or(0.0)
    }
    #[inline(always)]
    fn store(self, dst: &mut [f32]) {
        if let Some(d) = dst.first_mut() {
            *d = self;
        }
    }
    #[inline(always)]
    fn lane(self, i: usize) -> f32 {
        if i == 0 { self } else { 0.0 }
    }
    #[inline(always)]
    fn mul_add(self, b: Self, c: Self) -> Self {
        // Never fused (Rust does not contract `a * b + c`): the same two roundings on every
        // target, CPU and build. (Also no `f32::mul_add`, a libm call without FMA hardware, and
        // no detour through `wide`, whose four scalar lanes on targets without SIMD cost 2.5 KB
        // of Cortex-M4 code.)
        self * b + c
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        if self > o { self } else { o }
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        if self < o { self } else { o }
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        #[cfg(feature = "std")]
        {
            f32::sqrt(self)
        }
        #[cfg(not(feature = "std"))]
        {
            libm::sqrtf(self)
        }
    }
    #[inline(always)]
    fn gt(self, o: Self) -> bool {
        self > o
    }
    #[inline(always)]
    fn ge(self, o: Self) -> bool {
        self >= o
    }
    #[inline(always)]
    fn eq(self, o: Self) -> bool {
        self == o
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
        // `libm` also with `std`: `std`'s `powf` is the platform's, and differs between targets.
        libm::powf(self, n.value())
    }
    #[inline(always)]
    fn pow_sq(self, n: &Exponent) -> Self {
        libm::powf(self, n.half())
    }
}

/// `2^23`, to lift subnormals into the normal range.
pub(crate) const TWO_23: f32 = 8_388_608.0;
/// Bits of `√½` rounded down: offsetting by it puts the mantissa in `[√½, √2)`.
pub(crate) const SQRT_HALF_BITS: u32 = 0x3f35_04f3;
/// Bits of `1.5·2^23`, the shift of [`crate::pow`]'s rounding trick.
pub(crate) const SHIFT_BITS: u32 = 0x4b40_0000;

macro_rules! wide_lane {
    ($t:ident, $u:ident, $i:ident, $n:literal) => {
        impl sealed::Sealed for wide::$t {
            #[inline(always)]
            fn poly_mul_add(self, b: Self, c: Self) -> Self {
                wide::$t::mul_add(self, b, c)
            }
            #[inline(always)]
            fn flush_weight(self) -> Self {
                let tiny = wide::$t::splat(TINY_WEIGHT).simd_gt(wide::$t::abs(self));
                tiny.select(wide::$t::splat(0.0), self)
            }
            #[inline(always)]
            fn load_full(src: &[f32], at: usize) -> Self {
                match src.get(at..).and_then(<[f32]>::first_chunk::<$n>) {
                    Some(a) => wide::$t::from(*a),
                    None => wide::$t::splat(0.0),
                }
            }
            #[inline(always)]
            fn store_full(self, dst: &mut [f32], at: usize) {
                if let Some(d) = dst.get_mut(at..).and_then(<[f32]>::first_chunk_mut::<$n>) {
                    *d = self.to_array();
                }
            }
            #[inline(always)]
            fn low_bytes(self, dst: &mut [u8]) {
                let b = self.to_array().map(|v| v.to_bits() as u8);
                match dst.first_chunk_mut::<$n>() {
                    Some(d) => *d = b,
                    None => {
                        for (d, v) in dst.iter_mut().zip(b) {
                            *d = v;
                        }
                    }
                }
            }
            #[inline(always)]
            fn split_exponent_normal(self) -> (Self, Self) {
                let bits: wide::$i = self.to_bits().cast_signed();
                let i: wide::$i = bits - wide::$i::splat(SQRT_HALF_BITS as i32);
                let e: wide::$i = i >> 23_u32;
                let shifted: wide::$i = e << 23_u32;
                let m = wide::$t::from_bits((bits - shifted).cast_unsigned());
                (m - wide::$t::splat(1.0), e.round_float())
            }
            #[inline(always)]
            fn exp2_from_shifted(self) -> Self {
                let k: wide::$i = self.to_bits().cast_signed() - wide::$i::splat(SHIFT_BITS as i32);
                let biased: wide::$i = (k + wide::$i::splat(127)) << 23_u32;
                wide::$t::from_bits(biased.cast_unsigned())
            }
        }

        impl Lane for wide::$t {
            type Mask = wide::$t;
            const LANES: usize = $n;

            #[inline(always)]
            fn splat(x: f32) -> Self {
                wide::$t::splat(x)
            }
            #[inline(always)]
            fn load(src: &[f32]) -> Self {
                match src.first_chunk::<$n>() {
                    Some(a) => wide::$t::from(*a),
                    None => {
                        let mut a = [0.0; $n];
                        for (d, s) in a.iter_mut().zip(src) {
                            *d = *s;
                        }
                        wide::$t::from(a)
                    }
                }
            }
            #[inline(always)]
            fn store(self, dst: &mut [f32]) {
                match dst.first_chunk_mut::<$n>() {
                    Some(d) => *d = self.to_array(),
                    None => {
                        for (d, s) in dst.iter_mut().zip(self.to_array()) {
                            *d = s;
                        }
                    }
                }
            }
            #[inline(always)]
            fn lane(self, i: usize) -> f32 {
                self.as_array().get(i).copied().unwrap_or(0.0)
            }
            #[inline(always)]
            fn mul_add(self, b: Self, c: Self) -> Self {
                // Unfused, as for `f32` (`wide::$t::mul_add` fuses where the target has FMA).
                self * b + c
            }
            #[inline(always)]
            fn max(self, o: Self) -> Self {
                // `fast_max` is `maxps` on x86 (`self > o ? self : o`); elsewhere spell it out so
                // every target has the same semantics as the `f32` impl.
                #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
                {
                    wide::$t::fast_max(self, o)
                }
                #[cfg(not(any(target_arch = "x86", target_arch = "x86_64")))]
                {
                    self.simd_gt(o).select(self, o)
                }
            }
            #[inline(always)]
            fn min(self, o: Self) -> Self {
                #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
                {
                    wide::$t::fast_min(self, o)
                }
                #[cfg(not(any(target_arch = "x86", target_arch = "x86_64")))]
                {
                    self.simd_lt(o).select(self, o)
                }
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                wide::$t::sqrt(self)
            }
            #[inline(always)]
            fn gt(self, o: Self) -> Self {
                self.simd_gt(o)
            }
            #[inline(always)]
            fn ge(self, o: Self) -> Self {
                self.simd_ge(o)
            }
            #[inline(always)]
            fn eq(self, o: Self) -> Self {
                self.simd_eq(o)
            }
            #[inline(always)]
            fn select(m: Self, t: Self, f: Self) -> Self {
                m.select(t, f)
            }
            #[inline(always)]
            fn and(a: Self, b: Self) -> Self {
                a & b
            }
            #[inline(always)]
            fn not(m: Self) -> Self {
                !m
            }
            #[inline(always)]
            fn any(m: Self) -> bool {
                m.any()
            }
            #[inline(always)]
            fn pow(self, n: &Exponent) -> Self {
                crate::pow::pow(self, n)
            }
            #[inline(always)]
            fn pow_sq(self, n: &Exponent) -> Self {
                crate::pow::pow_sq(self, n)
            }
        }
    };
}

wide_lane!(f32x4, u32x4, i32x4, 4);
wide_lane!(f32x8, u32x8, i32x8, 8);
wide_lane!(f32x16, u32x16, i32x16, 16);

/// Whether the build's target has a SIMD unit that `wide` uses: SSE2 on x86, NEON on aarch64,
/// `simd128` on wasm32. Elsewhere (a Cortex-M4F, RISC-V without V, wasm32 without `simd128`)
/// `wide`'s vectors are arrays of scalars, so wider lanes only multiply the code.
pub(crate) const SIMD: bool = cfg!(any(
    all(
        any(target_arch = "x86", target_arch = "x86_64"),
        target_feature = "sse2"
    ),
    all(target_arch = "aarch64", target_feature = "neon"),
    all(target_arch = "wasm32", target_feature = "simd128"),
));

/// Whether [`crate::batch`] keeps only its general kernel (each light's kind tested at run
/// time) instead of one specialized kernel per common kind of light: with the feature
/// `compact`, and always on targets without SIMD ([`SIMD`]), where the code size matters more
/// than the tests the specialization saves. The same results either way, bit for bit.
pub(crate) const COMPACT: bool = cfg!(feature = "compact") || !SIMD;

/// The lane width [`crate::batch::shade`] uses in this build at [`crate::dispatch::Level::BASELINE`]
/// (on x86_64 with `std` it may run a wider instruction set: [`crate::dispatch`]), chosen by
/// measurement from the target features the crate is compiled with (`BENCHMARKS.md`): `f32x16` on x86 with SSE2
/// (one AVX-512 register, two AVX ones or four SSE ones: on the machines measured, the widest
/// was the fastest with every instruction set).
#[cfg(all(
    any(target_arch = "x86", target_arch = "x86_64"),
    target_feature = "sse2"
))]
pub type Widest = wide::f32x16;

/// The lane width [`crate::batch::shade`] uses in this build: `f32x4` on aarch64 with NEON and
/// on wasm32 with `simd128` (both 128 bits wide).
#[cfg(any(
    all(target_arch = "aarch64", target_feature = "neon"),
    all(target_arch = "wasm32", target_feature = "simd128"),
))]
pub type Widest = wide::f32x4;

/// The lane width [`crate::batch::shade`] uses in this build: `f32` on targets without a SIMD
/// unit (`wide` would spell every vector operation as scalar copies, for more code and no
/// speed). Then `batch::shade` is bit-identical to [`crate::shade_point`].
#[cfg(not(any(
    all(
        any(target_arch = "x86", target_arch = "x86_64"),
        target_feature = "sse2"
    ),
    all(target_arch = "aarch64", target_feature = "neon"),
    all(target_arch = "wasm32", target_feature = "simd128"),
)))]
pub type Widest = f32;

/// The kernel lane type of [`crate::batch::shade`].
pub(crate) type Fast = Widest;

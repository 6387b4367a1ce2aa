//! The lane types of the run-time dispatched kernels on x86_64 ([`crate::dispatch`]): 16 `f32`
//! lanes as one AVX-512 register ([`Z16`]) or two AVX registers ([`Y16`]), through
//! `core::arch`.
//!
//! `wide` picks its instructions by `cfg` when the crate is compiled, so inlined into a
//! `#[target_feature]` function it still emits the baseline's SSE2. These two types are the
//! same operations spelled with the wider instructions; the kernels are the same generic code
//! as for every other lane type, compiled once more for each (`super::run`'s `avx512_body` and
//! `avx2_body`).
//!
//! Every operation is the IEEE-754 operation of the `f32` and `wide` lanes (`maxps`/`minps`
//! semantics for `max`/`min`, ordered quiet comparisons, selects, the same exponent-bit
//! arithmetic), so the geometry is bit-identical to theirs; only [`Sealed::poly_mul_add`], the
//! `pow` polynomial's Horner step, is fused (`vfmadd`), as `wide`'s is in a build with FMA.
//! `Y16`'s `select` is `blendv`, which reads only the sign bit of each mask lane: its masks are
//! always all ones or all zeros (comparisons and their `and`/`not`), so that is the bitwise
//! select.
//!
//! # Safety
//! The only `unsafe` code of the crate is here and in the calls of the `#[target_feature]`
//! functions of `super::run`. Each `unsafe` block below holds intrinsics (or unaligned loads and
//! stores through a pointer to a whole `[f32; 16]` or to its halves, in bounds by their types)
//! of the instruction sets its comment names. They need: AVX-512 F (and DQ for `xorps` on
//! `zmm`) for [`Z16`]; AVX, AVX2 (the integer lanes and `vpshufb`) and FMA (the polynomial's
//! `vfmadd`) for [`Y16`]; SSE2 for the 16-byte stores of both. Both types are private to the
//! crate and made in one place each, as the lane type of the function compiled with those
//! features and every feature rustc implies from them (`avx512_body`, `avx2_body`: the list is
//! [`crate::dispatch::Isa::target_features`]), which runs only after a
//! [`crate::dispatch::Level`] of that instruction set was found (the CPU has every feature of
//! the list: `Level`'s contract, which `Level::detect` checks feature by feature). No value of
//! either type exists anywhere else, so no intrinsic here runs on a CPU without its
//! instructions.
//!
//! What checks it: `tests/dispatch.rs` asks rustc that the feature list is closed under its
//! implications; `super::run`'s tests compare every operation of both types with `wide`'s
//! `f32x16`, lane by lane, on IEEE edge values; and Miri (`ci/miri.sh`, built with AVX2 and FMA)
//! runs those tests over [`Y16`], checking its loads, stores and casts. Miri does not run
//! [`Z16`]: it lacks three of the LLVM intrinsics it uses (`llvm.x86.avx512.max.ps.512`,
//! `min.ps.512` and `mask.cmp.ps.512`, behind `_mm512_max_ps`, `_mm512_min_ps` and
//! `_mm512_cmp_ps_mask`; the others are generic SIMD operations Miri implements). For `Z16` the
//! argument rests on the types (its loads and stores take whole `[f32; 16]` arrays; its masks
//! are `u16` bit sets) and on the same lane-by-lane tests, the levels' agreement in
//! `tests/dispatch.rs` and the `levels` fuzz target, run natively on AVX-512 hardware.

#![allow(unsafe_code)]

use core::arch::x86_64::*;
use core::ops::{Add, Div, Mul, Neg, Sub};

use super::lane::sealed::Sealed;
use super::lane::{Lane, SHIFT_BITS, SQRT_HALF_BITS};
use super::simd::{Array, simd_common};

/// 16 lanes in one AVX-512 register.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Z16(__m512);

/// 16 lanes in two AVX registers.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Y16([__m256; 2]);

/// An AVX2 lane mask: all ones or all zeros per lane, as `wide`'s.
#[derive(Clone, Copy, Debug)]
pub(crate) struct M16([__m256; 2]);

/// The 16 bytes of `b` into `dst[..16]`, or as many as it holds.
#[inline(always)]
fn store_bytes(b: __m128i, dst: &mut [u8]) {
    match dst.first_chunk_mut::<16>() {
        // SAFETY: writes the 16 bytes of `d`; SSE2 (every x86_64).
        Some(d) => unsafe { _mm_storeu_si128(d.as_mut_ptr().cast(), b) },
        None => {
            let mut a = [0u8; 16];
            // SAFETY: writes the 16 bytes of `a`; SSE2.
            unsafe { _mm_storeu_si128(a.as_mut_ptr().cast(), b) };
            for (d, s) in dst.iter_mut().zip(a) {
                *d = s;
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// AVX-512

impl Array<16> for Z16 {
    #[inline(always)]
    fn from_array(a: &[f32; 16]) -> Self {
        // SAFETY: reads the 16 floats of `a`; AVX-512 F (module docs).
        Z16(unsafe { _mm512_loadu_ps(a.as_ptr()) })
    }
    #[inline(always)]
    fn write_array(self, d: &mut [f32; 16]) {
        // SAFETY: writes the 16 floats of `d`; AVX-512 F (module docs).
        unsafe { _mm512_storeu_ps(d.as_mut_ptr(), self.0) };
    }
}

impl Z16 {
    #[inline(always)]
    fn bits(self) -> __m512i {
        // SAFETY: AVX-512 F (module docs).
        unsafe { _mm512_castps_si512(self.0) }
    }
    #[inline(always)]
    fn from_bits(i: __m512i) -> Self {
        // SAFETY: AVX-512 F (module docs).
        Z16(unsafe { _mm512_castsi512_ps(i) })
    }
}

/// `a - b`, `a + b`, `a << 23`, `a >> 23` (arithmetic) on 16 `i32` lanes; AVX-512 F.
#[inline(always)]
fn z_sub_i(a: __m512i, b: i32) -> __m512i {
    // SAFETY: AVX-512 F (module docs).
    unsafe { _mm512_sub_epi32(a, _mm512_set1_epi32(b)) }
}
#[inline(always)]
fn z_add_i(a: __m512i, b: i32) -> __m512i {
    // SAFETY: AVX-512 F (module docs).
    unsafe { _mm512_add_epi32(a, _mm512_set1_epi32(b)) }
}
#[inline(always)]
fn z_shl23(a: __m512i) -> __m512i {
    // SAFETY: AVX-512 F (module docs).
    unsafe { _mm512_slli_epi32::<23>(a) }
}
#[inline(always)]
fn z_sar23(a: __m512i) -> __m512i {
    // SAFETY: AVX-512 F (module docs).
    unsafe { _mm512_srai_epi32::<23>(a) }
}
#[inline(always)]
fn z_i2f(a: __m512i) -> Z16 {
    // SAFETY: AVX-512 F (module docs).
    Z16(unsafe { _mm512_cvtepi32_ps(a) })
}

/// Whether [`Z16`] splits exponents (`pow`'s `log2`) with `vgetexpps`/`vgetmantps` and scales by
/// `2^k` with `vscalefps` (`--cfg phong_avx512_exp`), instead of the integer arithmetic on the
/// bits that every other lane type does. The same bits either way for normal inputs (`tests`
/// below, over whole binades and every exponent), so a benchmark can compare the two builds.
const AVX512_EXP: bool = cfg!(phong_avx512_exp);

/// `split_exponent_normal` on the bits: `e = (bits - bits(√½)) >> 23`, `m = bits - (e << 23)`,
/// so `m` in `[√½, √2)`.
#[inline(always)]
fn z_split_int(x: Z16) -> (Z16, Z16) {
    let bits = x.bits();
    let e = z_sar23(z_sub_i(bits, SQRT_HALF_BITS.cast_signed()));
    // SAFETY: AVX-512 F (module docs).
    let m = Z16::from_bits(unsafe { _mm512_sub_epi32(bits, z_shl23(e)) });
    (m - Z16::splat(1.0), z_i2f(e))
}

/// `split_exponent_normal` by `vgetmantps` (`1.M` in `[1, 2)`) and `vgetexpps` (`E`, exactly),
/// halved and raised by one where `1.M >= √2` (the bits of `√½`'s mantissa as `z_split_int`
/// compares them): the same `m`, `e` for every normal `x`, so the same `t = m - 1` (`m - 1`
/// and `m/2 - 1` are exact: `m/2` is, and so is its difference with 1, Sterbenz). A zero or
/// subnormal `x` gives its own exponent (`-∞` for 0), which the callers flush as they do
/// `z_split_int`'s `-127`.
#[inline(always)]
fn z_split_getexp(x: Z16) -> (Z16, Z16) {
    // SAFETY: AVX-512 F (module docs).
    unsafe {
        let m = _mm512_getmant_ps::<_MM_MANT_NORM_1_2, _MM_MANT_SIGN_SRC>(x.0);
        let e = _mm512_getexp_ps(x.0);
        let top = _mm512_set1_ps(f32::from_bits(SQRT_HALF_BITS + (1 << 23)));
        let high = _mm512_cmp_ps_mask::<_CMP_GE_OQ>(m, top);
        let m = _mm512_mask_mul_ps(m, high, m, _mm512_set1_ps(0.5));
        let e = _mm512_mask_add_ps(e, high, e, _mm512_set1_ps(1.0));
        (Z16(_mm512_sub_ps(m, _mm512_set1_ps(1.0))), Z16(e))
    }
}

/// `q · 2^k` by `vscalefps` (exact wherever the product is normal, as the multiplication by
/// the power of two is), for `k` an integer in `[-66, 127]` (`crate::pow`'s `k - 1`).
#[inline(always)]
fn z_scalef(q: Z16, k: Z16) -> Z16 {
    // SAFETY: AVX-512 F (module docs).
    Z16(unsafe { _mm512_scalef_ps(q.0, k.0) })
}

/// `+ - * /` and unary `-` for the lane type `$t`: each operator's intrinsic applied to the
/// operands by the macro `$lift!(a, b, intrinsic)` (negation: `xor` with `-0.0`, which flips the
/// sign bit alone).
macro_rules! arithmetic {
    ($t:ident, $lift:ident, Neg $xor:ident, $($tr:ident $m:ident $intr:ident),*) => {
        $(
            impl $tr for $t {
                type Output = Self;
                #[inline(always)]
                fn $m(self, o: Self) -> Self {
                    $lift!(self, o, $intr)
                }
            }
        )*

        impl Neg for $t {
            type Output = Self;
            #[inline(always)]
            fn neg(self) -> Self {
                $lift!(self, <$t as Lane>::splat(-0.0), $xor)
            }
        }
    };
}

/// `f(a, b)` on one AVX-512 register.
macro_rules! z_lift {
    ($a:expr, $b:expr, $f:ident) => {
        // SAFETY: AVX-512 F, and DQ for `xorps` (module docs).
        Z16(unsafe { $f($a.0, $b.0) })
    };
}

// (`xorps` on `zmm` is AVX-512 DQ.)
arithmetic!(
    Z16, z_lift, Neg _mm512_xor_ps,
    Add add _mm512_add_ps, Sub sub _mm512_sub_ps, Mul mul _mm512_mul_ps, Div div _mm512_div_ps
);

impl Sealed for Z16 {
    #[inline(always)]
    fn poly_mul_add(self, b: Self, c: Self) -> Self {
        // SAFETY: AVX-512 F (module docs).
        Z16(unsafe { _mm512_fmadd_ps(self.0, b.0, c.0) })
    }
    #[inline(always)]
    fn abs(self) -> Self {
        // SAFETY: AVX-512 F (module docs).
        Z16(unsafe { _mm512_abs_ps(self.0) })
    }
    simd_common!(sealed, 16);
    #[inline(always)]
    fn or(a: __mmask16, b: __mmask16) -> __mmask16 {
        a | b
    }
    #[inline(always)]
    fn mask_bits(m: __mmask16) -> u32 {
        u32::from(m)
    }
    #[inline(always)]
    fn low_bytes(self, dst: &mut [u8]) {
        // `vpmovdb`: each lane truncated to its low byte. SAFETY: AVX-512 F (module docs).
        store_bytes(unsafe { _mm512_cvtepi32_epi8(self.bits()) }, dst);
    }
    #[inline(always)]
    fn split_exponent_normal(self) -> (Self, Self) {
        if AVX512_EXP {
            z_split_getexp(self)
        } else {
            z_split_int(self)
        }
    }
    #[inline(always)]
    fn half_exp2_from_shifted(self) -> Self {
        let k = z_sub_i(self.bits(), SHIFT_BITS.cast_signed());
        Z16::from_bits(z_shl23(z_add_i(k, 126)))
    }
    #[inline(always)]
    fn mul_half_exp2(self, shifted: Self, k: Self) -> Self {
        if AVX512_EXP {
            z_scalef(self, k - Z16::splat(1.0))
        } else {
            self * shifted.half_exp2_from_shifted()
        }
    }
}

impl Lane for Z16 {
    type Mask = __mmask16;
    const LANES: usize = 16;

    #[inline(always)]
    fn splat(x: f32) -> Self {
        // SAFETY: AVX-512 F (module docs).
        Z16(unsafe { _mm512_set1_ps(x) })
    }
    simd_common!(lane, 16);
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        // `self > o ? self : o` (`maxps`), as the `wide` lanes on x86.
        // SAFETY: AVX-512 F (module docs).
        Z16(unsafe { _mm512_max_ps(self.0, o.0) })
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        // SAFETY: AVX-512 F (module docs).
        Z16(unsafe { _mm512_min_ps(self.0, o.0) })
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        // SAFETY: AVX-512 F (module docs).
        Z16(unsafe { _mm512_sqrt_ps(self.0) })
    }
    #[inline(always)]
    fn gt(self, o: Self) -> __mmask16 {
        // SAFETY: AVX-512 F (module docs).
        unsafe { _mm512_cmp_ps_mask::<_CMP_GT_OQ>(self.0, o.0) }
    }
    #[inline(always)]
    fn ge(self, o: Self) -> __mmask16 {
        // SAFETY: AVX-512 F (module docs).
        unsafe { _mm512_cmp_ps_mask::<_CMP_GE_OQ>(self.0, o.0) }
    }
    #[inline(always)]
    fn eq(self, o: Self) -> __mmask16 {
        // SAFETY: AVX-512 F (module docs).
        unsafe { _mm512_cmp_ps_mask::<_CMP_EQ_OQ>(self.0, o.0) }
    }
    #[inline(always)]
    fn select(m: __mmask16, t: Self, f: Self) -> Self {
        // SAFETY: AVX-512 F (module docs).
        Z16(unsafe { _mm512_mask_blend_ps(m, f.0, t.0) })
    }
    #[inline(always)]
    fn and(a: __mmask16, b: __mmask16) -> __mmask16 {
        a & b
    }
    #[inline(always)]
    fn not(m: __mmask16) -> __mmask16 {
        !m
    }
    #[inline(always)]
    fn any(m: __mmask16) -> bool {
        m != 0
    }
}

// ---------------------------------------------------------------------------------------------
// AVX2: each operation on both halves.

// The helpers below are macros, not functions taking closures: a closure is compiled without
// the instruction set of the `#[target_feature]` kernel it ends up in, and LLVM left some of
// them out of line there (a call per operation: `Neg`, `flush_weight`, the exponent split).

/// `|x| body` on both halves of `a`.
macro_rules! y_map {
    ($a:expr, |$x:ident| $body:expr) => {{
        let a: [__m256; 2] = $a;
        [
            {
                let $x = a[0];
                $body
            },
            {
                let $x = a[1];
                $body
            },
        ]
    }};
}

/// `|x, y| body` on both halves of `a` and `b`.
macro_rules! y_zip {
    ($a:expr, $b:expr, |$x:ident, $y:ident| $body:expr) => {{
        let (a, b): ([__m256; 2], [__m256; 2]) = ($a, $b);
        [
            {
                let ($x, $y) = (a[0], b[0]);
                $body
            },
            {
                let ($x, $y) = (a[1], b[1]);
                $body
            },
        ]
    }};
}

/// `|x| body` on the `i32` lanes of both halves of `a`, back as floats' bits.
macro_rules! y_int {
    ($a:expr, |$x:ident| $body:expr) => {
        y_map!($a, |h| {
            // SAFETY: AVX (module docs).
            let $x = unsafe { _mm256_castps_si256(h) };
            let r: __m256i = $body;
            // SAFETY: AVX.
            unsafe { _mm256_castsi256_ps(r) }
        })
    };
}

impl Array<16> for Y16 {
    #[inline(always)]
    fn from_array(a: &[f32; 16]) -> Self {
        let (lo, hi) = a.split_at(8);
        // SAFETY: reads 8 floats of `lo` and 8 of `hi` (each 8 long: `a` is 16); AVX.
        Y16(unsafe { [_mm256_loadu_ps(lo.as_ptr()), _mm256_loadu_ps(hi.as_ptr())] })
    }
    #[inline(always)]
    fn write_array(self, d: &mut [f32; 16]) {
        let (lo, hi) = d.split_at_mut(8);
        // SAFETY: writes 8 floats of `lo` and 8 of `hi` (each 8 long); AVX.
        unsafe {
            _mm256_storeu_ps(lo.as_mut_ptr(), self.0[0]);
            _mm256_storeu_ps(hi.as_mut_ptr(), self.0[1]);
        }
    }
}

/// `f(a, b)` on both halves.
macro_rules! y_lift {
    ($a:expr, $b:expr, $f:ident) => {
        // SAFETY: AVX (module docs).
        Y16(y_zip!($a.0, $b.0, |x, y| unsafe { $f(x, y) }))
    };
}

arithmetic!(
    Y16, y_lift, Neg _mm256_xor_ps,
    Add add _mm256_add_ps, Sub sub _mm256_sub_ps, Mul mul _mm256_mul_ps, Div div _mm256_div_ps
);

/// All ones in every lane.
#[inline(always)]
fn y_ones() -> __m256 {
    // SAFETY: AVX (module docs).
    unsafe { _mm256_castsi256_ps(_mm256_set1_epi32(-1)) }
}

impl Sealed for Y16 {
    #[inline(always)]
    fn poly_mul_add(self, b: Self, c: Self) -> Self {
        let [a0, a1] = self.0;
        let ([b0, b1], [c0, c1]) = (b.0, c.0);
        // SAFETY: FMA (module docs: the AVX2 kernels are compiled with it and need it).
        Y16(unsafe { [_mm256_fmadd_ps(a0, b0, c0), _mm256_fmadd_ps(a1, b1, c1)] })
    }
    #[inline(always)]
    fn abs(self) -> Self {
        // SAFETY: AVX (module docs).
        Y16(y_map!(self.0, |a| unsafe {
            _mm256_and_ps(a, _mm256_castsi256_ps(_mm256_set1_epi32(0x7fff_ffff)))
        }))
    }
    simd_common!(sealed, 16);
    #[inline(always)]
    fn or(a: M16, b: M16) -> M16 {
        // SAFETY: AVX (module docs).
        M16(y_zip!(a.0, b.0, |a, b| unsafe { _mm256_or_ps(a, b) }))
    }
    #[inline(always)]
    fn mask_bits(m: M16) -> u32 {
        let [lo, hi] = m.0;
        // SAFETY: AVX (module docs).
        let (lo, hi) = unsafe { (_mm256_movemask_ps(lo), _mm256_movemask_ps(hi)) };
        (lo as u32) | (hi as u32) << 8
    }
    #[inline(always)]
    fn low_bytes(self, dst: &mut [u8]) {
        // SAFETY (each block): AVX2 integer lanes (module docs).
        let low4 = unsafe {
            _mm256_setr_epi8(
                0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, 0, 4, 8, 12, -1, -1,
                -1, -1, -1, -1, -1, -1, -1, -1, -1, -1,
            )
        };
        // Each 128-bit half's four low bytes to its first four, then the halves' side by side.
        let [s0, s1] = y_int!(self.0, |x| unsafe { _mm256_shuffle_epi8(x, low4) });
        let b = unsafe {
            let (s0, s1) = (_mm256_castps_si256(s0), _mm256_castps_si256(s1));
            let e0 = _mm_unpacklo_epi32(
                _mm256_castsi256_si128(s0),
                _mm256_extracti128_si256::<1>(s0),
            );
            let e1 = _mm_unpacklo_epi32(
                _mm256_castsi256_si128(s1),
                _mm256_extracti128_si256::<1>(s1),
            );
            _mm_unpacklo_epi64(e0, e1)
        };
        store_bytes(b, dst);
    }
    #[inline(always)]
    fn split_exponent_normal(self) -> (Self, Self) {
        // SAFETY (each block): AVX2 integer lanes (module docs).
        let e = y_int!(self.0, |b| unsafe {
            _mm256_srai_epi32::<23>(_mm256_sub_epi32(
                b,
                _mm256_set1_epi32(SQRT_HALF_BITS.cast_signed()),
            ))
        });
        let m = y_zip!(self.0, e, |x, e| unsafe {
            _mm256_castsi256_ps(_mm256_sub_epi32(
                _mm256_castps_si256(x),
                _mm256_slli_epi32::<23>(_mm256_castps_si256(e)),
            ))
        });
        let ef = y_map!(e, |e| unsafe { _mm256_cvtepi32_ps(_mm256_castps_si256(e)) });
        (Y16(m) - Y16::splat(1.0), Y16(ef))
    }
    #[inline(always)]
    fn half_exp2_from_shifted(self) -> Self {
        // SAFETY: AVX2 integer lanes (module docs).
        Y16(y_int!(self.0, |s| unsafe {
            let k = _mm256_sub_epi32(s, _mm256_set1_epi32(SHIFT_BITS.cast_signed()));
            _mm256_slli_epi32::<23>(_mm256_add_epi32(k, _mm256_set1_epi32(126)))
        }))
    }
}

macro_rules! y_cmp {
    ($f:ident, $imm:ident) => {
        #[inline(always)]
        fn $f(self, o: Self) -> M16 {
            // SAFETY: AVX (module docs).
            M16(y_zip!(self.0, o.0, |a, b| unsafe {
                _mm256_cmp_ps::<$imm>(a, b)
            }))
        }
    };
}

impl Lane for Y16 {
    type Mask = M16;
    const LANES: usize = 16;

    #[inline(always)]
    fn splat(x: f32) -> Self {
        // SAFETY: AVX (module docs).
        let h = unsafe { _mm256_set1_ps(x) };
        Y16([h, h])
    }
    simd_common!(lane, 16);
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        // SAFETY: AVX (module docs).
        Y16(y_zip!(self.0, o.0, |a, b| unsafe { _mm256_max_ps(a, b) }))
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        // SAFETY: AVX (module docs).
        Y16(y_zip!(self.0, o.0, |a, b| unsafe { _mm256_min_ps(a, b) }))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        // SAFETY: AVX (module docs).
        Y16(y_map!(self.0, |a| unsafe { _mm256_sqrt_ps(a) }))
    }
    y_cmp!(gt, _CMP_GT_OQ);
    y_cmp!(ge, _CMP_GE_OQ);
    y_cmp!(eq, _CMP_EQ_OQ);
    #[inline(always)]
    fn select(m: M16, t: Self, f: Self) -> Self {
        let ([f0, f1], [t0, t1], [m0, m1]) = (f.0, t.0, m.0);
        // SAFETY: AVX (module docs).
        Y16(unsafe { [_mm256_blendv_ps(f0, t0, m0), _mm256_blendv_ps(f1, t1, m1)] })
    }
    #[inline(always)]
    fn and(a: M16, b: M16) -> M16 {
        // SAFETY: AVX (module docs).
        M16(y_zip!(a.0, b.0, |a, b| unsafe { _mm256_and_ps(a, b) }))
    }
    #[inline(always)]
    fn not(m: M16) -> M16 {
        // SAFETY: AVX (module docs).
        M16(y_map!(m.0, |a| unsafe { _mm256_xor_ps(a, y_ones()) }))
    }
    #[inline(always)]
    fn any(m: M16) -> bool {
        // SAFETY: AVX (module docs).
        unsafe { _mm256_movemask_ps(_mm256_or_ps(m.0[0], m.0[1])) != 0 }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every lane of `a` and `b` bit for bit (NaN included).
    #[target_feature(enable = "avx512f,avx512dq,avx512vl,avx512bw,avx2,fma")]
    fn same(a: Z16, b: Z16) -> bool {
        a.to_array()
            .iter()
            .zip(b.to_array())
            .all(|(x, y)| x.to_bits() == y.to_bits())
    }

    /// The split of `xs` (16 values) both ways, bit for bit.
    #[target_feature(enable = "avx512f,avx512dq,avx512vl,avx512bw,avx2,fma")]
    fn split_agrees(xs: &[f32; 16]) -> bool {
        let x = Z16::from_array(xs);
        let (t0, e0) = z_split_int(x);
        let (t1, e1) = z_split_getexp(x);
        same(t0, t1) && same(e0, e1)
    }

    /// Every normal `f32` of `[½, 2)` (two whole binades, both sides of the `√½` and `√2`
    /// boundary), then every exponent with 2,048 mantissas each, spread over the binade.
    #[target_feature(enable = "avx512f,avx512dq,avx512vl,avx512bw,avx2,fma")]
    fn check_split() -> Result<(), u32> {
        let check = |first: u32, count: u32, step: u32| {
            let mut xs = [0.0; 16];
            let mut i = 0;
            while i < count {
                for (j, x) in xs.iter_mut().enumerate() {
                    *x = f32::from_bits(first + (i + j as u32).min(count - 1) * step);
                }
                if !split_agrees(&xs) {
                    return Err(first + i * step);
                }
                i += 16;
            }
            Ok(())
        };
        check(0x3f00_0000, 2 << 23, 1)?;
        for biased in 1..255 {
            check(biased << 23, 2048, 4096)?;
            check((biased << 23) | 0x0034_f000, 4096, 1)?;
        }
        Ok(())
    }

    /// `q · 2^(k-1)` both ways, for every `k` of `[-65, 128]` with 8,192 `q` spread over
    /// twice the polynomial's range, `[√2, 2√2]`, and every `q` there (about 4.9 million) with `k` in
    /// `{-65, -1, 0, 1, 127, 128}`.
    #[target_feature(enable = "avx512f,avx512dq,avx512vl,avx512bw,avx2,fma")]
    fn check_scale() -> Result<(), (u32, i32)> {
        let lo = 0x3fb5_04f3_u32;
        let hi = 0x4035_04f4_u32;
        let run = |k: i32, step: u32| {
            let kf = Z16::splat(k as f32);
            let shifted = Z16::splat(k as f32 + 12_582_912.0);
            let mut q = lo;
            while q < hi {
                let qs: [f32; 16] =
                    core::array::from_fn(|j| f32::from_bits((q + j as u32 * step).min(hi)));
                let qv = Z16::from_array(&qs);
                if !same(
                    qv * shifted.half_exp2_from_shifted(),
                    z_scalef(qv, kf - Z16::splat(1.0)),
                ) {
                    return Err((q, k));
                }
                q += 16 * step;
            }
            Ok(())
        };
        for k in -65..=128 {
            run(k, (hi - lo) / 8192)?;
        }
        for k in [-65, -1, 0, 1, 127, 128] {
            run(k, 1)?;
        }
        Ok(())
    }

    #[test]
    fn getexp_getmant_scalef_give_the_integer_bits() {
        if !std::is_x86_feature_detected!("avx512f")
            || !std::is_x86_feature_detected!("avx512dq")
            || !std::is_x86_feature_detected!("avx512vl")
            || !std::is_x86_feature_detected!("avx512bw")
            || !std::is_x86_feature_detected!("fma")
        {
            std::eprintln!(
                "no AVX-512 on this CPU: the AVX-512 exponent instructions are not checked"
            );
            return;
        }
        // SAFETY: the CPU has every feature these functions are compiled with (checked above).
        unsafe {
            assert_eq!(check_split(), Ok(()));
            assert_eq!(check_scale(), Ok(()));
        }
    }
}

//! `x^n` for a uniform exponent `n`: the SIMD lanes' `pow`.
//!
//! The specular and spot terms raise a cosine `x` in `[0, 1]` (more, for normals longer than 1) to
//! a shininess `n` in `[0, 128]` that is the same for every lane of a batch, so the exponent is
//! classified once ([`Exponent::new`]) and the kernel takes one of two paths:
//!
//! - **integer `n`** (the common case: GL shininess is usually an integer): exponentiation by
//!   squaring, at most 7 squarings and 7 products. Each product rounds once, so the relative error
//!   is at most about `(2n - 1)·2⁻²⁴` (`n = 128`: 1.5e-5; `n = 32`: 3.8e-6).
//! - **other `n`**: `x^n = 2^(n·log2 x)`. `log2` splits `x = (1 + t)·2^e` with `1 + t` in `[√½, √2)`
//!   and evaluates `log2(1 + t) = t·P(t)`, `P` of degree 7; `2^y` splits `y = k + f` (`k` by the
//!   `1.5·2^23` rounding trick, `|f| <= ½`) and evaluates `2^f = Q(f)`, `Q` of degree 5, then scales
//!   by `2^k` in the exponent bits. `P` and `Q` are minimax in relative error, fitted by
//!   `tools/fit_pow.py`: 5.2 ulp for `log2`, 3.6 ulp for `2^f`. With `y = n·log2 x`, the relative
//!   error of `log2 x` (the polynomial's 5.2 ulp, the rounding of `e + t·P(t)` and that of the
//!   product `n·log2 x`: 7.2 ulp) is multiplied by `|y|` and `2^y`'s slope `ln 2` (`4.99·|y|`), so
//!   the relative error of `x^n` is at most `(8 + 5·|y|)` ulp (`2⁻²⁴`): measured up to `5.2` ulp
//!   for `|y| < 1` and 223 ulp at `y = -51` (`x = 0.7070497` just below the split at `√½`, where
//!   `log2`'s error is largest; `tests/pow.rs`, which found it against the `4·|y|` stated before),
//!   checked by `tests/pow.rs` up to [`MAX_EXPONENT`]. It depends on `y`, not on `n`: for `x <= 1`
//!   the result is `2^-|y|`, so the **absolute** error, `2^-|y|·(8 + 5·|y|)` ulp of 1, is at most 8
//!   ulp (`4.8e-7`) for any exponent (`5 < 8 ln 2`), and the relative one stays within `2⁻¹⁶` for
//!   `|y| <= 49`; from there to the flush at `|y| = 64` the result is below `2⁻⁴⁹`, so its error
//!   is below `2⁻⁶⁴` absolute. That is what lets shininess go past 128 (up to [`MAX_EXPONENT`]).
//!
//! Both paths give `0^n = 0` for `n > 0` and `x^0 = 1` (also for `x = 0`, as IEEE `pow`) and `+∞`
//! where the result overflows; subnormal `x` is handled. Negative, infinite and NaN `x` are outside
//! the contract: the crate never passes one where it matters (a NaN cosine is always gated off),
//! and the result there is unspecified (squaring keeps NaN; the polynomial path may return a
//! finite value).
//!
//! # No subnormals
//!
//! Intel cores take a microcode assist (about 100 cycles) for every instruction that produces a
//! subnormal, so a `pow` whose squarings pass through the subnormal range for small cosines (at
//! `n = 32`, every `x < 0.065`) is several times slower on them. Here **results below `2⁻⁶⁴` may
//! be flushed to 0**, and no intermediate is subnormal:
//!
//! - squaring: bases `x < t(n) = 2^(-64/n)` are set to 0 before the first product (one compare
//!   and select), so every intermediate `x^m`, `m <= n`, is at least `x^n >= 2⁻⁶⁵` or 0 (for
//!   `x <= 1`; above 1 nothing underflows). [`pow_sq`] does the same with `2^(-128/n)` for `y = x²`;
//! - polynomial: `n·log2 x` is clamped at `-65` (so `2^k·Q(f)` stays normal) and results where
//!   it is below `-64` are set to 0.
//!
//! So every result is `0` or at least `2⁻⁶⁵`, and **a flushed result's true value is below
//! `2⁻⁶³`**: the absolute error bound of the flush, on top of the relative bounds above. The
//! scalar reference ([`crate::shade_point`], `Lane::pow` for `f32`) uses `libm::powf` and does not
//! flush. The kernels ([`crate::batch`]) flush a light's other weights (attenuation, spot factor,
//! visibility products) below `2⁻³²` the same way on SIMD lanes, so with the `pow` floor
//! every product they form stays normal (the crate docs' accuracy section has the combined
//! bound).
//!
//! `ACCURACY.md` has the measured errors against an `f64` reference.
//!
//! ```
//! use phong::wide::f32x4;
//! use phong::{Exponent, Lane};
//!
//! let x = f32x4::from([0.0, 0.5, 0.9, 1.0]);
//! for n in [0.0, 1.0, 32.0, 32.5, 128.0] {
//!     let e = Exponent::new(n);
//!     let y = phong::pow::pow(x, &e);
//!     for i in 0..4 {
//!         let want = f64::from(x.lane(i)).powf(f64::from(n));
//!         assert!((f64::from(y.lane(i)) - want).abs() <= 2.5e-6, "{}^{n}", x.lane(i));
//!     }
//! }
//! ```

pub use super::exponent::{Exponent, MAX_EXPONENT};
use super::lane::Lane;

/// `log2(1 + t) / t` on `[√½ - 1, √2 - 1]`, degree 7 (see `tools/fit_pow.py`).
const LOG2_P: [f32; 8] = [
    1.442_694_9,
    -0.721_352_8,
    0.480_923_24,
    -0.360_239_65,
    0.287_098_7,
    -0.248_876_87,
    0.234_042_35,
    -0.145_811_65,
];

/// `2^f` on `[-½, ½]`, degree 5 (see `tools/fit_pow.py`).
const EXP2_Q: [f32; 6] = [
    1.000_000_1,
    0.693_146_94,
    0.240_221_2,
    0.055_507_13,
    0.009_675_541,
    0.001_327_647_2,
];

/// `2·EXP2_Q`, coefficient by coefficient (exact: a power of two): `2^y = 2Q(f) · 2^(k-1)`, so
/// the scale `2^(k-1)` is finite up to `k = 128` and `y` in `[127.5, 128)` (where `2^y` is
/// finite) is not taken through `2^128 = +∞`. Every step of the Horner sum is the one with
/// `EXP2_Q` times 2 (no step leaves the normal range), so the results are the same bits.
const EXP2_2Q: [f32; 6] = {
    let mut c = EXP2_Q;
    let mut i = 0;
    while i < c.len() {
        c[i] *= 2.0;
        i += 1;
    }
    c
};

/// `1.5·2^23`: adding it to `|y| < 2^22` rounds `y` to an integer (ties to even).
const SHIFT: f32 = 12_582_912.0;

/// `c[0] + x (c[1] + x (c[2] + ...))`. The one place in the crate that may fuse: each step is
/// `poly_mul_add`, `wide`'s `mul_add` for the SIMD types (fused where the target has FMA;
/// always fused in the AVX-512 and AVX2 + FMA kernels of [`crate::dispatch`]), and unfused for
/// `f32`. The polynomials' error bounds hold either way.
#[inline(always)]
fn horner<T: Lane>(x: T, c: &[f32]) -> T {
    // From the leading coefficient (not from `0 · x + c_last`, the same value for finite `x`,
    // one operation more).
    let Some((&last, rest)) = c.split_last() else {
        return T::splat(0.0);
    };
    let mut acc = T::splat(last);
    for &k in rest.iter().rev() {
        acc = acc.poly_mul_add(x, T::splat(k));
    }
    acc
}

/// `x^n` for `x >= 0` by the polynomial path or by squaring, as the module docs describe.
///
/// Generic over every lane type, `f32` included, so the polynomial can be checked one lane at a
/// time; the SIMD lane types' [`Lane::pow`] is this function (`f32`'s is `libm::powf`).
///
/// Determinism: for `T = f32` every step rounds the same way on every target (the polynomial's
/// multiply-adds are unfused), so `pow::<f32>` gives the same bits everywhere. For the SIMD
/// types the polynomial's multiply-adds are `wide`'s `mul_add`, fused where the target has FMA
/// (x86 built with `fma`, aarch64, ...), so the non-integer path's result may differ between
/// targets and builds by a few ulps, within the bound above; the squaring path (integer `n`)
/// has no multiply-add and gives the same bits everywhere.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
#[must_use]
pub fn pow<T: Lane>(x: T, n: &Exponent) -> T {
    match n.integer() {
        Some(k) => pow_int(flush_below(x, n.floor()), k),
        None => pow_poly(x, n.value()),
    }
}

/// `y^(n/2)` for `y >= 0`, i.e. `x^n` given `y = x²`: for integer `n`, `y^(n/2)` by squaring
/// when `n` is even and `y^((n-1)/2) · √y` when it is odd; otherwise `2^((n/2)·log2 y)`. The
/// SIMD lanes' [`Lane::pow_sq`].
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
#[must_use]
pub fn pow_sq<T: Lane>(y: T, n: &Exponent) -> T {
    match n.integer() {
        Some(k) if k % 2 == 0 => pow_int(flush_below(y, n.floor_sq()), k / 2),
        Some(k) => {
            let y = flush_below(y, n.floor_sq());
            pow_int(y, k / 2) * y.sqrt()
        }
        None => pow_poly(y, n.half()),
    }
}

/// `0` where `x < floor`, else `x` (NaN kept): one compare and select, before the squarings.
#[inline(always)]
fn flush_below<T: Lane>(x: T, floor: f32) -> T {
    T::select(T::splat(floor).gt(x), T::splat(0.0), x)
}

/// `x^k` by squaring: `x^0 = 1`. The squarings up to `k`'s lowest set bit are one counted loop
/// (so powers of two, the usual shininess, are a plain run of products), the bits above it a
/// second. Every branch tests `k` alone, so for a batch's uniform exponent each goes the same
/// way every time.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn pow_int<T: Lane>(x: T, k: u8) -> T {
    if k == 0 {
        return T::splat(1.0);
    }
    let tz = k.trailing_zeros();
    let mut base = x;
    for _ in 0..tz {
        base = base * base;
    }
    let mut acc = base;
    let mut rest = k >> tz >> 1;
    while rest != 0 {
        base = base * base;
        if rest & 1 == 1 {
            acc = acc * base;
        }
        rest >>= 1;
    }
    acc
}

/// `2^(n·log2 x)`, `0` at `x = 0`, NaN at a NaN `x` (whatever its sign and payload).
///
/// For `n >= 1` two cases need no code: `x = 0` and subnormal `x` come out of the exponent split
/// as `log2 x <= -126`, so `n·log2 x` clamps to `-65` and the result is flushed to `0`, within
/// `2⁻⁶³` of the true `x^n`. Smaller exponents make tiny bases count (`(10⁻⁴⁰)^0.01 ≈ 0.4`), so
/// they take the exact split and the explicit zero.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn pow_poly<T: Lane>(x: T, n: f32) -> T {
    // A NaN `x` gives NaN, as `powf`: the exponent split reads `x`'s bits, and for a NaN those
    // give a finite `log2` (an exponent of `-127` or `128` by the NaN's sign), so the result
    // would be `0` or `2^128` by a sign bit that differs between instruction sequences (a fused
    // or an unfused multiply-add of the same NaN normal, `wasm32`'s unspecified NaN signs) and
    // so between lane types, levels and the tiles' decode paths. A NaN lane's `0 · pow` is then
    // NaN on every path, as in the `f32` reference.
    if n >= 1.0 {
        let (t, e) = x.split_exponent_normal();
        T::select(x.eq(x), exp2_log2(t, e, n), x)
    } else {
        let (t, e) = x.split_exponent();
        let zero = T::splat(0.0);
        let r = T::select(x.eq(zero), zero, exp2_log2(t, e, n));
        T::select(x.eq(x), r, x)
    }
}

/// `2^(n·log2 x)` for `x = (1 + t)·2^e`.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn exp2_log2<T: Lane>(t: T, e: T, n: f32) -> T {
    exp2_log2_lanes(t, e, T::splat(n))
}

/// [`exp2_log2`] with an exponent per lane. Inlined into the SIMD kernels; for one lane
/// ([`crate::lanes::Single`], on a microcontroller) one copy out of line, which `pow`, `pow_sq`
/// and `pow_lanes` share (code size; the same operations, so the same bits).
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn exp2_log2_lanes<T: Lane>(t: T, e: T, n: T) -> T {
    if T::LANES == 1 {
        exp2_log2_out_of_line(t, e, n)
    } else {
        exp2_log2_body(t, e, n)
    }
}

/// [`exp2_log2_body`], not inlined.
#[inline(never)]
fn exp2_log2_out_of_line<T: Lane>(t: T, e: T, n: T) -> T {
    exp2_log2_body(t, e, n)
}

/// [`exp2_log2_lanes`]'s arithmetic.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn exp2_log2_body<T: Lane>(t: T, e: T, n: T) -> T {
    // `e + t·P(t)`: the last Horner step of `log2`, so it may fuse too.
    let log2x = t.poly_mul_add(horner(t, &LOG2_P), e);
    // Clamp into [-65, 128] with the operand order that keeps NaN: from -65 on the product
    // below stays normal, and every result below 2⁻⁶⁴ is then set to 0.
    let y = T::splat(-65.0).max(log2x * n);
    let y = T::splat(128.0).min(y);
    let shifted = y + T::splat(SHIFT);
    let k = shifted - T::splat(SHIFT);
    let f = y - k;
    let r = horner(f, &EXP2_2Q).mul_half_exp2(shifted, k);
    // Below 2⁻⁶⁴: 0, as the squaring path (the product above is then still normal).
    T::select(T::splat(-64.0).gt(y), T::splat(0.0), r)
}

/// `n`, or `0` where `|n| < 2⁻¹²⁶`, on every lane: [`Exponent::new`]'s rule for the material's
/// exponent, for a per-point one (`At::with_specular`), decided on `n` before anything halves it.
/// (`Exponent::new` keeps its scalar form: `exponent` sits below the lane types.)
#[inline(always)]
pub(crate) fn zero_if_tiny<T: Lane>(n: T) -> T {
    T::select(T::splat(f32::MIN_POSITIVE).gt(n.abs()), T::splat(0.0), n)
}

/// `x^n` for `x >= 0` with an exponent `n` per lane, `0 <= n <= MAX_EXPONENT` (a per-point
/// specular power: [`crate::batch::Surfaces::specular_power`]; the SIMD lanes' general `pow`).
/// Every lane takes the polynomial path, `2^(n·log2 x)`, within its bound (module docs):
/// relative `(8 + 5·|n·log2 x|)` ulp, at most 8 ulp of 1 absolute for `x <= 1`. No
/// subnormal is ever an operand or a result: `x < 2⁻¹²⁶` is taken as 0 by a compare and a
/// select (for `n >= 1` its power is below `2⁻⁶³` anyway; for smaller `n`, such a base is a
/// cosine within rounding of 0, where `x^n` is ill-conditioned), the exponent split is bit
/// arithmetic, and results below `2⁻⁶⁴` are 0, as in [`pow`]. `0^n = 0` for `n > 0`,
/// `NaN^n = NaN` for `n > 0` (whatever the NaN's sign: [`pow_poly`]), and `x^0 = 1` (also
/// `0^0` and `NaN^0`, as `powf`). The caller takes an exponent below `2⁻¹²⁶` as 0 before it halves
/// it, as [`Exponent::new`] does, so a positive `n` here is at least `2⁻¹²⁷`; one below
/// `2⁻¹²⁶` is raised to `2⁻¹²⁶` (the same `1` for every normal `x`, and no subnormal operand).
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn pow_lanes<T: Lane>(x: T, n: T) -> T {
    let zero = T::splat(0.0);
    let one = T::splat(1.0);
    let tiny = T::splat(f32::MIN_POSITIVE);
    let x = T::select(tiny.gt(x), zero, x);
    let (t, e) = x.split_exponent_normal();
    let r = exp2_log2_lanes(t, e, n.max(tiny));
    // `0` at `x = 0`, NaN at a NaN `x` ([`pow_poly`]): the same select as a zero test alone.
    let r = T::select(x.gt(zero), r, x);
    // x^0 = 1, also at x = 0.
    T::select(n.eq(zero), one, r)
}

/// `x^n` by the polynomial path for normal `x > 0` only (no split of subnormals, no zero test):
/// for callers that keep `x` in the normal range themselves ([`crate::encode`]'s
/// `c^(1/2.4)` for `c >= 0.0031308`). Within the polynomial path's bound.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn pow_normal<T: Lane>(x: T, n: f32) -> T {
    let (t, e) = x.split_exponent_normal();
    exp2_log2(t, e, n)
}

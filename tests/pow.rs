//! `pow`'s subnormal flush: every SIMD result is 0 or normal (at least `2⁻⁶⁵`), a flushed result's
//! true value is below `2⁻⁶³`, and the other results stay within the bounds of `src/lanes/pow.rs`,
//! against `f64::powf`.

use phong::wide::{f32x4, f32x16};
use phong::{Exponent, Lane};
use proptest::prelude::*;

/// `2⁻⁶³`, the flush's absolute bound; `2⁻⁶⁵`, the smallest nonzero result.
const FLUSH: f64 = 1.0842021724855044e-19;
const SMALLEST: f32 = 2.7105054e-20;

/// Checks one result of `x^n` against `f64` and the documented bounds (`squaring`: the integer
/// path; else the polynomial).
fn check(x: f32, n: f32, got: f32, squaring: bool) -> Result<(), TestCaseError> {
    let want = f64::from(x).powf(f64::from(n));
    prop_assert!(!got.is_subnormal(), "{x}^{n} = {got:e} is subnormal");
    prop_assert!(
        got == 0.0 || got >= SMALLEST || n == 0.0,
        "{x}^{n} = {got:e} below 2^-65"
    );
    if got == 0.0 && want != 0.0 {
        prop_assert!(
            want < FLUSH,
            "{x}^{n}: flushed, but the true value is {want:e}"
        );
        return Ok(());
    }
    let e = (f64::from(got) - want).abs();
    if e == 0.0 {
        return Ok(());
    }
    if squaring {
        // Squaring: at most 2n - 1 roundings (plus one more for pow_sq's square root).
        prop_assert!(
            e <= want * f64::from(2.0 * n + 1.0) * 2f64.powi(-24),
            "{x}^{n}: {got} vs {want}"
        );
    } else {
        // The polynomial: relative (8 + 5 |n log2 x|) ulp (src/lanes/pow.rs).
        let y = f64::from(n) * f64::from(x).log2().abs();
        let rel = (8.0 + 5.0 * y) * 2f64.powi(-24);
        prop_assert!(e <= want * rel, "{x}^{n}: {got} vs {want}, error {e:e}");
    }
    Ok(())
}

/// Bases from 0 to 1 (the cosines of unit vectors; the bounds are stated for `x <= 1`), with small, tiny and subnormal ones well represented.
fn base() -> impl Strategy<Value = f32> {
    prop_oneof![
        0.0f32..=1.0,
        (-149i32..0, 1.0f32..2.0).prop_map(|(e, m)| m * 2f32.powi(e)),
        Just(0.0),
        Just(f32::MIN_POSITIVE / 4.0),
    ]
}

/// The sweep's exponents and random ones up to `MAX_EXPONENT`.
fn exponent() -> impl Strategy<Value = f32> {
    prop_oneof![
        prop::sample::select(vec![
            1.0f32, 2.0, 4.0, 16.0, 31.0, 32.0, 64.0, 127.0, 128.0, 32.5, 100.5, 0.5
        ]),
        (0u8..=128).prop_map(f32::from),
        0.0f32..=128.0,
        128.0f32..=phong::pow::MAX_EXPONENT,
        Just(phong::pow::MAX_EXPONENT),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    #[test]
    fn simd_pow_is_never_subnormal_and_within_bound(xs in prop::array::uniform16(base()), n in exponent()) {
        let e = Exponent::new(n);
        let squaring = e.integer().is_some();
        let y = phong::pow::pow(f32x16::from(xs), &e);
        for (i, &x) in xs.iter().enumerate() {
            check(x, n, y.lane(i), squaring)?;
        }
        // pow_sq(y, n) = y^(n/2), against the same `y` (the rounding of x² is the caller's).
        let sq: [f32; 4] = [xs[0] * xs[0], xs[1] * xs[1], xs[2] * xs[2], xs[3] * xs[3]];
        let z = phong::pow::pow_sq(f32x4::from(sq), &e);
        for (i, &y2) in sq.iter().enumerate() {
            check(y2, n * 0.5, z.lane(i), squaring)?;
        }
    }
}

/// The largest `f32`, as `f64`.
const MAX: f64 = f32::MAX as f64;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(if cfg!(miri) { 4 } else { 2000 }))]

    /// Near overflow (`y = n·log2 x` in `[120, 128.5)`, the polynomial path): `+∞` exactly where
    /// the true value overflows `f32`, and finite, within the bound, where it does not. (`y` in
    /// `[127.5, 128)` once rounded `k` up to 128 and gave `+∞` for results up to `3.4e38`.)
    #[test]
    fn pow_is_infinite_only_where_the_result_overflows(
        x in prop_oneof![Just(2.0f32), phong::strategies::float_in(1.0001f32..64.0)],
        y in prop_oneof![120.0f64..128.5, 127.5f64..128.0],
    ) {
        let n = (y / f64::from(x).log2()) as f32;
        prop_assume!(n > 0.0 && n <= phong::pow::MAX_EXPONENT);
        let e = Exponent::new(n);
        prop_assume!(e.integer().is_none());
        let got = phong::pow::pow(f32x16::splat(x), &e).lane(0);
        let want = f64::from(x).powf(f64::from(n));
        let rel = (8.0 + 5.0 * 128.5) * 2f64.powi(-24);
        if want * (1.0 - rel) > MAX {
            prop_assert!(got == f32::INFINITY, "{x}^{n} = {want:e} overflows, got {got:e}");
        } else if want * (1.0 + rel) < MAX {
            prop_assert!(got.is_finite(), "{x}^{n} = {want:e} is finite, got {got:e}");
            check(x, n, got, false)?;
        }
    }
}

/// The polynomial's worst case found so far: `x` just below the split at `√½`, where `log2`'s
/// polynomial has its largest error, at `y = n·log2 x = -51`: 223 ulp, over the `8 + 4·|y|` =
/// 212 ulp the bound once said (a proptest run found it) and within `8 + 5·|y|` = 263.
#[test]
fn the_bound_holds_just_below_the_split_at_sqrt_half() {
    let (x, n) = (0.707_049_7_f32, 101.975_81_f32);
    let e = Exponent::new(n);
    assert!(e.integer().is_none());
    for got in [
        phong::pow::pow(f32x4::splat(x), &e).lane(0),
        phong::pow::pow(f32x16::splat(x), &e).lane(0),
    ] {
        check(x, n, got, false).unwrap();
    }
}

/// The example: `2^127.6 = 2.59e38` is finite, and so is `pow`'s result on every SIMD
/// lane type (within the polynomial's bound of `f64`).
#[test]
fn two_to_the_127_6_is_finite() {
    let e = Exponent::new(127.6);
    let want = 2f64.powf(f64::from(127.6f32));
    for got in [
        phong::pow::pow(f32x4::splat(2.0), &e).lane(0),
        phong::pow::pow(f32x16::splat(2.0), &e).lane(0),
        phong::pow::pow(2.0f32, &e),
    ] {
        let err = (f64::from(got) - want).abs() / want;
        assert!(
            err <= (8.0 + 5.0 * 127.6) * 2f64.powi(-24),
            "{got:e} vs {want:e}"
        );
    }
}

/// NaNs of both signs and several payloads (a fused and an unfused multiply-add of the same NaN
/// can give either sign, and `wasm32` leaves it unspecified).
const NANS: [u32; 4] = [0x7fc0_0000, 0xffc0_0000, 0x7f80_0001, 0xff81_2345];

/// `NaN^n` is NaN for `n > 0` and `1` for `n = 0` on every lane type, whatever the NaN's sign:
/// the polynomial's exponent split reads the bits, and once gave `0` for a negative NaN and
/// `2^128` for a positive one, so a NaN lane's `0 · pow` was `0` on one path and NaN on another.
#[test]
fn nan_to_any_power_is_nan_on_every_lane_type() {
    use phong::lanes::Single;
    for bits in NANS {
        let x = f32::from_bits(bits);
        for n in [0.0f32, 0.3, 1.0, 1.5, 2.0, 7.0, 32.0, 32.5, 100.5, 4096.0] {
            let e = Exponent::new(n);
            let got = [
                ("f32x4 pow", f32x4::splat(x).pow(&e).lane(3)),
                ("f32x4 pow_sq", f32x4::splat(x).pow_sq(&e).lane(0)),
                ("f32x16 pow", f32x16::splat(x).pow(&e).lane(15)),
                ("f32x16 pow_sq", f32x16::splat(x).pow_sq(&e).lane(7)),
                ("Single pow", Single::splat(x).pow(&e).lane(0)),
                ("Single pow_sq", Single::splat(x).pow_sq(&e).lane(0)),
            ];
            for (what, v) in got {
                if n == 0.0 {
                    assert_eq!(v, 1.0, "{what}: NaN({bits:#x})^0");
                } else {
                    assert!(v.is_nan(), "{what}: NaN({bits:#x})^{n} = {v}");
                }
            }
        }
    }
}

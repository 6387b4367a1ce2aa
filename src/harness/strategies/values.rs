//! Plain values: unit vectors, positions, colors, exponents, and surface points made of them.

use std::vec::Vec;

use core::ops::{Bound, RangeBounds, RangeInclusive};

use glam::Vec3;
use proptest::prelude::*;

use crate::lanes::exponent::MAX_EXPONENT;

/// An `f32` in `range` (`a..b` or `a..=b`, finite ends), drawn as proptest draws its own
/// float ranges (the same values, shrinking toward the end nearest zero) but never tripping
/// proptest's debug assertion.
///
/// proptest 1.12 splits `[a, b]` into steps of `ulp(max(|a|, |b|))` counted from the end of
/// larger magnitude; when that is `b` (`|a| < |b|`) and `a` is not a multiple of the step, the
/// last step reaches below `a`, and the clamp that follows asserts `a - x < step` with a
/// negative step, which fails whenever it is reached: `0.05f32..3.0` panics in a debug build
/// in up to one draw in `1.2 · 10⁷` (one step in that many), and a test run draws millions. Such a range is drawn here as
/// `-(-b..=-a)`, whose steps count from `-b`, so nothing is clamped below; `a..b` is
/// `a..=b.next_down()`.
///
/// # Panics
/// If an end is unbounded or not finite, or the range is empty (a mistake in the harness,
/// reported when the strategy is made).
pub fn float_in(range: impl RangeBounds<f32>) -> impl Strategy<Value = f32> + Clone {
    let a = match range.start_bound() {
        Bound::Included(&a) => a,
        Bound::Excluded(&a) => a.next_up(),
        Bound::Unbounded => f32::NAN,
    };
    let b = match range.end_bound() {
        Bound::Included(&b) => b,
        Bound::Excluded(&b) => b.next_down(),
        Bound::Unbounded => f32::NAN,
    };
    assert!(
        a.is_finite() && b.is_finite() && a <= b,
        "float_in: {a}..={b} is not a finite, non-empty range"
    );
    let mirror = a.abs() < b.abs();
    let (lo, hi) = if mirror { (-b, -a) } else { (a, b) };
    let sign: fn(f32) -> f32 = if mirror { |x| -x } else { |x| x };
    (lo..=hi).prop_map(sign)
}

/// Unit vectors, uniform on the sphere (`z` uniform in `[-1, 1]`, azimuth uniform), normalized
/// in `f32` so `|v| = 1` within an ulp.
pub fn unit_vector() -> impl Strategy<Value = Vec3> {
    (-1.0f32..=1.0, 0.0f32..core::f32::consts::TAU).prop_map(|(z, phi)| {
        let r = libm::sqrtf((1.0 - z * z).max(0.0));
        Vec3::new(r * libm::cosf(phi), r * libm::sinf(phi), z).normalize()
    })
}

/// Positions in the box `[-half, half]³`.
pub fn position(half: f32) -> impl Strategy<Value = Vec3> {
    let c = -half..=half;
    (c.clone(), c.clone(), c).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

/// Colors in `[0, 1]³`.
pub fn color() -> impl Strategy<Value = Vec3> + Clone {
    (0.0f32..=1.0, 0.0f32..=1.0, 0.0f32..=1.0).prop_map(|(r, g, b)| Vec3::new(r, g, b))
}

/// Colors in `[-1, 2]³`: OpenGL allows any finite color, negative ones included.
pub fn signed_color() -> impl Strategy<Value = Vec3> + Clone {
    (-1.0f32..=2.0, -1.0f32..=2.0, -1.0f32..=2.0).prop_map(|(r, g, b)| Vec3::new(r, g, b))
}

/// Exponents (shininess or spot) in `[0, MAX_EXPONENT]`: integers up to 128 (the squaring path)
/// and fractions (the polynomial path) equally, exponents above 128 (the polynomial path), with
/// the ends `0`, `128` and `4096` on their own.
pub fn exponent() -> impl Strategy<Value = f32> {
    prop_oneof![
        2 => (0u8..=128).prop_map(f32::from),
        2 => 0.0f32..=128.0,
        1 => 128.0f32..=MAX_EXPONENT,
        1 => Just(0.0f32),
        1 => Just(128.0f32),
        1 => Just(MAX_EXPONENT),
    ]
}

/// Exponents in `range` (within `[0, MAX_EXPONENT]`): integers in it and fractions equally,
/// and its ends on their own ([`exponent`] for the whole range); integers only without
/// `fractional`.
///
/// # Panics
/// If `range` is empty, not within `[0, 4096]`, or has no integer while `fractional` is off.
pub fn exponent_in(range: RangeInclusive<f32>, fractional: bool) -> BoxedStrategy<f32> {
    let (lo, hi) = (*range.start(), *range.end());
    assert!(
        (0.0..=MAX_EXPONENT).contains(&lo) && (lo..=MAX_EXPONENT).contains(&hi),
        "MaterialOptions: shininess {lo}..={hi} is not within [0, 4096]"
    );
    if lo == 0.0 && hi == MAX_EXPONENT && fractional {
        return exponent().boxed();
    }
    // Integers in the range, as u16 (4096 fits).
    let (ilo, ihi) = (lo.ceil() as u16, hi.floor() as u16);
    let mut any: Vec<(u32, BoxedStrategy<f32>)> = Vec::new();
    if ilo <= ihi {
        any.push((2, (ilo..=ihi).prop_map(f32::from).boxed()));
    }
    if fractional {
        any.push((2, float_in(lo..=hi).boxed()));
        any.push((1, Just(lo).boxed()));
        any.push((1, Just(hi).boxed()));
    }
    assert!(
        !any.is_empty(),
        "MaterialOptions: no integer shininess in {lo}..={hi}"
    );
    proptest::strategy::Union::new_weighted(any).boxed()
}

/// One surface point: `(position in [-1, 1]³, unit normal, albedo in [0, 1]³)`.
pub fn surface_point() -> impl Strategy<Value = (Vec3, Vec3, Vec3)> {
    (position(1.0), unit_vector(), color())
}

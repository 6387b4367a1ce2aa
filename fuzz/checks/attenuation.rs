//! The `attenuation` target: a constructor and its parameters decoded from the fuzzer's bytes,
//! its result checked against what the docs say ([`expected`]), and the factor at distances
//! of every kind checked for range, monotonicity, underflow and lane identity ([`check`]).

use std::vec::Vec;

use phong::wide::{f32x4, f32x8, f32x16};
use phong::{Attenuation, Error, Lane, Param};
use phong_reference::RANGE_TABLE;

use super::read::{Reader, coefficient, range, special};
use super::same;

/// A distance: grid values, small ones, specials (negative and non-finite too), raw bits,
/// powers of two, values a few ulps around `around` (a radius).
fn distance(r: &mut Reader, around: f32) -> f32 {
    match r.u8() {
        0..=79 => f32::from(r.u16()) / 64.0,
        80..=119 => f32::from(r.u8()) / 16.0,
        120..=159 => f32::from_bits(
            around
                .to_bits()
                .wrapping_add(u32::from(r.u8()))
                .wrapping_sub(128),
        ),
        160..=199 => f32::powi(2.0, i32::from(r.i8())),
        200..=229 => special(r),
        _ => r.raw(),
    }
}

/// Which constructor, and with what.
#[derive(Clone, Copy, Debug)]
enum Ctor {
    /// `Attenuation::new(c1, c2, c3)`.
    New(f32, f32, f32),
    /// `Attenuation::unclamped(c1, c2, c3)`.
    Unclamped(f32, f32, f32),
    /// `Attenuation::for_range(range)`.
    ForRange(f32),
    /// `Attenuation::windowed(radius)`.
    Windowed(f32),
    /// `Attenuation::NONE`.
    None,
}

/// The result the docs give for `c`: `Err` for invalid input, else `Ok(())`.
fn expected(c: Ctor) -> Result<(), Error> {
    match c {
        Ctor::New(a, b, q) | Ctor::Unclamped(a, b, q) => {
            for (x, name) in [
                (a, "attenuation.c1"),
                (b, "attenuation.c2"),
                (q, "attenuation.c3"),
            ] {
                if !x.is_finite() {
                    return Err(Error::NotFinite(Param::new(name)));
                }
                if x < 0.0 {
                    return Err(Error::Negative(Param::new(name)));
                }
            }
            if a == 0.0 && b == 0.0 && q == 0.0 {
                return Err(Error::ZeroAttenuation);
            }
            Ok(())
        }
        Ctor::ForRange(x) => in_range(x, f32::MIN_POSITIVE, f32::MAX, "attenuation.range"),
        // The docs: "unless radius is finite and > 0, with 1/radius finite"; the code's range
        // is [4 f32::MIN_POSITIVE, f32::MAX] (slightly stricter), checked exactly below.
        Ctor::Windowed(x) => in_range(x, 4.0 * f32::MIN_POSITIVE, f32::MAX, "attenuation.radius"),
        Ctor::None => Ok(()),
    }
}

/// `Ok(())` if `x` is finite and in `[min, max]`, else the documented error for the parameter
/// `name`.
fn in_range(x: f32, min: f32, max: f32, name: &'static str) -> Result<(), Error> {
    if !x.is_finite() {
        Err(Error::NotFinite(Param::new(name)))
    } else if !(min..=max).contains(&x) {
        Err(Error::OutOfRange {
            param: Param::new(name),
            value: x,
            min,
            max,
        })
    } else {
        Ok(())
    }
}

/// The attenuation properties (see `Attenuation`, `Attenuation::factor`):
///
/// - every constructor returns exactly the documented error for invalid input (non-finite,
///   negative, all zero, a range or radius out of range), and the parameters it was given
///   otherwise (`coefficients`, `radius`, `is_clamped`); `for_range` reproduces the table's rows
///   exactly and gives `c1 = 1`, `c2`, `c3` finite and `>= 0`;
/// - for finite `d >= 0`: the clamped kinds give a factor in `[0, 1]`, the unclamped kind one
///   in `[0, f32::MAX]`, never increasing with `d`, and `0` only where the exact value is below
///   `2^-126` (or, windowed, at `d >= r (1 - 2^-20)`: the `f32` rounding of `d / r` near 1);
///   `windowed` is exactly 1 at `d = 0`, `NONE` is 1 everywhere;
/// - `factor_lanes` for every lane type is bit-identical to `factor` for every `d` (also
///   negative or non-finite).
pub fn check(data: &[u8]) {
    let r = &mut Reader::new(data);
    let ctor = match r.u8() % 5 {
        0 => Ctor::New(coefficient(r), coefficient(r), coefficient(r)),
        1 => Ctor::Unclamped(coefficient(r), coefficient(r), coefficient(r)),
        2 => Ctor::ForRange(range(r)),
        3 => Ctor::Windowed(range(r)),
        _ => Ctor::None,
    };
    let got = match ctor {
        Ctor::New(a, b, c) => Attenuation::new(a, b, c),
        Ctor::Unclamped(a, b, c) => Attenuation::unclamped(a, b, c),
        Ctor::ForRange(x) => Attenuation::for_range(x),
        Ctor::Windowed(x) => Attenuation::windowed(x),
        Ctor::None => Ok(Attenuation::NONE),
    };
    let want = expected(ctor);
    match (&got, want) {
        (Err(g), Err(w)) => assert_eq!(*g, w, "{ctor:?}"),
        (Ok(_), Ok(())) => {}
        (g, w) => panic!("{ctor:?}: got {g:?}, the docs say {w:?}"),
    }
    if let Ctor::Windowed(x) = ctor {
        // The docs' own condition: a radius that is not finite and > 0, or whose 1/r is not
        // finite, is rejected.
        if !(x.is_finite() && x > 0.0 && (1.0 / x).is_finite()) {
            assert!(got.is_err(), "windowed({x:e}) accepted");
        }
    }
    let Ok(a) = got else { return };
    match ctor {
        Ctor::New(c1, c2, c3) | Ctor::Unclamped(c1, c2, c3) => {
            assert_eq!(a.coefficients(), Some([c1, c2, c3]));
            assert_eq!(a.radius(), None);
            assert_eq!(a.is_clamped(), matches!(ctor, Ctor::New(..)));
        }
        Ctor::ForRange(x) => {
            let c = a.coefficients().expect("for_range is polynomial");
            assert_eq!(c[0], 1.0, "for_range({x}): c1");
            assert!(
                c[1].is_finite() && c[1] >= 0.0 && c[2].is_finite() && c[2] >= 0.0,
                "for_range({x}): {c:?}"
            );
            if let Some(row) = RANGE_TABLE.iter().find(|row| row[0] == x) {
                assert_eq!(c, [1.0, row[1], row[2]], "for_range({x}): the table's row");
            }
            assert!(a.is_clamped());
        }
        Ctor::Windowed(x) => {
            assert_eq!(a.radius(), Some(x));
            assert_eq!(a.coefficients(), None);
            assert!(a.is_clamped());
            assert_eq!(a.factor(0.0), 1.0, "windowed({x}) at 0");
        }
        Ctor::None => {}
    }
    let around = a.radius().unwrap_or(1.0);
    let count = 2 + usize::from(r.u8() % 8);
    let mut ds: Vec<f32> = (0..count).map(|_| distance(r, around)).collect();
    ds.push(0.0);
    ds.push(around);
    // Every lane type: bit-identical to `factor`, for every d.
    factor_lanes_match::<f32x4>(&a, &ds);
    factor_lanes_match::<f32x8>(&a, &ds);
    factor_lanes_match::<f32x16>(&a, &ds);
    for &d in &ds {
        let f = a.factor(d);
        if a == Attenuation::NONE {
            assert_eq!(f, 1.0, "NONE at {d}");
        }
    }
    // (Fixed: fuzz/corpus/attenuation/negative-zero-c1, where the constructors kept `c1 = -0.0`
    // and `factor(-0.0)` was `1 / (-0.0) = -∞`; they now store `+0.0`.)
    let mut ok: Vec<f32> = ds
        .iter()
        .copied()
        .filter(|d| d.is_finite() && *d >= 0.0)
        .collect();
    ok.sort_by(f32::total_cmp);
    let mut last: Option<(f32, f32)> = None;
    for &d in &ok {
        let f = a.factor(d);
        let top = if a.is_clamped() { 1.0 } else { f32::MAX };
        assert!((0.0..=top).contains(&f), "{a:?}: factor({d:e}) = {f:e}");
        if let Some((d0, f0)) = last {
            assert!(
                f <= f0,
                "{a:?}: factor({d0:e}) = {f0:e} < factor({d:e}) = {f:e}"
            );
        }
        last = Some((d, f));
        let dd = f64::from(d);
        // Documented (fuzz/corpus/attenuation/horner-overflow): `polynomial` evaluates
        // `c1 + d (c2 + d c3)`, whose inner sum overflows for coefficients near f32::MAX even
        // where the exact `1/q` is far inside f32's range (c2 = c3 = f32::MAX, d = 2^-24:
        // exact 2^-104, computed 0). Term by term would fail elsewhere (`d²` overflowing, and
        // `0 · ∞` where `c3 = 0`), so the crate keeps Horner's rule and says so.
        let horner_overflow = a
            .coefficients()
            .is_some_and(|[_, c2, c3]| f64::from(c2) + f64::from(c3) * dd > f64::from(f32::MAX));
        if f == 0.0 && !horner_overflow {
            let exact = if let Some([c1, c2, c3]) = a.coefficients() {
                1.0 / (f64::from(c1) + f64::from(c2) * dd + f64::from(c3) * dd * dd)
            } else if let Some(r) = a.radius() {
                let r = f64::from(r);
                if dd >= r * (1.0 - 1.0 / 1_048_576.0) {
                    0.0
                } else {
                    let w = 1.0 - (dd / r).powi(4);
                    w * w / (dd * dd + 1.0)
                }
            } else {
                1.0
            };
            assert!(
                exact < 2f64.powi(-126),
                "{a:?}: factor({d:e}) = 0, but the exact value {exact:e} is in f32's range"
            );
        }
    }
}

/// `factor_lanes::<L>` on `ds`, a chunk of `L::LANES` at a time: bit-identical to `factor`.
fn factor_lanes_match<L: Lane>(a: &Attenuation, ds: &[f32]) {
    for chunk in ds.chunks(L::LANES) {
        let f = a.factor_lanes(L::load(chunk));
        for (i, &d) in chunk.iter().enumerate() {
            assert!(
                same(f.lane(i), a.factor(d)),
                "factor_lanes::<{}>({d:e}) = {:e} != factor = {:e}",
                core::any::type_name::<L>(),
                f.lane(i),
                a.factor(d)
            );
        }
    }
}

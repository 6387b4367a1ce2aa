//! The `decode` target: every decoder of `phong::decode` on slices read from the fuzzer's bytes
//! by one reader per format ([`super::read`]'s `f16_bits`, `unorm8_byte`, `octahedral_coord`,
//! `sphere_map_coord`, `depth`, `inverse_projection`), against the `f64` transcriptions of
//! `phong_reference::codecs` ([`check`]). A new decoder is one more `fn` here, called from
//! [`check`], with its reader.
//!
//! # Properties
//! - lengths are checked before anything is written: the documented `Error` (the output, or
//!   the slice the others outvote; `ZeroWidth`, `NotRectangular`) and every output untouched;
//! - `f16_to_f32` is the binary16 value exactly (sign of zero included; NaN to NaN);
//! - `unorm8` and `rgba8` are `b / 255` correctly rounded (within half an ulp of it);
//! - `octahedral_normals`, for finite input, within `16·2⁻²⁴` of the `f64` decode per
//!   component (a unit vector); `sphere_map_normals`, for inputs of magnitude up to `2²⁰`,
//!   within the rounding of `1 - q/4` carried through its square root;
//!   `view_positions`, where `w` is well away from 0, within the rounding of each row's sum;
//! - lanes are independent: each pixel's output is the same bits when it is decoded alone.

use std::vec::Vec;

use phong::Error;
use phong::decode::{self, DepthRange};
use phong::glam::{DMat4, Mat4};
use phong_reference::{U, codecs};

use super::read::{
    Reader, depth, f16_bits, inverse_projection, len_near, octahedral_coord, sphere_map_coord,
    unorm8_byte,
};
use super::{mismatch, same};

/// What output slices are pre-filled with (a NaN no decoder makes).
const SENTINEL: f32 = f32::from_bits(0x7fc0_5eed);

/// `len` sentinels.
fn sentinels(len: usize) -> Vec<f32> {
    vec![SENTINEL; len]
}

/// Whether every value is still the sentinel.
fn untouched(v: &[Vec<f32>]) -> bool {
    v.iter()
        .flatten()
        .all(|x| x.to_bits() == SENTINEL.to_bits())
}

/// The check of `out = [x, y, z]` against `n` points, the outputs in order.
fn outputs(lens: [usize; 3], n: usize) -> Result<(), Error> {
    mismatch("out[0]", n, lens[0])?;
    mismatch("out[1]", n, lens[1])?;
    mismatch("out[2]", n, lens[2])
}

/// Runs `f` on sentinel outputs of `lens`: `Some(outputs)` if `want` is `Ok`, else checks the
/// error and that nothing was written.
fn run<const K: usize>(
    name: &str,
    lens: [usize; K],
    want: Result<(), Error>,
    f: impl FnOnce(&mut [Vec<f32>; K]) -> Result<(), Error>,
) -> Option<[Vec<f32>; K]> {
    let mut out = lens.map(sentinels);
    let got = f(&mut out);
    // (As they print: an error may carry a NaN, which `==` never equals.)
    assert_eq!(format!("{got:?}"), format!("{want:?}"), "{name}: result");
    if want.is_err() {
        assert!(
            untouched(&out),
            "{name}: wrote output, then returned {got:?}"
        );
        return None;
    }
    Some(out)
}

/// `f16_to_f32`: exact.
fn f16(r: &mut Reader, n: usize) {
    let src: Vec<u16> = (0..n).map(|_| f16_bits(r)).collect();
    let len = len_near(r, n);
    let Some([out]) = run("f16_to_f32", [len], mismatch("out", n, len), |[o]| {
        decode::f16_to_f32(&src, o)
    }) else {
        return;
    };
    for (&b, &got) in src.iter().zip(&out) {
        let want = codecs::f16(b);
        if want.is_nan() {
            assert!(got.is_nan(), "f16 {b:#06x}: {got}, not NaN");
        } else {
            assert!(
                f64::from(got) == want && got.is_sign_negative() == want.is_sign_negative(),
                "f16 {b:#06x}: {got:e} != {want:e}"
            );
        }
    }
}

/// `got` is `x` correctly rounded to `f32`: within half an ulp of it.
fn nearest(got: f32, x: f64, what: &str) {
    let err = (f64::from(got) - x).abs();
    let half_ulp = f64::from(got.abs().max(f32::MIN_POSITIVE)) * U;
    assert!(
        err <= half_ulp,
        "{what}: {got:e} is not the f32 nearest {x:e}"
    );
}

/// `unorm8` and `rgba8`: `b / 255`, correctly rounded.
fn unorm(r: &mut Reader, n: usize) {
    let src: Vec<u8> = (0..n).map(|_| unorm8_byte(r)).collect();
    let len = len_near(r, n);
    if let Some([out]) = run("unorm8", [len], mismatch("out", n, len), |[o]| {
        decode::unorm8(&src, o)
    }) {
        for (&b, &got) in src.iter().zip(&out) {
            nearest(got, codecs::unorm8(b), &format!("unorm8 {b}"));
        }
    }
    let texels: Vec<[u8; 4]> = (0..n)
        .map(|_| {
            [
                unorm8_byte(r),
                unorm8_byte(r),
                unorm8_byte(r),
                unorm8_byte(r),
            ]
        })
        .collect();
    let lens = [len_near(r, n), len_near(r, n), len_near(r, n)];
    if let Some(out) = run("rgba8", lens, outputs(lens, n), |[a, b, c]| {
        decode::rgba8(&texels, [a, b, c])
    }) {
        for (i, t) in texels.iter().enumerate() {
            for c in 0..3 {
                nearest(
                    out[c][i],
                    codecs::unorm8(t[c]),
                    &format!("rgba8 {t:?}[{c}]"),
                );
            }
        }
    }
}

/// The `(u, v)` slices of a normal decoder and the expected result of its length checks.
fn uv(
    r: &mut Reader,
    n: usize,
    coord: fn(&mut Reader) -> f32,
) -> ([Vec<f32>; 2], [usize; 3], Result<(), Error>) {
    let mut u: Vec<f32> = (0..n).map(|_| coord(r)).collect();
    let mut v: Vec<f32> = (0..n).map(|_| coord(r)).collect();
    u.truncate(len_near(r, n));
    v.resize(len_near(r, n), 0.5);
    let lens = [len_near(r, n), len_near(r, n), len_near(r, n)];
    // Two inputs: on a tie the first one's length wins, so the second is named.
    let want = mismatch("uv[1]", u.len(), v.len()).and_then(|()| outputs(lens, u.len()));
    ([u, v], lens, want)
}

/// Pixel `i` of a normal decoder's output, and the same pixel decoded alone, are the same bits.
fn alone(
    name: &str,
    decoder: fn([&[f32]; 2], [&mut [f32]; 3]) -> Result<(), Error>,
    uv: &[Vec<f32>; 2],
    out: &[Vec<f32>; 3],
    i: usize,
) {
    let (mut x, mut y, mut z) = ([0.0f32], [0.0f32], [0.0f32]);
    decoder([&uv[0][i..=i], &uv[1][i..=i]], [&mut x, &mut y, &mut z]).expect("lengths 1");
    assert!(
        same(x[0], out[0][i]) && same(y[0], out[1][i]) && same(z[0], out[2][i]),
        "{name} pixel {i}: ({}, {}, {}) alone, ({}, {}, {}) in the batch",
        x[0],
        y[0],
        z[0],
        out[0][i],
        out[1][i],
        out[2][i]
    );
}

/// `octahedral_normals` against the `f64` decode.
fn octahedral(r: &mut Reader, n: usize) {
    let (uv, lens, want) = uv(r, n, octahedral_coord);
    let Some(out) = run("octahedral_normals", lens, want, |[a, b, c]| {
        decode::octahedral_normals([&uv[0], &uv[1]], [a, b, c])
    }) else {
        return;
    };
    for i in 0..uv[0].len() {
        alone(
            "octahedral_normals",
            decode::octahedral_normals,
            &uv,
            &out,
            i,
        );
        let (u, v) = (uv[0][i], uv[1][i]);
        if !(u.is_finite() && v.is_finite()) {
            continue;
        }
        // A unit vector for every finite input (the docs' promise).
        let len = (0..3)
            .map(|c| f64::from(out[c][i]).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(
            (len - 1.0).abs() <= 8.0 * U,
            "octahedral ({u:e}, {v:e}): length {len}"
        );
        if !(u.abs() <= 1e30 && v.abs() <= 1e30) {
            continue;
        }
        let want = codecs::octahedral(f64::from(u), f64::from(v));
        for c in 0..3 {
            let err = (f64::from(out[c][i]) - want[c]).abs();
            assert!(
                err <= 16.0 * U,
                "octahedral ({u:e}, {v:e})[{c}]: {} vs {} (error {err:e})",
                out[c][i],
                want[c]
            );
        }
    }
}

/// `sphere_map_normals` against the `f64` decode.
fn sphere(r: &mut Reader, n: usize) {
    let (uv, lens, want) = uv(r, n, sphere_map_coord);
    let Some(out) = run("sphere_map_normals", lens, want, |[a, b, c]| {
        decode::sphere_map_normals([&uv[0], &uv[1]], [a, b, c])
    }) else {
        return;
    };
    for i in 0..uv[0].len() {
        alone(
            "sphere_map_normals",
            decode::sphere_map_normals,
            &uv,
            &out,
            i,
        );
        let (u, v) = (uv[0][i], uv[1][i]);
        if !(u.abs() <= 1_048_576.0 && v.abs() <= 1_048_576.0) {
            continue;
        }
        let want = codecs::sphere_map(f64::from(u), f64::from(v));
        let (fx, fy) = (4.0 * f64::from(u) - 2.0, 4.0 * f64::from(v) - 2.0);
        let q = fx * fx + fy * fy;
        // `1 - q/4` is within `δ` of its `f32` evaluation (each of `fx`, `fy`, their squares,
        // the sum and the difference rounds once), and `|√a - √b| <= √|a - b|`.
        let delta = 8.0 * U * (1.0 + q);
        let g = (1.0 - q / 4.0).max(0.0).sqrt();
        let tol = [
            fx.abs() * (delta.sqrt() + 4.0 * U * (1.0 + g)) + 4.0 * U,
            fy.abs() * (delta.sqrt() + 4.0 * U * (1.0 + g)) + 4.0 * U,
            4.0 * U * (1.0 + q),
        ];
        for c in 0..3 {
            let err = (f64::from(out[c][i]) - want[c]).abs();
            assert!(
                err <= tol[c],
                "sphere map ({u:e}, {v:e})[{c}]: {} vs {} (error {err:e} > {:e})",
                out[c][i],
                want[c],
                tol[c]
            );
        }
    }
}

/// `view_positions` against the `f64` inverse projection of each pixel's documented NDC.
fn view(r: &mut Reader, n: usize) {
    let inv: Mat4 = inverse_projection(r);
    let range = if r.bool() {
        DepthRange::ZeroToOne
    } else {
        DepthRange::MinusOneToOne
    };
    let width = match r.u8() % 6 {
        0 => 0,
        1 => n.max(1),
        2 => 1,
        3 => 1 + usize::from(r.u8() % 20),
        _ => (1..=n.max(1))
            .filter(|w| n.is_multiple_of(*w))
            .nth(usize::from(r.u8() % 4))
            .unwrap_or(1),
    };
    let d: Vec<f32> = (0..n).map(|_| depth(r)).collect();
    let lens = [len_near(r, n), len_near(r, n), len_near(r, n)];
    let want = match n.checked_rem(width) {
        None => Err(Error::ZeroWidth),
        Some(0) => outputs(lens, n),
        Some(_) => Err(Error::NotRectangular { len: n, width }),
    };
    let Some(out) = run("view_positions", lens, want, |[a, b, c]| {
        decode::view_positions(inv, range, width, &d, [a, b, c])
    }) else {
        return;
    };
    let height = n / width;
    let dinv: DMat4 = inv.as_dmat4();
    for j in 0..height {
        for i in 0..width {
            let k = j * width + i;
            // The documented NDC, in `f32` as the docs write it.
            let nx = (2 * i + 1) as f32 / width as f32 - 1.0;
            let ny = 1.0 - (2 * j + 1) as f32 / height as f32;
            let nz = match range {
                DepthRange::ZeroToOne => d[k],
                DepthRange::MinusOneToOne => d[k] * 2.0 - 1.0,
            };
            let ndc = [f64::from(nx), f64::from(ny), f64::from(nz)];
            if !ndc.iter().all(|x| x.is_finite()) || !inv.is_finite() {
                continue;
            }
            let (p, mag) = codecs::view_position(dinv, ndc);
            let w =
                (dinv.row(3) * phong::glam::DVec4::new(ndc[0], ndc[1], ndc[2], 1.0)).element_sum();
            // Each row's sum rounds 6 times in `f32`; skip where `w`'s rounding is near `w`.
            // (Plus `2⁻¹⁴⁷` absolute for the products that may round in the subnormal range.)
            let (ew, big) = (8.0 * U * mag[3] + 6e-45, 1e30);
            if !(w.abs() > 4.0 * ew && mag.iter().all(|&m| m < big)) {
                continue;
            }
            for c in 0..3 {
                // (Plus `2⁻¹⁴⁹`: the quotient itself may round in, or below, the subnormal
                // range: `1.7e-55` is `0` in `f32`.)
                let tol = (8.0 * U * mag[c] + 6e-45 + p[c].abs() * ew) / (w.abs() - ew)
                    + 4.0 * U * p[c].abs()
                    + f64::from(f32::from_bits(1));
                let got = f64::from(out[c][k]);
                // Beyond `f32`'s range the result may be `±∞`.
                if p[c].abs() + tol >= f64::from(f32::MAX) && got.is_infinite() {
                    continue;
                }
                assert!(
                    (got - p[c]).abs() <= tol,
                    "view_positions pixel ({i}, {j}) [{c}]: {got:e} vs {:e} (tol {tol:e}), depth {}, inverse {inv:?}",
                    p[c],
                    d[k]
                );
            }
        }
    }
}

/// Decodes a case and checks every decoder (module docs).
pub fn check(data: &[u8]) {
    let r = &mut Reader::new(data);
    let n = usize::from(r.u8() % 41);
    f16(r, n);
    unorm(r, n);
    octahedral(r, n);
    sphere(r, n);
    view(r, n);
}

//! The `encode` target: the sRGB encoders of `phong::encode` at every instruction-set level
//! this CPU has, on channels read by [`super::read::linear`] (values near the boundaries
//! between codes and near the curve's knee among them) after a tone curve, against the `f64`
//! transcription `phong_reference::codecs::srgb255` ([`check`]). A new encoder is one more
//! `fn` here, called from [`check`], with its reader.
//!
//! # Properties
//! - lengths are checked before anything is written (the documented `LengthMismatch`: `out`,
//!   or the channel the others outvote; every output byte untouched);
//! - every code is within 1 of the exact one, `round(255 · srgb(tone(max(c, 0))))` (NaN to 0),
//!   and equal to it unless that value lies within the module's `5e-4` (plus the tone curve's
//!   own rounding) of a boundary between codes; `srgb8_of` (`libm::powf`) likewise, within
//!   `1e-4` of a boundary;
//! - the levels agree: each level's code is the baseline's, but where both are within that
//!   margin of a boundary; `srgb8` is `srgb8_at` at the detected level, bit for bit;
//! - `rgba8_at` and `xrgb8888_at` are the channels' `srgb8_at` codes at the same level,
//!   packed (`[r, g, b, alpha]`, `r << 16 | g << 8 | b`), bit for bit.

use std::vec::Vec;

use phong::Error;
use phong::dispatch::Level;
use phong::encode::{self, ToneMap};
use phong_reference::codecs;

use super::read::{Reader, len_near, linear, tone_map};
use super::{levels, mismatch, outvote};

/// The exact code's value before rounding, `255 · srgb(tone(max(c, 0)))`.
fn exact(c: f32, curve: usize) -> f64 {
    let c = if c.is_nan() {
        0.0
    } else {
        f64::from(c).max(0.0)
    };
    codecs::srgb255(codecs::tone(curve, c))
}

/// Whether `e` lies within `margin` of a boundary between codes (`k + 1/2`).
fn near_boundary(e: f64, margin: f64) -> bool {
    (e - e.floor() - 0.5).abs() <= margin
}

/// The channels' length ([`outvote`]), then `out`'s.
fn channels(lens: [usize; 3], out: usize) -> Result<usize, Error> {
    let n = outvote(lens, ["rgb[0]", "rgb[1]", "rgb[2]"])?;
    mismatch("out", n, out)?;
    Ok(n)
}

/// Runs `f` on outputs of `len` values filled with each of two values: the result, and the
/// output if both runs succeed (the same bits both times) or `None` after checking that a
/// failing call wrote nothing.
fn run<T: Copy + PartialEq + std::fmt::Debug>(
    name: &str,
    len: usize,
    fills: [T; 2],
    want: Result<(), Error>,
    f: impl Fn(&mut [T]) -> Result<(), Error>,
) -> Option<Vec<T>> {
    let mut outs = fills.map(|v| vec![v; len]);
    for (o, fill) in outs.iter_mut().zip(fills) {
        let got = f(o);
        assert_eq!(format!("{got:?}"), format!("{want:?}"), "{name}: result");
        if want.is_err() {
            assert!(
                o.iter().all(|&x| x == fill),
                "{name}: wrote output, then returned {got:?}"
            );
        }
    }
    if want.is_err() {
        return None;
    }
    assert_eq!(
        outs[0], outs[1],
        "{name}: the output depends on what was there before"
    );
    let [a, _] = outs;
    Some(a)
}

/// `srgb8_at` at `level`: `Some(codes)` if the lengths are right.
fn srgb8(level: Level, c: &[f32], tone: ToneMap, len: usize) -> Option<Vec<u8>> {
    run(
        "srgb8_at",
        len,
        [0, 0xff],
        mismatch("out", c.len(), len),
        |o| encode::srgb8_at(level, c, tone, o),
    )
}

/// Decodes a case and checks every encoder (module docs).
pub fn check(data: &[u8]) {
    let r = &mut Reader::new(data);
    let n = usize::from(r.u8() % 41);
    let (tone, curve) = tone_map(r);
    let mut rgb: [Vec<f32>; 3] = [0, 1, 2].map(|_| (0..n).map(|_| linear(r)).collect());
    let alpha = r.u8();
    rgb[1].resize(len_near(r, n), 0.5);
    rgb[2].resize(len_near(r, n), 0.5);
    let (out_len, px_len) = (len_near(r, n), len_near(r, n));
    let margin = if curve == 0 { 5e-4 + 1e-5 } else { 5e-4 + 3e-4 };

    let levels = levels();
    let base = srgb8(Level::BASELINE, &rgb[0], tone, out_len);
    for &level in &levels {
        let Some(codes) = srgb8(level, &rgb[0], tone, out_len) else {
            continue;
        };
        for (i, (&c, &code)) in rgb[0].iter().zip(&codes).enumerate() {
            let e = exact(c, curve);
            let want = e.round();
            let near = near_boundary(e, margin);
            assert!(
                (f64::from(code) - want).abs() <= 1.0 && (near || f64::from(code) == want),
                "{:?} {tone:?} value {i}, {c:e}: code {code}, exact {e}",
                level.isa()
            );
            if let Some(b) = &base {
                assert!(
                    code == b[i] || near,
                    "{:?} {tone:?} {c:e}: code {code}, baseline {}",
                    level.isa(),
                    b[i]
                );
            }
        }
        // The packed pixels are the channels' codes at the same level.
        let want = channels([rgb[0].len(), rgb[1].len(), rgb[2].len()], px_len).map(|_| ());
        let codes: Option<[Vec<u8>; 3]> = want.ok().map(|()| {
            rgb.each_ref()
                .map(|c| srgb8(level, c, tone, c.len()).expect("lengths right"))
        });
        let chans = [&rgb[0][..], &rgb[1][..], &rgb[2][..]];
        let rgba = run("rgba8_at", px_len, [[0; 4], [0xff; 4]], want, |o| {
            encode::rgba8_at(level, chans, alpha, tone, o)
        });
        let xrgb = run("xrgb8888_at", px_len, [0, u32::MAX], want, |o| {
            encode::xrgb8888_at(level, chans, tone, o)
        });
        if let (Some(codes), Some(rgba), Some(xrgb)) = (codes, rgba, xrgb) {
            for i in 0..rgba.len() {
                let [cr, cg, cb] = [codes[0][i], codes[1][i], codes[2][i]];
                assert_eq!(rgba[i], [cr, cg, cb, alpha], "rgba8_at pixel {i}");
                let w = u32::from(cr) << 16 | u32::from(cg) << 8 | u32::from(cb);
                assert_eq!(xrgb[i], w, "xrgb8888_at pixel {i}");
            }
        }
    }
    // The detecting form is the `_at` form at the detected level.
    let detected = Level::detect_or_baseline();
    let auto = run(
        "srgb8_with",
        out_len,
        [0, 0xff],
        mismatch("out", n, out_len),
        |o| encode::srgb8_with(&rgb[0], tone, o),
    );
    assert_eq!(
        auto,
        srgb8(detected, &rgb[0], tone, out_len),
        "srgb8_with != srgb8_at(detected)"
    );
    // The scalar form, with `libm::powf`.
    for &c in &rgb[0] {
        let e = exact(c, 0);
        let code = encode::srgb8_of(c);
        assert!(
            f64::from(code) == e.round() || near_boundary(e, 1e-4),
            "srgb8_of({c:e}) = {code}, exact {e}"
        );
    }
}

//! `encode` against an `f64` transcription of the sRGB curve (IEC 61966-2-1): within one code
//! everywhere, exact for more than 99.9% of the `f32` values in `[0, 1]`, and on both sides of
//! every boundary between adjacent codes; at every instruction-set level of this CPU.

use phong::Error;
use phong::dispatch::{Isa, Level};
use phong::encode::{self, ToneMap};

/// The exact curve in `f64`: `round(255 · srgb(clamp(c, 0, 1)))`, NaN to 0.
fn exact(c: f32) -> u8 {
    if c.is_nan() {
        return 0;
    }
    let c = f64::from(c).clamp(0.0, 1.0);
    let s = if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    };
    (255.0 * s).round() as u8
}

/// The inverse curve in `f64`: the linear value whose sRGB value is `s`.
fn linear_of(s: f64) -> f64 {
    if s <= 0.04045 {
        s / 12.92
    } else {
        ((s + 0.055) / 1.055).powf(2.4)
    }
}

/// Every level up to the CPU's, each once (on aarch64 and wasm32 only the baseline).
fn levels() -> Vec<Level> {
    let mut l: Vec<Level> = [Isa::Baseline, Isa::Avx2Fma, Isa::Avx512]
        .into_iter()
        .map(|i| Level::detect().at_most(i))
        .collect();
    l.dedup_by_key(|l| l.isa());
    l
}

/// `srgb8_at(level)` of `xs`, for each level (`srgb8` is the detected one's:
/// `every_length_and_tone_curve`).
fn encode_all(xs: &[f32]) -> Vec<(&'static str, Vec<u8>)> {
    let mut all = Vec::new();
    for l in levels() {
        let mut out = vec![0u8; xs.len()];
        encode::srgb8_at(l, xs, ToneMap::None, &mut out).unwrap();
        all.push((isa_name(l.isa()), out));
    }
    all
}

fn isa_name(i: Isa) -> &'static str {
    match i {
        Isa::Baseline => "baseline",
        Isa::Avx2Fma => "avx2",
        _ => "avx512",
    }
}

#[test]
fn every_boundary_between_codes() {
    // The linear value where the code steps from k to k + 1, and the f32 values around it.
    let mut xs = Vec::new();
    for k in 0..255 {
        let b = linear_of((f64::from(k) + 0.5) / 255.0) as f32;
        let mut x = b;
        for _ in 0..4 {
            x = f32::from_bits(x.to_bits() - 1);
        }
        for _ in 0..9 {
            xs.push(x);
            x = f32::from_bits(x.to_bits() + 1);
        }
    }
    for (level, got) in encode_all(&xs) {
        for (x, g) in xs.iter().zip(&got) {
            let want = exact(*x);
            assert!(g.abs_diff(want) <= 1, "{level} {x:e}: {g} vs exact {want}");
        }
    }
    for x in &xs {
        assert!(
            encode::srgb8_of(*x).abs_diff(exact(*x)) <= 1,
            "scalar {x:e}"
        );
    }
}

/// How far `255 · srgb(c)` lies from the nearest rounding boundary, in codes.
fn to_boundary(c: f32) -> f64 {
    let c = f64::from(c).clamp(0.0, 1.0);
    let s = if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    };
    let v = 255.0 * s;
    (v - v.floor() - 0.5).abs()
}

/// The documented margin: a code can be off only where `255 · srgb(c)` is this close to a
/// boundary (the `pow` polynomial's `5e-7` times `255 · 1.055`, and the rounding after it).
const MARGIN: f64 = 5e-4;

#[test]
fn nearly_every_f32_in_0_1_is_exact() {
    // Every 97th f32 from 0 to 1 (a stride prime to the mantissa's structure): 11 million
    // values, every exponent and every part of the mantissa; every 389th (2.7 million)
    // unoptimized, which also runs under emulation in CI.
    let stride = if cfg!(debug_assertions) { 389 } else { 97 };
    let xs: Vec<f32> = (0..=1.0f32.to_bits())
        .step_by(stride)
        .map(f32::from_bits)
        .collect();
    for (level, got) in encode_all(&xs) {
        let mut wrong = 0usize;
        for (x, g) in xs.iter().zip(&got) {
            let want = exact(*x);
            assert!(g.abs_diff(want) <= 1, "{level} {x:e}: {g} vs exact {want}");
            if *g != want {
                wrong += 1;
                let d = to_boundary(*x);
                assert!(
                    d <= MARGIN,
                    "{level} {x:e}: {g} vs exact {want}, {d:e} codes from a boundary"
                );
            }
        }
        let share = wrong as f64 / xs.len() as f64;
        assert!(
            share <= 1e-3,
            "{level}: {wrong} of {} codes off by one",
            xs.len()
        );
        eprintln!(
            "{level}: {wrong} of {} codes off by one ({share:.1e})",
            xs.len()
        );
    }
}

#[test]
fn clamps_and_nan() {
    let xs = [
        -1.0,
        -0.0,
        0.0,
        1.0,
        1.5,
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::NAN,
        f32::MIN_POSITIVE,
        1e-45,
    ];
    for (level, got) in encode_all(&xs) {
        assert_eq!(got, [0, 0, 0, 255, 255, 255, 0, 0, 0, 0], "{level}");
    }
}

#[test]
fn every_length_and_tone_curve() {
    let reinhard = |c: f32| {
        if c.is_nan() {
            0.0
        } else {
            c.max(0.0) / (1.0 + c.max(0.0))
        }
    };
    let aces = |c: f32| {
        let c = f64::from(c.max(0.0));
        ((c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14)).min(1.0) as f32
    };
    for n in 0..40 {
        let xs: Vec<f32> = (0..n).map(|i| i as f32 * 0.37 - 1.0).collect();
        for (tone, curve) in [
            (ToneMap::None, &(|c: f32| c) as &dyn Fn(f32) -> f32),
            (ToneMap::Reinhard, &reinhard),
            (ToneMap::AcesFitted, &aces),
        ] {
            let mut out = vec![7u8; n];
            encode::srgb8_with(&xs, tone, &mut out).unwrap();
            for (x, g) in xs.iter().zip(&out) {
                let want = exact(curve(*x));
                assert!(g.abs_diff(want) <= 1, "{tone:?} {x}: {g} vs {want}");
            }
            let mut detected = vec![7u8; n];
            encode::srgb8_at(Level::detect(), &xs, tone, &mut detected).unwrap();
            assert_eq!(out, detected, "srgb8_with is srgb8_at the detected level");
            for l in levels() {
                let mut out = vec![7u8; n];
                encode::srgb8_at(l, &xs, tone, &mut out).unwrap();
                for (x, g) in xs.iter().zip(&out) {
                    let want = exact(curve(*x));
                    assert!(
                        g.abs_diff(want) <= 1,
                        "{:?} {tone:?} {x}: {g} vs {want}",
                        l.isa()
                    );
                }
            }
        }
    }
}

#[test]
fn packed_pixels() {
    let r = [0.0f32, 0.2, 0.5, 1.0, 3.0];
    let g = [1.0f32, 0.0, 0.5, 0.1, f32::NAN];
    let b = [0.5f32, 0.8, 0.0, 0.7, -2.0];
    let mut rgba = [[0u8; 4]; 5];
    encode::rgba8([&r, &g, &b], 200, ToneMap::None, &mut rgba).unwrap();
    let mut words = [0u32; 5];
    encode::xrgb8888([&r, &g, &b], ToneMap::None, &mut words).unwrap();
    for i in 0..5 {
        let want = [exact(r[i]), exact(g[i]), exact(b[i])];
        assert_eq!(rgba[i], [want[0], want[1], want[2], 200]);
        assert_eq!(
            words[i],
            u32::from(want[0]) << 16 | u32::from(want[1]) << 8 | u32::from(want[2])
        );
    }
}

#[test]
fn packed_pixels_are_the_channel_codes_at_every_level() {
    // 37 pixels (two full steps of 16 and a tail) of values across the curve, tone mapped.
    let ch = |k: f32| -> Vec<f32> {
        (0..37)
            .map(|i| (i as f32 * 0.071 + k).fract() * 1.3)
            .collect()
    };
    let (r, g, b) = (ch(0.0), ch(0.33), ch(0.71));
    for l in levels() {
        for tone in [ToneMap::None, ToneMap::Reinhard, ToneMap::AcesFitted] {
            let code = |c: &[f32]| {
                let mut out = vec![0u8; c.len()];
                encode::srgb8_at(l, c, tone, &mut out).unwrap();
                out
            };
            let (cr, cg, cb) = (code(&r), code(&g), code(&b));
            let mut rgba = vec![[0u8; 4]; 37];
            encode::rgba8_at(l, [&r, &g, &b], 9, tone, &mut rgba).unwrap();
            let mut words = vec![0u32; 37];
            encode::xrgb8888_at(l, [&r, &g, &b], tone, &mut words).unwrap();
            for i in 0..37 {
                assert_eq!(
                    rgba[i],
                    [cr[i], cg[i], cb[i], 9],
                    "{:?} {tone:?} {i}",
                    l.isa()
                );
                let w = u32::from(cr[i]) << 16 | u32::from(cg[i]) << 8 | u32::from(cb[i]);
                assert_eq!(words[i], w, "{:?} {tone:?} {i}", l.isa());
            }
        }
    }
}

#[test]
fn lengths_that_differ_are_errors_and_nothing_is_written() {
    let mut out = [9u8; 3];
    assert_eq!(
        encode::srgb8(&[0.5; 4], &mut out),
        Err(Error::LengthMismatch {
            slice: "out",
            expected: 4,
            found: 3
        })
    );
    assert_eq!(out, [9; 3]);
    let c = [0.5f32; 4];
    let mut words = [9u32; 4];
    assert_eq!(
        encode::xrgb8888([&c, &c[..3], &c], ToneMap::None, &mut words),
        Err(Error::LengthMismatch {
            slice: "rgb[1]",
            expected: 4,
            found: 3
        })
    );
    let mut rgba = [[9u8; 4]; 3];
    assert!(matches!(
        encode::rgba8([&c, &c, &c], 255, ToneMap::None, &mut rgba),
        Err(Error::LengthMismatch { slice: "out", .. })
    ));
    assert_eq!(words, [9; 4]);
    assert_eq!(rgba, [[9; 4]; 3]);
    for l in levels() {
        assert!(encode::srgb8_at(l, &[0.5; 4], ToneMap::None, &mut out).is_err());
        assert!(encode::xrgb8888_at(l, [&c, &c, &c], ToneMap::None, &mut words[..3]).is_err());
        assert!(encode::rgba8_at(l, [&c, &c, &c[..2]], 1, ToneMap::None, &mut rgba).is_err());
    }
    assert_eq!(out, [9; 3]);
    assert_eq!(words, [9; 4]);
    assert_eq!(rgba, [[9; 4]; 3]);
}

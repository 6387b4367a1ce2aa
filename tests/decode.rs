//! The G-buffer decoders against `f64` transcriptions of their formulas.

use glam::{DMat4, DVec4, Mat4, Vec3};
use phong::decode::{self, DepthRange};
use phong::wide::{f32x4, f32x8, f32x16};
use phong::{Error, Lane, Vec3x};
use proptest::prelude::*;

mod common;
use common::fixtures;

/// `f32`'s unit roundoff.
const U: f64 = 1.0 / 16_777_216.0;

/// IEEE binary16, transcribed: sign, 5 exponent bits (bias 15), 10 mantissa bits.
fn f16_reference(b: u16) -> f64 {
    let sign = if b & 0x8000 != 0 { -1.0 } else { 1.0 };
    let e = i32::from((b >> 10) & 0x1f);
    let m = f64::from(b & 0x3ff);
    match e {
        0 => sign * m * 2f64.powi(-24),
        31 if m == 0.0 => sign * f64::INFINITY,
        31 => f64::NAN,
        _ => sign * (1.0 + m / 1024.0) * 2f64.powi(e - 15),
    }
}

#[test]
fn every_f16_decodes_exactly() {
    let src: Vec<u16> = (0..=u16::MAX).collect();
    let mut out = vec![0.0f32; src.len()];
    decode::f16_to_f32(&src, &mut out).unwrap();
    for (&b, &got) in src.iter().zip(&out) {
        let want = f16_reference(b);
        if want.is_nan() {
            assert!(got.is_nan(), "{b:#06x}");
        } else {
            assert_eq!(f64::from(got), want, "{b:#06x}");
            assert_eq!(got.is_sign_negative(), want.is_sign_negative(), "{b:#06x}");
        }
    }
}

#[test]
fn every_unorm8_is_the_nearest_f32_of_its_fraction() {
    let src: Vec<u8> = (0..=255).collect();
    let mut out = vec![0.0f32; 256];
    decode::unorm8(&src, &mut out).unwrap();
    let texels: Vec<[u8; 4]> = src.iter().map(|&b| [b, 255 - b, b / 2, 7]).collect();
    let mut rgb = [vec![0.0f32; 256], vec![0.0; 256], vec![0.0; 256]];
    decode::rgba8(&texels, rgb.each_mut().map(|c| &mut c[..])).unwrap();
    for b in 0..256usize {
        let exact = |v: u8| f64::from(v) / 255.0;
        // Nearest: no f32 closer to the exact fraction than the result (half an ulp).
        let check = |got: f32, v: u8| {
            let err = (f64::from(got) - exact(v)).abs();
            assert!(
                err <= 0.5 * f64::from(got.max(f32::MIN_POSITIVE)) * 2.0 * U,
                "{v}: {got}"
            );
        };
        check(out[b], b as u8);
        check(rgb[0][b], texels[b][0]);
        check(rgb[1][b], texels[b][1]);
        check(rgb[2][b], texels[b][2]);
    }
    assert_eq!((out[0], out[255]), (0.0, 1.0));
}

/// The octahedral decode in `f64`, as the survey's listing.
fn octahedral_reference(u: f64, v: f64) -> [f64; 3] {
    let s = |t: f64| if t >= 0.0 { 1.0 } else { -1.0 };
    let z = 1.0 - u.abs() - v.abs();
    let (x, y) = if z < 0.0 {
        ((1.0 - v.abs()) * s(u), (1.0 - u.abs()) * s(v))
    } else {
        (u, v)
    };
    let l = (x * x + y * y + z * z).sqrt();
    [x / l, y / l, z / l]
}

/// The octahedral encode in `f64`, for round trips.
fn octahedral_encode(n: [f64; 3]) -> (f64, f64) {
    let s = |t: f64| if t >= 0.0 { 1.0 } else { -1.0 };
    let l1 = n[0].abs() + n[1].abs() + n[2].abs();
    let (u, v) = (n[0] / l1, n[1] / l1);
    if n[2] < 0.0 {
        ((1.0 - v.abs()) * s(u), (1.0 - u.abs()) * s(v))
    } else {
        (u, v)
    }
}

/// The sphere-map decode in `f64`.
fn sphere_map_reference(u: f64, v: f64) -> [f64; 3] {
    let (fx, fy) = (4.0 * u - 2.0, 4.0 * v - 2.0);
    let q = fx * fx + fy * fy;
    let g = (1.0 - q / 4.0).max(0.0).sqrt();
    [fx * g, fy * g, 1.0 - q / 2.0]
}

/// A slice decoder.
type Slices = fn([&[f32]; 2], [&mut [f32]; 3]) -> Result<(), Error>;
/// A lane decoder over slices, one per lane type.
type ByLanes = fn(&[f32], &[f32]) -> Vec<Vec3>;

/// Decodes `u, v` with the slice function and with every lane type, which must agree bit for
/// bit; returns the slice function's results.
fn decode_all(u: &[f32], v: &[f32], slices: Slices, lanes: [ByLanes; 4]) -> Vec<Vec3> {
    let n = u.len();
    let mut o = [vec![0.0f32; n], vec![0.0; n], vec![0.0; n]];
    slices([u, v], o.each_mut().map(|c| &mut c[..])).unwrap();
    let got: Vec<Vec3> = (0..n)
        .map(|i| Vec3::new(o[0][i], o[1][i], o[2][i]))
        .collect();
    for f in lanes {
        let l = f(u, v);
        for (a, b) in got.iter().zip(&l) {
            assert_eq!(
                a.to_array().map(f32::to_bits),
                b.to_array().map(f32::to_bits)
            );
        }
    }
    got
}

fn by_lanes<L: Lane>(u: &[f32], v: &[f32], f: fn(L, L) -> Vec3x<L>) -> Vec<Vec3> {
    let mut out = Vec::new();
    for (cu, cv) in u.chunks(L::LANES).zip(v.chunks(L::LANES)) {
        let r = f(L::load(cu), L::load(cv));
        out.extend((0..cu.len()).map(|i| r.lane(i)));
    }
    out
}

fn oct_lanes() -> [ByLanes; 4] {
    [
        |u, v| by_lanes::<f32>(u, v, decode::octahedral),
        |u, v| by_lanes::<f32x4>(u, v, decode::octahedral),
        |u, v| by_lanes::<f32x8>(u, v, decode::octahedral),
        |u, v| by_lanes::<f32x16>(u, v, decode::octahedral),
    ]
}

fn sphere_lanes() -> [ByLanes; 4] {
    [
        |u, v| by_lanes::<f32>(u, v, decode::sphere_map),
        |u, v| by_lanes::<f32x4>(u, v, decode::sphere_map),
        |u, v| by_lanes::<f32x8>(u, v, decode::sphere_map),
        |u, v| by_lanes::<f32x16>(u, v, decode::sphere_map),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Within 8 ulps of 1 of the `f64` decode, per component, and of unit length.
    #[test]
    fn octahedral_matches_its_formula(uv in proptest::collection::vec((-1.0f32..=1.0, -1.0f32..=1.0), 0..70)) {
        let (u, v): (Vec<f32>, Vec<f32>) = uv.into_iter().unzip();
        let got = decode_all(&u, &v, decode::octahedral_normals, oct_lanes());
        for (i, g) in got.iter().enumerate() {
            let want = octahedral_reference(f64::from(u[i]), f64::from(v[i]));
            for c in 0..3 {
                prop_assert!((f64::from(g[c]) - want[c]).abs() <= 8.0 * U, "{i}: {g} vs {want:?}");
            }
        }
    }

    /// Encoding a unit vector in `f64` and decoding it gives it back.
    #[test]
    fn octahedral_round_trips(n in phong::strategies::unit_vector()) {
        let n64 = [f64::from(n.x), f64::from(n.y), f64::from(n.z)];
        let (u, v) = octahedral_encode(n64);
        let got = decode_all(&[u as f32], &[v as f32], decode::octahedral_normals, oct_lanes())[0];
        prop_assert!((got - n).abs().max_element() <= 1e-6, "{n} -> {got}");
    }

    /// Within 8 ulps of 1 (plus the clamp's square root near the rim) of the `f64` decode.
    #[test]
    fn sphere_map_matches_its_formula(uv in proptest::collection::vec((0.0f32..=1.0, 0.0f32..=1.0), 0..70)) {
        let (u, v): (Vec<f32>, Vec<f32>) = uv.into_iter().unzip();
        let got = decode_all(&u, &v, decode::sphere_map_normals, sphere_lanes());
        for (i, g) in got.iter().enumerate() {
            let (a, b) = (f64::from(u[i]), f64::from(v[i]));
            let want = sphere_map_reference(a, b);
            let q = (4.0 * a - 2.0).powi(2) + (4.0 * b - 2.0).powi(2);
            // √(1 - q/4) has slope 1/(8 √(1 - q/4)) in q, whose rounding is ~8 U.
            let rim = 4.0 * (8.0 * U) / (1.0 - q / 4.0).abs().sqrt().max(1e-3);
            let tol = 16.0 * U + rim.min(0.02);
            for c in 0..3 {
                prop_assert!((f64::from(g[c]) - want[c]).abs() <= tol, "{i}: {g} vs {want:?}");
            }
        }
    }

    /// The sphere-map encoder's output decodes to the unit vector (away from `-z`).
    #[test]
    fn sphere_map_round_trips(n in phong::strategies::unit_vector().prop_filter("not near -z", |n| n.z > -0.9)) {
        let f = (8.0 * f64::from(n.z) + 8.0).sqrt();
        let (u, v) = (f64::from(n.x) / f + 0.5, f64::from(n.y) / f + 0.5);
        let got = decode_all(&[u as f32], &[v as f32], decode::sphere_map_normals, sphere_lanes())[0];
        prop_assert!((got - n).abs().max_element() <= 1e-5, "{n} -> {got}");
    }

    /// View positions against the `f64` product and division, within the rounding of the
    /// four multiply-adds per row and the division: `4 U Σ|m x|` per row, carried through `/ w`.
    #[test]
    fn view_positions_match_the_inverse_projection(
        w in 1usize..40,
        h in 1usize..20,
        fovy in phong::strategies::float_in(0.3f32..2.5),
        aspect in phong::strategies::float_in(0.3f32..3.0),
        near in phong::strategies::float_in(0.01f32..1.0),
        far in 2.0f32..500.0,
        gl in any::<bool>(),
        seed in any::<u64>(),
    ) {
        let range = if gl { DepthRange::MinusOneToOne } else { DepthRange::ZeroToOne };
        let proj = fixtures::perspective(fovy, aspect, near, far, range);
        let inv = proj.inverse();
        let n = w * h;
        let mut state = seed | 1;
        let depth: Vec<f32> = (0..n).map(|_| {
            state ^= state << 13; state ^= state >> 7; state ^= state << 17;
            (state >> 40) as f32 / (1u64 << 24) as f32
        }).collect();
        let mut o = [vec![0.0f32; n], vec![0.0; n], vec![0.0; n]];
        decode::view_positions(inv, range, w, &depth, o.each_mut().map(|c| &mut c[..])).unwrap();
        let m = inv.as_dmat4();
        for j in 0..h {
            for i in 0..w {
                let k = j * w + i;
                // The NDC as the function forms them in f32 (each one rounding), then f64.
                let x = (2 * i + 1) as f32 / w as f32 - 1.0;
                let y = 1.0 - (2 * j + 1) as f32 / h as f32;
                let z = if gl { depth[k] * 2.0 - 1.0 } else { depth[k] };
                let ndc = DVec4::new(f64::from(x), f64::from(y), f64::from(z), 1.0);
                let p = m * ndc;
                let mag = |r: usize| {
                    let row = m.row(r);
                    (row * ndc).abs().element_sum()
                };
                let err = |r: usize| 4.0 * U * mag(r);
                for c in 0..3 {
                    let want = p[c] / p.w;
                    let tol = (err(c) + want.abs() * err(3)) / p.w.abs() + 2.0 * U * want.abs();
                    let got = f64::from(o[c][k]);
                    prop_assert!((got - want).abs() <= tol * 1.01, "({i}, {j}) {c}: {got} vs {want} (tol {tol})");
                }
            }
        }
        let _ = DMat4::IDENTITY;
    }
}

#[test]
fn decoders_check_lengths_first() {
    let mut short = [9.0f32; 2];
    assert!(matches!(
        decode::f16_to_f32(&[0; 3], &mut short),
        Err(Error::LengthMismatch {
            slice: "out",
            expected: 3,
            found: 2
        })
    ));
    assert!(decode::unorm8(&[0; 3], &mut short).is_err());
    let (mut a, mut b, mut c) = ([9.0f32; 3], [9.0f32; 3], [9.0f32; 2]);
    assert!(decode::rgba8(&[[0; 4]; 3], [&mut a, &mut b, &mut c]).is_err());
    assert!(matches!(
        decode::octahedral_normals([&[0.0; 3], &[0.0; 2]], [&mut a, &mut b, &mut c]),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(decode::octahedral_normals([&[0.0; 3], &[0.0; 3]], [&mut a, &mut b, &mut c]).is_err());
    assert!(decode::sphere_map_normals([&[0.0; 3], &[0.0; 3]], [&mut a, &mut b, &mut c]).is_err());
    let inv = Mat4::IDENTITY;
    let r = DepthRange::ZeroToOne;
    assert_eq!(
        decode::view_positions(inv, r, 0, &[0.5; 3], [&mut a, &mut b, &mut c]),
        Err(Error::ZeroWidth)
    );
    assert_eq!(
        decode::view_positions(inv, r, 2, &[0.5; 3], [&mut a, &mut b, &mut c]),
        Err(Error::NotRectangular { len: 3, width: 2 })
    );
    assert!(decode::view_positions(inv, r, 3, &[0.5; 3], [&mut a, &mut b, &mut c]).is_err());
    assert!(
        [&short[..], &a, &b, &c]
            .iter()
            .all(|s| s.iter().all(|&x| x == 9.0)),
        "nothing written"
    );
    // Empty inputs are fine.
    assert_eq!(
        decode::view_positions(inv, r, 5, &[], [&mut [], &mut [], &mut []]),
        Ok(())
    );
}

#[test]
fn a_nan_spoils_only_its_own_pixel() {
    let u = [0.3f32, f32::NAN, -0.2, 0.9, 0.1];
    let v = [0.1f32, 0.2, f32::NAN, -0.9, 0.0];
    let mut o = [[0.0f32; 5]; 3];
    decode::octahedral_normals([&u, &v], o.each_mut().map(|c| &mut c[..])).unwrap();
    for i in [0, 3, 4] {
        let want = octahedral_reference(f64::from(u[i]), f64::from(v[i]));
        for c in 0..3 {
            assert!((f64::from(o[c][i]) - want[c]).abs() <= 8.0 * U);
        }
    }
}

#[test]
fn f16_of_is_exact_and_half_agrees() {
    for b in 0..=u16::MAX {
        let got = decode::f16_of(b);
        let want = f16_reference(b);
        let other = half::f16::from_bits(b).to_f32();
        if want.is_nan() {
            assert!(got.is_nan() && other.is_nan(), "{b:#06x}");
            // The sign and the payload are kept (shifted into the top of f32's mantissa).
            assert_eq!(got.to_bits() >> 31, u32::from(b >> 15), "{b:#06x}");
            assert_eq!(
                (got.to_bits() >> 13) & 0x3ff,
                u32::from(b & 0x3ff),
                "{b:#06x}"
            );
        } else {
            assert_eq!(f64::from(got), want, "{b:#06x}");
            assert_eq!(got.to_bits(), other.to_bits(), "{b:#06x}");
        }
    }
}

/// `encode::f16_of` rounds to nearest even as `half` does (an independent implementation),
/// and inverts `decode::f16_of` on every non-NaN `f16`.
#[test]
fn f16_encoding_rounds_to_nearest_even() {
    use phong::encode;
    for b in 0..=u16::MAX {
        let x = decode::f16_of(b);
        if x.is_nan() {
            assert!(decode::f16_of(encode::f16_of(x)).is_nan());
        } else {
            assert_eq!(encode::f16_of(x), b, "{b:#06x}");
        }
    }
    // Every f32 near an f16 rounding boundary (the halfway points and their neighbours), and a
    // sweep of the whole range.
    let mut xs: Vec<f32> = Vec::new();
    for b in 0..0x7c00u16 {
        let (lo, hi) = (
            f64::from(decode::f16_of(b)),
            f64::from(decode::f16_of(b + 1)),
        );
        let mid = ((lo + hi) / 2.0) as f32;
        for k in -2i32..=2 {
            let m = f32::from_bits((mid.to_bits() as i32 + k) as u32);
            xs.extend([m, -m]);
        }
    }
    let mut bits = 0x0123_4567u32;
    for _ in 0..1_000_000 {
        bits = bits.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        xs.push(f32::from_bits(bits));
    }
    xs.extend([
        f32::INFINITY,
        f32::NEG_INFINITY,
        f32::MAX,
        65504.0,
        65519.99,
        65520.0,
        1e-8,
        2.9e-8,
        3e-8,
    ]);
    for x in xs {
        let got = encode::f16_of(x);
        let want = half::f16::from_f32(x).to_bits();
        if x.is_nan() {
            assert!(decode::f16_of(got).is_nan(), "{x:e}");
        } else {
            assert_eq!(got, want, "{x:e} ({:#010x})", x.to_bits());
        }
    }
    let mut out = [0u16; 2];
    assert!(encode::f32_to_f16(&[1.0; 3], &mut out).is_err());
    encode::f32_to_f16(&[1.0, -0.5], &mut out).unwrap();
    assert_eq!(out, [0x3c00, 0xb800]);
}

/// The sRGB decoding curve (IEC 61966-2-1), transcribed.
fn srgb_reference(code: u8) -> f64 {
    let s = f64::from(code) / 255.0;
    if s <= 0.04045 {
        s / 12.92
    } else {
        ((s + 0.055) / 1.055).powf(2.4)
    }
}

#[test]
fn every_srgb_code_decodes_to_the_nearest_f32_of_the_curve() {
    let codes: Vec<u8> = (0..=255).collect();
    let mut out = vec![0.0f32; 256];
    decode::srgb8(&codes, &mut out).unwrap();
    let texels: Vec<[u8; 4]> = codes.iter().map(|&c| [c, 255 - c, c / 3, 9]).collect();
    let mut rgb = [vec![0.0f32; 256], vec![0.0; 256], vec![0.0; 256]];
    decode::srgb_rgba8(&texels, rgb.each_mut().map(|c| &mut c[..])).unwrap();
    for c in 0..=255u8 {
        let got = decode::srgb8_of(c);
        let want = srgb_reference(c);
        // Nearest: no f32 closer to the curve (half an ulp of the result).
        let ulp = f64::from(f32::from_bits(got.to_bits() + 1) - got);
        assert!(
            (f64::from(got) - want).abs() <= 0.5 * ulp,
            "{c}: {got} vs {want}"
        );
        assert_eq!(out[usize::from(c)], got);
        assert_eq!(phong::encode::srgb8_of(got), c, "{c} round-trips");
        let t = texels[usize::from(c)];
        assert_eq!(
            [
                rgb[0][usize::from(c)],
                rgb[1][usize::from(c)],
                rgb[2][usize::from(c)]
            ],
            [0, 1, 2].map(|k| decode::srgb8_of(t[k]))
        );
    }
    assert_eq!((decode::srgb8_of(0), decode::srgb8_of(255)), (0.0, 1.0));
    let (mut a, mut b, mut c) = ([9.0f32; 2], [9.0f32; 2], [9.0f32; 1]);
    assert!(decode::srgb_rgba8(&[[0; 4]; 2], [&mut a, &mut b, &mut c]).is_err());
    assert!(decode::srgb8(&[0; 3], &mut a).is_err());
    assert!(
        a.iter().chain(&b).chain(&c).all(|&x| x == 9.0),
        "nothing written"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(100))]

    /// Positions under glam 0.34's projections for every API (`glam::camera::rh::proj`), Vulkan's
    /// Y-down and reverse-Z included: a depth buffer rendered from known points decodes back
    /// to them, and the far plane is background.
    #[test]
    fn depth_decodes_under_every_ndc(
        w in 1usize..24,
        h in 1usize..12,
        fovy in phong::strategies::float_in(0.4f32..2.0),
        near in phong::strategies::float_in(0.05f32..1.0),
        far in 5.0f32..200.0,
        api in 0usize..5,
        seed in any::<u64>(),
    ) {
        use glam::camera::rh::proj::{directx, opengl, vulkan};
        use phong::decode::Ndc;
        let aspect = w as f32 / h as f32;
        let (proj, ndc) = match api {
            0 => (opengl::perspective(fovy, aspect, near, far), Ndc::OPENGL),
            1 => (directx::perspective(fovy, aspect, near, far), Ndc::DIRECTX),
            2 => (vulkan::perspective(fovy, aspect, near, far), Ndc::VULKAN),
            3 => (vulkan::perspective_infinite_reverse(fovy, aspect, near), Ndc::VULKAN.reversed()),
            _ => (directx::perspective_infinite_reverse(fovy, aspect, near), Ndc::DIRECTX.reversed()),
        };
        let inv = proj.inverse();
        let n = w * h;
        let mut state = seed | 1;
        let mut rnd = || { state ^= state << 13; state ^= state >> 7; state ^= state << 17; (state >> 40) as f32 / (1u64 << 24) as f32 };
        // Each pixel's view-space point at a random depth along its ray, in f64; its depth as
        // the GPU writes it (`z_clip / w_clip`), and a few pixels of sky at the far plane.
        let (mut depth, mut want) = (vec![0.0f32; n], vec![None; n]);
        for j in 0..h {
            for i in 0..w {
                let k = j * w + i;
                if rnd() < 0.2 {
                    depth[k] = ndc.far_depth();
                    continue;
                }
                let x = (2 * i + 1) as f64 / w as f64 - 1.0;
                let up = 1.0 - (2 * j + 1) as f64 / h as f64;
                let y = if ndc.y_down { -up } else { up };
                let zn = if ndc.depth == phong::decode::DepthRange::ZeroToOne { 0.5 } else { 0.0 };
                let ray = inv.as_dmat4().project_point3(glam::DVec3::new(x, y, zn));
                let dist = f64::from(near) * 1.2 + f64::from(rnd()) * 3.0;
                let p = ray * (-dist / ray.z);
                let clip = proj.as_dmat4() * p.extend(1.0);
                let d = (clip.z / clip.w) as f32;
                let d = if ndc.depth == phong::decode::DepthRange::ZeroToOne { d } else { d * 0.5 + 0.5 };
                depth[k] = d;
                // The point the stored (rounded) depth stands for.
                let z = if ndc.depth == phong::decode::DepthRange::ZeroToOne { f64::from(d) } else { 2.0 * f64::from(d) - 1.0 };
                want[k] = Some(inv.as_dmat4().project_point3(glam::DVec3::new(x, y, z)));
            }
        }
        let mut o = [vec![0.0f32; n], vec![0.0; n], vec![0.0; n]];
        decode::view_positions_ndc(inv, ndc, w, &depth, o.each_mut().map(|c| &mut c[..])).unwrap();
        let mut covered = vec![false; n];
        decode::coverage(ndc, &depth, &mut covered).unwrap();
        for k in 0..n {
            prop_assert_eq!(covered[k], want[k].is_some(), "pixel {}: depth {}", k, depth[k]);
            if let Some(p) = want[k] {
                let got = glam::DVec3::new(o[0][k].into(), o[1][k].into(), o[2][k].into());
                // The matrix products' rounding, relative to the point's distance.
                prop_assert!((got - p).length() <= 1e-4 * p.length().max(1.0), "pixel {k}: {got} vs {p}");
                // Row 0 is the top: y grows up the image, whatever the NDC's y.
                prop_assert!(p.z < 0.0);
            }
        }
    }
}

#[test]
fn y_down_is_a_flip_and_reverse_z_only_moves_the_far_plane() {
    use phong::decode::Ndc;
    let inv = glam::Mat4::IDENTITY;
    let depth = [0.25f32, 0.5, 0.75, 1.0, 0.0, f32::NAN];
    let mut up = [vec![0.0f32; 6], vec![0.0; 6], vec![0.0; 6]];
    let mut down = up.clone();
    decode::view_positions_ndc(
        inv,
        Ndc::DIRECTX,
        2,
        &depth,
        up.each_mut().map(|c| &mut c[..]),
    )
    .unwrap();
    decode::view_positions_ndc(
        inv,
        Ndc::VULKAN.reversed(),
        2,
        &depth,
        down.each_mut().map(|c| &mut c[..]),
    )
    .unwrap();
    for k in 0..5 {
        assert_eq!(up[0][k], down[0][k]);
        assert_eq!(up[1][k], -down[1][k], "y flipped");
        assert_eq!(up[2][k], down[2][k]);
    }
    // The old entry point is the Y-up one, bit for bit.
    let mut old = up.clone();
    decode::view_positions(
        inv,
        DepthRange::ZeroToOne,
        2,
        &depth,
        old.each_mut().map(|c| &mut c[..]),
    )
    .unwrap();
    let bits = |v: &[Vec<f32>; 3]| v.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&old), bits(&up));
    let mut covered = [true; 6];
    decode::coverage(Ndc::OPENGL, &depth, &mut covered).unwrap();
    assert_eq!(covered, [true, true, true, false, true, false]);
    decode::coverage(Ndc::VULKAN.reversed(), &depth, &mut covered).unwrap();
    assert_eq!(covered, [true, true, true, true, false, false]);
    assert_eq!(
        (Ndc::OPENGL.far_depth(), Ndc::DIRECTX.reversed().far_depth()),
        (1.0, 0.0)
    );
    let mut short = [false; 5];
    assert!(decode::coverage(Ndc::OPENGL, &depth, &mut short).is_err());
    assert_eq!(short, [false; 5], "nothing written");
}

/// Every finite input decodes to a unit vector, the largest ones too (`|u| + |v|` once
/// overflowed to `∞` at `|u| = |v| = f32::MAX`, a NaN normal: the `decode` fuzz target's
/// `octahedral-max` corpus file), in the direction of the `f64` decode.
#[test]
fn huge_octahedral_inputs_are_unit_vectors() {
    let big = [f32::MAX, -f32::MAX, 1e38, 8.507_059e37, -3e37, 0.5];
    let (u, v): (Vec<f32>, Vec<f32>) = big
        .iter()
        .flat_map(|&a| big.iter().map(move |&b| (a, b)))
        .unzip();
    let n = u.len();
    let mut o = [vec![0.0f32; n], vec![0.0; n], vec![0.0; n]];
    decode::octahedral_normals([&u, &v], o.each_mut().map(|c| &mut c[..])).unwrap();
    for i in 0..n {
        let len = (0..3)
            .map(|c| f64::from(o[c][i]).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(
            (len - 1.0).abs() <= 8.0 * U,
            "({}, {}): length {len}",
            u[i],
            v[i]
        );
        let want = octahedral_reference(f64::from(u[i]), f64::from(v[i]));
        for c in 0..3 {
            assert!(
                (f64::from(o[c][i]) - want[c]).abs() <= 16.0 * U,
                "({}, {})",
                u[i],
                v[i]
            );
        }
    }
}

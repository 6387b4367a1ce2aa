//! Normals through their texel formats: the encoders (`encode::octahedral_rg`,
//! `encode::sphere_map_rg`) and decoders (`decode::octahedral_rg`, `decode::sphere_map_rg`) of
//! `RG8_UNORM`, `RG16_UNORM`, `RG8_SNORM`, `RG16F` and `RG32F`: each decoder against an `f64`
//! transcription of its format and encoding, every round trip within the angle the docs state
//! (measured in `f64`), the codes of zero and NaN normals, lane types bit for bit.

#![allow(clippy::needless_range_loop)]

use glam::{DVec3, Vec3};
use phong::decode::{self, Rg};
use phong::encode::{self, RgMut};
use phong::wide::{f32x4, f32x8, f32x16};
use phong::{Lane, Vec3x};
use proptest::prelude::*;

/// The texel formats.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Format {
    Rg8Unorm,
    Rg8Snorm,
    Rg16Unorm,
    Rg16Float,
    Rg32Float,
}

const FORMATS: [Format; 5] = [
    Format::Rg8Unorm,
    Format::Rg8Snorm,
    Format::Rg16Unorm,
    Format::Rg16Float,
    Format::Rg32Float,
];

/// The stated round-trip bounds, degrees: `[octahedral, sphere map with N.z >= 0, sphere map]`
/// (`encode::octahedral_rg`'s and `encode::sphere_map_rg`'s tables).
fn bound(f: Format) -> [f64; 3] {
    match f {
        Format::Rg8Unorm | Format::Rg8Snorm => [1.0, 0.95, 13.0],
        Format::Rg16Unorm => [0.004, 0.004, 0.8],
        Format::Rg16Float => [0.065, 0.05, 3.1],
        Format::Rg32Float => [0.00003, 0.00004, 0.08],
    }
}

/// The texels of one format, owned.
enum Texels {
    U8(Vec<[u8; 2]>),
    I8(Vec<[i8; 2]>),
    U16(Vec<[u16; 2]>, bool),
    F32(Vec<[f32; 2]>),
}

/// Encodes `n` into format `f` (octahedral or sphere map) and decodes it back.
fn round_trip(f: Format, sphere: bool, n: &[Vec3]) -> (Texels, Vec<Vec3>) {
    let k = n.len();
    let [x, y, z] = [0, 1, 2].map(|c| n.iter().map(|v| v[c]).collect::<Vec<f32>>());
    let normals = [&x[..], &y[..], &z[..]];
    let enc = |out: RgMut| {
        if sphere {
            encode::sphere_map_rg(normals, out)
        } else {
            encode::octahedral_rg(normals, out)
        }
        .unwrap()
    };
    let texels = match f {
        Format::Rg8Unorm => {
            let mut t = vec![[0u8; 2]; k];
            enc(RgMut::Rg8Unorm(&mut t));
            Texels::U8(t)
        }
        Format::Rg8Snorm => {
            let mut t = vec![[0i8; 2]; k];
            enc(RgMut::Rg8Snorm(&mut t));
            Texels::I8(t)
        }
        Format::Rg16Unorm | Format::Rg16Float => {
            let mut t = vec![[0u16; 2]; k];
            let float = f == Format::Rg16Float;
            enc(if float {
                RgMut::Rg16Float(&mut t)
            } else {
                RgMut::Rg16Unorm(&mut t)
            });
            Texels::U16(t, float)
        }
        Format::Rg32Float => {
            let mut t = vec![[0f32; 2]; k];
            enc(RgMut::Rg32Float(&mut t));
            Texels::F32(t)
        }
    };
    let out = decoded(&texels, sphere);
    (texels, out)
}

/// The crate's decoders on `texels`.
fn decoded(texels: &Texels, sphere: bool) -> Vec<Vec3> {
    let rg = match texels {
        Texels::U8(t) => Rg::Rg8Unorm(t),
        Texels::I8(t) => Rg::Rg8Snorm(t),
        Texels::U16(t, false) => Rg::Rg16Unorm(t),
        Texels::U16(t, true) => Rg::Rg16Float(t),
        Texels::F32(t) => Rg::Rg32Float(t),
    };
    let k = rg.len();
    let mut o = [vec![0.0f32; k], vec![0.0; k], vec![0.0; k]];
    let out = o.each_mut().map(|c| &mut c[..]);
    if sphere {
        decode::sphere_map_rg(rg, out).unwrap();
    } else {
        decode::octahedral_rg(rg, out).unwrap();
    }
    (0..k)
        .map(|i| Vec3::new(o[0][i], o[1][i], o[2][i]))
        .collect()
}

/// Texel `i` as the signed form `t` in `[-1, 1]²`, in `f64`, as the formats define it.
fn signed64(texels: &Texels, i: usize) -> [f64; 2] {
    match texels {
        Texels::U8(t) => t[i].map(|c| 2.0 * f64::from(c) / 255.0 - 1.0),
        Texels::I8(t) => t[i].map(|c| (f64::from(c) / 127.0).max(-1.0)),
        Texels::U16(t, false) => t[i].map(|c| 2.0 * f64::from(c) / 65535.0 - 1.0),
        Texels::U16(t, true) => t[i].map(|c| half::f16::from_bits(c).to_f64()),
        Texels::F32(t) => t[i].map(f64::from),
    }
}

/// The octahedral and sphere-map decodes in `f64`, from the signed form.
fn decode64(t: [f64; 2], sphere: bool) -> DVec3 {
    if sphere {
        let (fx, fy) = (2.0 * t[0], 2.0 * t[1]);
        let q = fx * fx + fy * fy;
        let g = (1.0 - q / 4.0).max(0.0).sqrt();
        DVec3::new(fx * g, fy * g, 1.0 - q / 2.0)
    } else {
        let s = |x: f64| if x >= 0.0 { 1.0 } else { -1.0 };
        let (u, v) = (t[0], t[1]);
        let z = 1.0 - u.abs() - v.abs();
        let (x, y) = if z < 0.0 {
            ((1.0 - v.abs()) * s(u), (1.0 - u.abs()) * s(v))
        } else {
            (u, v)
        };
        DVec3::new(x, y, z).normalize()
    }
}

/// The angle between `a` and `b`, degrees, in `f64`.
fn angle(a: DVec3, b: DVec3) -> f64 {
    let (a, b) = (a.normalize(), b.normalize());
    a.cross(b).length().atan2(a.dot(b)).to_degrees()
}

/// Unit vectors of every region: random, the axes and octants' edges, around both poles.
fn unit() -> impl Strategy<Value = Vec3> {
    prop_oneof![
        4 => phong::strategies::unit_vector(),
        1 => (0usize..26).prop_map(|k| {
            let c = |d: usize| [-1.0f32, 0.0, 1.0][d % 3];
            Vec3::new(c(k), c(k / 3), c(k / 9)).try_normalize().unwrap_or(Vec3::NEG_Z)
        }),
        1 => (0.0f32..0.2, 0.0f32..std::f32::consts::TAU, any::<bool>()).prop_map(|(t, a, up)| {
            let z = if up { t.cos() } else { -t.cos() };
            Vec3::new(t.sin() * a.cos(), t.sin() * a.sin(), z).normalize()
        }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Every round trip within its stated angle, every decode within rounding of the `f64`
    /// transcription of its format and encoding.
    #[test]
    fn round_trips_are_within_the_stated_angles(n in proptest::collection::vec(unit(), 1..40)) {
        for f in FORMATS {
            for sphere in [false, true] {
                let (texels, out) = round_trip(f, sphere, &n);
                for i in 0..n.len() {
                    let a = angle(n[i].as_dvec3(), out[i].as_dvec3());
                    let b = bound(f);
                    let stated = if !sphere { b[0] } else if n[i].z >= 0.0 { b[1] } else { b[2] };
                    prop_assert!(a <= stated, "{f:?} sphere {sphere}: {} -> {} ({a}° > {stated}°)", n[i], out[i]);
                    // The decode against its f64 transcription.
                    let want = decode64(signed64(&texels, i), sphere);
                    // The sphere map's √(1 - q/4) has slope 1/(8 g) in q, whose rounding is
                    // a few ulps of 4: its error grows toward the rim (g → 0).
                    let g = ((1.0 + want.z) / 2.0).max(0.0).sqrt();
                    let tol = if sphere { 1e-6 + (4e-7 / g.max(1e-300)).min(0.05) } else { 4e-7 };
                    prop_assert!((out[i].as_dvec3() - want).abs().max_element() <= tol, "{f:?} sphere {sphere}: decode {} vs {want}", out[i]);
                }
            }
        }
    }

    /// The lane encoders give every lane type the same bits.
    #[test]
    fn lane_encoders_agree_bit_for_bit(n in proptest::collection::vec(unit(), 16)) {
        fn lanes<L: Lane>(n: &[Vec3]) -> Vec<[u32; 4]> {
            n.chunks(L::LANES).flat_map(|c| {
                let col = |k: usize| L::load(&c.iter().map(|v| v[k]).collect::<Vec<_>>());
                let v = Vec3x::new(col(0), col(1), col(2));
                let (ou, ov) = encode::octahedral(v);
                let (su, sv) = encode::sphere_map(v);
                (0..c.len()).map(move |i| [ou, ov, su, sv].map(|x| x.lane(i).to_bits())).collect::<Vec<_>>()
            }).collect()
        }
        let want = lanes::<f32>(&n);
        prop_assert_eq!(&lanes::<f32x4>(&n), &want);
        prop_assert_eq!(&lanes::<f32x8>(&n), &want);
        prop_assert_eq!(&lanes::<f32x16>(&n), &want);
    }
}

/// Around `-z`, where the sphere map is singular and its worst cases are (the rounding of
/// `|t|` just below 1, worst where `|x| = |y|`), every format within its stated bound: a
/// deterministic sweep of the angle from `-z` (1e-9 to 0.3 rad, log-spaced) and the azimuth.
#[test]
fn sphere_map_round_trips_near_minus_z_are_within_the_stated_angles() {
    let mut n = Vec::new();
    for i in 0..400 {
        let t = 10f64.powf(-9.0 + 8.5 * f64::from(i) / 399.0);
        for j in 0..50 {
            // The diagonals (j = 0, 1) and the azimuth between.
            let a = std::f64::consts::FRAC_PI_4 * f64::from(j % 2 * 2 + 1)
                + if j < 2 { 0.0 } else { 0.1237 * f64::from(j) };
            let v = DVec3::new(t.sin() * a.cos(), t.sin() * a.sin(), -t.cos());
            n.push(v.as_vec3().normalize());
        }
    }
    for f in FORMATS {
        let (_, out) = round_trip(f, true, &n);
        let worst = (0..n.len())
            .map(|i| angle(n[i].as_dvec3(), out[i].as_dvec3()))
            .fold(0.0, f64::max);
        assert!(worst <= bound(f)[2], "{f:?}: {worst}° > {}°", bound(f)[2]);
    }
}

/// The lane forms invert the decoders' lane forms: `decode(encode(n))` within the `RG32F`
/// bounds, and the encoders take any length.
#[test]
fn lane_forms_invert_each_other() {
    for n in [
        Vec3::X,
        Vec3::new(0.3, -0.4, 0.866_025_4),
        Vec3::new(-0.6, 0.0, -0.8),
    ] {
        for scale in [1.0f32, 3.0, 1e-20] {
            let v = Vec3x::<f32>::from(n * scale);
            let (u, w) = encode::octahedral(v);
            let back = decode::octahedral(u, w).lane(0);
            assert!(
                angle(n.as_dvec3(), back.as_dvec3()) <= 0.00003,
                "{n} x {scale}"
            );
            let (u, w) = encode::sphere_map(v);
            let back = decode::sphere_map(u, w).lane(0);
            assert!(
                angle(n.as_dvec3(), back.as_dvec3()) <= 0.05,
                "{n} x {scale}"
            );
        }
    }
}

/// Zero, NaN and infinite normals get the code of `+z` in every format (the docs' table), and
/// `-z` is a code of the sphere map's rim.
#[test]
fn degenerate_normals_have_defined_codes() {
    let bad = [
        Vec3::ZERO,
        Vec3::new(f32::NAN, 0.0, 1.0),
        Vec3::new(0.0, f32::INFINITY, 0.0),
        Vec3::splat(f32::NEG_INFINITY),
    ];
    for sphere in [false, true] {
        for f in FORMATS {
            let (texels, out) = round_trip(f, sphere, &bad);
            for i in 0..bad.len() {
                match &texels {
                    Texels::U8(t) => assert_eq!(t[i], [128, 128], "{f:?}"),
                    Texels::I8(t) => assert_eq!(t[i], [0, 0], "{f:?}"),
                    Texels::U16(t, false) => assert_eq!(t[i], [32768, 32768], "{f:?}"),
                    Texels::U16(t, true) => assert_eq!(t[i], [0, 0], "{f:?}"),
                    Texels::F32(t) => assert_eq!(t[i], [0.0, 0.0], "{f:?}"),
                }
                assert!(out[i].z > 0.9999, "{f:?} sphere {sphere}: {}", out[i]);
            }
        }
        // -z round-trips in every format.
        for f in FORMATS {
            let (_, out) = round_trip(f, sphere, &[Vec3::NEG_Z]);
            assert!(out[0].z < -0.9999, "{f:?} sphere {sphere}: {}", out[0]);
        }
    }
}

/// Every `RG8` code decodes to a unit vector (octahedral: any code; sphere map: codes inside
/// the disc), and the decoders check lengths first.
#[test]
fn every_8_bit_code_decodes_and_lengths_are_checked() {
    let all: Vec<[u8; 2]> = (0..=u16::MAX).map(|c| c.to_le_bytes()).collect();
    let signed: Vec<[i8; 2]> = all.iter().map(|t| t.map(|c| c as i8)).collect();
    for (out, rg) in [
        (decoded(&Texels::U8(all.clone()), false), "unorm"),
        (decoded(&Texels::I8(signed), false), "snorm"),
    ] {
        for (i, n) in out.iter().enumerate() {
            assert!((n.length() - 1.0).abs() <= 1e-6, "{rg} code {i}: {n}");
        }
    }
    let (mut a, mut b, mut c) = ([9.0f32; 2], [9.0f32; 2], [9.0f32; 1]);
    let t = [[0u8; 2]; 2];
    assert!(decode::octahedral_rg(Rg::Rg8Unorm(&t), [&mut a, &mut b, &mut c]).is_err());
    assert!(decode::sphere_map_rg(Rg::Rg8Unorm(&t), [&mut a, &mut b, &mut c]).is_err());
    assert!(
        [a[0], a[1], b[0], b[1], c[0]].iter().all(|&x| x == 9.0),
        "nothing written"
    );
    let mut out = [[7u16; 2]; 1];
    let r = encode::octahedral_rg(
        [&[0.0; 2], &[0.0; 2], &[1.0; 2]],
        RgMut::Rg16Unorm(&mut out),
    );
    assert_eq!(
        r,
        Err(phong::Error::LengthMismatch {
            slice: "out",
            expected: 2,
            found: 1
        })
    );
    let r = encode::sphere_map_rg(
        [&[0.0; 2], &[0.0; 1], &[1.0; 2]],
        RgMut::Rg16Unorm(&mut out),
    );
    assert!(matches!(
        r,
        Err(phong::Error::LengthMismatch {
            slice: "normal[1]",
            ..
        })
    ));
    assert_eq!(out, [[7, 7]], "nothing written");
}

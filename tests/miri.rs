//! The safe core on a few deterministic inputs, small enough for Miri (`ci/miri.sh` runs this
//! file and the library's unit tests under `cargo +nightly miri test`; plain `cargo test` runs
//! it too): the reference against the `f64` model, `batch` at the baseline level against the
//! reference, `tiles` against `batch` (one pass and several), the one-pass frame against the
//! three passes, `Shader` against `shade_point`,
//! every decoder and encoder against the `f64` transcriptions, and the length checks' errors.
//! Under Miri every slice access, pointer cast and uninitialized read of those paths is
//! checked.

#![allow(clippy::needless_range_loop)]

use phong::batch::{self, Surfaces};
use phong::decode::{self, DepthRange};
use phong::dispatch::Level;
use phong::encode::{self, ToneMap};
use phong::glam::Vec3;
use phong::{Attenuation, Error, Light, Shader, tiles};
use phong_reference::fixtures::{soa, workload};
use phong_reference::{U, codecs, excess, tolerance};

/// The reference workload's first `n` points (17: a full lane group and a tail at every width).
fn points(n: usize) -> workload::Points {
    workload::Points::new(n)
}

#[test]
fn shade_point_and_the_baseline_batch_are_within_their_bounds() {
    let lights = workload::lights();
    let scene = workload::scene(&lights);
    let m = workload::material(32.5);
    let pts = points(17);
    let surf = pts.surfaces();
    let mut out = soa::zeros(17);
    batch::shade_with(
        Level::BASELINE,
        &scene,
        &m,
        &surf,
        soa::slices_mut(&mut out),
    )
    .unwrap();
    let mut scalar = soa::zeros(17);
    batch::shade_lanes::<f32>(&scene, &m, &surf, soa::slices_mut(&mut scalar)).unwrap();
    for i in 0..17 {
        let (p, n, albedo) = pts.point(i);
        let sp = phong::shade_point(&scene, &m, p, n, albedo);
        assert_eq!(soa::at(&scalar, i), sp, "f32 lanes are shade_point");
        let r = phong_reference::reference(&scene, &m, p, n, albedo, None, tolerance::SCALAR);
        for c in 0..3 {
            assert!(excess(sp[c], r.total()[c], r.magnitude[c]) <= tolerance::SCALAR);
            let lanes = tolerance::SCALAR + tolerance::LANES_IN_U;
            assert!(
                excess(out[c][i], r.total()[c], r.magnitude[c]) <= lanes,
                "point {i}"
            );
        }
    }
}

#[test]
fn tiles_are_the_batch_in_one_pass_and_within_the_bound_in_several() {
    // 70 windowed lights in a row: more than a tile's list, so the tiles near them take two
    // passes; 4 × 5 points (one tile, clipped).
    let windowed = Attenuation::windowed(2.0).unwrap();
    let lights: Vec<Light> = (0..70)
        .map(|i| {
            Light::point(
                Vec3::new(i as f32 * 0.05 - 1.0, 0.0, 0.5),
                Vec3::splat(0.02),
                windowed,
            )
        })
        .collect();
    let m = workload::material(16.0);
    let pts = points(20);
    let surf = pts.surfaces();
    for k in [3, 70] {
        let scene = workload::scene(&lights[..k]);
        let (mut t, mut b) = (soa::zeros(20), soa::zeros(20));
        tiles::shade_with(
            Level::BASELINE,
            &scene,
            &m,
            &surf,
            5,
            soa::slices_mut(&mut t),
        )
        .unwrap();
        batch::shade_with(Level::BASELINE, &scene, &m, &surf, soa::slices_mut(&mut b)).unwrap();
        for i in 0..20 {
            let (p, n, albedo) = pts.point(i);
            let s = phong_reference::reference(&scene, &m, p, n, albedo, None, 0.0).magnitude;
            for c in 0..3 {
                let (x, y) = (t[c][i], b[c][i]);
                if k <= 64 {
                    assert_eq!(x.to_bits(), y.to_bits(), "one pass: bit for bit");
                } else {
                    let tol = (2.0 * k as f64 + 6.0) * U * (1.0 + s[c]);
                    assert!(
                        (f64::from(x) - f64::from(y)).abs() <= tol,
                        "two passes: {x} vs {y}"
                    );
                }
            }
        }
    }
    let scene = workload::scene(&lights[..3]);
    let mut out = soa::zeros(20);
    assert_eq!(
        tiles::shade(&scene, &m, &surf, 3, soa::slices_mut(&mut out)),
        Err(Error::NotRectangular { len: 20, width: 3 })
    );
    assert_eq!(
        tiles::shade(&scene, &m, &surf, 0, soa::slices_mut(&mut out)),
        Err(Error::ZeroWidth)
    );
    assert!(out.iter().flatten().all(|&x| x == 0.0), "nothing written");
}

#[test]
fn shader_is_shade_point() {
    let lights = workload::lights();
    let scene = workload::scene(&lights);
    let m = workload::material(64.0);
    let shader = Shader::new(&scene, &m).unwrap();
    let pts = points(5);
    for i in 0..5 {
        let (p, n, albedo) = pts.point(i);
        assert_eq!(
            shader.shade(p, n, albedo),
            phong::shade_point(&scene, &m, p, n, albedo)
        );
    }
    assert!(
        shader
            .shade_visible(Vec3::ZERO, Vec3::Z, Vec3::ONE, &[1.0])
            .is_err()
    );
}

#[test]
fn decoders_are_their_f64_transcriptions() {
    let bits = [
        0x0000u16, 0x8000, 0x0001, 0x3c00, 0x7bff, 0x7c00, 0xfe00, 0x3555,
    ];
    let mut f = [0.0f32; 8];
    decode::f16_to_f32(&bits, &mut f).unwrap();
    for (&b, &x) in bits.iter().zip(&f) {
        let want = codecs::f16(b);
        assert!(
            if want.is_nan() {
                x.is_nan()
            } else {
                f64::from(x) == want
            },
            "{b:#x}: {x:e} != {want:e}"
        );
    }
    let bytes: Vec<u8> = (0..17).map(|i| i * 15).collect();
    let mut a = vec![0.0f32; 17];
    decode::unorm8(&bytes, &mut a).unwrap();
    for (&b, &x) in bytes.iter().zip(&a) {
        assert!((f64::from(x) - codecs::unorm8(b)).abs() <= f64::from(x) * U);
    }
    let u: Vec<f32> = (0..17).map(|i| i as f32 / 8.0 - 1.0).collect();
    let v: Vec<f32> = (0..17).map(|i| 1.0 - i as f32 / 16.0).collect();
    let mut n = soa::zeros(17);
    decode::octahedral_normals([&u, &v], soa::slices_mut(&mut n)).unwrap();
    let mut s = soa::zeros(17);
    let su: Vec<f32> = u.iter().map(|x| x * 0.4 + 0.5).collect();
    decode::sphere_map_normals([&su, &v], soa::slices_mut(&mut s)).unwrap();
    for i in 0..17 {
        let o = codecs::octahedral(f64::from(u[i]), f64::from(v[i]));
        let q = codecs::sphere_map(f64::from(su[i]), f64::from(v[i]));
        for c in 0..3 {
            assert!(
                (f64::from(n[c][i]) - o[c]).abs() <= 16.0 * U,
                "octahedral {i}"
            );
            assert!((f64::from(s[c][i]) - q[c]).abs() <= 1e-3, "sphere map {i}");
        }
    }
    let proj = phong_reference::fixtures::perspective(1.2, 1.5, 0.1, 50.0, DepthRange::ZeroToOne);
    let depth: Vec<f32> = (0..12).map(|i| 0.5 + i as f32 / 25.0).collect();
    let mut p = soa::zeros(12);
    decode::view_positions(
        proj.inverse(),
        DepthRange::ZeroToOne,
        4,
        &depth,
        soa::slices_mut(&mut p),
    )
    .unwrap();
    for (k, &d) in depth.iter().enumerate() {
        let (i, j) = (k % 4, k / 4);
        let ndc = [
            (2 * i + 1) as f64 / 4.0 - 1.0,
            1.0 - (2 * j + 1) as f64 / 3.0,
            f64::from(d),
        ];
        let (want, _) = codecs::view_position(proj.inverse().as_dmat4(), ndc);
        for c in 0..3 {
            assert!(
                (f64::from(p[c][k]) - want[c]).abs() <= 1e-4 * (1.0 + want[c].abs()),
                "pixel {k}"
            );
        }
    }
    let mut short = [0.0f32; 7];
    assert!(matches!(
        decode::f16_to_f32(&bits, &mut short),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(short.iter().all(|&x| x == 0.0));
}

#[test]
fn encoders_are_within_a_code_of_the_curve() {
    let linear: Vec<f32> = (0..19).map(|i| i as f32 / 17.0 - 0.05).collect();
    let mut codes = vec![0u8; 19];
    encode::srgb8_at(Level::BASELINE, &linear, ToneMap::None, &mut codes).unwrap();
    let mut px = vec![[0u8; 4]; 19];
    let ch = [&linear[..], &linear[..], &linear[..]];
    encode::rgba8_at(Level::BASELINE, ch, 9, ToneMap::None, &mut px).unwrap();
    let mut words = vec![0u32; 19];
    encode::xrgb8888_at(Level::BASELINE, ch, ToneMap::None, &mut words).unwrap();
    for i in 0..19 {
        let want = codecs::srgb255(f64::from(linear[i])).round();
        assert!((f64::from(codes[i]) - want).abs() <= 1.0, "{}", linear[i]);
        assert_eq!(px[i], [codes[i], codes[i], codes[i], 9]);
        assert_eq!(words[i], u32::from(codes[i]) * 0x01_01_01);
    }
    let mut short = vec![0u8; 18];
    assert!(encode::srgb8(&linear, &mut short).is_err());
    assert!(short.iter().all(|&b| b == 0), "nothing written");
    let empty = Surfaces::new([&[], &[], &[]], [&[], &[], &[]]);
    assert_eq!(empty.validate(0), Ok(0));
}

#[test]
fn the_one_pass_frame_is_the_three_passes() {
    use phong::decode::{Ndc, Rg};
    use phong::tiles::{GBuffer, Normals, Pixels};
    // A 7 × 5 frame (one tile, clipped) with two sky pixels, under Vulkan's reverse-Z
    // projection; 3 lights, and 70 (two passes).
    let (w, h) = (7, 5);
    let n = w * h;
    let proj = phong::glam::camera::rh::proj::vulkan::perspective_infinite_reverse(1.0, 1.4, 0.1);
    let depth: Vec<f32> = (0..n)
        .map(|i| {
            if i % 17 == 3 {
                0.0
            } else {
                0.02 + i as f32 * 0.001
            }
        })
        .collect();
    let texels: Vec<[u16; 2]> = (0..n).map(|i| [(i * 1999) as u16, 40_000]).collect();
    let albedo: Vec<[u8; 4]> = (0..n).map(|i| [(i * 7) as u8, 128, 250, 255]).collect();
    let ndc = Ndc::VULKAN.reversed();
    let normals = Normals::Octahedral(Rg::Rg16Unorm(&texels));
    let g = GBuffer::new(w, &depth, proj.inverse(), ndc, normals, &albedo);
    let windowed = Attenuation::windowed(3.0).unwrap();
    let lights: Vec<Light> = (0..70)
        .map(|i| {
            Light::point(
                Vec3::new(i as f32 * 0.05 - 1.0, 0.0, -1.0),
                Vec3::splat(0.02),
                windowed,
            )
        })
        .collect();
    let m = workload::material(16.0);
    let (mut p, mut nr, mut a) = (soa::zeros(n), soa::zeros(n), soa::zeros(n));
    decode::view_positions_ndc(proj.inverse(), ndc, w, &depth, soa::slices_mut(&mut p)).unwrap();
    decode::octahedral_rg(Rg::Rg16Unorm(&texels), soa::slices_mut(&mut nr)).unwrap();
    decode::srgb_rgba8(&albedo, soa::slices_mut(&mut a)).unwrap();
    let mut covered = vec![false; n];
    decode::coverage(ndc, &depth, &mut covered).unwrap();
    let surf = Surfaces::new(soa::slices(&p), soa::slices(&nr)).with_albedo(soa::slices(&a));
    for k in [3, 70] {
        let scene = workload::scene(&lights[..k]);
        let mut lin = soa::zeros(n);
        let out = soa::slices_mut(&mut lin);
        tiles::shade_covered_with(Level::BASELINE, &scene, &m, &surf, w, &covered, out).unwrap();
        let mut three = vec![[0u8; 4]; n];
        encode::rgba8_at(
            Level::BASELINE,
            soa::slices(&lin),
            255,
            ToneMap::Reinhard,
            &mut three,
        )
        .unwrap();
        let mut one = vec![[1u8; 4]; n];
        let px = Pixels::Rgba8 {
            pixels: &mut one,
            alpha: 255,
        };
        tiles::shade_gbuffer_with(Level::BASELINE, &scene, &m, &g, ToneMap::Reinhard, px).unwrap();
        for i in 0..n {
            let want = if covered[i] { three[i] } else { [1; 4] };
            assert_eq!(one[i], want, "pixel {i}, {k} lights");
        }
        assert_eq!(covered.iter().filter(|&&c| !c).count(), 2);
        assert!(one.iter().any(|p| p[..3] != [0; 3]), "a lit frame");
    }
}

//! Pixels in and out: G-buffer decoding (every decoder and its lane forms) and display encoding
//! (every encoder and tone curve), with lengths the optimizer cannot see.

use core::hint::black_box;

use phong::Vec3x;
use phong::dispatch::Level;
use phong::glam::Mat4;
use phong::wide::f32x8;

use crate::inputs::{f, opaque3, sink};

/// G-buffer decoding: every decoder, lengths the optimizer cannot see, and the lane forms.
pub fn decoding() {
    use phong::decode::{self, DepthRange, Ndc, Rg};
    let n = black_box(37usize).min(37);
    let bits = black_box([0x3c00u16; 37]);
    let bytes = black_box([128u8; 37]);
    let texels = black_box([[1u8, 2, 3, 4]; 37]);
    let data = black_box([0.25f32; 37]);
    let c: &[f32] = black_box(data.get(..n).unwrap_or(&[]));
    let mut o = [[0.0f32; 37]; 3];
    let mut out = opaque3(&mut o);
    sink(decode::f16_to_f32(
        bits.get(..n).unwrap_or(&[]),
        &mut *out[0],
    ));
    sink(decode::unorm8(bytes.get(..n).unwrap_or(&[]), &mut *out[1]));
    sink(decode::rgba8(texels.get(..n).unwrap_or(&[]), again!(out)));
    sink(decode::octahedral_normals([c, c], again!(out)));
    sink(decode::sphere_map_normals([c, c], again!(out)));
    sink(decode::srgb8(bytes.get(..n).unwrap_or(&[]), &mut *out[0]));
    sink(decode::srgb_rgba8(texels.get(..n).unwrap_or(&[]), again!(out)));
    sink(decode::srgb8_of(black_box(118)));
    sink(decode::f16_of(black_box(0x3c01)));
    // Normals straight from every texel format.
    let rg8 = black_box([[200u8, 17]; 37]);
    let rg16 = black_box([[40_000u16, 1_000]; 37]);
    let sn8 = black_box([[-128i8, 90]; 37]);
    let rg32 = black_box([[0.5f32, -0.25]; 37]);
    for k in 0..2 {
        let rg = match black_box(k + n) % 5 {
            0 => Rg::Rg8Unorm(rg8.get(..n).unwrap_or(&[])),
            1 => Rg::Rg16Unorm(rg16.get(..n).unwrap_or(&[])),
            2 => Rg::Rg8Snorm(sn8.get(..n).unwrap_or(&[])),
            3 => Rg::Rg16Float(rg16.get(..n).unwrap_or(&[])),
            _ => Rg::Rg32Float(rg32.get(..n).unwrap_or(&[])),
        };
        sink((rg.len(), rg.is_empty()));
        if k == 0 {
            sink(decode::octahedral_rg(rg, again!(out)));
        } else {
            sink(decode::sphere_map_rg(rg, again!(out)));
        }
    }
    // Depth under every NDC convention, and the coverage mask.
    let mut covered = [false; 37];
    for ndc in black_box([Ndc::OPENGL, Ndc::DIRECTX, Ndc::VULKAN, Ndc::VULKAN.reversed()]) {
        sink(decode::view_positions_ndc(
            black_box(Mat4::IDENTITY),
            ndc,
            black_box(5),
            c,
            again!(out),
        ));
        sink(decode::coverage(ndc, c, black_box(&mut covered[..])));
        sink(ndc.far_depth());
    }
    let inv = black_box(Mat4::IDENTITY);
    for range in black_box([DepthRange::MinusOneToOne, DepthRange::ZeroToOne]) {
        sink(decode::view_positions(
            inv,
            range,
            black_box(5),
            c,
            again!(out),
        ));
    }
    let (u, w) = (black_box(f32x8::splat(0.5)), black_box(f32x8::splat(-0.25)));
    sink(decode::octahedral(u, w));
    sink(decode::sphere_map(u, w));
    sink(decode::octahedral(f(0.5), f(-0.25)));
    sink(decode::sphere_map(f(0.5), f(-0.25)));
    sink(decode::view_position(&inv, Vec3x::new(u, w, u)));
    sink(decode::view_position(
        &inv,
        Vec3x::new(f(0.5), f(0.1), f(0.2)),
    ));
    sink(o);
}

/// Display output: every encoder and tone curve, lengths the optimizer cannot see.
pub fn encoding() {
    use phong::encode::{self, RgMut, ToneMap};
    let data = black_box([0.25f32; 37]);
    let n = black_box(37usize).min(37);
    let c: &[f32] = black_box(data.get(..n).unwrap_or(&[]));
    let mut bytes = [0u8; 37];
    let mut rgba = [[0u8; 4]; 37];
    let mut words = [0u32; 37];
    for tone in black_box([ToneMap::None, ToneMap::Reinhard, ToneMap::AcesFitted]) {
        sink(encode::srgb8(c, black_box(&mut bytes[..])));
        sink(encode::srgb8_with(c, tone, black_box(&mut bytes[..])));
        sink(encode::rgba8(
            [c, c, c],
            255,
            tone,
            black_box(&mut rgba[..]),
        ));
        sink(encode::xrgb8888([c, c, c], tone, black_box(&mut words[..])));
        let level = black_box(Level::detect_or_baseline());
        sink(encode::srgb8_at(level, c, tone, black_box(&mut bytes[..])));
        sink(encode::rgba8_at(
            level,
            [c, c, c],
            1,
            tone,
            black_box(&mut rgba[..]),
        ));
        sink(encode::xrgb8888_at(
            level,
            [c, c, c],
            tone,
            black_box(&mut words[..]),
        ));
    }
    sink(encode::srgb8_of(f(0.5)));
    sink((bytes, rgba, words));
    // Half floats, and normals into every texel format.
    let mut halves = [0u16; 37];
    sink(encode::f32_to_f16(c, black_box(&mut halves[..])));
    sink(encode::f16_of(f(65519.0)));
    let (mut rg8, mut rg16, mut sn8, mut rg32) =
        ([[0u8; 2]; 37], [[0u16; 2]; 37], [[0i8; 2]; 37], [[0f32; 2]; 37]);
    for k in 0..2 {
        let rg = match black_box(k + n) % 5 {
            0 => RgMut::Rg8Unorm(black_box(&mut rg8[..])),
            1 => RgMut::Rg16Unorm(black_box(&mut rg16[..])),
            2 => RgMut::Rg8Snorm(black_box(&mut sn8[..])),
            3 => RgMut::Rg16Float(black_box(&mut rg16[..])),
            _ => RgMut::Rg32Float(black_box(&mut rg32[..])),
        };
        sink((rg.len(), rg.is_empty()));
        if k == 0 {
            sink(encode::octahedral_rg([c, c, c], rg));
        } else {
            sink(encode::sphere_map_rg([c, c, c], rg));
        }
    }
    let n3 = black_box(Vec3x::new(f32x8::splat(0.5), f32x8::splat(-0.5), f32x8::splat(-0.7)));
    sink(encode::octahedral(n3));
    sink(encode::sphere_map(n3));
    sink(encode::octahedral(Vec3x::new(f(0.5), f(-0.5), f(-0.7))));
    sink(encode::sphere_map(Vec3x::new(f(0.5), f(-0.5), f(-0.7))));
    sink((halves, rg8, rg16, sn8, rg32));
}

/// A deferred frame in one pass: the encoded G-buffer (every normal encoding, per-pixel
/// specular data or none) to both display formats, sizes the optimizer cannot see, a few
/// lights and more than one tile pass takes, and `tiles::shade_covered_with`.
pub fn frame() {
    use phong::batch::Surfaces;
    use phong::decode::{Ndc, Rg};
    use phong::encode::ToneMap;
    use phong::tiles::{self, GBuffer, Normals, Pixels};

    use crate::inputs::{many_windowed, material, scene};
    let many = many_windowed();
    let m = material();
    let n = black_box(45usize).min(45);
    let depth = black_box([0.5f32; 45]);
    let depth = black_box(depth.get(..n).unwrap_or(&[]));
    let oct = black_box([[200u8, 17]; 45]);
    let half = black_box([[0x3c00u16, 0xb800]; 45]);
    let albedo = black_box([[10u8, 200, 30, 255]; 45]);
    let spec = black_box([0.5f32; 45]);
    let spec = black_box(spec.get(..n).unwrap_or(&[]));
    let mut rgba = [[0u8; 4]; 45];
    let mut words = [0u32; 45];
    for count in black_box([3usize, 70]) {
        let scene = scene(many.get(..count).unwrap_or(&[]));
        for k in 0..2 {
            let normals = if black_box(k) == 0 {
                Normals::Octahedral(Rg::Rg8Unorm(oct.get(..n).unwrap_or(&[])))
            } else {
                Normals::SphereMap(Rg::Rg16Float(half.get(..n).unwrap_or(&[])))
            };
            sink((normals.len(), normals.is_empty()));
            let ndc = black_box([Ndc::OPENGL, Ndc::VULKAN.reversed()])[k];
            let albedo = albedo.get(..n).unwrap_or(&[]);
            let inv = black_box(Mat4::IDENTITY);
            let g = GBuffer::new(black_box(9), depth, inv, ndc, normals, albedo);
            let g = if black_box(k) == 1 {
                g.with_specular(spec, spec).with_occlusion(spec)
            } else {
                g
            };
            sink((g.len(), g.is_empty()));
            let tone = black_box(ToneMap::Reinhard);
            let out = Pixels::Rgba8 {
                pixels: black_box(&mut rgba[..]),
                alpha: black_box(255),
            };
            sink((out.len(), out.is_empty()));
            sink(tiles::shade_gbuffer(&scene, &m, &g, tone, out));
            let level = black_box(Level::detect_or_baseline());
            let out = Pixels::Xrgb8888(black_box(&mut words[..]));
            sink(tiles::shade_gbuffer_with(level, &scene, &m, &g, tone, out));
        }
        let c = black_box(spec);
        let surf = Surfaces::new([c, c, c], [c, c, c]);
        let coverage = black_box([true; 45]);
        let coverage = coverage.get(..n).unwrap_or(&[]);
        let mut o = [[0.0f32; 45]; 3];
        let level = black_box(Level::detect_or_baseline());
        let out = opaque3(&mut o);
        sink(tiles::shade_covered_with(level, &scene, &m, &surf, black_box(9), coverage, out));
        sink(o);
    }
    sink((rgba, words));
}

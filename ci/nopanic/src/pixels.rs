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
    use phong::decode::{self, DepthRange};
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
    use phong::encode::{self, ToneMap};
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
}

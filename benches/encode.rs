//! `encode::srgb8` against the scalar loop a user writes without the crate (`f32::powf` per
//! value, the same exact curve), and against itself at the SSE2 baseline (`srgb8_at`), on
//! 1280×720×3 linear values, in the same run.
//!
//! `Throughput::Elements` counts values (channels) encoded.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use phong::dispatch::Level;
use phong::encode::{self, ToneMap};
use std::hint::black_box;

/// 1280×720 pixels, three channels: values in `[-0.1, 1.5]` (some clip at either end).
fn values() -> Vec<f32> {
    let mut x = 0x9e37_79b9_u32;
    (0..1280 * 720 * 3)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 17;
            x ^= x << 5;
            (x >> 8) as f32 / (1u32 << 24) as f32 * 1.6 - 0.1
        })
        .collect()
}

/// The plain scalar loop: clamp, the piecewise curve with `f32::powf`, round.
fn scalar(linear: &[f32], out: &mut [u8]) {
    for (o, &c) in out.iter_mut().zip(linear) {
        let c = if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) };
        let s = if c <= 0.003_130_8 {
            12.92 * c
        } else {
            1.055 * c.powf(1.0 / 2.4) - 0.055
        };
        *o = (s * 255.0 + 0.5) as u8;
    }
}

fn bench(c: &mut Criterion) {
    let linear = values();
    let mut out = vec![0u8; linear.len()];
    let mut g = c.benchmark_group("srgb8/720p");
    g.throughput(Throughput::Elements(linear.len() as u64));
    g.bench_function("encode::srgb8", |b| {
        b.iter(|| encode::srgb8(black_box(&linear), black_box(&mut out)))
    });
    g.bench_function("encode::srgb8_with (ACES)", |b| {
        b.iter(|| encode::srgb8_with(black_box(&linear), ToneMap::AcesFitted, black_box(&mut out)))
    });
    g.bench_function("encode::srgb8_at(BASELINE)", |b| {
        b.iter(|| {
            encode::srgb8_at(
                Level::BASELINE,
                black_box(&linear),
                ToneMap::None,
                black_box(&mut out),
            )
        })
    });
    // The same values as three 1280×720 channels, packed into `0RGB` words.
    let (r, gb) = linear.split_at(linear.len() / 3);
    let (gc, bc) = gb.split_at(linear.len() / 3);
    let mut words = vec![0u32; r.len()];
    g.bench_function("encode::xrgb8888", |b| {
        b.iter(|| encode::xrgb8888(black_box([r, gc, bc]), ToneMap::None, black_box(&mut words)))
    });
    g.bench_function("scalar powf loop", |b| {
        b.iter(|| scalar(black_box(&linear), black_box(&mut out)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

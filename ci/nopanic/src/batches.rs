//! The batch kernels and tiled shading: every entry point, every lane type, with visibility
//! and albedo or without, lengths the optimizer cannot see, and more lights than one prepared
//! chunk or one tile's list holds.

use core::hint::black_box;

use phong::batch::{self, Surfaces};
use phong::dispatch::{Isa, Level};
use phong::wide::{f32x4, f32x8, f32x16};
use phong::{Lane, Material, Scene, Viewer, tiles};

use crate::inputs::{
    Channels, f, lights, many_windowed, material, opaque3, sink, v, with_scenes,
};

/// `shade_lanes::<L>` and `shade_split_lanes::<L>` into `out` (and `sec`).
fn lanes<L: Lane>(
    scene: &Scene,
    m: &Material,
    surf: &Surfaces,
    out: &mut [&mut [f32]; 3],
    sec: &mut [&mut [f32]; 3],
) {
    sink(batch::shade_lanes::<L>(scene, m, surf, again!(*out)));
    sink(batch::shade_split_lanes::<L>(
        scene,
        m,
        surf,
        again!(*out),
        again!(*sec),
    ));
}

/// The batch kernels: every entry point, every lane type, with visibility and albedo, lengths
/// the optimizer cannot see, and more lights than one chunk (the blocked path).
pub fn batches() {
    let base = lights();
    let mut many = [base[0]; 20];
    for (i, l) in many.iter_mut().enumerate() {
        *l = base[i % 4];
    }
    let many = black_box(many);
    let m = material();
    let ch = Channels::<41>::new();
    let s = |k| ch.s(k);
    with_scenes(&many, [4, 20], &ch, |scene, surf| {
        let count = scene.lights.len();
        sink((surf.len(), surf.is_empty(), surf.validate(count)));
        sink(surf.check_unit_normals(f(1e-4)));
        // Per-point specular intensity and exponent (the general `pow` on every lane), and the
        // other per-point inputs, through the builders.
        let spec = surf.with_specular(s(7), s(8));
        sink(spec.validate(count));
        let each = Surfaces::new([s(0), s(1), s(2)], [s(3), s(4), s(5)])
            .with_albedo([s(3), s(4), s(5)])
            .with_occlusion(s(6))
            .with_specular_amount(s(7))
            .with_specular_power(s(8));
        let each = match surf.visibility {
            Some(v) if black_box(true) => each.with_visibility(v),
            _ => each,
        };
        sink(each.validate(count));
        let (mut o, mut o2) = ([[0.0f32; 41]; 3], [[0.0f32; 41]; 3]);
        let (mut out, mut sec) = (opaque3(&mut o), opaque3(&mut o2));
        sink(batch::shade(scene, &m, surf, again!(out)));
        sink(batch::shade_split(
            scene,
            &m,
            surf,
            again!(out),
            again!(sec),
        ));
        lanes::<f32>(scene, &m, surf, &mut out, &mut sec);
        lanes::<f32x4>(scene, &m, surf, &mut out, &mut sec);
        lanes::<f32x8>(scene, &m, surf, &mut out, &mut sec);
        lanes::<f32x16>(scene, &m, surf, &mut out, &mut sec);
        sink(batch::shade(scene, &m, &spec, again!(out)));
        sink(batch::shade(scene, &m, &each, again!(out)));
        sink(batch::shade_lanes::<f32>(scene, &m, &spec, again!(out)));
        sink(batch::shade_lanes::<f32x4>(scene, &m, &spec, again!(out)));
        // The dispatch levels (on this target every one is the baseline).
        let isa = [Isa::Baseline, Isa::Avx2Fma, Isa::Avx512][black_box(2usize) % 3];
        // SAFETY: on thumbv7em `new_unchecked` gives the baseline for any `isa`.
        let level = if black_box(false) {
            unsafe { Level::new_unchecked(isa) }
        } else {
            Level::detect_or_baseline().at_most(isa)
        };
        sink((level.isa(), Level::compiled(), isa.target_features().len()));
        sink(batch::shade_with(level, scene, &m, surf, again!(out)));
        sink(batch::shade_split_with(
            level,
            scene,
            &m,
            surf,
            again!(out),
            again!(sec),
        ));
        // The uniform kernels: no visibility, one kind of light.
        let uniform = Surfaces::new([s(0), s(1), s(2)], [s(3), s(4), s(5)]);
        let one = [base[0]; 3];
        let scene1 = Scene::new(black_box(&one[..]), Viewer::Infinite(v(0.0, 0.0, 1.0)));
        sink(batch::shade(&scene1, &m, &uniform, again!(out)));
        sink(batch::shade_lanes::<f32>(
            &scene1,
            &m,
            &uniform,
            again!(out),
        ));
        sink((o, o2));
    });
}

/// Tiled shading: an image whose width and length the optimizer cannot see, with albedo and
/// visibility or without, and more lights than a tile's list holds (several passes).
pub fn tiled() {
    let many = many_windowed();
    let m = material();
    let ch = Channels::<45>::new();
    with_scenes(&many, [3, 70], &ch, |scene, surf| {
        let mut o = [[0.0f32; 45]; 3];
        let mut out = opaque3(&mut o);
        sink(tiles::shade(scene, &m, surf, black_box(9), again!(out)));
        let spec = surf.with_specular(ch.s(7), ch.s(8)).with_occlusion(ch.s(6));
        sink(tiles::shade(scene, &m, &spec, black_box(5), again!(out)));
        // Background pixels skipped: a coverage mask of a length the optimizer cannot see.
        let mask = black_box([true, false, true, true, false, false, true, true, true]);
        let n = black_box(45usize).min(45);
        let mut coverage = [false; 45];
        for (c, m) in coverage.iter_mut().zip(mask.iter().cycle()) {
            *c = *m;
        }
        let coverage = black_box(coverage.get(..n).unwrap_or(&[]));
        sink(tiles::shade_covered(scene, &m, &spec, black_box(9), coverage, again!(out)));
        let level = black_box(Level::detect_or_baseline());
        sink(tiles::shade_with(level, scene, &m, surf, black_box(15), out));
        sink(o);
    });
}

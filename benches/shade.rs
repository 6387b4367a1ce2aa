//! Throughput of the batch kernels on the reference workload (BENCHMARKS.md, "The workload"):
//! Blinn-Phong, 4 colored point lights with the lecture's clamped attenuation, a local viewer,
//! per-point albedo; 16,384 points (cache resident) and 1,048,576 (memory).
//!
//! `Throughput::Elements` counts lane-lights: points × lights. Every kernel of a group runs in
//! the same process on the same data, so the ratios between them are what to read.

use criterion::measurement::WallTime;
use criterion::{
    BenchmarkGroup, BenchmarkId, Criterion, Throughput, criterion_group, criterion_main,
};
use glam::Vec3;
use phong::batch::{self, Surfaces};
use phong::dispatch::{Isa, Level};
use phong::wide::{f32x4, f32x8, f32x16};
use phong::{Attenuation, Lane, Light, Material, NormalMatrix, Scene, Viewer};
use phong_reference::fixtures::workload::{
    self, AMBIENT, C, EMISSIVE, EYE, K, LIGHTS, Points, lights, material,
};
use phong_reference::fixtures::{lane_name, soa};
use std::hint::black_box;

/// The workload's points as an array of structs, for the glam baselines.
fn aos(pts: &Points) -> Vec<Aos> {
    (0..pts.len())
        .map(|i| {
            let (p, n, c) = pts.point(i);
            Aos { p, n, c }
        })
        .collect()
}

/// The baseline a user writes without this crate: glam `Vec3`, array of structs, `f32::powf`.
struct Aos {
    /// Position.
    p: Vec3,
    /// Unit normal.
    n: Vec3,
    /// Albedo.
    c: Vec3,
}

/// The baseline a user writes without this crate, in two forms: with `LITERAL`, the workload's
/// formula transcribed literally (BENCHMARKS.md, "The workload": every light's `max(N·L, 0)`
/// and `gate · max(N·H, 0)^n` computed, no early out); without, the faster loop that skips the
/// lights behind the surface, which the ratios are stated against.
fn glam_loop<const LITERAL: bool>(points: &[Aos], out: &mut [Vec3], shininess: f32) {
    let (ka, kd, ks) = K;
    let ambient = Vec3::splat(AMBIENT);
    for (pt, o) in points.iter().zip(out.iter_mut()) {
        let v = (EYE - pt.p).normalize();
        let mut color = Vec3::splat(EMISSIVE) + ambient * ka * pt.c;
        for &(pos, col) in &LIGHTS {
            let d = pos - pt.p;
            let dist = d.length();
            let l = d / dist;
            let ndl = pt.n.dot(l);
            let att = || (1.0 / (C.0 + C.1 * dist + C.2 * dist * dist)).min(1.0);
            let spec = || pt.n.dot((l + v).normalize()).max(0.0).powf(shininess);
            if LITERAL {
                let gate = if ndl > 0.0 { 1.0 } else { 0.0 };
                let spec = gate * spec();
                color += att() * col * (kd * pt.c * ndl.max(0.0) + Vec3::splat(ks * spec));
            } else if ndl > 0.0 {
                color += att() * col * (kd * pt.c * ndl + Vec3::splat(ks * spec()));
            }
        }
        *o = color;
    }
}

/// The workload written plainly with `wide::f32x16`, as a user of `wide` would: structure of
/// arrays, 16 points at a time, `wide`'s `powf`, the workload's constants folded in, no
/// generality (no tail: the point count must be a multiple of 16).
fn wide_f32x16(pts: &Points, out: &mut [Vec<f32>; 3], shininess: f32) {
    type F = f32x16;
    let (ka, kd, ks) = K;
    let ld = |a: &[f32], i: usize| F::from(*a[i..].first_chunk::<16>().unwrap());
    let [or, og, ob] = out;
    let zero = F::splat(0.0);
    for i in (0..pts.p[0].len()).step_by(16) {
        let (px, py, pz) = (ld(&pts.p[0], i), ld(&pts.p[1], i), ld(&pts.p[2], i));
        let (nx, ny, nz) = (ld(&pts.n[0], i), ld(&pts.n[1], i), ld(&pts.n[2], i));
        let (cr, cg, cb) = (ld(&pts.c[0], i), ld(&pts.c[1], i), ld(&pts.c[2], i));
        let (vx, vy, vz) = (
            F::splat(EYE.x) - px,
            F::splat(EYE.y) - py,
            F::splat(EYE.z) - pz,
        );
        let inv_v = F::splat(1.0) / (vx * vx + vy * vy + vz * vz).sqrt();
        let (vx, vy, vz) = (vx * inv_v, vy * inv_v, vz * inv_v);
        let base = F::splat(AMBIENT * ka);
        let (mut r, mut g, mut b) = (
            F::splat(EMISSIVE) + base * cr,
            F::splat(EMISSIVE) + base * cg,
            F::splat(EMISSIVE) + base * cb,
        );
        for &(pos, col) in &LIGHTS {
            let (dx, dy, dz) = (
                F::splat(pos.x) - px,
                F::splat(pos.y) - py,
                F::splat(pos.z) - pz,
            );
            let dist = (dx * dx + dy * dy + dz * dz).sqrt();
            let inv = F::splat(1.0) / dist;
            let (lx, ly, lz) = (dx * inv, dy * inv, dz * inv);
            let ndl = nx * lx + ny * ly + nz * lz;
            let att = (F::splat(1.0)
                / (F::splat(C.0) + F::splat(C.1) * dist + F::splat(C.2) * dist * dist))
                .min(F::splat(1.0));
            let (hx, hy, hz) = (lx + vx, ly + vy, lz + vz);
            let inv_h = F::splat(1.0) / (hx * hx + hy * hy + hz * hz).sqrt();
            let ndh = ((nx * hx + ny * hy + nz * hz) * inv_h).max(zero);
            let lit = ndl.simd_gt(zero);
            let spec = lit.select(ndh.powf_simd(F::splat(shininess)) * F::splat(ks), zero);
            let dif = ndl.max(zero) * F::splat(kd);
            r += att * F::splat(col.x) * (dif * cr + spec);
            g += att * F::splat(col.y) * (dif * cg + spec);
            b += att * F::splat(col.z) * (dif * cb + spec);
        }
        or[i..i + 16].copy_from_slice(&r.to_array());
        og[i..i + 16].copy_from_slice(&g.to_array());
        ob[i..i + 16].copy_from_slice(&b.to_array());
    }
}

/// Registers `batch::shade_lanes::<L>` of `scene`, `m` and `s`, into `out`, as
/// `shade_lanes/<L>`.
fn bench_lanes<L: Lane>(
    g: &mut Group,
    (scene, m, s): (&Scene, &Material, &Surfaces),
    out: &mut [Vec<f32>; 3],
) {
    g.bench_function(BenchmarkId::new("shade_lanes", lane_name::<L>()), |b| {
        b.iter(|| batch::shade_lanes::<L>(scene, m, black_box(s), soa::slices_mut(out)).unwrap())
    });
}

/// A group of criterion benches.
type Group<'a> = BenchmarkGroup<'a, WallTime>;

/// Registers `batch::shade` (or, given a level, `batch::shade_with` at it) of `scene`, `m`
/// and `s`, into `out`, as `name`.
fn bench_shade(
    g: &mut Group,
    name: &str,
    level: Option<Level>,
    (scene, m, s): (&Scene, &Material, &Surfaces),
    out: &mut [Vec<f32>; 3],
) {
    g.bench_function(name, |b| {
        b.iter(|| {
            match level {
                None => batch::shade(scene, m, black_box(s), soa::slices_mut(out)),
                Some(l) => batch::shade_with(l, scene, m, black_box(s), soa::slices_mut(out)),
            }
            .unwrap()
        })
    });
}

/// Registers the glam baselines at `shininess`: the loop a user writes and, with `literal`,
/// the workload's formula transcribed literally.
fn bench_glam(g: &mut Group, aos: &[Aos], out: &mut [Vec3], shininess: f32, literal: bool) {
    g.bench_function("glam AoS loop (baseline)", |b| {
        b.iter(|| glam_loop::<false>(black_box(aos), out, shininess))
    });
    if literal {
        g.bench_function("glam AoS loop, workload formula literally", |b| {
            b.iter(|| glam_loop::<true>(black_box(aos), out, shininess))
        });
    }
}

/// The workload's points, their glam copy and its lights, with outputs for them.
struct Setup {
    /// The points.
    pts: Points,
    /// The same points as an array of structs.
    aos: Vec<Aos>,
    /// The workload's lights.
    lights: Vec<Light>,
    /// The batch entry points' output.
    out: [Vec<f32>; 3],
    /// The AoS loops' output.
    aos_out: Vec<Vec3>,
}

impl Setup {
    /// The workload's first `count` points.
    fn new(count: usize) -> Self {
        let pts = Points::new(count);
        Setup {
            aos: aos(&pts),
            pts,
            lights: lights(),
            out: soa::zeros(count),
            aos_out: vec![Vec3::ZERO; count],
        }
    }
}

/// One group of the workload: `count` points at `shininess`; with `all`, every lane type and
/// the scalar loops too.
fn group(c: &mut Criterion, name: &str, count: usize, shininess: f32, all: bool) {
    let mut w = Setup::new(count);
    let scene = workload::scene(&w.lights);
    let m = material(shininess);
    let s = w.pts.surfaces();
    let job = (&scene, &m, &s);

    let mut g = c.benchmark_group(name);
    g.throughput(Throughput::Elements((count * w.lights.len()) as u64));
    if count > 100_000 {
        g.sample_size(20);
    }
    bench_shade(&mut g, "batch::shade", None, job, &mut w.out);
    #[cfg(feature = "rayon")]
    g.bench_function("batch::par_shade", |b| {
        b.iter(|| batch::par_shade(&scene, &m, black_box(&s), soa::slices_mut(&mut w.out)).unwrap())
    });
    if all {
        bench_lanes::<f32x16>(&mut g, job, &mut w.out);
        bench_lanes::<f32x8>(&mut g, job, &mut w.out);
        bench_lanes::<f32x4>(&mut g, job, &mut w.out);
        bench_lanes::<f32>(&mut g, job, &mut w.out);
        let shader = phong::Shader::new(&scene, &m).unwrap();
        g.bench_function("Shader::shade loop", |b| {
            b.iter(|| {
                for (i, o) in w.aos_out.iter_mut().enumerate() {
                    let a = &w.aos[i];
                    *o = black_box(&shader).shade(a.p, a.n, a.c);
                }
                black_box(&w.aos_out);
            })
        });
        g.bench_function("shade_point loop", |b| {
            b.iter(|| {
                for (i, o) in w.aos_out.iter_mut().enumerate() {
                    let a = &w.aos[i];
                    *o = phong::shade_point(&scene, &m, a.p, a.n, a.c);
                }
                black_box(&w.aos_out);
            })
        });
    }
    bench_glam(&mut g, &w.aos, &mut w.aos_out, shininess, true);
    g.finish();
}

/// The shininess sweep: `batch::shade`, the hand-written `wide::f32x16` kernel and the glam
/// baseline at every exponent, 16,384 points. Flat `batch::shade` figures across the sweep mean
/// no subnormal slow path (Intel cores take a microcode assist for every subnormal result).
fn sweep(c: &mut Criterion) {
    let count = 16_384;
    let mut w = Setup::new(count);
    let scene = workload::scene(&w.lights);
    let s = w.pts.surfaces();
    for n in [1.0, 4.0, 16.0, 31.0, 32.0, 64.0, 128.0, 32.5, 100.5] {
        let m = material(n);
        let job = (&scene, &m, &s);
        // The hand kernel computes the same workload: check it once, so the baseline is honest.
        {
            batch::shade(&scene, &m, &s, soa::slices_mut(&mut w.out)).unwrap();
            let want = w.out.clone();
            wide_f32x16(&w.pts, &mut w.out, n);
            for (e, o) in want.iter().flatten().zip(w.out.iter().flatten()) {
                assert!(
                    (e - o).abs() <= 1e-3 * e.abs().max(1.0),
                    "hand kernel: {o} vs {e}"
                );
            }
        }
        let mut g = c.benchmark_group(format!("sweep/16k/n={n}"));
        g.throughput(Throughput::Elements((count * w.lights.len()) as u64));
        bench_shade(&mut g, "batch::shade", None, job, &mut w.out);
        let baseline = Some(Level::BASELINE);
        bench_shade(
            &mut g,
            "batch::shade_with(BASELINE)",
            baseline,
            job,
            &mut w.out,
        );
        // The AVX2 + FMA kernels (the best level of a CPU without AVX-512), where the CPU has them.
        let avx2 = Some(Level::detect().at_most(Isa::Avx2Fma));
        bench_shade(&mut g, "batch::shade_with(AVX2)", avx2, job, &mut w.out);
        g.bench_function("wide::f32x16 hand kernel", |b| {
            b.iter(|| wide_f32x16(black_box(&w.pts), &mut w.out, n))
        });
        bench_glam(&mut g, &w.aos, &mut w.aos_out, n, false);
        g.finish();
    }
}

/// The workload's groups: 16k points at shininess 32 (squaring) and 32.5 (the `pow`
/// polynomial), and 1M points at 32.
fn workload(c: &mut Criterion) {
    group(c, "shade/16k/n=32", 16_384, 32.0, true);
    group(c, "shade/16k/n=32.5", 16_384, 32.5, true);
    group(c, "shade/1M/n=32", 1_048_576, 32.0, false);
}

/// The workload's scene and lights on coherent points (issue 22's skips): 16,384 points on
/// two planes, a 128 × 64 grid each, one facing `+z` at `z = 0` (the light at `(1, 0, -2.5)`
/// behind it for every lane) and one facing `-x` at `x = -2.5` (three of the four lights behind
/// it), the workload's albedo. `coherent/16k/n=*` against `sweep/16k/n=*` (random points) shows
/// what skipping saves where neighbouring points agree, as in a deferred frame.
fn coherent(c: &mut Criterion) {
    let count = 16_384;
    let mut pts = Points::new(count);
    for i in 0..count {
        let (u, v) = (
            (i % 128) as f32 / 64.0 - 1.0,
            ((i / 128) % 64) as f32 / 32.0 - 1.0,
        );
        let (p, n) = if i < count / 2 {
            ([u, v, 0.0], [0.0, 0.0, 1.0])
        } else {
            ([-2.5, u, v], [-1.0, 0.0, 0.0])
        };
        for k in 0..3 {
            pts.p[k][i] = p[k];
            pts.n[k][i] = n[k];
        }
    }
    let lights = lights();
    let mut scene = Scene::new(&lights, Viewer::Local(EYE));
    scene.ambient = Vec3::splat(AMBIENT);
    let s = pts.surfaces();
    let mut out = soa::zeros(count);
    for n in [32.0, 32.5] {
        let m = material(n);
        let mut g = c.benchmark_group(format!("coherent/16k/n={n}"));
        g.throughput(Throughput::Elements((count * lights.len()) as u64));
        bench_shade(&mut g, "batch::shade", None, (&scene, &m, &s), &mut out);
        let baseline = Some(Level::BASELINE);
        bench_shade(
            &mut g,
            "batch::shade_with(BASELINE)",
            baseline,
            (&scene, &m, &s),
            &mut out,
        );
        g.finish();
    }
}

/// A change to the reference scene.
type SceneEdit = Box<dyn Fn(Scene) -> Scene>;

/// What each option past plain Blinn-Phong costs, on the same 16k points and 4 lights.
fn options(c: &mut Criterion) {
    let count = 16_384;
    let pts = Points::new(count);
    let base = lights();
    let m = material(32.0);
    let surf = pts.surfaces();
    let ones = vec![1.0f32; count];
    let vis: Vec<&[f32]> = (0..base.len()).map(|_| ones.as_slice()).collect();
    let mut out = soa::zeros(count);
    let mut second = soa::zeros(count);
    let mut g = c.benchmark_group("options/16k");
    g.throughput(Throughput::Elements((count * base.len()) as u64));
    let spot = phong::Spot::from_degrees(-Vec3::Y, 60.0, 8.0).unwrap();
    let variants: Vec<(&str, Vec<Light>, SceneEdit)> = vec![
        ("Blinn-Phong (plain)", base.clone(), Box::new(|s| s)),
        (
            "Phong",
            base.clone(),
            Box::new(|s| Scene {
                specular: phong::Specular::Phong,
                ..s
            }),
        ),
        (
            "normalized Blinn-Phong",
            base.clone(),
            Box::new(|s| Scene {
                specular: phong::Specular::NormalizedBlinnPhong,
                ..s
            }),
        ),
        (
            "spot (GL)",
            base.iter().map(|l| l.with_spot(spot)).collect(),
            Box::new(|s| s),
        ),
        (
            "spot, smooth edge",
            base.iter()
                .map(|l| l.with_spot(spot).with_smooth_edge(0.8))
                .collect(),
            Box::new(|s| s),
        ),
        (
            "windowed falloff",
            base.iter()
                .map(|l| Light {
                    attenuation: Attenuation::windowed(8.0).unwrap(),
                    ..*l
                })
                .collect(),
            Box::new(|s| s),
        ),
        (
            "unclamped (GL) attenuation",
            base.iter()
                .map(|l| Light {
                    attenuation: Attenuation::unclamped(1.0, 0.09, 0.032).unwrap(),
                    ..*l
                })
                .collect(),
            Box::new(|s| s),
        ),
        (
            "per-light ambient",
            base.iter()
                .map(|l| l.with_ambient(Vec3::splat(0.05)))
                .collect(),
            Box::new(|s| s),
        ),
        (
            "two-sided, back material",
            base.clone(),
            Box::new(|s| Scene {
                two_sided: true,
                back: Some(material(8.0)),
                ..s
            }),
        ),
        (
            "directional lights, infinite viewer",
            base.iter()
                .map(|l| match l.source {
                    phong::Source::Point(p) => Light::directional(p, l.diffuse),
                    _ => *l,
                })
                .collect(),
            Box::new(|s| Scene {
                viewer: Viewer::Infinite(Vec3::Z),
                ..s
            }),
        ),
    ];
    for (name, lights, f) in &variants {
        let scene = f(workload::scene(lights));
        bench_shade(&mut g, name, None, (&scene, &m, &surf), &mut out);
    }
    // The color material modes (issue 20): the default is the plain row above; the others
    // take the general formula of `terms::finish` once per lane group.
    for (name, mode) in [
        (
            "color material: diffuse only",
            phong::ColorMaterial::Diffuse,
        ),
        ("color material: emission", phong::ColorMaterial::Emission),
        ("color material: specular", phong::ColorMaterial::Specular),
    ] {
        let scene = workload::scene(&base).with_color_material(mode);
        bench_shade(&mut g, name, None, (&scene, &m, &surf), &mut out);
    }
    let scene = workload::scene(&base).with_clamp_color(true);
    bench_shade(
        &mut g,
        "GL's clamp of the lit color",
        None,
        (&scene, &m, &surf),
        &mut out,
    );
    let occlusion: Vec<f32> = (0..count).map(|i| (i % 97) as f32 / 96.0).collect();
    let scene = workload::scene(&base);
    let with_ao = surf.with_occlusion(&occlusion);
    bench_shade(
        &mut g,
        "ambient occlusion",
        None,
        (&scene, &m, &with_ao),
        &mut out,
    );
    let scene = workload::scene(&base);
    let with_vis = Surfaces {
        visibility: Some(&vis),
        ..surf
    };
    bench_shade(
        &mut g,
        "visibility",
        None,
        (&scene, &m, &with_vis),
        &mut out,
    );
    g.bench_function("separate specular (shade_split)", |b| {
        b.iter(|| {
            batch::shade_split(
                &scene,
                &m,
                black_box(&surf),
                soa::slices_mut(&mut out),
                soa::slices_mut(&mut second),
            )
            .unwrap()
        })
    });
    g.finish();
}

fn micro(c: &mut Criterion) {
    let count = 16_384;
    let pts = Points::new(count);
    let m = NormalMatrix::from_mat3(glam::Mat3::from_cols(
        Vec3::new(1.0, 0.2, 0.0),
        Vec3::new(0.5, 2.0, 0.1),
        Vec3::new(0.0, -0.3, 0.7),
    ))
    .unwrap();
    let mut g = c.benchmark_group("micro/16k");
    g.throughput(Throughput::Elements(count as u64));
    let mut n = pts.n.clone();
    g.bench_function("transform_normals", |b| {
        b.iter(|| {
            let [x, y, z] = &mut n;
            batch::transform_normals(&m, [x, y, z]).unwrap()
        })
    });
    g.bench_function("transform_normals_with(BASELINE)", |b| {
        b.iter(|| {
            let [x, y, z] = &mut n;
            batch::transform_normals_with(Level::BASELINE, &m, [x, y, z]).unwrap()
        })
    });
    let a = Attenuation::new(C.0, C.1, C.2).unwrap();
    let d: Vec<f32> = pts.p[0].iter().map(|x| x.abs() * 10.0).collect();
    let mut f = vec![0.0f32; count];
    g.bench_function("attenuation factor_lanes (f32x8)", |b| {
        b.iter(|| {
            for (o, d) in f.chunks_exact_mut(8).zip(black_box(&d).chunks_exact(8)) {
                a.factor_lanes(<f32x8 as Lane>::load(d)).store(o);
            }
        })
    });
    g.bench_function("attenuation factor (scalar)", |b| {
        b.iter(|| {
            for (o, d) in f.iter_mut().zip(black_box(&d)) {
                *o = a.factor(*d);
            }
        })
    });
    g.finish();
}

criterion_group!(benches, sweep, coherent, workload, options, micro);
criterion_main!(benches);

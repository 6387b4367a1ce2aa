//! Throughput of the batch kernels on the reference workload (BENCHMARKS.md, "The workload"):
//! Blinn-Phong, 4 colored point lights with the lecture's clamped attenuation, a local viewer,
//! per-point albedo; 16,384 points (cache resident) and 1,048,576 (memory).
//!
//! `Throughput::Elements` counts lane-lights: points × lights. Every kernel of a group runs in
//! the same process on the same data, so the ratios between them are what to read.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use glam::Vec3;
use phong::batch::{self, Surfaces};
use phong::dispatch::{Isa, Level};
use phong::wide::{f32x4, f32x8, f32x16};
use phong::{Attenuation, Lane, Light, Material, NormalMatrix, Scene, Viewer};
use std::hint::black_box;

/// A small deterministic generator (xorshift64*), so every run shades the same points.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f32 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        ((self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 40) as f32) / (1u64 << 24) as f32
    }
    fn signed(&mut self) -> f32 {
        2.0 * self.next() - 1.0
    }
}

/// The workload's points, structure of arrays.
struct Points {
    p: [Vec<f32>; 3],
    n: [Vec<f32>; 3],
    c: [Vec<f32>; 3],
}

impl Points {
    fn new(count: usize) -> Self {
        let mut r = Rng(0x9e37_79b9_7f4a_7c15);
        let mut p = [vec![], vec![], vec![]];
        let mut n = [vec![], vec![], vec![]];
        let mut c = [vec![], vec![], vec![]];
        for _ in 0..count {
            for a in &mut p {
                a.push(r.signed());
            }
            // Uniform unit normals by rejection from the cube.
            let v = loop {
                let v = Vec3::new(r.signed(), r.signed(), r.signed());
                if (0.01..=1.0).contains(&v.length_squared()) {
                    break v.normalize();
                }
            };
            n[0].push(v.x);
            n[1].push(v.y);
            n[2].push(v.z);
            for a in &mut c {
                a.push(r.next());
            }
        }
        Points { p, n, c }
    }

    /// The same points as an array of structs, for the glam baselines.
    fn aos(&self) -> Vec<Aos> {
        let at = |a: &[Vec<f32>; 3], i: usize| Vec3::new(a[0][i], a[1][i], a[2][i]);
        (0..self.p[0].len())
            .map(|i| Aos {
                p: at(&self.p, i),
                n: at(&self.n, i),
                c: at(&self.c, i),
            })
            .collect()
    }

    fn surfaces(&self) -> Surfaces<'_> {
        fn s(a: &[Vec<f32>; 3]) -> [&[f32]; 3] {
            [a[0].as_slice(), a[1].as_slice(), a[2].as_slice()]
        }
        Surfaces {
            albedo: Some(s(&self.c)),
            ..Surfaces::new(s(&self.p), s(&self.n))
        }
    }
}

const EYE: Vec3 = Vec3::new(0.0, 0.0, 5.0);
const LIGHTS: [(Vec3, Vec3); 4] = [
    (Vec3::new(2.0, 2.0, 2.0), Vec3::new(1.0, 1.0, 1.0)),
    (Vec3::new(-2.0, 1.0, 3.0), Vec3::new(1.0, 0.6, 0.3)),
    (Vec3::new(0.0, -3.0, 1.0), Vec3::new(0.3, 0.5, 1.0)),
    (Vec3::new(1.0, 0.0, -2.5), Vec3::new(0.8, 0.8, 0.2)),
];
const C: (f32, f32, f32) = (1.0, 0.09, 0.032);
const K: (f32, f32, f32) = (0.1, 0.7, 0.5);

fn lights() -> Vec<Light> {
    let att = Attenuation::new(C.0, C.1, C.2).unwrap();
    LIGHTS
        .iter()
        .map(|&(p, c)| Light::point(p, c, att))
        .collect()
}

/// The workload's scene: its lights, global ambient 0.2, the local viewer at `EYE`.
fn scene(lights: &[Light]) -> Scene<'_> {
    Scene {
        ambient: Vec3::splat(0.2),
        ..Scene::new(lights, Viewer::Local(EYE))
    }
}

fn material(shininess: f32) -> Material {
    Material {
        emissive: Vec3::splat(0.01),
        ..Material::from_coefficients(Vec3::ONE, K.0, K.1, K.2, shininess)
    }
}

/// The baseline a user writes without this crate: glam `Vec3`, array of structs, `f32::powf`.
struct Aos {
    p: Vec3,
    n: Vec3,
    c: Vec3,
}

fn glam_loop(points: &[Aos], out: &mut [Vec3], shininess: f32) {
    let (ka, kd, ks) = K;
    let ambient = Vec3::splat(0.2);
    for (pt, o) in points.iter().zip(out.iter_mut()) {
        let v = (EYE - pt.p).normalize();
        let mut color = Vec3::splat(0.01) + ambient * ka * pt.c;
        for &(pos, col) in &LIGHTS {
            let d = pos - pt.p;
            let dist = d.length();
            let l = d / dist;
            let ndl = pt.n.dot(l);
            if ndl > 0.0 {
                let att = (1.0 / (C.0 + C.1 * dist + C.2 * dist * dist)).min(1.0);
                let h = (l + v).normalize();
                let spec = pt.n.dot(h).max(0.0).powf(shininess);
                color += att * col * (kd * pt.c * ndl + Vec3::splat(ks * spec));
            }
        }
        *o = color;
    }
}

/// The workload's formula transcribed literally (BENCHMARKS.md, "The workload"): every light's
/// `max(N·L, 0)` and `gate · max(N·H, 0)^n` computed, no early out. Slower than
/// [`glam_loop`], which skips the lights behind the surface; ratios are stated against the
/// faster one.
fn glam_literal(points: &[Aos], out: &mut [Vec3], shininess: f32) {
    let (ka, kd, ks) = K;
    let ambient = Vec3::splat(0.2);
    for (pt, o) in points.iter().zip(out.iter_mut()) {
        let v = (EYE - pt.p).normalize();
        let mut color = Vec3::splat(0.01) + ambient * ka * pt.c;
        for &(pos, col) in &LIGHTS {
            let d = pos - pt.p;
            let dist = d.length();
            let l = d / dist;
            let h = (l + v).normalize();
            let ndl = pt.n.dot(l);
            let gate = if ndl > 0.0 { 1.0 } else { 0.0 };
            let att = (1.0 / (C.0 + C.1 * dist + C.2 * dist * dist)).min(1.0);
            let spec = gate * pt.n.dot(h).max(0.0).powf(shininess);
            color += att * col * (kd * pt.c * ndl.max(0.0) + Vec3::splat(ks * spec));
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
        let base = F::splat(0.2 * ka);
        let (mut r, mut g, mut b) = (
            F::splat(0.01) + base * cr,
            F::splat(0.01) + base * cg,
            F::splat(0.01) + base * cb,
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

fn out_buffers(n: usize) -> [Vec<f32>; 3] {
    [vec![0.0; n], vec![0.0; n], vec![0.0; n]]
}

fn lanes<L: Lane>(scene: &Scene, m: &Material, s: &Surfaces, out: &mut [Vec<f32>; 3]) {
    let [r, g, b] = out;
    batch::shade_lanes::<L>(scene, m, s, [r, g, b]).unwrap();
}

fn group(c: &mut Criterion, name: &str, count: usize, shininess: f32, all: bool) {
    let pts = Points::new(count);
    let aos = pts.aos();
    let lights = lights();
    let scene = scene(&lights);
    let m = material(shininess);
    let s = pts.surfaces();
    let mut out = out_buffers(count);
    let mut aos_out = vec![Vec3::ZERO; count];

    let mut g = c.benchmark_group(name);
    g.throughput(Throughput::Elements((count * lights.len()) as u64));
    if count > 100_000 {
        g.sample_size(20);
    }
    g.bench_function("batch::shade", |b| {
        b.iter(|| {
            let [r, gg, bb] = &mut out;
            batch::shade(&scene, &m, black_box(&s), [r, gg, bb]).unwrap()
        })
    });
    #[cfg(feature = "rayon")]
    g.bench_function("batch::par_shade", |b| {
        b.iter(|| {
            batch::par_shade(
                &scene,
                &m,
                black_box(&s),
                out.each_mut().map(|c| &mut c[..]),
            )
            .unwrap()
        })
    });
    if all {
        g.bench_function(BenchmarkId::new("shade_lanes", "f32x16"), |b| {
            b.iter(|| lanes::<f32x16>(&scene, &m, black_box(&s), &mut out))
        });
        g.bench_function(BenchmarkId::new("shade_lanes", "f32x8"), |b| {
            b.iter(|| lanes::<f32x8>(&scene, &m, black_box(&s), &mut out))
        });
        g.bench_function(BenchmarkId::new("shade_lanes", "f32x4"), |b| {
            b.iter(|| lanes::<f32x4>(&scene, &m, black_box(&s), &mut out))
        });
        g.bench_function(BenchmarkId::new("shade_lanes", "f32"), |b| {
            b.iter(|| lanes::<f32>(&scene, &m, black_box(&s), &mut out))
        });
        let shader = phong::Shader::new(&scene, &m).unwrap();
        g.bench_function("Shader::shade loop", |b| {
            b.iter(|| {
                for (i, o) in aos_out.iter_mut().enumerate() {
                    let a = &aos[i];
                    *o = black_box(&shader).shade(a.p, a.n, a.c);
                }
                black_box(&aos_out);
            })
        });
        g.bench_function("shade_point loop", |b| {
            b.iter(|| {
                for (i, o) in aos_out.iter_mut().enumerate() {
                    let a = &aos[i];
                    *o = phong::shade_point(&scene, &m, a.p, a.n, a.c);
                }
                black_box(&aos_out);
            })
        });
    }
    g.bench_function("glam AoS loop (baseline)", |b| {
        b.iter(|| glam_loop(black_box(&aos), &mut aos_out, shininess))
    });
    g.bench_function("glam AoS loop, workload formula literally", |b| {
        b.iter(|| glam_literal(black_box(&aos), &mut aos_out, shininess))
    });
    g.finish();
}

/// The shininess sweep: `batch::shade`, the hand-written `wide::f32x16` kernel and the glam
/// baseline at every exponent, 16,384 points. Flat `batch::shade` figures across the sweep mean
/// no subnormal slow path (Intel cores take a microcode assist for every subnormal result).
fn sweep(c: &mut Criterion) {
    let count = 16_384;
    let pts = Points::new(count);
    let aos = pts.aos();
    let lights = lights();
    let scene = scene(&lights);
    let s = pts.surfaces();
    let mut out = out_buffers(count);
    let mut aos_out = vec![Vec3::ZERO; count];
    for n in [1.0, 4.0, 16.0, 31.0, 32.0, 64.0, 128.0, 32.5, 100.5] {
        let m = material(n);
        // The hand kernel computes the same workload: check it once, so the baseline is honest.
        {
            let [r, gg, bb] = &mut out;
            batch::shade(&scene, &m, &s, [r, gg, bb]).unwrap();
            let want = out.clone();
            wide_f32x16(&pts, &mut out, n);
            for (w, o) in want.iter().flatten().zip(out.iter().flatten()) {
                assert!(
                    (w - o).abs() <= 1e-3 * w.abs().max(1.0),
                    "hand kernel: {o} vs {w}"
                );
            }
        }
        let mut g = c.benchmark_group(format!("sweep/16k/n={n}"));
        g.throughput(Throughput::Elements((count * lights.len()) as u64));
        g.bench_function("batch::shade", |b| {
            b.iter(|| {
                batch::shade(
                    &scene,
                    &m,
                    black_box(&s),
                    out.each_mut().map(|c| &mut c[..]),
                )
                .unwrap()
            })
        });
        g.bench_function("batch::shade_with(BASELINE)", |b| {
            b.iter(|| {
                batch::shade_with(
                    Level::BASELINE,
                    &scene,
                    &m,
                    black_box(&s),
                    out.each_mut().map(|c| &mut c[..]),
                )
                .unwrap()
            })
        });
        // The AVX2 + FMA kernels (the best level of a CPU without AVX-512), where the CPU has them.
        g.bench_function("batch::shade_with(AVX2)", |b| {
            b.iter(|| {
                batch::shade_with(
                    Level::detect().at_most(Isa::Avx2Fma),
                    &scene,
                    &m,
                    black_box(&s),
                    out.each_mut().map(|c| &mut c[..]),
                )
                .unwrap()
            })
        });
        g.bench_function("wide::f32x16 hand kernel", |b| {
            b.iter(|| wide_f32x16(black_box(&pts), &mut out, n))
        });
        g.bench_function("glam AoS loop (baseline)", |b| {
            b.iter(|| glam_loop(black_box(&aos), &mut aos_out, n))
        });
        g.finish();
    }
}

fn workload(c: &mut Criterion) {
    group(c, "shade/16k/n=32", 16_384, 32.0, true);
    group(c, "shade/16k/n=32.5", 16_384, 32.5, true);
    group(c, "shade/1M/n=32", 1_048_576, 32.0, false);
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
    let mut out = out_buffers(count);
    let mut second = out_buffers(count);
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
        let scene = f(Scene {
            ambient: Vec3::splat(0.2),
            ..Scene::new(lights, Viewer::Local(EYE))
        });
        g.bench_function(*name, |b| {
            b.iter(|| {
                let [r, gg, bb] = &mut out;
                batch::shade(&scene, &m, black_box(&surf), [r, gg, bb]).unwrap()
            })
        });
    }
    let scene = Scene {
        ambient: Vec3::splat(0.2),
        ..Scene::new(&base, Viewer::Local(EYE))
    };
    let with_vis = Surfaces {
        visibility: Some(&vis),
        ..surf
    };
    g.bench_function("visibility", |b| {
        b.iter(|| {
            let [r, gg, bb] = &mut out;
            batch::shade(&scene, &m, black_box(&with_vis), [r, gg, bb]).unwrap()
        })
    });
    g.bench_function("separate specular (shade_split)", |b| {
        b.iter(|| {
            let [r2, g2, b2] = &mut second;
            batch::shade_split(
                &scene,
                &m,
                black_box(&surf),
                out.each_mut().map(|c| &mut c[..]),
                [r2, g2, b2],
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

criterion_group!(benches, sweep, workload, options, micro);
criterion_main!(benches);

//! Tiled deferred shading (BENCHMARKS.md, "Tiled deferred shading"): `examples/deferred.rs`'s
//! 1280 × 720 G-buffer (`phong_reference::fixtures::gbuffer`) (spheres on a ground plane, decoded to view space) with the first 64,
//! 256 or 1024 of its colored point lights of windowed reach (radius 0.5 to 2, in a scene
//! about 18 units deep), shaded by
//!
//! - `tiles::shade`;
//! - `batch::shade` over every light at every point (brute force);
//! - `scalar tiled port`: the same tiled algorithm (tiles of `tiles::TILE_WIDTH ×
//!   TILE_HEIGHT`, the box of a tile's positions, each light's sphere against it, the survivors
//!   shaded) written plainly with glam and `f32::powf`, what a user writes without the crate;
//! - `tiles::par_shade` on a pool of 2 threads (with `--features rayon`), and the one-pass frame
//!   (below) across them, `tiles::par_shade_gbuffer`;
//! - `tiles::shade_covered` with every pixel covered (the mask's own cost: none, against
//!   `tiles::shade`), and with the top 40% of the rows background (sky), which should take
//!   about 60% of the frame's time: a background tile is skipped before anything is gathered;
//! - the whole frame from the encoded G-buffer (f16 octahedral normals, sRGB albedo, depth) to
//!   RGBA8 pixels (Reinhard), the G-buffer's own sky as background: `frame, one pass`
//!   (`tiles::shade_gbuffer`, each tile decoded, shaded and encoded in cache) against `frame,
//!   three passes` (`decode` into full-frame buffers, `tiles::shade_covered`, `encode::rgba8`:
//!   the same pixels, `fixtures::gbuffer::ThreePass`).
//!
//! `Throughput::Elements` counts **lane-lights of the brute force**, points × lights
//! (921,600 × 1024 = 943,718,400 per frame at 1024 lights), for every variant, so criterion's
//! `elem/s` compare directly: their ratios are the ratios of the frame times.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::Vec3;
use phong::batch;
use phong::encode::ToneMap;
use phong::tiles::Pixels;
use phong::{Light, Material, tiles};
use phong_reference::fixtures::gbuffer::{self, AMBIENT, Decoded, H, ThreePass, W};
use phong_reference::fixtures::soa;

/// A light of the port: position, color, radius.
#[derive(Clone, Copy)]
struct PortLight {
    at: Vec3,
    color: Vec3,
    radius: f32,
}

/// The scalar tiled port: for each tile, the box of its positions, the lights whose sphere
/// meets it (Arvo's test), then Blinn-Phong with the windowed falloff
/// `clamp(1 - (d/r)⁴, 0, 1)² / (d² + 1)` for each point and surviving light, `f32::powf`.
fn scalar_tiled(d: &Decoded, lights: &[PortLight], m: &Material, out: &mut [Vec<f32>; 3]) {
    let (tw, th) = (tiles::TILE_WIDTH, tiles::TILE_HEIGHT);
    let at = soa::at;
    let mut list: Vec<PortLight> = Vec::with_capacity(lights.len());
    for ty in (0..H).step_by(th) {
        for tx in (0..W).step_by(tw) {
            let (y1, x1) = ((ty + th).min(H), (tx + tw).min(W));
            let (mut lo, mut hi) = (Vec3::INFINITY, Vec3::NEG_INFINITY);
            for y in ty..y1 {
                for x in tx..x1 {
                    let p = at(&d.position, y * W + x);
                    lo = lo.min(p);
                    hi = hi.max(p);
                }
            }
            list.clear();
            list.extend(lights.iter().filter(|l| {
                let e = (lo - l.at).max(Vec3::ZERO) + (l.at - hi).max(Vec3::ZERO);
                e.length_squared() <= l.radius * l.radius
            }));
            for y in ty..y1 {
                for x in tx..x1 {
                    let k = y * W + x;
                    let (p, n, albedo) = (at(&d.position, k), at(&d.normal, k), at(&d.albedo, k));
                    let v = (-p).normalize_or_zero();
                    let (mut diffuse, mut specular) = (Vec3::ZERO, Vec3::ZERO);
                    for l in &list {
                        let to = l.at - p;
                        let dist = to.length();
                        if dist >= l.radius {
                            continue;
                        }
                        let u = dist / l.radius;
                        let w = (1.0 - u * u * u * u).clamp(0.0, 1.0);
                        let w = w * w / (dist * dist + 1.0);
                        let ldir = to / dist;
                        let ndl = n.dot(ldir);
                        if ndl > 0.0 {
                            diffuse += l.color * (w * ndl);
                            let h = (ldir + v).normalize_or_zero();
                            specular += l.color * (w * n.dot(h).max(0.0).powf(m.shininess));
                        }
                    }
                    let c = m.emissive
                        + (Vec3::splat(AMBIENT) * m.ambient + diffuse * m.diffuse) * albedo
                        + specular * m.specular;
                    out[0][k] = c.x;
                    out[1][k] = c.y;
                    out[2][k] = c.z;
                }
            }
        }
    }
}

fn port_lights(lights: &[Light]) -> Vec<PortLight> {
    lights
        .iter()
        .map(|l| {
            let phong::Source::Point(at) = l.source else {
                unreachable!("the example's lights are point lights")
            };
            PortLight {
                at,
                color: l.diffuse,
                radius: l.attenuation.radius().expect("windowed"),
            }
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let g = gbuffer::gbuffer();
    let mut d = Decoded::new();
    d.decode(&g, gbuffer::projection().inverse())
        .expect("decode");
    let all = gbuffer::lights();
    let m = gbuffer::material();
    let n = W * H;
    let mut out = soa::zeros(n);
    let mut check = soa::zeros(n);
    let texels = gbuffer::normal_texels(&g);
    let encoded = gbuffer::encoded(&g, &texels);
    let mut three = ThreePass::new();
    let mut pixels = vec![[0u8; 4]; n];
    for count in [64usize, 256, 1024] {
        let lights = &all[..count];
        let port = port_lights(lights);
        let scene = gbuffer::scene(lights);
        let surfaces = d.surfaces();
        // The port is honest: it computes what the crate does (the specular gate and the
        // windowed falloff as the crate has them), within f32 rounding.
        tiles::shade(&scene, &m, &surfaces, W, soa::slices_mut(&mut out)).unwrap();
        scalar_tiled(&d, &port, &m, &mut check);
        let diff = (0..3)
            .flat_map(|c| (0..n).map(move |k| (c, k)))
            .map(|(c, k)| (out[c][k] - check[c][k]).abs() / out[c][k].abs().max(1.0))
            .fold(0.0f32, f32::max);
        assert!(
            diff < 1e-4,
            "the scalar port differs from tiles::shade by {diff}"
        );

        let mut group = c.benchmark_group(format!("tiles/1280x720/lights={count}"));
        group.throughput(Throughput::Elements((n * count) as u64));
        group.sample_size(10);
        group.bench_function("tiles::shade", |b| {
            b.iter(|| {
                tiles::shade(
                    &scene,
                    &m,
                    black_box(&surfaces),
                    W,
                    soa::slices_mut(&mut out),
                )
                .unwrap()
            })
        });
        group.bench_function("scalar tiled port", |b| {
            b.iter(|| scalar_tiled(black_box(&d), &port, &m, &mut check))
        });
        let every = vec![true; n];
        group.bench_function("tiles::shade_covered, no background", |b| {
            b.iter(|| {
                tiles::shade_covered(
                    &scene,
                    &m,
                    black_box(&surfaces),
                    W,
                    black_box(&every),
                    soa::slices_mut(&mut out),
                )
                .unwrap()
            })
        });
        // The top 40% of the rows sky (a camera looking at the horizon).
        let sky_rows = H * 2 / 5;
        let covered: Vec<bool> = (0..n).map(|k| k / W >= sky_rows).collect();
        group.bench_function("tiles::shade_covered, 40% background", |b| {
            b.iter(|| {
                tiles::shade_covered(
                    &scene,
                    &m,
                    black_box(&surfaces),
                    W,
                    black_box(&covered),
                    soa::slices_mut(&mut out),
                )
                .unwrap()
            })
        });
        group.bench_function("frame, one pass (tiles::shade_gbuffer)", |b| {
            b.iter(|| {
                let out = Pixels::Rgba8 {
                    pixels: &mut pixels,
                    alpha: 255,
                };
                tiles::shade_gbuffer(&scene, &m, black_box(&encoded), ToneMap::Reinhard, out)
                    .unwrap()
            })
        });
        group.bench_function("frame, three passes (decode, shade_covered, encode)", |b| {
            b.iter(|| {
                three.decode(black_box(&encoded)).unwrap();
                three.shade(&scene, &m).unwrap();
                three.encode(ToneMap::Reinhard, &mut pixels).unwrap()
            })
        });
        #[cfg(feature = "rayon")]
        {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(2)
                .build()
                .expect("a pool");
            group.bench_function(
                "frame, one pass, tiles::par_shade_gbuffer, 2 threads",
                |b| {
                    b.iter(|| {
                        pool.install(|| {
                            let out = Pixels::Rgba8 {
                                pixels: &mut pixels,
                                alpha: 255,
                            };
                            let g = black_box(&encoded);
                            tiles::par_shade_gbuffer(&scene, &m, g, ToneMap::Reinhard, out).unwrap()
                        })
                    })
                },
            );
            group.bench_function("tiles::par_shade, 2 threads", |b| {
                b.iter(|| {
                    pool.install(|| {
                        tiles::par_shade(
                            &scene,
                            &m,
                            black_box(&surfaces),
                            W,
                            soa::slices_mut(&mut out),
                        )
                        .unwrap()
                    })
                })
            });
        }
        if std::env::var_os("TILES_BENCH_SKIP_BRUTE").is_none() {
            group.bench_function("batch::shade, every light", |b| {
                b.iter(|| {
                    batch::shade(&scene, &m, black_box(&surfaces), soa::slices_mut(&mut out))
                        .unwrap()
                })
            });
        }
        group.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);

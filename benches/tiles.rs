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
//!   its control, `tiles::shade` of the covered rows alone (an image of the bottom 60%);
//! - the whole frame from the encoded G-buffer (f16 octahedral normals, sRGB albedo, depth) to
//!   RGBA8 pixels (Reinhard), the G-buffer's own sky as background: `frame, one pass`
//!   (`tiles::shade_gbuffer`, each tile decoded, shaded and encoded in cache) against `frame,
//!   three passes` (`decode` into full-frame buffers, `tiles::shade_covered`, `encode::rgba8`:
//!   the same pixels, `fixtures::gbuffer::ThreePass`), and `frame, scalar port`: the scalar
//!   tiled port with its own decode and encode (`PortFrame`: f16 through `half`, sRGB through a
//!   table in and `f32::powf` out), checked to give the one pass's pixels within a code;
//! - the frame at 1920 × 1080 (`gbuffer::gbuffer_of`, the same camera), 1024 lights: the one
//!   pass, the three passes, the scalar port's frame, and `par_shade_gbuffer` on 2 threads.
//!
//! `Throughput::Elements` counts **lane-lights of the brute force**, points × lights
//! (921,600 × 1024 = 943,718,400 per frame at 1024 lights), for every variant, so criterion's
//! `elem/s` compare directly: their ratios are the ratios of the frame times.

use std::hint::black_box;

use criterion::measurement::WallTime;
use criterion::{BenchmarkGroup, Criterion, Throughput, criterion_group, criterion_main};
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
    scalar_tiled_covered(d, None, lights, m, out);
}

/// [`scalar_tiled`] over the pixels `covered` marks (every pixel for `None`; the box of a tile
/// is of its covered pixels).
fn scalar_tiled_covered(
    d: &Decoded,
    covered: Option<&[bool]>,
    lights: &[PortLight],
    m: &Material,
    out: &mut [Vec<f32>; 3],
) {
    let (tw, th) = (tiles::TILE_WIDTH, tiles::TILE_HEIGHT);
    let at = soa::at;
    let (w, h) = (d.width, d.position[0].len() / d.width);
    let on = |k: usize| covered.is_none_or(|c| c[k]);
    let mut list: Vec<PortLight> = Vec::with_capacity(lights.len());
    for ty in (0..h).step_by(th) {
        for tx in (0..w).step_by(tw) {
            let (y1, x1) = ((ty + th).min(h), (tx + tw).min(w));
            let (mut lo, mut hi) = (Vec3::INFINITY, Vec3::NEG_INFINITY);
            for y in ty..y1 {
                for x in (tx..x1).filter(|&x| on(y * w + x)) {
                    let p = at(&d.position, y * w + x);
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
                for x in (tx..x1).filter(|&x| on(y * w + x)) {
                    let k = y * w + x;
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

/// The scalar port's frame, from the encoded G-buffer to RGBA8 pixels as `tiles::shade_gbuffer`
/// makes them, each pass written plainly: the decode (`half`'s f16, the octahedral normal, the
/// sRGB albedo through a 256-entry table, the position as the inverse projection of the
/// pixel's center and depth), [`scalar_tiled_covered`], and the encode (Reinhard, the sRGB
/// curve with `f32::powf`, rounded to 8 bits); background pixels (depth 1) left untouched.
struct PortFrame {
    d: Decoded,
    covered: Vec<bool>,
    color: [Vec<f32>; 3],
    srgb: [f32; 256],
}

impl PortFrame {
    fn new(w: usize, h: usize) -> Self {
        let srgb = core::array::from_fn(|i| {
            let c = i as f32 / 255.0;
            if c <= 0.04045 {
                c / 12.92
            } else {
                ((c + 0.055) / 1.055).powf(2.4)
            }
        });
        PortFrame {
            d: Decoded::of(w, h),
            covered: vec![false; w * h],
            color: soa::zeros(w * h),
            srgb,
        }
    }

    fn frame(
        &mut self,
        g: &gbuffer::GBuffer,
        inverse_projection: glam::Mat4,
        lights: &[PortLight],
        m: &Material,
        pixels: &mut [[u8; 4]],
    ) {
        let (w, h) = (g.width, g.depth.len() / g.width);
        let d = &mut self.d;
        for j in 0..h {
            for i in 0..w {
                let k = j * w + i;
                let depth = g.depth[k];
                self.covered[k] = depth < 1.0;
                let ndc = glam::Vec4::new(
                    (2 * i + 1) as f32 / w as f32 - 1.0,
                    1.0 - (2 * j + 1) as f32 / h as f32,
                    2.0 * depth - 1.0,
                    1.0,
                );
                let q = inverse_projection * ndc;
                let p = q.truncate() / q.w;
                let f16 = |b: u16| half::f16::from_bits(b).to_f32();
                let (u, v) = (f16(g.normal_u[k]), f16(g.normal_v[k]));
                let z = 1.0 - u.abs() - v.abs();
                let sign = |t: f32| if t >= 0.0 { 1.0 } else { -1.0 };
                let (x, y) = if z < 0.0 {
                    ((1.0 - v.abs()) * sign(u), (1.0 - u.abs()) * sign(v))
                } else {
                    (u, v)
                };
                let n = Vec3::new(x, y, z).normalize_or_zero();
                let a = g.albedo[k];
                for c in 0..3 {
                    d.position[c][k] = p[c];
                    d.normal[c][k] = n[c];
                    d.albedo[c][k] = self.srgb[usize::from(a[c])];
                }
            }
        }
        scalar_tiled_covered(d, Some(&self.covered), lights, m, &mut self.color);
        for (k, px) in pixels.iter_mut().enumerate() {
            if !self.covered[k] {
                continue;
            }
            for (c, code) in px.iter_mut().take(3).enumerate() {
                let x = self.color[c][k].max(0.0);
                let x = x / (1.0 + x);
                let e = if x <= 0.003_130_8 {
                    12.92 * x
                } else {
                    1.055 * x.powf(1.0 / 2.4) - 0.055
                };
                *code = (e.clamp(0.0, 1.0) * 255.0).round() as u8;
            }
            px[3] = 255;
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
    let mut bufs = FrameBufs::new(W, H);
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
        // The control: the covered rows alone, an image of the bottom 60% of the rows (288 is a
        // multiple of TILE_HEIGHT, so the same tiles). The 40% background row takes this long
        // if a background tile costs nothing.
        fn from(c: [&[f32]; 3], at: usize) -> [&[f32]; 3] {
            c.map(|s| s.get(at..).unwrap_or(&[]))
        }
        let at = sky_rows * W;
        let albedo = surfaces.albedo.expect("the G-buffer's albedo");
        let lower = batch::Surfaces::new(from(surfaces.position, at), from(surfaces.normal, at))
            .with_albedo(from(albedo, at));
        group.bench_function("tiles::shade, the covered 60% of the rows alone", |b| {
            b.iter(|| {
                let o = soa::slices_mut(&mut out).map(|c| &mut c[at..]);
                tiles::shade(&scene, &m, black_box(&lower), W, o).unwrap()
            })
        });
        frame_rows(&mut group, &scene, &m, &g, &encoded, &port, &mut bufs);
        #[cfg(feature = "rayon")]
        {
            let pool = pool();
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

    // Full HD: the same scene and camera at 1920 × 1080, every light.
    let (w, h) = (1920, 1080);
    let g = gbuffer::gbuffer_of(w, h);
    let texels = gbuffer::normal_texels(&g);
    let encoded = gbuffer::encoded(&g, &texels);
    let scene = gbuffer::scene(&all);
    let port = port_lights(&all);
    let mut bufs = FrameBufs::new(w, h);
    let mut group = c.benchmark_group(format!("tiles/{w}x{h}/lights={}", all.len()));
    group.throughput(Throughput::Elements((w * h * all.len()) as u64));
    group.sample_size(10);
    frame_rows(&mut group, &scene, &m, &g, &encoded, &port, &mut bufs);
    group.finish();
}

/// A pool of 2 threads.
#[cfg(feature = "rayon")]
fn pool() -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .expect("a pool")
}

/// The buffers of one frame size: the three passes', the port's, their pixels.
struct FrameBufs {
    three: ThreePass,
    port_frame: PortFrame,
    pixels: Vec<[u8; 4]>,
    port_pixels: Vec<[u8; 4]>,
}

impl FrameBufs {
    fn new(w: usize, h: usize) -> Self {
        FrameBufs {
            three: ThreePass::of(w, h),
            port_frame: PortFrame::new(w, h),
            pixels: vec![[0u8; 4]; w * h],
            port_pixels: vec![[0u8; 4]; w * h],
        }
    }
}

/// The whole-frame rows of `group`, from the encoded G-buffer `g` to RGBA8: the one pass, the
/// three passes, the scalar port's frame (checked first against the one pass: [`same_frame`])
/// and, with `rayon`, the one pass on 2 threads.
fn frame_rows(
    group: &mut BenchmarkGroup<'_, WallTime>,
    scene: &phong::Scene,
    m: &Material,
    g: &gbuffer::GBuffer,
    encoded: &tiles::GBuffer,
    port: &[PortLight],
    bufs: &mut FrameBufs,
) {
    let FrameBufs {
        three,
        port_frame,
        pixels,
        port_pixels,
    } = bufs;
    group.bench_function("frame, one pass (tiles::shade_gbuffer)", |b| {
        b.iter(|| {
            let out = Pixels::Rgba8 { pixels, alpha: 255 };
            tiles::shade_gbuffer(scene, m, black_box(encoded), ToneMap::Reinhard, out).unwrap()
        })
    });
    group.bench_function("frame, three passes (decode, shade_covered, encode)", |b| {
        b.iter(|| {
            three.decode(black_box(encoded)).unwrap();
            three.shade(scene, m).unwrap();
            three.encode(ToneMap::Reinhard, pixels).unwrap()
        })
    });
    same_frame(scene, m, encoded, port_frame, g, port, port_pixels);
    let inv = gbuffer::projection_of(g.width, g.depth.len() / g.width).inverse();
    group.bench_function("frame, scalar port (its own decode and encode)", |b| {
        b.iter(|| port_frame.frame(black_box(g), inv, port, m, port_pixels))
    });
    #[cfg(feature = "rayon")]
    {
        let pool = pool();
        group.bench_function(
            "frame, one pass, tiles::par_shade_gbuffer, 2 threads",
            |b| {
                b.iter(|| {
                    pool.install(|| {
                        let out = Pixels::Rgba8 { pixels, alpha: 255 };
                        let g = black_box(encoded);
                        tiles::par_shade_gbuffer(scene, m, g, ToneMap::Reinhard, out).unwrap()
                    })
                })
            },
        );
    }
}

/// The scalar port's frame is the crate's (`tiles::shade_gbuffer`), within a code of 8 bits
/// per channel (the port's `f32::powf` and its own decode round differently), with the same
/// background: so the port is timed doing the same work.
fn same_frame(
    scene: &phong::Scene,
    m: &Material,
    encoded: &tiles::GBuffer,
    port_frame: &mut PortFrame,
    g: &gbuffer::GBuffer,
    port: &[PortLight],
    port_pixels: &mut [[u8; 4]],
) {
    let mut pixels = vec![[7u8; 4]; port_pixels.len()];
    port_pixels.fill([7; 4]);
    let out = Pixels::Rgba8 {
        pixels: &mut pixels,
        alpha: 255,
    };
    tiles::shade_gbuffer(scene, m, encoded, ToneMap::Reinhard, out).unwrap();
    let h = g.depth.len() / g.width;
    let inv = gbuffer::projection_of(g.width, h).inverse();
    port_frame.frame(g, inv, port, m, port_pixels);
    let worst = pixels
        .iter()
        .zip(port_pixels.iter())
        .flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| x.abs_diff(*y)))
        .max()
        .unwrap_or(0);
    assert!(
        worst <= 1,
        "the scalar port's frame differs from shade_gbuffer's by {worst} codes"
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);

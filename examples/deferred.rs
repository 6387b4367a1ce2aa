//! Deferred shading on the CPU: a procedural scene (spheres on a ground plane) ray-cast into a
//! 1280 × 720 G-buffer as a GPU would store it (octahedral normals as `RG16F`, `RGBA8_SRGB`
//! albedo, an f32 depth buffer), shaded with 1024 colored point lights of windowed reach
//! (radius 0.5 to 2, in a scene about 18 units deep) and encoded to 8-bit sRGB pixels in one
//! pass by `tiles::shade_gbuffer` (each tile decoded, shaded and encoded in cache); and, for
//! comparison, by the three passes it fuses: `phong::decode` into full-frame buffers,
//! `tiles::shade_covered`, `phong::encode`.
//!
//! ```text
//! cargo run --release --example deferred [-- OUT.png [FRAMES] [--brute]]
//! ```
//!
//! Writes `OUT.png` (default `target/deferred.png`), prints the time per frame of both (the
//! mean of `FRAMES` frames, default 5; for the three passes, also of the shading alone), checks
//! that their pixels are the same, and prints how many light-point evaluations the culling
//! saved. `--brute` also times `batch::shade` over every light at every point and prints the
//! largest difference.
//!
//! The scene (G-buffer, lights, material) is `phong_reference::fixtures::gbuffer`, which
//! `benches/tiles.rs` times too.

use std::time::Instant;

use glam::Vec3;
use phong::Light;
use phong::batch;
use phong::cull::{self, Reach};
use phong::encode::ToneMap;
use phong::tiles::{self, Pixels};
use phong_reference::fixtures::gbuffer::{self, H, ThreePass, W};
use phong_reference::fixtures::soa;

/// The light-point evaluations tiled shading makes: per tile (as `tiles`), its covered points
/// times the lights whose reach meets the box of those points; and how many of those pairs
/// have the point within the light's reach.
fn evaluations(pos: &[Vec<f32>; 3], covered: &[bool], lights: &[Light]) -> (u64, u64) {
    let (tw, th) = (tiles::TILE_WIDTH, tiles::TILE_HEIGHT);
    let (mut total, mut reached) = (0u64, 0u64);
    for ty in (0..H).step_by(th) {
        for tx in (0..W).step_by(tw) {
            let (mut lo, mut hi) = (Vec3::INFINITY, Vec3::NEG_INFINITY);
            let mut count = 0u64;
            for p in covered_points(pos, covered, tx, ty) {
                lo = lo.min(p);
                hi = hi.max(p);
                count += 1;
            }
            if count == 0 {
                continue;
            }
            let kept: Vec<Reach> = lights
                .iter()
                .map(cull::reach)
                .filter(|r| match *r {
                    Reach::Sphere { center, radius } => {
                        cull::sphere_intersects_box(center, radius, lo, hi)
                    }
                    Reach::Everywhere => true,
                })
                .collect();
            total += count * kept.len() as u64;
            for p in covered_points(pos, covered, tx, ty) {
                reached += kept
                    .iter()
                    .filter(|r| match **r {
                        Reach::Sphere { center, radius } => center.distance(p) < radius,
                        Reach::Everywhere => true,
                    })
                    .count() as u64;
            }
        }
    }
    (total, reached)
}

/// The positions of the covered points of the tile whose corner is `(tx, ty)`, row by row (as
/// `tiles` gathers them).
fn covered_points<'a>(
    pos: &'a [Vec<f32>; 3],
    covered: &'a [bool],
    tx: usize,
    ty: usize,
) -> impl Iterator<Item = Vec3> + 'a {
    let (tw, th) = (tiles::TILE_WIDTH, tiles::TILE_HEIGHT);
    (ty..(ty + th).min(H))
        .flat_map(move |y| (tx..(tx + tw).min(W)).map(move |x| y * W + x))
        .filter(|&k| covered[k])
        .map(|k| soa::at(pos, k))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let brute = args.iter().any(|a| a == "--brute");
    let mut plain = args.iter().filter(|a| !a.starts_with("--"));
    let out_path = plain
        .next()
        .cloned()
        .unwrap_or_else(|| "target/deferred.png".into());
    let frames: usize = plain.next().map_or(Ok(5), |s| s.parse())?;

    let t0 = Instant::now();
    let g = gbuffer::gbuffer();
    println!(
        "G-buffer {W}x{H} (f16 octahedral normals, sRGB RGBA8 albedo, f32 depth), ray-cast in {:.1} ms",
        t0.elapsed().as_secs_f64() * 1e3
    );
    let texels = gbuffer::normal_texels(&g);
    let encoded = gbuffer::encoded(&g, &texels);
    let lights = gbuffer::lights();
    let scene = gbuffer::scene(&lights);
    let material = gbuffer::material();
    let tone = ToneMap::Reinhard;

    let n = W * H;
    let f = frames.max(1) as f64;
    // One pass: G-buffer to pixels, a tile at a time (the background, sky, is left as it is).
    let mut pixels = vec![[0u8, 0, 0, 255]; n];
    let start = Instant::now();
    for _ in 0..frames.max(1) {
        let out = Pixels::Rgba8 {
            pixels: &mut pixels,
            alpha: 255,
        };
        tiles::shade_gbuffer(&scene, &material, &encoded, tone, out)?;
    }
    let one_pass = start.elapsed().as_secs_f64() / f;
    println!(
        "{} lights: {:.1} ms per frame (tiles::shade_gbuffer: G-buffer to RGBA8 in one pass, {frames} frames)",
        lights.len(),
        one_pass * 1e3
    );

    // Three passes over full-frame buffers: decode, shade, encode.
    let mut three = ThreePass::new();
    let mut pixels3 = vec![[0u8, 0, 0, 255]; n];
    let (mut total, mut shading) = (0.0f64, 0.0f64);
    for _ in 0..frames.max(1) {
        let start = Instant::now();
        three.decode(&encoded)?;
        let s = Instant::now();
        three.shade(&scene, &material)?;
        shading += s.elapsed().as_secs_f64();
        three.encode(tone, &mut pixels3)?;
        total += start.elapsed().as_secs_f64();
    }
    println!(
        "{} lights: {:.1} ms per frame (three passes: decode + tiles::shade_covered + sRGB encode), {:.1} ms of it tiles::shade_covered; one pass is {:.2}x as fast",
        lights.len(),
        total / f * 1e3,
        shading / f * 1e3,
        total / f / one_pass
    );
    let differ = (0..n)
        .filter(|&i| three.covered[i] && pixels[i] != pixels3[i])
        .count();
    println!("pixels with a surface that differ between one pass and three: {differ}");

    let (tiled, reached) = evaluations(&three.position, &three.covered, &lights);
    let surface = three.covered.iter().filter(|&&c| c).count();
    let all = (surface * lights.len()) as u64;
    println!(
        "light-point evaluations at the {surface} pixels with a surface: {tiled} of {all} ({:.2}%): culling saved {} ({:.1} lights per point on average, {:.0}x fewer); {reached} of them ({:.0}%) have the point within the light's reach",
        100.0 * tiled as f64 / all as f64,
        all - tiled,
        tiled as f64 / surface as f64,
        all as f64 / tiled as f64,
        100.0 * reached as f64 / tiled as f64
    );

    if brute {
        let mut every = soa::zeros(n);
        let s = Instant::now();
        batch::shade(
            &scene,
            &material,
            &three.surfaces(),
            soa::slices_mut(&mut every),
        )?;
        let brute_s = s.elapsed().as_secs_f64();
        let diff = (0..3)
            .flat_map(|c| (0..n).map(move |i| (c, i)))
            .filter(|&(_, i)| three.covered[i])
            .map(|(c, i)| (three.color[c][i] - every[c][i]).abs())
            .fold(0.0f32, f32::max);
        println!(
            "batch::shade over every light: {:.1} ms ({:.1}x tiles::shade_covered); largest difference where there is a surface {diff:e}",
            brute_s * 1e3,
            brute_s / (shading / f)
        );
    }

    let bytes: Vec<u8> = pixels.iter().flat_map(|p| [p[0], p[1], p[2]]).collect();
    if let Some(dir) = std::path::Path::new(&out_path).parent() {
        std::fs::create_dir_all(dir).ok();
    }
    let file = std::io::BufWriter::new(std::fs::File::create(&out_path)?);
    let mut encoder = png::Encoder::new(file, W as u32, H as u32);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.write_header()?.write_image_data(&bytes)?;
    println!("wrote {out_path}");
    Ok(())
}

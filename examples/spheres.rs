//! The classic chart of lit spheres: rows vary the specular coefficient `k_s`, columns the
//! shininess `n`; one colored point light plus ambient, the lecture's model (page 19).
//!
//! `cargo run --release --example spheres` writes `spheres.png` and prints where, how long it
//! took and the throughput `batch::shade` reached.

use std::time::Instant;

use glam::Vec3;
use phong::batch::{self, Surfaces};
use phong::{Attenuation, Light, Material, Scene, Viewer};

/// Rows: `k_s`.
const KS: [f32; 5] = [0.0, 0.25, 0.5, 0.75, 1.0];
/// Columns: shininess `n`.
const N: [f32; 6] = [1.0, 4.0, 10.0, 30.0, 80.0, 128.0];
/// Pixels per sphere cell, before 3x3 supersampling.
const CELL: usize = 120;
const SS: usize = 3;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (w, h) = (CELL * N.len(), CELL * KS.len());
    let (sw, sh) = (w * SS, h * SS);
    let cell = CELL * SS;

    // One sphere of radius 1 per cell, seen along -z from a local viewer; the same positions and
    // normals serve every cell (the materials differ).
    let mut pos = [Vec::new(), Vec::new(), Vec::new()];
    let mut nrm = [Vec::new(), Vec::new(), Vec::new()];
    let mut pix = Vec::new();
    let radius_px = cell as f32 * 0.42;
    for y in 0..cell {
        for x in 0..cell {
            let u = (x as f32 + 0.5 - cell as f32 / 2.0) / radius_px;
            let v = (cell as f32 / 2.0 - y as f32 - 0.5) / radius_px;
            let r2 = u * u + v * v;
            if r2 < 1.0 {
                let p = Vec3::new(u, v, (1.0 - r2).sqrt());
                for c in 0..3 {
                    pos[c].push(p[c]);
                    nrm[c].push(p[c]);
                }
                pix.push(y * cell + x);
            }
        }
    }
    let surfaces = Surfaces::new([&pos[0], &pos[1], &pos[2]], [&nrm[0], &nrm[1], &nrm[2]]);

    let light = Light::point(
        Vec3::new(-3.0, 3.5, 5.0),
        Vec3::new(1.0, 0.92, 0.8),
        Attenuation::new(1.0, 0.02, 0.005)?,
    );
    let lights = [light];
    let scene = Scene {
        ambient: Vec3::new(0.25, 0.27, 0.32),
        ..Scene::new(&lights, Viewer::Local(Vec3::new(0.0, 0.0, 6.0)))
    };
    let color = Vec3::new(0.75, 0.18, 0.12);
    let background = Vec3::new(0.06, 0.06, 0.07);

    let mut image = vec![background; sw * sh];
    let mut out = [
        vec![0.0; pix.len()],
        vec![0.0; pix.len()],
        vec![0.0; pix.len()],
    ];
    let mut shading = std::time::Duration::ZERO;
    let start = Instant::now();
    for (row, &ks) in KS.iter().enumerate() {
        for (col, &n) in N.iter().enumerate() {
            let material = Material::from_coefficients(color, 0.3, 0.7, ks, n);
            let t = Instant::now();
            let [r, g, b] = &mut out;
            batch::shade(&scene, &material, &surfaces, [r, g, b])?;
            shading += t.elapsed();
            for (i, &p) in pix.iter().enumerate() {
                let (x, y) = (col * cell + p % cell, row * cell + p / cell);
                image[y * sw + x] = Vec3::new(out[0][i], out[1][i], out[2][i]);
            }
        }
    }

    // Box-filter the supersamples, clamp, and encode as sRGB.
    let srgb = |c: f32| {
        let c = c.clamp(0.0, 1.0);
        let s = if c <= 0.003_130_8 {
            12.92 * c
        } else {
            1.055 * c.powf(1.0 / 2.4) - 0.055
        };
        (s * 255.0 + 0.5) as u8
    };
    let mut bytes = Vec::with_capacity(w * h * 3);
    for y in 0..h {
        for x in 0..w {
            let mut sum = Vec3::ZERO;
            for j in 0..SS {
                for i in 0..SS {
                    sum += image[(y * SS + j) * sw + x * SS + i];
                }
            }
            let c = sum / (SS * SS) as f32;
            bytes.extend([srgb(c.x), srgb(c.y), srgb(c.z)]);
        }
    }
    let path = std::env::current_dir()?.join("spheres.png");
    let mut encoder = png::Encoder::new(std::fs::File::create(&path)?, w as u32, h as u32);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.write_header()?.write_image_data(&bytes)?;

    let lane_lights = (pix.len() * KS.len() * N.len() * lights.len()) as f64;
    println!("wrote {}", path.display());
    println!(
        "{} spheres, {}x{} pixels ({}x supersampled), {:.1} ms in all",
        KS.len() * N.len(),
        w,
        h,
        SS * SS,
        start.elapsed().as_secs_f64() * 1e3
    );
    println!(
        "batch::shade: {:.0} points in {:.2} ms, {:.0} M lane-lights/s",
        lane_lights,
        shading.as_secs_f64() * 1e3,
        lane_lights / shading.as_secs_f64() / 1e6
    );
    Ok(())
}

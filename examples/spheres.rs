//! The classic chart of lit spheres: rows vary the specular coefficient `k_s`, columns the
//! shininess `n`; one colored point light plus ambient, the lecture's model (page 19).
//!
//! `cargo run --release --example spheres` writes `spheres.png` and prints where, how long it
//! took and the throughput `batch::shade` reached. Arguments: the output path (default
//! `spheres.png`) and, optionally, a path for a half-size copy as base64 text, the form the
//! crate docs embed. The repository's pictures are made with
//!
//! ```text
//! cargo run --release --example spheres -- docs/spheres.png docs/spheres-small.b64
//! ```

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
            batch::shade(
                &scene,
                &material,
                &surfaces,
                out.each_mut().map(Vec::as_mut_slice),
            )?;
            shading += t.elapsed();
            for (i, &p) in pix.iter().enumerate() {
                let (x, y) = (col * cell + p % cell, row * cell + p / cell);
                image[y * sw + x] = Vec3::new(out[0][i], out[1][i], out[2][i]);
            }
        }
    }

    let mut args = std::env::args_os().skip(1);
    let path = std::path::PathBuf::from(args.next().unwrap_or_else(|| "spheres.png".into()));
    std::fs::write(&path, png_of(&image, sw, SS)?)?;
    println!("wrote {}", path.display());
    if let Some(small) = args.next() {
        let bytes = png_of(&image, sw, 2 * SS)?;
        std::fs::write(&small, base64(&bytes))?;
        println!("wrote {} (half size, base64)", small.to_string_lossy());
    }

    let lane_lights = (pix.len() * KS.len() * N.len() * lights.len()) as f64;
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

/// `image` (linear RGB, `width` pixels a row) box-filtered by `factor` in each direction,
/// clamped and sRGB-encoded, as PNG bytes.
fn png_of(image: &[Vec3], width: usize, factor: usize) -> Result<Vec<u8>, png::EncodingError> {
    let srgb = |c: f32| {
        let c = c.clamp(0.0, 1.0);
        let s = if c <= 0.003_130_8 {
            12.92 * c
        } else {
            1.055 * c.powf(1.0 / 2.4) - 0.055
        };
        (s * 255.0 + 0.5) as u8
    };
    let (w, h) = (width / factor, image.len() / width / factor);
    let mut bytes = Vec::with_capacity(w * h * 3);
    for y in 0..h {
        for x in 0..w {
            let mut sum = Vec3::ZERO;
            for j in 0..factor {
                for i in 0..factor {
                    sum += image[(y * factor + j) * width + x * factor + i];
                }
            }
            let c = sum / (factor * factor) as f32;
            bytes.extend([srgb(c.x), srgb(c.y), srgb(c.z)]);
        }
    }
    let mut png = Vec::new();
    let mut encoder = png::Encoder::new(&mut png, w as u32, h as u32);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.write_header()?.write_image_data(&bytes)?;
    Ok(png)
}

/// Standard base64 (RFC 4648, with padding) of `bytes`.
fn base64(bytes: &[u8]) -> String {
    const ABC: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = u32::from(b[0]) << 16 | u32::from(b[1]) << 8 | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(ABC[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

//! The crate as a test oracle: check the colors another renderer produced for a batch of points.
//!
//! `cargo run --release --example oracle` shades a sphere of points with [`batch::shade`] (the
//! expected colors), compares them with what "the other renderer" wrote, and prints the worst
//! points and a pass/fail summary.
//!
//! The other renderer is simulated here: the same model written independently (a plain glam
//! loop over points, `f32::powf`, glam's `normalize`) that stores its result in an fp16
//! framebuffer, with one injected bug: the specular term is not gated on `N·L > 0`, so
//! highlights leak onto the unlit side. A harness for a real renderer (a GPU shader, another
//! library) replaces `other_renderer` with a readback of its output.
//!
//! # Choosing the tolerance
//! The crate's own error is tiny: `batch::shade` is within `2⁻¹⁶·S` of `shade_point` (`S` the sum
//! of the magnitudes of the terms, the color itself for non-negative colors), which is within
//! `2⁻¹⁹·S` of the exact model with cosines moved by `2⁻¹⁹` (`ACCURACY.md`: about `4e-5` relative
//! at worst, at shininess 128). So the tolerance is set by the *other* renderer's precision:
//! - an `f32` shader with fast `pow`/`rsqrt`: about `1e-4 · max(1, |color|)`;
//! - an fp16 framebuffer (11 significant bits, `2⁻¹¹ ≈ 4.9e-4` relative): `1e-3`, as here;
//! - an 8-bit output: half a step, `1/510 ≈ 2e-3`, plus the transfer curve's error.
//!
//! If the other renderer *computes* in low precision (fp16 cosines), its highlights are off by
//! about `n` times its cosine error (`x^n` amplifies an error in `x` by `n`), so allow
//! `n · 2⁻¹¹` on the specular term; and points within a few ulps of a discontinuity (`N·L = 0`,
//! a hard spot edge) may legitimately land on either side, so a harness should expect a few
//! isolated failures there, not a band of them.

use glam::Vec3;
use phong::batch::{self, Surfaces};
use phong::{Attenuation, Light, Material, Scene, Source, Viewer};

/// Per channel: `|got - expected| <= TOLERANCE · max(1, |expected|)`.
const TOLERANCE: f32 = 1e-3;
/// How many of the worst points to list.
const SHOW: usize = 8;
/// Points on the sphere.
const POINTS: usize = 4000;

const EYE: Vec3 = Vec3::new(0.0, 0.0, 4.0);
const GLOBAL_AMBIENT: Vec3 = Vec3::splat(0.1);
/// The point light's attenuation coefficients `c1, c2, c3`.
const ATT: [f32; 3] = [1.0, 0.05, 0.01];

fn main() -> Result<(), phong::Error> {
    // A key light in front, and a rim light behind the sphere: seen from the eye, the rim
    // light is nearly opposite the viewer, where `H` can face a normal that `L` does not light.
    let lights = [
        Light::point(
            Vec3::new(3.0, 2.0, 3.0),
            Vec3::new(1.0, 0.9, 0.8),
            Attenuation::new(ATT[0], ATT[1], ATT[2])?,
        ),
        Light::directional(Vec3::new(0.3, 0.4, -1.0), Vec3::new(0.4, 0.5, 0.7)),
    ];
    let scene = Scene {
        ambient: GLOBAL_AMBIENT,
        ..Scene::new(&lights, Viewer::Local(EYE))
    };
    let material = Material::from_coefficients(Vec3::new(0.8, 0.3, 0.2), 0.3, 0.7, 0.6, 16.0);

    // The batch: a unit sphere (Fibonacci lattice), normals = positions.
    let points: Vec<Vec3> = (0..POINTS)
        .map(|i| {
            let z = 1.0 - 2.0 * (i as f32 + 0.5) / POINTS as f32;
            let phi = i as f32 * 2.399_963; // the golden angle
            let r = (1.0 - z * z).sqrt();
            Vec3::new(r * phi.cos(), r * phi.sin(), z)
        })
        .collect();
    let soa = |c: usize| -> Vec<f32> { points.iter().map(|p| p[c]).collect() };
    let pos = [soa(0), soa(1), soa(2)];
    let surfaces = Surfaces::new([&pos[0], &pos[1], &pos[2]], [&pos[0], &pos[1], &pos[2]]);

    // Expected: the oracle.
    let mut out = [vec![0.0; POINTS], vec![0.0; POINTS], vec![0.0; POINTS]];
    let rgb = out.each_mut().map(Vec::as_mut_slice);
    batch::shade(&scene, &material, &surfaces, rgb)?;

    println!(
        "{POINTS} points against batch::shade, tolerance {TOLERANCE:e} · max(1, |expected|) per \
         channel.\n"
    );
    // First the other renderer without its bug: this must pass, or the tolerance is too tight
    // for its precision. Then with the bug.
    for bug in [false, true] {
        let got: Vec<Vec3> = points
            .iter()
            .map(|&p| other_renderer(&lights, &material, p, p, bug))
            .collect();
        println!(
            "## Other renderer, {}\n",
            if bug { "buggy" } else { "correct" }
        );
        check(&points, &out, &got);
    }
    Ok(())
}

/// Compares `got` with the oracle's `expected` (as SoA channels) and prints the report.
fn check(points: &[Vec3], expected: &[Vec<f32>; 3], got: &[Vec3]) {
    // Point by point; keep every point outside the tolerance.
    let mut failures: Vec<(usize, Vec3, Vec3, f32)> = Vec::new();
    let mut worst_inside = 0.0f32;
    for (i, &g) in got.iter().enumerate() {
        let e = Vec3::new(expected[0][i], expected[1][i], expected[2][i]);
        let d = ((g - e).abs() / e.abs().max(Vec3::ONE)).max_element();
        if d > TOLERANCE || d.is_nan() {
            failures.push((i, e, g, d));
        } else {
            worst_inside = worst_inside.max(d);
        }
    }
    failures.sort_by(|a, b| b.3.total_cmp(&a.3));

    if !failures.is_empty() {
        println!("| # | position = normal | expected | got | difference |");
        println!("| ---: | --- | --- | --- | ---: |");
        for &(i, e, g, d) in failures.iter().take(SHOW) {
            println!(
                "| {i} | {} | {} | {} | {d:.2e} |",
                v3(points[i]),
                v3(e),
                v3(g)
            );
        }
        println!();
    }
    println!("Points within tolerance differ by at most {worst_inside:.2e}.");
    match failures.first() {
        None => println!("PASS: all {} points within tolerance.\n", got.len()),
        Some(&(i, _, _, d)) => println!(
            "FAIL: {} of {} points outside tolerance (worst {d:.3} at #{i}).\n",
            failures.len(),
            got.len()
        ),
    }
}

/// "Another renderer": the model written independently, as a plain loop over lights with glam and
/// `f32::powf`, stored in an fp16 framebuffer; with `bug`, one deliberate mistake (see below).
fn other_renderer(lights: &[Light], m: &Material, p: Vec3, n: Vec3, bug: bool) -> Vec3 {
    let v = (EYE - p).normalize();
    let mut color = m.emissive + GLOBAL_AMBIENT * m.ambient;
    for light in lights {
        let (l, att) = match light.source {
            Source::Point(q) => {
                let dist = (q - p).length();
                let att = 1.0 / (ATT[0] + ATT[1] * dist + ATT[2] * dist * dist);
                ((q - p) / dist, att.min(1.0))
            }
            Source::Directional(d) => (d.normalize(), 1.0),
        };
        let n_dot_l = n.dot(l);
        let h = (l + v).normalize();
        // The bug: no `N·L > 0` gate on the specular term, so the highlight leaks past the
        // terminator onto the side the light does not reach.
        let lit = bug || n_dot_l > 0.0;
        let spec = if lit {
            n.dot(h).max(0.0).powf(m.shininess)
        } else {
            0.0
        };
        color += att
            * (light.diffuse * m.diffuse * n_dot_l.max(0.0) + light.specular * m.specular * spec);
    }
    Vec3::new(fp16(color.x), fp16(color.y), fp16(color.z))
}

/// `x` rounded to fp16's 11 significant bits (round to nearest; range ignored).
fn fp16(x: f32) -> f32 {
    f32::from_bits((x.to_bits() + 0x1000) & !0x1fff)
}

fn v3(v: Vec3) -> String {
    format!("({:.3}, {:.3}, {:.3})", v.x, v.y, v.z)
}

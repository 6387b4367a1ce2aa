//! Shading many points at once: structure-of-arrays slices in, SIMD lanes inside.
//!
//! ```
//! use phong::glam::Vec3;
//! use phong::batch::{self, Surfaces};
//! use phong::{Attenuation, Light, Material, Scene, Viewer};
//!
//! let lights = [Light::point(Vec3::new(1.0, 2.0, 3.0), Vec3::ONE, Attenuation::NONE)];
//! let scene = Scene::new(&lights, Viewer::Local(Vec3::new(0.0, 0.0, 4.0)));
//! let m = Material::from_coefficients(Vec3::new(0.9, 0.5, 0.2), 0.1, 0.7, 0.4, 16.0);
//! // 37 points on a line, facing +z: any length works (full lane groups, then the tail).
//! let x: Vec<f32> = (0..37).map(|i| i as f32 * 0.05).collect();
//! let (zero, one) = (vec![0.0; 37], vec![1.0; 37]);
//! let surfaces = Surfaces::new([&x, &zero, &zero], [&zero, &zero, &one]);
//! let (mut r, mut g, mut b) = (vec![0.0; 37], vec![0.0; 37], vec![0.0; 37]);
//! batch::shade(&scene, &m, &surfaces, [&mut r, &mut g, &mut b])?;
//! let p = phong::shade_point(&scene, &m, Vec3::new(x[36], 0.0, 0.0), Vec3::Z, Vec3::ONE);
//! assert!((r[36] - p.x).abs() <= p.x.max(1.0) / 65536.0);
//! // Bad input is an error, and nothing is written.
//! let short = vec![0.0; 36];
//! let bad = Surfaces::new([&x, &zero, &short], [&zero, &zero, &one]);
//! assert!(batch::shade(&scene, &m, &bad, [&mut r, &mut g, &mut b]).is_err());
//! # Ok::<(), phong::Error>(())
//! ```
//!
//! The kernels move slices into lanes, run the same code as [`crate::shade_point`] on each lane
//! group, and write the lanes back; the last, partial group is padded with zeros and only its
//! real lanes are written. Parameters (scene, material, slice lengths) are checked first, and an
//! [`Error`] means nothing was written.
//!
//! # Accuracy against `shade_point`
//! Every lane type computes bit-identical geometry to the scalar path, on every target (see
//! [`crate::lanes`]); the one difference is `pow`, which the SIMD types evaluate with
//! [`crate::pow`]'s polynomial (whose Horner steps may use FMA) instead of `libm::powf`. So
//! each output channel differs from [`crate::shade_point`] by at most the `pow` error times the
//! specular (and spot) weights it multiplies:
//! `|batch - shade_point| <= 2⁻¹⁶ · S` per channel, `S` the sum of the magnitudes of the terms
//! (for non-negative colors, `S` is the color itself), for normals no longer than 1 (longer
//! ones raise cosines above 1, where `pow`'s error grows with `n · log2 x`). That is at least 15
//! times tighter than the
//! `1e-4 · max(1, |color|)` OpenGL parity asks for. On top of it, the subnormal flush (crate
//! docs, accuracy section) adds at most `2⁻³² · C`, `C` the terms' magnitudes with every cosine
//! and `pow` at 1 (and the weight at least 1); `tests/batch.rs` enforces it for every lane
//! type over random scenes and batch lengths 0-67, and `ACCURACY.md` has the measured figures.
//! `f32` lanes ([`shade_lanes::<f32>`](shade_lanes)) are bit-identical to `shade_point`;
//! [`crate::lanes::Single`] (the lanes of `shade` on targets without SIMD) computes what each
//! lane of `f32x4` computes.
//!
//! # Outputs
//! Every entry point writes into `[&mut [f32]; 3]` (`[r, g, b]`), so the caller owns the
//! storage, of any kind. From an owned array of three channels, `each_mut` makes the argument
//! without naming each channel:
//!
//! ```
//! # use phong::glam::Vec3;
//! # use phong::batch::{self, Surfaces};
//! # use phong::{Light, Material, Scene, Viewer};
//! # let lights = [Light::directional(Vec3::Z, Vec3::ONE)];
//! # let scene = Scene::new(&lights, Viewer::Infinite(Vec3::Z));
//! # let (p, n) = (vec![0.0f32; 5], vec![1.0f32; 5]);
//! # let surfaces = Surfaces::new([&p, &p, &p], [&p, &p, &n]);
//! let mut rgb = [vec![0.0f32; 5], vec![0.0; 5], vec![0.0; 5]];
//! batch::shade(&scene, &Material::GL_DEFAULT, &surfaces, rgb.each_mut().map(Vec::as_mut_slice))?;
//! let mut fixed = [[0.0f32; 5]; 3];
//! batch::shade(&scene, &Material::GL_DEFAULT, &surfaces, fixed.each_mut().map(|c| &mut c[..]))?;
//! assert_eq!(rgb[1], fixed[1]);
//! # Ok::<(), phong::Error>(())
//! ```
//!
//! # Per-point data
//! Positions, normals, albedo and visibility are not validated (that would cost a pass over the
//! input); the optional per-point specular amount and power are (their ranges are the model's:
//! [`Surfaces::validate`]). Lanes are independent: a NaN, an infinity or a zero normal in one point changes only
//! that point's output, and every other point's output is bit-identical to a run without it,
//! whichever lane group or tail it falls in.

mod kernel;
#[cfg(feature = "rayon")]
mod par;
mod sink;
#[cfg(test)]
mod skips;
mod surfaces;
mod transform;

#[cfg(feature = "rayon")]
pub use par::par_shade;
pub use surfaces::Surfaces;
pub use transform::{transform_normals, transform_normals_with};

pub(crate) use surfaces::check;

use kernel::{run, run_planned};
use sink::{Split, Sum, sum_sink};

use crate::lanes::dispatch::Level;
use glam::Vec3;

use crate::lanes::{Exec, Lane, On, Vec3x};
use crate::model::prepare::LightPlan;
use crate::types::checks::check_out;
use crate::types::{Error, Material, Scene};

/// Shades every point of `surfaces` into `out` (linear RGB, `[r, g, b]`, each of the points'
/// length): [`crate::shade_point`] for each point, within the bound in the [module docs](self),
/// at the best instruction-set level of this CPU ([`Level::detect_or_baseline`]: with `std` on
/// x86_64, AVX-512 or AVX2 + FMA when the CPU has them; else the build's
/// [`crate::lanes::Widest`] lanes).
///
/// # Errors
/// Before anything is written: the scene's or material's first invalid parameter
/// ([`Scene::validate`], [`Material::validate`]), or a slice whose length differs from
/// `position[0]`'s, or a `visibility` count other than the number of lights.
pub fn shade(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    out: [&mut [f32]; 3],
) -> Result<(), Error> {
    shade_with(Level::detect_or_baseline(), scene, material, surfaces, out)
}

/// [`shade`] at the instruction-set level `level` ([`crate::dispatch`]): for `no_std` callers
/// that detect the CPU themselves, and for comparing levels. The same contract, and within the
/// same bound, as [`shade`]; at [`Level::BASELINE`], bit-identical to
/// `shade_lanes::<lanes::Widest>`.
///
/// # Errors
/// As [`shade`].
pub fn shade_with(
    level: Level,
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    out: [&mut [f32]; 3],
) -> Result<(), Error> {
    sum_on(level, scene, material, surfaces, out)
}

/// [`shade`] on the lane type `L`: `f32`, `wide::f32x4`, `wide::f32x8` or `wide::f32x16`.
///
/// # Errors
/// As [`shade`].
pub fn shade_lanes<L: Lane>(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    out: [&mut [f32]; 3],
) -> Result<(), Error> {
    sum_on(On::<L>::LANES, scene, material, surfaces, out)
}

/// [`shade_with`] for a caller that has made its checks ([`check`], and the outputs' lengths) on
/// the scene, material and surfaces it passes (`n` points): [`crate::tiles`] shades each tile
/// through this, so it runs [`shade`]'s kernels, without validating the scene once per tile.
///
/// `planned`: the scene's lights already prepared (for the scene's viewer, specular model and
/// material; see `kernel::run_planned`), standing for `scene.lights`.
pub(crate) fn shade_checked(
    level: Level,
    scene: &Scene,
    material: &Material,
    planned: Option<&[LightPlan]>,
    surfaces: &Surfaces,
    n: usize,
    out: [&mut [f32]; 3],
) {
    let sink = &mut Sum::new(scene, out);
    run_planned(level, scene, material, planned, surfaces, n, sink);
}

/// [`shade_checked`] into `primary` and `secondary` ([`shade_split`]'s outputs), on `exec`
/// (the tiles' level, or [`split_on`]'s after its checks).
pub(crate) fn shade_checked_split<E: Exec>(
    exec: E,
    scene: &Scene,
    material: &Material,
    planned: Option<&[LightPlan]>,
    surfaces: &Surfaces,
    n: usize,
    [primary, secondary]: [[&mut [f32]; 3]; 2],
) {
    let sink = &mut Split(primary, secondary);
    run_planned(exec, scene, material, planned, surfaces, n, sink);
}

/// One channel of what [`shade`] writes from a point's `primary` and `secondary` parts
/// ([`shade_split`]'s): their sum, clamped to `[0, 1]` with `clamp` (the scene's
/// [`Scene::clamp_color`]; the parts clamped first, as GL does), with the lanes' operations.
pub(crate) fn color_sum(clamp: bool, primary: f32, secondary: f32) -> f32 {
    use crate::model::terms::{clamp01, total};
    let (p, s) = (
        Vec3x::<f32>::splat(Vec3::splat(primary)),
        Vec3x::<f32>::splat(Vec3::splat(secondary)),
    );
    if clamp {
        total(true, clamp01(p), clamp01(s)).x
    } else {
        total(false, p, s).x
    }
}

/// [`shade`] with the specular sum apart (OpenGL's separate specular color): `primary` gets
/// everything but the specular terms, `secondary` the specular terms, as
/// [`crate::shade_point_split`]; `primary + secondary` is what [`shade`] writes.
///
/// # Errors
/// As [`shade`] (and for `primary` or `secondary` slices of the wrong length).
pub fn shade_split(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    primary: [&mut [f32]; 3],
    secondary: [&mut [f32]; 3],
) -> Result<(), Error> {
    shade_split_with(
        Level::detect_or_baseline(),
        scene,
        material,
        surfaces,
        primary,
        secondary,
    )
}

/// [`shade_split`] at the instruction-set level `level`, as [`shade_with`].
///
/// # Errors
/// As [`shade_split`].
pub fn shade_split_with(
    level: Level,
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    primary: [&mut [f32]; 3],
    secondary: [&mut [f32]; 3],
) -> Result<(), Error> {
    split_on(level, scene, material, surfaces, [primary, secondary])
}

/// [`shade_split`] on the lane type `L`.
///
/// # Errors
/// As [`shade_split`].
pub fn shade_split_lanes<L: Lane>(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    primary: [&mut [f32]; 3],
    secondary: [&mut [f32]; 3],
) -> Result<(), Error> {
    split_on(
        On::<L>::LANES,
        scene,
        material,
        surfaces,
        [primary, secondary],
    )
}

/// [`shade`] on `exec`: the checks, in their order (the inputs, then `out`), then the
/// kernel into `out`.
fn sum_on<E: Exec>(
    exec: E,
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    out: [&mut [f32]; 3],
) -> Result<(), Error> {
    let (n, mut sink) = sum_sink(scene, material, surfaces, out)?;
    run(exec, scene, material, surfaces, n, &mut sink);
    Ok(())
}

/// [`shade_split`] on `exec`: the checks (the inputs, then `primary`, then `secondary`),
/// then the kernel into `[primary, secondary]`.
fn split_on<E: Exec>(
    exec: E,
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    [primary, secondary]: [[&mut [f32]; 3]; 2],
) -> Result<(), Error> {
    let n = check(scene, material, surfaces)?;
    check_out(&primary, ["primary[0]", "primary[1]", "primary[2]"], n)?;
    let names = ["secondary[0]", "secondary[1]", "secondary[2]"];
    check_out(&secondary, names, n)?;
    shade_checked_split(
        exec,
        scene,
        material,
        None,
        surfaces,
        n,
        [primary, secondary],
    );
    Ok(())
}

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
//! `f32` lanes ([`shade_lanes::<f32>`](shade_lanes)) are bit-identical to `shade_point`.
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

use crate::dispatch::Level;
use crate::error::Error;
use crate::lanes::{COMPACT, Fast, Lane};
use crate::light::Light;
use crate::material::Material;
use crate::normal::NormalMatrix;
use crate::scene::Scene;
use crate::shade::{
    At, Highlight, LightPlan, Prepared, Sums, add_highlight, add_light, add_light_deferred, begin,
    beyond_reach, finish,
};
use crate::vec3::Vec3x;

/// Surface points as structure-of-arrays slices, all of the same length `len = position[0].len()`.
#[derive(Clone, Copy, Debug)]
pub struct Surfaces<'a> {
    /// Positions `p`: `[x, y, z]`.
    pub position: [&'a [f32]; 3],
    /// Normals `N` (used as given: pass unit normals): `[x, y, z]`.
    pub normal: [&'a [f32]; 3],
    /// Per-point albedo `C_d`, multiplying the material's ambient and diffuse colors: `[r, g, b]`;
    /// `None` is white.
    pub albedo: Option<[&'a [f32]; 3]>,
    /// Per-light, per-point visibility in `[0, 1]` (the lecture's semi-local shadow test,
    /// computed by the caller): one slice per light, in the order of [`Scene::lights`]; it scales
    /// that light's diffuse and specular terms (not its ambient term). `None` is fully visible.
    pub visibility: Option<&'a [&'a [f32]]>,
    /// Per-point specular intensity `a >= 0` (a G-buffer's specular amount, as ISPC's
    /// `specularAmount`): the point's specular term is `a · (S ∘ Σ ...)`. `None` is 1.
    pub specular_amount: Option<&'a [f32]>,
    /// Per-point specular exponent `n` in `[0, 4096]` ([`crate::pow::MAX_EXPONENT`]; a G-buffer's
    /// specular power, ISPC's `specularPower`): it replaces the material's shininess (front and
    /// back) at that point, also in [`crate::Specular::NormalizedBlinnPhong`]'s `(n + 8)/(8π)`.
    /// `None` is the material's. A per-point exponent takes the general `pow` on every lane
    /// (`2^(n·log2 x)`, with its bound and no subnormals: [`crate::pow`]); a uniform one keeps
    /// its fast path (squaring for integers).
    pub specular_power: Option<&'a [f32]>,
}

impl<'a> Surfaces<'a> {
    /// Points with these positions and normals, white albedo, fully visible.
    #[must_use]
    pub fn new(position: [&'a [f32]; 3], normal: [&'a [f32]; 3]) -> Self {
        Surfaces {
            position,
            normal,
            albedo: None,
            visibility: None,
            specular_amount: None,
            specular_power: None,
        }
    }

    /// The same points with per-point specular intensity `amount` and exponent `power`
    /// ([`Surfaces::specular_amount`], [`Surfaces::specular_power`]; set either field alone for
    /// one of them). Their lengths and values are checked when the points are shaded
    /// ([`Surfaces::validate`]).
    #[must_use]
    pub fn with_specular(self, amount: &'a [f32], power: &'a [f32]) -> Self {
        Surfaces {
            specular_amount: Some(amount),
            specular_power: Some(power),
            ..self
        }
    }

    /// The number of points, `position[0].len()`.
    #[must_use]
    pub fn len(&self) -> usize {
        self.position[0].len()
    }

    /// Whether there are no points.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Checks that every slice has the same length, that `visibility` has one slice per
    /// light, each of that length, and the per-point specular values: every `specular_amount`
    /// finite and `>= 0`, every `specular_power` in `[0, 4096]` ([`crate::pow::MAX_EXPONENT`]).
    /// Returns the length.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] naming the first slice whose length differs from the one most
    /// of the others share (so a short `position[0]` is blamed, not the slices that agree), or
    /// [`Error::VisibilityCount`], or [`Error::VisibilityLength`] naming the light, or
    /// [`Error::PointOutOfRange`] naming the first bad specular value.
    pub fn validate(&self, lights: usize) -> Result<usize, Error> {
        let n = self.validate_lengths(lights)?;
        let amount = (self.specular_amount, "specular_amount", f32::MAX);
        let power = (
            self.specular_power,
            "specular_power",
            crate::pow::MAX_EXPONENT,
        );
        for (values, slice, max) in [amount, power] {
            let values = values.unwrap_or(&[]);
            // `contains` is false for NaN.
            let bad = values.iter().position(|x| !(0.0..=max).contains(x));
            if let Some((index, &value)) = bad.and_then(|i| Some((i, values.get(i)?))) {
                return Err(Error::PointOutOfRange {
                    slice,
                    index,
                    value,
                    min: 0.0,
                    max,
                });
            }
        }
        Ok(n)
    }

    /// The length checks of [`Surfaces::validate`].
    fn validate_lengths(&self, lights: usize) -> Result<usize, Error> {
        let [p0, p1, p2] = self.position.map(<[f32]>::len);
        let [n0, n1, n2] = self.normal.map(<[f32]>::len);
        let geometry = [
            ("position[0]", p0),
            ("position[1]", p1),
            ("position[2]", p2),
            ("normal[0]", n0),
            ("normal[1]", n1),
            ("normal[2]", n2),
        ];
        // The slices that are there vote (an absent optional one has no say).
        let mut all = [("", 0usize); 11];
        let optional = [
            self.albedo.map(|a| ("albedo[0]", a[0].len())),
            self.albedo.map(|a| ("albedo[1]", a[1].len())),
            self.albedo.map(|a| ("albedo[2]", a[2].len())),
            self.specular_amount.map(|a| ("specular_amount", a.len())),
            self.specular_power.map(|a| ("specular_power", a.len())),
        ];
        let mut k = 0;
        for p in geometry.into_iter().map(Some).chain(optional).flatten() {
            if let Some(slot) = all.get_mut(k) {
                *slot = p;
                k += 1;
            }
        }
        // The present ones, in order: `k` of them.
        let n = same_length(all.get(..k).unwrap_or(&[]))?;
        if let Some(v) = self.visibility {
            if v.len() != lights {
                return Err(Error::VisibilityCount {
                    expected: lights,
                    found: v.len(),
                });
            }
            for (light, s) in v.iter().enumerate() {
                if s.len() != n {
                    return Err(Error::VisibilityLength {
                        light,
                        expected: n,
                        found: s.len(),
                    });
                }
            }
        }
        Ok(n)
    }

    /// Checks that every normal is of unit length within `tolerance` (`| |N| - 1 | <=
    /// tolerance`), for harnesses and debug builds: the kernels use normals as given (as OpenGL
    /// does without `GL_NORMALIZE`), so a normal of length 2 quietly shades wrong (its cosines
    /// double, and `pow` raises them above 1). A pass over the normals, which the kernels never
    /// make themselves; it never panics. In debug builds of your own code:
    ///
    /// ```
    /// # use phong::batch::Surfaces;
    /// # let (p, n) = ([0.0f32; 2], [0.0f32, 0.6]);
    /// # let z = [1.0f32, 0.8];
    /// let surfaces = Surfaces::new([&p, &p, &p], [&n, &p, &z]);
    /// debug_assert_eq!(surfaces.check_unit_normals(1e-4), Ok(()));
    /// // For one normal (shade_point), glam has `Vec3::is_normalized`.
    /// ```
    ///
    /// # Errors
    /// [`Error::NotUnitNormal`] for the first normal that is not (a NaN length included), or
    /// [`Error::LengthMismatch`] if the normal slices differ in length.
    pub fn check_unit_normals(&self, tolerance: f32) -> Result<(), Error> {
        let [x, y, z] = self.normal;
        same_length(&[
            ("normal[0]", x.len()),
            ("normal[1]", y.len()),
            ("normal[2]", z.len()),
        ])?;
        for (index, ((&x, &y), &z)) in x.iter().zip(y).zip(z).enumerate() {
            let length = glam::Vec3::new(x, y, z).length();
            let unit = (length - 1.0).abs() <= tolerance; // false for a NaN length
            if !unit {
                return Err(Error::NotUnitNormal { index, length });
            }
        }
        Ok(())
    }

    /// Points `start..start + len`, with `visibility` replaced by `vis` (the caller slices it).
    #[cfg(feature = "rayon")]
    fn range<'v>(&self, start: usize, len: usize, vis: Option<&'v [&'v [f32]]>) -> Surfaces<'v>
    where
        'a: 'v,
    {
        let t = |s: &'a [f32]| s.get(start..start + len).unwrap_or(&[]);
        let t3 = |s: [&'a [f32]; 3]| [t(s[0]), t(s[1]), t(s[2])];
        Surfaces {
            position: t3(self.position),
            normal: t3(self.normal),
            albedo: self.albedo.map(t3),
            visibility: vis,
            specular_amount: self.specular_amount.map(t),
            specular_power: self.specular_power.map(t),
        }
    }
}

/// Where a kernel's results go.
trait Sink {
    /// Whether every output slice has length `n`.
    fn len_is(&self, n: usize) -> bool;

    /// Writes lane group results at point index `at` (only the lanes that exist; `FULL`: all
    /// of them do).
    fn put<L: Lane, const FULL: bool>(&mut self, at: usize, primary: Vec3x<L>, secondary: Vec3x<L>);
}

/// Writes `v` at `at` into three slices.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn put3<L: Lane, const FULL: bool>(out: &mut [&mut [f32]; 3], at: usize, v: Vec3x<L>) {
    let [x, y, z] = out;
    if FULL {
        v.x.store_full(x, at);
        v.y.store_full(y, at);
        v.z.store_full(z, at);
    } else {
        v.store(rgb_at(out, at));
    }
}

/// `primary + secondary` into one RGB array.
struct Sum<'o>([&'o mut [f32]; 3]);

/// `primary` and `secondary` into two RGB arrays.
struct Split<'o>([&'o mut [f32]; 3], [&'o mut [f32]; 3]);

fn rgb_at<'s>(out: &'s mut [&mut [f32]; 3], at: usize) -> [&'s mut [f32]; 3] {
    let [r, g, b] = out;
    [
        r.get_mut(at..).unwrap_or(&mut []),
        g.get_mut(at..).unwrap_or(&mut []),
        b.get_mut(at..).unwrap_or(&mut []),
    ]
}

impl Sink for Sum<'_> {
    fn len_is(&self, n: usize) -> bool {
        self.0.iter().all(|c| c.len() == n)
    }
    #[inline(always)]
    fn put<L: Lane, const FULL: bool>(
        &mut self,
        at: usize,
        primary: Vec3x<L>,
        secondary: Vec3x<L>,
    ) {
        put3::<L, FULL>(&mut self.0, at, primary + secondary);
    }
}

impl Sink for Split<'_> {
    fn len_is(&self, n: usize) -> bool {
        self.0.iter().chain(&self.1).all(|c| c.len() == n)
    }
    #[inline(always)]
    fn put<L: Lane, const FULL: bool>(
        &mut self,
        at: usize,
        primary: Vec3x<L>,
        secondary: Vec3x<L>,
    ) {
        put3::<L, FULL>(&mut self.0, at, primary);
        put3::<L, FULL>(&mut self.1, at, secondary);
    }
}

/// Checks that the output slices have the points' length `n`.
pub(crate) fn check_out(
    out: &[&mut [f32]; 3],
    names: [&'static str; 3],
    n: usize,
) -> Result<(), Error> {
    for (s, slice) in out.iter().zip(names) {
        expect_len(n, slice, s.len())?;
    }
    Ok(())
}

/// `Ok` if `found == expected`, else [`Error::LengthMismatch`] naming `slice`: an output's
/// length against the input's.
pub(crate) fn expect_len(expected: usize, slice: &'static str, found: usize) -> Result<(), Error> {
    if found == expected {
        Ok(())
    } else {
        Err(Error::LengthMismatch {
            slice,
            expected,
            found,
        })
    }
}

/// The length the named slices share: the one most of them have (the first slice's on a tie),
/// or [`Error::LengthMismatch`] naming the first slice that differs from it. The one length
/// check of the module: a slice is blamed only when the others outvote it.
pub(crate) fn same_length(slices: &[(&'static str, usize)]) -> Result<usize, Error> {
    let votes = |len: usize| slices.iter().filter(|s| s.1 == len).count();
    let mut best = slices.first().map_or(0, |s| s.1);
    for &(_, len) in slices {
        if votes(len) > votes(best) {
            best = len;
        }
    }
    match slices.iter().find(|s| s.1 != best) {
        Some(&(slice, found)) => Err(Error::LengthMismatch {
            slice,
            expected: best,
            found,
        }),
        None => Ok(best),
    }
}

pub(crate) fn check(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
) -> Result<usize, Error> {
    scene.validate()?;
    material.validate()?;
    surfaces.validate(scene.lights.len())
}

/// The checks of [`shade`] and its variants, in their order (the inputs, then `out`): the
/// number of points and the sink that writes them.
fn sum_sink<'o>(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    out: [&'o mut [f32]; 3],
) -> Result<(usize, Sum<'o>), Error> {
    let n = check(scene, material, surfaces)?;
    check_out(&out, ["out[0]", "out[1]", "out[2]"], n)?;
    Ok((n, Sum(out)))
}

/// [`sum_sink`] for [`shade_split`] and its variants (`primary`, then `secondary`).
fn split_sink<'o>(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    primary: [&'o mut [f32]; 3],
    secondary: [&'o mut [f32]; 3],
) -> Result<(usize, Split<'o>), Error> {
    let n = check(scene, material, surfaces)?;
    check_out(&primary, ["primary[0]", "primary[1]", "primary[2]"], n)?;
    check_out(
        &secondary,
        ["secondary[0]", "secondary[1]", "secondary[2]"],
        n,
    )?;
    Ok((n, Split(primary, secondary)))
}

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
    let (n, mut sink) = sum_sink(scene, material, surfaces, out)?;
    run_at(level, scene, material, surfaces, n, &mut sink);
    Ok(())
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
    let (n, mut sink) = sum_sink(scene, material, surfaces, out)?;
    run(Plain::<L>::KERNELS, scene, material, surfaces, n, &mut sink);
    Ok(())
}

/// [`shade`] for a caller that has made its checks ([`check`], [`check_out`]) on the scene,
/// material and surfaces it passes (`n` points): [`crate::tiles`] shades each tile through
/// this, so it runs [`shade`]'s kernels, without validating the scene once per tile.
pub(crate) fn shade_checked(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    n: usize,
    out: [&mut [f32]; 3],
) {
    run_at(
        Level::detect_or_baseline(),
        scene,
        material,
        surfaces,
        n,
        &mut Sum(out),
    );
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
    let (n, mut sink) = split_sink(scene, material, surfaces, primary, secondary)?;
    run_at(level, scene, material, surfaces, n, &mut sink);
    Ok(())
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
    let (n, mut sink) = split_sink(scene, material, surfaces, primary, secondary)?;
    run(Plain::<L>::KERNELS, scene, material, surfaces, n, &mut sink);
    Ok(())
}

/// Lights prepared at once; more lights are taken in chunks of this many.
const CHUNK: usize = 16;
/// Lane groups per block when the lights come in several chunks.
const BLOCK: usize = 8;

/// Lanes from `src` at `at`: a full group (`FULL`) or the zero-padded tail.
#[inline(always)]
fn get<L: Lane, const FULL: bool>(src: &[f32], at: usize) -> L {
    if FULL {
        L::load_full(src, at)
    } else {
        L::load(src.get(at..).unwrap_or(&[]))
    }
}

#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn get3<L: Lane, const FULL: bool>(src: [&[f32]; 3], at: usize) -> Vec3x<L> {
    Vec3x::new(
        get::<L, FULL>(src[0], at),
        get::<L, FULL>(src[1], at),
        get::<L, FULL>(src[2], at),
    )
}

/// Loads and starts lane group `at`.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn load<L: Lane, const FULL: bool>(pre: &Prepared, s: &Surfaces, at: usize) -> At<L> {
    begin(
        pre,
        get3::<L, FULL>(s.position, at),
        get3::<L, FULL>(s.normal, at),
    )
    .with_specular(
        s.specular_amount.map(|a| get::<L, FULL>(a, at)),
        s.specular_power.map(|n| get::<L, FULL>(n, at)),
    )
}

#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn albedo<L: Lane, const FULL: bool>(s: &Surfaces, at: usize) -> Vec3x<L> {
    match s.albedo {
        Some(a) => get3::<L, FULL>(a, at),
        None => Vec3x::splat(glam::Vec3::ONE),
    }
}

#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn visibility<L: Lane, const FULL: bool>(s: &Surfaces, light: usize, at: usize) -> Option<L> {
    let v = s.visibility?;
    Some(get::<L, FULL>(v.get(light)?, at))
}

/// Prepares `lights` into `plans` (the rest `OFF`), returning how many.
fn prepare(pre: &Prepared, lights: &[Light], plans: &mut [LightPlan; CHUNK]) -> usize {
    let mut k = 0;
    for (p, l) in plans.iter_mut().zip(lights) {
        *p = LightPlan::new(l, pre);
        k += 1;
    }
    k
}

/// Calls the macro `$m` with the light keys that get a kernel of their own (the common kinds of
/// light), so that the per-light and the uniform dispatch specialize the same list.
macro_rules! specialized {
    ($m:ident) => {
        $m!(
            POINT | ATT_POLY | SPECULAR,
            POINT | ATT_WINDOW | SPECULAR,
            POINT | SPECULAR,
            POINT | ATT_POLY | SPECULAR | PHONG,
            POINT | ATT_POLY,
            SPECULAR,
            SPECULAR | HALF
        )
    };
}

pub(crate) use specialized;

/// One light for one lane group, through the kernel specialized for the light's key where
/// there is one (the common kinds of light; any other goes through the kernel that tests the key
/// at run time). A branch per light and group, always the same way for the same light.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn light_kernel<L: Lane>(
    pre: &Prepared,
    light: &LightPlan,
    p: &At<L>,
    vis: Option<L>,
    sums: &mut Sums<L>,
) {
    if COMPACT {
        add_light::<L, 0>(pre, light, p, vis, sums);
    } else {
        use crate::shade::{flags::*, key::*};
        macro_rules! fixed {
            ($($k:expr),*) => {
                match light.key {
                    $( x if x == $k => add_light::<L, { FIXED | VIS | BACK | $k }>(pre, light, p, vis, sums), )*
                    _ => add_light::<L, 0>(pre, light, p, vis, sums),
                }
            };
        }
        specialized!(fixed)
    }
}

/// Every lane group through `plans` with the kernel `K`: the full groups, then the tail. Not
/// inlined: each kernel is a function of its own (and, unoptimized, a stack frame of its own).
#[inline(never)]
fn all_lights<L: Lane, S: Sink, const K: u32>(
    pre: &Prepared,
    plans: &[LightPlan],
    s: &Surfaces,
    n: usize,
    sink: &mut S,
) {
    all_lights_body::<L, S, K>(pre, plans, s, n, sink);
}

/// The body of [`all_lights`], inlined into each compilation of it (the baseline's, and the
/// `#[target_feature]` ones of [`x86`]).
#[inline(always)]
fn all_lights_body<L: Lane, S: Sink, const K: u32>(
    pre: &Prepared,
    plans: &[LightPlan],
    s: &Surfaces,
    n: usize,
    sink: &mut S,
) {
    // Every slice has length `n` (validated); saying so here, once, lets the compiler drop the
    // bounds checks of the full groups' loads.
    let lens_ok = s.position.iter().chain(&s.normal).all(|c| c.len() == n)
        && s.albedo.is_none_or(|a| a.iter().all(|c| c.len() == n))
        && s.specular_amount.is_none_or(|c| c.len() == n)
        && s.specular_power.is_none_or(|c| c.len() == n)
        && sink.len_is(n);
    if !lens_ok {
        return;
    }
    let local = Surfaces {
        position: s.position.map(|c| c.get(..n).unwrap_or(&[])),
        normal: s.normal.map(|c| c.get(..n).unwrap_or(&[])),
        albedo: s.albedo.map(|a| a.map(|c| c.get(..n).unwrap_or(&[]))),
        specular_amount: s.specular_amount.map(|c| c.get(..n).unwrap_or(&[])),
        specular_power: s.specular_power.map(|c| c.get(..n).unwrap_or(&[])),
        ..*s
    };
    let mut at = 0;
    while at + L::LANES <= n {
        group::<L, S, K, true>(pre, plans, &local, at, sink);
        at += L::LANES;
    }
    if at < n {
        tail_group::<L, S, K>(pre, plans, &local, at, sink);
    }
}

/// The most lanes of any lane type.
const MAX_LANES: usize = 16;

/// The partial lane group at `at` (the last `n - at < L::LANES` points): copied into zero-padded
/// buffers of a full group, through the full group's kernel (the same values as a partial
/// load's, so the same results; one compilation of the kernel instead of two), and the real
/// lanes written back.
#[cfg_attr(debug_assertions, inline(never))]
#[cfg_attr(not(debug_assertions), inline(always))]
fn tail_group<L: Lane, S: Sink, const K: u32>(
    pre: &Prepared,
    plans: &[LightPlan],
    s: &Surfaces,
    at: usize,
    sink: &mut S,
) {
    let lanes = L::LANES.min(MAX_LANES);
    let pad = |src: &[f32], buf: &mut [f32; MAX_LANES]| {
        for (d, v) in buf.iter_mut().zip(src.get(at..).unwrap_or(&[])) {
            *d = *v;
        }
    };
    let mut buf = [[0.0; MAX_LANES]; 11];
    let [p0, p1, p2, n0, n1, n2, a0, a1, a2, sa, sp] = &mut buf;
    for (src, b) in s
        .position
        .iter()
        .chain(&s.normal)
        .zip([p0, p1, p2, n0, n1, n2])
    {
        pad(src, b);
    }
    if let Some(a) = s.albedo {
        for (src, b) in a.iter().zip([a0, a1, a2]) {
            pad(src, b);
        }
    }
    for (src, b) in [(s.specular_amount, sa), (s.specular_power, sp)] {
        if let Some(src) = src {
            pad(src, b);
        }
    }
    let mut vis_buf = [[0.0; MAX_LANES]; CHUNK];
    let mut vis_refs: [&[f32]; CHUNK] = [&[]; CHUNK];
    if let Some(v) = s.visibility {
        for (src, b) in v.iter().zip(vis_buf.iter_mut()) {
            pad(src, b);
        }
    }
    for (r, b) in vis_refs.iter_mut().zip(&vis_buf) {
        *r = first(b, lanes);
    }
    let [p0, p1, p2, n0, n1, n2, a0, a1, a2, sa, sp] = &buf;
    let cut = |b| first(b, lanes);
    let padded = Surfaces {
        position: [cut(p0), cut(p1), cut(p2)],
        normal: [cut(n0), cut(n1), cut(n2)],
        albedo: s.albedo.map(|_| [cut(a0), cut(a1), cut(a2)]),
        visibility: s.visibility.map(|v| vis_refs.get(..v.len()).unwrap_or(&[])),
        specular_amount: s.specular_amount.map(|_| cut(sa)),
        specular_power: s.specular_power.map(|_| cut(sp)),
    };
    let (primary, secondary) = eval::<L, K, true>(pre, plans, &padded, 0);
    sink.put::<L, false>(at, primary, secondary);
}

/// `b[..lanes]`.
#[inline(always)]
fn first(b: &[f32; MAX_LANES], lanes: usize) -> &[f32] {
    b.get(..lanes).unwrap_or(&[])
}

/// Lane group `at` through `plans` with the kernel `K` (`FULL`: all its lanes exist).
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn group<L: Lane, S: Sink, const K: u32, const FULL: bool>(
    pre: &Prepared,
    plans: &[LightPlan],
    s: &Surfaces,
    at: usize,
    sink: &mut S,
) {
    let (primary, secondary) = eval::<L, K, FULL>(pre, plans, s, at);
    sink.put::<L, FULL>(at, primary, secondary);
}

/// The primary and secondary colors of lane group `at` through `plans` with the kernel `K`.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn eval<L: Lane, const K: u32, const FULL: bool>(
    pre: &Prepared,
    plans: &[LightPlan],
    s: &Surfaces,
    at: usize,
) -> (Vec3x<L>, Vec3x<L>) {
    let p = load::<L, FULL>(pre, s, at);
    let mut sums = Sums::zero();
    // A windowed light beyond every lane's reach is skipped (its terms are exactly zero there:
    // `beyond_reach`); not with visibility, whose NaNs would otherwise reach the sums.
    if K == 0 {
        for (i, light) in plans.iter().enumerate() {
            let vis = visibility::<L, FULL>(s, i, at);
            if vis.is_none() && beyond_reach(light, light.key, &p) {
                continue;
            }
            light_kernel(pre, light, &p, vis, &mut sums);
        }
    } else {
        // Software-pipelined: each light's geometry is issued before the previous light's
        // highlight (its `pow`), so the two long chains overlap. Highlights still go in order.
        let mut pending: Option<Highlight<L>> = None;
        for (i, light) in plans.iter().enumerate() {
            let vis = visibility::<L, FULL>(s, i, at);
            if vis.is_none() && beyond_reach(light, K, &p) {
                continue;
            }
            let next = add_light_deferred::<L, K>(light, &p, vis, &mut sums);
            if let Some(h) = pending {
                add_highlight::<L, K>(pre, &p, h, &mut sums);
            }
            pending = next;
        }
        if let Some(h) = pending {
            add_highlight::<L, K>(pre, &p, h, &mut sums);
        }
    }
    finish(pre, &p, albedo::<L, FULL>(s, at), &sums)
}

/// The kernel: each lane group through the lights in scene order (as `shade_point` sums them),
/// then the material. Up to [`CHUNK`] lights are prepared once; more are prepared a chunk at a
/// time for blocks of [`BLOCK`] groups, whose state waits between chunks.
fn run<T: Kernels, S: Sink>(
    k: T,
    scene: &Scene,
    material: &Material,
    s: &Surfaces,
    n: usize,
    sink: &mut S,
) {
    let pre = Prepared::new(scene, material);
    // (With `COMPACT`, every scene takes the blocked path below: one copy of the general
    // kernel.)
    if !COMPACT && scene.lights.len() <= CHUNK {
        let mut plans = [LightPlan::OFF; CHUNK];
        let count = prepare(&pre, scene.lights, &mut plans);
        let plans = plans.get(..count).unwrap_or(&[]);
        use crate::shade::{flags::*, key::*};
        // One kind of light, no visibility, one exponent: a kernel with every test resolved.
        let uniform = plans
            .first()
            .map(|p| p.key)
            .filter(|&k0| plans.iter().all(|p| p.key == k0))
            .filter(|_| s.visibility.is_none() && !pre.back_exponent);
        macro_rules! uniform {
            ($($k:expr),*) => {
                match uniform {
                    $( Some(x) if x == $k => return k.all_lights::<S, { FIXED | $k }>(&pre, plans, s, n, sink), )*
                    _ => return k.all_lights::<S, 0>(&pre, plans, s, n, sink),
                }
            };
        }
        specialized!(uniform);
    }
    k.blocked(scene, &pre, s, n, sink);
}

/// [`run`] at `level`: the `#[target_feature]` kernels of [`x86`] where the level is above what
/// the build's own target features give, else the build's [`Fast`] lanes.
fn run_at<S: Sink>(
    level: Level,
    scene: &Scene,
    material: &Material,
    s: &Surfaces,
    n: usize,
    sink: &mut S,
) {
    #[cfg(target_arch = "x86_64")]
    if level.isa() > Level::compiled().isa() {
        if let Some(k) = x86::Avx512::new(level) {
            return run(k, scene, material, s, n, sink);
        }
        if let Some(k) = x86::Avx2::new(level) {
            return run(k, scene, material, s, n, sink);
        }
    }
    let _ = level;
    run(Plain::<Fast>::KERNELS, scene, material, s, n, sink);
}

/// The lanes, and the compilation of the kernels, of one instruction set.
trait Kernels: Copy {
    /// The lane type.
    type L: Lane;

    /// [`all_lights`], compiled for this instruction set.
    fn all_lights<S: Sink, const K: u32>(
        self,
        pre: &Prepared,
        plans: &[LightPlan],
        s: &Surfaces,
        n: usize,
        sink: &mut S,
    );

    /// [`blocked`], compiled for this instruction set.
    fn blocked<S: Sink>(self, scene: &Scene, pre: &Prepared, s: &Surfaces, n: usize, sink: &mut S);

    /// `body` on these lanes, compiled for this instruction set.
    fn run<B: Body>(self, body: B);
}

/// A loop over lane groups written once for every lane type, which [`body_at`] compiles for each
/// instruction set and runs at a [`Level`] (the normal transform and [`crate::encode`]'s
/// encoders; the shading kernels have their own entries in [`Kernels`]).
pub(crate) trait Body {
    /// The loop on the lanes `L`. Its input is validated before: it only reads and writes what
    /// the checks allowed.
    fn run<L: Lane>(self);
}

/// `body` at the instruction-set level `level`: the AVX-512 or AVX2 + FMA compilation of it where
/// `level` is above the build's own (x86_64), else the build's [`Fast`] lanes.
#[inline(always)]
pub(crate) fn body_at<B: Body>(level: Level, body: B) {
    #[cfg(target_arch = "x86_64")]
    if level.isa() > Level::compiled().isa() {
        if let Some(k) = x86::Avx512::new(level) {
            return k.run(body);
        }
        if let Some(k) = x86::Avx2::new(level) {
            return k.run(body);
        }
    }
    let _ = level;
    Plain::<Fast>::KERNELS.run(body);
}

/// The kernels on the lanes `L`, compiled for the build's target features.
struct Plain<L>(core::marker::PhantomData<L>);

impl<L> Clone for Plain<L> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<L> Copy for Plain<L> {}

impl<L> Plain<L> {
    const KERNELS: Self = Plain(core::marker::PhantomData);
}

impl<L: Lane> Kernels for Plain<L> {
    type L = L;

    #[inline(always)]
    fn all_lights<S: Sink, const K: u32>(
        self,
        pre: &Prepared,
        plans: &[LightPlan],
        s: &Surfaces,
        n: usize,
        sink: &mut S,
    ) {
        all_lights::<L, S, K>(pre, plans, s, n, sink);
    }

    #[inline(always)]
    fn blocked<S: Sink>(self, scene: &Scene, pre: &Prepared, s: &Surfaces, n: usize, sink: &mut S) {
        blocked::<L, S>(scene, pre, s, n, sink);
    }

    #[inline(always)]
    fn run<B: Body>(self, body: B) {
        body.run::<L>();
    }
}

/// Any number of lights, each tested at run time (the general kernel): blocks of [`BLOCK`]
/// lane groups, through the lights a chunk of [`CHUNK`] at a time.
#[inline(never)]
fn blocked<L: Lane, S: Sink>(scene: &Scene, pre: &Prepared, s: &Surfaces, n: usize, sink: &mut S) {
    blocked_body::<L, S>(scene, pre, s, n, sink);
}

/// The body of [`blocked`], inlined into each compilation of it.
#[inline(always)]
fn blocked_body<L: Lane, S: Sink>(
    scene: &Scene,
    pre: &Prepared,
    s: &Surfaces,
    n: usize,
    sink: &mut S,
) {
    let mut plans = [LightPlan::OFF; CHUNK];
    let mut state = [(load::<L, false>(pre, s, n), Sums::<L>::zero()); BLOCK];
    let mut at = 0;
    while at < n {
        let groups = (n - at).div_ceil(L::LANES).min(BLOCK);
        let block = state.get_mut(..groups).unwrap_or(&mut []);
        for (g, st) in block.iter_mut().enumerate() {
            *st = (load::<L, false>(pre, s, at + g * L::LANES), Sums::zero());
        }
        for (c, chunk) in scene.lights.chunks(CHUNK).enumerate() {
            let k = prepare(pre, chunk, &mut plans);
            for (g, (p, sums)) in block.iter_mut().enumerate() {
                let o = at + g * L::LANES;
                for (i, light) in plans.iter().take(k).enumerate() {
                    let vis = visibility::<L, false>(s, c * CHUNK + i, o);
                    if vis.is_none() && beyond_reach(light, light.key, p) {
                        continue;
                    }
                    light_kernel(pre, light, p, vis, sums);
                }
            }
        }
        for (g, (p, sums)) in block.iter().enumerate() {
            let o = at + g * L::LANES;
            let (primary, secondary) = finish(pre, p, albedo::<L, false>(s, o), sums);
            sink.put::<L, false>(o, primary, secondary);
        }
        at += groups * L::LANES;
    }
}

/// The kernels compiled for AVX-512 (on [`crate::x86::Z16`] lanes) and for AVX2 + FMA (on
/// [`crate::x86::Y16`]).
#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::{Body, Kernels, Sink, Surfaces, all_lights_body, blocked_body};
    use crate::dispatch::{Isa, Level};
    use crate::prepare::{LightPlan, Prepared};
    use crate::scene::Scene;
    use crate::x86::{Y16, Z16};

    macro_rules! isa {
        ($name:ident, $lanes:ty, $isa:expr, $features:literal, $all:ident, $blocked:ident, $run:ident) => {
            /// The proof that the CPU has this instruction set: made only from a [`Level`] of
            /// at least it (which is itself that proof, see [`Level`]).
            #[derive(Clone, Copy)]
            pub(super) struct $name(());

            impl $name {
                pub(super) fn new(level: Level) -> Option<Self> {
                    (level.isa() >= $isa).then_some($name(()))
                }
            }

            impl Kernels for $name {
                type L = $lanes;

                #[inline(always)]
                fn all_lights<S: Sink, const K: u32>(
                    self,
                    pre: &Prepared,
                    plans: &[LightPlan],
                    s: &Surfaces,
                    n: usize,
                    sink: &mut S,
                ) {
                    // SAFETY: `self` exists, so a `Level` of at least this instruction set
                    // did: the CPU has every feature `$all` is compiled with (`Level`'s
                    // contract, kept by `Level::detect` and `Level::new_unchecked`'s caller).
                    #[allow(unsafe_code)]
                    unsafe {
                        $all::<S, K>(pre, plans, s, n, sink)
                    }
                }

                #[inline(always)]
                fn blocked<S: Sink>(
                    self,
                    scene: &Scene,
                    pre: &Prepared,
                    s: &Surfaces,
                    n: usize,
                    sink: &mut S,
                ) {
                    // SAFETY: as for `all_lights`.
                    #[allow(unsafe_code)]
                    unsafe {
                        $blocked::<S>(scene, pre, s, n, sink)
                    }
                }

                #[inline(always)]
                fn run<B: Body>(self, body: B) {
                    // SAFETY: as for `all_lights`.
                    #[allow(unsafe_code)]
                    unsafe {
                        $run(body)
                    }
                }
            }

            #[target_feature(enable = $features)]
            fn $all<S: Sink, const K: u32>(
                pre: &Prepared,
                plans: &[LightPlan],
                s: &Surfaces,
                n: usize,
                sink: &mut S,
            ) {
                all_lights_body::<$lanes, S, K>(pre, plans, s, n, sink);
            }

            #[target_feature(enable = $features)]
            fn $blocked<S: Sink>(
                scene: &Scene,
                pre: &Prepared,
                s: &Surfaces,
                n: usize,
                sink: &mut S,
            ) {
                blocked_body::<$lanes, S>(scene, pre, s, n, sink);
            }

            #[target_feature(enable = $features)]
            fn $run<B: Body>(body: B) {
                body.run::<$lanes>();
            }
        };
    }

    isa!(
        Avx512,
        Z16,
        Isa::Avx512,
        "avx512f,avx512dq,avx512vl,avx512bw,avx2,fma",
        avx512_all_lights,
        avx512_blocked,
        avx512_run
    );
    isa!(
        Avx2,
        Y16,
        Isa::Avx2Fma,
        "avx2,fma",
        avx2_all_lights,
        avx2_blocked,
        avx2_run
    );
}

/// Transforms every normal of a structure-of-arrays array in place: `n ← normalize(M⁻ᵀ n)`
/// (lecture pages 21-23), as [`NormalMatrix::transform`] does for one (bit-identical), at the
/// best instruction-set level of this CPU, as [`shade`].
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if the three slices differ in length.
pub fn transform_normals(m: &NormalMatrix, normal: [&mut [f32]; 3]) -> Result<(), Error> {
    transform_normals_with(Level::detect_or_baseline(), m, normal)
}

/// [`transform_normals`] at the instruction-set level `level` ([`crate::dispatch`]), as
/// [`shade_with`]. Every level gives the same bits (the transform is multiplies, adds, a
/// square root and a division, each IEEE and unfused in every lane type).
///
/// # Errors
/// As [`transform_normals`].
pub fn transform_normals_with(
    level: Level,
    m: &NormalMatrix,
    normal: [&mut [f32]; 3],
) -> Result<(), Error> {
    let [x, y, z] = normal;
    let n = same_length(&[
        ("normal[0]", x.len()),
        ("normal[1]", y.len()),
        ("normal[2]", z.len()),
    ])?;
    body_at(
        level,
        Transform {
            m,
            normal: [x, y, z],
            n,
        },
    );
    Ok(())
}

/// The loop of [`transform_normals`]: the first `n` normals of each slice.
struct Transform<'a> {
    m: &'a NormalMatrix,
    normal: [&'a mut [f32]; 3],
    n: usize,
}

impl Body for Transform<'_> {
    #[inline(always)]
    fn run<L: Lane>(self) {
        let Transform { m, normal, n } = self;
        let [x, y, z] = normal;
        // An index loop over `get`/`get_mut` (no `chunks_mut(..).zip(..)`, whose size hint divides
        // by the chunk length): its bounds need no inlining to be proven, so no panic path is
        // left at any opt-level.
        let mut at = 0;
        while at < n {
            let v = Vec3x::<L>::load([tail(x, at), tail(y, at), tail(z, at)]);
            m.transform_lanes(v)
                .store([tail_mut(x, at), tail_mut(y, at), tail_mut(z, at)]);
            at = at.saturating_add(<L as Lane>::LANES);
        }
    }
}

/// `s[at..]`, or empty.
#[inline(always)]
fn tail(s: &[f32], at: usize) -> &[f32] {
    s.get(at..).unwrap_or(&[])
}

/// `s[at..]`, or empty.
#[inline(always)]
fn tail_mut(s: &mut [f32], at: usize) -> &mut [f32] {
    s.get_mut(at..).unwrap_or(&mut [])
}

/// The fewest and the most points per task of [`par_shade`].
///
/// A batch is cut into one task per thread where that gives each at most `PAR_MAX` points
/// (a small batch: as few tasks as threads, since every task costs a hand-off between
/// threads), else into tasks of `PAR_MAX` (16,384 points, 576 KiB of input and output: a
/// share of an L2, and many tasks for the pool to balance). On the Intel Xeon of
/// BENCHMARKS.md, 16,384 points on 2 threads: 1.08x [`shade`] in 4 tasks of 4096, 1.34x in 2.
#[cfg(feature = "rayon")]
const PAR_MIN: usize = 1024;
#[cfg(feature = "rayon")]
const PAR_MAX: usize = 16_384;

/// Points per task of [`par_shade`] for `n` points on `threads` threads: `n / threads`
/// rounded up to whole lane groups of 16, within `[PAR_MIN, PAR_MAX]`.
#[cfg(feature = "rayon")]
fn par_chunk(n: usize, threads: usize) -> usize {
    n.div_ceil(threads.max(1))
        .next_multiple_of(16)
        .clamp(PAR_MIN, PAR_MAX)
}

/// [`shade`] across threads (feature `rayon`): the batch is split into chunks (one per thread
/// of rayon's global pool for up to 16,384 points per thread, else of 16,384 points), shaded in
/// parallel on that pool. Same contract and the same results, bit for bit,
/// as [`shade`].
///
/// # Errors
/// As [`shade`], before any thread starts.
#[cfg(feature = "rayon")]
#[cfg_attr(docsrs, doc(cfg(feature = "rayon")))]
pub fn par_shade(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    out: [&mut [f32]; 3],
) -> Result<(), Error> {
    use rayon::prelude::*;
    let level = Level::detect();
    let n = check(scene, material, surfaces)?;
    check_out(&out, ["out[0]", "out[1]", "out[2]"], n)?;
    let [r, g, b] = out;
    let chunk = par_chunk(n, rayon::current_num_threads());
    r.par_chunks_mut(chunk)
        .zip(g.par_chunks_mut(chunk))
        .zip(b.par_chunks_mut(chunk))
        .enumerate()
        .for_each(|(i, ((r, g), b))| {
            let (start, len) = (i * chunk, r.len());
            let vis: Option<std::vec::Vec<&[f32]>> = surfaces.visibility.map(|v| {
                v.iter()
                    .map(|s| s.get(start..start + len).unwrap_or(&[]))
                    .collect()
            });
            let part = surfaces.range(start, len, vis.as_deref());
            run_at(level, scene, material, &part, len, &mut Sum([r, g, b]));
        });
    Ok(())
}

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
//! [`crate::pow`]'s polynomial (whose Horner steps may use FMA) instead of `libm::powf`. So each output channel differs from [`crate::shade_point`] by at most
//! the `pow` error times the specular (and spot) weights it multiplies:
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
//! # Per-point data
//! Positions, normals, albedo and visibility are not validated (that would cost a pass over the
//! input). Lanes are independent: a NaN, an infinity or a zero normal in one point changes only
//! that point's output, and every other point's output is bit-identical to a run without it,
//! whichever lane group or tail it falls in.

use crate::error::Error;
use crate::lanes::{Fast, Lane, Widest};
use crate::light::Light;
use crate::material::Material;
use crate::normal::NormalMatrix;
use crate::scene::Scene;
use crate::shade::{
    At, Highlight, LightPlan, Prepared, Sums, add_highlight, add_light, add_light_deferred, begin,
    finish,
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

    /// Checks that every slice has length `len()`, and that `visibility` has one slice per light.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] naming the first slice with another length, or
    /// [`Error::VisibilityCount`].
    pub fn validate(&self, lights: usize) -> Result<usize, Error> {
        let n = self.len();
        let same = |slice: &'static str, s: &[f32]| {
            if s.len() == n {
                Ok(())
            } else {
                Err(Error::LengthMismatch {
                    slice,
                    expected: n,
                    found: s.len(),
                })
            }
        };
        same("position[1]", self.position[1])?;
        same("position[2]", self.position[2])?;
        same("normal[0]", self.normal[0])?;
        same("normal[1]", self.normal[1])?;
        same("normal[2]", self.normal[2])?;
        if let Some(a) = self.albedo {
            same("albedo[0]", a[0])?;
            same("albedo[1]", a[1])?;
            same("albedo[2]", a[2])?;
        }
        if let Some(v) = self.visibility {
            if v.len() != lights {
                return Err(Error::VisibilityCount {
                    expected: lights,
                    found: v.len(),
                });
            }
            for s in v {
                same("visibility[i]", s)?;
            }
        }
        Ok(n)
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

fn check_out(out: &[&mut [f32]; 3], names: [&'static str; 3], n: usize) -> Result<(), Error> {
    for (s, slice) in out.iter().zip(names) {
        if s.len() != n {
            return Err(Error::LengthMismatch {
                slice,
                expected: n,
                found: s.len(),
            });
        }
    }
    Ok(())
}

fn check(scene: &Scene, material: &Material, surfaces: &Surfaces) -> Result<usize, Error> {
    scene.validate()?;
    material.validate()?;
    surfaces.validate(scene.lights.len())
}

/// Shades every point of `surfaces` into `out` (linear RGB, `[r, g, b]`, each of the points'
/// length): [`crate::shade_point`] for each point, within the bound in the [module docs](self),
/// on the widest lane type that is fast for the build's target features ([`crate::lanes::Widest`]).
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
    shade_lanes::<Fast>(scene, material, surfaces, out)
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
    let n = check(scene, material, surfaces)?;
    check_out(&out, ["out[0]", "out[1]", "out[2]"], n)?;
    run::<L, _>(scene, material, surfaces, n, &mut Sum(out));
    Ok(())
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
    shade_split_lanes::<Fast>(scene, material, surfaces, primary, secondary)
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
    let n = check(scene, material, surfaces)?;
    check_out(&primary, ["primary[0]", "primary[1]", "primary[2]"], n)?;
    check_out(
        &secondary,
        ["secondary[0]", "secondary[1]", "secondary[2]"],
        n,
    )?;
    run::<L, _>(scene, material, surfaces, n, &mut Split(primary, secondary));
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
            POINT | SPECULAR,
            POINT | ATT_POLY | SPECULAR | PHONG,
            POINT | ATT_POLY,
            SPECULAR,
            SPECULAR | HALF
        )
    };
}

/// One light for one lane group, through the kernel specialized for the light's key where
/// there is one (the common kinds of light; any other goes through the kernel that tests the key
/// at run time). A branch per light and group, always the same way for the same light.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn light_kernel<L: Lane>(
    pre: &Prepared,
    light: &LightPlan,
    p: &At<L>,
    vis: Option<L>,
    sums: &mut Sums<L>,
) {
    #[cfg(feature = "compact")]
    add_light::<L, 0>(pre, light, p, vis, sums);
    #[cfg(not(feature = "compact"))]
    {
        use crate::shade::key::*;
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
    // Every slice has length `n` (validated); saying so here, once, lets the compiler drop the
    // bounds checks of the full groups' loads.
    let lens_ok = s.position.iter().chain(&s.normal).all(|c| c.len() == n)
        && s.albedo.is_none_or(|a| a.iter().all(|c| c.len() == n))
        && sink.len_is(n);
    if !lens_ok {
        return;
    }
    let local = Surfaces {
        position: s.position.map(|c| c.get(..n).unwrap_or(&[])),
        normal: s.normal.map(|c| c.get(..n).unwrap_or(&[])),
        albedo: s.albedo.map(|a| a.map(|c| c.get(..n).unwrap_or(&[]))),
        visibility: s.visibility,
    };
    let mut at = 0;
    while at + L::LANES <= n {
        group::<L, S, K, true>(pre, plans, &local, at, sink);
        at += L::LANES;
    }
    if at < n {
        group::<L, S, K, false>(pre, plans, &local, at, sink);
    }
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
    let p = load::<L, FULL>(pre, s, at);
    let mut sums = Sums::zero();
    if K == 0 {
        for (i, light) in plans.iter().enumerate() {
            let vis = visibility::<L, FULL>(s, i, at);
            light_kernel(pre, light, &p, vis, &mut sums);
        }
    } else {
        // Software-pipelined: each light's geometry is issued before the previous light's
        // highlight (its `pow`), so the two long chains overlap. Highlights still go in order.
        let mut pending: Option<Highlight<L>> = None;
        for (i, light) in plans.iter().enumerate() {
            let vis = visibility::<L, FULL>(s, i, at);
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
    let (primary, secondary) = finish(pre, &p, albedo::<L, FULL>(s, at), &sums);
    sink.put::<L, FULL>(at, primary, secondary);
}

/// The kernel: each lane group through the lights in scene order (as `shade_point` sums them),
/// then the material. Up to [`CHUNK`] lights are prepared once; more are prepared a chunk at a
/// time for blocks of [`BLOCK`] groups, whose state waits between chunks.
fn run<L: Lane, S: Sink>(scene: &Scene, material: &Material, s: &Surfaces, n: usize, sink: &mut S) {
    let pre = Prepared::new(scene, material);
    let mut plans = [LightPlan::OFF; CHUNK];
    // (With the feature `compact`, every scene takes the blocked path below: one copy of the
    // general kernel.)
    if !cfg!(feature = "compact") && scene.lights.len() <= CHUNK {
        let k = prepare(&pre, scene.lights, &mut plans);
        let plans = plans.get(..k).unwrap_or(&[]);
        use crate::shade::key::*;
        // One kind of light, no visibility, one exponent: a kernel with every test resolved.
        let uniform = plans
            .first()
            .map(|p| p.key)
            .filter(|&k0| plans.iter().all(|p| p.key == k0))
            .filter(|_| s.visibility.is_none() && !pre.back_exponent);
        macro_rules! uniform {
            ($($k:expr),*) => {
                match uniform {
                    $( Some(x) if x == $k => return all_lights::<L, S, { FIXED | $k }>(&pre, plans, s, n, sink), )*
                    _ => return all_lights::<L, S, 0>(&pre, plans, s, n, sink),
                }
            };
        }
        specialized!(uniform);
    }
    let mut state = [(load::<L, false>(&pre, s, n), Sums::<L>::zero()); BLOCK];
    let mut at = 0;
    while at < n {
        let groups = (n - at).div_ceil(L::LANES).min(BLOCK);
        let block = state.get_mut(..groups).unwrap_or(&mut []);
        for (g, st) in block.iter_mut().enumerate() {
            *st = (load::<L, false>(&pre, s, at + g * L::LANES), Sums::zero());
        }
        for (c, chunk) in scene.lights.chunks(CHUNK).enumerate() {
            let k = prepare(&pre, chunk, &mut plans);
            for (g, (p, sums)) in block.iter_mut().enumerate() {
                let o = at + g * L::LANES;
                for (i, light) in plans.iter().take(k).enumerate() {
                    let vis = visibility::<L, false>(s, c * CHUNK + i, o);
                    light_kernel(&pre, light, p, vis, sums);
                }
            }
        }
        for (g, (p, sums)) in block.iter().enumerate() {
            let o = at + g * L::LANES;
            let (primary, secondary) = finish(&pre, p, albedo::<L, false>(s, o), sums);
            sink.put::<L, false>(o, primary, secondary);
        }
        at += groups * L::LANES;
    }
}

/// Transforms every normal of a structure-of-arrays array in place: `n ← normalize(M⁻ᵀ n)`
/// (lecture pages 21-23), as [`NormalMatrix::transform`] does for one (bit-identical).
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if the three slices differ in length.
pub fn transform_normals(m: &NormalMatrix, normal: [&mut [f32]; 3]) -> Result<(), Error> {
    let [x, y, z] = normal;
    let n = x.len();
    for (slice, s) in [("normal[1]", &*y), ("normal[2]", &*z)] {
        if s.len() != n {
            return Err(Error::LengthMismatch {
                slice,
                expected: n,
                found: s.len(),
            });
        }
    }
    let lanes = Widest::LANES;
    for ((x, y), z) in x
        .chunks_mut(lanes)
        .zip(y.chunks_mut(lanes))
        .zip(z.chunks_mut(lanes))
    {
        let v = Vec3x::<Widest>::load([&*x, &*y, &*z]);
        m.transform_lanes(v).store([x, y, z]);
    }
    Ok(())
}

/// Points per task of [`par_shade`]: 4096 points are 144 KiB of input and output, about an L2's
/// share per core, and enough work (16k lane-lights for 4 lights) to dwarf the scheduling.
#[cfg(feature = "rayon")]
const PAR_CHUNK: usize = 4096;

/// [`shade`] across threads (feature `rayon`): the batch is split into chunks of 4096 points,
/// shaded in parallel on rayon's global pool. Same contract and the same results, bit for bit,
/// as [`shade`].
///
/// # Errors
/// As [`shade`], before any thread starts.
#[cfg(feature = "rayon")]
pub fn par_shade(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    out: [&mut [f32]; 3],
) -> Result<(), Error> {
    use rayon::prelude::*;
    let n = check(scene, material, surfaces)?;
    check_out(&out, ["out[0]", "out[1]", "out[2]"], n)?;
    let [r, g, b] = out;
    r.par_chunks_mut(PAR_CHUNK)
        .zip(g.par_chunks_mut(PAR_CHUNK))
        .zip(b.par_chunks_mut(PAR_CHUNK))
        .enumerate()
        .for_each(|(i, ((r, g), b))| {
            let (start, len) = (i * PAR_CHUNK, r.len());
            let vis: Option<std::vec::Vec<&[f32]>> = surfaces.visibility.map(|v| {
                v.iter()
                    .map(|s| s.get(start..start + len).unwrap_or(&[]))
                    .collect()
            });
            let part = surfaces.range(start, len, vis.as_deref());
            run::<Fast, _>(scene, material, &part, len, &mut Sum([r, g, b]));
        });
    Ok(())
}

//! Tiled shading: many local lights over an image of surface points (a deferred renderer's
//! G-buffer), each tile shaded with only the lights that can reach it.
//!
//! ```
//! use phong::glam::Vec3;
//! use phong::batch::{self, Surfaces};
//! use phong::{Attenuation, Light, Material, Scene, Viewer, tiles};
//!
//! // A 40 × 3 image of points on the plane z = 0, facing +z, and two small lights far apart.
//! let (w, h) = (40, 3);
//! let x: Vec<f32> = (0..w * h).map(|i| (i % w) as f32 * 0.25).collect();
//! let y: Vec<f32> = (0..w * h).map(|i| (i / w) as f32 * 0.25).collect();
//! let (zero, one) = (vec![0.0; w * h], vec![1.0; w * h]);
//! let surfaces = Surfaces::new([&x, &y, &zero], [&zero, &zero, &one]);
//! let lights = [
//!     Light::point(Vec3::new(0.5, 0.25, 0.5), Vec3::ONE, Attenuation::windowed(1.0)?),
//!     Light::point(Vec3::new(9.0, 0.25, 0.5), Vec3::ONE, Attenuation::windowed(1.0)?),
//! ];
//! let scene = Scene::new(&lights, Viewer::Local(Vec3::new(5.0, 0.5, 10.0)));
//! let m = Material::from_coefficients(Vec3::ONE, 0.1, 0.8, 0.3, 16.0);
//! let mut tiled = [vec![0.0; w * h], vec![0.0; w * h], vec![0.0; w * h]];
//! tiles::shade(&scene, &m, &surfaces, w, tiled.each_mut().map(|c| &mut c[..]))?;
//! // The same as every light at every point (here bit for bit: one pass per tile).
//! let mut all = [vec![0.0; w * h], vec![0.0; w * h], vec![0.0; w * h]];
//! batch::shade(&scene, &m, &surfaces, all.each_mut().map(|c| &mut c[..]))?;
//! assert_eq!(tiled, all);
//! // A length that is not whole rows is an error, and nothing is written.
//! assert!(tiles::shade(&scene, &m, &surfaces, 7, tiled.each_mut().map(|c| &mut c[..])).is_err());
//! # Ok::<(), phong::Error>(())
//! ```
//!
//! # The algorithm
//! The image is cut into tiles of [`TILE_WIDTH`] × [`TILE_HEIGHT`] points (clipped at the right
//! and bottom edges). For each tile:
//!
//! 1. its points are copied into contiguous buffers on the stack, and bounded by the box
//!    `[min p, max p]` of their positions;
//! 2. every light whose [`cull::reach`] sphere misses that box ([`cull::sphere_intersects_box`])
//!    is skipped, and so is a spot light whose cone misses it (a conservative test of the
//!    box's bounding sphere against the cone, with a margin for rounding; outside its cone a
//!    spot's every term is exactly zero), whatever its attenuation; other lights of unbounded
//!    reach ([`Reach::Everywhere`]: directional, or polynomial or no attenuation) are kept.
//!    The survivors go, in scene order, into a list of [`MAX_TILE_LIGHTS`] lights on the stack;
//! 3. the tile is shaded by [`batch::shade`]'s kernels with the survivors. A tile with more
//!    survivors than the list holds is shaded in several passes of up to [`MAX_TILE_LIGHTS`]
//!    lights (up to 8 when `visibility` is given, whose slices are copied too); the first pass
//!    adds the emission and the global ambient term, the others only their lights' terms, and
//!    the passes' results are added.
//!
//! A tile keeps **every** light if any of its points has a non-finite position or normal, or
//! a normal longer than `√1.01` (outside the domain where a skipped light is exactly zero in
//! [`batch::shade`] too: there, a far light's `0 · pow(...)` can be `0 · ∞`), so such a point
//! gets what [`batch::shade`] gives it (NaN, where that is NaN).
//!
//! The lights' reach spheres are computed once per call, for the first 1024 lights (16 KiB on
//! the stack; more lights are tested one by one), and tested against a tile's box a lane group
//! at a time, with the operations of [`cull::sphere_intersects_box`] (so the same answers).
//! Nothing is allocated: about 35 KiB of buffers live on the stack of the call (the point
//! buffers, the light list and the reach spheres).
//!
//! # Accuracy against `batch::shade`
//! Culling is exact: a skipped light adds exactly zero to [`batch::shade`]'s sums at every
//! point of the tile ([`crate::cull`]), and the survivors are summed in scene order. So:
//!
//! - where a tile's survivors fit one pass, each output is **bit-identical** to
//!   [`batch::shade`]'s (a zero's sign aside);
//! - a tile shaded in `p > 1` passes has the same terms (each light's, bit for bit), summed
//!   in the same order but restarted at each pass, each pass's sums times the material, and
//!   the passes added: it differs from [`batch::shade`] by the rounding of those sums and
//!   products only, at most `(2k + 3p) · 2⁻²⁴ · S` per channel (the worst case of the two
//!   summations of `k` survivors, plus the material products and the additions of the
//!   passes), `S` the sum of the magnitudes of the terms. In practice a few ulps of `S`.
//!
//! So [`shade`] is within [`batch::shade`]'s bound of [`crate::shade_point`]
//! (`2⁻¹⁶ · S + 2⁻³² · C`, see [`batch`]), plus `(2k + 3p) · 2⁻²⁴ · S` in multi-pass tiles.
//! `tests/tiles.rs` checks both statements over random scenes, depths, lights straddling tile
//! edges and the near plane, and image sizes from 1 × 1 up (bit-identity where every tile takes
//! one pass, the bound with `k` the number of lights and `p` its passes otherwise).
//!
//! Per-point specular data ([`Surfaces::specular_amount`], [`Surfaces::specular_power`]) is
//! copied with the tile and shaded as [`batch::shade`] shades it.

use glam::Vec3;

use crate::batch::{self, Surfaces};
use crate::cull::{self, Reach};
use crate::error::Error;
use crate::lanes::{Fast, Lane};
use crate::light::Light;
use crate::material::Material;
use crate::scene::Scene;
use crate::vec3::Vec3x;

/// The width of a tile, in points: tiles are `TILE_WIDTH × TILE_HEIGHT` = `32 × 4`. Of the
/// shapes measured on `examples/deferred.rs`'s frame (1024 lights; `BENCHMARKS.md`), from
/// `16 × 16` (ISPC's) and `32 × 32` down to `64 × 2` and `16 × 4`, it was the fastest: small
/// enough that few lights reach a tile's box (21 per point against 23.5 for `16 × 16`), large
/// enough (128 points, 8 groups of 16 lanes) to amortize the per-tile culling and preparation;
/// and wide and short, so each tile reads few rows of the image.
pub const TILE_WIDTH: usize = 32;
/// The height of a tile, in points (see [`TILE_WIDTH`]).
pub const TILE_HEIGHT: usize = 4;

/// The points of a tile.
const POINTS: usize = TILE_WIDTH * TILE_HEIGHT;

/// The lights one pass over a tile takes: the length of the per-tile light list on the stack.
pub const MAX_TILE_LIGHTS: usize = 64;

/// The lights one pass takes when `visibility` is given (their slices are copied per tile).
const VIS_LIGHTS: usize = 8;

/// The largest `|N|²` of a tile that may cull: up to it, `pow` cannot overflow for any
/// exponent up to [`crate::pow::MAX_EXPONENT`] (Blinn-Phong's `(N·H)² <= |N|²`, Phong's
/// `(R·V)² <= 1 + 4 (|N|² - 1) |N|²`), so a skipped light is an exact zero.
const MAX_N2: f32 = 1.01;

/// One column of a tile.
type Col = [f32; POINTS];

/// The per-call buffers: a tile's points, its light list, its results.
struct Buffers {
    position: [Col; 3],
    normal: [Col; 3],
    albedo: [Col; 3],
    /// Per-point specular amount and power.
    specular: [Col; 2],
    visibility: [Col; VIS_LIGHTS],
    out: [Col; 3],
    pass: [Col; 3],
    lights: [Light; MAX_TILE_LIGHTS],
    index: [usize; MAX_TILE_LIGHTS],
}

impl Buffers {
    fn new() -> Self {
        const Z: Col = [0.0; POINTS];
        Buffers {
            position: [Z; 3],
            normal: [Z; 3],
            albedo: [Z; 3],
            specular: [Z; 2],
            visibility: [Z; VIS_LIGHTS],
            out: [Z; 3],
            pass: [Z; 3],
            lights: [Light::directional(Vec3::Z, Vec3::ZERO); MAX_TILE_LIGHTS],
            index: [0; MAX_TILE_LIGHTS],
        }
    }
}

/// Shades an image of surface points: `surfaces` holds `width × height` points in row-major
/// order (point `(x, y)` at index `y · width + x`, `height = len / width`), and `out` gets
/// [`batch::shade`]'s result (linear RGB) for each, within the bound of the [module
/// docs](self), from only the lights that can reach each tile.
///
/// # Errors
/// Before anything is written: every error of [`batch::shade`] (scene, material, slice
/// lengths, visibility), then [`Error::ZeroWidth`] for `width == 0` and
/// [`Error::NotRectangular`] for a length that is not a multiple of `width`.
pub fn shade(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    width: usize,
    out: [&mut [f32]; 3],
) -> Result<(), Error> {
    let mut out = out;
    let height = check(scene, material, surfaces, width, &out)?;
    let mut b = Buffers::new();
    let sphere = Spheres::new(scene.lights);
    band(
        scene, material, surfaces, width, 0, height, &mut out, &mut b, &sphere,
    );
    Ok(())
}

/// The checks of [`shade`]: returns the height.
fn check(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    width: usize,
    out: &[&mut [f32]; 3],
) -> Result<usize, Error> {
    let n = batch::check(scene, material, surfaces)?;
    batch::check_out(out, ["out[0]", "out[1]", "out[2]"], n)?;
    let height = n.checked_div(width).ok_or(Error::ZeroWidth)?;
    if height.saturating_mul(width) != n {
        return Err(Error::NotRectangular { len: n, width });
    }
    Ok(height)
}

/// Rows `y0..y0 + rows` of the image, tile by tile. `out` holds those rows only (its index 0
/// is point `y0 · width`); `surfaces` the whole image.
#[allow(clippy::too_many_arguments)]
fn band(
    scene: &Scene,
    material: &Material,
    s: &Surfaces,
    width: usize,
    y0: usize,
    rows: usize,
    out: &mut [&mut [f32]; 3],
    b: &mut Buffers,
    sphere: &Spheres,
) {
    let mut ty = 0;
    while ty < rows {
        let th = (rows - ty).min(TILE_HEIGHT);
        let mut tx = 0;
        while tx < width {
            let tw = (width - tx).min(TILE_WIDTH);
            let tile = Rect {
                x: tx,
                y: y0 + ty,
                w: tw,
                h: th,
            };
            shade_tile(scene, material, s, width, tile, ty, out, b, sphere);
            tx += tw;
        }
        ty += th;
    }
}

/// A tile: its first column and row, width and height.
#[derive(Clone, Copy)]
struct Rect {
    x: usize,
    y: usize,
    w: usize,
    h: usize,
}

/// Copies the tile's points of `src` (the whole image) into `dst` (row after row).
fn gather(dst: &mut [f32], src: &[f32], width: usize, t: Rect) {
    for r in 0..t.h {
        let from = (t.y + r) * width + t.x;
        let row = src.get(from..from + t.w).unwrap_or(&[]);
        let to = dst.get_mut(r * t.w..).unwrap_or(&mut []);
        for (d, s) in to.iter_mut().zip(row) {
            *d = *s;
        }
    }
}

/// Copies the tile's results `src` (row after row) into `dst`, whose row 0 is image row `y0`.
fn scatter(dst: &mut [f32], src: &[f32], width: usize, t: Rect, y0: usize) {
    for r in 0..t.h {
        let to = (t.y - y0 + r) * width + t.x;
        let row = dst.get_mut(to..to + t.w).unwrap_or(&mut []);
        let from = src.get(r * t.w..).unwrap_or(&[]);
        for (d, s) in row.iter_mut().zip(from) {
            *d = *s;
        }
    }
}

/// The box of the positions of `n` points, or `None` (keep every light) if a position is not
/// finite, or a normal is not finite or longer than `√MAX_N2`.
fn bounds(b: &Buffers, n: usize) -> Option<(Vec3, Vec3)> {
    let [px, py, pz] = &b.position;
    let [nx, ny, nz] = &b.normal;
    // Full lane groups on lanes (min, max, and the checks as masks), the rest one by one.
    let lanes = <Fast as Lane>::LANES;
    let full = n - n % lanes;
    let zero = Fast::splat(0.0);
    let (mut lo3, mut hi3) = (
        Vec3x::<Fast>::splat(Vec3::INFINITY),
        Vec3x::<Fast>::splat(Vec3::NEG_INFINITY),
    );
    let mut bad = Fast::splat(0.0).gt(zero);
    let mut at = 0;
    while at < full {
        let load = |c: &Col| Fast::load(c.get(at..).unwrap_or(&[]));
        let p = Vec3x::new(load(px), load(py), load(pz));
        let nn = Vec3x::new(load(nx), load(ny), load(nz));
        // 0 · x is ±0 for finite x, NaN for ±∞ and NaN.
        let finite = Fast::and(
            Fast::and((p.x * zero).eq(zero), (p.y * zero).eq(zero)),
            (p.z * zero).eq(zero),
        );
        let short = Fast::splat(MAX_N2).ge(nn.length_squared());
        bad = Fast::not(Fast::and(Fast::not(bad), Fast::and(finite, short)));
        lo3 = Vec3x::new(lo3.x.min(p.x), lo3.y.min(p.y), lo3.z.min(p.z));
        hi3 = Vec3x::new(hi3.x.max(p.x), hi3.y.max(p.y), hi3.z.max(p.z));
        at += lanes;
    }
    let mut ok = !Fast::any(bad);
    let mut lo = Vec3::INFINITY;
    let mut hi = Vec3::NEG_INFINITY;
    for i in 0..lanes.min(full) {
        lo = lo.min(lo3.lane(i));
        hi = hi.max(hi3.lane(i));
    }
    let points = px.iter().zip(py).zip(pz).zip(nx.iter().zip(ny).zip(nz));
    for (((&x, &y), &z), ((&a, &b), &c)) in points.take(n).skip(full) {
        let p = Vec3::new(x, y, z);
        ok &= p.is_finite() & (a * a + b * b + c * c <= MAX_N2);
        lo = lo.min(p);
        hi = hi.max(p);
    }
    ok.then_some((lo, hi))
}

/// The lights' reach, for the first [`CACHED`] lights of a scene, as lanes load it: centers and
/// `radius² · (1 + 2⁻²⁰)`, the limit of [`cull::sphere_intersects_box`] (`+∞` for a light that
/// reaches everywhere).
struct Spheres {
    x: [f32; CACHED],
    y: [f32; CACHED],
    z: [f32; CACHED],
    limit: [f32; CACHED],
    len: usize,
}

/// The lights whose reach [`Spheres`] caches (16 KiB); the lights past them are tested one at a
/// time, as they come.
const CACHED: usize = 1024;

impl Spheres {
    fn new(lights: &[Light]) -> Self {
        let mut s = Spheres {
            x: [0.0; CACHED],
            y: [0.0; CACHED],
            z: [0.0; CACHED],
            limit: [0.0; CACHED],
            len: lights.len().min(CACHED),
        };
        let slots = s.x.iter_mut().zip(&mut s.y).zip(&mut s.z).zip(&mut s.limit);
        for ((((x, y), z), limit), light) in slots.zip(lights) {
            (*x, *y, *z, *limit) = match cull::reach(light) {
                Reach::Sphere { center, radius } => {
                    // Not culled where the square is not normal, as `sphere_intersects_box`.
                    let r2 = radius * radius;
                    let limit = if r2 >= f32::MIN_POSITIVE {
                        r2 * cull::PAD
                    } else {
                        f32::INFINITY
                    };
                    (center.x, center.y, center.z, limit)
                }
                Reach::Everywhere => (0.0, 0.0, 0.0, f32::INFINITY),
            };
        }
        s
    }

    /// [`cull::sphere_intersects_box`] for lights `at..at + L::LANES` and the box `[lo, hi]`,
    /// the same operations in the same order (so the same answers): the squared distance
    /// `Σ max(lo - c, 0, c - hi)²` is not above the limit.
    #[inline(always)]
    fn meets<L: Lane>(&self, at: usize, lo: Vec3, hi: Vec3) -> L::Mask {
        let z = L::splat(0.0);
        let load = |s: &[f32]| L::load(s.get(at..).unwrap_or(&[]));
        let axis = |c: L, lo: f32, hi: f32| (L::splat(lo) - c).max(z) + (c - L::splat(hi)).max(z);
        let dx = axis(load(&self.x), lo.x, hi.x);
        let dy = axis(load(&self.y), lo.y, hi.y);
        let dz = axis(load(&self.z), lo.z, hi.z);
        let d2 = dx * dx + dy * dy + dz * dz;
        L::not(d2.gt(load(&self.limit)))
    }
}

/// Whether a point light's spot cone may reach the box `[lo, hi]` (`true` for a light without
/// a cone). Outside the cone (`-L·S < cos_cutoff`, hard or smooth edge) the spot factor, and
/// with it every term of the light, is exactly zero. The test bounds the box by its sphere
/// (center `m`, radius `ρ`) and, with `V = m - apex`, `a = V·S`, `q = √(|V|² - a²)`, takes
/// `cos θ · q - sin θ · a` (`|V| sin(φ - θ)`, `φ` the angle of `V` to the axis): at most the
/// distance from `m` to the cone, so the box is outside where it exceeds `ρ`. Culled only past
/// a margin of `2⁻¹⁷ (|V| + ρ)`, some 30 times the rounding of the kernel's cosine and of this
/// test; NaN anywhere keeps the light.
fn cone_meets(light: &Light, lo: Vec3, hi: Vec3) -> bool {
    let (crate::light::Source::Point(apex), Some(spot)) = (light.source, light.spot) else {
        return true;
    };
    let Some(axis) = crate::geometry::normalize_robust(spot.direction) else {
        return true;
    };
    let cos = spot.cos_cutoff;
    let sin = libm::sqrtf((1.0 - cos * cos).max(0.0));
    let m = (lo + hi) * 0.5;
    let rho = (hi - lo).length() * 0.5;
    let v = m - apex;
    let a = v.dot(axis);
    let q = libm::sqrtf((v.length_squared() - a * a).max(0.0));
    let outside = cos * q - sin * a;
    let margin = rho + (v.length() + rho) * (1.0 / 131_072.0);
    // Outside only where the comparison holds: NaN compares false, and is kept.
    let apart = outside > margin;
    !apart
}

/// Whether `light` may reach the box `bounds` (`None`: keep every light).
fn keep(light: &Light, bounds: Option<(Vec3, Vec3)>) -> bool {
    match (bounds, cull::reach(light)) {
        (Some((lo, hi)), Reach::Sphere { center, radius }) => {
            cull::sphere_intersects_box(center, radius, lo, hi)
        }
        _ => true,
    }
}

/// Shades one tile: gather, bound, cull, shade in passes, scatter. `ty` is the tile's first
/// row within `out`.
#[allow(clippy::too_many_arguments)]
fn shade_tile(
    scene: &Scene,
    material: &Material,
    s: &Surfaces,
    width: usize,
    t: Rect,
    ty: usize,
    out: &mut [&mut [f32]; 3],
    b: &mut Buffers,
    sphere: &Spheres,
) {
    let n = t.w * t.h;
    for (d, src) in b.position.iter_mut().zip(s.position) {
        gather(d, src, width, t);
    }
    for (d, src) in b.normal.iter_mut().zip(s.normal) {
        gather(d, src, width, t);
    }
    if let Some(a) = s.albedo {
        for (d, src) in b.albedo.iter_mut().zip(a) {
            gather(d, src, width, t);
        }
    }
    let [amount, power] = &mut b.specular;
    if let Some(a) = s.specular_amount {
        gather(amount, a, width, t);
    }
    if let Some(p) = s.specular_power {
        gather(power, p, width, t);
    }
    let bounds = bounds(b, n);
    let cap = if s.visibility.is_some() {
        VIS_LIGHTS
    } else {
        MAX_TILE_LIGHTS
    };
    let mut k = 0;
    let mut first = true;
    let mut take = |i: usize, b: &mut Buffers| {
        // A spot light whose cone misses the box is skipped too.
        if let (Some((lo, hi)), Some(light)) = (bounds, scene.lights.get(i))
            && !cone_meets(light, lo, hi)
        {
            return;
        }
        if let (Some(l), Some(x), Some(light)) =
            (b.lights.get_mut(k), b.index.get_mut(k), scene.lights.get(i))
        {
            *l = *light;
            *x = i;
            k += 1;
        }
        if k >= cap {
            pass(scene, material, s, width, t, n, k, first, b);
            first = false;
            k = 0;
        }
    };
    // The cached spheres, a lane group at a time; the lights past the cache one by one.
    let cached = sphere.len.min(scene.lights.len());
    match bounds {
        None => (0..cached).for_each(|i| take(i, b)),
        Some((lo, hi)) => {
            let mut i = 0;
            while i < cached {
                let meets = sphere.meets::<Fast>(i, lo, hi);
                if Fast::any(meets) {
                    let m = Fast::select(meets, Fast::splat(1.0), Fast::splat(0.0));
                    for lane in 0..<Fast as Lane>::LANES {
                        if m.lane(lane) != 0.0 && i + lane < cached {
                            take(i + lane, b);
                        }
                    }
                }
                i += <Fast as Lane>::LANES;
            }
        }
    }
    for (i, light) in scene.lights.iter().enumerate().skip(cached) {
        if keep(light, bounds) {
            take(i, b);
        }
    }
    if k > 0 || first {
        pass(scene, material, s, width, t, n, k, first, b);
    }
    let y0 = t.y - ty;
    for (d, src) in out.iter_mut().zip(&b.out) {
        scatter(d, src, width, t, y0);
    }
}

/// One pass over the tile's `n` gathered points with the first `k` lights of the list: into
/// `b.out` for the `first` pass (with the emission and the global ambient), added to it for the
/// others (their lights' terms only).
#[allow(clippy::too_many_arguments)]
fn pass(
    scene: &Scene,
    material: &Material,
    s: &Surfaces,
    width: usize,
    t: Rect,
    n: usize,
    k: usize,
    first: bool,
    b: &mut Buffers,
) {
    let lights = b.lights.get(..k).unwrap_or(&[]);
    // Visibility: the pass's lights' slices, gathered for the tile.
    let mut vis: [&[f32]; VIS_LIGHTS] = [&[]; VIS_LIGHTS];
    if let Some(v) = s.visibility {
        for (d, &i) in b.visibility.iter_mut().zip(b.index.get(..k).unwrap_or(&[])) {
            gather(d, v.get(i).copied().unwrap_or(&[]), width, t);
        }
        for (r, c) in vis.iter_mut().zip(&b.visibility) {
            *r = c.get(..n).unwrap_or(&[]);
        }
    }
    let [amount, power] = &b.specular;
    let tile = Surfaces {
        albedo: s.albedo.map(|_| cut(&b.albedo, n)),
        visibility: s.visibility.map(|_| vis.get(..k).unwrap_or(&[])),
        specular_amount: s.specular_amount.map(|_| amount.get(..n).unwrap_or(&[])),
        specular_power: s.specular_power.map(|_| power.get(..n).unwrap_or(&[])),
        ..Surfaces::new(cut(&b.position, n), cut(&b.normal, n))
    };
    if first {
        let scene = Scene { lights, ..*scene };
        let o = b.out.each_mut().map(|c| c.get_mut(..n).unwrap_or(&mut []));
        batch::shade_checked(&scene, material, &tile, n, o);
    } else {
        // The lights' terms only: no emission, no global ambient (the first pass has them).
        let dark = |m: &Material| Material {
            emissive: Vec3::ZERO,
            ..*m
        };
        let scene = Scene {
            lights,
            ambient: Vec3::ZERO,
            back: scene.back.as_ref().map(dark),
            ..*scene
        };
        let p = b.pass.each_mut().map(|c| c.get_mut(..n).unwrap_or(&mut []));
        batch::shade_checked(&scene, &dark(material), &tile, n, p);
        for (o, p) in b.out.iter_mut().zip(&b.pass) {
            for (o, p) in o.iter_mut().zip(p).take(n) {
                *o += *p;
            }
        }
    }
}

/// The first `n` points of three columns.
fn cut(c: &[Col; 3], n: usize) -> [&[f32]; 3] {
    let [x, y, z] = c;
    [
        x.get(..n).unwrap_or(&[]),
        y.get(..n).unwrap_or(&[]),
        z.get(..n).unwrap_or(&[]),
    ]
}

/// [`shade`] across threads (feature `rayon`): bands of [`TILE_HEIGHT`] rows (one row of tiles) shaded in
/// parallel on rayon's global pool, each with its own buffers. The same tiles, lights and
/// passes as [`shade`], so the same results, bit for bit.
///
/// # Errors
/// As [`shade`], before any thread starts.
#[cfg(feature = "rayon")]
#[cfg_attr(docsrs, doc(cfg(feature = "rayon")))]
pub fn par_shade(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    width: usize,
    out: [&mut [f32]; 3],
) -> Result<(), Error> {
    use rayon::prelude::*;
    let height = check(scene, material, surfaces, width, &out)?;
    if height == 0 {
        return Ok(());
    }
    let band_len = width * TILE_HEIGHT;
    let sphere = std::boxed::Box::new(Spheres::new(scene.lights));
    let [r, g, bl] = out;
    r.par_chunks_mut(band_len)
        .zip(g.par_chunks_mut(band_len))
        .zip(bl.par_chunks_mut(band_len))
        .enumerate()
        .for_each(|(i, ((r, g), bl))| {
            let rows = r.len() / width;
            let mut b = std::boxed::Box::new(Buffers::new());
            band(
                scene,
                material,
                surfaces,
                width,
                i * TILE_HEIGHT,
                rows,
                &mut [r, g, bl],
                &mut b,
                &sphere,
            );
        });
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Attenuation;

    /// Where the cone test culls, no point of the box is inside the cone (sampled: corners,
    /// center, random points), and it does cull boxes well away from the cone.
    #[test]
    fn the_cone_test_is_conservative() {
        let mut state = 0x0bad_5eed_1234_5678u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 40) as f32 / (1u64 << 24) as f32
        };
        let mut culled = 0;
        for _ in 0..3000 {
            let mut v = || Vec3::new(next(), next(), next());
            let apex = (v() * 2.0 - Vec3::ONE) * 3.0;
            let dir = v() * 2.0 - Vec3::ONE;
            let lo = (v() * 2.0 - Vec3::ONE) * 4.0;
            let hi = lo + v() * 2.0;
            let Ok(spot) = crate::Spot::from_degrees(dir, (next() * 90.0).max(1.0), 1.0) else {
                continue;
            };
            let light = Light::point(apex, Vec3::ONE, Attenuation::NONE).with_spot(spot);
            if cone_meets(&light, lo, hi) {
                continue;
            }
            culled += 1;
            let axis = crate::geometry::normalize_robust(spot.direction).unwrap();
            for k in 0..40 {
                let f = if k < 8 {
                    Vec3::new((k & 1) as f32, ((k >> 1) & 1) as f32, (k >> 2) as f32)
                } else if k == 8 {
                    Vec3::splat(0.5)
                } else {
                    Vec3::new(next(), next(), next())
                };
                let p = lo + (hi - lo) * f;
                // The kernel's cosine: -L·S = -(d / |d|)·S, d = apex - p.
                let d = apex - p;
                let c = -(d / d.length()).dot(axis);
                assert!(c < spot.cos_cutoff, "{p} is inside the cone of {light:?}");
            }
        }
        assert!(culled > 300, "only {culled} boxes culled");
    }

    /// The stack the module docs state: about 35 KiB of buffers.
    #[test]
    fn the_buffers_are_about_35_kib() {
        let bytes = core::mem::size_of::<Buffers>() + core::mem::size_of::<Spheres>();
        assert!((32 * 1024..=38 * 1024).contains(&bytes), "{bytes} B");
    }

    /// The lane test gives [`cull::sphere_intersects_box`]'s answer for every light, boxes
    /// that touch the spheres included.
    #[test]
    fn the_lane_test_is_the_scalar_test() {
        let mut state = 0x1234_5678_9abc_def1u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 40) as f32 / (1u64 << 24) as f32 * 8.0 - 4.0
        };
        let mut lights = [Light::directional(Vec3::Z, Vec3::ONE); 40];
        for (i, l) in lights.iter_mut().enumerate().skip(3) {
            let c = Vec3::new(next(), next(), next());
            let r = (next() + 4.0) * 0.3 + 0.01;
            *l = Light::point(c, Vec3::ONE, Attenuation::windowed(r).unwrap());
            if i % 7 == 0 {
                *l = Light::point(c, Vec3::ONE, Attenuation::NONE);
            }
        }
        let s = Spheres::new(&lights);
        for _ in 0..2000 {
            let a = Vec3::new(next(), next(), next());
            let b = a + Vec3::new(next(), next(), next()).abs() * 0.5;
            let mut at = 0;
            while at < lights.len() {
                let m16 = s.meets::<Fast>(at, a, b);
                let m = Fast::select(m16, Fast::splat(1.0), Fast::splat(0.0));
                for lane in 0..<Fast as Lane>::LANES {
                    let Some(light) = lights.get(at + lane) else {
                        break;
                    };
                    let want = keep(light, Some((a, b)));
                    assert_eq!(m.lane(lane) != 0.0, want, "light {}", at + lane);
                    assert_eq!(s.meets::<f32>(at + lane, a, b), want);
                }
                at += <Fast as Lane>::LANES;
            }
        }
    }
}

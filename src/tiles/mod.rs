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
//! 2. every light whose [`crate::cull::reach`] sphere misses that box ([`crate::cull::sphere_intersects_box`])
//!    is skipped, and so is a spot light whose cone misses it (a conservative test of the
//!    box's bounding sphere against the cone, with a margin for rounding; outside its cone a
//!    spot's every term is exactly zero; a box within `2⁻⁵⁹` of the apex keeps it, as the
//!    kernels take a point closer than `2⁻⁶⁰` as at the light, inside a 90° cone), whatever
//!    its attenuation; other lights of unbounded
//!    reach ([`Reach::Everywhere`](crate::cull::Reach::Everywhere): directional, or polynomial or no attenuation) are kept.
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
//! gets what [`batch::shade`] gives it (NaN, where that is NaN). Visibility is read only for
//! the lights a tile keeps: a NaN or infinite visibility (outside its `[0, 1]` contract) of a
//! light culled from the tile does not reach the point, where [`batch::shade`] gives NaN
//! (`0 · NaN`; found by the `tiles` fuzz target, corpus `culled-nan-visibility`). That is the one
//! place a one-pass tile differs from [`batch::shade`].
//!
//! The lights' reach spheres are computed once per call, for the first 1024 lights (16 KiB on
//! the stack; more lights are tested one by one), and tested against a tile's box a lane group
//! at a time, with the operations of [`crate::cull::sphere_intersects_box`] (so the same answers).
//! Nothing is allocated: about 49 KiB of buffers live on the stack of the call (the point
//! buffers, the tile's light list and the previous tile's, whose lights' plans the next tile
//! copies where it has the same lights, and the reach spheres).
//!
//! # Accuracy against `batch::shade`
//! Culling is exact: a skipped light adds exactly zero to [`batch::shade`]'s sums at every
//! point of the tile ([`crate::cull`]), and the survivors are summed in scene order. So:
//!
//! - where a tile's survivors fit one pass, each output is **bit-identical** to
//!   [`batch::shade`]'s (a zero's sign aside; and a culled light's non-finite visibility, above);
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
//! Per-point specular data ([`Surfaces::specular_amount`], [`Surfaces::specular_power`]) and
//! ambient occlusion ([`Surfaces::occlusion`]) are copied with the tile and shaded as
//! [`batch::shade`] shades them. Where the scene clamps the lit color
//! ([`crate::Scene::clamp_color`]), the passes add unclamped primary and secondary parts, and
//! the tile clamps their sums as [`batch::shade`] does (so one-pass tiles stay bit-identical).
//!
//! # Background pixels
//! [`shade_covered`] takes a coverage mask (`true` where a pixel has a surface:
//! [`crate::decode::coverage`] makes one from a depth buffer) and shades only the covered
//! points: the others' outputs are left untouched. A tile with no covered point costs a read
//! of its mask (no gather, no culling, no shading, no write); a tile with some gathers and
//! shades only those (compacted into full lane groups), so a frame with 40% sky costs about
//! 60% of the frame. The covered points get what [`shade`] gives them, bit for bit where their
//! tile takes one pass (the box of fewer points meets fewer lights: the culling is exact).
//!
//! ```
//! use phong::glam::Vec3;
//! use phong::batch::Surfaces;
//! use phong::{Light, Material, Scene, Viewer, tiles};
//!
//! let (w, h) = (40, 2);
//! let x: Vec<f32> = (0..w * h).map(|i| (i % w) as f32 * 0.1).collect();
//! let (zero, one) = (vec![0.0; w * h], vec![1.0; w * h]);
//! let surfaces = Surfaces::new([&x, &zero, &zero], [&zero, &zero, &one]);
//! let lights = [Light::directional(Vec3::Z, Vec3::ONE)];
//! let scene = Scene::new(&lights, Viewer::Infinite(Vec3::Z));
//! // The right half of the image is sky.
//! let coverage: Vec<bool> = (0..w * h).map(|i| i % w < w / 2).collect();
//! let mut rgb = [vec![-1.0; w * h], vec![-1.0; w * h], vec![-1.0; w * h]];
//! tiles::shade_covered(&scene, &Material::GL_DEFAULT, &surfaces, w, &coverage, rgb.each_mut().map(|c| &mut c[..]))?;
//! assert_eq!(rgb[0][0], 0.8); // GL's default diffuse, lit head-on
//! assert_eq!(rgb[0][w - 1], -1.0); // untouched
//! # Ok::<(), phong::Error>(())
//! ```
//!
//! # A frame in one pass
//! [`shade_gbuffer`] takes the G-buffer as the GPU stored it ([`GBuffer`]: depth with the
//! inverse projection and its [`crate::decode::Ndc`], [`Normals`] texels, `RGBA8_SRGB` albedo,
//! optional per-pixel specular data and ambient occlusion) and writes display pixels
//! ([`Pixels`]: `RGBA8` or `0RGB`, after a [`crate::encode::ToneMap`]). Each tile is decoded
//! into the stack buffers (the pixels with a surface, by [`crate::decode::coverage`]'s test of
//! their depth), shaded as above, and encoded and written while it is in cache: no
//! full-frame `f32` buffer, nothing allocated. It runs the decoders' and encoders' own loops
//! (the decoders on the call's level's lanes, where they give the bits they give on any), so
//! every pixel with a surface is bit-identical to the three passes
//! (decode into full-frame buffers, [`shade_covered`], [`crate::encode::rgba8`]); the others
//! are left untouched.

mod frame;
mod gbuffer;
mod list;
#[cfg(feature = "rayon")]
mod par;
mod size;
mod tile;

pub use frame::{shade_gbuffer, shade_gbuffer_with};
pub use gbuffer::{GBuffer, Normals, Pixels};
#[cfg(feature = "rayon")]
pub use par::{par_shade, par_shade_covered, par_shade_gbuffer};
pub use size::{MAX_TILE_LIGHTS, TILE_HEIGHT, TILE_WIDTH};

#[cfg(doc)]
use crate::batch; // only the module docs' links name it
use crate::batch::Surfaces;
use crate::cull::LightCull;
use crate::lanes::dispatch::Level;
use crate::types::{Error, Material, Scene};
use size::check;
use tile::{Buffers, Image, Out};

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
    shade_with(
        Level::detect_or_baseline(),
        scene,
        material,
        surfaces,
        width,
        out,
    )
}

/// [`shade`] with its kernels at the instruction-set level `level` ([`crate::dispatch`]), as
/// [`batch::shade_with`]: for `no_std` callers that detected the CPU themselves (without `std`,
/// [`shade`] runs the build's baseline), and for comparing levels. The same tiles, lights and
/// passes as [`shade`] at every level, so, per tile, the levels differ as
/// [`batch::shade_with`]'s do (only in the `pow` polynomial's fused multiply-adds).
///
/// # Errors
/// As [`shade`].
pub fn shade_with(
    level: Level,
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    width: usize,
    out: [&mut [f32]; 3],
) -> Result<(), Error> {
    points(level, scene, material, surfaces, width, None, out)
}

/// [`shade`] of the points where `coverage` is `true` (a pixel with a surface; `false`: the
/// background, whose outputs are left untouched and cost nothing to skip: see the [module
/// docs](self#background-pixels)). `coverage` has one value per point, in the points' order.
///
/// # Errors
/// Before anything is written: every error of [`shade`], then [`Error::LengthMismatch`]
/// naming `coverage` if it is not as long as the points.
pub fn shade_covered(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    width: usize,
    coverage: &[bool],
    out: [&mut [f32]; 3],
) -> Result<(), Error> {
    let level = Level::detect_or_baseline();
    shade_covered_with(level, scene, material, surfaces, width, coverage, out)
}

/// [`shade_covered`] with its kernels at the instruction-set level `level`, as [`shade_with`].
///
/// # Errors
/// As [`shade_covered`].
pub fn shade_covered_with(
    level: Level,
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    width: usize,
    coverage: &[bool],
    out: [&mut [f32]; 3],
) -> Result<(), Error> {
    points(level, scene, material, surfaces, width, Some(coverage), out)
}

/// [`shade_with`] (`coverage`: `None`) and [`shade_covered_with`]: the checks, then the image
/// in one band.
fn points(
    level: Level,
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    width: usize,
    coverage: Option<&[bool]>,
    out: [&mut [f32]; 3],
) -> Result<(), Error> {
    let height = check(scene, material, surfaces, width, coverage, &out)?;
    let cull = LightCull::new(scene.lights);
    let image = Image::new(level, scene, material, surfaces, width, &cull).with_coverage(coverage);
    image.band(0, height, &mut Out::Linear(out), &mut Buffers::new());
    Ok(())
}

#[cfg(test)]
mod tests {
    /// The stack the module docs state: about 49 KiB of buffers.
    #[test]
    fn the_buffers_are_about_49_kib() {
        let bytes = size_of::<super::Buffers>() + size_of::<super::LightCull>();
        assert!((46 * 1024..=51 * 1024).contains(&bytes), "{bytes} B");
    }
}

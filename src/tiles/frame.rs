//! [`shade_gbuffer`]: a deferred frame in one pass, from the encoded G-buffer to display
//! pixels, a tile at a time.

use super::gbuffer::{GBuffer, Pixels};
use super::tile::{Buffers, Image, Out};
use crate::batch::Surfaces;
use crate::cull::LightCull;
use crate::encode::ToneMap;
use crate::lanes::dispatch::Level;
use crate::types::checks::{expect_len, same_length};
use crate::types::{Error, Material, Scene};

/// Shades a deferred frame in one pass: the encoded G-buffer `gbuffer` in, display pixels
/// `out` out, each tile of [`super::TILE_WIDTH`] × [`super::TILE_HEIGHT`] pixels decoded,
/// shaded and encoded while it is in cache (stack buffers per tile; no full-frame `f32`
/// buffer, nothing allocated). For each pixel with a surface (depth nearer than the far
/// plane, [`crate::decode::coverage`]):
///
/// ```text
/// p = view_position(inverse_projection, ndc(i, j, depth))     decode::view_positions_ndc
/// N = octahedral(normal texel)  (or sphere_map)                decode::octahedral_rg
/// C_d = srgb⁻¹(albedo texel)                                   decode::srgb_rgba8
/// c = tiles::shade_covered(p, N, C_d, specular amount and power, occlusion)   linear RGB
/// out = [code(tone(c.r)), code(tone(c.g)), code(tone(c.b)), alpha]  encode::rgba8 (or 0RGB)
/// ```
///
/// **Bit-identical** to those three passes over full-frame buffers (`decode` into `f32`
/// slices → [`super::shade_covered`] with [`crate::decode::coverage`]'s mask → [`crate::encode::rgba8`]
/// or [`crate::encode::xrgb8888`]) at every pixel with a surface: the same decoders (on the
/// level's lanes, where their bits are those of any lanes), the same tiles, lights and passes,
/// the encoders' own loop. Pixels without one
/// (the background) are left untouched, and cost a read of their depth. `tests/frame.rs`
/// checks it over random G-buffers and sizes, at every level.
///
/// ```
/// use phong::decode::{Ndc, Rg};
/// use phong::encode::ToneMap;
/// use phong::glam::{Mat4, Vec3};
/// use phong::tiles::{self, GBuffer, Normals, Pixels};
/// use phong::{Light, Material, Scene, Viewer};
///
/// // A 3 × 2 G-buffer under an orthographic projection (its inverse: the identity), every
/// // normal +z (octahedral (0, 0)), mid-gray albedo; the last pixel is sky (depth 1).
/// let depth = [0.5, 0.5, 0.5, 0.5, 0.5, 1.0];
/// let normals = [[0i8, 0]; 6];
/// let albedo = [[128u8, 128, 128, 255]; 6];
/// let g = GBuffer::new(3, &depth, Mat4::IDENTITY, Ndc::OPENGL, Normals::Octahedral(Rg::Rg8Snorm(&normals)), &albedo);
/// let lights = [Light::directional(Vec3::Z, Vec3::ONE)];
/// let scene = Scene::new(&lights, Viewer::Infinite(Vec3::Z));
/// let mut px = [[7u8; 4]; 6];
/// tiles::shade_gbuffer(&scene, &Material::GL_DEFAULT, &g, ToneMap::None, Pixels::Rgba8 { pixels: &mut px, alpha: 255 })?;
/// assert_eq!(px[0][3], 255);
/// assert!(px[0][0] > 0 && px[0] == px[4]);
/// assert_eq!(px[5], [7; 4]); // sky: untouched
/// # Ok::<(), phong::Error>(())
/// ```
///
/// The levels and the accuracy against [`crate::shade_point`] are [`super::shade`]'s (the
/// [module docs](super)); the encoders' bound is [`crate::encode`]'s.
///
/// # Errors
/// Before anything is written, in this order: the scene's and the material's errors (as
/// [`crate::batch::shade`]); [`Error::LengthMismatch`] naming the first of `depth`,
/// `normals`, `albedo`, `specular_amount`, `specular_power`, `occlusion` whose length differs
/// from the others', then `out`; [`Error::PointOutOfRange`] for a specular amount or power or
/// an occlusion out of its range (as [`Surfaces::validate`]); [`Error::ZeroWidth`] for
/// `width == 0` and [`Error::NotRectangular`] for a length that is not a multiple of `width`.
pub fn shade_gbuffer(
    scene: &Scene,
    material: &Material,
    gbuffer: &GBuffer,
    tone: ToneMap,
    out: Pixels,
) -> Result<(), Error> {
    let level = Level::detect_or_baseline();
    shade_gbuffer_with(level, scene, material, gbuffer, tone, out)
}

/// [`shade_gbuffer`] with its kernels and encoders at the instruction-set level `level`
/// ([`crate::dispatch`]), as [`super::shade_with`] and [`crate::encode::rgba8_at`]: bit-identical
/// to the three passes at that level.
///
/// # Errors
/// As [`shade_gbuffer`].
pub fn shade_gbuffer_with(
    level: Level,
    scene: &Scene,
    material: &Material,
    gbuffer: &GBuffer,
    tone: ToneMap,
    out: Pixels,
) -> Result<(), Error> {
    let height = check(scene, material, gbuffer, &out)?;
    let cull = LightCull::new(scene.lights);
    let image = Image::gbuffer(level, scene, material, gbuffer, height, &cull);
    image.band(0, height, &mut Out::Pixels(out, tone), &mut Buffers::new());
    Ok(())
}

/// The checks of [`shade_gbuffer`] and `par_shade_gbuffer`, in their order: returns the
/// height.
pub(super) fn check(
    scene: &Scene,
    material: &Material,
    g: &GBuffer,
    out: &Pixels,
) -> Result<usize, Error> {
    scene.validate()?;
    material.validate()?;
    // The slices that are there vote (an absent optional one has no say).
    let slices = [
        Some(("depth", g.depth.len())),
        Some(("normals", g.normals.len())),
        Some(("albedo", g.albedo.len())),
        g.specular_amount.map(|a| ("specular_amount", a.len())),
        g.specular_power.map(|p| ("specular_power", p.len())),
        g.occlusion.map(|o| ("occlusion", o.len())),
    ];
    let mut all = [("", 0usize); 6];
    let mut k = 0;
    for (slot, s) in all.iter_mut().zip(slices.into_iter().flatten()) {
        *slot = s;
        k += 1;
    }
    let n = same_length(all.get(..k).unwrap_or(&[]))?;
    expect_len(n, "out", out.len())?;
    // The per-point values, as `batch` checks them (the lengths agree).
    let d = g.depth;
    let per_point = Surfaces {
        specular_amount: g.specular_amount,
        specular_power: g.specular_power,
        occlusion: g.occlusion,
        ..Surfaces::new([d, d, d], [d, d, d])
    };
    per_point.validate(0)?;
    let height = n.checked_div(g.width).ok_or(Error::ZeroWidth)?;
    if height.saturating_mul(g.width) != n {
        return Err(Error::NotRectangular {
            len: n,
            width: g.width,
        });
    }
    Ok(height)
}

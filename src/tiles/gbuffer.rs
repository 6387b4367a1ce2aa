//! The encoded G-buffer [`shade_gbuffer`](super::shade_gbuffer) takes ([`GBuffer`], its
//! normals' encoding [`Normals`]) and the display pixels it writes ([`Pixels`]), with the
//! decoding of one tile's row: the same functions as [`crate::decode`]'s slice decoders, on the
//! tile's level's lanes, where they give the same bits as on any (correctly rounded operations
//! and the unfused [`crate::Lane::mul_add`] only).

use glam::Mat4;

use crate::decode::{self, Ndc, Octahedral, Rg, SphereMapSigned};
use crate::lanes::Lane;
use crate::types::checks::span;

/// A G-buffer's normals: two-channel texels ([`Rg`]) in one of the two encodings of
/// [`crate::decode`].
#[derive(Clone, Copy, Debug)]
#[non_exhaustive]
pub enum Normals<'a> {
    /// Octahedral ([`decode::octahedral_rg`]: every texel decodes to a unit vector).
    Octahedral(Rg<'a>),
    /// Sphere-map ([`decode::sphere_map_rg`]).
    SphereMap(Rg<'a>),
}

impl Normals<'_> {
    /// The number of texels.
    #[must_use]
    pub fn len(&self) -> usize {
        match self {
            Normals::Octahedral(t) | Normals::SphereMap(t) => t.len(),
        }
    }

    /// Whether there are no texels.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// A deferred renderer's G-buffer as the GPU stored it, `width × height` pixels in row-major
/// order, row 0 at the top (`height = depth.len() / width`), for
/// [`shade_gbuffer`](super::shade_gbuffer), which decodes it a tile at a time as
/// [`crate::decode`] would decode it whole:
///
/// | field | decoded by | into |
/// | --- | --- | --- |
/// | `depth`, `inverse_projection`, `ndc` | [`decode::view_positions_ndc`] | [`crate::batch::Surfaces::position`] |
/// | `depth`, `ndc` | [`decode::coverage`]: `d < 1` (reverse-Z: `d > 0`) has a surface | which pixels are shaded (the others are left untouched) |
/// | `normals` | [`decode::octahedral_rg`] or [`decode::sphere_map_rg`] | [`crate::batch::Surfaces::normal`] |
/// | `albedo` (`RGBA8_SRGB`; alpha ignored) | [`decode::srgb_rgba8`] | [`crate::batch::Surfaces::albedo`] |
/// | `specular_amount`, `specular_power` | as they are | [`crate::batch::Surfaces::specular_amount`], [`crate::batch::Surfaces::specular_power`] |
/// | `occlusion` (an ambient occlusion target, `[0, 1]`) | as it is | [`crate::batch::Surfaces::occlusion`] |
///
/// Build it with [`GBuffer::new`], [`GBuffer::with_specular`] and [`GBuffer::with_occlusion`]
/// (or `..GBuffer::new(..)`: a struct literal that names every field breaks when a field is
/// added).
#[derive(Clone, Copy, Debug)]
pub struct GBuffer<'a> {
    /// The image's width, pixels.
    pub width: usize,
    /// The depth buffer's values, one per pixel.
    pub depth: &'a [f32],
    /// The inverse of the projection the depths were written with (`projection.inverse()`).
    pub inverse_projection: Mat4,
    /// The graphics API's normalized device coordinates (depth range, `y` direction,
    /// reverse-Z).
    pub ndc: Ndc,
    /// The encoded normals, one texel per pixel.
    pub normals: Normals<'a>,
    /// The albedo, `RGBA8_SRGB`, one texel per pixel.
    pub albedo: &'a [[u8; 4]],
    /// Per-pixel specular intensity ([`crate::batch::Surfaces::specular_amount`]); `None` is 1.
    pub specular_amount: Option<&'a [f32]>,
    /// Per-pixel specular exponent ([`crate::batch::Surfaces::specular_power`]); `None` is the
    /// material's.
    pub specular_power: Option<&'a [f32]>,
    /// Per-pixel ambient occlusion ([`crate::batch::Surfaces::occlusion`]: it multiplies every
    /// ambient term, `k_a · occlusion`); `None` is 1.
    pub occlusion: Option<&'a [f32]>,
}

impl<'a> GBuffer<'a> {
    /// A G-buffer of `width`-pixel rows: depths (under `inverse_projection` and `ndc`), normals
    /// and sRGB albedo, with no per-pixel specular data or occlusion.
    #[must_use]
    pub fn new(
        width: usize,
        depth: &'a [f32],
        inverse_projection: Mat4,
        ndc: Ndc,
        normals: Normals<'a>,
        albedo: &'a [[u8; 4]],
    ) -> Self {
        GBuffer {
            width,
            depth,
            inverse_projection,
            ndc,
            normals,
            albedo,
            specular_amount: None,
            specular_power: None,
            occlusion: None,
        }
    }

    /// The same G-buffer with per-pixel specular intensity `amount` and exponent `power` (as
    /// [`crate::batch::Surfaces::with_specular`]; set either field alone for one of them).
    #[must_use]
    pub fn with_specular(self, amount: &'a [f32], power: &'a [f32]) -> Self {
        GBuffer {
            specular_amount: Some(amount),
            specular_power: Some(power),
            ..self
        }
    }

    /// The same G-buffer with per-pixel ambient occlusion `occlusion` (as
    /// [`crate::batch::Surfaces::with_occlusion`]: each in `[0, 1]`, multiplying every ambient
    /// term of its pixel).
    #[must_use]
    pub fn with_occlusion(self, occlusion: &'a [f32]) -> Self {
        GBuffer {
            occlusion: Some(occlusion),
            ..self
        }
    }

    /// The number of pixels, `depth.len()`.
    #[must_use]
    pub fn len(&self) -> usize {
        self.depth.len()
    }

    /// Whether there are no pixels.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.depth.is_empty()
    }

    /// Whether pixel `i` has a surface: [`decode::coverage`]'s test of its depth (`false` past
    /// the end).
    #[inline]
    pub(super) fn covers(&self, i: usize) -> bool {
        self.depth.get(i).is_some_and(|&d| self.ndc.covers(d))
    }

    /// How many of pixels `from..from + w` have a surface ([`GBuffer::covers`], counted
    /// without a branch per pixel).
    #[inline]
    pub(super) fn covered_in(&self, from: usize, w: usize) -> usize {
        let ndc = self.ndc;
        span(self.depth, from, w)
            .iter()
            .map(|&d| usize::from(ndc.covers(d)))
            .sum()
    }

    /// Decodes pixels `(x + k, y)`, `k < w`, of the image (checked: `height` rows) into
    /// `position`, `normal` and `albedo` (each at least `w` long: the first `w` are written), on
    /// the lanes `L` (a tile's level: the slice decoders' bits on every lane type).
    #[inline(always)]
    pub(super) fn decode_row<L: Lane>(&self, at: [usize; 3], height: usize, dst: Row<'_>) {
        let [x, y, w] = at;
        let from = y * self.width + x;
        let depth = self.depth.get(from..from + w).unwrap_or(&[]);
        let size = [self.width, height];
        let inv = &self.inverse_projection;
        decode::view_row::<L>(inv, self.ndc, size, [x, y], depth, first(dst.position, w));
        let normal = first(dst.normal, w);
        match self.normals {
            Normals::Octahedral(rg) => decode::rg_span::<L, _>(rg, from, normal, Octahedral),
            Normals::SphereMap(rg) => decode::rg_span::<L, _>(rg, from, normal, SphereMapSigned),
        }
        let [r, g, b] = dst.albedo;
        let texels = self.albedo.get(from..from + w).unwrap_or(&[]);
        for (((r, g), b), t) in r.iter_mut().zip(g.iter_mut()).zip(b.iter_mut()).zip(texels) {
            let [tr, tg, tb, _] = *t;
            *r = decode::srgb8_of(tr);
            *g = decode::srgb8_of(tg);
            *b = decode::srgb8_of(tb);
        }
    }
}

/// The first `w` values of three columns (or as much as there is).
#[inline(always)]
fn first(c: [&mut [f32]; 3], w: usize) -> [&mut [f32]; 3] {
    let [x, y, z] = c;
    let (a, b, c) = (x.len().min(w), y.len().min(w), z.len().min(w));
    [
        x.get_mut(..a).unwrap_or(&mut []),
        y.get_mut(..b).unwrap_or(&mut []),
        z.get_mut(..c).unwrap_or(&mut []),
    ]
}

/// Where [`GBuffer::decode_row`] writes one row of a tile: positions, normals, albedo.
pub(super) struct Row<'b> {
    pub(super) position: [&'b mut [f32]; 3],
    pub(super) normal: [&'b mut [f32]; 3],
    pub(super) albedo: [&'b mut [f32]; 3],
}

/// The display pixels [`shade_gbuffer`](super::shade_gbuffer) writes, one per pixel of the
/// G-buffer (those without a surface left untouched).
#[derive(Debug)]
#[non_exhaustive]
pub enum Pixels<'a> {
    /// `RGBA8` (sRGB) pixels, `[code(r), code(g), code(b), alpha]`, as [`crate::encode::rgba8`].
    Rgba8 {
        /// The pixels.
        pixels: &'a mut [[u8; 4]],
        /// Every written pixel's alpha.
        alpha: u8,
    },
    /// `0RGB` words, `code(r) << 16 | code(g) << 8 | code(b)`, as [`crate::encode::xrgb8888`].
    Xrgb8888(&'a mut [u32]),
}

impl Pixels<'_> {
    /// The number of pixels.
    #[must_use]
    pub fn len(&self) -> usize {
        match self {
            Pixels::Rgba8 { pixels, .. } => pixels.len(),
            Pixels::Xrgb8888(p) => p.len(),
        }
    }

    /// Whether there are no pixels.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

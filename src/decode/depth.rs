//! Depth buffers to view-space positions ([`view_positions`], [`view_positions_ndc`]) under
//! every API's normalized device coordinates ([`Ndc`]: OpenGL's, Direct3D's, Vulkan's Y-down,
//! reverse-Z), and to coverage masks ([`coverage`]: which pixels have a surface).

use glam::{Mat4, Vec4};

use crate::lanes::{Fast, Lane, Vec3x};
use crate::types::Error;
use crate::types::checks::{OUT, check_out, expect_len};

/// How a depth buffer's values map to normalized device coordinates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum DepthRange {
    /// OpenGL's default: a depth `d` in `[0, 1]` is `z_ndc = 2d - 1` (glam 0.34's
    /// `glam::camera::rh::proj::opengl` projections).
    #[default]
    MinusOneToOne,
    /// Direct3D, Vulkan, Metal, wgpu: `z_ndc = d` (glam 0.34's `camera::rh::proj::directx` and
    /// `vulkan` projections, the reverse-Z ones included).
    ZeroToOne,
}

/// A graphics API's normalized device coordinates, as far as decoding a depth image needs
/// them: the depth range, which way NDC `y` points, and whether depth is reversed (near at 1).
///
/// | API | glam 0.34's projection (`glam::camera::rh::proj::...`) | `Ndc` |
/// | --- | --- | --- |
/// | OpenGL | `opengl::perspective`, `opengl::orthographic`, `opengl::frustum` | [`Ndc::OPENGL`] |
/// | Direct3D, Metal, wgpu | `directx::perspective`, `directx::perspective_infinite` | [`Ndc::DIRECTX`] |
/// | Direct3D, reverse-Z | `directx::perspective_infinite_reverse` | [`Ndc::DIRECTX`]`.reversed()` |
/// | Vulkan | `vulkan::perspective`, `vulkan::perspective_infinite` (Y-down) | [`Ndc::VULKAN`] |
/// | Vulkan, reverse-Z | `vulkan::perspective_infinite_reverse` | [`Ndc::VULKAN`]`.reversed()` |
///
/// (The `lh` modules are the same with a left-handed view space; glam 0.34 has no `Mat4::
/// perspective_rh` or `*_gl` any more.) Reverse-Z is in the projection matrix, so it changes
/// only where the far plane is ([`Ndc::far_depth`], which [`coverage`] takes): the inverse
/// projection decodes a reversed depth as it is. Vulkan's Y-down NDC is `y_down`: image row 0
/// (the top) is NDC `y = -1` there, `+1` elsewhere; a Y-up projection with a flipped viewport
/// (`VK_KHR_maintenance1`'s negative height) is `y_down: false`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Ndc {
    /// How depth values map to NDC `z`.
    pub depth: DepthRange,
    /// NDC `y` points down (Vulkan): row 0, the top of the image, is `y = -1`.
    pub y_down: bool,
    /// Reverse-Z: the near plane at depth 1, the far plane (or infinity) at 0, and a depth
    /// buffer cleared to 0.
    pub reverse_z: bool,
}

impl Ndc {
    /// OpenGL's: `z_ndc = 2d - 1`, Y-up.
    pub const OPENGL: Ndc = Ndc {
        depth: DepthRange::MinusOneToOne,
        y_down: false,
        reverse_z: false,
    };
    /// Direct3D's (and Metal's, and wgpu's): `z_ndc = d`, Y-up.
    pub const DIRECTX: Ndc = Ndc {
        depth: DepthRange::ZeroToOne,
        y_down: false,
        reverse_z: false,
    };
    /// Vulkan's: `z_ndc = d`, Y-down.
    pub const VULKAN: Ndc = Ndc {
        depth: DepthRange::ZeroToOne,
        y_down: true,
        reverse_z: false,
    };

    /// The same with reverse-Z (near at 1, far at 0).
    #[must_use]
    pub const fn reversed(self) -> Ndc {
        Ndc {
            reverse_z: true,
            ..self
        }
    }

    /// The depth of the far plane, where a depth buffer is cleared to and where no surface
    /// is: `0` with reverse-Z, else `1`.
    #[must_use]
    pub const fn far_depth(&self) -> f32 {
        if self.reverse_z { 0.0 } else { 1.0 }
    }

    /// Whether depth `d` has a surface: nearer than [`Ndc::far_depth`] (`d < 1`, or `d > 0`
    /// with reverse-Z; NaN: no). [`coverage`]'s test, and the one pass's.
    #[inline(always)]
    pub(crate) fn covers(&self, d: f32) -> bool {
        let far = self.far_depth();
        if self.reverse_z { d > far } else { d < far }
    }
}

/// The view-space point of normalized device coordinates `ndc` under the inverse projection
/// `inv` (`projection.inverse()`):
///
/// ```text
/// (x, y, z, w) = inv · (ndc.x, ndc.y, ndc.z, 1)       p = (x, y, z) / w
/// ```
///
/// The matrix product is evaluated row by row, `m₀ x + m₁ y + m₂ z + m₃`, with unfused
/// operations (the same bits for every lane type), and each coordinate is one correctly
/// rounded division by `w`. `w = 0` (a point at infinity: the far plane of an infinite
/// projection) gives infinities or NaN in that lane only.
#[inline(always)]
#[must_use]
pub fn view_position<L: Lane>(inv: &Mat4, ndc: Vec3x<L>) -> Vec3x<L> {
    // A function, not a closure: it inlines into a dispatched body's instruction set.
    #[inline(always)]
    fn row<L: Lane>(r: Vec4, ndc: Vec3x<L>) -> L {
        let [a, b, c, d] = r.to_array();
        ndc.x.mul_add(
            L::splat(a),
            ndc.y
                .mul_add(L::splat(b), ndc.z.mul_add(L::splat(c), L::splat(d))),
        )
    }
    let (x, y, z, w) = (
        row(inv.row(0), ndc),
        row(inv.row(1), ndc),
        row(inv.row(2), ndc),
        row(inv.row(3), ndc),
    );
    // Three divisions, not a reciprocal and three products: one rounding each, and no
    // overflow of `1/w` for `|w|` below `2⁻¹²⁸` (where `x/w` may be anything: found by the
    // `decode` fuzz target, with an inverse projection of `f32::MIN_POSITIVE` entries).
    Vec3x::new(x / w, y / w, z / w)
}

/// View-space positions of a depth image under OpenGL's or Direct3D's (Y-up) NDC:
/// [`view_positions_ndc`] with `Ndc { depth: range, y_down: false, reverse_z: false }`, the
/// same bits.
///
/// # Errors
/// As [`view_positions_ndc`].
pub fn view_positions(
    inverse_projection: Mat4,
    range: DepthRange,
    width: usize,
    depth: &[f32],
    out: [&mut [f32]; 3],
) -> Result<(), Error> {
    let ndc = Ndc {
        depth: range,
        y_down: false,
        reverse_z: false,
    };
    view_positions_ndc(inverse_projection, ndc, width, depth, out)
}

/// View-space positions of a depth image: `depth` holds `width × height` depth-buffer values
/// in row-major order, row 0 at the **top** of the image (as images are stored and
/// [`crate::tiles`] takes them), and pixel `(i, j)` is at the center of its square:
///
/// ```text
/// ndc = ((2i + 1) / width - 1,  ±(1 - (2j + 1) / height),  z(d))     z(d) = 2d - 1 or d
/// p = view_position(inverse_projection, ndc)
/// ```
///
/// with `+` for Y-up NDC and `-` for Vulkan's Y-down ([`Ndc::y_down`]). Reverse-Z needs
/// nothing here (the inverse projection undoes it); the background (depth at the far plane,
/// [`Ndc::far_depth`]) decodes to the far plane's points, or to infinities or NaN for an
/// infinite projection: shade only the pixels of [`coverage`] ([`crate::tiles::shade_covered`]).
///
/// With glam 0.34's Vulkan reverse-Z projection:
///
/// ```
/// use phong::decode::{self, Ndc};
/// use phong::glam::{Vec3, camera::rh::proj::vulkan};
///
/// let (w, h) = (4, 2);
/// let proj = vulkan::perspective_infinite_reverse(1.0, w as f32 / h as f32, 0.1);
/// // A depth buffer of the plane z = -2 as the GPU writes it (Vulkan NDC: y down), and one
/// // pixel of sky (cleared to the far plane: 0 under reverse-Z).
/// let mut depth = vec![0.0f32; w * h];
/// for j in 0..h {
///     for i in 0..w {
///         let ndc_xy = ((2 * i + 1) as f32 / w as f32 - 1.0, (2 * j + 1) as f32 / h as f32 - 1.0);
///         // The point of the plane z = -2 under that pixel, projected.
///         let ray = proj.inverse().project_point3(Vec3::new(ndc_xy.0, ndc_xy.1, 1.0));
///         let clip = proj * (ray * (-2.0 / ray.z)).extend(1.0);
///         depth[j * w + i] = clip.z / clip.w;
///     }
/// }
/// depth[w - 1] = Ndc::VULKAN.reversed().far_depth();
/// let mut p = [vec![0.0f32; w * h], vec![0.0; w * h], vec![0.0; w * h]];
/// let ndc = Ndc::VULKAN.reversed();
/// decode::view_positions_ndc(proj.inverse(), ndc, w, &depth, p.each_mut().map(|c| &mut c[..]))?;
/// assert!((p[2][0] + 2.0).abs() < 1e-5 && p[1][0] > 0.0); // on the plane; row 0 is the top
/// let mut covered = vec![false; w * h];
/// decode::coverage(ndc, &depth, &mut covered)?;
/// assert!(!covered[w - 1] && covered.iter().filter(|&&c| c).count() == w * h - 1);
/// # Ok::<(), phong::Error>(())
/// ```
///
/// # Errors
/// Before anything is written: [`Error::ZeroWidth`], [`Error::NotRectangular`] (a length
/// that is not a multiple of `width`), or [`Error::LengthMismatch`] for an output slice of
/// another length than `depth`.
pub fn view_positions_ndc(
    inverse_projection: Mat4,
    ndc: Ndc,
    width: usize,
    depth: &[f32],
    out: [&mut [f32]; 3],
) -> Result<(), Error> {
    let n = depth.len();
    let height = n.checked_div(width).ok_or(Error::ZeroWidth)?;
    if height.saturating_mul(width) != n {
        return Err(Error::NotRectangular { len: n, width });
    }
    check_out(&out, OUT, n)?;
    let [x, y, z] = out;
    for j in 0..height {
        let (from, to) = (j * width, (j + 1) * width);
        let row = depth.get(from..to).unwrap_or(&[]);
        let out = [
            x.get_mut(from..to).unwrap_or(&mut []),
            y.get_mut(from..to).unwrap_or(&mut []),
            z.get_mut(from..to).unwrap_or(&mut []),
        ];
        view_row::<Fast>(&inverse_projection, ndc, [width, height], [0, j], row, out);
    }
    Ok(())
}

/// Pixels `(i0 + k, j)`, `k < depth.len()`, of a `size = [width, height]` depth image whose
/// depths are `depth`, to view-space positions in `out` (each as long as `depth`): the row
/// loop of [`view_positions_ndc`] (`at = [i0, j]`), and what [`crate::tiles::shade_gbuffer`]
/// decodes a tile's row with, on its level's lanes `L` (the same bits on every lane type:
/// correctly rounded operations and the unfused [`Lane::mul_add`]).
#[inline(always)]
pub(crate) fn view_row<L: Lane>(
    inv: &Mat4,
    ndc: Ndc,
    size: [usize; 2],
    at: [usize; 2],
    depth: &[f32],
    out: [&mut [f32]; 3],
) {
    let ([width, height], [i0, j]) = (size, at);
    let [x, y, z] = out;
    let zero_to_one = ndc.depth == DepthRange::ZeroToOne;
    let up = 1.0 - (2 * j + 1) as f32 / height as f32;
    let ny = if ndc.y_down { -up } else { up };
    let lanes = <L as Lane>::LANES;
    let mut i = 0;
    while i < depth.len() {
        let mut col = [0.0f32; 16];
        for (k, c) in col.iter_mut().enumerate().take(lanes) {
            // (2i + 1) / width - 1, exactly as written for each pixel.
            *c = (2 * (i0 + i + k) + 1) as f32 / width as f32 - 1.0;
        }
        let d = L::load_at(depth, i);
        let nz = if zero_to_one {
            d
        } else {
            d * L::splat(2.0) - L::splat(1.0)
        };
        let ndc = Vec3x::new(L::load(&col), L::splat(ny), nz);
        let p = view_position(inv, ndc);
        let end = (i + lanes).min(depth.len());
        p.store([
            x.get_mut(i..end).unwrap_or(&mut []),
            y.get_mut(i..end).unwrap_or(&mut []),
            z.get_mut(i..end).unwrap_or(&mut []),
        ]);
        i = end;
    }
}

/// Which pixels of a depth buffer have a surface: `out[i] = depth[i]` is nearer than the far
/// plane ([`Ndc::far_depth`]): `d < 1`, or `d > 0` with reverse-Z. A NaN depth is background.
/// The mask [`crate::tiles::shade_covered`] takes.
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if `out` is not as long as `depth`.
pub fn coverage(ndc: Ndc, depth: &[f32], out: &mut [bool]) -> Result<(), Error> {
    expect_len(depth.len(), "out", out.len())?;
    for (o, &d) in out.iter_mut().zip(depth) {
        *o = ndc.covers(d);
    }
    Ok(())
}

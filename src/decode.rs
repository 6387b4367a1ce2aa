//! G-buffer decoding: the compact per-pixel formats a deferred renderer stores, turned into the
//! `f32` structure-of-arrays slices [`crate::batch::Surfaces`] takes.
//!
//! ```
//! use phong::decode;
//! use phong::glam::Mat4;
//!
//! // Half floats (as bits) to f32: 1.0, -2.0, 0.5.
//! let mut f = [0.0f32; 3];
//! decode::f16_to_f32(&[0x3c00, 0xc000, 0x3800], &mut f)?;
//! assert_eq!(f, [1.0, -2.0, 0.5]);
//!
//! // Octahedral normals: (0, 0) is +z, (1, 0) is +x.
//! let (mut x, mut y, mut z) = ([0.0f32; 2], [0.0f32; 2], [0.0f32; 2]);
//! decode::octahedral_normals([&[0.0, 1.0], &[0.0, 0.0]], [&mut x, &mut y, &mut z])?;
//! assert_eq!((x, y, z), ([0.0, 1.0], [0.0, 0.0], [1.0, 0.0]));
//!
//! // 8-bit albedo.
//! let mut a = [0.0f32; 2];
//! decode::unorm8(&[0, 255], &mut a)?;
//! assert_eq!(a, [0.0, 1.0]);
//!
//! // View-space positions of a 2 × 1 depth image under OpenGL's perspective projection
//! // (90° vertical field of view, aspect 2, near 0.1, far 100).
//! let (n, f) = (0.1f32, 100.0f32);
//! let proj = Mat4::from_cols_array(&[
//!     0.5, 0.0, 0.0, 0.0,  0.0, 1.0, 0.0, 0.0,
//!     0.0, 0.0, (f + n) / (n - f), -1.0,  0.0, 0.0, 2.0 * f * n / (n - f), 0.0,
//! ]);
//! let (mut px, mut py, mut pz) = ([0.0f32; 2], [0.0f32; 2], [0.0f32; 2]);
//! let depth = [0.5f32, 0.99];
//! decode::view_positions(proj.inverse(), decode::DepthRange::MinusOneToOne, 2, &depth, [&mut px, &mut py, &mut pz])?;
//! assert!(pz[0] < 0.0 && pz[1] < pz[0]); // in front of the eye (-z), the second farther
//! # Ok::<(), phong::Error>(())
//! ```
//!
//! Every function checks its slices' lengths first ([`Error::LengthMismatch`], nothing
//! written) and never panics; per-pixel values are not checked (a NaN gives a NaN, in its own
//! pixel only). The lane functions ([`octahedral`], [`sphere_map`], [`view_position`]) are the
//! arithmetic of the slice functions, on any [`Lane`] type; they use the crate's unfused IEEE
//! operations only, so every lane type gives the same bits.

use glam::{Mat4, Vec4};

use crate::lanes::{Fast, Lane, Sealed, Vec3x};
use crate::types::Error;
use crate::types::checks::{OUT, check_out, expect_len, same_length};

/// IEEE 754 binary16 values, as their bits, to `f32`: exact (every `f16` is an `f32`),
/// subnormals, infinities and NaN included ([`half::f16::to_f32`]).
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if `out` is not as long as `src`.
pub fn f16_to_f32(src: &[u16], out: &mut [f32]) -> Result<(), Error> {
    expect_len(src.len(), "out", out.len())?;
    for (o, &b) in out.iter_mut().zip(src) {
        *o = half::f16::from_bits(b).to_f32();
    }
    Ok(())
}

/// 8-bit unsigned normalized values to `f32`: `b / 255` (correctly rounded), so `0 → 0`,
/// `255 → 1`. For albedo, one channel at a time (an interleaved `RGBA8` buffer: [`rgba8`]).
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if `out` is not as long as `src`.
pub fn unorm8(src: &[u8], out: &mut [f32]) -> Result<(), Error> {
    expect_len(src.len(), "out", out.len())?;
    for (o, &b) in out.iter_mut().zip(src) {
        *o = f32::from(b) / 255.0;
    }
    Ok(())
}

/// Interleaved `RGBA8` texels to three `f32` channels, `[r, g, b]`, each `c / 255` as
/// [`unorm8`] (alpha ignored).
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if an output is not as long as `src`.
pub fn rgba8(src: &[[u8; 4]], out: [&mut [f32]; 3]) -> Result<(), Error> {
    check_out(&out, OUT, src.len())?;
    let [r, g, b] = out;
    for (((r, g), b), t) in r.iter_mut().zip(g.iter_mut()).zip(b.iter_mut()).zip(src) {
        let [tr, tg, tb, _] = *t;
        *r = f32::from(tr) / 255.0;
        *g = f32::from(tg) / 255.0;
        *b = f32::from(tb) / 255.0;
    }
    Ok(())
}

/// `|x|` lane-wise (`max(x, -x)`).
#[inline(always)]
fn abs<L: Lane>(x: L) -> L {
    x.max(-x)
}

/// `(u, v) / 4` where `|u|` or `|v|` is above `2¹²⁶`, else `(u, v)` (NaN kept).
#[inline(always)]
fn unhuge<L: Lane>(u: L, v: L) -> (L, L) {
    // 2¹²⁶.
    const HUGE: f32 = f32::from_bits(0x7e80_0000);
    let huge = abs(u).max(abs(v)).gt(L::splat(HUGE));
    let s = L::select(huge, L::splat(0.25), L::splat(1.0));
    (u * s, v * s)
}

/// `1` where `x >= 0` (`+0` included), else `-1`: the octahedral decode's `signNotZero`.
#[inline(always)]
fn sign_not_zero<L: Lane>(x: L) -> L {
    L::select(x.ge(L::splat(0.0)), L::splat(1.0), L::splat(-1.0))
}

/// The octahedral normal decode (Meyer et al. 2010; Cigolle et al., *A Survey of Efficient
/// Representations for Independent Unit Vectors*, JCGT 2014, listing 2) of `(u, v)` in
/// `[-1, 1]²`:
///
/// ```text
/// n = (u, v, 1 - |u| - |v|)
/// if n.z < 0: (n.x, n.y) = ((1 - |v|) · s(u), (1 - |u|) · s(v))     s(t) = t >= 0 ? 1 : -1
/// N = n / |n|
/// ```
///
/// The upper half of the sphere fills the diamond `|u| + |v| <= 1`, the lower half is folded
/// into its corners. The result is a unit vector for every finite input ([`Vec3x`]'s
/// `normalize_robust`: never zero, since `|n.x| + |n.y| + |n.z| >= 1` on the square): where
/// `|u|` or `|v|` exceeds `2¹²⁶`, both are first scaled by `1/4` (exact, and the same direction
/// up to rounding: the `1` is below their ulp there), so `|u| + |v|` cannot overflow (it did
/// for `|u| = |v| = f32::MAX`, a NaN normal; found by the `decode` fuzz target).
#[inline]
#[must_use]
pub fn octahedral<L: Lane>(u: L, v: L) -> Vec3x<L> {
    let one = L::splat(1.0);
    let (u, v) = unhuge(u, v);
    let (au, av) = (abs(u), abs(v));
    let z = one - au - av;
    let fold = L::splat(0.0).gt(z);
    let x = L::select(fold, (one - av) * sign_not_zero(u), u);
    let y = L::select(fold, (one - au) * sign_not_zero(v), v);
    Vec3x::new(x, y, z).normalize_robust()
}

/// The sphere-map (Lambert azimuthal equal-area) normal decode of `(u, v)` in `[0, 1]²`
/// (Pranckevičius, *Compact Normal Storage for Small G-Buffers*, 2009/2010, method 4, as in
/// CryEngine 3):
///
/// ```text
/// f = (4u - 2, 4v - 2)          q = f·f  (at most 4 inside the disc)
/// N = (f · √(1 - q/4), 1 - q/2)
/// ```
///
/// The whole sphere but `-z` maps into the disc `q <= 4`; outside it, `1 - q/4` is clamped to 0
/// (the rim `N.z = 1 - q/2 <= -1` direction, not normalized). Unit length up to rounding for
/// inputs inside the disc; the encoder is `f = N.xy / √(8 N.z + 8)`, `(u, v) = f + 1/2`.
#[inline]
#[must_use]
pub fn sphere_map<L: Lane>(u: L, v: L) -> Vec3x<L> {
    let (two, four) = (L::splat(2.0), L::splat(4.0));
    let fx = u * four - two;
    let fy = v * four - two;
    let q = fx * fx + fy * fy;
    let g = (L::splat(1.0) - q * L::splat(0.25))
        .max(L::splat(0.0))
        .sqrt();
    Vec3x::new(fx * g, fy * g, L::splat(1.0) - q * L::splat(0.5))
}

/// `(u, v)` slices to normals through `decode` on the widest lanes.
fn normals_with(
    uv: [&[f32]; 2],
    out: [&mut [f32]; 3],
    decode: fn(Fast, Fast) -> Vec3x<Fast>,
) -> Result<(), Error> {
    let [u, v] = uv;
    let n = same_length(&[("uv[0]", u.len()), ("uv[1]", v.len())])?;
    check_out(&out, OUT, n)?;
    let [x, y, z] = out;
    let mut at = 0;
    while at < n {
        let normal = decode(Fast::load_at(u, at), Fast::load_at(v, at));
        normal.x.store_at(x, at);
        normal.y.store_at(y, at);
        normal.z.store_at(z, at);
        at = at.saturating_add(<Fast as Lane>::LANES);
    }
    Ok(())
}

/// [`octahedral`] over slices: `uv = [u, v]` to `out = [x, y, z]`.
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if the slices differ in length.
pub fn octahedral_normals(uv: [&[f32]; 2], out: [&mut [f32]; 3]) -> Result<(), Error> {
    normals_with(uv, out, octahedral::<Fast>)
}

/// [`sphere_map`] over slices: `uv = [u, v]` to `out = [x, y, z]`.
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if the slices differ in length.
pub fn sphere_map_normals(uv: [&[f32]; 2], out: [&mut [f32]; 3]) -> Result<(), Error> {
    normals_with(uv, out, sphere_map::<Fast>)
}

/// How a depth buffer's values map to normalized device coordinates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum DepthRange {
    /// OpenGL's default: a depth `d` in `[0, 1]` is `z_ndc = 2d - 1` (glam's `*_gl`
    /// projections).
    #[default]
    MinusOneToOne,
    /// Direct3D, Vulkan, Metal, wgpu: `z_ndc = d` (glam's other projections).
    ZeroToOne,
}

/// The view-space point of normalized device coordinates `ndc` under the inverse projection
/// `inv` (`projection.inverse()`):
///
/// ```text
/// (x, y, z, w) = inv · (ndc.x, ndc.y, ndc.z, 1)       p = (x, y, z) / w
/// ```
///
/// The matrix product is evaluated row by row, `m₀ x + m₁ y + m₂ z + m₃`, with unfused
/// operations (the same bits for every lane type). `w = 0` (a point at infinity) gives
/// infinities or NaN in that lane only.
#[inline]
#[must_use]
pub fn view_position<L: Lane>(inv: &Mat4, ndc: Vec3x<L>) -> Vec3x<L> {
    let row = |r: Vec4| {
        let [a, b, c, d] = r.to_array();
        ndc.x.mul_add(
            L::splat(a),
            ndc.y
                .mul_add(L::splat(b), ndc.z.mul_add(L::splat(c), L::splat(d))),
        )
    };
    let (x, y, z, w) = (
        row(inv.row(0)),
        row(inv.row(1)),
        row(inv.row(2)),
        row(inv.row(3)),
    );
    let r = L::splat(1.0) / w;
    Vec3x::new(x * r, y * r, z * r)
}

/// View-space positions of a depth image: `depth` holds `width × height` depth-buffer values
/// in row-major order, row 0 at the **top** of the image (as images are stored and
/// [`crate::tiles`] takes them), and pixel `(i, j)` is at the center of its square:
///
/// ```text
/// ndc = ((2i + 1) / width - 1,  1 - (2j + 1) / height,  z(d))     z(d) = 2d - 1 or d (range)
/// p = view_position(inverse_projection, ndc)
/// ```
///
/// # Errors
/// Before anything is written: [`Error::ZeroWidth`], [`Error::NotRectangular`] (a length
/// that is not a multiple of `width`), or [`Error::LengthMismatch`] for an output slice of
/// another length than `depth`.
pub fn view_positions(
    inverse_projection: Mat4,
    range: DepthRange,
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
    let zero_to_one = range == DepthRange::ZeroToOne;
    let mut at = 0;
    for j in 0..height {
        let ny = 1.0 - (2 * j + 1) as f32 / height as f32;
        let mut i = 0;
        while i < width {
            let lanes = <Fast as Lane>::LANES;
            let mut col = [0.0f32; 16];
            for (k, c) in col.iter_mut().enumerate().take(lanes) {
                // (2i + 1) / width - 1, exactly as written for each pixel.
                *c = (2 * (i + k) + 1) as f32 / width as f32 - 1.0;
            }
            let d = Fast::load_at(depth, at);
            let nz = if zero_to_one {
                d
            } else {
                d * Fast::splat(2.0) - Fast::splat(1.0)
            };
            let ndc = Vec3x::new(Fast::load(&col), Fast::splat(ny), nz);
            let p = view_position(&inverse_projection, ndc);
            let row = (width - i).min(lanes);
            let end = at + row;
            p.store([
                x.get_mut(at..end).unwrap_or(&mut []),
                y.get_mut(at..end).unwrap_or(&mut []),
                z.get_mut(at..end).unwrap_or(&mut []),
            ]);
            i += row;
            at = end;
        }
    }
    Ok(())
}

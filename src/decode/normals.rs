//! Normals from their two-channel encodings: octahedral ([`octahedral`]) and sphere-map
//! ([`sphere_map`]), from `f32` slices or straight from the texel formats G-buffers store
//! ([`Rg`]: `RG8_UNORM`, `RG16_UNORM`, `RG8_SNORM`, `RG16F`, `RG32F`).

use super::binary16::f16_of;
use crate::lanes::{Fast, Lane, Sealed, Vec3x};
use crate::types::Error;
use crate::types::checks::{OUT, check_out, same_length};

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
/// for `|u| = |v| = f32::MAX`, a NaN normal; found by the `decode` fuzz target). The encoder is
/// [`crate::encode::octahedral`].
#[inline(always)]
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
/// inputs inside the disc; the encoder is [`crate::encode::sphere_map`] (`f = N.xy / √(8 N.z +
/// 8)`, `(u, v) = f + 1/2`).
#[inline(always)]
#[must_use]
pub fn sphere_map<L: Lane>(u: L, v: L) -> Vec3x<L> {
    let (two, four) = (L::splat(2.0), L::splat(4.0));
    sphere_map_f(u * four - two, v * four - two)
}

/// [`sphere_map`] from `f = (4u - 2, 4v - 2)`.
#[inline(always)]
fn sphere_map_f<L: Lane>(fx: L, fy: L) -> Vec3x<L> {
    let q = fx * fx + fy * fy;
    let g = (L::splat(1.0) - q * L::splat(0.25))
        .max(L::splat(0.0))
        .sqrt();
    Vec3x::new(fx * g, fy * g, L::splat(1.0) - q * L::splat(0.5))
}

/// [`sphere_map`] from the signed form `t = 2u - 1` (in `[-1, 1]`): `f = 2t`, exactly.
#[inline(always)]
pub(crate) fn sphere_map_signed<L: Lane>(tx: L, ty: L) -> Vec3x<L> {
    sphere_map_f(tx + tx, ty + ty)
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

/// [`octahedral`] over slices: `uv = [u, v]` (in `[-1, 1]`) to `out = [x, y, z]`.
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if the slices differ in length.
pub fn octahedral_normals(uv: [&[f32]; 2], out: [&mut [f32]; 3]) -> Result<(), Error> {
    normals_with(uv, out, octahedral::<Fast>)
}

/// [`sphere_map`] over slices: `uv = [u, v]` (in `[0, 1]`) to `out = [x, y, z]`.
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if the slices differ in length.
pub fn sphere_map_normals(uv: [&[f32]; 2], out: [&mut [f32]; 3]) -> Result<(), Error> {
    normals_with(uv, out, sphere_map::<Fast>)
}

/// Two-channel texels, as a G-buffer stores a normal's encoding, for [`octahedral_rg`] and
/// [`sphere_map_rg`] (and, mutable, [`crate::encode::RgMut`]).
///
/// Each format holds the encoding in its own range: the unsigned normalized one (`UNORM`:
/// `c / (2^b - 1)` in `[0, 1]`) the encoding mapped to `[0, 1]`, the signed ones (`SNORM`:
/// `max(c / 127, -1)`; the float formats: the value) the **signed** form `t` in `[-1, 1]`. For
/// the octahedral encoding, whose domain is `[-1, 1]²`, that is `t = (u, v)` itself and
/// `UNORM = (t + 1) / 2`; for the sphere map, whose domain is `[0, 1]²`, `UNORM = (u, v)` and
/// `t = 2 (u, v) - 1` (finest where the normals mostly are, around `+z`). Decoding a `UNORM`
/// code to `t` is one rounding (`t = (2c - m) / m` with `m = 2^b - 1`), an `SNORM` code one
/// (`c / 127`), as a GPU's sampler reads them.
#[derive(Clone, Copy, Debug)]
pub enum Rg<'a> {
    /// `RG8_UNORM` (`VK_FORMAT_R8G8_UNORM`, `DXGI_FORMAT_R8G8_UNORM`).
    Rg8Unorm(&'a [[u8; 2]]),
    /// `RG16_UNORM`.
    Rg16Unorm(&'a [[u16; 2]]),
    /// `RG8_SNORM`: `-128` reads as `-1`, as `-127` does.
    Rg8Snorm(&'a [[i8; 2]]),
    /// `RG16F` (`R16G16_SFLOAT`): IEEE binary16 values, as their bits ([`super::f16_of`]).
    Rg16Float(&'a [[u16; 2]]),
    /// `RG32F`.
    Rg32Float(&'a [[f32; 2]]),
}

impl Rg<'_> {
    /// The number of texels.
    #[must_use]
    pub fn len(&self) -> usize {
        match self {
            Rg::Rg8Unorm(t) => t.len(),
            Rg::Rg16Unorm(t) => t.len(),
            Rg::Rg8Snorm(t) => t.len(),
            Rg::Rg16Float(t) => t.len(),
            Rg::Rg32Float(t) => t.len(),
        }
    }

    /// Whether there are no texels.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Texels `at..at + 16` (zeros past the end) as the signed form `t`, into `tx`, `ty`.
    #[inline(always)]
    fn signed(&self, at: usize, tx: &mut [f32; 16], ty: &mut [f32; 16]) {
        #[inline(always)]
        fn each<T: Copy>(src: &[[T; 2]], at: usize, t: [&mut [f32; 16]; 2], f: impl Fn(T) -> f32) {
            let [tx, ty] = t;
            let src = src.get(at..).unwrap_or(&[]);
            for ((x, y), &[a, b]) in tx.iter_mut().zip(ty.iter_mut()).zip(src) {
                *x = f(a);
                *y = f(b);
            }
        }
        *tx = [0.0; 16];
        *ty = [0.0; 16];
        let t = [tx, ty];
        match *self {
            Rg::Rg8Unorm(s) => each(s, at, t, |c| unorm_signed(u32::from(c), 255)),
            Rg::Rg16Unorm(s) => each(s, at, t, |c| unorm_signed(u32::from(c), 65_535)),
            Rg::Rg8Snorm(s) => each(s, at, t, |c| (f32::from(c) / 127.0).max(-1.0)),
            Rg::Rg16Float(s) => each(s, at, t, f16_of),
            Rg::Rg32Float(s) => each(s, at, t, |x| x),
        }
    }
}

/// A `UNORM` code `c` of `m = 2^b - 1` as the signed form: `(2c - m) / m`, correctly rounded.
#[inline(always)]
fn unorm_signed(c: u32, m: u32) -> f32 {
    // Both are exact in f32 (below 2^17): one rounding, in the division.
    (2.0 * c as f32 - m as f32) / m as f32
}

/// A normal encoding's decode on any lane type: what [`rg_span`] runs on each lane group of
/// signed texels ([`Octahedral`], [`SphereMapSigned`]). A type, not a function pointer, so that
/// a dispatched body ([`crate::lanes::Body`]) inlines it on its own lanes.
pub(crate) trait Decoder: Copy {
    /// The normals of the signed texels `(u, v)`.
    fn decode<L: Lane>(self, u: L, v: L) -> Vec3x<L>;
}

/// [`octahedral`].
#[derive(Clone, Copy)]
pub(crate) struct Octahedral;

impl Decoder for Octahedral {
    #[inline(always)]
    fn decode<L: Lane>(self, u: L, v: L) -> Vec3x<L> {
        octahedral(u, v)
    }
}

/// [`sphere_map_signed`].
#[derive(Clone, Copy)]
pub(crate) struct SphereMapSigned;

impl Decoder for SphereMapSigned {
    #[inline(always)]
    fn decode<L: Lane>(self, u: L, v: L) -> Vec3x<L> {
        sphere_map_signed(u, v)
    }
}

/// Texels to normals: each texel's signed form through `decode` on the widest lanes.
fn rg_with<D: Decoder>(src: Rg, out: [&mut [f32]; 3], decode: D) -> Result<(), Error> {
    check_out(&out, OUT, src.len())?;
    rg_span::<Fast, D>(src, 0, out, decode);
    Ok(())
}

/// Texels `at..at + out[0].len()` of `src` to normals through `decode` on the lanes `L`, into
/// `out` (each as long as `out[0]`; texels past the end of `src` read as zeros): the loop of
/// [`octahedral_rg`] and [`sphere_map_rg`], and what [`crate::tiles::shade_gbuffer`] decodes a
/// tile's row with, at its level. The same bits on every lane type: the decodes use only
/// correctly rounded operations and [`Lane::mul_add`], unfused everywhere.
#[inline(always)]
pub(crate) fn rg_span<L: Lane, D: Decoder>(src: Rg, at: usize, out: [&mut [f32]; 3], decode: D) {
    let n = out[0].len();
    let [x, y, z] = out;
    let (mut tx, mut ty) = ([0.0f32; 16], [0.0f32; 16]);
    let mut done = 0;
    while done < n {
        src.signed(at.saturating_add(done), &mut tx, &mut ty);
        let mut i = 0;
        while i < 16 {
            let normal = decode.decode(
                L::load(tx.get(i..).unwrap_or(&[])),
                L::load(ty.get(i..).unwrap_or(&[])),
            );
            let o = done + i;
            normal.x.store_at(x, o);
            normal.y.store_at(y, o);
            normal.z.store_at(z, o);
            i += L::LANES;
        }
        done = done.saturating_add(16);
    }
}

/// Octahedral normals straight from G-buffer texels (any [`Rg`] format): each texel read as
/// its format says (to `[-1, 1]²`), then [`octahedral`]. Every texel decodes to a unit
/// vector, whatever its code (a NaN or infinite float texel: that pixel's output only).
///
/// ```
/// use phong::decode::{self, Rg};
///
/// // +x, +z and -z in RG16_UNORM: (1, 0), (0, 0) and a corner of the square, (1, 1)
/// // (mid-range is 32767.5 in this format, so +z is a code off: (32768, 32768)).
/// let texels = [[65535, 32768], [32768, 32768], [65535, 65535]];
/// let (mut x, mut y, mut z) = ([0.0f32; 3], [0.0f32; 3], [0.0f32; 3]);
/// decode::octahedral_rg(Rg::Rg16Unorm(&texels), [&mut x, &mut y, &mut z])?;
/// assert_eq!((x[0], z[2]), (1.0, -1.0));
/// assert!(z[1] > 0.99999);
/// # Ok::<(), phong::Error>(())
/// ```
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if an output is not as long as `src`.
pub fn octahedral_rg(src: Rg, out: [&mut [f32]; 3]) -> Result<(), Error> {
    rg_with(src, out, Octahedral)
}

/// Sphere-map normals straight from G-buffer texels (any [`Rg`] format): each texel read as
/// its format says (`UNORM` to `[0, 1]²`; the signed formats hold `2 (u, v) - 1`), then
/// [`sphere_map`].
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if an output is not as long as `src`.
pub fn sphere_map_rg(src: Rg, out: [&mut [f32]; 3]) -> Result<(), Error> {
    rg_with(src, out, SphereMapSigned)
}

//! Normals to their two-channel encodings: octahedral ([`octahedral`]) and sphere-map
//! ([`sphere_map`]), as lanes or straight into the texel formats G-buffers store ([`RgMut`]),
//! with the round-trip error of each format stated and tested (`tests/normals.rs`).

use super::binary16::f16_of;
use crate::lanes::{Fast, Lane, Vec3x};
use crate::types::Error;
use crate::types::checks::same_length;

/// `|x|` lane-wise (`max(x, -x)`).
#[inline(always)]
fn abs<L: Lane>(x: L) -> L {
    x.max(-x)
}

/// `1` where `x >= 0` (`+0` included), else `-1`.
#[inline(always)]
fn sign_not_zero<L: Lane>(x: L) -> L {
    L::select(x.ge(L::splat(0.0)), L::splat(1.0), L::splat(-1.0))
}

/// The octahedral encoding of `n` (any length; Cigolle et al., *A Survey of Efficient
/// Representations for Independent Unit Vectors*, JCGT 2014, listing 1): `(u, v)` in
/// `[-1, 1]²`, the inverse of [`crate::decode::octahedral`]:
///
/// ```text
/// (u, v) = (n.x, n.y) / (|n.x| + |n.y| + |n.z|)
/// if n.z < 0: (u, v) = ((1 - |v|) · s(u), (1 - |u|) · s(v))     s(t) = t >= 0 ? 1 : -1
/// ```
///
/// A zero, NaN or infinite `n` encodes as `(0, 0)`, which decodes to `+z`. Every lane type
/// gives the same bits (unfused IEEE operations).
#[inline]
#[must_use]
pub fn octahedral<L: Lane>(n: Vec3x<L>) -> (L, L) {
    let (zero, one) = (L::splat(0.0), L::splat(1.0));
    let l1 = abs(n.x) + abs(n.y) + abs(n.z);
    // Finite and nonzero (false for NaN).
    let ok = L::and(l1.gt(zero), L::splat(f32::INFINITY).gt(l1));
    let l1 = L::select(ok, l1, one);
    let (u, v) = (n.x / l1, n.y / l1);
    let fold = zero.gt(n.z);
    let fu = (one - abs(v)) * sign_not_zero(u);
    let fv = (one - abs(u)) * sign_not_zero(v);
    let (u, v) = (L::select(fold, fu, u), L::select(fold, fv, v));
    (L::select(ok, u, zero), L::select(ok, v, zero))
}

/// The sphere-map (Lambert azimuthal equal-area) encoding of `n` (any length: normalized
/// first), `(u, v)` in `[0, 1]²`, the inverse of [`crate::decode::sphere_map`]
/// (Pranckevičius, *Compact Normal Storage for Small G-Buffers*, method 4):
///
/// ```text
/// f = N.xy / √(8 N.z + 8)       (u, v) = f + 1/2       N = n / |n|
/// ```
///
/// evaluated for `N.z < 0` as `f = N.xy / |N.xy| · √((1 - N.z) / 8)` (the same value; there
/// `1 + N.z` would cancel, and an `f32` `N.z` near `-1` is too coarse for it). `-z` itself
/// (`N.xy` below `2⁻¹²⁶` in the lower half) encodes as `(1, 1/2)`, a point of the rim, which
/// decodes to `-z`; `f` is kept in the disc `|f| <= 1/2` against rounding. A zero, NaN or
/// infinite `n` encodes as `(1/2, 1/2)`, which decodes to `+z`.
#[inline]
#[must_use]
pub fn sphere_map<L: Lane>(n: Vec3x<L>) -> (L, L) {
    let (tx, ty) = sphere_map_signed(n);
    let half = L::splat(0.5);
    (tx.mul_add(half, half), ty.mul_add(half, half))
}

/// The sphere map's signed form `t = 2 f` in `[-1, 1]²` (what the signed formats hold): `(0, 0)`
/// for `+z` and for a zero or non-finite `n`.
#[inline(always)]
fn sphere_map_signed<L: Lane>(n: Vec3x<L>) -> (L, L) {
    let (zero, one, half) = (L::splat(0.0), L::splat(1.0), L::splat(0.5));
    let n = n.normalize_robust();
    let r2 = n.x.mul_add(n.x, n.y * n.y);
    let south = zero.gt(n.z);
    // |f| in the lower half: √((1 - z) / 8), with 1 - z in [1, 2].
    let rim = ((one - n.z) * L::splat(0.125)).sqrt();
    let pole = L::and(south, L::not(r2.gt(L::splat(f32::MIN_POSITIVE))));
    let north = one / n.z.mul_add(L::splat(8.0), L::splat(8.0)).sqrt();
    let r2 = L::select(pole, one, r2);
    let s = L::select(south, rim / r2.sqrt(), north);
    let fx = L::select(pole, rim, n.x * s);
    let fy = L::select(pole, zero, n.y * s);
    // In the disc `|f| <= 1/2`: rounding may put a normal near -z just outside it.
    let q = fx.mul_add(fx, fy * fy);
    let out = q.gt(L::splat(0.25));
    let k = L::select(out, half / L::select(out, q, one).sqrt(), one);
    let (fx, fy) = (fx * k, fy * k);
    let (tx, ty) = (fx + fx, fy + fy);
    // NaN (a NaN or infinite input) to +z.
    let finite = L::and(tx.eq(tx), ty.eq(ty));
    (L::select(finite, tx, zero), L::select(finite, ty, zero))
}

/// Two-channel texels to write a normal's encoding into, for [`octahedral_rg`] and
/// [`sphere_map_rg`]: the formats of [`crate::decode::Rg`], in the same ranges (`UNORM` holds the
/// encoding mapped to `[0, 1]`, `SNORM` and the float formats its signed form in `[-1, 1]`).
/// Codes are rounded to nearest (ties to even): `UNORM` `round((t + 1) · (2^b - 1) / 2)`,
/// `SNORM` `round(t · 127)` (never `-128`), `RG16F` [`super::f16_of`].
#[derive(Debug)]
pub enum RgMut<'a> {
    /// `RG8_UNORM`.
    Rg8Unorm(&'a mut [[u8; 2]]),
    /// `RG16_UNORM`.
    Rg16Unorm(&'a mut [[u16; 2]]),
    /// `RG8_SNORM`.
    Rg8Snorm(&'a mut [[i8; 2]]),
    /// `RG16F`, as IEEE binary16 bits.
    Rg16Float(&'a mut [[u16; 2]]),
    /// `RG32F`.
    Rg32Float(&'a mut [[f32; 2]]),
}

impl RgMut<'_> {
    /// The number of texels.
    #[must_use]
    pub fn len(&self) -> usize {
        match self {
            RgMut::Rg8Unorm(t) => t.len(),
            RgMut::Rg16Unorm(t) => t.len(),
            RgMut::Rg8Snorm(t) => t.len(),
            RgMut::Rg16Float(t) => t.len(),
            RgMut::Rg32Float(t) => t.len(),
        }
    }

    /// Whether there are no texels.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Texels `at..at + 16` (as many as there are) from the signed forms `tx`, `ty`.
    fn put(&mut self, at: usize, tx: &[f32; 16], ty: &[f32; 16]) {
        #[inline(always)]
        fn each<T>(dst: &mut [[T; 2]], at: usize, t: [&[f32; 16]; 2], f: impl Fn(f32) -> T) {
            let [tx, ty] = t;
            let dst = dst.get_mut(at..).unwrap_or(&mut []);
            for ((d, &x), &y) in dst.iter_mut().zip(tx).zip(ty) {
                *d = [f(x), f(y)];
            }
        }
        let t = [tx, ty];
        match self {
            RgMut::Rg8Unorm(d) => each(d, at, t, |x| unorm(x, 255.0) as u8),
            RgMut::Rg16Unorm(d) => each(d, at, t, |x| unorm(x, 65_535.0) as u16),
            RgMut::Rg8Snorm(d) => each(d, at, t, snorm8),
            RgMut::Rg16Float(d) => each(d, at, t, f16_of),
            RgMut::Rg32Float(d) => each(d, at, t, |x| x),
        }
    }
}

/// The `SNORM` code of the signed form `t`: `round(t · 127)` in `[-127, 127]`.
#[inline(always)]
#[allow(clippy::manual_clamp)] // `clamp` asserts its bounds: a panic path where not inlined.
fn snorm8(t: f32) -> i8 {
    rint(t.max(-1.0).min(1.0) * 127.0) as i8
}

/// `x` rounded to the nearest integer, ties to even, for `|x| <= 2²²` (`x + 1.5 · 2²³` has
/// ulp 1 there).
#[inline(always)]
fn rint(x: f32) -> i32 {
    ((x + 12_582_912.0).to_bits() as i32) - 0x4b40_0000
}

/// The `UNORM` code of the signed form `t` with `m = 2^b - 1`: `round(t · m/2 + m/2)` in
/// `[0, m]`.
#[inline(always)]
fn unorm(t: f32, m: f32) -> i32 {
    let h = m * 0.5;
    // Two roundings (Rust never fuses `a * b + c`): the same codes on every target.
    rint((t * h + h).max(0.0).min(m))
}

/// Normals to texels: each normal's signed form from `encode` on the widest lanes, then
/// quantized for the format.
fn rg_with(
    normals: [&[f32]; 3],
    mut out: RgMut,
    encode: fn(Vec3x<Fast>) -> (Fast, Fast),
) -> Result<(), Error> {
    let [x, y, z] = normals;
    let n = same_length(&[
        ("normal[0]", x.len()),
        ("normal[1]", y.len()),
        ("normal[2]", z.len()),
    ])?;
    crate::types::checks::expect_len(n, "out", out.len())?;
    let (mut tx, mut ty) = ([0.0f32; 16], [0.0f32; 16]);
    let mut at = 0;
    while at < n {
        let mut i = 0;
        while i < 16 {
            let o = at + i;
            let load = |s: &[f32]| Fast::load(s.get(o..).unwrap_or(&[]));
            let (u, v) = encode(Vec3x::new(load(x), load(y), load(z)));
            u.store(tx.get_mut(i..).unwrap_or(&mut []));
            v.store(ty.get_mut(i..).unwrap_or(&mut []));
            i += <Fast as Lane>::LANES;
        }
        out.put(at, &tx, &ty);
        at = at.saturating_add(16);
    }
    Ok(())
}

/// Unit normals `[x, y, z]` to octahedral texels in any [`RgMut`] format: [`octahedral`],
/// then the format's rounding. The round trip through [`crate::decode::octahedral_rg`] moves a
/// unit normal by at most (the angle between `n` and the decoded normal; `tests/normals.rs`
/// checks these against an `f64` computation):
///
/// | format | `RG8_UNORM` | `RG8_SNORM` | `RG16_UNORM` | `RG16F` | `RG32F` |
/// | --- | ---: | ---: | ---: | ---: | ---: |
/// | octahedral, any unit normal | 1.0° | 1.0° | 0.004° | 0.065° | 0.00003° |
///
/// (Measured worst cases over 4 million normals: 0.95°, 0.95°, 0.0037°, 0.059°, 0.000018°;
/// the mean is about a third of the worst.)
///
/// A zero, NaN or infinite normal is written as the code of `(0, 0)` (`+z`): `RG8_UNORM`
/// `[128, 128]`, `RG16_UNORM` `[32768, 32768]`, `RG8_SNORM` `[0, 0]`, `RG16F` `[0, 0]`,
/// `RG32F` `[0.0, 0.0]` (`UNORM` has no code for 0 itself: `+z` decodes `0.32°` off in
/// `RG8_UNORM`, `0.0012°` in `RG16_UNORM`).
///
/// ```
/// use phong::decode::{self, Rg};
/// use phong::encode::{self, RgMut};
///
/// let (x, y, z) = ([0.0f32, 0.6, 0.0], [0.0f32, 0.0, 0.0], [1.0f32, 0.8, 0.0]);
/// let mut texels = [[0u16; 2]; 3];
/// encode::octahedral_rg([&x, &y, &z], RgMut::Rg16Unorm(&mut texels))?;
/// let mut n = [[0.0f32; 3]; 3];
/// decode::octahedral_rg(Rg::Rg16Unorm(&texels), n.each_mut().map(|c| &mut c[..]))?;
/// assert!((n[0][1] - 0.6).abs() < 1e-4 && (n[2][1] - 0.8).abs() < 1e-4);
/// # Ok::<(), phong::Error>(())
/// ```
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if the normal slices, or `out`, differ in
/// length.
pub fn octahedral_rg(normals: [&[f32]; 3], out: RgMut) -> Result<(), Error> {
    rg_with(normals, out, octahedral::<Fast>)
}

/// Normals `[x, y, z]` (any length: normalized first) to sphere-map texels in any [`RgMut`]
/// format (`UNORM` holds `(u, v)`, the signed formats `2 (u, v) - 1`), through
/// [`crate::decode::sphere_map_rg`] back within (the angle, `tests/normals.rs`):
///
/// | format | `RG8_UNORM` | `RG8_SNORM` | `RG16_UNORM` | `RG16F` | `RG32F` |
/// | --- | ---: | ---: | ---: | ---: | ---: |
/// | sphere map, `N.z >= 0` (facing the viewer, in view space) | 0.95° | 0.95° | 0.004° | 0.05° | 0.00004° |
/// | sphere map, any unit normal | 13° | 13° | 0.8° | 3.1° | 0.08° |
///
/// Near `-z` the map is singular (the whole rim of the disc decodes to `-z`): there the angle
/// from `-z` is `√(8 (1 - |t|))`, so an error `δ` in `|t|` moves a normal by up to `√(8 δ)`
/// radians. A code's rounding (half a step `h` per component) moves `|t|` by up to `√2 h`, a
/// normal by up to `√(8√2 h)` (12.1°, 12.1°, 0.753°, 3.01°, 0.033°), which the second row
/// bounds; in `RG32F` the encoder's and the decoder's own rounding (together up to 3 ulps of
/// `|t|` below 1) are the larger part. Measured worst over 4 million normals, half of them
/// within 0.3 rad of `-z`: 11.6°, 11.7°, 0.753°, 3.0°, 0.069°; in the upper half 0.89°, 0.89°,
/// 0.0034°, 0.044°, 0.000028°. Octahedral normals have no such place. A zero, NaN or infinite
/// normal is written as the code of `+z`, as [`octahedral_rg`] writes it.
///
/// # Errors
/// As [`octahedral_rg`].
pub fn sphere_map_rg(normals: [&[f32]; 3], out: RgMut) -> Result<(), Error> {
    rg_with(normals, out, sphere_map_signed::<Fast>)
}

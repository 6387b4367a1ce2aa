//! Display output: linear color to 8-bit sRGB, one channel at a time or packed into the pixel
//! formats framebuffers take, with optional tone mapping first; and G-buffer output: normals
//! to octahedral and sphere-map texels ([`octahedral_rg`], [`sphere_map_rg`]; the lane forms
//! [`octahedral`], [`sphere_map`]) and `f32` to half floats ([`f32_to_f16`], [`f16_of`]), the
//! inverses of [`crate::decode`]'s.
//!
//! ```
//! use phong::encode::{self, ToneMap};
//!
//! let linear = [0.0, 0.002, 0.18, 0.5, 1.0, 7.5, f32::NAN, -1.0];
//! let mut srgb = [0u8; 8];
//! encode::srgb8(&linear, &mut srgb)?;
//! assert_eq!(srgb, [0, 7, 118, 188, 255, 255, 0, 0]);
//!
//! // Three channels into `0RGB` words (softbuffer's and minifb's format), Reinhard first.
//! let (r, g, b) = ([0.5f32, 4.0], [0.25f32, 0.0], [1.0f32, 0.5]);
//! let mut pixels = [0u32; 2];
//! encode::xrgb8888([&r, &g, &b], ToneMap::Reinhard, &mut pixels)?;
//! assert_eq!(pixels[1] >> 16, u32::from(encode::srgb8_of(4.0 / 5.0)));
//! # Ok::<(), phong::Error>(())
//! ```
//!
//! # The curve
//! The exact piecewise sRGB transfer function (IEC 61966-2-1), not a gamma of 2.2:
//!
//! ```text
//! srgb(c) = 12.92 c                  for c <= 0.0031308
//!           1.055 c^(1/2.4) - 0.055  otherwise
//! code(c) = round(255 · srgb(clamp(c, 0, 1)))     (NaN → 0)
//! ```
//!
//! The batch functions evaluate `c^(1/2.4)` on SIMD lanes with [`crate::pow`]'s polynomial
//! (within `5e-7`), so a code can differ from the exact curve's only where `255 · srgb(c)`
//! lies within `5e-4` of a rounding boundary: every code is within 1 of the exact one, and
//! `tests/encode.rs` checks that, and that more than 99.9% of the `f32` inputs in `[0, 1]` are
//! exactly right, at every instruction-set level ([`crate::dispatch`]: the encoders run at the
//! CPU's best, or at the one the `_at` forms are given).
//! [`srgb8_of`] is the scalar form (`libm::powf`, exact but for inputs within an ulp of a
//! boundary).

mod binary16;
mod normals;

pub use binary16::{f16_of, f32_to_f16};
pub use normals::{RgMut, octahedral, octahedral_rg, sphere_map, sphere_map_rg};

use crate::lanes::dispatch::Level;
use crate::lanes::{Body, Exec, Exponent, Lane};
use crate::types::Error;
use crate::types::checks::{expect_len, same_length};

/// A tone curve applied to each linear channel before it is encoded, mapping `[0, ∞)` into
/// `[0, 1)`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[non_exhaustive]
pub enum ToneMap {
    /// None: values above 1 clip to 255.
    #[default]
    None,
    /// Reinhard's `c / (1 + c)` (Reinhard et al., *Photographic Tone Reproduction for Digital
    /// Images*, 2002, eq. 3).
    Reinhard,
    /// The ACES filmic curve as fitted by Narkowicz (*ACES Filmic Tone Mapping Curve*, 2015):
    /// `c (2.51 c + 0.03) / (c (2.43 c + 0.59) + 0.14)`, clamped to `[0, 1]`.
    AcesFitted,
}

/// `255 · srgb(tone(clamp(c)))` for each lane, plus `2²³`: the sum's low mantissa bits are
/// then the code rounded to nearest (ties to even), which [`code_of`] reads with no
/// float-to-integer conversion.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn code_plus_shift<L: Lane>(c: L, tone: ToneMap) -> L {
    let zero = L::splat(0.0);
    let one = L::splat(1.0);
    // max(NaN, 0) = 0: NaN encodes as 0.
    let c = c.max(zero);
    let c = match tone {
        ToneMap::None => c,
        ToneMap::Reinhard => c / (one + c),
        ToneMap::AcesFitted => {
            // For c above ~1e19 the products overflow; the curve's limit there is 2.51/2.43 > 1.
            let c = c.min(L::splat(1e18));
            let n = c * c.mul_add(L::splat(2.51), L::splat(0.03));
            let d = c.mul_add(c.mul_add(L::splat(2.43), L::splat(0.59)), L::splat(0.14));
            n / d
        }
    };
    let c = c.min(one);
    // The power only where it is used (c > 0.0031308): its base stays normal.
    let knee = L::splat(0.003_130_8);
    let curve = root_2_4(c.max(knee)).mul_add(L::splat(1.055), L::splat(-0.055));
    let linear = c * L::splat(12.92);
    let s = L::select(c.gt(knee), curve, linear);
    s.mul_add(L::splat(255.0), L::splat(TWO_23))
}

/// `2²³`: added to a value in `[0, 256)`, it rounds it to an integer in the low mantissa bits.
const TWO_23: f32 = 8_388_608.0;

/// The code in the low byte of `255 · srgb + 2²³` (see [`code_plus_shift`]).
#[inline(always)]
fn code_of(v: f32) -> u8 {
    v.to_bits() as u8
}

/// `c^(1/2.4)` for `c` in `[0.0031308, 1]`: `libm::powf` for `f32` (the scalar reference), the
/// polynomial of [`crate::pow`] on SIMD lanes and [`crate::lanes::Single`].
#[inline(always)]
fn root_2_4<L: Lane>(c: L) -> L {
    if <L as crate::lanes::Sealed>::REFERENCE {
        c.pow(&Exponent::new(1.0 / 2.4))
    } else {
        crate::lanes::pow::pow_normal(c, 1.0 / 2.4)
    }
}

/// Values per step of the encoders: 16 (one or more lane groups).
const STEP: usize = 16;

/// Values `at..at + 16` of `src` (zeros past its end) through `code_plus_shift` on lanes `L`,
/// as codes into `dst[..16]` (or as much of it as there is): a full lane group's are stored
/// whole, straight from the lanes.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn codes_into<L: Lane>(src: &[f32], at: usize, tone: ToneMap, dst: &mut [u8]) {
    let mut i = 0;
    while i < STEP {
        let x = L::load(src.get(at + i..).unwrap_or(&[]));
        code_plus_shift(x, tone).low_bytes(dst.get_mut(i..).unwrap_or(&mut []));
        i += L::LANES;
    }
}

/// [`codes_into`] as an array.
#[inline(always)]
fn codes<L: Lane>(src: &[f32], at: usize, tone: ToneMap) -> [u8; STEP] {
    let mut out = [0u8; STEP];
    codes_into::<L>(src, at, tone, &mut out);
    out
}

/// `dst[at..at + 16]` (or as much of it as there is) from `src`.
#[inline(always)]
fn put<T: Copy>(dst: &mut [T], at: usize, src: [T; STEP]) {
    match dst.get_mut(at..).and_then(<[T]>::first_chunk_mut::<STEP>) {
        Some(d) => *d = src,
        None => {
            for (d, s) in dst.get_mut(at..).unwrap_or(&mut []).iter_mut().zip(src) {
                *d = s;
            }
        }
    }
}

/// The scalar form of the curve: `code(c)` for one value (see the module docs), with
/// `libm::powf`.
#[must_use]
pub fn srgb8_of(c: f32) -> u8 {
    code_of(code_plus_shift(c, ToneMap::None))
}

/// Encodes linear values as 8-bit sRGB codes, `out[i] = code(linear[i])` (the module's curve:
/// clamped to `[0, 1]`, NaN to 0, rounded to nearest), on SIMD lanes, at the best
/// instruction-set level of this CPU ([`Level::detect_or_baseline`], as [`crate::batch::shade`]).
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if `out` is not as long as `linear`.
pub fn srgb8(linear: &[f32], out: &mut [u8]) -> Result<(), Error> {
    srgb8_with(linear, ToneMap::None, out)
}

/// [`srgb8`] after the tone curve `tone`.
///
/// # Errors
/// As [`srgb8`].
pub fn srgb8_with(linear: &[f32], tone: ToneMap, out: &mut [u8]) -> Result<(), Error> {
    srgb8_at(Level::detect_or_baseline(), linear, tone, out)
}

/// [`srgb8_with`] at the instruction-set level `level` ([`crate::dispatch`]; `no_std` callers
/// who detected the CPU themselves pass what they found). The levels differ only in the
/// `c^(1/2.4)` polynomial's multiply-adds (fused above the SSE2 baseline, as in
/// [`crate::pow`]), so a code can differ between levels only where both are within the
/// module's one-code bound, next to a rounding boundary.
///
/// # Errors
/// As [`srgb8`].
pub fn srgb8_at(level: Level, linear: &[f32], tone: ToneMap, out: &mut [u8]) -> Result<(), Error> {
    expect_len(linear.len(), "out", out.len())?;
    level.run(Srgb8 { linear, tone, out });
    Ok(())
}

/// The loop of [`srgb8_at`] (lengths checked).
struct Srgb8<'a> {
    linear: &'a [f32],
    tone: ToneMap,
    out: &'a mut [u8],
}

impl Body for Srgb8<'_> {
    #[inline(always)]
    fn run<L: Lane>(self) {
        let mut at = 0;
        while at < self.linear.len() {
            let dst = self.out.get_mut(at..).unwrap_or(&mut []);
            codes_into::<L>(self.linear, at, self.tone, dst);
            at = at.saturating_add(STEP);
        }
    }
}

/// Encodes three linear channels as RGBA8 pixels, `[code(r), code(g), code(b), alpha]`, after
/// the tone curve `tone`, at the best instruction-set level of this CPU (as [`srgb8`]).
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if the channels or `out` differ in length.
pub fn rgba8(rgb: [&[f32]; 3], alpha: u8, tone: ToneMap, out: &mut [[u8; 4]]) -> Result<(), Error> {
    rgba8_at(Level::detect_or_baseline(), rgb, alpha, tone, out)
}

/// [`rgba8`] at the instruction-set level `level`, as [`srgb8_at`].
///
/// # Errors
/// As [`rgba8`].
pub fn rgba8_at(
    level: Level,
    rgb: [&[f32]; 3],
    alpha: u8,
    tone: ToneMap,
    out: &mut [[u8; 4]],
) -> Result<(), Error> {
    pixels_at(level, rgb, tone, out, |c| pack_rgba(c, alpha))
}

/// Encodes three linear channels as `0RGB` words, `code(r) << 16 | code(g) << 8 | code(b)`
/// (the top byte zero): the pixel format of `softbuffer` and `minifb` framebuffers. After the
/// tone curve `tone`, at the best instruction-set level of this CPU (as [`srgb8`]).
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if the channels or `out` differ in length.
pub fn xrgb8888(rgb: [&[f32]; 3], tone: ToneMap, out: &mut [u32]) -> Result<(), Error> {
    xrgb8888_at(Level::detect_or_baseline(), rgb, tone, out)
}

/// [`xrgb8888`] at the instruction-set level `level`, as [`srgb8_at`].
///
/// # Errors
/// As [`xrgb8888`].
pub fn xrgb8888_at(
    level: Level,
    rgb: [&[f32]; 3],
    tone: ToneMap,
    out: &mut [u32],
) -> Result<(), Error> {
    pixels_at(level, rgb, tone, out, pack_xrgb)
}

/// The `0RGB` word of three codes (each below 256), `r << 16 | g << 8 | b`.
#[inline(always)]
pub(crate) fn pack_xrgb([r, g, b]: [u32; 3]) -> u32 {
    r << 16 | g << 8 | b
}

/// The RGBA8 pixel of three codes (each below 256) and `alpha`.
#[inline(always)]
pub(crate) fn pack_rgba([r, g, b]: [u32; 3], alpha: u8) -> [u8; 4] {
    [r as u8, g as u8, b as u8, alpha]
}

/// Codes widened to `u32`, so that packing them is shifts and ors on whole words: packed from
/// bytes, a `-C target-cpu=native` build on a Zen 3 (`znver3`, whose SSE4a LLVM then uses)
/// shuffled them with `insertq`, and ran `xrgb8888` 2.8 times slower than the default build.
#[inline(always)]
fn widen(c: [u8; STEP]) -> [u32; STEP] {
    let mut w = [0u32; STEP];
    for (w, c) in w.iter_mut().zip(c) {
        *w = u32::from(c);
    }
    w
}

/// The pixel encoders: the lengths checked, then [`Pixels`] at `level`.
fn pixels_at<T: Copy + Default>(
    level: Level,
    rgb: [&[f32]; 3],
    tone: ToneMap,
    out: &mut [T],
    pack: impl Fn([u32; 3]) -> T,
) -> Result<(), Error> {
    let n = channels(rgb, out.len())?;
    pixels_checked(level, rgb, n, tone, out, pack);
    Ok(())
}

/// [`Pixels`] at `level` for a caller that checked the lengths (`n` values in each channel and
/// in `out`): the loop of [`rgba8_at`] and [`xrgb8888_at`], and what
/// [`crate::tiles::shade_gbuffer`] encodes each tile with (the same code, so the same bits).
pub(crate) fn pixels_checked<T: Copy + Default>(
    level: Level,
    rgb: [&[f32]; 3],
    n: usize,
    tone: ToneMap,
    out: &mut [T],
    pack: impl Fn([u32; 3]) -> T,
) {
    level.run(Pixels {
        rgb,
        n,
        tone,
        out,
        pack,
    });
}

/// The loop of [`rgba8_at`] and [`xrgb8888_at`] (lengths checked): `n` pixels, each packed
/// from its three codes by `pack`.
struct Pixels<'a, T, P> {
    rgb: [&'a [f32]; 3],
    n: usize,
    tone: ToneMap,
    out: &'a mut [T],
    pack: P,
}

impl<T: Copy + Default, P: Fn([u32; 3]) -> T> Body for Pixels<'_, T, P> {
    #[inline(always)]
    fn run<L: Lane>(self) {
        let mut at = 0;
        while at < self.n {
            // Three calls, not `rgb.map(..)`: a closure here is compiled without the
            // instruction set of the kernel it is in.
            let [r, g, b] = self.rgb;
            let (r, g, b) = (
                widen(codes::<L>(r, at, self.tone)),
                widen(codes::<L>(g, at, self.tone)),
                widen(codes::<L>(b, at, self.tone)),
            );
            let mut px = [T::default(); STEP];
            for (((p, r), g), b) in px.iter_mut().zip(r).zip(g).zip(b) {
                *p = (self.pack)([r, g, b]);
            }
            put(self.out, at, px);
            at = at.saturating_add(STEP);
        }
    }
}

/// The channels' common length, which `out` must have too.
fn channels(rgb: [&[f32]; 3], out: usize) -> Result<usize, Error> {
    let [r, g, b] = rgb.map(<[f32]>::len);
    let n = same_length(&[("rgb[0]", r), ("rgb[1]", g), ("rgb[2]", b)])?;
    expect_len(n, "out", out)?;
    Ok(n)
}

//! Display output: linear color to 8-bit sRGB, one channel at a time or packed into the pixel
//! formats framebuffers take, with optional tone mapping first.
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
//! exactly right.
//! [`srgb8_of`] is the scalar form (`libm::powf`, exact but for inputs within an ulp of a
//! boundary).

use crate::error::Error;
use crate::lanes::{Fast, Lane};
use crate::pow::Exponent;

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

/// `255 · srgb(tone(clamp(c)))` for each lane, plus `0.5` (so truncation rounds to nearest).
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn code_plus_half<L: Lane>(c: L, tone: ToneMap) -> L {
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
    let curve = c
        .pow(&Exponent::new(1.0 / 2.4))
        .mul_add(L::splat(1.055), L::splat(-0.055));
    let linear = c * L::splat(12.92);
    let s = L::select(c.gt(L::splat(0.003_130_8)), curve, linear);
    s.mul_add(L::splat(255.0), L::splat(0.5))
}

/// Lanes `at..` of `src` through `code_plus_half`, as codes (at most 16; the rest 0).
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn codes(src: &[f32], at: usize, tone: ToneMap) -> [u8; 16] {
    let x = <Fast as Lane>::load(src.get(at..).unwrap_or(&[]));
    let mut f = [0.0f32; 16];
    code_plus_half(x, tone).store(&mut f);
    // In [0.5, 255.5]: the cast truncates (and saturates), which rounds to nearest.
    f.map(|c| c as u8)
}

/// The scalar form of the curve: `code(c)` for one value (see the module docs), with
/// `libm::powf`.
#[must_use]
pub fn srgb8_of(c: f32) -> u8 {
    code_plus_half(c, ToneMap::None) as u8
}

/// Encodes linear values as 8-bit sRGB codes, `out[i] = code(linear[i])` (the module's curve:
/// clamped to `[0, 1]`, NaN to 0, rounded to nearest), on SIMD lanes.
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
    same(linear.len(), "out", out.len())?;
    let step = <Fast as Lane>::LANES;
    let mut at = 0;
    while at < linear.len() {
        let c = codes(linear, at, tone);
        for (o, c) in out.get_mut(at..).unwrap_or(&mut []).iter_mut().zip(c) {
            *o = c;
        }
        at = at.saturating_add(step);
    }
    Ok(())
}

/// Encodes three linear channels as RGBA8 pixels, `[code(r), code(g), code(b), alpha]`, after
/// the tone curve `tone`.
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if the channels or `out` differ in length.
pub fn rgba8(rgb: [&[f32]; 3], alpha: u8, tone: ToneMap, out: &mut [[u8; 4]]) -> Result<(), Error> {
    let n = channels(rgb, out.len())?;
    let step = <Fast as Lane>::LANES;
    let mut at = 0;
    while at < n {
        let [r, g, b] = rgb.map(|c| codes(c, at, tone));
        let pixels = out.get_mut(at..).unwrap_or(&mut []);
        for (i, o) in pixels.iter_mut().take(step).enumerate() {
            let at = |c: [u8; 16]| c.get(i).copied().unwrap_or(0);
            *o = [at(r), at(g), at(b), alpha];
        }
        at = at.saturating_add(step);
    }
    Ok(())
}

/// Encodes three linear channels as `0RGB` words, `code(r) << 16 | code(g) << 8 | code(b)`
/// (the top byte zero): the pixel format of `softbuffer` and `minifb` framebuffers. After the
/// tone curve `tone`.
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if the channels or `out` differ in length.
pub fn xrgb8888(rgb: [&[f32]; 3], tone: ToneMap, out: &mut [u32]) -> Result<(), Error> {
    let n = channels(rgb, out.len())?;
    let step = <Fast as Lane>::LANES;
    let mut at = 0;
    while at < n {
        let [r, g, b] = rgb.map(|c| codes(c, at, tone));
        let pixels = out.get_mut(at..).unwrap_or(&mut []);
        for (i, o) in pixels.iter_mut().take(step).enumerate() {
            let at = |c: [u8; 16]| u32::from(c.get(i).copied().unwrap_or(0));
            *o = at(r) << 16 | at(g) << 8 | at(b);
        }
        at = at.saturating_add(step);
    }
    Ok(())
}

/// `Ok` if `found == expected`, else the mismatch naming `slice`.
fn same(expected: usize, slice: &'static str, found: usize) -> Result<(), Error> {
    if found == expected {
        Ok(())
    } else {
        Err(Error::LengthMismatch {
            slice,
            expected,
            found,
        })
    }
}

/// The channels' common length, which `out` must have too.
fn channels(rgb: [&[f32]; 3], out: usize) -> Result<usize, Error> {
    let [r, g, b] = rgb.map(<[f32]>::len);
    let n = crate::batch::same_length(&[("rgb[0]", r), ("rgb[1]", g), ("rgb[2]", b)])?;
    same(n, "out", out)?;
    Ok(n)
}

//! IEEE 754 binary16 to `f32`: exact (every `f16` is an `f32`), written out, so that a
//! `no_std` build needs no crate for it (`core::f16` is nightly-only; the `half` crate pulls
//! `zerocopy`'s derive macros, and with them `syn`, into every build).

use crate::types::Error;
use crate::types::checks::expect_len;

/// The `f32` of the IEEE 754 binary16 value with bits `bits`: exact, subnormals (`2⁻²⁴` to
/// `2⁻¹⁴`), infinities and NaN included (a NaN keeps its sign and its payload, shifted into
/// the top of `f32`'s mantissa, so a signaling NaN stays signaling).
///
/// ```
/// use phong::decode::f16_of;
/// assert_eq!(f16_of(0x3c00), 1.0);
/// assert_eq!(f16_of(0xc000), -2.0);
/// assert_eq!(f16_of(0x0001), 2f32.powi(-24)); // the smallest subnormal
/// assert_eq!(f16_of(0x7bff), 65504.0); // the largest finite
/// assert_eq!(f16_of(0x7c00), f32::INFINITY);
/// assert!(f16_of(0x7e00).is_nan());
/// ```
#[inline]
#[must_use]
pub fn f16_of(bits: u16) -> f32 {
    // Without a branch per value (each case computed, one chosen), so that a loop of them
    // runs on lanes.
    let b = u32::from(bits);
    let sign = (b & 0x8000) << 16;
    // The exponent and mantissa at their places in an f32.
    let em = (b & 0x7fff) << 13;
    let exp = em & 0x0f80_0000;
    // Normal: rebias the exponent by 127 - 15 = 112.
    let normal = em + (112 << 23);
    // Infinity, or NaN with its payload: the exponent all ones (31 + 224 = 255).
    let special = em + (224 << 23);
    // Subnormal or zero: man · 2⁻²⁴ = (2⁻¹⁴ + man · 2⁻²⁴) - 2⁻¹⁴, both exact in f32 (the
    // difference by Sterbenz's lemma).
    let magic = f32::from_bits(113 << 23);
    let tiny = (f32::from_bits(em + (113 << 23)) - magic).to_bits();
    let magnitude = if exp == 0 {
        tiny
    } else if exp == 0x0f80_0000 {
        special
    } else {
        normal
    };
    f32::from_bits(sign | magnitude)
}

/// IEEE 754 binary16 values, as their bits, to `f32` ([`f16_of`] of each): exact.
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if `out` is not as long as `src`.
pub fn f16_to_f32(src: &[u16], out: &mut [f32]) -> Result<(), Error> {
    expect_len(src.len(), "out", out.len())?;
    for (o, &b) in out.iter_mut().zip(src) {
        *o = f16_of(b);
    }
    Ok(())
}

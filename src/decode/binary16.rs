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
    let sign = u32::from(bits & 0x8000) << 16;
    let exp = u32::from(bits >> 10) & 0x1f;
    let man = u32::from(bits & 0x3ff);
    let magnitude = match (exp, man) {
        // ±0.
        (0, 0) => 0,
        // Subnormal: man · 2⁻²⁴, exact in f32 (a 10-bit integer times a power of two).
        (0, m) => (m as f32 * (1.0 / 16_777_216.0)).to_bits(),
        // Infinity, or NaN with its payload.
        (0x1f, m) => 0x7f80_0000 | (m << 13),
        // Normal: rebias the exponent (15 to 127), widen the mantissa.
        (e, m) => ((e + 112) << 23) | (m << 13),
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

//! `f32` to IEEE 754 binary16, rounded to nearest (ties to even), written out (see
//! `decode`'s `binary16.rs` for why no crate does it).

use crate::types::Error;
use crate::types::checks::expect_len;

/// The bits of the IEEE 754 binary16 value nearest `x` (ties to even), as a GPU's `f32` to
/// `f16` conversion makes it: values from 65520 up become infinity, values below `2⁻²⁵`
/// zero (with their sign), values between `2⁻²⁵` and `2⁻¹⁴` the nearest subnormal; a NaN stays
/// a NaN (quiet, the top of its payload kept). [`crate::decode::f16_of`] is the inverse: for
/// every `f16` bit pattern `b` that is not a NaN, `f16_of(decode::f16_of(b)) == b`.
///
/// ```
/// use phong::encode::f16_of;
/// assert_eq!(f16_of(1.0), 0x3c00);
/// assert_eq!(f16_of(-2.0), 0xc000);
/// assert_eq!(f16_of(65504.0), 0x7bff);
/// assert_eq!(f16_of(65520.0), 0x7c00); // rounds to infinity
/// assert_eq!(f16_of(1.0 + 1.0 / 2048.0), 0x3c00); // a tie: to even
/// assert_eq!(f16_of(2f32.powi(-24)), 0x0001); // the smallest subnormal
/// ```
#[inline]
#[must_use]
pub fn f16_of(x: f32) -> u16 {
    let b = x.to_bits();
    let sign = ((b >> 16) & 0x8000) as u16;
    let abs = b & 0x7fff_ffff;
    let magnitude = if abs > 0x7f80_0000 {
        // NaN: quiet, with the top 9 bits of the payload.
        0x7e00 | ((abs >> 13) & 0x1ff) as u16
    } else if abs >= 0x477f_f000 {
        // 65520 and up (infinity included): past the largest finite f16, 65504, by half an
        // ulp or more.
        0x7c00
    } else if abs < 0x3880_0000 {
        // Below 2⁻¹⁴: a subnormal f16, `round(|x| · 2²⁴)` (the scaling is exact, the addition
        // of 2²³ rounds to an integer, ties to even); 1024 is the smallest normal, as it should.
        let m = f32::from_bits(abs) * 16_777_216.0 + 8_388_608.0;
        (m.to_bits() - 0x4b00_0000) as u16
    } else {
        // Normal: drop 13 mantissa bits, rounding to nearest even (a carry moves the exponent,
        // as it should), and rebias the exponent from 127 to 15.
        let rounded = abs + 0x0fff + ((abs >> 13) & 1);
        ((rounded >> 13) - (112 << 10)) as u16
    };
    sign | magnitude
}

/// `f32` values to IEEE 754 binary16 bits, [`f16_of`] of each (an `R16F` target).
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if `out` is not as long as `src`.
pub fn f32_to_f16(src: &[f32], out: &mut [u16]) -> Result<(), Error> {
    expect_len(src.len(), "out", out.len())?;
    for (o, &x) in out.iter_mut().zip(src) {
        *o = f16_of(x);
    }
    Ok(())
}

//! The G-buffer decoders and the display encoder of `phong::decode` and `phong::encode`,
//! transcribed in `f64` from their sources (IEEE 754 binary16; `b / 255`; the octahedral and
//! sphere-map normal decodes; the inverse projection; IEC 61966-2-1's sRGB curve and the tone
//! curves), one function per format, for the fuzz checks (`fuzz/checks/decode.rs`,
//! `encode.rs`). They use nothing of the crate but its `glam` re-export.

use phong::glam::{DMat4, DVec4};

/// IEEE 754 binary16 bits as a number: sign, 5 exponent bits (bias 15), 10 mantissa bits;
/// exponent 0 is `m · 2⁻²⁴` (zero and subnormals), 31 is `±∞` (mantissa 0) or NaN.
pub fn f16(bits: u16) -> f64 {
    let sign = if bits & 0x8000 == 0 { 1.0 } else { -1.0 };
    let e = i32::from(bits >> 10 & 0x1f);
    let m = f64::from(bits & 0x3ff);
    match (e, m == 0.0) {
        (0, _) => sign * m * pow2(-24),
        (31, true) => sign * f64::INFINITY,
        (31, false) => f64::NAN,
        _ => sign * (1.0 + m / 1024.0) * pow2(e - 15),
    }
}

/// `2^k` for `k` in `[-1022, 1023]`, exactly, from its bits (not `powi`, which need not be
/// exact: Miri perturbs it).
fn pow2(k: i32) -> f64 {
    f64::from_bits(((k + 1023) as u64) << 52)
}

/// An 8-bit unsigned normalized value: `b / 255`.
pub fn unorm8(b: u8) -> f64 {
    f64::from(b) / 255.0
}

/// `1` for `t >= 0` (`+0` and `-0` included), else `-1`.
fn sign_not_zero(t: f64) -> f64 {
    if t >= 0.0 { 1.0 } else { -1.0 }
}

/// The octahedral normal decode of `(u, v)` (Cigolle et al., JCGT 2014, listing 2): `n = (u,
/// v, 1 - |u| - |v|)`, the lower half folded back where `n.z < 0`, then `n / |n|`.
pub fn octahedral(u: f64, v: f64) -> [f64; 3] {
    let z = 1.0 - u.abs() - v.abs();
    let (x, y) = if z < 0.0 {
        (
            (1.0 - v.abs()) * sign_not_zero(u),
            (1.0 - u.abs()) * sign_not_zero(v),
        )
    } else {
        (u, v)
    };
    let len = (x * x + y * y + z * z).sqrt();
    [x / len, y / len, z / len]
}

/// The sphere-map (Lambert azimuthal equal-area) decode of `(u, v)` (Pranckevičius, method 4):
/// `f = 4 (u, v) - 2`, `q = f·f`, `N = (f √(max(1 - q/4, 0)), 1 - q/2)`.
pub fn sphere_map(u: f64, v: f64) -> [f64; 3] {
    let (fx, fy) = (4.0 * u - 2.0, 4.0 * v - 2.0);
    let q = fx * fx + fy * fy;
    let g = (1.0 - q / 4.0).max(0.0).sqrt();
    [fx * g, fy * g, 1.0 - q / 2.0]
}

/// The view-space point `(x, y, z) / w` of `(x, y, z, w) = inv · (ndc, 1)`, and the sums of
/// the magnitudes of the four rows' products (`Σ_k |inv_rk · ndc_k|`, the scale of each
/// row's rounding error).
pub fn view_position(inv: DMat4, ndc: [f64; 3]) -> ([f64; 3], [f64; 4]) {
    let h = DVec4::new(ndc[0], ndc[1], ndc[2], 1.0);
    let p = inv * h;
    let mut mag = [0.0; 4];
    for (r, m) in mag.iter_mut().enumerate() {
        *m = (inv.row(r) * h).abs().element_sum();
    }
    ([p.x / p.w, p.y / p.w, p.z / p.w], mag)
}

/// The tone curves of `phong::encode::ToneMap` for `c >= 0`, in order: none; Reinhard's
/// `c / (1 + c)`; Narkowicz's ACES fit `c (2.51 c + 0.03) / (c (2.43 c + 0.59) + 0.14)`,
/// clamped to `[0, 1]`; at `c = +∞` their limits (`∞`, 1, 1).
pub fn tone(curve: usize, c: f64) -> f64 {
    match (curve, c.is_infinite()) {
        (0, _) => c,
        (_, true) => 1.0,
        (1, false) => c / (1.0 + c),
        _ => (c * (2.51 * c + 0.03) / (c * (2.43 * c + 0.59) + 0.14)).clamp(0.0, 1.0),
    }
}

/// `255 · srgb(clamp(c, 0, 1))` (IEC 61966-2-1: `12.92 c` up to `0.0031308`, else
/// `1.055 c^(1/2.4) - 0.055`) before rounding; NaN is 0.
pub fn srgb255(c: f64) -> f64 {
    if c.is_nan() {
        return 0.0;
    }
    let c = c.clamp(0.0, 1.0);
    let s = if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    };
    255.0 * s
}

//! Error statistics: the worst errors seen for one term and lane type ([`Stat`]), in the
//! measures the report's module docs define.

use glam::{DVec3, Vec3};

/// `f32`'s unit roundoff `2⁻²⁴`.
pub(crate) const U: f64 = 1.0 / 16_777_216.0;
/// `2⁻⁶³`: relative errors are measured above this; below it the SIMD `pow` may flush to 0.
pub(crate) const REL_FLOOR: f64 = 1.084_202_172_485_504_4e-19;

/// The spacing of `f32` at `|r|` (`r` normal).
fn ulp(r: f64) -> f64 {
    let e = ((r.abs().to_bits() >> 52) & 0x7ff) as i32 - 1023;
    2f64.powi(e.max(-126) - 23)
}

/// The worst errors seen for one term and lane type.
#[derive(Clone, Copy, Default)]
pub(crate) struct Stat {
    pub(crate) n: u64,
    pub(crate) rel: f64,
    pub(crate) ulps: f64,
    pub(crate) abs: f64,
    pub(crate) us: Option<f64>,
    pub(crate) usn: Option<f64>,
}

impl Stat {
    /// One value `g` against the reference `r`, of magnitude `m` (for `abs/M`) and, for the
    /// shade, `(S, n)`: the sum of term magnitudes and the largest exponent in play.
    pub(crate) fn add(&mut self, g: f32, r: f64, m: f64, shade: Option<(f64, f64)>) {
        let err = (f64::from(g) - r).abs();
        let err = if err.is_nan() { f64::INFINITY } else { err };
        self.n += 1;
        if r.abs() >= REL_FLOOR {
            self.rel = self.rel.max(err / r.abs());
            self.ulps = self.ulps.max(err / ulp(r));
        }
        self.abs = self.abs.max(err / m.max(1.0));
        if let Some((s, n)) = shade {
            let e = if err == 0.0 { 0.0 } else { err / (U * s) };
            self.us = Some(self.us.unwrap_or(0.0).max(e));
            self.usn = Some(self.usn.unwrap_or(0.0).max(e / (1.0 + n)));
        }
    }
    pub(crate) fn add3(&mut self, g: Vec3, r: DVec3, m: f64) {
        for c in 0..3 {
            self.add(g[c], r[c], m, None);
        }
    }
}

/// Rows of the report: `(term, lanes, stat)`.
pub(crate) type Rows = Vec<(String, &'static str, Stat)>;

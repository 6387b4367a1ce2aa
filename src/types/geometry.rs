//! The reflection vector `R`, the half-vector `H`, and the model's terms on their own.
//!
//! Every function here has a scalar form on [`glam::Vec3`] and a lane form on [`Vec3x`]; the scalar
//! form *is* the lane form at `T = f32`, so the two agree bit for bit.
//!
//! All directions point away from the surface: `L` toward the light, `V` toward the viewer, `N`
//! the outward normal.

use glam::Vec3;

use crate::lanes::{Exponent, Lane, Vec3x};

/// The lecture's reflection vector `R = 2 N (N·L) - L` (pages 15-16): `L` mirrored about `N`,
/// with `l` pointing **toward the light** and `n` a unit normal.
///
/// `R·N = L·N` and `|R| = |L|`; `R`, `L` and `N` are coplanar.
///
/// **Not glam's convention.** [`glam::Vec3::reflect`] takes the *incident* direction (pointing
/// at the surface), so `reflect(l, n) == (-l).reflect(n)` up to rounding.
///
/// ```
/// use glam::Vec3;
/// let l = Vec3::new(1.0, 1.0, 0.0).normalize();
/// let r = phong::reflect(l, Vec3::Y);
/// assert!((r - Vec3::new(-1.0, 1.0, 0.0).normalize()).length() < 1e-6);
/// assert!((r - (-l).reflect(Vec3::Y)).length() < 1e-6);
/// ```
#[inline]
#[must_use]
pub fn reflect(l: Vec3, n: Vec3) -> Vec3 {
    Vec3x::reflect(Vec3x::from(l), Vec3x::from(n)).into()
}

/// The half-vector `H = (L + V) / |L + V|` (lecture pages 13, 17), halfway between the unit
/// directions `l` (toward the light) and `v` (toward the viewer).
///
/// Where `L + V` vanishes (`v = -l`: the light straight behind the surface point as seen from
/// the viewer) there is no highlight direction and the result is `Vec3::ZERO`. Never NaN for
/// finite input, however large or small (the sum is rescaled before it is normalized).
///
/// ```
/// use glam::Vec3;
/// let h = phong::half_vector(Vec3::X, Vec3::Y);
/// assert!((h - Vec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-6);
/// assert_eq!(phong::half_vector(Vec3::X, -Vec3::X), Vec3::ZERO);
/// ```
#[inline]
#[must_use]
pub fn half_vector(l: Vec3, v: Vec3) -> Vec3 {
    Vec3x::half_vector(Vec3x::from(l), Vec3x::from(v)).into()
}

/// Lambert's cosine `max(N·L, 0)` (pages 9-10): the diffuse term is `I_l k_d max(N·L, 0)`.
/// The `max` keeps back-facing elements dark (the body is opaque, so self-occluding).
#[inline]
#[must_use]
pub fn lambert(n: Vec3, l: Vec3) -> f32 {
    Vec3x::lambert(Vec3x::from(n), Vec3x::from(l))
}

/// Phong's specular factor `max(R·V, 0)^n` (pages 12-14), with `r` from [`reflect`], `v` toward
/// the viewer and `n_exp` the shininess. Not gated: the aggregate model multiplies it by
/// `N·L > 0`. `0^0 = 1`. Uses `powf` (within 1 ulp).
#[inline]
#[must_use]
pub fn phong_specular(r: Vec3, v: Vec3, n_exp: f32) -> f32 {
    Vec3x::phong_specular(Vec3x::from(r), Vec3x::from(v), &Exponent::new(n_exp))
}

/// Blinn-Phong's specular factor `max(N·H, 0)^n` (pages 13-14, 17), with `h` from
/// [`half_vector`] and `n_exp` the shininess. Not gated: the aggregate model multiplies it by
/// `N·L > 0`. `0^0 = 1`. Uses `powf` (within 1 ulp).
#[inline]
#[must_use]
pub fn blinn_phong_specular(n: Vec3, h: Vec3, n_exp: f32) -> f32 {
    Vec3x::blinn_phong_specular(Vec3x::from(n), Vec3x::from(h), &Exponent::new(n_exp))
}

/// `v / |v|`, or `None` if `v` is zero or not finite. Rescales by the largest component first, so
/// neither tiny nor huge vectors lose their direction.
#[inline]
#[must_use]
pub(crate) fn normalize_robust(v: Vec3) -> Option<Vec3> {
    if !v.is_finite() || v == Vec3::ZERO {
        return None;
    }
    Some(Vec3x::normalize_robust(Vec3x::from(v)).into())
}

impl<T: Lane> Vec3x<T> {
    /// Lane-wise [`crate::reflect`]: `R = 2 N (N·L) - L`, `l` toward the light.
    #[inline(always)]
    #[must_use]
    pub fn reflect(l: Self, n: Self) -> Self {
        let k = n.dot(l);
        n.scale_add(k + k, -l)
    }

    /// Lane-wise [`crate::half_vector`]: `(L + V) / |L + V|`, zero where `L + V` vanishes.
    #[inline(always)]
    #[must_use]
    pub fn half_vector(l: Self, v: Self) -> Self {
        // Halving is exact (short of subnormals) and keeps the sum of huge vectors finite.
        let half = T::splat(0.5);
        Vec3x::normalize_robust(l.scale_add(half, v * half))
    }

    /// Lane-wise [`crate::lambert`]: `max(N·L, 0)`.
    #[inline(always)]
    #[must_use]
    pub fn lambert(n: Self, l: Self) -> T {
        n.dot(l).max(T::splat(0.0))
    }

    /// Lane-wise [`crate::phong_specular`]: `max(R·V, 0)^n` (`pow` of the lane type: see
    /// [`crate::pow`] for the SIMD bound).
    #[inline(always)]
    #[must_use]
    pub fn phong_specular(r: Self, v: Self, n: &Exponent) -> T {
        r.dot(v).max(T::splat(0.0)).pow(n)
    }

    /// Lane-wise [`crate::blinn_phong_specular`]: `max(N·H, 0)^n`.
    #[inline(always)]
    #[must_use]
    pub fn blinn_phong_specular(n: Self, h: Self, e: &Exponent) -> T {
        n.dot(h).max(T::splat(0.0)).pow(e)
    }

    /// `v / |v|` computed as `u / |u|` with `u = v / max(|vx|, |vy|, |vz|)`, so no length
    /// overflows or underflows: the unit direction for every finite nonzero lane, zero for a zero
    /// lane, NaN only where `v` has a NaN or infinite component.
    #[inline(always)]
    #[must_use]
    pub fn normalize_robust(self) -> Self {
        let zero = T::splat(0.0);
        let m = self
            .x
            .max(-self.x)
            .max(self.y.max(-self.y))
            .max(self.z.max(-self.z));
        let nonzero = m.gt(zero);
        let m = T::select(nonzero, m, T::splat(1.0));
        let u = Vec3x::new(self.x / m, self.y / m, self.z / m);
        let u = u.scale(T::splat(1.0) / u.length_squared().sqrt());
        Vec3x::select(nonzero, u, Vec3x::splat(Vec3::ZERO))
    }
}

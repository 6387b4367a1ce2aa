//! Normals under a transform: `n' = normalize(M⁻ᵀ n)` (lecture pages 21-23).

use glam::{Affine3A, DMat3, Mat3, Mat4, Vec3};

use super::error::Error;
use crate::lanes::{Lane, Vec3x};

/// The matrix that carries normals of a transformed object: a positive multiple of `M⁻ᵀ`.
///
/// If vertices move as `M v`, a normal `n` (with `nᵀ v = 0` for every tangent `v`) must move as
/// `M⁻ᵀ n` to stay perpendicular, since `(M⁻ᵀ n)ᵀ (M v) = nᵀ M⁻¹ M v = 0` (page 22). The lecture's
/// shear `M = [[1,1,0],[0,1,0],[0,0,1]]` maps the square's normals `(0,1)` and `(1,0)` to `(0,1)`
/// and `(1,-1)` (page 23); a plain `M n` would give `(1,1)` and `(1,0)`, which are not normals.
///
/// Stored as `sign(det M) · cof(M)`, the cofactor matrix, which equals `|det M| · M⁻ᵀ`: no
/// division, the same directions as `M⁻ᵀ`, mirrors (`det M < 0`) included. The cofactors are
/// computed in `f64` from the `f32` entries (the products are exact), scaled by a power of two
/// (exact in binary) so that the largest is in `[1, 2)`, and rounded once to `f32`, so very
/// large and very small matrices neither overflow nor lose precision.
/// [`NormalMatrix::transform`] normalizes, so the scale never shows.
///
/// Deterministic, like the rest of the reference: the `f64` part is plain products, sums and a
/// correctly rounded square root (glam's `DVec3::cross`, `dot` and `length`, no fused
/// multiply-add), and [`NormalMatrix::transform`] runs on [`Lane`] operations, never fused; so the
/// matrix, the singularity decision and every transformed normal have the same bits on every
/// target, for every lane type (`batch::transform_normals` included).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NormalMatrix {
    m: Mat3,
}

impl NormalMatrix {
    /// The normal matrix of `m`.
    ///
    /// # Errors
    /// [`Error::NonFiniteMatrix`] if an entry is NaN or infinite; [`Error::SingularMatrix`] if
    /// `det M` is zero or negligible against the product of the column lengths
    /// (`|det M| <= 2⁻²⁰ |m₀| |m₁| |m₂|`, Hadamard's bound, so the test does not depend on the
    /// matrix's scale; `2⁻²⁰` is 16 times the determinant's uncertainty from rounding the entries
    /// to `f32`), or if a column of the cofactor matrix is below `2⁻¹⁰⁰` of the largest (columns
    /// of `M` whose lengths span more than about `2¹⁰⁰`: `M⁻ᵀ` does not fit `f32`).
    pub fn from_mat3(m: Mat3) -> Result<NormalMatrix, Error> {
        if !m.is_finite() {
            return Err(Error::NonFiniteMatrix);
        }
        let largest = m.abs().to_cols_array().into_iter().fold(0.0_f32, f32::max);
        if largest == 0.0 {
            return Err(Error::SingularMatrix);
        }
        // In f64 as given: no scaling is needed there. An f32 entry is at most 2^128 and at
        // least 2^-149 in magnitude (or 0), so every product below (three entries at most: at
        // most 2^385, at least 2^-447) and every length is a normal f64, far from its range's
        // ends (2^±1022); scaling the entries by a power of two would scale each of them
        // exactly, and the power of two that brings the cofactors into [1, 2) below removes it
        // again: the same bits. (Mutation testing found the scaling that was here redundant.)
        let d = m.as_dmat3();
        // cof(M) = det(M) M^-T: column i of the cofactor matrix is the cross product of the
        // other two columns of M.
        let cof = DMat3::from_cols(
            d.y_axis.cross(d.z_axis),
            d.z_axis.cross(d.x_axis),
            d.x_axis.cross(d.y_axis),
        );
        let det = d.x_axis.dot(cof.x_axis);
        let hadamard = d.x_axis.length() * d.y_axis.length() * d.z_axis.length();
        // NaN-safe: a NaN determinant is no more a valid one than a zero one.
        let regular = det.abs() > hadamard * SINGULAR;
        if !regular {
            return Err(Error::SingularMatrix);
        }
        let signed = if det < 0.0 { -cof } else { cof };
        // Scale the cofactors too, by the power of two that brings the largest into [1, 2), so
        // that f32 holds every column to full precision. A column below 2⁻¹⁰⁰ of that would
        // be stored with lost bits (or as zero): such a matrix, whose columns' lengths span
        // more than about 2¹⁰⁰, is singular as far as f32 goes.
        let cols = [signed.x_axis, signed.y_axis, signed.z_axis];
        let col_max = cols.map(|c| c.abs().max_element());
        let largest = col_max.into_iter().fold(0.0_f64, f64::max);
        let e = ((largest.to_bits() >> 52) & 0x7ff) as i64 - 1023;
        let scale = f64::from_bits(((1023 - e) as u64) << 52);
        if col_max
            .iter()
            .any(|&c| c.is_nan() || c * scale < TINY_COLUMN)
        {
            return Err(Error::SingularMatrix);
        }
        let m = (signed * scale).as_mat3();
        if !m.is_finite() {
            return Err(Error::NonFiniteMatrix);
        }
        Ok(NormalMatrix { m })
    }

    /// The normal matrix of an affine transform's linear part.
    ///
    /// # Errors
    /// As [`NormalMatrix::from_mat3`].
    pub fn from_affine3(a: Affine3A) -> Result<NormalMatrix, Error> {
        Self::from_mat3(Mat3::from(a.matrix3))
    }

    /// The normal matrix of the upper-left 3x3 of `m` (translation and projection ignored).
    ///
    /// # Errors
    /// As [`NormalMatrix::from_mat3`].
    pub fn from_mat4(m: Mat4) -> Result<NormalMatrix, Error> {
        Self::from_mat3(Mat3::from_mat4(m))
    }

    /// The matrix applied to normals: `2ᵏ · sign(det M) · cof(M)` for the power of two that puts
    /// its largest entry in `[1, 2)` (see the type's docs), a positive multiple of `M⁻ᵀ`.
    #[inline]
    #[must_use]
    pub fn matrix(&self) -> Mat3 {
        self.m
    }

    /// The transformed unit normal `normalize(M⁻ᵀ n)`; `Vec3::ZERO` for `n = 0`. Any finite `n`
    /// works (the product is rescaled before it is normalized); `n` need not be unit length.
    #[inline]
    #[must_use]
    pub fn transform(&self, n: Vec3) -> Vec3 {
        self.transform_lanes(Vec3x::from(n)).into()
    }

    /// [`NormalMatrix::transform`] for every lane: the code the scalar form and
    /// [`crate::batch::transform_normals`] share.
    #[inline(always)]
    #[must_use]
    pub fn transform_lanes<T: Lane>(&self, n: Vec3x<T>) -> Vec3x<T> {
        // Three calls, not a closure: a closure is compiled without the dispatched kernel's
        // instruction set (`lanes::run`; `batch::transform_normals` runs this there).
        let (cx, cy, cz) = (
            Vec3x::<T>::splat(self.m.x_axis),
            Vec3x::<T>::splat(self.m.y_axis),
            Vec3x::<T>::splat(self.m.z_axis),
        );
        let v = cz.scale_add(n.z, cy.scale_add(n.y, cx * n.x));
        v.normalize_robust()
    }
}

/// `2⁻¹⁰⁰`: a cofactor column below this fraction of the largest counts as lost.
const TINY_COLUMN: f64 = 7.888_609_052_210_118e-31;

/// `2⁻²⁰`: below this fraction of Hadamard's bound a determinant counts as zero.
const SINGULAR: f64 = 1.0 / 1_048_576.0;

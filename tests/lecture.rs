//! The lecture's worked examples and the geometric facts it states (pages 15-23).

use approx::assert_relative_eq;
use glam::{Affine3A, Mat3, Mat4, Quat, Vec3};
use phong::strategies::unit_vector;
use phong::{
    Attenuation, Error, NormalMatrix, blinn_phong_specular, half_vector, lambert, phong_specular,
    reflect,
};
use proptest::prelude::*;

/// The shear of pages 21-23: `M = [[1,1,0],[0,1,0],[0,0,1]]` (rows), i.e. `(x, y, z) -> (x + y, y, z)`.
fn shear() -> Mat3 {
    Mat3::from_cols(Vec3::X, Vec3::new(1.0, 1.0, 0.0), Vec3::Z)
}

#[test]
fn shear_inverse_transpose_is_the_lectures_matrix() {
    // Page 23: M^-T = [[1,0,0],[-1,1,0],[0,0,1]] (rows). det M = 1, so cof(M) = M^-T exactly.
    let m = NormalMatrix::from_mat3(shear()).unwrap();
    let expected = Mat3::from_cols(Vec3::new(1.0, -1.0, 0.0), Vec3::Y, Vec3::Z);
    assert_eq!(m.matrix(), expected);
    assert_eq!(m.matrix(), shear().inverse().transpose());
}

#[test]
fn shear_maps_the_square_normals_as_on_page_23() {
    let m = NormalMatrix::from_mat3(shear()).unwrap();
    // (0,1) -> (0,1) and (1,0) -> (1,-1), which normalized is (1,-1)/√2.
    assert_eq!(m.transform(Vec3::Y), Vec3::Y);
    let n = m.transform(Vec3::X);
    assert_relative_eq!(n, Vec3::new(1.0, -1.0, 0.0).normalize(), epsilon = 1e-7);
    // "If we apply M, we get (1,1) and (1,0)!": M n is not a normal of the sheared square, whose
    // edges are M(1,0) = (1,0) and M(0,1) = (1,1); M^-T n is.
    let edge_bottom = shear() * Vec3::X;
    let edge_left = shear() * Vec3::Y;
    assert_eq!(shear() * Vec3::Y, Vec3::new(1.0, 1.0, 0.0));
    assert!((shear() * Vec3::Y).dot(edge_bottom).abs() > 0.5);
    assert_eq!(m.transform(Vec3::Y).dot(edge_bottom), 0.0);
    assert_relative_eq!(n.dot(edge_left), 0.0, epsilon = 1e-7);
    // The length change the lecture warns about: M^-T (1,0) = (1,-1) has length √2.
    assert_relative_eq!((m.matrix() * Vec3::X).length(), 2f32.sqrt());
}

/// An invertible matrix with a condition number below about 100 (entries in [-2, 2],
/// determinant away from 0).
fn invertible() -> impl Strategy<Value = Mat3> {
    proptest::array::uniform9(-2.0f32..2.0)
        .prop_map(|a| Mat3::from_cols_array(&a))
        .prop_filter("well conditioned", |m| {
            let c = m.x_axis.length() * m.y_axis.length() * m.z_axis.length();
            m.determinant().abs() > 0.05 * c
        })
}

/// `normalize(M⁻ᵀ n)` in `f64` for the `f32` matrix and normal the crate was given.
fn exact_normal(m: Mat3, n: Vec3) -> glam::DVec3 {
    (m.as_dmat3().inverse().transpose() * n.as_dvec3()).normalize()
}

/// An upper bound on `|NormalMatrix::from_mat3(m).transform(n) - exact_normal(m, n)|`, from the
/// steps the crate takes: the cofactors `C` are exact in `f64` and rounded once to `f32`
/// (`ε/2` relative each); `C n` sums three products per component without fusing (each
/// component within `2ε Σⱼ |Cᵢⱼ nⱼ|`); normalizing adds a few `ε`. Relative to `|C n|`, which
/// cancellation can make much smaller than `|C| |n|` (the matrix's conditioning), that is at most
/// `3ε ‖|C| |n|‖ / ‖C n‖ + 4ε`; the tests allow twice that, so a fixed tolerance does not fail
/// on the rare ill-conditioned draw (a CI run found 2.1e-6 between two normals a fixed 2e-6
/// had to cover).
fn transform_bound(m: Mat3, n: Vec3) -> f64 {
    let c = m.as_dmat3().inverse().transpose() * m.as_dmat3().determinant();
    let nd = n.as_dvec3();
    let abs = glam::DMat3::from_cols(c.x_axis.abs(), c.y_axis.abs(), c.z_axis.abs());
    let eps = f64::from(f32::EPSILON);
    2.0 * (3.0 * eps * (abs * nd.abs()).length() / (c * nd).length() + 4.0 * eps)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// Page 15: R is L mirrored about N: R·N = L·N, |R| = |L|, and R lies in the plane of L and N.
    #[test]
    fn reflection_mirrors_l_about_n(l in unit_vector(), n in unit_vector(), s in phong::strategies::float_in(0.1f32..10.0)) {
        let l = l * s;
        let r = reflect(l, n);
        assert_relative_eq!(r.dot(n), l.dot(n), epsilon = 4e-6 * s);
        assert_relative_eq!(r.length(), l.length(), max_relative = 4e-6);
        assert_relative_eq!(r.dot(l.cross(n)), 0.0, epsilon = 4e-6 * s * s);
        // The lecture's derivation: R = L_par - L_perp.
        let par = n * l.dot(n);
        assert_relative_eq!(r, par - (l - par), epsilon = 4e-6 * s);
    }

    /// glam's reflect takes the incident direction: reflect(l, n) == (-l).reflect(n).
    #[test]
    fn glam_reflect_is_the_documented_conversion(l in unit_vector(), n in unit_vector()) {
        assert_relative_eq!(reflect(l, n), (-l).reflect(n), epsilon = 4e-7);
    }

    /// Page 17: H is halfway between L and V: unit length, equal angles to both, in their plane.
    #[test]
    fn half_vector_bisects(l in unit_vector(), v in unit_vector()) {
        prop_assume!((l + v).length() > 1e-3);
        let h = half_vector(l, v);
        assert_relative_eq!(h.length(), 1.0, max_relative = 4e-7);
        // The inputs are unit only to an ulp, and each dot rounds: a few ulps, more as L + V shrinks.
        let tol = 1e-6 * (1.0 + 1.0 / (l + v).length());
        assert_relative_eq!(h.dot(l), h.dot(v), epsilon = tol);
        assert_relative_eq!(h.dot(l.cross(v)), 0.0, epsilon = tol);
        let exact = (l.as_dvec3() + v.as_dvec3()).normalize();
        prop_assert!((h.as_dvec3() - exact).length() < f64::from(tol));
    }

    /// Pages 9-14: the terms on their own, against `f64` written from the formulas: Lambert's
    /// `max(N·L, 0)`, Phong's `max(R·V, 0)^n` and Blinn-Phong's `max(N·H, 0)^n`. Within
    /// `2⁻²⁰` absolute of the cosine (a dot of unit vectors, each rounded to an ulp), as `x^n`
    /// moves it, and `powf`'s ulp.
    #[test]
    fn the_terms_on_their_own_are_the_lectures(
        n in unit_vector(), l in unit_vector(), v in unit_vector(),
        e in prop_oneof![Just(0.0f32), Just(1.0), 0.0f32..256.0],
    ) {
        let (nd, ld, vd) = (n.as_dvec3(), l.as_dvec3(), v.as_dvec3());
        let cos_tol = 2f64.powi(-20);
        let check = |got: f32, cos: f64, what: &str| -> Result<(), TestCaseError> {
            let e = f64::from(e);
            let want = cos.max(0.0).powf(e);
            // How far `x^n` moves when `x` moves by `cos_tol`: at most `cos_tol^n` for
            // `n <= 1` (where the slope is unbounded at 0), else `n x^(n-1) cos_tol`.
            let moved = if e == 0.0 {
                0.0
            } else if e <= 1.0 {
                cos_tol.powf(e)
            } else {
                e * (cos.abs() + cos_tol).min(1.0).powf(e - 1.0) * cos_tol
            };
            let tol = moved + 2f64.powi(-22) * want + 1e-30;
            prop_assert!((f64::from(got) - want).abs() <= tol, "{what}: {got} vs {want} (cos {cos}, n = {e})");
            Ok(())
        };
        let diffuse = f64::from(lambert(n, l));
        let want = nd.dot(ld).max(0.0);
        prop_assert!((diffuse - want).abs() <= cos_tol, "lambert: {diffuse} vs {want}");
        // R and H as given (`reflect` and `half_vector` have their own tests above).
        let r = reflect(l, n);
        check(phong_specular(r, v, e), r.as_dvec3().dot(vd), "phong")?;
        let h = half_vector(l, v);
        check(blinn_phong_specular(n, h, e), nd.dot(h.as_dvec3()), "blinn-phong")?;
    }

    /// H is never NaN for finite input, whatever its size, and zero where L + V = 0.
    #[test]
    fn half_vector_is_never_nan(l in proptest::array::uniform3(proptest::num::f32::NORMAL | proptest::num::f32::SUBNORMAL | proptest::num::f32::ZERO),
                                v in proptest::array::uniform3(proptest::num::f32::NORMAL | proptest::num::f32::ZERO)) {
        let (l, v) = (Vec3::from_array(l), Vec3::from_array(v));
        let h = half_vector(l, v);
        prop_assert!(h.is_finite());
        prop_assert!(h == Vec3::ZERO || (h.length() - 1.0).abs() < 1e-6, "{h}");
        prop_assert_eq!(half_vector(l, -l), Vec3::ZERO);
    }

    /// Page 18: f_att never exceeds 1, falls with distance, and equals 1/(c1 + c2 d + c3 d²)
    /// wherever that is at most 1.
    #[test]
    fn attenuation_is_clamped_monotone_and_exact(
        c1 in 0.0f32..4.0, c2 in 0.0f32..4.0, c3 in 0.0f32..4.0,
        d0 in 0.0f32..100.0, dd in 0.0f32..100.0,
    ) {
        prop_assume!(c1 + c2 + c3 > 0.0);
        let a = Attenuation::new(c1, c2, c3).unwrap();
        let (f0, f1) = (a.factor(d0), a.factor(d0 + dd));
        prop_assert!((0.0..=1.0).contains(&f0));
        prop_assert!(f1 <= f0);
        let (c1, c2, c3, d) = (f64::from(c1), f64::from(c2), f64::from(c3), f64::from(d0));
        let exact = 1.0 / (c1 + c2 * d + c3 * d * d);
        if exact <= 1.0 {
            assert_relative_eq!(f64::from(f0), exact, max_relative = 4.0 * f64::from(f32::EPSILON));
        } else {
            prop_assert_eq!(f0, 1.0);
        }
        // GL's form is the same without the clamp.
        let u = Attenuation::unclamped(c1 as f32, c2 as f32, c3 as f32).unwrap();
        assert_relative_eq!(f64::from(u.factor(d0)), exact.min(f64::from(f32::MAX)),
            max_relative = 4.0 * f64::from(f32::EPSILON));
    }

    /// Normals stay perpendicular to transformed tangents: (M t)·transform(n) = 0 when t ⊥ n.
    #[test]
    fn normal_matrix_keeps_normals_perpendicular(m in invertible(), n in unit_vector(), t in unit_vector()) {
        // The tangent: t's part perpendicular to n, in f64 and only where it is not nearly
        // parallel to n (in f32, t - n (t·n) cancels and is perpendicular to n only up to
        // about 2^-24 / |t - n (t·n)|).
        let (td, nd) = (t.as_dvec3(), n.as_dvec3());
        let perp = td - nd * td.dot(nd);
        prop_assume!(perp.length() > 0.1);
        let t = perp.normalize().as_vec3();
        let nm = NormalMatrix::from_mat3(m).unwrap();
        let n2 = nm.transform(n);
        let t2 = m * t;
        assert_relative_eq!(n2.length(), 1.0, max_relative = 4e-7);
        // Against M^-T in f64.
        let md = m.as_dmat3();
        let exact = exact_normal(m, n);
        let bound = transform_bound(m, n);
        prop_assert!((n2.as_dvec3() - exact).length() <= bound);
        // (M t)·n' in f64 for these f32 inputs: `t` rounded to f32 is perpendicular to `n`
        // only to about 2^-24 / |t - n (t·n)|, which M^-T can scale up (a CI run found
        // (M t)·n' = 3.8e-6 with |M t| = 0.21, the exact value for its inputs 3.1e-6). The
        // tolerance: n' off by at most `bound` (above) times |M t|, and M t's own rounding
        // (a few ulps of ‖M‖_F |t|).
        let want = (md * t.as_dvec3()).dot(exact);
        let frob = (m.x_axis.length_squared() + m.y_axis.length_squared()
            + m.z_axis.length_squared()).sqrt();
        let tol = bound * f64::from(t2.length()) + 8.0 * f64::from(f32::EPSILON * frob);
        assert_relative_eq!(f64::from(t2.dot(n2)), want, epsilon = tol);
    }

    /// Rotations are their own inverse transpose: the normal matrix is the rotation.
    #[test]
    fn normal_matrix_is_the_identity_on_rotations(axis in unit_vector(), angle in -7.0f32..7.0, n in unit_vector()) {
        let r = Mat3::from_quat(Quat::from_axis_angle(axis, angle));
        let nm = NormalMatrix::from_mat3(r).unwrap();
        assert_relative_eq!(nm.transform(n), r * n, epsilon = 1e-6);
    }

    /// Uniform scale changes lengths, not normals; the point reflection `-s M` turns them around
    /// with the geometry (`M⁻ᵀ` does, so `sign(det) cof` must too). A power-of-two scale is exact
    /// in `f32` and the stored matrix is rescaled by a power of two, so the normals are the same
    /// bits; any other scale rounds `s M`'s entries, so each result is checked against its own
    /// matrix's exact normal (the rounded inputs' normals differ by up to the conditioning
    /// times `ε`, which a fixed tolerance between the two results cannot cover).
    #[test]
    fn normal_matrix_ignores_uniform_scale(m in invertible(), k in -40i32..40, s in prop_oneof![phong::strategies::float_in(1e-6f32..1e-3), phong::strategies::float_in(0.1f32..10.0), phong::strategies::float_in(1e3f32..1e6)], n in unit_vector()) {
        let a = NormalMatrix::from_mat3(m).unwrap().transform(n);
        let p = 2f32.powi(k);
        prop_assert_eq!(NormalMatrix::from_mat3(m * p).unwrap().transform(n), a);
        prop_assert_eq!(NormalMatrix::from_mat3(m * -p).unwrap().transform(n), -a);
        prop_assert!((a.as_dvec3() - exact_normal(m, n)).length() <= transform_bound(m, n));
        for ms in [m * s, m * -s] {
            let b = NormalMatrix::from_mat3(ms).unwrap().transform(n);
            prop_assert!((b.as_dvec3() - exact_normal(ms, n)).length() <= transform_bound(ms, n));
            // And the sign follows the geometry: -s M turns the normal around.
            prop_assert!(b.dot(a) * ms.determinant().signum() * m.determinant().signum() > 0.9);
        }
    }
}

#[test]
fn normal_matrix_handles_mirrors_affine_and_mat4() {
    let mirror = Mat3::from_diagonal(Vec3::new(-1.0, 1.0, 1.0));
    let m = NormalMatrix::from_mat3(mirror).unwrap();
    // A mirrored surface's outward normal is mirrored too (not flipped by the sign of det).
    assert_eq!(m.transform(Vec3::X), -Vec3::X);
    assert_eq!(m.transform(Vec3::Y), Vec3::Y);
    let a = Affine3A::from_scale_rotation_translation(
        Vec3::new(2.0, 0.5, 1.0),
        Quat::from_rotation_z(0.3),
        Vec3::new(5.0, 6.0, 7.0),
    );
    let from_affine = NormalMatrix::from_affine3(a).unwrap();
    let from_mat4 = NormalMatrix::from_mat4(Mat4::from(a)).unwrap();
    let from_mat3 = NormalMatrix::from_mat3(Mat3::from(a.matrix3)).unwrap();
    assert_eq!(from_affine, from_mat3);
    assert_eq!(from_mat4, from_mat3);
    let n = Vec3::new(0.3, -0.4, 0.5).normalize();
    let exact = exact_normal(Mat3::from(a.matrix3), n);
    assert!((from_affine.transform(n).as_dvec3() - exact).length() < 1e-6);
    assert_eq!(from_affine.transform(Vec3::ZERO), Vec3::ZERO);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    /// `matrix()` is `2ᵏ |det M| M⁻ᵀ` (`sign(det M) cof M`) with its largest entry in `[1, 2)`,
    /// for matrices of any scale: against `f64` through glam's inverse (an independent route to
    /// the cofactors), within the one rounding to `f32` (`2⁻²⁴` relative to `[1, 2)`: `2⁻²³`).
    #[test]
    fn normal_matrix_is_the_scaled_inverse_transpose(m in invertible(), k in -120i32..120) {
        let m = m * 2f32.powi(k);
        prop_assume!(m.is_finite() && m.to_cols_array().iter().all(|x| *x == 0.0 || x.is_normal()));
        let got = NormalMatrix::from_mat3(m).unwrap().matrix();
        let largest = got.abs().to_cols_array().into_iter().fold(0.0f32, f32::max);
        prop_assert!((1.0..2.0).contains(&largest), "largest entry {largest}");
        let d = m.as_dmat3();
        let exact = d.inverse().transpose() * d.determinant().abs();
        let top = exact.abs().to_cols_array().into_iter().fold(0.0f64, f64::max);
        let exact = exact * 2f64.powi(-(top.log2().floor() as i32));
        for (g, e) in got.to_cols_array().iter().zip(exact.to_cols_array()) {
            // glam's f64 inverse rounds too (the condition number is below about 100).
            prop_assert!((f64::from(*g) - e).abs() <= 2f64.powi(-23) + 1e-12, "{got} vs {exact}");
        }
    }
}

/// A cofactor column below `2⁻¹⁰⁰` of the largest makes the matrix singular (its `f32` would
/// lose bits); one at exactly `2⁻¹⁰⁰`, or above, does not: `diag(1, 1, 2⁻ʲ)` has the cofactor
/// columns `2⁻ʲ`, `2⁻ʲ` and `1`, and a determinant at Hadamard's bound. At several scales, so
/// the fraction is taken of the largest column, whatever its size.
#[test]
fn normal_matrix_rejects_lost_cofactor_columns() {
    for k in [-40, -3, 0, 3, 40] {
        let s = 2f32.powi(k);
        for j in [99, 100, 101, 110] {
            let m = Mat3::from_diagonal(Vec3::new(s, s, s * 2f32.powi(-j)));
            let r = NormalMatrix::from_mat3(m);
            if j <= 100 {
                let nm = r.unwrap_or_else(|e| panic!("2^{k} diag(1, 1, 2^-{j}): {e}"));
                assert_eq!(nm.transform(Vec3::Z), Vec3::Z);
            } else {
                assert_eq!(r, Err(Error::SingularMatrix), "2^{k} diag(1, 1, 2^-{j})");
            }
        }
    }
}

#[test]
fn normal_matrix_rejects_singular_and_non_finite() {
    let singular = [
        Mat3::ZERO,
        Mat3::from_cols(Vec3::X, Vec3::X, Vec3::Z),
        Mat3::from_cols(Vec3::X, Vec3::Y, Vec3::ZERO),
        // Columns dependent up to rounding: det/Hadamard ~ 1e-8.
        Mat3::from_cols(Vec3::X, Vec3::new(1.0, 1e-8, 0.0), Vec3::Z),
    ];
    for m in singular {
        assert_eq!(
            NormalMatrix::from_mat3(m),
            Err(Error::SingularMatrix),
            "{m}"
        );
    }
    for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        let m = Mat3::from_cols(Vec3::new(bad, 0.0, 0.0), Vec3::Y, Vec3::Z);
        assert_eq!(NormalMatrix::from_mat3(m), Err(Error::NonFiniteMatrix));
    }
    // Badly scaled but regular matrices are fine.
    for m in [
        Mat3::from_diagonal(Vec3::new(1e-30, 1e-30, 1e-30)),
        Mat3::from_diagonal(Vec3::new(1e30, 1e30, 1e30)),
        Mat3::from_diagonal(Vec3::new(1e-6, 1.0, 1e6)),
        Mat3::from_cols(Vec3::X, Vec3::new(1e5, 1.0, 0.0), Vec3::Z),
    ] {
        let nm = NormalMatrix::from_mat3(m).unwrap();
        let n = nm.transform(Vec3::new(1.0, 2.0, 3.0).normalize());
        assert!(n.is_finite() && (n.length() - 1.0).abs() < 1e-6, "{m}: {n}");
    }
}

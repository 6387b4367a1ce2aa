//! The `normal_matrix` target: a matrix of every shape decoded from the fuzzer's bytes, and
//! `NormalMatrix`'s constructors, its stored cofactors and every form of its transform checked
//! against an `f64` cofactor matrix computed here ([`check_normal_matrix`] lists the
//! properties and derives the tolerance).

use std::vec::Vec;

use phong::batch;
use phong::glam::{Affine3A, DMat3, DVec3, Mat3, Mat4, Vec3};
use phong::wide::{f32x4, f32x8, f32x16};
use phong::{Error, Lane, NormalMatrix, Vec3x};
use phong_reference::U;
use phong_reference::fixtures::soa;

use super::read::{Reader, direction, exp2_neg, normal, scalar, vec3_with};
use super::same3;

/// The smallest `f32` subnormal, `2^-149`.
const DENORM: f64 = 1.401_298_464_324_817e-45;

/// A matrix of every shape: grid entries, near-singular ones (a column close to the plane of
/// the other two, at distances around the crate's `2^-20` threshold), columns of very unequal
/// lengths, specials, raw bits; then sometimes scaled by a power of two.
fn mat3_of(r: &mut Reader) -> Mat3 {
    let grid = |r: &mut Reader| vec3_with(r, |r| f32::from(r.i8()) / 16.0);
    let m = match r.u8() {
        0..=99 => Mat3::from_cols(grid(r), grid(r), grid(r)),
        100..=159 => {
            let (a, b) = (grid(r), grid(r));
            let (s, t) = (f32::from(r.i8()) / 16.0, f32::from(r.i8()) / 16.0);
            let e = exp2_neg(u32::from(r.u8() % 40));
            Mat3::from_cols(a, b, a * s + b * t + grid(r) * e)
        }
        160..=199 => {
            let k = |r: &mut Reader| f32::powi(2.0, i32::from(r.i8()) % 60);
            let (a, b, c) = (grid(r) * k(r), grid(r) * k(r), grid(r) * k(r));
            Mat3::from_cols(a, b, c)
        }
        200..=229 => Mat3::from_cols_array(&core::array::from_fn(|_| scalar(r, 1.0))),
        _ => Mat3::from_cols_array(&core::array::from_fn(|_| r.raw())),
    };
    match r.u8() {
        0..=191 => m,
        b => {
            let s = 2f64.powi(i32::from(b % 64) * 4 - 128);
            Mat3::from_cols_array(&m.to_cols_array().map(|x| (f64::from(x) * s) as f32))
        }
    }
}

/// Fuzz entry point: decodes a matrix, normals and a scale, and checks `NormalMatrix` on them
/// ([`check_normal_matrix`]).
pub fn check(data: &[u8]) {
    let r = &mut Reader::new(data);
    let m = mat3_of(r);
    let count = 1 + usize::from(r.u8() % 6);
    let mut normals: Vec<Vec3> = (0..count).map(|_| normal(r)).collect();
    normals.extend([Vec3::X, Vec3::Y, Vec3::Z, Vec3::ONE]);
    let extra_tangent = direction(r);
    let shift = i32::from(r.i8());
    let mismatch = r.u8();
    check_normal_matrix(m, &normals, extra_tangent, shift, mismatch);
}

/// `m`'s entries scaled by `2^-e` with `2^e <= largest < 2^(e+1)` (as the crate scales), and
/// its signed cofactor matrix `sign(det) cof` (a positive multiple of `m⁻ᵀ`), `det`, and
/// Hadamard's bound, in `f64`.
fn reference_cofactors(m: Mat3) -> Option<(DMat3, DMat3, f64, f64)> {
    let largest = m.abs().to_cols_array().into_iter().fold(0.0f32, f32::max);
    if largest == 0.0 {
        return None;
    }
    // The exponent of `largest` from its bits, as the crate takes it (-127 for subnormals).
    let e = (largest.to_bits() >> 23) as i32 - 127;
    let d = m.as_dmat3() * 2f64.powi(-e);
    let (a, b, c) = (d.x_axis, d.y_axis, d.z_axis);
    // det by the rule of Sarrus, independently of the crate's cross products.
    let det = a.x * (b.y * c.z - c.y * b.z) - b.x * (a.y * c.z - c.y * a.z)
        + c.x * (a.y * b.z - b.y * a.z);
    let cof = DMat3::from_cols(b.cross(c), c.cross(a), a.cross(b));
    let signed = if det < 0.0 { -cof } else { cof };
    // ... scaled again by the power of two that puts the largest cofactor in [1, 2).
    let largest = signed
        .abs()
        .to_cols_array()
        .into_iter()
        .fold(0.0f64, f64::max);
    // (From the exponent bits: `log2().floor()` rounds up to the next power for a `largest`
    // just below one, fuzz/corpus/normal_matrix/log2-rounds-up.)
    let e2 = ((largest.to_bits() >> 52) & 0x7ff) as i32 - 1023;
    let signed = if largest > 0.0 {
        signed * 2f64.powi(-e2)
    } else {
        signed
    };
    Some((d, signed, det, a.length() * b.length() * c.length()))
}

/// The smallest of the largest entries of the (scaled) cofactor columns: below `2^-100` the
/// crate calls the matrix singular (its inverse transpose does not fit `f32`).
fn smallest_column(c: DMat3) -> f64 {
    [c.x_axis, c.y_axis, c.z_axis]
        .map(|col| col.abs().max_element())
        .into_iter()
        .fold(f64::INFINITY, f64::min)
}

/// The normal-matrix properties:
///
/// - `from_mat3` is `Err(NonFiniteMatrix)` for a non-finite entry; otherwise `Ok` when
///   `|det M| > 2^-20 |m₀||m₁||m₂|` and `Err(SingularMatrix)` when it is below (either within a
///   relative `10^-9` of the threshold, where our `f64` determinant may round differently);
///   `from_mat4`, `from_affine3` agree.
/// - The stored matrix is `sign(det) cof(2^-e M)` rounded once to `f32`: within
///   `(2^-24 + 2^-51) |c| + 2^-149` of our `f64` cofactors, entry by entry.
/// - `transform(0) = 0`; for every finite `n`, `transform(n)` is finite, and (see below) unit
///   length within `1e-5`, perpendicular to `M t` for tangents `t ⊥ n`, and pointing the way
///   `M⁻ᵀ n` does.
/// - Exact power-of-two scaling of `M` or `n` changes nothing (bit for bit) where no
///   intermediate leaves the normal range.
/// - `transform_lanes` for every lane type and `batch::transform_normals` are bit-identical to
///   `transform`; `transform_normals` rejects mismatched slices and writes nothing.
///
/// **The tolerance.** Computing `v = C̃ n` in `f32` from the stored `C̃` (within `u |C|`
/// of `C = sign(det) cof M'`, `u = 2^-24`) errs, per component, by at most
/// `e_i = 4.01 u Σ_j |C_ij| |n_j| + 4·2^-149` (the stored rounding, plus three products and two
/// sums, `γ₃`; the last term for subnormal products). `(M t)·(C n) = |det| t·n = 0` exactly, so
/// `|(M t)·v| <= |M t| |e|`, and after normalizing,
/// `|(M t)·transform(n)| / |M t| <= |e| / (|C n| - |e|) + 8u` (`8u` for the normalization).
/// The check allows twice that. This is the conditioning of `n ↦ M⁻ᵀ n` at this `n`,
/// `Σ_j |C_ij||n_j| / |C n|`: the crate's `|det M| > 2^-20 Π|mᵢ|` admits matrices where it is
/// about `2^20`, so no tolerance fixed in advance could be both safe and useful (a column
/// `2^-20` out of the plane of the other two, `n` along that plane's normal: `|e|/|C n|` is
/// about `4u · 2^20 = 2^-2`). Where `|e| >= |C n| / 2` the direction is mostly rounding noise,
/// and only finiteness and unit length (or zero, where `|e| >= |C n|`) are checked.
pub fn check_normal_matrix(m: Mat3, normals: &[Vec3], extra: Vec3, shift: i32, mismatch: u8) {
    let res = NormalMatrix::from_mat3(m);
    assert_eq!(
        NormalMatrix::from_mat4(Mat4::from_mat3(m)),
        res,
        "from_mat4"
    );
    assert_eq!(
        NormalMatrix::from_affine3(Affine3A::from_mat3(m)),
        res,
        "from_affine3"
    );
    if !m.is_finite() {
        assert_eq!(res, Err(Error::NonFiniteMatrix), "{m:?}");
        return;
    }
    let Some((d, c, det, hadamard)) = reference_cofactors(m) else {
        assert_eq!(res, Err(Error::SingularMatrix), "zero matrix");
        return;
    };
    let threshold = hadamard / 1_048_576.0;
    let column = smallest_column(c) / 2f64.powi(-100);
    if det.abs() > threshold * (1.0 + 1e-9) && column < 1.0 - 1e-9 {
        assert_eq!(
            res,
            Err(Error::SingularMatrix),
            "{m:?}: a cofactor column is {column:e} of 2^-100 of the largest"
        );
    } else if det.abs() > threshold * (1.0 + 1e-9) && column > 1.0 + 1e-9 {
        assert!(
            res.is_ok(),
            "{m:?}: |det| {det:e} > 2^-20 H = {threshold:e}, got {res:?}"
        );
    } else if det.abs() < threshold * (1.0 - 1e-9) {
        assert_eq!(
            res,
            Err(Error::SingularMatrix),
            "{m:?}: |det| {det:e} < {threshold:e}"
        );
    } else {
        assert!(matches!(res, Ok(_) | Err(Error::SingularMatrix)), "{res:?}");
    }
    let Ok(nm) = res else { return };
    // Accepted: every cofactor column keeps its precision in f32.
    assert!(
        smallest_column(c) >= 2f64.powi(-101),
        "{m:?}: accepted with a lost column"
    );

    // The stored matrix: the signed cofactors, rounded once.
    let stored = nm.matrix();
    assert!(stored.is_finite(), "{m:?}: {stored:?}");
    let (sa, ca) = (stored.to_cols_array(), c.to_cols_array());
    for k in 0..9 {
        // (Fixed: fuzz/corpus/normal_matrix/cofactor-underflow, where columns of lengths
        // 1 : 1e-16 : 1e-32 stored cofactors as subnormals or 0; the cofactors are now scaled
        // to [1, 2) and matrices that would lose a column are rejected. Entries far below
        // their column's largest may still be subnormal: they are negligible.)
        let err = (f64::from(sa[k]) - ca[k]).abs();
        assert!(
            err <= (U + 1.0 / 2f64.powi(51)) * ca[k].abs() + DENORM,
            "{m:?}: stored cofactor {k} is {}, want {} (f64)",
            sa[k],
            ca[k]
        );
    }

    // Scaling M by 2^k changes nothing, where every entry stays normal (or zero).
    let k = shift % 40;
    let scaled = Mat3::from_cols_array(&m.to_cols_array().map(|x| x * f32::powi(2.0, k)));
    let normal_or_zero = |a: [f32; 9]| a.iter().all(|x| *x == 0.0 || x.is_normal());
    let exact = m
        .to_cols_array()
        .iter()
        .zip(scaled.to_cols_array())
        .all(|(&x, y)| f64::from(y) == f64::from(x) * 2f64.powi(k));
    if exact && normal_or_zero(m.to_cols_array()) && normal_or_zero(scaled.to_cols_array()) {
        assert_eq!(
            NormalMatrix::from_mat3(scaled),
            res,
            "{m:?} scaled by 2^{k}"
        );
    }

    assert_eq!(nm.transform(Vec3::ZERO), Vec3::ZERO, "transform(0)");
    for &n in normals {
        check_transform(&nm, d, c, n, extra, shift);
    }

    // Lanes and the batch form: bit-identical to `transform`.
    let ts: Vec<Vec3> = normals.iter().map(|&n| nm.transform(n)).collect();
    lanes_match::<f32x4>(&nm, normals, &ts);
    lanes_match::<f32x8>(&nm, normals, &ts);
    lanes_match::<f32x16>(&nm, normals, &ts);
    let mut soa: [Vec<f32>; 3] = core::array::from_fn(|c| normals.iter().map(|n| n[c]).collect());
    let [x, y, z] = &mut soa;
    batch::transform_normals(&nm, [x, y, z]).expect("equal lengths");
    for (i, t) in ts.iter().enumerate() {
        assert!(same3(soa::at(&soa, i), *t), "transform_normals point {i}");
    }
    if mismatch >= 192 {
        let which = 1 + usize::from(mismatch % 2);
        let mut soa: [Vec<f32>; 3] =
            core::array::from_fn(|c| normals.iter().map(|n| n[c]).collect());
        soa[which].push(1.0);
        let before = soa.clone();
        let [x, y, z] = &mut soa;
        let got = batch::transform_normals(&nm, [x, y, z]);
        assert_eq!(
            got,
            Err(Error::LengthMismatch {
                slice: ["normal[0]", "normal[1]", "normal[2]"][which],
                expected: normals.len(),
                found: normals.len() + 1,
            })
        );
        let bits = |s: &[Vec<f32>; 3]| {
            s.clone()
                .map(|c| c.iter().map(|x| x.to_bits()).collect::<Vec<u32>>())
        };
        assert_eq!(
            bits(&soa),
            bits(&before),
            "transform_normals wrote despite an error"
        );
    }
}

/// `transform_lanes::<L>` on `normals`, a chunk of `L::LANES` at a time: bit-identical to `want`
/// (`transform`).
fn lanes_match<L: Lane>(nm: &NormalMatrix, normals: &[Vec3], want: &[Vec3]) {
    for (chunk, want) in normals.chunks(L::LANES).zip(want.chunks(L::LANES)) {
        let col = |c: usize| chunk.iter().map(|n| n[c]).collect::<Vec<f32>>();
        let (x, y, z) = (col(0), col(1), col(2));
        let v = Vec3x::<L>::load([&x, &y, &z]);
        let t = nm.transform_lanes(v);
        for (i, w) in want.iter().enumerate() {
            assert!(
                same3(t.lane(i), *w),
                "transform_lanes::<{}> lane {i}: {} != transform {w}",
                core::any::type_name::<L>(),
                t.lane(i)
            );
        }
    }
}

/// The properties of `transform(n)` for one `n`, against the scaled matrix `d` and its signed
/// cofactors `c` (see [`check_normal_matrix`]); `extra` adds a tangent, `shift` a power-of-two
/// scaling of `n`.
fn check_transform(nm: &NormalMatrix, d: DMat3, c: DMat3, n: Vec3, extra: Vec3, shift: i32) {
    let t = nm.transform(n);
    if !n.is_finite() {
        return; // unspecified
    }
    // Where the doc's "any finite n" holds in f32 arithmetic: no product C̃_ij n_j overflows.
    let huge = n.abs().max_element() > 2f32.powi(100);
    if !huge {
        assert!(t.is_finite(), "transform({n}) = {t} is not finite");
    }
    if n == Vec3::ZERO {
        assert_eq!(t, Vec3::ZERO);
        return;
    }
    let nd = n.as_dvec3();
    let v = c * nd;
    let abs_c = DMat3::from_cols(c.x_axis.abs(), c.y_axis.abs(), c.z_axis.abs());
    // The stored entries may also be off by a subnormal step each (see the comment above).
    let n1 = nd.abs().element_sum();
    let e = (abs_c * nd.abs()) * (4.01 * U) + DVec3::splat(4.0 * DENORM + DENORM * n1);
    let (e, vl) = (e.length(), v.length());
    let td = t.as_dvec3();
    if !huge && e < vl {
        assert!(
            (td.length() - 1.0).abs() <= 1e-5,
            "|transform({n})| = {} (|e| {e:e}, |C n| {vl:e})",
            td.length()
        );
    } else if !huge {
        assert!(
            td == DVec3::ZERO || (td.length() - 1.0).abs() <= 1e-5,
            "transform({n}) = {t}: neither unit nor zero"
        );
    }
    if !huge && e <= vl / 2.0 {
        let tol = 2.0 * (e / (vl - e) + 8.0 * U);
        // Direction: a positive multiple of M⁻ᵀ n.
        let want = v / vl;
        assert!(
            (td - want).length() <= tol,
            "transform({n}) = {t}, M⁻ᵀn points along {want} (tol {tol:e}); M' = {d:?}, stored {:?}",
            nm.matrix()
        );
        // Perpendicular to the transformed tangents.
        let a = if nd.x.abs() <= nd.y.abs() && nd.x.abs() <= nd.z.abs() {
            DVec3::X
        } else if nd.y.abs() <= nd.z.abs() {
            DVec3::Y
        } else {
            DVec3::Z
        };
        let t1 = nd.cross(a);
        let t2 = nd.cross(t1);
        let t3 = nd.cross(extra.as_dvec3());
        for tan in [t1, t2, t3] {
            if !tan.is_finite() || tan.length() == 0.0 {
                continue;
            }
            let mt = d * tan;
            let ml = mt.length();
            if ml == 0.0 || !ml.is_finite() {
                continue;
            }
            let dot = mt.dot(td).abs() / ml;
            assert!(
                dot <= tol,
                "(M t)·transform(n) / |M t| = {dot:e} > {tol:e} for n = {n}, t = {tan}"
            );
        }
    }
    // Exact power-of-two scaling of n changes nothing where no product leaves the normal range.
    let k = shift % 64;
    let ns = n * f32::powi(2.0, k);
    let stored = nm.matrix().to_cols_array();
    let safe = |v: Vec3| {
        (0..3).all(|j| {
            (0..3).all(|i| {
                let p = f64::from(stored[j * 3 + i]) * f64::from(v[j]);
                p == 0.0 || (p.abs() >= 2f64.powi(-100) && p.abs() <= 2f64.powi(100))
            })
        })
    };
    let exact = (0..3).all(|j| f64::from(ns[j]) == f64::from(n[j]) * 2f64.powi(k));
    if exact && safe(n) && safe(ns) {
        assert!(
            same3(nm.transform(ns), t),
            "transform(2^{k} n) = {} != transform(n) = {t} for n = {n}",
            nm.transform(ns)
        );
    }
}

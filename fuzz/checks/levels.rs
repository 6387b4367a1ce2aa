//! The `levels` target: every `dispatch::Level` this CPU has against the baseline, on the same
//! input ([`check`]): a [`BatchCase`] through `batch::shade_with`, `batch::shade_split_with` and
//! `tiles::shade_with`, and normals through `batch::transform_normals_with`. (The encoders'
//! `_at` forms are compared across levels by the `encode` target.) Half the cases have their
//! exponents rounded to integers in `0..=128`, where no `pow` polynomial runs.
//!
//! # Properties
//! - every level returns the baseline's result (the same error, or success);
//! - with integer exponents every output of every level is the baseline's, bit for bit (the
//!   levels differ only in the polynomial's fused multiply-adds: `crate::dispatch`);
//! - otherwise, for points of `batch_shade`'s finite domain, each level is within twice the
//!   lanes' bound (`2 · 2⁻¹⁶ · (1 + S)`) of the baseline: both are within it of `shade_point`;
//! - `transform_normals_with` at every level is `NormalMatrix::transform` of each normal, bit
//!   for bit, and a length mismatch leaves the normals untouched.

use std::vec::Vec;

use phong::batch;
use phong::dispatch::Level;
use phong::glam::{Mat3, Vec3};
use phong::{NormalMatrix, tiles};
use phong_reference::tolerance;

use super::batch_shade::{BatchCase, Pair, lengths, magnitude, run_split, run_total};
use super::read::{Reader, len_near, normal, scalar};
use super::{levels, outvote, same};

/// Every valid exponent of the case made an integer in `0..=128` (rounded, and at most 128:
/// integers above take the polynomial too); NaN and invalid ones kept.
fn integer_exponents(case: &mut BatchCase) {
    let int = |n: &mut f32| {
        if (0.0..=phong::pow::MAX_EXPONENT).contains(n) {
            *n = n.round().min(128.0);
        }
    };
    int(&mut case.spec.material.shininess);
    if let Some(b) = case.spec.back.as_mut() {
        int(&mut b.shininess);
    }
    for l in &mut case.spec.lights {
        if let Some(s) = l.spot.as_mut() {
            int(&mut s.exponent);
        }
    }
}

/// The outputs of one level: `shade_with`, `shade_split_with`, `tiles::shade_with`.
type Outputs = (Option<[Vec<f32>; 3]>, Option<Pair>, Option<[Vec<f32>; 3]>);

/// Runs the case's shading entry points at `level`.
fn shade_at(case: &BatchCase, level: Level) -> Outputs {
    let scene = case.spec.scene();
    let m = &case.spec.material;
    let vis_refs = case.points.visibility_slices();
    let surf = case.points.surfaces(vis_refs.as_deref());
    let valid = scene
        .validate()
        .and_then(|()| m.validate())
        .and_then(|()| surf.validate(scene.lights.len()));
    let total = valid.and_then(|n| lengths(&case.out_len, ["out[0]", "out[1]", "out[2]"], n));
    let split = valid.and_then(|n| {
        lengths(&case.out_len, ["primary[0]", "primary[1]", "primary[2]"], n)?;
        lengths(
            &case.sec_len,
            ["secondary[0]", "secondary[1]", "secondary[2]"],
            n,
        )
    });
    // One row, as `tiles` shades it at each level (compared with the baseline's tiles).
    let width = case.points.len().max(1);
    let tiled = total.and_then(|n| {
        if n % width == 0 {
            Ok(n)
        } else {
            Err(phong::Error::NotRectangular { len: n, width })
        }
    });
    let isa = level.isa();
    (
        run_total(&format!("shade_with({isa:?})"), case.out_len, total, &|o| {
            batch::shade_with(level, &scene, m, &surf, o)
        }),
        run_split(
            &format!("shade_split_with({isa:?})"),
            case.out_len,
            case.sec_len,
            split,
            &|p, s| batch::shade_split_with(level, &scene, m, &surf, p, s),
        ),
        run_total(
            &format!("tiles::shade_with({isa:?})"),
            case.out_len,
            tiled,
            &|o| tiles::shade_with(level, &scene, m, &surf, width, o),
        ),
    )
}

/// The channels of one output, flattened.
fn flat(o: &[Vec<f32>; 3]) -> impl Iterator<Item = f32> + '_ {
    o.iter().flatten().copied()
}

/// Normals through `transform_normals_with` at every level, against the scalar transform.
fn transform(r: &mut Reader) {
    let cols: Vec<f32> = (0..9).map(|_| scalar(r, 2.0)).collect();
    let m = Mat3::from_cols_slice(&cols);
    let n = usize::from(r.u8() % 41);
    let normals: Vec<Vec3> = (0..n).map(|_| normal(r)).collect();
    let lens = [n, len_near(r, n), len_near(r, n)];
    let Ok(nm) = NormalMatrix::from_mat3(m) else {
        return;
    };
    let want = outvote(lens, ["normal[0]", "normal[1]", "normal[2]"]).map(|_| ());
    for level in levels() {
        let mut c: [Vec<f32>; 3] = [0, 1, 2].map(|k| normals.iter().map(|v| v[k]).collect());
        c[1].resize(lens[1], 0.5);
        c[2].resize(lens[2], 0.5);
        let before = c.clone();
        let [x, y, z] = &mut c;
        let got = batch::transform_normals_with(level, &nm, [x, y, z]);
        assert_eq!(
            format!("{got:?}"),
            format!("{want:?}"),
            "transform_normals_with({:?})",
            level.isa()
        );
        if want.is_err() {
            let bits = |o: &[Vec<f32>; 3]| -> Vec<u32> { flat(o).map(f32::to_bits).collect() };
            assert_eq!(
                bits(&c),
                bits(&before),
                "wrote normals, then returned {got:?}"
            );
            continue;
        }
        for (i, &v) in normals.iter().enumerate() {
            let t = nm.transform(v);
            let g = Vec3::new(c[0][i], c[1][i], c[2][i]);
            assert!(
                (0..3).all(|k| same(g[k], t[k])),
                "transform_normals_with({:?}) normal {i} {v}: {g} != transform {t}",
                level.isa()
            );
        }
    }
}

/// Decodes a case and checks every level against the baseline (module docs).
pub fn check(data: &[u8]) {
    let r = &mut Reader::new(data);
    let integer = r.u8() & 1 == 0;
    let mut case = BatchCase::read(r);
    if integer {
        integer_exponents(&mut case);
    }
    transform(r);
    let base = shade_at(&case, Level::BASELINE);
    let scene = case.spec.scene();
    let m = &case.spec.material;
    let in_scene = case.scene_in_domain();
    for level in levels() {
        let got = shade_at(&case, level);
        let isa = level.isa();
        let pairs = [
            ("shade_with", base.0.as_ref(), got.0.as_ref()),
            (
                "shade_split_with primary",
                base.1.as_ref().map(|p| &p.0),
                got.1.as_ref().map(|p| &p.0),
            ),
            (
                "shade_split_with secondary",
                base.1.as_ref().map(|p| &p.1),
                got.1.as_ref().map(|p| &p.1),
            ),
            ("tiles::shade_with", base.2.as_ref(), got.2.as_ref()),
        ];
        for (what, b, g) in pairs {
            let (Some(b), Some(g)) = (b, g) else {
                assert_eq!(
                    b.is_some(),
                    g.is_some(),
                    "{what} at {isa:?}: success differs"
                );
                continue;
            };
            let n = b[0].len();
            for i in 0..n {
                for c in 0..3 {
                    let (x, y) = (b[c][i], g[c][i]);
                    if integer {
                        assert!(
                            same(x, y),
                            "{what} at {isa:?}, integer exponents, point {i}[{c}]: {y} != baseline {x}\n{case:?}"
                        );
                        continue;
                    }
                    let (p, nrm, albedo, vis) = case.point(i);
                    if !(in_scene && case.point_in_domain(p, nrm, albedo, vis.as_deref())) {
                        continue;
                    }
                    let s = magnitude(&scene, m, p, nrm, albedo, vis.as_deref());
                    let tol = 2.0 * tolerance::LANES * (1.0 + s[c]);
                    let diff = (f64::from(x) - f64::from(y)).abs();
                    assert!(
                        diff <= tol,
                        "{what} at {isa:?} point {i}[{c}]: {y} vs baseline {x}: {diff:e} > {tol:e}\n{case:?}"
                    );
                }
            }
        }
    }
}

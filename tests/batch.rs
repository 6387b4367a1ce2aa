//! The batch kernels against `shade_point`, for every lane type: the documented bound, lane
//! independence, and errors before anything is written.

#![allow(clippy::needless_range_loop)]

mod common;

use glam::Vec3;
use phong::batch::{self, Surfaces};
use phong::dispatch::{Isa, Level};
use phong::strategies::{SceneSpec, SurfaceBatch, invalid, scene, surfaces};
use phong::wide::{f32x4, f32x8, f32x16};
use phong::{Error, Lane, NormalMatrix};
use proptest::prelude::*;

use common::fixtures::strategies::with_surfaces;

/// The documented bound between the SIMD lanes and `shade_point`: `2⁻¹⁶ · S` per channel.
const BOUND: f64 = common::tolerance::LANES;

/// Which entry points [`run`] calls.
#[derive(Clone, Copy)]
enum Via {
    /// `shade_lanes::<L>` / `shade_split_lanes::<L>`.
    Lanes,
    /// `batch::shade` / `batch::shade_split`, which choose their own lanes and kernel.
    Entry,
    /// `batch::shade_with` / `batch::shade_split_with` at this level, or the CPU's best below it.
    Level(Isa),
}

thread_local! {
    static ENTRY: std::cell::Cell<Via> = const { std::cell::Cell::new(Via::Lanes) };
}

/// Runs `shade_split_lanes::<L>` and `shade_lanes::<L>` (or, with `ENTRY` set, `shade_split`
/// and `shade`, where `L` is the build's `lanes::Widest`) and returns `(primary, secondary,
/// total)` per point.
fn run<L: Lane>(s: &SceneSpec, b: &SurfaceBatch) -> Result<Vec<[Vec3; 3]>, Error> {
    let n = b.len();
    let vis = b.visibility_slices();
    let surf = b.surfaces(vis.as_deref());
    let (mut p, mut q, mut t) = (
        [vec![0.0; n], vec![0.0; n], vec![0.0; n]],
        [vec![0.0; n], vec![0.0; n], vec![0.0; n]],
        [vec![0.0; n], vec![0.0; n], vec![0.0; n]],
    );
    let scene = s.scene();
    {
        let [p0, p1, p2] = &mut p;
        let [q0, q1, q2] = &mut q;
        let [t0, t1, t2] = &mut t;
        match ENTRY.with(|a| a.get()) {
            Via::Entry => {
                batch::shade_split(&scene, &s.material, &surf, [p0, p1, p2], [q0, q1, q2])?;
                batch::shade(&scene, &s.material, &surf, [t0, t1, t2])?;
            }
            Via::Level(isa) => {
                let level = Level::detect().at_most(isa);
                let m = &s.material;
                batch::shade_split_with(level, &scene, m, &surf, [p0, p1, p2], [q0, q1, q2])?;
                batch::shade_with(level, &scene, m, &surf, [t0, t1, t2])?;
            }
            Via::Lanes => {
                let m = &s.material;
                batch::shade_split_lanes::<L>(&scene, m, &surf, [p0, p1, p2], [q0, q1, q2])?;
                batch::shade_lanes::<L>(&scene, m, &surf, [t0, t1, t2])?;
            }
        }
    }
    let at = |a: &[Vec<f32>; 3], i: usize| Vec3::new(a[0][i], a[1][i], a[2][i]);
    Ok((0..n).map(|i| [at(&p, i), at(&q, i), at(&t, i)]).collect())
}

/// The batch of `L` lanes against `shade_point` (no visibility) or the `f64` reference (with).
fn check_against_scalar<L: Lane>(s: &SceneSpec, b: &SurfaceBatch) -> Result<(), TestCaseError> {
    let out = run::<L>(s, b).map_err(|e| TestCaseError::fail(e.to_string()))?;
    let scene = s.scene();
    let vis = b.visibility.as_ref();
    for (i, got) in out.iter().enumerate() {
        let (pos, n, albedo) = b.point(i);
        let v: Option<Vec<f32>> = vis.map(|v| v.iter().map(|l| l[i]).collect());
        let r = common::reference(
            &scene,
            &s.material,
            pos,
            n,
            albedo,
            v.as_deref(),
            common::tolerance::SCALAR,
        );
        // The SIMD kernels' subnormal flush: 2⁻³² C on top of the bounds (0 for f32 lanes).
        let flush = common::flush_magnitude(&scene, &s.material, albedo).map(|c| {
            if common::is_reference_lanes::<L>() {
                0.0
            } else {
                c * common::tolerance::FLUSH
            }
        });
        if v.is_some() {
            // No scalar path takes visibility: check against the f64 reference, with the
            // scalar bound widened by the SIMD one.
            for c in 0..3 {
                let tol = common::tolerance::SCALAR + common::tolerance::LANES_IN_U;
                let mag = r.magnitude[c];
                let outside = common::excess(got[2][c], r.total()[c], mag) * common::U * mag;
                prop_assert!(
                    outside <= tol * common::U * mag + flush[c],
                    "point {i} channel {c}: {} vs {:?}",
                    got[2][c],
                    r.total()[c]
                );
            }
            continue;
        }
        let (sp, ss) = phong::shade_point_split(&scene, &s.material, pos, n, albedo);
        let want = [sp, ss, sp + ss];
        for k in 0..3 {
            for c in 0..3 {
                let (g, w) = (got[k][c], want[k][c]);
                if common::is_reference_lanes::<L>() {
                    prop_assert_eq!(
                        g.to_bits(),
                        w.to_bits(),
                        "f32 lanes must equal shade_point: point {} {:?}",
                        i,
                        (k, c)
                    );
                } else {
                    let diff = (f64::from(g) - f64::from(w)).abs();
                    let mag = r.magnitude[c];
                    prop_assert!(
                        diff <= BOUND * mag + flush[c],
                        "point {i} {:?}: {g} vs {w}, diff {diff:e} > 2^-16 S + 2^-32 C = {:e}",
                        (k, c),
                        BOUND * mag + flush[c]
                    );
                    // The tolerance OpenGL parity needs, stated in the issue: 1e-4 max(1, |color|).
                    prop_assert!(diff <= 1e-4 * f64::from(w.abs()).max(1.0));
                }
            }
        }
    }
    Ok(())
}

macro_rules! per_lane {
    ($name:ident, $lane:ty) => { per_lane!($name, $lane, Via::Lanes); };
    ($name:ident, $lane:ty, $entry:expr) => {
        mod $name {
            use super::*;
            fn set() { ENTRY.with(|a| a.set($entry)); }
            proptest! {
                #![proptest_config(ProptestConfig::with_cases(300))]
                #[test]
                fn matches_shade_point((s, b) in with_surfaces(scene(0..=8), 0..=67)) {
                    set();
                    check_against_scalar::<$lane>(&s, &b)?;
                }

                /// More lights than one prepared chunk (16): the blocked path.
                #[test]
                fn many_lights((s, b) in with_surfaces(scene(17..=40), 0..=67)) {
                    set();
                    check_against_scalar::<$lane>(&s, &b)?;
                }

                /// A NaN, an infinity or a zero normal in one point changes only that point.
                #[test]
                fn lanes_are_independent((s, b, at, what) in with_surfaces(scene(1..=8), 1..=67).prop_flat_map(|(s, b)| {
                    let n = b.len();
                    (Just(s), Just(b), 0..n, 0usize..8)
                })) {
                    set();
                    let clean = run::<$lane>(&s, &b).unwrap();
                    let mut bad = b.clone();
                    match what {
                        0 => bad.position[0][at] = f32::NAN,
                        1 => bad.position[2][at] = f32::INFINITY,
                        2 => bad.normal[1][at] = f32::NAN,
                        3 => bad.normal[0][at] = f32::NEG_INFINITY,
                        4 => { for c in 0..3 { bad.normal[c][at] = 0.0; } }
                        5 => { for c in 0..3 { bad.position[c][at] = f32::MAX; } }
                        6 => if let Some(a) = bad.albedo.as_mut() { a[1][at] = f32::NAN },
                        _ => if let Some(v) = bad.visibility.as_mut() { v[0][at] = f32::NAN },
                    }
                    let dirty = run::<$lane>(&s, &bad).unwrap();
                    for (i, (c, d)) in clean.iter().zip(&dirty).enumerate() {
                        if i == at { continue; }
                        for k in 0..3 {
                            prop_assert_eq!(c[k].to_array().map(f32::to_bits), d[k].to_array().map(f32::to_bits),
                                "point {} changed by poison at {}", i, at);
                        }
                    }
                }
            }
        }
    };
}

per_lane!(lanes_f32, f32);
per_lane!(lanes_single, phong::lanes::Single);
per_lane!(lanes_f32x4, f32x4);
per_lane!(lanes_f32x8, f32x8);
per_lane!(lanes_f32x16, f32x16);
// `batch::shade` and `batch::shade_split` themselves: the lanes and kernel they choose.
per_lane!(entry_points, phong::lanes::Widest, Via::Entry);
// Each run-time dispatch level this CPU has (a level it lacks runs the best one below it).
per_lane!(
    level_baseline,
    phong::lanes::Widest,
    Via::Level(Isa::Baseline)
);
per_lane!(
    level_avx2_fma,
    phong::lanes::Widest,
    Via::Level(Isa::Avx2Fma)
);
per_lane!(level_avx512, phong::lanes::Widest, Via::Level(Isa::Avx512));

/// Every output slice is left as it was.
fn untouched(out: &[Vec<f32>; 3]) -> bool {
    out.iter().all(|c| c.iter().all(|&x| x == 42.0))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Invalid scenes and materials are rejected before anything is written: a bad scene (with
    /// its own material), or a valid scene with a bad material.
    #[test]
    fn invalid_parameters_write_nothing(bad in invalid::scene(), bad_m in invalid::material(), good in scene(1..=4), b in surfaces(0..=20, 0), which in any::<bool>()) {
        let n = b.len();
        let mut out = [vec![42.0; n], vec![42.0; n], vec![42.0; n]];
        let surf = b.surfaces(None);
        let (scene, material) = if which { (bad.scene(), bad.material) } else { (good.scene(), bad_m) };
        prop_assert!(scene.validate().is_err() || material.validate().is_err());
        let r = batch::shade(&scene, &material, &Surfaces { visibility: None, ..surf }, out.each_mut().map(|c| &mut c[..]));
        prop_assert!(r.is_err());
        prop_assert!(untouched(&out));
    }
}

#[test]
fn mismatched_lengths_write_nothing() {
    let lights = [phong::Light::point(
        Vec3::Z,
        Vec3::ONE,
        phong::Attenuation::NONE,
    )];
    let scene = phong::Scene::new(&lights, phong::Viewer::Local(Vec3::new(0.0, 0.0, 5.0)));
    let m = phong::Material::GL_DEFAULT;
    let a = vec![0.5f32; 10];
    let short = vec![0.5f32; 9];
    let vis_ok: [&[f32]; 1] = [&a];
    let vis_two: [&[f32]; 2] = [&a, &a];
    let vis_short: [&[f32]; 1] = [&short];
    let base = Surfaces::new([&a, &a, &a], [&a, &a, &a])
        .with_albedo([&a, &a, &a])
        .with_visibility(&vis_ok);
    let over = [0.5f32, 0.25, 1.0, 0.0, 0.5, 0.5, 1.5, 0.5, 0.5, 0.5];
    let nan = [0.5f32, f32::NAN, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5];
    let cases: Vec<(Surfaces, Error)> = vec![
        (
            Surfaces {
                position: [&a, &short, &a],
                ..base
            },
            Error::LengthMismatch {
                slice: "position[1]",
                expected: 10,
                found: 9,
            },
        ),
        (
            Surfaces {
                normal: [&a, &a, &short],
                ..base
            },
            Error::LengthMismatch {
                slice: "normal[2]",
                expected: 10,
                found: 9,
            },
        ),
        (
            Surfaces {
                albedo: Some([&short, &a, &a]),
                ..base
            },
            Error::LengthMismatch {
                slice: "albedo[0]",
                expected: 10,
                found: 9,
            },
        ),
        (
            Surfaces {
                visibility: Some(&vis_two),
                ..base
            },
            Error::VisibilityCount {
                expected: 1,
                found: 2,
            },
        ),
        (
            Surfaces {
                visibility: Some(&vis_short),
                ..base
            },
            Error::VisibilityLength {
                light: 0,
                expected: 10,
                found: 9,
            },
        ),
        (
            base.with_occlusion(&short),
            Error::LengthMismatch {
                slice: "occlusion",
                expected: 10,
                found: 9,
            },
        ),
        (
            base.with_occlusion(&over),
            Error::PointOutOfRange {
                slice: "occlusion",
                index: 6,
                value: 1.5,
                min: 0.0,
                max: 1.0,
            },
        ),
        // The short slice is blamed even when it is position[0], the one `len()` reads.
        (
            Surfaces {
                position: [&short, &a, &a],
                ..base
            },
            Error::LengthMismatch {
                slice: "position[0]",
                expected: 10,
                found: 9,
            },
        ),
    ];
    for (surf, err) in cases {
        let mut out = [vec![42.0; 10], vec![42.0; 10], vec![42.0; 10]];
        let [o0, o1, o2] = &mut out;
        assert_eq!(batch::shade(&scene, &m, &surf, [o0, o1, o2]), Err(err));
        assert!(untouched(&out));
        assert!(!err.to_string().is_empty());
    }
    // A NaN occlusion is out of range too (its error holds the NaN, so no `==`).
    let mut out = [vec![42.0; 10], vec![42.0; 10], vec![42.0; 10]];
    let [o0, o1, o2] = &mut out;
    let r = batch::shade(&scene, &m, &base.with_occlusion(&nan), [o0, o1, o2]);
    assert!(
        matches!(r, Err(Error::PointOutOfRange { slice: "occlusion", index: 1, value, .. }) if value.is_nan()),
        "{r:?}"
    );
    assert!(untouched(&out));
    // Output slices of the wrong length, for both entry points.
    let mut out = [vec![42.0; 10], vec![42.0; 9], vec![42.0; 10]];
    assert_eq!(
        batch::shade(&scene, &m, &base, out.each_mut().map(|c| &mut c[..])),
        Err(Error::LengthMismatch {
            slice: "out[1]",
            expected: 10,
            found: 9
        })
    );
    assert!(untouched(&out));
    let mut p = [vec![42.0; 10], vec![42.0; 10], vec![42.0; 10]];
    let mut s = [vec![42.0; 10], vec![42.0; 10], vec![42.0; 11]];
    let [s0, s1, s2] = &mut s;
    assert_eq!(
        batch::shade_split(
            &scene,
            &m,
            &base,
            p.each_mut().map(|c| &mut c[..]),
            [s0, s1, s2]
        ),
        Err(Error::LengthMismatch {
            slice: "secondary[2]",
            expected: 10,
            found: 11
        })
    );
    assert!(untouched(&p) && untouched(&s));
}

#[test]
fn full_visibility_is_no_visibility() {
    let lights = [
        phong::Light::point(
            Vec3::new(1.0, 2.0, 3.0),
            Vec3::ONE,
            phong::Attenuation::new(1.0, 0.1, 0.01).unwrap(),
        ),
        phong::Light::directional(Vec3::new(-1.0, 1.0, 1.0), Vec3::new(0.3, 0.5, 1.0)),
    ];
    let scene = phong::Scene::new(&lights, phong::Viewer::Local(Vec3::new(0.0, 0.0, 5.0)));
    let m = phong::Material::from_coefficients(Vec3::new(0.8, 0.4, 0.2), 0.1, 0.7, 0.5, 32.0);
    let n = 37;
    let xs: Vec<f32> = (0..n).map(|i| (i as f32 * 0.37).sin()).collect();
    let nz: Vec<f32> = xs.iter().map(|x| (1.0 - x * x).sqrt()).collect();
    let zero = vec![0.0; n];
    let ones = vec![1.0; n];
    let vis: [&[f32]; 2] = [&ones, &ones];
    let plain = Surfaces::new([&xs, &zero, &zero], [&xs, &zero, &nz]);
    let with = Surfaces {
        visibility: Some(&vis),
        ..plain
    };
    let mut a = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
    let mut b = a.clone();
    batch::shade(&scene, &m, &plain, a.each_mut().map(|c| &mut c[..])).unwrap();
    let [b0, b1, b2] = &mut b;
    batch::shade(&scene, &m, &with, [b0, b1, b2]).unwrap();
    assert_eq!(a, b);
    // Zero visibility leaves only emission and ambient: here, the global ambient is zero.
    let vis0: [&[f32]; 2] = [&zero, &zero];
    let dark = Surfaces {
        visibility: Some(&vis0),
        ..plain
    };
    batch::shade(&scene, &m, &dark, b.each_mut().map(|c| &mut c[..])).unwrap();
    assert!(b.iter().all(|c| c.iter().all(|&x| x == 0.0)));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// `transform_normals` is `NormalMatrix::transform` on every element, bit for bit.
    #[test]
    fn transform_normals_matches_scalar(m in proptest::array::uniform9(-2.0f32..2.0), len in 0usize..=67, seed in any::<u32>()) {
        let Ok(nm) = NormalMatrix::from_mat3(glam::Mat3::from_cols_array(&m)) else { return Ok(()); };
        let f = |i: usize, k: u32| ((i as u32).wrapping_mul(2654435761).wrapping_add(seed.wrapping_mul(k)) % 2001) as f32 / 1000.0 - 1.0;
        let mut a = [(0..len).map(|i| f(i, 1)).collect::<Vec<_>>(), (0..len).map(|i| f(i, 2)).collect(), (0..len).map(|i| f(i, 3)).collect()];
        let orig = a.clone();
        batch::transform_normals(&nm, a.each_mut().map(|c| &mut c[..])).unwrap();
        for i in 0..len {
            let want = nm.transform(Vec3::new(orig[0][i], orig[1][i], orig[2][i]));
            prop_assert_eq!([a[0][i], a[1][i], a[2][i]].map(f32::to_bits), want.to_array().map(f32::to_bits));
        }
    }
}

#[test]
fn transform_normals_rejects_mismatched_lengths() {
    let nm = NormalMatrix::from_mat3(glam::Mat3::IDENTITY).unwrap();
    let (mut x, mut y, mut z) = (vec![1.0; 5], vec![2.0; 4], vec![3.0; 5]);
    assert_eq!(
        batch::transform_normals(&nm, [&mut x, &mut y, &mut z]),
        Err(Error::LengthMismatch {
            slice: "normal[1]",
            expected: 5,
            found: 4
        })
    );
    assert_eq!((x, y, z), (vec![1.0; 5], vec![2.0; 4], vec![3.0; 5]));
}

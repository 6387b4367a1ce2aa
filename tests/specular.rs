//! Per-point specular intensity and exponent (a G-buffer's specular amount and power) on every
//! lane type and through `tiles`, against the `f64` reference model; their validation.

mod common;

use common::PerPoint;
use common::fixtures::strategies::with_surfaces;
use glam::Vec3;
use phong::batch::{self, Surfaces};
use phong::strategies::{SceneSpec, SurfaceBatch, exponent, scene};
use phong::wide::{f32x4, f32x8, f32x16};
use phong::{Error, Lane, Material};
use proptest::prelude::*;

/// Per-point amounts in `[0, 4]` and exponents from `strategies::exponent` (integers,
/// fractions, past 128, the ends), `n` of each.
fn per_point(n: usize) -> impl Strategy<Value = (Vec<f32>, Vec<f32>)> {
    (
        proptest::collection::vec(prop_oneof![0.0f32..=4.0, Just(0.0), Just(1.0)], n),
        proptest::collection::vec(exponent(), n),
    )
}

/// `shade_lanes::<L>` (or `tiles::shade` as one row) with the per-point data, against the
/// reference: within `shade_point`'s bound widened by the lanes' (`2⁻¹⁶ S`) and their flush.
fn check<L: Lane>(
    s: &SceneSpec,
    b: &SurfaceBatch,
    amount: Option<&[f32]>,
    power: Option<&[f32]>,
    tiled: bool,
) -> Result<(), TestCaseError> {
    let n = b.len();
    let vis = b.visibility_slices();
    let surf = Surfaces {
        specular_amount: amount,
        specular_power: power,
        ..b.surfaces(vis.as_deref())
    };
    let scene = s.scene();
    let mut out = [vec![0.0f32; n], vec![0.0; n], vec![0.0; n]];
    let o = out.each_mut().map(|c| &mut c[..]);
    if tiled {
        phong::tiles::shade(&scene, &s.material, &surf, n.max(1), o)
    } else {
        batch::shade_lanes::<L>(&scene, &s.material, &surf, o)
    }
    .map_err(|e| TestCaseError::fail(e.to_string()))?;
    for i in 0..n {
        let (pos, nrm, albedo) = b.point(i);
        let v: Option<Vec<f32>> = b
            .visibility
            .as_ref()
            .map(|v| v.iter().map(|l| l[i]).collect());
        let pp = PerPoint {
            amount: amount.map(|a| a[i]),
            power: power.map(|p| p[i]),
            occlusion: None,
        };
        let at = common::Point {
            p: pos,
            n: nrm,
            albedo,
            visibility: v.as_deref(),
            per_point: pp,
        };
        let r = common::reference_per_point(&scene, &s.material, at, common::tolerance::SCALAR);
        let flush = common::flush_magnitude_per_point(&scene, &s.material, albedo, pp);
        for c in 0..3 {
            let got = out[c][i];
            let mag = r.magnitude[c];
            let lanes = if common::is_reference_lanes::<L>() && !tiled {
                0.0
            } else {
                common::tolerance::LANES_IN_U
            };
            let tol = (common::tolerance::SCALAR + lanes) * common::U * mag
                + flush[c] * common::tolerance::FLUSH;
            let outside = common::excess(got, r.total()[c], mag) * common::U * mag;
            prop_assert!(
                outside <= tol,
                "point {i} channel {c}: {got} vs {:?} ({pp:?})",
                r.total()[c]
            );
        }
    }
    Ok(())
}

/// A scene and batch with per-point data: amount, power, both, or neither.
/// What [`case`] draws: a scene, a batch, per-point amounts and powers, and which to use.
type Case = (SceneSpec, SurfaceBatch, (Vec<f32>, Vec<f32>), (bool, bool));

fn case() -> impl Strategy<Value = Case> {
    with_surfaces(scene(0..=6), 0..=40).prop_flat_map(|(s, b)| {
        let n = b.len();
        (
            Just(s),
            Just(b),
            per_point(n),
            (any::<bool>(), any::<bool>()),
        )
    })
}

macro_rules! per_lane {
    ($name:ident, $lane:ty, $tiled:expr) => {
        proptest! {
            #![proptest_config(ProptestConfig::with_cases(200))]
            #[test]
            fn $name((s, b, (a, p), (with_a, with_p)) in case()) {
                let amount = with_a.then_some(a.as_slice());
                let power = with_p.then_some(p.as_slice());
                check::<$lane>(&s, &b, amount, power, $tiled)?;
            }
        }
    };
}

per_lane!(f32_lanes_match_the_reference, f32, false);
per_lane!(
    single_lanes_match_the_reference,
    phong::lanes::Single,
    false
);
per_lane!(f32x4_lanes_match_the_reference, f32x4, false);
per_lane!(f32x8_lanes_match_the_reference, f32x8, false);
per_lane!(f32x16_lanes_match_the_reference, f32x16, false);
per_lane!(tiles_match_the_reference, f32, true);

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// `f32` lanes with a per-point amount and power are `shade_point` with the material's
    /// specular color times the amount and the power as its shininess, within rounding (the
    /// amount multiplies the sum instead of each color).
    #[test]
    fn per_point_data_is_a_per_point_material((s, b, (a, p), _) in case()) {
        let n = b.len();
        let surf = Surfaces::new(
            [&b.position[0], &b.position[1], &b.position[2]],
            [&b.normal[0], &b.normal[1], &b.normal[2]],
        )
        .with_specular(&a, &p);
        let scene = s.scene();
        let mut out = [vec![0.0f32; n], vec![0.0; n], vec![0.0; n]];
        batch::shade_lanes::<f32>(&scene, &s.material, &surf, out.each_mut().map(|c| &mut c[..])).unwrap();
        for i in 0..n {
            let (pos, nrm, _) = b.point(i);
            let m = Material { specular: s.material.specular * a[i], shininess: p[i], ..s.material };
            let back = s.back.map(|bm| Material { specular: bm.specular * a[i], shininess: p[i], ..bm });
            let sc = phong::Scene { back, ..scene };
            let want = phong::shade_point(&sc, &m, pos, nrm, Vec3::ONE);
            let r = common::reference(&sc, &m, pos, nrm, Vec3::ONE, None, 0.0);
            for c in 0..3 {
                let diff = (f64::from(out[c][i]) - f64::from(want[c])).abs();
                prop_assert!(diff <= 8.0 * common::U * r.magnitude[c].max(1e-30), "{i} {c}: {} vs {}", out[c][i], want[c]);
            }
        }
    }
}

/// One white point light at `(x, 1, 1)`, not attenuated, and a white material of shininess
/// `n`: the fixed scene of the tests below (seen from [`EYE`]).
fn one_light(x: f32, n: f32) -> ([phong::Light; 1], Material) {
    let at = Vec3::new(x, 1.0, 1.0);
    let light = phong::Light::point(at, Vec3::ONE, phong::Attenuation::NONE);
    (
        [light],
        Material::from_coefficients(Vec3::ONE, 0.1, 0.7, 0.5, n),
    )
}

/// The eye of [`one_light`]'s scene.
const EYE: phong::Viewer = phong::Viewer::Local(Vec3::new(0.0, 0.0, 3.0));

#[test]
fn specular_data_is_validated_before_anything_is_written() {
    let (lights, m) = one_light(0.0, 16.0);
    let scene = phong::Scene::new(&lights, EYE);
    let (z, one) = ([0.0f32; 4], [1.0f32; 4]);
    let base = Surfaces::new([&z, &z, &z], [&z, &z, &one]);
    let run = |s: &Surfaces| {
        let mut o = [[7.0f32; 4]; 3];
        let r = batch::shade(&scene, &m, s, o.each_mut().map(|c| &mut c[..]));
        let t = phong::tiles::shade(&scene, &m, s, 2, o.each_mut().map(|c| &mut c[..]));
        assert_eq!(format!("{r:?}"), format!("{t:?}"));
        assert!(
            r.is_ok() || o.iter().flatten().all(|&x| x == 7.0),
            "nothing written"
        );
        r
    };
    let short = [1.0f32; 3];
    for (surf, slice) in [
        (base.with_specular(&short, &one), "specular_amount"),
        (base.with_specular(&one, &short), "specular_power"),
    ] {
        let want = Error::LengthMismatch {
            slice,
            expected: 4,
            found: 3,
        };
        assert_eq!(run(&surf), Err(want), "{slice}");
    }
    for (bad, slice, value, max) in [
        ([1.0, -0.5, 1.0, 1.0], "specular_amount", -0.5, f32::MAX),
        (
            [1.0, 1.0, f32::INFINITY, 1.0],
            "specular_amount",
            f32::INFINITY,
            f32::MAX,
        ),
        ([1.0, 1.0, 1.0, 4096.5], "specular_power", 4096.5, 4096.0),
        ([-1.0, 1.0, 1.0, 1.0], "specular_power", -1.0, 4096.0),
    ] {
        let s = if slice == "specular_amount" {
            base.with_specular(&bad, &one)
        } else {
            base.with_specular(&one, &bad)
        };
        let index = bad.iter().position(|&x| x == value).unwrap();
        assert_eq!(
            run(&s),
            Err(Error::PointOutOfRange {
                slice,
                index,
                value,
                min: 0.0,
                max
            })
        );
    }
    let nan = [1.0, 1.0, f32::NAN, 1.0];
    let e = run(&base.with_specular(&one, &nan)).unwrap_err();
    assert!(
        matches!(e, Error::PointOutOfRange { index: 2, .. }),
        "{e:?}"
    );
    assert_eq!(
        Error::PointOutOfRange {
            slice: "specular_power",
            index: 3,
            value: 5000.0,
            min: 0.0,
            max: 4096.0
        }
        .to_string(),
        "specular_power[3] is 5000, outside [0, 4096]"
    );
    // Either field alone is fine; the ends of the ranges are valid.
    let ok = [0.0f32, 4096.0, 1.0, 0.5];
    assert_eq!(
        run(&Surfaces {
            specular_power: Some(&ok),
            ..base
        }),
        Ok(())
    );
    assert_eq!(
        run(&Surfaces {
            specular_amount: Some(&ok),
            ..base
        }),
        Ok(())
    );
}

/// No per-point data: the same bits as before (the field defaults change nothing).
#[test]
fn without_per_point_data_nothing_changes() {
    let (lights, m) = one_light(0.3, 16.5);
    let scene = phong::Scene::new(&lights, EYE);
    let x: Vec<f32> = (0..37).map(|i| i as f32 * 0.03).collect();
    let (z, one) = (vec![0.0f32; 37], vec![1.0f32; 37]);
    let base = Surfaces::new([&x, &z, &z], [&z, &z, &one]);
    let with = base.with_specular(&one, &[16.5; 37]);
    let mut a = [vec![0.0f32; 37], vec![0.0; 37], vec![0.0; 37]];
    let mut b = a.clone();
    batch::shade_lanes::<f32>(&scene, &m, &base, a.each_mut().map(|c| &mut c[..])).unwrap();
    batch::shade_lanes::<f32>(&scene, &m, &with, b.each_mut().map(|c| &mut c[..])).unwrap();
    // f32 lanes: the per-point power is libm's powf too, and an amount of 1 is exact.
    assert_eq!(a, b);
}

//! Run-time dispatch: the level the CPU reports, and the agreement between levels (bit for bit
//! where no `pow` polynomial runs; the documented bound elsewhere is `tests/batch.rs`'s).

use phong::batch;
use phong::dispatch::{Isa, Level};
use phong::lanes::Widest;
use phong::strategies::{SceneSpec, SurfaceBatch, scene};
use proptest::prelude::*;

mod common;
use common::fixtures::strategies::with_surfaces;

/// `batch::shade_with(level)`'s output bits, or `batch::shade_lanes::<Widest>`'s for `None`.
fn bits(level: Option<Level>, s: &SceneSpec, b: &SurfaceBatch) -> Vec<u32> {
    let n = b.len();
    let vis = b.visibility_slices();
    let surf = b.surfaces(vis.as_deref());
    let mut out = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
    let scene = s.scene();
    let o = out.each_mut().map(|c| &mut c[..]);
    match level {
        Some(l) => batch::shade_with(l, &scene, &s.material, &surf, o),
        None => batch::shade_lanes::<Widest>(&scene, &s.material, &surf, o),
    }
    .expect("valid input");
    out.iter().flatten().map(|x| x.to_bits()).collect()
}

/// Every level up to the CPU's (a level it lacks is the best below it).
fn levels() -> Vec<Level> {
    [Isa::Baseline, Isa::Avx2Fma, Isa::Avx512]
        .into_iter()
        .map(|i| Level::detect().at_most(i))
        .collect()
}

/// The same scene with every exponent an integer in `0..=128` (`Exponent::integer`): then no
/// `pow` polynomial runs (squaring only), and nothing in the kernels may round differently
/// between levels.
fn integer_exponents(mut s: SceneSpec) -> SceneSpec {
    let int = |n: f32| n.round().min(128.0);
    s.material.shininess = int(s.material.shininess);
    if let Some(b) = s.back.as_mut() {
        b.shininess = int(b.shininess);
    }
    for l in &mut s.lights {
        if let Some(spot) = l.spot.as_mut() {
            spot.exponent = int(spot.exponent);
        }
    }
    s
}

#[test]
fn detect_is_what_the_cpu_reports() {
    let l = Level::detect();
    assert_eq!(Level::detect(), l, "cached: the same answer every time");
    #[cfg(target_arch = "x86_64")]
    {
        use std::is_x86_feature_detected as has;
        let avx2 = has!("avx2") && has!("fma");
        let avx512 =
            avx2 && has!("avx512f") && has!("avx512dq") && has!("avx512vl") && has!("avx512bw");
        let want = if avx512 {
            Isa::Avx512
        } else if avx2 {
            Isa::Avx2Fma
        } else {
            Isa::Baseline
        };
        assert_eq!(l.isa(), want);
    }
    #[cfg(not(target_arch = "x86_64"))]
    assert_eq!(l, Level::BASELINE);
    assert!(
        Level::compiled().isa() <= l.isa(),
        "the build's own features are the CPU's"
    );
    assert_eq!(Level::detect_or_baseline(), l);
}

#[test]
fn at_most_never_raises() {
    let best = Level::detect();
    for isa in [Isa::Baseline, Isa::Avx2Fma, Isa::Avx512] {
        let l = best.at_most(isa);
        assert_eq!(l.isa(), best.isa().min(isa));
    }
    assert_eq!(Level::BASELINE.at_most(Isa::Avx512), Level::BASELINE);
    // SAFETY: the baseline runs on every CPU the build targets.
    let b = unsafe { Level::new_unchecked(Isa::Baseline) };
    assert_eq!(b, Level::BASELINE);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// The baseline level is `shade_lanes::<Widest>`, bit for bit.
    #[test]
    fn baseline_is_the_widest_lanes((s, b) in with_surfaces(scene(0..=20), 0..=67)) {
        prop_assert_eq!(bits(Some(Level::BASELINE), &s, &b), bits(None, &s, &b));
    }

    /// With integer exponents every level gives the same bits: only the `pow` polynomial may
    /// round differently between them.
    #[test]
    fn levels_agree_bit_for_bit_without_the_polynomial((s, b) in with_surfaces(scene(0..=20).prop_map(integer_exponents), 0..=67)) {
        let want = bits(Some(Level::BASELINE), &s, &b);
        for l in levels() {
            prop_assert_eq!(&bits(Some(l), &s, &b), &want, "level {:?}", l.isa());
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    /// Every color material mode, with per-point occlusion and GL's clamp, gives the same bits
    /// at every level (integer exponents), and the baseline is `shade_lanes::<Widest>`'s.
    #[test]
    fn color_material_occlusion_and_clamp_at_every_level(
        (s, b) in with_surfaces(scene(0..=20).prop_map(integer_exponents), 0..=67),
        mode in phong::strategies::color_material(),
        clamp in any::<bool>(),
        ao in 0.0f32..=1.0,
    ) {
        let n = b.len();
        let occlusion: Vec<f32> = (0..n).map(|i| (ao + i as f32 * 0.137) % 1.0).collect();
        let vis = b.visibility_slices();
        let surf = b.surfaces(vis.as_deref()).with_occlusion(&occlusion);
        let scene = s.scene().with_color_material(mode).with_clamp_color(clamp);
        let run = |level: Option<Level>| {
            let mut out = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
            let o = out.each_mut().map(|c| &mut c[..]);
            match level {
                Some(l) => batch::shade_with(l, &scene, &s.material, &surf, o),
                None => batch::shade_lanes::<Widest>(&scene, &s.material, &surf, o),
            }
            .expect("valid input");
            out.iter().flatten().map(|x| x.to_bits()).collect::<Vec<u32>>()
        };
        let want = run(None);
        prop_assert_eq!(&run(Some(Level::BASELINE)), &want);
        for l in levels() {
            prop_assert_eq!(&run(Some(l)), &want, "level {:?}", l.isa());
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// `transform_normals_with` at every level is `NormalMatrix::transform` on each normal, bit
    /// for bit (the tail of a partial lane group included).
    #[test]
    fn transform_normals_is_the_scalar_transform_at_every_level(
        m in proptest::array::uniform9(-4.0f32..4.0),
        normals in proptest::collection::vec(proptest::array::uniform3(-2.0f32..2.0), 0..=67),
    ) {
        let mat = glam::Mat3::from_cols_array(&m);
        let Ok(nm) = phong::NormalMatrix::from_mat3(mat) else {
            return Ok(());
        };
        let want: Vec<u32> = normals
            .iter()
            .flat_map(|&n| {
                let t = nm.transform(glam::Vec3::from_array(n));
                [t.x, t.y, t.z]
            })
            .map(f32::to_bits)
            .collect();
        for l in levels() {
            let mut c = [0, 1, 2].map(|k| normals.iter().map(|n| n[k]).collect::<Vec<f32>>());
            batch::transform_normals_with(l, &nm, c.each_mut().map(|v| &mut v[..])).expect("same lengths");
            let got: Vec<u32> = (0..normals.len())
                .flat_map(|i| [c[0][i], c[1][i], c[2][i]])
                .map(f32::to_bits)
                .collect();
            prop_assert_eq!(&got, &want, "level {:?}", l.isa());
        }
    }
}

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
        // Every feature the kernels are compiled with, implied ones included (`f16c` from
        // `avx512f`; `avx` down to `sse3` from `avx2`): `Isa::target_features`.
        let avx2 = has!("avx2")
            && has!("fma")
            && has!("avx")
            && has!("sse4.2")
            && has!("sse4.1")
            && has!("ssse3")
            && has!("sse3");
        let avx512 = avx2
            && has!("avx512f")
            && has!("avx512dq")
            && has!("avx512vl")
            && has!("avx512bw")
            && has!("f16c");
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

/// The target features `rustc` turns on for `-C target-feature=+f` for each `f` of `features`
/// (on x86_64), less those of the plain target: what a function compiled with
/// `#[target_feature(enable = ...)]` of that list may use.
#[cfg(target_arch = "x86_64")]
fn implied_by(features: &[&str]) -> std::collections::BTreeSet<String> {
    let cfg = |flags: &[String]| -> std::collections::BTreeSet<String> {
        let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
        let out = std::process::Command::new(rustc)
            .args(["--print", "cfg", "--target", "x86_64-unknown-linux-gnu"])
            .args(flags)
            .output()
            .expect("rustc runs");
        assert!(out.status.success(), "rustc --print cfg {flags:?} failed");
        String::from_utf8_lossy(&out.stdout)
            .lines()
            .filter_map(|l| l.strip_prefix("target_feature=\""))
            .map(|f| f.trim_end_matches('"').to_string())
            .collect()
    };
    let base = cfg(&[]);
    let plus: Vec<String> = features.iter().map(|f| format!("+{f}")).collect();
    let with = cfg(&["-C".into(), format!("target-feature={}", plus.join(","))]);
    with.difference(&base).cloned().collect()
}

/// `Isa::target_features` (the list `#[target_feature]` enables, `Level::detect` checks and
/// `Level::new_unchecked`'s contract names) is closed under rustc's implications: no feature
/// the compiler may use in a kernel is missing from what a caller must check. (`avx512f`
/// implies `f16c`, which the contract once left out.)
#[cfg(all(target_arch = "x86_64", not(miri)))]
#[test]
fn target_features_are_all_that_rustc_implies() {
    for isa in [Isa::Avx2Fma, Isa::Avx512] {
        let listed: std::collections::BTreeSet<String> = isa
            .target_features()
            .iter()
            .map(|f| (*f).to_string())
            .collect();
        assert_eq!(implied_by(isa.target_features()), listed, "{isa:?}");
    }
    assert!(Isa::Baseline.target_features().is_empty());
    assert!(Isa::Avx512.target_features().contains(&"f16c"));
    let lower: std::collections::BTreeSet<&str> =
        Isa::Avx2Fma.target_features().iter().copied().collect();
    assert!(
        lower
            .iter()
            .all(|f| Isa::Avx512.target_features().contains(f)),
        "a CPU with a level has every level below it"
    );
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

/// `batch::shade_lanes::<L>`'s output bits.
fn lane_bits<L: phong::Lane>(s: &SceneSpec, b: &SurfaceBatch) -> Vec<u32> {
    let n = b.len();
    let vis = b.visibility_slices();
    let surf = b.surfaces(vis.as_deref());
    let mut out = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
    let o = out.each_mut().map(|c| &mut c[..]);
    batch::shade_lanes::<L>(&s.scene(), &s.material, &surf, o).expect("valid input");
    out.iter().flatten().map(|x| x.to_bits()).collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// `Single` (the lanes of `batch::shade` on targets without SIMD) computes what each lane
    /// of `f32x4` computes, bit for bit: with integer exponents on every target, and with any
    /// exponent where `wide`'s `mul_add` does not fuse (x86 without FMA, the default build).
    #[test]
    fn single_lanes_are_the_simd_lanes((s, b) in with_surfaces(scene(0..=20), 0..=67), integer in any::<bool>()) {
        let fused = cfg!(any(target_feature = "fma", target_arch = "aarch64"));
        let s = if integer || fused { integer_exponents(s) } else { s };
        prop_assert_eq!(
            lane_bits::<phong::lanes::Single>(&s, &b),
            lane_bits::<phong::wide::f32x4>(&s, &b)
        );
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

proptest! {
    #![proptest_config(ProptestConfig::with_cases(if cfg!(miri) { 2 } else { 64 }))]

    /// `tiles::shade_with` at every level is `batch::shade_with` at that level (one row of at
    /// most 67 points and 20 lights, 8 with visibility: every tile takes one pass, so bit for
    /// bit, a zero's sign aside).
    #[test]
    fn tiles_at_every_level_are_the_batch_at_that_level((s, b) in with_surfaces(scene(0..=20), 1..=67)) {
        prop_assume!(b.visibility.is_none() || s.lights.len() <= 8);
        let n = b.len();
        let vis = b.visibility_slices();
        let surf = b.surfaces(vis.as_deref());
        let scene = s.scene();
        for l in levels() {
            let mut tiled = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
            phong::tiles::shade_with(l, &scene, &s.material, &surf, n, tiled.each_mut().map(|c| &mut c[..]))
                .expect("valid input");
            let mut flat = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
            batch::shade_with(l, &scene, &s.material, &surf, flat.each_mut().map(|c| &mut c[..]))
                .expect("valid input");
            for (t, f) in tiled.iter().flatten().zip(flat.iter().flatten()) {
                prop_assert!(t.to_bits() == f.to_bits() || (*t == 0.0 && *f == 0.0), "{:?}: {} != {}", l.isa(), t, f);
            }
        }
    }

    /// `encode::rgba8_at` at every level is the channels' `srgb8_at` codes at that level, and
    /// the alpha byte.
    #[test]
    fn rgba8_at_every_level_is_the_channel_codes(
        rgb in proptest::array::uniform3(proptest::collection::vec(-0.5f32..2.0, 17)),
        alpha in any::<u8>(),
    ) {
        for l in levels() {
            let tone = phong::encode::ToneMap::Reinhard;
            let chans = [&rgb[0][..], &rgb[1][..], &rgb[2][..]];
            let mut px = vec![[0u8; 4]; 17];
            phong::encode::rgba8_at(l, chans, alpha, tone, &mut px).expect("same lengths");
            for (c, ch) in chans.iter().enumerate() {
                let mut codes = vec![0u8; 17];
                phong::encode::srgb8_at(l, ch, tone, &mut codes).expect("same lengths");
                for i in 0..17 {
                    prop_assert_eq!(px[i][c], codes[i], "{:?} pixel {} channel {}", l.isa(), i, c);
                    prop_assert_eq!(px[i][3], alpha);
                }
            }
        }
    }
}

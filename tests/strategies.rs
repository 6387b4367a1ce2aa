//! The strategies a harness narrows to what its renderer implements: every value drawn has
//! exactly the allowed kinds, is valid, and is drawn without filtering (proptest's default
//! reject limits, which a `prop_filter` on `strategies::scene` used to exhaust).

use phong::strategies::{
    AttenuationKinds, LightOptions, MaterialOptions, SceneOptions, SceneSpec, color, float_in,
    gl_light, gl_scene, light_from, scene_from,
};
use phong::{Attenuation, Light, Source, Specular, SpotEdge, Viewer};
use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::TestRunner;

fn attenuation_kind(a: &Attenuation) -> &'static str {
    if *a == Attenuation::NONE {
        "none"
    } else if a.radius().is_some() {
        "windowed"
    } else if a.is_clamped() {
        "clamped or range"
    } else {
        "unclamped"
    }
}

fn is_gl(l: &Light) -> bool {
    l.spot_edge == SpotEdge::Hard
        && matches!(attenuation_kind(&l.attenuation), "none" | "unclamped")
}

fn valid(s: &SceneSpec) -> bool {
    s.scene().validate().is_ok() && s.material.validate().is_ok()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(500))]

    #[test]
    fn blinn_phong_scenes_are_plain(s in scene_from(SceneOptions::blinn_phong(), color())) {
        prop_assert!(valid(&s));
        prop_assert_eq!(s.specular, Specular::BlinnPhong);
        prop_assert!(matches!(s.viewer, Viewer::Local(_)));
        prop_assert!(!s.two_sided && s.back.is_none());
        prop_assert!((1..=8).contains(&s.lights.len()));
        for l in &s.lights {
            prop_assert!(matches!(l.source, Source::Point(_)));
            prop_assert!(l.spot.is_none() && l.ambient == glam::Vec3::ZERO);
            prop_assert!(matches!(attenuation_kind(&l.attenuation), "none" | "clamped or range"));
        }
    }

    #[test]
    fn gl_scenes_have_only_gl_lights(s in gl_scene(1..=8), l in gl_light()) {
        prop_assert!(valid(&s));
        prop_assert!(s.material.shininess <= 128.0, "GL's shininess range: {:?}", s.material);
        prop_assert_eq!(s.specular, Specular::BlinnPhong);
        prop_assert!(s.lights.iter().all(is_gl));
        prop_assert!(is_gl(&l) && l.validate().is_ok());
    }

    #[test]
    fn each_option_is_honoured(
        directional in any::<bool>(),
        infinite in any::<bool>(),
        two_sided in any::<bool>(),
        fractional in any::<bool>(),
        seed in any::<u64>(),
    ) {
        // Options drawn at random, then a scene drawn from them.
        let options = SceneOptions {
            lights: 2..=3,
            light: LightOptions {
                point: !directional,
                directional,
                attenuation: AttenuationKinds { windowed: true, ..AttenuationKinds::NONE },
                spot: false,
                smooth_edge: false,
                ambient: false,
            },
            specular: vec![Specular::Phong],
            local_viewer: !infinite,
            infinite_viewer: infinite,
            one_sided: !two_sided,
            two_sided,
            back_material: true,
            material: MaterialOptions {
                shininess: 8.0..=16.5,
                fractional_shininess: fractional,
                colors: 0.25..=0.5,
                emission: false,
            },
        };
        let mut runner = proptest::test_runner::TestRunner::new_with_rng(
            ProptestConfig::default(),
            proptest::test_runner::TestRng::from_seed(
                proptest::test_runner::RngAlgorithm::ChaCha,
                &[seed.to_le_bytes(), [0; 8], [0; 8], [0; 8]].concat(),
            ),
        );
        let s = scene_from(options, color()).new_tree(&mut runner).unwrap().current();
        prop_assert!(valid(&s));
        prop_assert_eq!(s.specular, Specular::Phong);
        prop_assert_eq!(s.two_sided, two_sided);
        prop_assert_eq!(matches!(s.viewer, Viewer::Infinite(_)), infinite);
        prop_assert!((2..=3).contains(&s.lights.len()));
        for m in std::iter::once(&s.material).chain(s.back.as_ref()) {
            prop_assert!((8.0..=16.5).contains(&m.shininess), "{m:?}");
            prop_assert!(fractional || m.shininess.fract() == 0.0, "{m:?}");
            prop_assert_eq!(m.emissive, glam::Vec3::ZERO);
            for c in [m.ambient, m.diffuse, m.specular] {
                prop_assert!(c.cmpge(glam::Vec3::splat(0.25)).all() && c.cmple(glam::Vec3::splat(0.5)).all(), "{m:?}");
            }
        }
        for l in &s.lights {
            prop_assert_eq!(matches!(l.source, Source::Directional(_)), directional);
            if !directional {
                prop_assert_eq!(attenuation_kind(&l.attenuation), "windowed");
            }
        }
    }
}

#[test]
#[should_panic(expected = "no viewer")]
fn an_empty_choice_is_reported_when_the_strategy_is_made() {
    let _ = scene_from(
        SceneOptions {
            local_viewer: false,
            infinite_viewer: false,
            ..SceneOptions::default()
        },
        color(),
    );
}

#[test]
#[should_panic(expected = "neither point nor directional")]
fn a_light_of_no_kind_is_reported() {
    let _ = light_from(
        LightOptions {
            point: false,
            directional: false,
            ..LightOptions::default()
        },
        color(),
    );
}

/// `n` values drawn from `s`, each shrunk as far as it goes when `shrink`.
fn draws(s: &impl Strategy<Value = f32>, n: usize, shrink: bool) -> Vec<f32> {
    let mut runner = TestRunner::default();
    (0..n)
        .map(|_| {
            let mut t = s.new_tree(&mut runner).unwrap();
            while shrink && t.simplify() {}
            t.current()
        })
        .collect()
}

/// `1 - 2⁻²⁴ ..= 1 + 2⁻²³` holds three floats, and proptest's own `a..=b` steps down from `b`
/// by `2⁻²³` to `1 - 2⁻²³`, below `a`: about one draw in eight reaches its clamp, whose debug
/// assertion fails. `float_in` draws every one of the three and nothing else; and it shrinks
/// to the end nearest zero, as proptest's ranges do (seen on a wider range: proptest's binary
/// search stops a float short of it in one this narrow, mirrored or not).
#[test]
fn float_in_draws_a_range_proptest_clamps_without_panicking() {
    let (a, b) = (1.0 - f32::EPSILON / 2.0, 1.0 + f32::EPSILON);
    let got = draws(&float_in(a..=b), 400, false);
    for want in [a, 1.0, b] {
        assert!(got.contains(&want), "{want} never drawn");
    }
    assert!(got.iter().all(|x| [a, 1.0, b].contains(x)), "{got:?}");
    let open = draws(&float_in(a..b), 400, false);
    assert!(open.contains(&a) && open.contains(&1.0) && !open.contains(&b));
    assert!(
        draws(&float_in(0.05..3.0), 20, true)
            .iter()
            .all(|&x| x == 0.05)
    );
    assert!(
        draws(&float_in(-3.0..=-0.05), 20, true)
            .iter()
            .all(|&x| x == -0.05)
    );
}

proptest! {
    /// Every value of `float_in(a..b)` is in `[a, b)` and of `float_in(a..=b)` in `[a, b]`,
    /// over ends of any sign and magnitude.
    #[test]
    fn float_in_stays_in_its_range(
        (a, b) in (-1e6f32..1e6, -1e6f32..1e6)
            .prop_filter("not empty", |(a, b)| a != b)
            .prop_map(|(a, b)| (a.min(b), a.max(b))),
    ) {
        for x in draws(&float_in(a..b), 64, false) {
            prop_assert!(a <= x && x < b, "{x} not in {a}..{b}");
        }
        for x in draws(&float_in(a..=b), 64, false) {
            prop_assert!(a <= x && x <= b, "{x} not in {a}..={b}");
        }
    }
}

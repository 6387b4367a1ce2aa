//! `Debug` of the public values and the strategies' specs is the Rust that builds them: one
//! line, also under `{:#?}` (proptest prints failing cases with it), through the public
//! constructors. Each case below is written twice: as code, and as the text its `Debug` must
//! print; since the text is the code, a printed failure pastes into a regression test.

use glam::Vec3;
use phong::strategies::{SceneSpec, SurfaceBatch, scene, surfaces};
use phong::{Attenuation, ColorMaterial, Light, Material, Scene, Specular, Spot, SpotEdge, Viewer};
use proptest::prelude::*;
use proptest::strategy::ValueTree;

/// `$value`'s `Debug`, plain and alternate, is `$text`, and `$text` is how `$value` is written.
macro_rules! prints_as_itself {
    ($value:expr) => {{
        let v = $value;
        let text = stringify!($value)
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ");
        // `stringify!` spaces tokens its own way: compare without the spaces it adds.
        let squash = |s: &str| s.replace(' ', "");
        assert_eq!(squash(&format!("{v:?}")), squash(&text), "{v:?}");
        assert_eq!(
            format!("{v:#?}"),
            format!("{v:?}"),
            "one line under {{:#?}}"
        );
        v
    }};
}

#[test]
fn values_print_as_the_rust_that_builds_them() {
    prints_as_itself!(Attenuation::NONE);
    prints_as_itself!(Attenuation::new(1.0, 0.09, 0.032).unwrap());
    prints_as_itself!(Attenuation::unclamped(0.5, 0.0, 0.25).unwrap());
    prints_as_itself!(Attenuation::windowed(2.5).unwrap());
    prints_as_itself!(Light::point(
        Vec3::new(1.0, 2.0, -3.5),
        Vec3::ONE,
        Attenuation::NONE
    ));
    prints_as_itself!(Light::directional(Vec3::Z, Vec3::splat(0.5)));
    prints_as_itself!(
        Light::point(
            Vec3::ZERO,
            Vec3::new(0.25, 0.5, 1.0),
            Attenuation::windowed(4.0).unwrap()
        )
        .with_ambient(Vec3::splat(0.1))
        .with_spot(Spot {
            direction: Vec3::NEG_Z,
            cos_cutoff: 0.5,
            exponent: 8.0
        })
        .with_smooth_edge(0.75)
    );
    prints_as_itself!(Light {
        specular: Vec3::ZERO,
        ..Light::point(Vec3::X, Vec3::ONE, Attenuation::NONE)
    });
    prints_as_itself!(Material::GL_DEFAULT);
    prints_as_itself!(Material {
        diffuse: Vec3::new(0.5, 0.25, 1.0),
        shininess: 32.5,
        ..Material::GL_DEFAULT
    });
    prints_as_itself!(Material {
        emissive: Vec3::splat(0.1),
        ambient: Vec3::ONE,
        diffuse: Vec3::X,
        specular: Vec3::splat(1e-7),
        shininess: 128.0
    });
    prints_as_itself!(Viewer::Infinite(Vec3::new(0.1, 0.2, 1.0)));
    prints_as_itself!(Specular::NormalizedBlinnPhong);
    prints_as_itself!(ColorMaterial::Diffuse);
    prints_as_itself!(SpotEdge::Smooth { cos_inner: 0.9 });
    prints_as_itself!(Scene::new(&[], Viewer::Local(Vec3::ZERO)));
    prints_as_itself!(Scene {
        lights: &[Light::directional(Vec3::Y, Vec3::ONE)],
        ambient: Vec3::splat(0.2),
        two_sided: true,
        color_material: ColorMaterial::Emission,
        clamp_color: true,
        ..Scene::new(&[], Viewer::Infinite(Vec3::Z))
    });
    // Floats read back as the same bits: `0.1`, `1e-7`, `-0.0`, `f32::MAX`, NaN as `f32::NAN`.
    let m = Material {
        specular: Vec3::new(0.1, -0.0, f32::MAX),
        shininess: f32::NAN,
        ..Material::GL_DEFAULT
    };
    assert_eq!(
        format!("{m:?}"),
        "Material { specular: Vec3::new(0.1, -0.0, 3.4028235e38), shininess: f32::NAN, ..Material::GL_DEFAULT }"
    );
}

/// A drawn scene's text is short (a light is at most about 400 characters, on one line, where glam's
/// pretty `Debug` took about 100 lines) and reads as its constructors.
#[test]
fn drawn_cases_print_short() {
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    for _ in 0..50 {
        let s: SceneSpec = scene(1..=4).new_tree(&mut runner).unwrap().current();
        let text = format!("{s:#?}");
        assert!(!text.contains('\n'), "{text}");
        assert!(
            text.len() <= 900 + 400 * s.lights.len(),
            "{} characters: {text}",
            text.len()
        );
        assert!(text.starts_with("SceneSpec { lights: vec![Light"), "{text}");
        assert!(!text.contains("kind:") && !text.contains("Vec3("), "{text}");
        let b: SurfaceBatch = surfaces(1..=3, s.lights.len())
            .new_tree(&mut runner)
            .unwrap()
            .current();
        let text = format!("{b:#?}");
        assert!(
            text.starts_with("SurfaceBatch { position: [vec![") && !text.contains('\n'),
            "{text}"
        );
    }
}

/// The printed spec, pasted, is the spec.
#[test]
fn a_printed_spec_pastes_back() {
    let spec = SceneSpec {
        lights: vec![Light::point(
            Vec3::new(0.5, 1.0, 2.0),
            Vec3::new(1.0, 0.9, 0.7),
            Attenuation::new(1.0, 0.1, 0.01).unwrap(),
        )],
        ambient: Vec3::splat(0.2),
        viewer: Viewer::Local(Vec3::new(0.0, 0.5, 4.0)),
        specular: Specular::BlinnPhong,
        two_sided: false,
        back: None,
        material: Material {
            ambient: Vec3::new(0.09, 0.05, 0.02),
            diffuse: Vec3::new(0.63, 0.35, 0.14),
            specular: Vec3::splat(0.4),
            shininess: 16.0,
            ..Material::GL_DEFAULT
        },
    };
    assert_eq!(
        format!("{spec:?}"),
        "SceneSpec { lights: vec![Light::point(Vec3::new(0.5, 1.0, 2.0), Vec3::new(1.0, 0.9, 0.7), \
         Attenuation::new(1.0, 0.1, 0.01).unwrap())], ambient: Vec3::splat(0.2), viewer: \
         Viewer::Local(Vec3::new(0.0, 0.5, 4.0)), specular: Specular::BlinnPhong, two_sided: false, \
         back: None, material: Material { ambient: Vec3::new(0.09, 0.05, 0.02), diffuse: \
         Vec3::new(0.63, 0.35, 0.14), specular: Vec3::splat(0.4), shininess: 16.0, \
         ..Material::GL_DEFAULT } }"
    );
    let batch = SurfaceBatch {
        position: [vec![0.0, 0.5], vec![0.0, -1.0], vec![0.25, 0.0]],
        normal: [vec![0.0, 0.6], vec![0.0, 0.0], vec![1.0, 0.8]],
        albedo: None,
        visibility: Some(vec![vec![1.0, 0.5]]),
    };
    assert_eq!(
        format!("{batch:#?}"),
        "SurfaceBatch { position: [vec![0.0, 0.5], vec![0.0, -1.0], vec![0.25, 0.0]], normal: \
         [vec![0.0, 0.6], vec![0.0, 0.0], vec![1.0, 0.8]], albedo: None, visibility: \
         Some(vec![vec![1.0, 0.5]]) }"
    );
}

//! `Shader` against `shade_point` and the `f32` batch lanes: bit for bit, with and without
//! visibility, with more lights than it prepares up front; and its errors.

use glam::Vec3;
use phong::batch;
use phong::strategies::scene;
use phong::{Error, Light, Material, Scene, Shader, Viewer};
use proptest::prelude::*;

mod common;
use common::fixtures::strategies::with_surfaces;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn shader_is_bit_identical_to_shade_point_and_f32_lanes((s, b) in with_surfaces(scene(0..=20), 1..=9)) {
        let sc = s.scene();
        let shader = Shader::new(&sc, &s.material).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let n = b.len();
        let vis = b.visibility_slices();
        let mut o = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        {
            batch::shade_lanes::<f32>(&sc, &s.material, &b.surfaces(vis.as_deref()), o.each_mut().map(|c| &mut c[..])).unwrap();
        }
        let ones = vec![1.0f32; sc.lights.len()];
        for i in 0..n {
            let (p, nrm, albedo) = b.point(i);
            let want = phong::shade_point(&sc, &s.material, p, nrm, albedo);
            let got = shader.shade(p, nrm, albedo);
            prop_assert_eq!(got.to_array().map(f32::to_bits), want.to_array().map(f32::to_bits));
            let (sp, ss) = phong::shade_point_split(&sc, &s.material, p, nrm, albedo);
            let (gp, gs) = shader.shade_split(p, nrm, albedo);
            prop_assert_eq!((gp.to_array().map(f32::to_bits), gs.to_array().map(f32::to_bits)),
                (sp.to_array().map(f32::to_bits), ss.to_array().map(f32::to_bits)));
            let all = shader.shade_visible(p, nrm, albedo, &ones).unwrap();
            prop_assert_eq!(all.to_array().map(f32::to_bits), want.to_array().map(f32::to_bits));
            // With the batch's visibility: the f32 batch lanes' result, bit for bit.
            let v: Vec<f32> = match &vis {
                Some(v) => v.iter().map(|l| l[i]).collect(),
                None => ones.clone(),
            };
            let gv = shader.shade_visible(p, nrm, albedo, &v).unwrap();
            let bv = Vec3::new(o[0][i], o[1][i], o[2][i]);
            prop_assert_eq!(gv.to_array().map(f32::to_bits), bv.to_array().map(f32::to_bits));
        }
    }

    /// Every light of one kind (the uniform, pipelined kernel): still `shade_point`'s bits.
    #[test]
    fn uniform_lights_are_bit_identical_to_shade_point((s, b) in with_surfaces(scene(1..=20).prop_map(|mut s| {
        let first = s.lights[0];
        for (i, l) in s.lights.iter_mut().enumerate() {
            // The same kind: positions moved, colors kept (each light keeps its own values).
            *l = Light { source: first.source, attenuation: first.attenuation, spot: first.spot,
                spot_edge: first.spot_edge, ..*l };
            if let phong::Source::Point(p) = &mut l.source {
                *p += Vec3::splat(i as f32 * 0.25);
            }
        }
        s.back = None;
        s
    }), 1..=9)) {
        let sc = s.scene();
        let shader = Shader::new(&sc, &s.material).map_err(|e| TestCaseError::fail(e.to_string()))?;
        for i in 0..b.len() {
            let (p, nrm, albedo) = b.point(i);
            let want = phong::shade_point(&sc, &s.material, p, nrm, albedo);
            let got = shader.shade(p, nrm, albedo);
            prop_assert_eq!(got.to_array().map(f32::to_bits), want.to_array().map(f32::to_bits));
        }
    }
}

#[test]
fn shader_errors() {
    let lights = [Light::point(Vec3::ONE, Vec3::ONE, phong::Attenuation::NONE); 2];
    let scene = Scene::new(&lights, Viewer::Local(Vec3::Z));
    let bad = Material {
        shininess: f32::NAN,
        ..Material::GL_DEFAULT
    };
    assert!(matches!(
        Shader::new(&scene, &bad),
        Err(Error::NotFinite { .. })
    ));
    let too_shiny = Material {
        shininess: phong::pow::MAX_EXPONENT * 1.5,
        ..Material::GL_DEFAULT
    };
    assert!(matches!(
        Shader::new(&scene, &too_shiny),
        Err(Error::OutOfRange { .. })
    ));
    let shader = Shader::new(&scene, &Material::GL_DEFAULT).unwrap();
    assert_eq!(
        shader.shade_visible(Vec3::ZERO, Vec3::Z, Vec3::ONE, &[1.0]),
        Err(Error::VisibilityCount {
            expected: 2,
            found: 1
        })
    );
}

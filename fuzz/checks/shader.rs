//! The `shader` target: a [`BatchCase`] (scene, material, points) shaded one point at a time
//! by a [`Shader`] ([`check`]), against `shade_point`, the `f32` batch lanes and the `f64`
//! reference model.
//!
//! # Properties
//! - `Shader::new` fails exactly where `Scene::validate` or `Material::validate` does, with
//!   their error;
//! - `Shader::shade` and `Shader::shade_split` are `shade_point` and `shade_point_split`, bit
//!   for bit, for every point (in the domain or not);
//! - `Shader::shade_visible` with every visibility 1 is `Shader::shade`, bit for bit; with the
//!   case's visibility it is `batch::shade_lanes::<f32>`'s result with that visibility, bit for
//!   bit, and, for points of `batch_shade`'s finite domain, within `shade_point`'s bound of the
//!   `f64` model with the lights' diffuse and specular terms scaled by the visibility;
//! - a visibility slice of another length than the lights is `Error::VisibilityCount`.

use phong::glam::Vec3;
use phong::{Error, Shader, batch};
use phong_reference::{excess, tolerance};

use super::batch_shade::{BatchCase, run_total};
use super::read::Reader;
use super::same3;

/// Decodes a case and checks the properties of the module docs.
pub fn check(data: &[u8]) {
    let r = &mut Reader::new(data);
    let short = r.u8() >= 224;
    let case = BatchCase::read(r);
    let scene = case.spec.scene();
    let m = &case.spec.material;
    let valid = scene.validate().and_then(|()| m.validate());
    let shader = match (Shader::new(&scene, m), valid) {
        (Ok(s), Ok(())) => s,
        (Err(e), Err(w)) => {
            assert_eq!(format!("{e:?}"), format!("{w:?}"), "Shader::new's error");
            return;
        }
        (got, want) => panic!("Shader::new: {:?}, validate: {want:?}", got.err()),
    };
    let k = scene.lights.len();
    let ones = vec![1.0f32; k];
    // Mismatched visibility counts are errors.
    let wrong = vec![1.0f32; if short { k.saturating_sub(1) } else { k + 1 }];
    if wrong.len() != k {
        assert_eq!(
            shader.shade_visible(Vec3::ZERO, Vec3::Z, Vec3::ONE, &wrong),
            Err(Error::VisibilityCount {
                expected: k,
                found: wrong.len()
            })
        );
    }
    // The f32 batch lanes with the case's visibility (where its lengths are valid).
    let vis_refs = case.points.visibility_slices();
    let surf = case.points.surfaces(vis_refs.as_deref());
    // (Points whose slices disagree in length are the batch targets' business.)
    let Ok(n) = surf.validate(k) else { return };
    let lanes = run_total("shade_lanes::<f32>", [n; 3], Ok(n), &|o| {
        batch::shade_lanes::<f32>(&scene, m, &surf, o)
    });
    let scene_ok = case.scene_in_domain();
    for i in 0..n {
        let (p, nrm, albedo, vis) = case.point(i);
        let want = phong::shade_point(&scene, m, p, nrm, albedo);
        let got = shader.shade(p, nrm, albedo);
        assert!(
            same3(got, want),
            "point {i}: Shader {got} != shade_point {want}\n{case:?}"
        );
        let (wp, ws) = phong::shade_point_split(&scene, m, p, nrm, albedo);
        let (gp, gs) = shader.shade_split(p, nrm, albedo);
        assert!(
            same3(gp, wp) && same3(gs, ws),
            "point {i}: Shader split ({gp}, {gs}) != shade_point_split ({wp}, {ws})"
        );
        let all = shader
            .shade_visible(p, nrm, albedo, &ones)
            .expect("one visibility per light");
        assert!(
            same3(all, want),
            "point {i}: visibility 1 {all} != shade_point {want}"
        );
        let Some(v) = vis.filter(|v| v.len() == k) else {
            continue;
        };
        let gv = shader
            .shade_visible(p, nrm, albedo, &v)
            .expect("one visibility per light");
        if let Some(o) = &lanes {
            let bv = Vec3::new(o[0][i], o[1][i], o[2][i]);
            assert!(
                same3(gv, bv),
                "point {i}: shade_visible {gv} != f32 lanes {bv}\n{case:?}"
            );
        }
        if !(scene_ok && case.point_in_domain(p, nrm, albedo, Some(&v))) {
            continue;
        }
        let r = phong_reference::reference(&scene, m, p, nrm, albedo, Some(&v), tolerance::SCALAR);
        let total = r.total();
        for c in 0..3 {
            let out = excess(gv[c], total[c], r.magnitude[c]);
            assert!(
                out <= tolerance::SCALAR,
                "point {i} channel {c}: shade_visible {} outside the reference [{}, {}] by {out} U·S\n{case:?}",
                gv[c],
                total[c].lo,
                total[c].hi
            );
        }
    }
}

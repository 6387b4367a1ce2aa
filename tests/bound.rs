//! `phong::error_bound`, the documented tolerance at a point: it agrees with the `f64`
//! reference's statement of the same bound (`S` and the spread of the moved cosines, computed
//! independently), the reference and the lanes meet it, and a harness using it catches a port
//! with an `rsqrt` of two Newton steps that `1e-4 · max(1, |c|)` lets through.

#![allow(clippy::needless_range_loop)]

mod common;

use glam::Vec3;
use phong::batch::{self, Surfaces};
use phong::strategies::{color_material, scene, surface_point};
use phong::{ColorMaterial, PointInputs, Scene};
use proptest::prelude::*;

use common::fixtures::{Rng, glsl};

/// A scene of every kind, a mode, the clamp, a point and an occlusion.
fn case() -> impl Strategy<
    Value = (
        phong::strategies::SceneSpec,
        ColorMaterial,
        bool,
        (Vec3, Vec3, Vec3),
        Option<f32>,
    ),
> {
    (
        scene(1..=6),
        color_material(),
        any::<bool>(),
        surface_point(),
        proptest::option::of(0.0f32..=1.0),
    )
}

/// `error_bound` at one point agrees with the `f64` reference's statement of the same bound:
/// `S`, the spread (how far the reference's interval with every cosine moved by `2⁻¹⁹`
/// reaches from its value with none moved) and `C`; and its tolerances are the documented
/// sums of them.
fn agrees_with_the_reference(
    scene: &Scene,
    m: &phong::Material,
    (p, n, albedo): (Vec3, Vec3, Vec3),
    per_point: common::PerPoint,
) -> Result<(), TestCaseError> {
    let inputs = PointInputs {
        occlusion: per_point.occlusion,
        specular_amount: per_point.amount,
        specular_power: per_point.power,
        ..PointInputs::NONE
    };
    let b = phong::error_bound(scene, m, p, n, albedo, &inputs);
    let unclamped = scene.with_clamp_color(false);
    let at = common::Point {
        p,
        n,
        albedo,
        visibility: None,
        per_point,
    };
    let r = common::reference_per_point(&unclamped, m, at, common::tolerance::SCALAR);
    let r0 = common::reference_per_point(&unclamped, m, at, 0.0);
    let flush = common::flush_magnitude_per_point(scene, m, albedo, at.per_point);
    for c in 0..3 {
        let close = |a: f32, b: f64| (f64::from(a) - b).abs() <= 1e-5 * b.abs() + 1e-30;
        let (moved, exact) = (r.total()[c], r0.total()[c]);
        let width = (moved.hi - exact.lo).max(exact.hi - moved.lo);
        prop_assert!(
            close(b.magnitude[c], r.magnitude[c]),
            "S {c}: {} vs {}",
            b.magnitude[c],
            r.magnitude[c]
        );
        prop_assert!(
            close(b.spread[c], width)
                || (f64::from(b.spread[c]) - width).abs() <= 1e-6 * r.magnitude[c],
            "spread {c}: {} vs {width}",
            b.spread[c]
        );
        prop_assert!(
            close(b.flush[c], flush[c]),
            "C {c}: {} vs {}",
            b.flush[c],
            flush[c]
        );
        // The tolerances are the documented sums of these (the `S` terms twice where the
        // scene clamps): `spread + 2⁻¹⁹ S`, `2⁻¹⁶ S + 2⁻³² C`, and the two added.
        let parts = if scene.clamp_color { 2.0 } else { 1.0 };
        let (s, spread, cc) = (
            f64::from(b.magnitude[c]),
            f64::from(b.spread[c]),
            f64::from(b.flush[c]),
        );
        let reference = spread + s * parts / 524_288.0;
        let lanes = (s / 65_536.0 + cc / 4_294_967_296.0) * parts;
        // Rounded up to `f32` (by 2⁻²⁰ and an ulp; `batch` twice: its parts, then their sum).
        let near = |a: f32, b: f64| {
            let a = f64::from(a);
            a >= b * (1.0 - 1e-7) && a <= b * (1.0 + 4e-6) + 1e-38
        };
        prop_assert!(
            near(b.reference()[c], reference),
            "reference {c}: {} vs {reference}",
            b.reference()[c]
        );
        prop_assert!(
            near(b.lanes()[c], lanes),
            "lanes {c}: {} vs {lanes}",
            b.lanes()[c]
        );
        prop_assert!(
            near(b.batch()[c], reference + lanes),
            "batch {c}: {} vs {}",
            b.batch()[c],
            reference + lanes
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// `S` and the spread are the `f64` reference's: its magnitude, and how far its interval
    /// with every cosine moved by `2⁻¹⁹` reaches from its value with none moved (two
    /// transcriptions of the crate docs' statement).
    #[test]
    fn the_bound_is_the_references(
        (s, mode, clamp, (p, n, albedo), occlusion) in case(),
        amount in proptest::option::of(0.0f32..2.0),
        power in proptest::option::of(0.0f32..200.0),
    ) {
        let scene = s.scene().with_color_material(mode).with_clamp_color(clamp);
        let per_point = common::PerPoint { occlusion, amount, power };
        agrees_with_the_reference(&scene, &s.material, (p, n, albedo), per_point)?;
    }

    /// `shade_point_with` is within `reference()` of the exact model (the reference with no
    /// slack), and `batch::shade` within `batch()` of it and within `lanes()` of
    /// `shade_point_with`.
    #[test]
    fn the_paths_meet_their_bounds((s, mode, clamp, (p, n, albedo), occlusion) in case()) {
        let scene = s.scene().with_color_material(mode).with_clamp_color(clamp);
        let m = &s.material;
        let inputs = PointInputs { occlusion, ..PointInputs::NONE };
        let b = phong::error_bound(&scene, m, p, n, albedo, &inputs);
        let sp = phong::shade_point_with(&scene, m, p, n, albedo, &inputs);
        let one = |v: f32| [v];
        let (px, py, pz) = (one(p.x), one(p.y), one(p.z));
        let (nx, ny, nz) = (one(n.x), one(n.y), one(n.z));
        let (ar, ag, ab) = (one(albedo.x), one(albedo.y), one(albedo.z));
        let occ = occlusion.map(one);
        let mut surf = Surfaces::new([&px, &py, &pz], [&nx, &ny, &nz]).with_albedo([&ar, &ag, &ab]);
        if let Some(o) = &occ {
            surf = surf.with_occlusion(o);
        }
        let mut out = [[0.0f32; 1]; 3];
        batch::shade(&scene, m, &surf, out.each_mut().map(|c| &mut c[..])).unwrap();
        let at = common::Point {
            p,
            n,
            albedo,
            visibility: None,
            per_point: common::PerPoint { occlusion, ..Default::default() },
        };
        let exact = common::reference_per_point(&scene, m, at, 0.0).total();
        for c in 0..3 {
            let outside = |g: f32| exact[c].outside(f64::from(g));
            prop_assert!(outside(sp[c]) <= f64::from(b.reference()[c]), "shade_point {c}: {} vs {:?}, bound {}", sp[c], exact[c], b.reference()[c]);
            prop_assert!(outside(out[c][0]) <= f64::from(b.batch()[c]), "batch {c}");
            prop_assert!((out[c][0] - sp[c]).abs() <= b.lanes()[c], "batch {c} against shade_point");
        }
    }
}

/// The shader, ported: `(point, normal, albedo)` of points on surfaces in front of the
/// eye, deterministic.
fn shader_points(count: usize) -> Vec<(Vec3, Vec3, Vec3)> {
    let mut r = Rng(0x5eed_0020);
    (0..count)
        .map(|_| {
            let p = Vec3::new(r.range(-3.0, 3.0), r.range(-2.0, 2.0), r.range(-7.0, -1.5));
            // Normals facing the eye (mostly), unit in f32.
            let n = (Vec3::new(r.range(-1.0, 1.0), r.range(-1.0, 1.0), r.range(-1.0, 1.0))
                - p.normalize())
            .normalize();
            let albedo = Vec3::new(r.range(0.2, 1.0), r.range(0.2, 1.0), r.range(0.2, 1.0));
            (p, n, albedo)
        })
        .collect()
}

/// A harness with the public bound (`|port − shade_point| <= reference()`) catches a port
/// whose `inversesqrt` is the 0x5f3759df estimate with two Newton steps (about `5e-6` off),
/// which the usual `1e-4 · max(1, |c|)` lets through on every one of 4000 points; the same port
/// with a correctly rounded `1 / sqrt` passes the bound on all of them, with a wide margin.
#[test]
fn the_bound_catches_an_rsqrt_that_1e_4_misses() {
    let lights = glsl::lights();
    let scene = glsl::scene(&lights);
    let m = glsl::material();
    let points = shader_points(4000);
    let (mut caught, mut loose_failures, mut exact_failures) = (0, 0, 0);
    let (mut worst, mut exact_worst) = (0.0f32, 0.0f32);
    for &(p, n, albedo) in &points {
        let want = phong::shade_point(&scene, &m, p, n, albedo);
        let tol = phong::error_bound(&scene, &m, p, n, albedo, &PointInputs::NONE).reference();
        let exact = glsl::port(p, n, albedo, glsl::inversesqrt);
        let fast = glsl::port(p, n, albedo, glsl::rsqrt_two_newton_steps);
        let over = |got: Vec3| (got - want).abs().cmpgt(tol).any();
        exact_failures += usize::from(over(exact));
        caught += usize::from(over(fast));
        let loose = (fast - want)
            .abs()
            .cmpgt(Vec3::splat(1e-4 * want.abs().max_element().max(1.0)));
        loose_failures += usize::from(loose.any());
        let ratio = |got: Vec3| ((got - want).abs() / tol.max(Vec3::splat(1e-30))).max_element();
        worst = worst.max(ratio(fast));
        exact_worst = exact_worst.max(ratio(exact));
    }
    eprintln!(
        "the bound caught the fast rsqrt at {caught} of {} points (worst {worst} of it); \
         1e-4 · max(1, |c|) at {loose_failures}; the careful port's worst: {exact_worst} of it",
        points.len()
    );
    assert_eq!(exact_failures, 0, "the careful port fails the bound");
    assert!(
        exact_worst <= 0.25,
        "the careful port uses {exact_worst} of the bound"
    );
    assert_eq!(
        loose_failures, 0,
        "1e-4 · max(1, |c|) catches the fast rsqrt after all"
    );
    assert!(
        caught >= 40,
        "the bound catches the fast rsqrt at only {caught} of {} points (worst {worst} of the bound)",
        points.len()
    );
}

/// The default scene of the shader, for the record: its one `batch::shade` call is within the
/// public bound of the exact model (`tests/gl.rs` checks it against the shader's own `f64`
/// transcription).
#[test]
fn the_shaders_scene_is_valid() {
    let lights = glsl::lights();
    let scene: Scene = glsl::scene(&lights);
    assert_eq!(scene.color_material, ColorMaterial::Diffuse);
    assert!(scene.validate().is_ok() && glsl::material().validate().is_ok());
    assert!(lights[2].spot.is_some() && lights[3].spot.is_none());
}

/// `2⁻¹⁹`, the documented move of the cosines and distances that `ErrorBound::spread` covers.
const MOVE: f64 = 1.0 / 524_288.0;

/// A material with only lit terms: no emission, no ambient reflection.
fn lit_only(diffuse: Vec3, specular: Vec3, shininess: f32) -> phong::Material {
    phong::Material {
        emissive: Vec3::ZERO,
        ambient: Vec3::ZERO,
        diffuse,
        specular,
        shininess,
    }
}

/// `error_bound`'s spread (red channel) at the origin, normal `n`, white albedo.
fn spread_at_origin(scene: &Scene, m: &phong::Material, n: Vec3) -> f64 {
    let b = phong::error_bound(scene, m, Vec3::ZERO, n, Vec3::ONE, &PointInputs::NONE);
    f64::from(b.spread.x)
}

/// A unit vector of the `xz`-plane at `angle` radians from `+z` toward `+x`.
fn in_xz(angle: f64) -> glam::DVec3 {
    glam::DVec3::new(angle.sin(), 0.0, angle.cos())
}

/// The spread covers the distance and the cosine moved together, where only the far side
/// moves the model: at the kink of a clamped attenuation (`min(1, 1 / (0.5 + 0.5 d))` at
/// `d = 1`, lecture page 18), moving the distance in gives 1 (clamped), moving it out gives
/// `1 / (1 + 2⁻²⁰)`. The model is written here in `f64` from the formula: `I_d · M_d · f_att ·
/// max(N·L, 0)`, the light straight above the point.
#[test]
fn the_spread_covers_a_clamped_attenuation_moved_past_its_kink() {
    let light = phong::Light::point(
        Vec3::Z,
        Vec3::ONE,
        phong::Attenuation::new(0.5, 0.5, 0.0).unwrap(),
    );
    let lights = [light];
    let scene = Scene::new(&lights, phong::Viewer::Infinite(Vec3::Z));
    let m = lit_only(Vec3::ONE, Vec3::ZERO, 1.0);
    let model = |d: f64, cos: f64| (1.0 / (0.5 + 0.5 * d)).min(1.0) * cos.max(0.0);
    let exact = model(1.0, 1.0);
    let far = exact - model(1.0 + MOVE, 1.0 - MOVE);
    let spread = spread_at_origin(&scene, &m, Vec3::Z);
    assert!(
        spread >= far && far > 1.4 * MOVE,
        "spread {spread:e} < the far side's move {far:e} (2⁻¹⁹ = {MOVE:e})"
    );
    approx::assert_relative_eq!(spread, far, max_relative = 1e-5);
}

/// The spread covers Phong's `R·V` moved as far as a normal and a light direction each turned
/// by `2⁻¹⁹` move it: `R = 2 (N·L) N − L` turns by twice the normal's turn and by the light's,
/// so `R·V = cos ψ` moves by up to `3 · 2⁻¹⁹ · sin ψ`. The model is written here in `f64`:
/// `I_s · M_s · (R·V)ⁿ`, evaluated at the turned vectors (every sign), with no diffuse term.
#[test]
fn the_spread_covers_phongs_reflection_with_the_normal_and_light_turned() {
    let (light_angle, shininess) = (-0.5f64, 32.0f32);
    for psi in [0.2f64, 0.35, 0.6] {
        // V at `psi` from R, R the mirror of L about N = +z.
        let (l, v) = (in_xz(light_angle), in_xz(-light_angle + psi));
        let lights = [phong::Light::directional(l.as_vec3(), Vec3::ONE)];
        let scene = Scene {
            specular: phong::Specular::Phong,
            ..Scene::new(&lights, phong::Viewer::Infinite(v.as_vec3()))
        };
        let m = lit_only(Vec3::ZERO, Vec3::ONE, shininess);
        let (n32, l32, v32) = (Vec3::Z.as_dvec3(), l.as_vec3().as_dvec3(), v.as_vec3());
        let v64 = v32.as_dvec3().normalize();
        let model = |n: glam::DVec3, l: glam::DVec3| {
            let r = 2.0 * n.dot(l) * n - l;
            r.dot(v64).max(0.0).powf(f64::from(shininess))
        };
        let exact = model(n32, l32.normalize());
        let turn = |u: glam::DVec3, by: f64| glam::DQuat::from_rotation_y(by) * u;
        let mut moved = 0.0f64;
        for (sn, sl) in [(1.0, -1.0), (-1.0, 1.0), (1.0, 1.0), (-1.0, -1.0)] {
            let at = model(turn(n32, sn * MOVE), turn(l32.normalize(), sl * MOVE));
            moved = moved.max((at - exact).abs());
        }
        let spread = spread_at_origin(&scene, &m, Vec3::Z);
        let first_order = 3.0 * MOVE * psi.sin() * f64::from(shininess) * exact / psi.cos();
        assert!(
            spread >= moved && moved > 0.9 * first_order,
            "ψ = {psi}: spread {spread:e} < the turned model's move {moved:e} (first order {first_order:e})"
        );
    }
}

/// The spread covers Blinn-Phong's `N·H` where `L + V` is short (the light almost straight
/// behind the point as the viewer sees it, both grazing): a light turned by `2⁻¹⁹` out of the
/// plane of `L` and `V` turns `H` by `2⁻¹⁹ sin θ / |L + V|`, the bound's `1 + 4 / |L + V|`,
/// scaled by `|N|` (a normal of length 1 and one of length 8, used as given). `L` and `V` at
/// ±1.5 rad from `+z` (`|L + V| = 2 cos 1.5 = 0.14`), then both tilted by `β` about `+x`, so
/// `H` is `β` from the normal's `+z` and moves `N·H` to first order. The model in `f64`:
/// `I_s · M_s · (N·H)ⁿ`, at the turned light (both senses), with no diffuse term.
#[test]
fn the_spread_covers_blinn_phongs_half_vector_where_l_plus_v_is_short() {
    let shininess = 32.0f32;
    for (beta, nlen) in [(0.2f64, 1.0f32), (0.4, 1.0), (0.2, 8.0), (0.4, 8.0)] {
        let tilt = glam::DQuat::from_rotation_x(beta);
        let (l, v) = (tilt * in_xz(1.5), tilt * in_xz(-1.5));
        let lights = [phong::Light::directional(l.as_vec3(), Vec3::ONE)];
        let scene = Scene::new(&lights, phong::Viewer::Infinite(v.as_vec3()));
        let m = lit_only(Vec3::ZERO, Vec3::ONE, shininess);
        let (l32, v32) = (
            l.as_vec3().as_dvec3().normalize(),
            v.as_vec3().as_dvec3().normalize(),
        );
        let model = |l: glam::DVec3| {
            let h = (l + v32).normalize();
            (f64::from(nlen) * h.z).max(0.0).powf(f64::from(shininess))
        };
        let exact = model(l32);
        // About `H` (the tilted `+z`): `L` leaves the plane of `L` and `V`.
        let axis = tilt * glam::DVec3::Z;
        let moved = [1.0, -1.0]
            .map(|sense| {
                (model(glam::DQuat::from_axis_angle(axis, sense * MOVE) * l32) - exact).abs()
            })
            .into_iter()
            .fold(0.0, f64::max);
        let len = (l32 + v32).length();
        let first_order = f64::from(shininess) * exact * beta.tan() * 1.5f64.sin() * MOVE / len;
        let spread = spread_at_origin(&scene, &m, Vec3::Z * nlen);
        assert!(
            spread >= moved && moved > 0.9 * first_order,
            "β = {beta}, |N| = {nlen}: spread {spread:e} < the turned model's move {moved:e} (first order {first_order:e})"
        );
    }
}

/// Under two-sided lighting, a point whose normal is within the documented move of facing
/// the viewer edge-on may be shaded as either face, so the spread covers the difference of the
/// two, for a normal of any length: the band is `|N·V| <= 2⁻¹⁹ · max(|N|, 1)` (here `|N| = 2`,
/// `N·V = 2⁻¹⁹`, inside it). One face is lit head-on by the light and the other not at all,
/// so the faces differ by `I_d · M_d` (the model in `f64`: `I_d · M_d · max(±N̂·L, 0)`).
/// Outside the band (`N·V = 2⁻¹⁶`) only the facing side counts, and the spread is small.
#[test]
fn the_spread_covers_both_faces_of_a_long_normal_seen_edge_on() {
    let lights = [phong::Light::directional(Vec3::X, Vec3::ONE)];
    let scene = Scene {
        two_sided: true,
        ..Scene::new(&lights, phong::Viewer::Infinite(Vec3::Z))
    };
    let m = lit_only(Vec3::splat(0.5), Vec3::ZERO, 1.0);
    for (facing, inside) in [(MOVE, true), (8.0 * MOVE, false)] {
        let n = Vec3::new(2.0, 0.0, facing as f32);
        let b = phong::error_bound(&scene, &m, Vec3::ZERO, n, Vec3::ONE, &PointInputs::NONE);
        let unit = n.as_dvec3().normalize();
        let lit = |s: f64| 0.5 * (s * unit.x).max(0.0);
        let faces = (lit(1.0) - lit(-1.0)).abs();
        let spread = f64::from(b.spread.x);
        if inside {
            assert!(
                spread >= faces,
                "spread {spread} < the faces' difference {faces}"
            );
        } else {
            assert!(spread < 1e-3 * faces, "spread {spread} outside the band");
        }
    }
}

/// `S` reads the exponent as the crate does, against the `f64` reference: `0` below `2⁻¹²⁶`
/// (a subnormal shininess: `0⁰ = 1`, the full highlight), itself from `2⁻¹²⁶` up (`0ⁿ = 0`),
/// at a point where Blinn-Phong's `N·H` is negative (the viewer below the horizon beside the
/// light) while the gate `N·L > 0` is open, so that `max(N·H, 0)ⁿ` is `0ⁿ`.
#[test]
fn s_reads_a_subnormal_exponent_as_zero() {
    let lights = [phong::Light::directional(
        Vec3::new(-0.866, 0.0, 0.5),
        Vec3::ONE,
    )];
    let scene = Scene::new(
        &lights,
        phong::Viewer::Infinite(Vec3::new(-0.866, 0.0, -0.6)),
    );
    let mut highlights = Vec::new();
    for shininess in [0.0, 1e-40, f32::MIN_POSITIVE, 1e-30] {
        let m = lit_only(Vec3::ZERO, Vec3::ONE, shininess);
        let b = phong::error_bound(
            &scene,
            &m,
            Vec3::ZERO,
            Vec3::Z,
            Vec3::ONE,
            &PointInputs::NONE,
        );
        let at = common::Point {
            p: Vec3::ZERO,
            n: Vec3::Z,
            albedo: Vec3::ONE,
            visibility: None,
            per_point: common::PerPoint::default(),
        };
        let r = common::reference_per_point(&scene, &m, at, common::tolerance::SCALAR);
        let (s, want) = (f64::from(b.magnitude.x), r.magnitude[0]);
        assert!(
            (s - want).abs() <= 1e-6 * want + 1e-30,
            "n = {shininess:e}: S {s} vs {want}"
        );
        highlights.push(s);
    }
    // The full highlight for 0 and the subnormal, none for the normal exponents.
    assert!(highlights[0] > 0.9 && highlights[1] > 0.9, "{highlights:?}");
    assert!(
        highlights[2] < 1e-3 && highlights[3] < 1e-3,
        "{highlights:?}"
    );
}

/// The spread covers a concave spot factor moved down: with a spot exponent below 1,
/// `(-L·S)ᵉ` moves more below `-L·S` than above, and at `-L·S` of a few `2⁻¹⁹` (a 90° cone,
/// the point near its edge plane) the move down is first order: `x^½ - (x - 2⁻¹⁹)^½`. The
/// model in `f64`: `I_d · M_d · (-L·S)^½ · N·L`, the light straight above the point.
#[test]
fn the_spread_covers_a_concave_spot_moved_down() {
    let axis = Vec3::new(1.0, 0.0, -5e-6);
    let spot = phong::Spot::from_degrees(axis, 90.0, 0.5).unwrap();
    let light = phong::Light::point(Vec3::Z, Vec3::ONE, phong::Attenuation::NONE).with_spot(spot);
    let lights = [light];
    let scene = Scene::new(&lights, phong::Viewer::Infinite(Vec3::Z));
    let m = lit_only(Vec3::ONE, Vec3::ZERO, 1.0);
    // -L·S, L = +z from the point to the light.
    let x = -axis.as_dvec3().normalize().z;
    assert!(x > MOVE && x < 4.0 * MOVE, "-L·S = {x:e}");
    let down = x.sqrt() - (x - MOVE).max(0.0).sqrt();
    let up = (x + MOVE).sqrt() - x.sqrt();
    let spread = spread_at_origin(&scene, &m, Vec3::Z);
    assert!(
        down > 1.2 * up,
        "not concave enough here: {down:e} vs {up:e}"
    );
    assert!(
        spread >= down * (1.0 - 1e-6),
        "spread {spread:e} < the move down {down:e}"
    );
}

/// A light at the point, or within `2⁻⁶⁰` of it (a squared distance of at most `2⁻¹²⁰`): the
/// bound takes it as the reference does (its direction is zero there), and just past that
/// distance as an ordinary light; both ways against the `f64` reference.
#[test]
fn a_light_at_the_point_is_bounded_as_the_reference_bounds_it() {
    let m = phong::Material::from_coefficients(Vec3::new(0.8, 0.5, 0.2), 0.1, 0.7, 0.4, 16.0);
    let near = 2.0f32.powi(-60);
    for d in [0.0, 1e-30, near, near.next_up() * 1.5, 1e-18, 1e-3] {
        let light =
            phong::Light::point(Vec3::new(d, 0.0, 0.0), Vec3::ONE, phong::Attenuation::NONE)
                .with_ambient(Vec3::splat(0.2));
        let lights = [light];
        let scene = Scene::new(&lights, phong::Viewer::Local(Vec3::new(0.0, 1.0, 3.0)));
        let point = (Vec3::ZERO, Vec3::new(0.6, 0.0, 0.8), Vec3::ONE);
        agrees_with_the_reference(&scene, &m, point, common::PerPoint::default())
            .unwrap_or_else(|e| panic!("light {d:e} from the point: {e}"));
    }
}

/// Spots at their edges and normals longer than 1, each against the `f64` reference: a hard
/// edge with the point on it, just inside and just outside (within the move of `-L·S`: either
/// side's value), a smooth edge with the point on its ramp, and a normal of length 2, whose
/// cosines move by `2⁻¹⁹ · |N|`.
#[test]
fn spot_edges_and_long_normals_are_bounded_as_the_reference_bounds_them() {
    let m = phong::Material::from_coefficients(Vec3::new(0.8, 0.5, 0.2), 0.1, 0.7, 0.4, 16.0);
    let viewer = phong::Viewer::Local(Vec3::new(0.3, 0.2, 3.0));
    let above = |spot: phong::Spot| {
        phong::Light::point(Vec3::Z, Vec3::ONE, phong::Attenuation::NONE).with_spot(spot)
    };
    let mut cases = Vec::new();
    // -L·S = 0.5 + t with L = +z: the hard 60° cone's edge, on it and about a move either way.
    for t in [0.0f32, 1e-6, -1e-6, 4e-5] {
        let spot = phong::Spot::from_degrees(Vec3::new(0.866_025_4, 0.0, -0.5 - t), 60.0, 2.0);
        cases.push((above(spot.unwrap()), Vec3::Z));
    }
    // On the ramp of a smooth edge from 60° (0.5) in to 45° (0.707): -L·S = 0.6.
    let spot = phong::Spot::from_degrees(Vec3::new(0.8, 0.0, -0.6), 60.0, 2.0).unwrap();
    let smooth = above(spot).with_smooth_edge_degrees(45.0).unwrap();
    cases.push((smooth, Vec3::Z));
    // Just past the ramp of a smooth edge from 90° in to 89.99° (`cos_inner` 1.75e-4), with
    // a spot exponent of 1/2: `(-L·S)^½` there moves down 0.5% more than up.
    let x = 1.745e-4f32 + 6e-6;
    let axis = Vec3::new((1.0 - x * x).sqrt(), 0.0, -x);
    let spot = phong::Spot::from_degrees(axis, 90.0, 0.5).unwrap();
    cases.push((
        above(spot).with_smooth_edge_degrees(89.99).unwrap(),
        Vec3::Z,
    ));
    let blinn = phong::Specular::BlinnPhong;
    let mut cases: Vec<_> = cases.into_iter().map(|(l, n)| (l, n, m, blinn)).collect();
    // A normal of length 2, lit at a slant, with only a diffuse term (whose cosine's move is
    // then the whole spread).
    let diffuse = lit_only(Vec3::splat(0.6), Vec3::ZERO, 1.0);
    let slant = phong::Light::point(
        Vec3::new(1.0, 0.5, 1.0),
        Vec3::ONE,
        phong::Attenuation::NONE,
    );
    cases.push((slant, Vec3::new(0.0, 0.0, 2.0), diffuse, blinn));
    cases.push((slant, Vec3::new(1.2, 0.0, 1.6), diffuse, blinn));
    // Phong's `R·V` with a normal of length 2 (`R = 2 (N·L) N - L` moves by `3 · 2⁻¹⁹ · |N|²`),
    // and with a concave highlight (shininess 1/2) where `R·V` is a few moves above 0.
    let shiny = lit_only(Vec3::ZERO, Vec3::splat(0.6), 8.0);
    let phong = phong::Specular::Phong;
    cases.push((slant, Vec3::new(0.0, 0.0, 2.0), shiny, phong));
    // `R = r̂`, nearly perpendicular to `V` (`R·V` about 1e-5): `L` is `r` mirrored about `N`.
    let v0 = Vec3::new(0.3, 0.2, 3.0).normalize();
    let r = Vec3::new(-v0.z, 0.0, v0.x) + v0 * 1e-5;
    let grazing = phong::Light::directional(Vec3::new(-r.x, -r.y, r.z), Vec3::ONE);
    let concave = lit_only(Vec3::ZERO, Vec3::splat(0.6), 0.5);
    cases.push((grazing, Vec3::Z, concave, phong));
    // `L + V = 0` exactly (the light straight behind the point from the viewer; the normal
    // toward the light): no half-vector, so no highlight, but any within a move of it.
    let behind = phong::Light::directional(-Vec3::new(0.3, 0.2, 3.0), Vec3::ONE);
    cases.push((behind, -v0, shiny, blinn));
    for (light, n, m, specular) in cases {
        let lights = [light];
        let scene = Scene {
            specular,
            ..Scene::new(&lights, viewer)
        };
        let point = (Vec3::ZERO, n, Vec3::ONE);
        agrees_with_the_reference(&scene, &m, point, common::PerPoint::default())
            .unwrap_or_else(|e| panic!("{light:?} at normal {n}: {e}"));
    }
}

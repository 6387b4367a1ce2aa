//! OpenGL 2.1 fixed-function parity (§2.14.1) and the models past the lecture.
//!
//! The property tests compare `shade_point` and `batch::shade` with the `f64` transcription of
//! the GL equation in `tests/common/mod.rs` over GL's whole parameter space: positional and
//! directional lights, spot cones (inside, outside, smooth), per-light ambient, signed colors,
//! shininess 0-128, up to 8 lights, both viewers, two-sided lighting with a back material.
//! Tolerance: the documented bounds (`2⁻¹⁹ S` for `shade_point`, plus `2⁻¹⁶ S` for the SIMD
//! lanes), and, as the issue states it, `1e-4 · max(1, |c|)`, which those imply wherever
//! `S <= max(1, |c|)`.
//!
//! The example tests pin down GL's conventions one at a time.

#![allow(clippy::needless_range_loop)]

mod common;

use approx::assert_relative_eq;
use glam::Vec3;
use phong::batch::{self, Surfaces};
use phong::strategies::{SceneSpec, scene_with, signed_color, surface_point};
use phong::{
    Attenuation, Error, Light, Material, Param, Scene, Source, Specular, Spot, SpotEdge, Viewer,
};
use proptest::prelude::*;

use common::fixtures::strategies::with_surfaces;

/// The strategies' scenes restricted to what OpenGL 2.1 has: hard spot edges, polynomial
/// attenuation, Blinn-Phong; GL's viewers (eye at the origin, or `(0, 0, 1)`).
fn gl_scene() -> impl Strategy<Value = SceneSpec> {
    (scene_with(1..=8, signed_color()), any::<bool>()).prop_map(|(mut s, local)| {
        s.specular = Specular::BlinnPhong;
        s.viewer = if local {
            Viewer::Local(Vec3::ZERO)
        } else {
            Viewer::Infinite(Vec3::Z)
        };
        for l in &mut s.lights {
            l.spot_edge = SpotEdge::Hard;
            if l.attenuation.radius().is_some() {
                l.attenuation = Attenuation::unclamped(1.0, 0.05, 0.01).unwrap();
            }
            // GL's scenes live in eye space, in front of the viewer.
            if let Source::Point(p) = &mut l.source {
                p.z -= 5.0;
            }
        }
        s
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn shade_point_matches_the_gl_equation(s in gl_scene(), (p, n, albedo) in surface_point()) {
        let p = p - Vec3::Z * 5.0;
        let scene = s.scene();
        let (prim, sec) = phong::shade_point_split(&scene, &s.material, p, n, albedo);
        let r = common::reference(&scene, &s.material, p, n, albedo, None, common::tolerance::SCALAR);
        for c in 0..3 {
            prop_assert!(common::excess(prim[c], r.primary[c], r.magnitude[c]) <= common::tolerance::SCALAR);
            prop_assert!(common::excess(sec[c], r.secondary[c], r.magnitude[c]) <= common::tolerance::SCALAR);
            let total = f64::from(prim[c] + sec[c]);
            let (lo, hi) = (r.total()[c].lo, r.total()[c].hi);
            let tol = 1e-4 * total.abs().max(1.0);
            prop_assert!(total >= lo - tol && total <= hi + tol);
        }
    }

    #[test]
    fn batch_matches_the_gl_equation((s, b) in with_surfaces(gl_scene(), 1..=40)) {
        let scene = s.scene();
        let n = b.len();
        let mut b = b;
        for z in &mut b.position[2] {
            *z -= 5.0;
        }
        let mut out = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        batch::shade(&scene, &s.material, &b.surfaces(None), out.each_mut().map(|c| &mut c[..])).unwrap();
        for i in 0..n {
            let (p, nn, albedo) = b.point(i);
            let r = common::reference(&scene, &s.material, p, nn, albedo, None, common::tolerance::SCALAR);
            let flush = common::flush_magnitude(&scene, &s.material, albedo);
            for c in 0..3 {
                // 2⁻¹⁹ S + 2⁻¹⁶ S + 2⁻³² C: the scalar bound, and the lanes' on top of it.
                let tol = common::tolerance::SCALAR + common::tolerance::LANES_IN_U;
                let mag = r.magnitude[c];
                let outside = common::excess(out[c][i], r.total()[c], mag) * common::U * mag;
                prop_assert!(outside <= tol * common::U * mag + flush[c] * common::tolerance::FLUSH);
                let got = f64::from(out[c][i]);
                let t = 1e-4 * got.abs().max(1.0);
                prop_assert!(got >= r.total()[c].lo - t && got <= r.total()[c].hi + t);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1500))]

    /// Every `glColorMaterial` mode (and GL's clamp of the lit color), in GL's scenes, against
    /// the `f64` transcription of GL's equation with the vertex color on the mode's material
    /// color: `shade_point` within its bound (twice it where the parts are clamped apart), and
    /// `batch::shade` of the point within the lanes' bound of `shade_point`.
    #[test]
    fn every_color_material_mode_matches_the_gl_equation(
        s in gl_scene(),
        mode in phong::strategies::color_material(),
        clamp in any::<bool>(),
        (p, n, albedo) in surface_point(),
    ) {
        let p = p - Vec3::Z * 5.0;
        let scene = s.scene().with_color_material(mode).with_clamp_color(clamp);
        let got = phong::shade_point(&scene, &s.material, p, n, albedo);
        let r = common::reference(&scene, &s.material, p, n, albedo, None, common::tolerance::SCALAR);
        let tol = common::tolerance::SCALAR * if clamp { 2.0 } else { 1.0 };
        for c in 0..3 {
            prop_assert!(common::excess(got[c], r.total()[c], r.magnitude[c]) <= tol, "{mode:?} channel {c}: {got} vs {:?}", r.total()[c]);
        }
        let one = |v: Vec3| [[v.x], [v.y], [v.z]];
        let (pp, nn, aa) = (one(p), one(n), one(albedo));
        let surf = Surfaces::new([&pp[0], &pp[1], &pp[2]], [&nn[0], &nn[1], &nn[2]])
            .with_albedo([&aa[0], &aa[1], &aa[2]]);
        let mut out = [[0.0f32; 1]; 3];
        batch::shade(&scene, &s.material, &surf, out.each_mut().map(|c| &mut c[..])).unwrap();
        let lanes = phong::error_bound(&scene, &s.material, p, n, albedo, &phong::PointInputs::NONE).lanes();
        for c in 0..3 {
            prop_assert!((out[c][0] - got[c]).abs() <= lanes[c], "{mode:?} batch channel {c}");
        }
    }
}

fn point_light(at: Vec3) -> Light {
    Light::point(at, Vec3::ONE, Attenuation::NONE)
}

/// A white, purely diffuse material.
fn white_diffuse() -> Material {
    Material {
        diffuse: Vec3::ONE,
        specular: Vec3::ZERO,
        ..white_specular(0.0)
    }
}

fn white_specular(n: f32) -> Material {
    Material {
        emissive: Vec3::ZERO,
        ambient: Vec3::ZERO,
        diffuse: Vec3::ZERO,
        specular: Vec3::ONE,
        shininess: n,
    }
}

#[test]
fn spot_cone_inside_outside_and_the_edge() {
    // A 90° cone pointing down -z from the origin: its edge is the plane z = 0.
    let spot = Spot::from_degrees(-Vec3::Z, 90.0, 0.0).unwrap();
    assert_eq!(spot.cos_cutoff, 0.0);
    let light = point_light(Vec3::ZERO).with_spot(spot);
    let lights = [light];
    let scene = Scene::new(&lights, Viewer::Local(Vec3::new(0.0, 5.0, 0.0)));
    let m = Material {
        diffuse: Vec3::ONE,
        ..white_specular(0.0)
    };
    let shade = |p: Vec3, n: Vec3| phong::shade_point(&scene, &m, p, n, Vec3::ONE);
    // Inside: below the plane.
    assert!(
        shade(
            Vec3::new(1.0, 0.0, -1.0),
            Vec3::new(-1.0, 0.0, 1.0).normalize()
        )
        .x > 0.5
    );
    // Outside: above it.
    assert_eq!(
        shade(
            Vec3::new(1.0, 0.0, 1.0),
            Vec3::new(-1.0, 0.0, -1.0).normalize()
        ),
        Vec3::ZERO
    );
    // Exactly on the edge (-L·S = 0 = cos_cutoff): inside, as GL's `>=` says; with exponent 0
    // the spot factor is 0^0 = 1, so the point is fully lit.
    let edge = shade(Vec3::X, -Vec3::X);
    assert_eq!(edge, Vec3::splat(2.0), "diffuse 1 + flat specular 1");
    // An ulp outside the edge: dark.
    let outside = shade(Vec3::new(1.0, 0.0, f32::EPSILON), -Vec3::X);
    assert_eq!(outside, Vec3::ZERO);
    // Batch and scalar agree on the edge.
    let xs = [1.0f32, 1.0];
    let zs = [0.0f32, f32::EPSILON];
    let zero = [0.0f32; 2];
    let nx = [-1.0f32; 2];
    let mut out = [vec![0.0; 2], vec![0.0; 2], vec![0.0; 2]];
    let s = Surfaces::new([&xs, &zero, &zs], [&nx, &zero, &zero]);
    batch::shade(&scene, &m, &s, out.each_mut().map(|c| &mut c[..])).unwrap();
    assert_eq!([out[0][0], out[0][1]], [2.0, 0.0]);
}

#[test]
fn spot_exponent_and_directional_spots() {
    // GL: spot = max(-L·S, 0)^exponent inside the cone.
    let s = Spot::from_degrees(-Vec3::Z, 60.0, 8.0).unwrap();
    let lights = [point_light(Vec3::Z * 2.0).with_spot(s)];
    let scene = Scene::new(&lights, Viewer::Infinite(Vec3::Z));
    let m = Material {
        diffuse: Vec3::ONE,
        ..white_specular(1.0)
    };
    let m = Material {
        specular: Vec3::ZERO,
        ..m
    };
    let p = Vec3::new(1.0, 0.0, 0.0);
    let n = Vec3::Z;
    let d = (Vec3::Z * 2.0 - p).as_dvec3();
    let cos = (-d.normalize()).dot(-glam::DVec3::Z); // -L·S
    let want = cos.powi(8) * d.normalize().z; // spot · N·L
    let got = phong::shade_point(&scene, &m, p, n, Vec3::ONE);
    assert_relative_eq!(f64::from(got.x), want, max_relative = 1e-6);
    // Cones apply to directional lights too (GL), with -L = -direction.
    let dl = Light::directional(Vec3::Z, Vec3::ONE)
        .with_spot(Spot::from_degrees(Vec3::X, 30.0, 0.0).unwrap());
    let lights = [dl];
    let scene = Scene::new(&lights, Viewer::Infinite(Vec3::Z));
    assert_eq!(
        phong::shade_point(&scene, &m, Vec3::ZERO, Vec3::Z, Vec3::ONE),
        Vec3::ZERO
    );
    let dl = Light::directional(Vec3::Z, Vec3::ONE)
        .with_spot(Spot::from_degrees(-Vec3::Z, 30.0, 0.0).unwrap());
    let lights = [dl];
    let scene = Scene::new(&lights, Viewer::Infinite(Vec3::Z));
    assert_eq!(
        phong::shade_point(&scene, &m, Vec3::ZERO, Vec3::Z, Vec3::ONE),
        Vec3::ONE
    );
}

#[test]
fn per_light_ambient_is_attenuated_and_spotted() {
    let att = Attenuation::unclamped(0.5, 0.0, 0.25).unwrap();
    let light = Light {
        ambient: Vec3::new(0.2, 0.4, 0.8),
        diffuse: Vec3::ZERO,
        specular: Vec3::ZERO,
        ..Light::point(Vec3::new(0.0, 0.0, 2.0), Vec3::ZERO, att)
    };
    let lights = [light];
    let scene = Scene::new(&lights, Viewer::Local(Vec3::ZERO));
    let m = Material {
        ambient: Vec3::new(0.5, 0.5, 1.0),
        ..white_specular(0.0)
    };
    // d = 2: 1 / (0.5 + 0.25 * 4) = 2/3, above 1/... and not clamped (GL).
    let got = phong::shade_point(&scene, &m, Vec3::ZERO, -Vec3::Z, Vec3::new(1.0, 0.5, 1.0));
    let f = 1.0 / 1.5;
    assert_relative_eq!(
        got,
        Vec3::new(0.2 * 0.5, 0.4 * 0.5 * 0.5, 0.8) * f,
        max_relative = 1e-6
    );
    // Unclamped: a close light brightens beyond its color.
    let near = Attenuation::unclamped(0.25, 0.0, 0.0).unwrap();
    assert_eq!(near.factor(0.0), 4.0);
    assert_eq!(Attenuation::new(0.25, 0.0, 0.0).unwrap().factor(0.0), 1.0);
}

#[test]
fn directional_lights_are_never_attenuated() {
    let mut l = Light::directional(Vec3::Z, Vec3::ONE);
    l.attenuation = Attenuation::new(10.0, 10.0, 10.0).unwrap();
    let lights = [l];
    let scene = Scene::new(&lights, Viewer::Infinite(Vec3::Z));
    let m = white_diffuse();
    assert_eq!(
        phong::shade_point(&scene, &m, Vec3::splat(100.0), Vec3::Z, Vec3::ONE),
        Vec3::ONE
    );
}

#[test]
fn shininess_zero_and_128() {
    let lights = [point_light(Vec3::new(1.0, 0.0, 1.0))];
    let scene = Scene::new(&lights, Viewer::Local(Vec3::new(-1.0, 0.0, 1.0)));
    // n = 0: a flat specular of 1 wherever N·L > 0 (0^0 = 1), none where N·L <= 0.
    let m = white_specular(0.0);
    assert_eq!(
        phong::shade_point(&scene, &m, Vec3::ZERO, Vec3::Z, Vec3::ONE),
        Vec3::ONE
    );
    assert_eq!(
        phong::shade_point(&scene, &m, Vec3::ZERO, -Vec3::Z, Vec3::ONE),
        Vec3::ZERO
    );
    // n = 128 at the mirror direction (H = N): exactly 1.
    let m = white_specular(128.0);
    let got = phong::shade_point(&scene, &m, Vec3::ZERO, Vec3::Z, Vec3::ONE);
    assert_relative_eq!(got, Vec3::ONE, max_relative = 4e-6);
    // ... and off it, cos^128.
    let n = Vec3::new(0.1, 0.0, 1.0).normalize();
    let got = phong::shade_point(&scene, &m, Vec3::ZERO, n, Vec3::ONE);
    assert_relative_eq!(
        f64::from(got.x),
        f64::from(n.z).powi(128),
        max_relative = 1e-4
    );
}

#[test]
fn two_sided_lighting_flips_the_normal_and_takes_the_back_material() {
    let lights = [point_light(Vec3::new(0.0, 0.0, -2.0))];
    let front = Material {
        diffuse: Vec3::new(1.0, 0.0, 0.0),
        ..Material::GL_DEFAULT
    };
    let back = Material {
        diffuse: Vec3::new(0.0, 1.0, 0.0),
        ambient: Vec3::ZERO,
        ..Material::GL_DEFAULT
    };
    let mut scene = Scene::new(&lights, Viewer::Local(Vec3::new(0.0, 0.0, -5.0)));
    // The viewer and the light are behind the surface (N = +z): one-sided, it is dark.
    let one = phong::shade_point(&scene, &front, Vec3::ZERO, Vec3::Z, Vec3::ONE);
    assert_eq!(one, Vec3::ZERO);
    scene.two_sided = true;
    let two = phong::shade_point(&scene, &front, Vec3::ZERO, Vec3::Z, Vec3::ONE);
    assert_eq!(two, Vec3::new(1.0, 0.0, 0.0), "lit with -N, front material");
    scene.back = Some(back);
    let two = phong::shade_point(&scene, &front, Vec3::ZERO, Vec3::Z, Vec3::ONE);
    assert_eq!(two, Vec3::new(0.0, 1.0, 0.0), "lit with -N, back material");
    // Front-facing points keep the front material.
    let lights = [point_light(Vec3::new(0.0, 0.0, 2.0))];
    let scene = Scene {
        two_sided: true,
        back: Some(back),
        ..Scene::new(&lights, Viewer::Local(Vec3::new(0.0, 0.0, 5.0)))
    };
    let got = phong::shade_point(&scene, &front, Vec3::ZERO, Vec3::Z, Vec3::ONE);
    assert_eq!(got, Vec3::new(1.0, 0.0, 0.0));
}

#[test]
fn separate_specular_color() {
    let lights = [point_light(Vec3::new(1.0, 1.0, 2.0))];
    let scene = Scene::new(&lights, Viewer::Local(Vec3::new(0.0, 0.0, 3.0)));
    let m = Material::from_coefficients(Vec3::new(0.9, 0.3, 0.1), 0.2, 0.6, 0.7, 20.0);
    let (p, s) = phong::shade_point_split(&scene, &m, Vec3::ZERO, Vec3::Z, Vec3::ONE);
    assert!(
        s.x > 0.0 && (s.x - s.y).abs() < 1e-7,
        "white highlight: {s}"
    );
    assert_eq!(
        p + s,
        phong::shade_point(&scene, &m, Vec3::ZERO, Vec3::Z, Vec3::ONE)
    );
    let no_spec = Material {
        specular: Vec3::ZERO,
        ..m
    };
    assert_eq!(
        phong::shade_point(&scene, &no_spec, Vec3::ZERO, Vec3::Z, Vec3::ONE),
        p
    );
}

#[test]
fn normalized_blinn_phong_scales_the_highlight() {
    let lights = [point_light(Vec3::new(1.0, 0.0, 1.0))];
    let mut scene = Scene::new(&lights, Viewer::Local(Vec3::new(-0.5, 0.2, 1.0)));
    for n in [0.0f32, 1.0, 10.0, 32.5, 128.0] {
        let m = white_specular(n);
        scene.specular = Specular::BlinnPhong;
        let plain = phong::shade_point(&scene, &m, Vec3::ZERO, Vec3::Z, Vec3::ONE);
        scene.specular = Specular::NormalizedBlinnPhong;
        let norm = phong::shade_point(&scene, &m, Vec3::ZERO, Vec3::Z, Vec3::ONE);
        let k = (n + 8.0) / (8.0 * std::f32::consts::PI);
        assert_relative_eq!(norm, plain * k, max_relative = 1e-6);
    }
}

#[test]
fn attenuation_for_range_reproduces_the_table() {
    for [r, l, q] in common::RANGE_TABLE {
        assert_eq!(
            Attenuation::for_range(r).unwrap().coefficients(),
            Some([1.0, l, q])
        );
    }
    // Between rows: between the rows' coefficients, falling with range; outside: power laws.
    let mut last = [1.0, f32::INFINITY, f32::INFINITY];
    for i in 0..400 {
        let r = 1.0 + i as f32 * 12.0;
        let c = Attenuation::for_range(r).unwrap().coefficients().unwrap();
        assert!(
            c[1] < last[1] && c[2] < last[2],
            "range {r}: {c:?} after {last:?}"
        );
        assert!(c.iter().all(|x| x.is_finite() && *x > 0.0));
        last = c;
    }
    let mid = Attenuation::for_range(40.0)
        .unwrap()
        .coefficients()
        .unwrap();
    assert!(mid[1] < 0.14 && mid[1] > 0.09 && mid[2] < 0.07 && mid[2] > 0.032);
    // At its range, a light is down to a few percent.
    for r in [7.0f32, 50.0, 600.0] {
        let f = Attenuation::for_range(r).unwrap().factor(r);
        assert!((0.005..0.05).contains(&f), "range {r}: {f}");
    }
    for bad in [0.0, -1.0, f32::NAN, f32::INFINITY] {
        assert!(Attenuation::for_range(bad).is_err());
    }
    assert!(Attenuation::for_range(1e-30).unwrap().factor(1.0) < 1e-20);
}

/// Between the table's rows and beyond its ends, `for_range`'s `c2` and `c3` against an `f64`
/// transcription of its doc: linear in `log(range)`-`log(c)` between the rows around `range`
/// (the first two below the table, the last two above it). Within `1e-5` relative: `libm`'s
/// `ln` and `exp` in `f32` err by an ulp or two, and `exp` scales the error of its argument
/// (`|ln c| < 75` here) by `|ln c|`.
#[test]
fn attenuation_for_range_interpolates_in_log_log() {
    let table = common::RANGE_TABLE.map(|row| row.map(f64::from));
    let exact = |r: f64| -> [f64; 2] {
        let (a, b) = table
            .iter()
            .zip(table.iter().skip(1))
            .find(|(_, b)| r <= b[0])
            .unwrap_or((&table[10], &table[11]));
        let t = (r.ln() - a[0].ln()) / (b[0].ln() - a[0].ln());
        [1, 2].map(|k| (a[k].ln() + t * (b[k].ln() - a[k].ln())).exp())
    };
    let mut ranges: Vec<f32> = (0..=120)
        .map(|i| 10f32.powf(-2.0 + i as f32 * 0.05))
        .collect();
    // Just off each row, where `t` is near 0 or 1.
    for [r, _, _] in common::RANGE_TABLE {
        ranges.extend([r * 0.999, r * 1.001]);
    }
    for r in ranges {
        let c = Attenuation::for_range(r).unwrap().coefficients().unwrap();
        let want = exact(f64::from(r));
        assert_eq!(c[0], 1.0, "range {r}");
        for k in 0..2 {
            assert_relative_eq!(f64::from(c[k + 1]), want[k], max_relative = 1e-5);
        }
    }
}

/// The smallest radius a window accepts is `4 · f32::MIN_POSITIVE`, where `1 / r` is still
/// finite (`2¹²⁴`); below it, `1 / r` could be `+∞` and the factor `0 · ∞ = NaN`.
#[test]
fn windowed_radius_limit() {
    let a = Attenuation::windowed(f32::MIN_POSITIVE * 4.0).unwrap();
    assert_eq!(a.factor(0.0), 1.0);
    assert_eq!(a.factor(1.0), 0.0);
    for small in [
        f32::MIN_POSITIVE * 2.0,
        f32::MIN_POSITIVE,
        f32::MIN_POSITIVE / 4.0,
    ] {
        assert!(Attenuation::windowed(small).is_err(), "radius {small:e}");
    }
}

/// An accepted `-0` coefficient is stored as `+0` (`Attenuation::coefficients`), so no sum of
/// them is `-0` and `1 / (c1 + c2 d + c3 d²)` is never `-∞`.
#[test]
fn attenuation_stores_negative_zero_as_positive() {
    for c in [[-0.0, -0.0, 1.0], [-0.0, 1.0, -0.0], [1.0, -0.0, -0.0]] {
        let a = Attenuation::new(c[0], c[1], c[2]).unwrap();
        let got = a.coefficients().unwrap();
        let want = c.map(|x: f32| x.abs());
        assert_eq!(got.map(f32::to_bits), want.map(f32::to_bits), "{c:?}");
        let u = Attenuation::unclamped(c[0], c[1], c[2]).unwrap();
        assert_eq!(
            u.coefficients().unwrap().map(f32::to_bits),
            want.map(f32::to_bits)
        );
    }
}

#[test]
fn windowed_falloff() {
    let a = Attenuation::windowed(10.0).unwrap();
    assert_eq!(a.factor(0.0), 1.0);
    assert_eq!(a.factor(10.0), 0.0);
    assert_eq!(a.factor(1e6), 0.0);
    let mut last = 1.0;
    for i in 1..200 {
        let d = i as f32 * 0.05;
        let f = a.factor(d);
        let (dd, r) = (f64::from(d), 10.0f64);
        let exact = (1.0 - (dd / r).powi(4)).clamp(0.0, 1.0).powi(2) / (dd * dd + 1.0);
        assert_relative_eq!(f64::from(f), exact, max_relative = 1e-5);
        assert!(f <= last);
        last = f;
    }
    for bad in [0.0, -1.0, f32::NAN, f32::INFINITY] {
        assert!(Attenuation::windowed(bad).is_err());
    }
}

#[test]
fn smooth_spot_edge() {
    let spot = Spot::from_degrees(-Vec3::Z, 40.0, 0.0).unwrap();
    let inner = 20f32.to_radians().cos();
    let light = point_light(Vec3::Z).with_spot(spot).with_smooth_edge(inner);
    let lights = [light];
    let scene = Scene::new(&lights, Viewer::Infinite(Vec3::Z));
    let m = white_diffuse();
    // Points on the plane z = 0 at angle θ from the axis, normals facing the light.
    let at = |deg: f32| {
        let p = Vec3::new(deg.to_radians().tan(), 0.0, 0.0);
        let n = (Vec3::Z - p).normalize();
        phong::shade_point(&scene, &m, p, n, Vec3::ONE).x
    };
    assert_relative_eq!(at(0.0), 1.0);
    assert_relative_eq!(at(15.0), 1.0, max_relative = 1e-6);
    assert_eq!(at(40.5), 0.0);
    assert_eq!(at(60.0), 0.0);
    let mut last = 1.0;
    for i in 0..=40 {
        let v = at(20.0 + i as f32 * 0.5);
        assert!(v <= last + 1e-6 && (0.0..=1.0).contains(&v));
        last = v;
    }
    let mid = at(30.0);
    let c = f64::from(30f32.to_radians().cos());
    let (c0, c1) = (f64::from(spot.cos_cutoff), f64::from(inner));
    let t = (c - c0) / (c1 - c0);
    assert_relative_eq!(f64::from(mid), t * t * (3.0 - 2.0 * t), max_relative = 1e-5);
}

#[test]
fn new_parameters_are_validated() {
    let p = |name| Param::new(name);
    assert_eq!(
        Spot::from_degrees(Vec3::Z, 91.0, 1.0),
        Err(Error::OutOfRange {
            param: p("spot.cutoff_degrees"),
            value: 91.0,
            min: 0.0,
            max: 90.0
        })
    );
    assert!(matches!(
        Spot::from_degrees(Vec3::Z, 180.0, 1.0),
        Err(Error::OutOfRange { .. })
    ));
    assert_eq!(
        Spot::from_degrees(Vec3::ZERO, 10.0, 1.0),
        Err(Error::ZeroVector(p("spot.direction")))
    );
    assert!(matches!(
        Spot::from_degrees(Vec3::Z, 10.0, 4097.0),
        Err(Error::OutOfRange { .. })
    ));
    let l = point_light(Vec3::ZERO)
        .with_spot(Spot::from_degrees(Vec3::Z, 30.0, 0.0).unwrap())
        .with_smooth_edge(0.5);
    assert_eq!(l.validate(), Err(Error::EmptySpotEdge { light: None }));
    let lights = [point_light(Vec3::ZERO), l];
    let scene = Scene::new(&lights, Viewer::Local(Vec3::Z));
    assert_eq!(
        scene.validate(),
        Err(Error::EmptySpotEdge { light: Some(1) })
    );
    let e = scene.validate().unwrap_err().to_string();
    assert!(e.contains("lights[1]"), "{e}");
    let back = Material {
        shininess: -1.0,
        ..Material::GL_DEFAULT
    };
    let scene = Scene {
        back: Some(back),
        ..Scene::new(&lights[..1], Viewer::Infinite(Vec3::Z))
    };
    assert!(
        matches!(scene.validate(), Err(Error::OutOfRange { param, .. }) if param.name == "scene.back.shininess")
    );
    assert!(Attenuation::unclamped(0.0, 0.0, 0.0) == Err(Error::ZeroAttenuation));
}

/// The GLSL shader of issue 20 (`fixtures::glsl`: two point lights with GL attenuation, a 25°
/// spot of exponent 10, a directional light, separate light colors, shininess 48, the albedo
/// on the diffuse term only), transcribed into `f64` from its GLSL, plainly.
fn glsl_f64(p: Vec3, n: Vec3, albedo: Vec3) -> glam::DVec3 {
    use common::fixtures::glsl;
    use glam::DVec3;
    let m = glsl::material();
    let d = |v: Vec3| v.as_dvec3();
    let (p, nn, albedo) = (d(p), d(n), d(albedo));
    let v = (-p).normalize();
    let mut c = d(glsl::GLOBAL_AMBIENT) * d(m.ambient);
    for l in glsl::gl_lights() {
        let pos = l.position.as_dvec4();
        let (dir, mut att) = if pos.w == 0.0 {
            (pos.truncate().normalize(), 1.0)
        } else {
            let dv = pos.truncate() / pos.w - p;
            let dist = dv.length();
            let [k0, k1, k2] = l.attenuation.map(f64::from);
            (dv / dist, 1.0 / (k0 + k1 * dist + k2 * dist * dist))
        };
        if l.spot_cutoff != 180.0 {
            let cos = (-dir).dot(d(l.spot_direction).normalize());
            let cutoff = f64::from(l.spot_cutoff).to_radians().cos();
            att *= if cos >= cutoff {
                cos.max(0.0).powf(f64::from(l.spot_exponent))
            } else {
                0.0
            };
        }
        let ndl = nn.dot(dir);
        let h = (dir + v).normalize();
        let spec = if ndl > 0.0 {
            nn.dot(h).max(0.0).powf(f64::from(m.shininess))
        } else {
            0.0
        };
        c += att
            * (d(l.ambient) * d(m.ambient)
                + d(l.diffuse) * d(m.diffuse) * albedo * ndl.max(0.0)
                + d(l.specular) * d(m.specular) * spec);
    }
    let _ = DVec3::ZERO;
    c
}

/// Issue 20's GLSL shader ports in one `batch::shade` call (`Light::from_gl`, and
/// `ColorMaterial::Diffuse` for its albedo on the diffuse term only), and agrees with the
/// shader's own `f64` transcription within the public bound (`phong::error_bound`'s `batch()`)
/// at every one of 2000 points; so does `shade_point`, within `reference()`.
#[test]
fn the_issues_glsl_shader_ports_in_one_batch_call() {
    use common::fixtures::{Rng, glsl};
    let lights = glsl::lights();
    let scene = glsl::scene(&lights);
    let m = glsl::material();
    let mut r = Rng(0x0020_65a1);
    let count = 2000;
    let mut cols = [(); 9].map(|_| Vec::with_capacity(count));
    for _ in 0..count {
        let p = Vec3::new(r.range(-3.0, 3.0), r.range(-2.0, 2.0), r.range(-7.0, -1.5));
        let n = (Vec3::new(r.range(-1.0, 1.0), r.range(-1.0, 1.0), r.range(-1.0, 1.0))
            - p.normalize())
        .normalize();
        let a = Vec3::new(r.range(0.1, 1.0), r.range(0.1, 1.0), r.range(0.1, 1.0));
        for (c, v) in cols
            .iter_mut()
            .zip([p.x, p.y, p.z, n.x, n.y, n.z, a.x, a.y, a.z])
        {
            c.push(v);
        }
    }
    let [px, py, pz, nx, ny, nz, ar, ag, ab] = &cols;
    let surfaces = Surfaces::new([px, py, pz], [nx, ny, nz]).with_albedo([ar, ag, ab]);
    let mut out = [vec![0.0f32; count], vec![0.0; count], vec![0.0; count]];
    batch::shade(&scene, &m, &surfaces, out.each_mut().map(|c| &mut c[..])).unwrap();
    let (mut lit, mut spotted) = (0, 0);
    for i in 0..count {
        let p = Vec3::new(px[i], py[i], pz[i]);
        let n = Vec3::new(nx[i], ny[i], nz[i]);
        let a = Vec3::new(ar[i], ag[i], ab[i]);
        let want = glsl_f64(p, n, a);
        let bound = phong::error_bound(&scene, &m, p, n, a, &phong::PointInputs::NONE);
        let sp = phong::shade_point(&scene, &m, p, n, a);
        for c in 0..3 {
            let got = f64::from(out[c][i]);
            assert!(
                (got - want[c]).abs() <= f64::from(bound.batch()[c]),
                "point {i} channel {c}: batch {got} vs the shader's {} (bound {})",
                want[c],
                bound.batch()[c]
            );
            assert!((f64::from(sp[c]) - want[c]).abs() <= f64::from(bound.reference()[c]));
        }
        lit += usize::from(want.max_element() > 0.2);
        let spot = lights[2].spot.unwrap();
        let to_point = (p - Vec3::new(0.0, 4.0, -3.0)).normalize();
        spotted += usize::from(to_point.dot(spot.direction.normalize()) >= spot.cos_cutoff);
    }
    // The points see the shader's features: most are lit, some inside the spot's cone.
    assert!(
        lit > count / 2 && spotted > count / 50,
        "lit {lit}, in the spot {spotted}"
    );
    // The albedo reaches the diffuse term only: the ambient terms are the material's alone.
    let dark = [Light::from_gl(&phong::GlLight {
        ambient: Vec3::ONE,
        ..phong::GlLight::DEFAULT
    })
    .unwrap()];
    let s = glsl::scene(&dark);
    let black = phong::shade_point(&s, &m, Vec3::new(0.0, 0.0, -2.0), Vec3::Z, Vec3::ZERO);
    assert_eq!(black, (glsl::GLOBAL_AMBIENT + Vec3::ONE) * m.ambient);
}

/// `Light::from_gl` reads `glLight`'s parameters as GL does: the homogeneous position (`w = 0`
/// directional, else a point at `xyz / w`), GL's unclamped attenuation for point lights only,
/// cutoff 180 as no cone; and `Scene::gl` is GL's default light model.
#[test]
fn lights_from_gl_parameters() {
    use glam::Vec4;
    use phong::GlLight;
    let l = Light::from_gl(&GlLight {
        position: Vec4::new(2.0, 4.0, -6.0, 2.0),
        ambient: Vec3::splat(0.1),
        diffuse: Vec3::new(1.0, 0.5, 0.25),
        specular: Vec3::ONE,
        attenuation: [1.0, 0.09, 0.032],
        spot_cutoff: 25.0,
        spot_exponent: 10.0,
        spot_direction: Vec3::new(0.0, -2.0, 0.0),
    })
    .unwrap();
    assert_eq!(l.source, Source::Point(Vec3::new(1.0, 2.0, -3.0)));
    assert_eq!(
        l.attenuation,
        Attenuation::unclamped(1.0, 0.09, 0.032).unwrap()
    );
    assert_eq!(
        (l.ambient, l.diffuse, l.specular),
        (Vec3::splat(0.1), Vec3::new(1.0, 0.5, 0.25), Vec3::ONE)
    );
    assert_eq!(
        l.spot,
        Some(Spot::from_degrees(Vec3::new(0.0, -2.0, 0.0), 25.0, 10.0).unwrap())
    );
    assert_eq!(l.spot_edge, SpotEdge::Hard);
    // GL's default light 0: directional from +z, white, no cone, never attenuated.
    let l0 = Light::from_gl(&GlLight::LIGHT0).unwrap();
    assert_eq!(l0, Light::directional(Vec3::Z, Vec3::ONE));
    // w = 0 ignores the attenuation, as GL does (even all zero).
    let d = Light::from_gl(&GlLight {
        attenuation: [0.0; 3],
        ..GlLight::LIGHT0
    })
    .unwrap();
    assert_eq!(d.attenuation, Attenuation::NONE);
    // The errors, each named.
    let bad = |g: GlLight| Light::from_gl(&g).unwrap_err();
    assert_eq!(
        bad(GlLight {
            position: Vec4::new(f32::NAN, 0.0, 0.0, 1.0),
            ..GlLight::DEFAULT
        }),
        Error::NotFinite(Param::new("gl.position"))
    );
    assert_eq!(
        bad(GlLight {
            position: Vec4::new(1e30, 0.0, 0.0, 1e-30),
            ..GlLight::DEFAULT
        }),
        Error::NotFinite(Param::new("gl.position")),
        "xyz / w overflows"
    );
    assert_eq!(
        bad(GlLight {
            position: Vec4::ZERO,
            ..GlLight::DEFAULT
        }),
        Error::ZeroVector(Param::new("gl.position"))
    );
    assert_eq!(
        bad(GlLight {
            position: Vec4::W,
            attenuation: [0.0; 3],
            ..GlLight::DEFAULT
        }),
        Error::ZeroAttenuation
    );
    assert_eq!(
        bad(GlLight {
            spot_cutoff: 120.0,
            ..GlLight::DEFAULT
        }),
        Error::OutOfRange {
            param: Param::new("gl.spot_cutoff"),
            value: 120.0,
            min: 0.0,
            max: 90.0
        }
    );
    assert!(matches!(
        bad(GlLight {
            spot_cutoff: 30.0,
            spot_exponent: -1.0,
            ..GlLight::DEFAULT
        }),
        Error::OutOfRange { .. }
    ));
    assert_eq!(
        bad(GlLight {
            diffuse: Vec3::splat(f32::INFINITY),
            ..GlLight::DEFAULT
        }),
        Error::NotFinite(Param::new("diffuse"))
    );
    // GL's light model: global ambient 0.2, the infinite viewer (0, 0, 1), one-sided, clamped.
    let lights = [l0];
    let s = Scene::gl(&lights);
    assert_eq!(
        (s.ambient, s.viewer, s.two_sided, s.clamp_color),
        (Vec3::splat(0.2), Viewer::Infinite(Vec3::Z), false, true)
    );
    assert_eq!(s.color_material, phong::ColorMaterial::AmbientAndDiffuse);
    // GL's default material lit head-on by GL's light 0: 0.2·0.2 + 0.8 = 0.84, clamped to 1 where over.
    let c = phong::shade_point(&s, &Material::GL_DEFAULT, Vec3::ZERO, Vec3::Z, Vec3::ONE);
    assert!((c - Vec3::splat(0.84)).abs().max_element() < 1e-6, "{c}");
    let bright = phong::shade_point(
        &s,
        &Material::GL_DEFAULT,
        Vec3::ZERO,
        Vec3::Z,
        Vec3::splat(2.0),
    );
    assert_eq!(bright, Vec3::ONE);
}

//! The color material modes, the per-point ambient occlusion and GL's clamp of the lit color,
//! through every path: `shade_point_with` against the `f64` reference (the GL equation with
//! the albedo where `glColorMaterial` puts it), and `Shader`, `batch` (every lane type and
//! dispatch level) and `tiles` against `shade_point_with`, bit for bit where the docs say so
//! (`f32` lanes, `Shader`, one-pass tiles against `batch::shade`) and within the lanes' bound
//! elsewhere.

#![allow(clippy::needless_range_loop)]

mod common;

use glam::Vec3;
use phong::batch::{self, Surfaces};
use phong::dispatch::{Isa, Level};
use phong::strategies::{SceneSpec, SurfaceBatch, color_material, exponent, scene};
use phong::wide::{f32x4, f32x8, f32x16};
use phong::{ColorMaterial, Lane, Material, PointInputs, Scene, Shader, tiles};
use proptest::prelude::*;

use common::fixtures::strategies::with_surfaces;

/// A case: a scene and its points, the mode, the clamp, and the optional per-point inputs.
#[derive(Clone, Debug)]
struct Case {
    spec: SceneSpec,
    points: SurfaceBatch,
    mode: ColorMaterial,
    clamp: bool,
    occlusion: Option<Vec<f32>>,
    specular: Option<(Vec<f32>, Vec<f32>)>,
}

fn case(points: std::ops::RangeInclusive<usize>) -> impl Strategy<Value = Case> {
    (
        with_surfaces(scene(1..=6), points),
        color_material(),
        any::<bool>(),
    )
        .prop_flat_map(|((spec, points), mode, clamp)| {
            let n = points.len();
            let occlusion = proptest::option::of(proptest::collection::vec(
                prop_oneof![Just(0.0f32), Just(1.0f32), 0.0f32..=1.0],
                n,
            ));
            let specular = proptest::option::weighted(
                0.25,
                (
                    proptest::collection::vec(0.0f32..=2.0, n),
                    proptest::collection::vec(exponent(), n),
                ),
            );
            (
                Just(spec),
                Just(points),
                Just(mode),
                Just(clamp),
                occlusion,
                specular,
            )
        })
        .prop_map(|(spec, points, mode, clamp, occlusion, specular)| Case {
            spec,
            points,
            mode,
            clamp,
            occlusion,
            specular,
        })
}

impl Case {
    fn scene(&self) -> Scene<'_> {
        self.spec
            .scene()
            .with_color_material(self.mode)
            .with_clamp_color(self.clamp)
    }

    fn surfaces<'a>(&'a self, vis: Option<&'a [&'a [f32]]>) -> Surfaces<'a> {
        let mut s = self.points.surfaces(vis);
        if let Some(o) = &self.occlusion {
            s = s.with_occlusion(o);
        }
        if let Some((a, p)) = &self.specular {
            s = s.with_specular(a, p);
        }
        s
    }

    /// Point `i`'s optional inputs (`vis` its visibility values).
    fn inputs<'a>(&self, i: usize, vis: Option<&'a [f32]>) -> PointInputs<'a> {
        PointInputs {
            occlusion: self.occlusion.as_ref().map(|o| o[i]),
            specular_amount: self.specular.as_ref().map(|s| s.0[i]),
            specular_power: self.specular.as_ref().map(|s| s.1[i]),
            visibility: vis,
        }
    }

    fn visibility_of(&self, i: usize) -> Option<Vec<f32>> {
        self.points
            .visibility
            .as_ref()
            .map(|v| v.iter().map(|l| l[i]).collect())
    }
}

/// `shade_lanes::<L>` (`Some`) or `shade` at `level` of the case: `[primary, secondary, total]`.
fn batch_of<L: Lane>(c: &Case, level: Option<Level>) -> Vec<[Vec3; 3]> {
    let n = c.points.len();
    let vis = c.points.visibility_slices();
    let surf = c.surfaces(vis.as_deref());
    let scene = c.scene();
    let m = &c.spec.material;
    let z = || [vec![0.0f32; n], vec![0.0; n], vec![0.0; n]];
    let (mut p, mut s, mut t) = (z(), z(), z());
    let (po, so, to) = (
        p.each_mut().map(|c| &mut c[..]),
        s.each_mut().map(|c| &mut c[..]),
        t.each_mut().map(|c| &mut c[..]),
    );
    match level {
        None => {
            batch::shade_split_lanes::<L>(&scene, m, &surf, po, so).unwrap();
            batch::shade_lanes::<L>(&scene, m, &surf, to).unwrap();
        }
        Some(l) => {
            batch::shade_split_with(l, &scene, m, &surf, po, so).unwrap();
            batch::shade_with(l, &scene, m, &surf, to).unwrap();
        }
    }
    let at = |a: &[Vec<f32>; 3], i: usize| Vec3::new(a[0][i], a[1][i], a[2][i]);
    (0..n).map(|i| [at(&p, i), at(&s, i), at(&t, i)]).collect()
}

fn bits(v: Vec3) -> [u32; 3] {
    v.to_array().map(f32::to_bits)
}

/// The same bits, or both NaN.
fn same(a: Vec3, b: Vec3) -> bool {
    a.to_array()
        .iter()
        .zip(b.to_array())
        .all(|(x, y)| x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan()))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    /// `shade_point_with` against the `f64` reference, every mode, with occlusion, per-point
    /// specular data, visibility and the clamp: within the scalar bound (twice it where the
    /// parts are clamped apart).
    #[test]
    fn shade_point_with_matches_the_reference(c in case(1..=8)) {
        let scene = c.scene();
        let m = &c.spec.material;
        for i in 0..c.points.len() {
            let (p, n, albedo) = c.points.point(i);
            let vis = c.visibility_of(i);
            let inputs = c.inputs(i, vis.as_deref());
            let got = phong::shade_point_with(&scene, m, p, n, albedo, &inputs);
            let at = common::Point {
                p,
                n,
                albedo,
                visibility: vis.as_deref(),
                per_point: common::PerPoint {
                    amount: inputs.specular_amount,
                    power: inputs.specular_power,
                    occlusion: inputs.occlusion,
                },
            };
            let r = common::reference_per_point(&scene, m, at, common::tolerance::SCALAR);
            let tol = common::tolerance::SCALAR * if c.clamp { 2.0 } else { 1.0 };
            for ch in 0..3 {
                let e = common::excess(got[ch], r.total()[ch], r.magnitude[ch]);
                prop_assert!(e <= tol, "point {i} channel {ch}: {got} vs {:?} ({e} > {tol})", r.total()[ch]);
                if c.clamp {
                    prop_assert!((0.0..=1.0).contains(&got[ch]) || got[ch].is_nan());
                }
            }
        }
    }

    /// `Shader::shade_with`, `shade_split_with` and `shade_lanes::<f32>` give
    /// `shade_point_with`'s bits; every SIMD lane type and dispatch level is within the lanes'
    /// bound ([`phong::ErrorBound::lanes`]) of it.
    #[test]
    fn every_path_agrees(c in case(0..=40)) {
        let scene = c.scene();
        let m = &c.spec.material;
        let shader = Shader::new(&scene, m).unwrap();
        let f32_lanes = batch_of::<f32>(&c, None);
        let wide: Vec<Vec<[Vec3; 3]>> = vec![
            batch_of::<f32x4>(&c, None),
            batch_of::<f32x8>(&c, None),
            batch_of::<f32x16>(&c, None),
            batch_of::<f32>(&c, Some(Level::detect().at_most(Isa::Baseline))),
            batch_of::<f32>(&c, Some(Level::detect().at_most(Isa::Avx2Fma))),
            batch_of::<f32>(&c, Some(Level::detect())),
        ];
        for i in 0..c.points.len() {
            let (p, n, albedo) = c.points.point(i);
            let vis = c.visibility_of(i);
            let inputs = c.inputs(i, vis.as_deref());
            let want = phong::shade_point_with(&scene, m, p, n, albedo, &inputs);
            let (wp, ws) = shader.shade_split_with(p, n, albedo, &inputs).unwrap();
            prop_assert!(same(shader.shade_with(p, n, albedo, &inputs).unwrap(), want));
            let [fp, fs, ft] = f32_lanes[i];
            prop_assert!(same(ft, want) && same(fp, wp) && same(fs, ws), "point {i}: {ft} vs {want}");
            let tol = phong::error_bound(&scene, m, p, n, albedo, &inputs).lanes();
            for out in &wide {
                let [gp, gs, gt] = out[i];
                for (g, w) in [(gp, wp), (gs, ws), (gt, want)] {
                    let d = (g - w).abs();
                    prop_assert!(d.cmple(tol).all() || !w.is_finite(), "point {i}: {g} vs {w}, tolerance {tol}");
                }
            }
        }
    }

    /// `tiles::shade` of the points as one row: `batch::shade`'s bits (few lights: one pass).
    #[test]
    fn one_pass_tiles_are_batch(c in case(1..=40)) {
        let n = c.points.len();
        let vis = c.points.visibility_slices();
        let surf = c.surfaces(vis.as_deref());
        let scene = c.scene();
        let m = &c.spec.material;
        let mut a = [vec![0.0f32; n], vec![0.0; n], vec![0.0; n]];
        let mut b = a.clone();
        batch::shade(&scene, m, &surf, a.each_mut().map(|c| &mut c[..])).unwrap();
        tiles::shade(&scene, m, &surf, n, b.each_mut().map(|c| &mut c[..])).unwrap();
        for ch in 0..3 {
            for i in 0..n {
                let (x, y) = (a[ch][i], b[ch][i]);
                prop_assert!(x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan()) || (x == 0.0 && y == 0.0), "{i}: {x} vs {y}");
            }
        }
    }
}

/// A white material, for GL's "replace" reading.
fn white() -> Material {
    Material {
        emissive: Vec3::ONE,
        ambient: Vec3::ONE,
        diffuse: Vec3::ONE,
        specular: Vec3::ONE,
        shininess: 16.0,
    }
}

/// GL *replaces* a material color with the vertex color; the crate multiplies. With that
/// material color white (1), each mode is GL's: the term it names takes the albedo, and every
/// other term is as without it.
#[test]
fn with_white_material_colors_each_mode_is_gls_replace() {
    let light = phong::Light::point(
        Vec3::new(0.3, 0.4, 2.0),
        Vec3::new(0.6, 0.5, 0.4),
        phong::Attenuation::unclamped(1.0, 0.1, 0.0).unwrap(),
    )
    .with_ambient(Vec3::new(0.1, 0.2, 0.3));
    let lights = [light];
    let base = Scene {
        ambient: Vec3::splat(0.2),
        ..Scene::new(&lights, phong::Viewer::Local(Vec3::new(0.0, 0.0, 3.0)))
    };
    let (p, n) = (Vec3::ZERO, Vec3::Z);
    let vertex = Vec3::new(0.9, 0.5, 0.25);
    // The terms apart, from `shade_point_split` and materials with one color each.
    let only = |e, a, d, s| Material {
        emissive: if e { Vec3::ONE } else { Vec3::ZERO },
        ambient: if a { Vec3::ONE } else { Vec3::ZERO },
        diffuse: if d { Vec3::ONE } else { Vec3::ZERO },
        specular: if s { Vec3::ONE } else { Vec3::ZERO },
        shininess: 16.0,
    };
    let term = |m: &Material| phong::shade_point(&base, m, p, n, Vec3::ONE);
    let [e, a, d, s] = [
        term(&only(true, false, false, false)),
        term(&only(false, true, false, false)),
        term(&only(false, false, true, false)),
        term(&only(false, false, false, true)),
    ];
    for (mode, want) in [
        (
            ColorMaterial::Emission,
            [vertex, Vec3::ONE, Vec3::ONE, Vec3::ONE],
        ),
        (
            ColorMaterial::Ambient,
            [Vec3::ONE, vertex, Vec3::ONE, Vec3::ONE],
        ),
        (
            ColorMaterial::Diffuse,
            [Vec3::ONE, Vec3::ONE, vertex, Vec3::ONE],
        ),
        (
            ColorMaterial::Specular,
            [Vec3::ONE, Vec3::ONE, Vec3::ONE, vertex],
        ),
        (
            ColorMaterial::AmbientAndDiffuse,
            [Vec3::ONE, vertex, vertex, Vec3::ONE],
        ),
    ] {
        let scene = base.with_color_material(mode);
        let got = phong::shade_point(&scene, &white(), p, n, vertex);
        let gl = e * want[0] + a * want[1] + d * want[2] + s * want[3];
        assert!(
            (got - gl).abs().max_element() <= 1e-6,
            "{mode:?}: {got} vs GL's {gl}"
        );
    }
}

/// The default mode is the crate's behaviour before the modes: the same bits.
#[test]
fn the_default_mode_is_ambient_and_diffuse() {
    assert_eq!(ColorMaterial::default(), ColorMaterial::AmbientAndDiffuse);
    let lights = [phong::Light::directional(
        Vec3::new(1.0, 1.0, 1.0),
        Vec3::ONE,
    )];
    let scene = Scene::new(&lights, phong::Viewer::Infinite(Vec3::Z));
    assert_eq!(scene.color_material, ColorMaterial::AmbientAndDiffuse);
    assert!(!scene.clamp_color);
}

/// GL's clamp: each part into `[0, 1]`, then their sum; a NaN stays NaN.
#[test]
fn the_clamp_clamps_each_part_and_the_sum() {
    let lights = [phong::Light::directional(Vec3::Z, Vec3::splat(3.0))];
    let scene = Scene::new(&lights, phong::Viewer::Infinite(Vec3::Z)).with_clamp_color(true);
    let m = Material {
        emissive: Vec3::new(-2.0, 0.0, 0.0),
        diffuse: Vec3::new(1.0, 0.1, 0.2),
        specular: Vec3::new(0.0, 0.3, 0.5),
        shininess: 1.0,
        ..Material::GL_DEFAULT
    };
    let (p, s) = phong::shade_point_split(&scene, &m, Vec3::ZERO, Vec3::Z, Vec3::ONE);
    let unclamped = scene.with_clamp_color(false);
    let (up, us) = phong::shade_point_split(&unclamped, &m, Vec3::ZERO, Vec3::Z, Vec3::ONE);
    assert_eq!(p, up.clamp(Vec3::ZERO, Vec3::ONE));
    assert_eq!(s, us.clamp(Vec3::ZERO, Vec3::ONE));
    assert_eq!(
        phong::shade_point(&scene, &m, Vec3::ZERO, Vec3::Z, Vec3::ONE),
        (p + s).clamp(Vec3::ZERO, Vec3::ONE)
    );
    // Red: emission -2 + diffuse 3 = 1 unclamped; GL clamps the sum of the clamped parts.
    assert_eq!(up.x, 1.0);
    // A NaN albedo stays NaN under the clamp.
    let nan = phong::shade_point(&scene, &m, Vec3::ZERO, Vec3::Z, Vec3::splat(f32::NAN));
    assert!(nan.x.is_nan(), "{nan}");
    let _ = bits(nan);
}

/// The occlusion scales every ambient term (the global one and each light's), nothing else.
#[test]
fn occlusion_scales_every_ambient_term_and_nothing_else() {
    let lights = [phong::Light::point(
        Vec3::new(0.0, 1.0, 2.0),
        Vec3::ONE,
        phong::Attenuation::NONE,
    )
    .with_ambient(Vec3::splat(0.25))];
    let scene = Scene {
        ambient: Vec3::splat(0.5),
        ..Scene::new(&lights, phong::Viewer::Local(Vec3::new(0.0, 0.0, 4.0)))
    };
    let m = Material::from_coefficients(Vec3::new(0.8, 0.6, 0.4), 0.5, 0.7, 0.4, 20.0);
    let (p, n, c) = (Vec3::ZERO, Vec3::Z, Vec3::new(0.9, 0.8, 0.7));
    let shade = |o: f32, m: &Material| {
        phong::shade_point_with(&scene, m, p, n, c, &PointInputs::NONE.with_occlusion(o))
    };
    let no_ambient = Material {
        ambient: Vec3::ZERO,
        ..m
    };
    // Without ambient material the occlusion changes nothing.
    for o in [0.0, 0.3, 1.0] {
        assert_eq!(shade(o, &no_ambient), shade(1.0, &no_ambient));
    }
    // With it, the difference is (1 - o) times the ambient terms.
    let ambient = shade(1.0, &m) - shade(1.0, &no_ambient);
    for o in [0.0f32, 0.25, 0.5] {
        let want = shade(1.0, &no_ambient) + ambient * o;
        assert!((shade(o, &m) - want).abs().max_element() <= 1e-6);
    }
    // Occlusion 1 is no occlusion, bit for bit.
    assert_eq!(shade(1.0, &m), phong::shade_point(&scene, &m, p, n, c));
}

//! Tiled shading against brute force (`batch::shade`, every light at every point): bit for bit
//! where a tile's lights fit one pass, within the documented rounding bound where they take
//! several; every image size; errors before anything is written.

mod common;

use glam::Vec3;
use phong::batch::{self, Surfaces};
use phong::strategies::{SceneSpec, scene, unit_vector};
use phong::tiles::{self, MAX_TILE_LIGHTS};
use phong::{Attenuation, Error, Light, Material, Scene, Viewer};
use proptest::prelude::*;

/// An image's points and per-point data, owned.
#[derive(Clone, Debug)]
struct Image {
    width: usize,
    position: [Vec<f32>; 3],
    normal: [Vec<f32>; 3],
    albedo: Option<[Vec<f32>; 3]>,
    visibility: Option<Vec<Vec<f32>>>,
}

impl Image {
    fn len(&self) -> usize {
        self.position[0].len()
    }
    fn surfaces<'a>(&'a self, vis: Option<&'a [&'a [f32]]>) -> Surfaces<'a> {
        let s = |a: &'a [Vec<f32>; 3]| [a[0].as_slice(), a[1].as_slice(), a[2].as_slice()];
        Surfaces {
            albedo: self.albedo.as_ref().map(s),
            visibility: vis,
            ..Surfaces::new(s(&self.position), s(&self.normal))
        }
    }
    fn vis(&self) -> Option<Vec<&[f32]>> {
        self.visibility
            .as_ref()
            .map(|v| v.iter().map(Vec::as_slice).collect())
    }
}

/// A `w × h` height field seen from above: point `(x, y)` at `(x·dx, y·dy, -depth)`, depths in
/// `[0.5, 18]` with jumps (the edges of objects), random unit normals.
fn image(w: usize, h: usize, lights: usize) -> impl Strategy<Value = Image> {
    let n = w * h;
    (
        phong::strategies::float_in(0.02f32..0.5),
        phong::strategies::float_in(0.02f32..0.5),
        proptest::collection::vec(0.5f32..18.0, n),
        proptest::collection::vec(unit_vector(), n),
        proptest::option::of(proptest::collection::vec(0.0f32..1.0, n)),
        proptest::option::weighted(
            0.2,
            proptest::collection::vec(proptest::collection::vec(0.0f32..=1.0, n), lights),
        ),
    )
        .prop_map(move |(dx, dy, depth, normals, albedo, visibility)| {
            let col = |f: &dyn Fn(usize) -> f32| (0..n).map(f).collect::<Vec<f32>>();
            Image {
                width: w,
                position: [
                    col(&|i| (i % w) as f32 * dx),
                    col(&|i| (i / w) as f32 * dy),
                    col(&|i| -depth[i]),
                ],
                normal: [
                    col(&|i| normals[i].x),
                    col(&|i| normals[i].y),
                    col(&|i| normals[i].z),
                ],
                albedo: albedo.map(|a| [a.clone(), col(&|i| 1.0 - a[i]), a]),
                visibility,
            }
        })
}

/// Windowed point lights of radius `0.05..3` around the image (straddling tile edges: the
/// image is at most 40 × 0.5 units wide) and across the near plane (`z` from `-19` to `+1`).
fn windowed() -> impl Strategy<Value = Light> {
    (
        -1.0f32..21.0,
        -1.0f32..21.0,
        -19.0f32..1.0,
        phong::strategies::float_in(0.05f32..3.0),
        phong::strategies::color(),
        phong::strategies::color(),
    )
        .prop_map(|(x, y, z, r, c, a)| {
            Light::point(Vec3::new(x, y, z), c, Attenuation::windowed(r).unwrap())
                .with_ambient(a * 0.1)
        })
}

/// Spot lights around the image and across the near plane, cones of 2° to 90° with hard or
/// smooth edges, pointing anywhere (mostly down the image's -z), with windowed, polynomial or
/// no attenuation: the cone bound culls the last two, which reach everywhere otherwise.
fn spotted() -> impl Strategy<Value = Light> {
    (
        (-1.0f32..21.0, -1.0f32..21.0, -19.0f32..1.0),
        unit_vector(),
        2.0f32..=90.0,
        prop_oneof![Just(0.0f32), 0.0f32..40.0],
        proptest::option::of(phong::strategies::float_in(0.1f32..=1.0)),
        0usize..3,
        phong::strategies::color(),
    )
        .prop_map(|((x, y, z), dir, cutoff, exponent, smooth, att, c)| {
            let att = match att {
                0 => Attenuation::windowed(2.0 + x * 0.1).unwrap(),
                1 => Attenuation::new(1.0, 0.1, 0.02).unwrap(),
                _ => Attenuation::NONE,
            };
            let dir = (dir + Vec3::new(0.0, 0.0, -1.5)).normalize_or(Vec3::NEG_Z);
            let spot = phong::Spot::from_degrees(dir, cutoff, exponent).unwrap();
            let light = Light::point(Vec3::new(x, y, z), c, att).with_spot(spot);
            match smooth {
                Some(f) => light.with_smooth_edge_degrees(cutoff * f * 0.99).unwrap(),
                None => light,
            }
        })
}

/// A scene of `0..=3` lights of any kind plus `windowed` local ones and a few spots.
fn scene_with_local(local: std::ops::Range<usize>) -> impl Strategy<Value = SceneSpec> {
    (
        scene(0..=3),
        proptest::collection::vec(windowed(), local),
        proptest::collection::vec(spotted(), 0..6),
    )
        .prop_map(|(mut s, w, spots)| {
            s.lights.extend(w);
            s.lights.extend(spots);
            s
        })
}

/// `tiles::shade` or `tiles::par_shade`.
type Tiled = fn(&Scene, &Material, &Surfaces, usize, [&mut [f32]; 3]) -> Result<(), Error>;

/// The image shaded by `tiled` and by `batch::shade` over every light (brute force).
fn shade_both(s: &SceneSpec, img: &Image, tiled: Tiled) -> ([Vec<f32>; 3], [Vec<f32>; 3]) {
    let n = img.len();
    let vis = img.vis();
    let surf = img.surfaces(vis.as_deref());
    let scene = s.scene();
    let mut t = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
    let mut b = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
    tiled(
        &scene,
        &s.material,
        &surf,
        img.width,
        t.each_mut().map(|c| &mut c[..]),
    )
    .unwrap();
    batch::shade(&scene, &s.material, &surf, b.each_mut().map(|c| &mut c[..])).unwrap();
    (t, b)
}

/// A scene of [`scene_with_local`]`(local)` and an image of `width × height` pixels (each
/// drawn from its range) with visibility, when it has some, for that scene's lights.
fn scene_and_image(
    width: std::ops::Range<usize>,
    height: std::ops::Range<usize>,
    local: std::ops::Range<usize>,
) -> impl Strategy<Value = (SceneSpec, Image)> {
    (width, height, scene_with_local(local)).prop_flat_map(|(w, h, s)| {
        let k = s.lights.len();
        (Just(s), image(w, h, k))
    })
}

/// The tiled result against brute force: equal where one pass suffices for every tile
/// (`lights <= cap`), else within `(2k + 3p) · 2⁻²⁴ · S`, `k` the lights and `p` the passes.
fn check(
    s: &SceneSpec,
    img: &Image,
    t: &[Vec<f32>; 3],
    b: &[Vec<f32>; 3],
) -> Result<(), TestCaseError> {
    let cap = if img.visibility.is_some() {
        8
    } else {
        MAX_TILE_LIGHTS
    };
    let k = s.lights.len();
    let passes = k.div_ceil(cap).max(1);
    let scene = s.scene();
    for i in 0..img.len() {
        for c in 0..3 {
            let (got, want) = (t[c][i], b[c][i]);
            if passes == 1 {
                prop_assert!(
                    got == want || (got.is_nan() && want.is_nan()),
                    "point {i} channel {c}: tiled {got} vs batch {want}"
                );
            } else {
                let at = |a: &[Vec<f32>; 3]| Vec3::new(a[0][i], a[1][i], a[2][i]);
                let albedo = img.albedo.as_ref().map_or(Vec3::ONE, at);
                let v: Option<Vec<f32>> = img
                    .visibility
                    .as_ref()
                    .map(|v| v.iter().map(|l| l[i]).collect());
                let r = common::reference(
                    &scene,
                    &s.material,
                    at(&img.position),
                    at(&img.normal),
                    albedo,
                    v.as_deref(),
                    0.0,
                );
                let bound = (2 * k + 3 * passes) as f64 * common::U * r.magnitude[c].max(1e-30);
                let diff = (f64::from(got) - f64::from(want)).abs();
                prop_assert!(
                    diff <= bound,
                    "point {i} channel {c}: tiled {got} vs batch {want}: {diff} > {bound}"
                );
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// Random scenes with up to 40 local lights: one pass per tile, so bit for bit.
    #[test]
    fn tiled_equals_brute_force(
        (s, img) in scene_and_image(1usize..40, 1usize..40, 0..40)
    ) {
        let (t, b) = shade_both(&s, &img, tiles::shade);
        check(&s, &img, &t, &b)?;
    }

    /// More lights than a tile's list holds: several passes, within the rounding bound.
    #[test]
    fn many_lights_take_several_passes(
        (s, img) in scene_and_image(1usize..34, 1usize..34, 60..200)
    ) {
        let (t, b) = shade_both(&s, &img, tiles::shade);
        check(&s, &img, &t, &b)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Every color material mode, per-point occlusion and GL's clamp, in tiles of one pass (bit
    /// for bit) and of several (the clamped parts added unclamped, then clamped as
    /// `batch::shade` clamps them: within the rounding bound, twice it for the two parts).
    #[test]
    fn modes_occlusion_and_the_clamp_in_tiles(
        (s, img) in scene_and_image(1usize..34, 1usize..34, 0..150),
        mode in phong::strategies::color_material(),
        clamp in any::<bool>(),
    ) {
        let n = img.len();
        let occlusion: Vec<f32> = (0..n).map(|i| (i as f32 * 0.618).fract()).collect();
        let vis = img.vis();
        let surf = img.surfaces(vis.as_deref()).with_occlusion(&occlusion);
        let scene = s.scene().with_color_material(mode).with_clamp_color(clamp);
        let mut t = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        let mut b = t.clone();
        tiles::shade(&scene, &s.material, &surf, img.width, t.each_mut().map(|c| &mut c[..])).unwrap();
        batch::shade(&scene, &s.material, &surf, b.each_mut().map(|c| &mut c[..])).unwrap();
        let cap = if img.visibility.is_some() { 8 } else { MAX_TILE_LIGHTS };
        let k = s.lights.len();
        let passes = k.div_ceil(cap).max(1);
        for i in 0..n {
            let at = |a: &[Vec<f32>; 3]| Vec3::new(a[0][i], a[1][i], a[2][i]);
            let albedo = img.albedo.as_ref().map_or(Vec3::ONE, at);
            let v: Option<Vec<f32>> = img.visibility.as_ref().map(|v| v.iter().map(|l| l[i]).collect());
            let point = common::Point {
                p: at(&img.position),
                n: at(&img.normal),
                albedo,
                visibility: v.as_deref(),
                per_point: common::PerPoint { occlusion: Some(occlusion[i]), ..Default::default() },
            };
            let r = common::reference_per_point(&scene, &s.material, point, 0.0);
            for c in 0..3 {
                let (got, want) = (t[c][i], b[c][i]);
                if passes == 1 {
                    prop_assert!(got == want || (got.is_nan() && want.is_nan()), "point {i} channel {c}: {got} vs {want}");
                } else {
                    let parts = if clamp { 2.0 } else { 1.0 };
                    let bound = parts * (2 * k + 3 * passes) as f64 * common::U * r.magnitude[c].max(1e-30);
                    let diff = (f64::from(got) - f64::from(want)).abs();
                    prop_assert!(diff <= bound, "point {i} channel {c}: tiled {got} vs batch {want}: {diff} > {bound}");
                }
                if clamp {
                    prop_assert!((0.0..=1.0).contains(&got) || got.is_nan());
                }
            }
        }
    }
}

/// A surface seen from above whose neighboring normals agree (the kernels' skips are tested per
/// lane group there, as on a frame): `w × h` points `0.25` apart on the plane `z = -2`, each
/// moved up or down by `0..0.2`, each normal tilted from `+z` by up to 45°.
fn coherent_image(w: usize, h: usize) -> impl Strategy<Value = Image> {
    let n = w * h;
    (
        proptest::collection::vec(0.0f32..0.2, n),
        proptest::collection::vec((-1.0f32..1.0, -1.0f32..1.0), n),
    )
        .prop_map(move |(bump, tilt)| {
            let col = |f: &dyn Fn(usize) -> f32| (0..n).map(f).collect::<Vec<f32>>();
            let normal = |i: usize| Vec3::new(tilt[i].0, tilt[i].1, 1.0).normalize();
            Image {
                width: w,
                position: [
                    col(&|i| (i % w) as f32 * 0.25),
                    col(&|i| (i / w) as f32 * 0.25),
                    col(&|i| -2.0 + bump[i]),
                ],
                normal: [
                    col(&|i| normal(i).x),
                    col(&|i| normal(i).y),
                    col(&|i| normal(i).z),
                ],
                albedo: None,
                visibility: None,
            }
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The frame's case: every light a windowed point light of one kind (all with an ambient
    /// term or none), more of them than a kernel's chunk of 16 and up to a tile's list, in front
    /// of the surface, behind it (facing away) and out of reach, over coherent normals: so a
    /// tile's survivors take the specialized kernel through all its lights with the skips
    /// tested first (`model::terms::idle`), and `batch::shade` the chunked one. Bit for bit.
    #[test]
    fn a_tiles_many_lights_of_one_kind_over_a_coherent_surface(
        lights in proptest::collection::vec(
            (-1.0f32..11.0, -1.0f32..4.0, -5.0f32..1.0, phong::strategies::float_in(0.05f32..3.0)),
            17..=64,
        ),
        ambient in any::<bool>(),
        shininess in prop_oneof![Just(32.0f32), Just(24.5f32), Just(128.0f32)],
        img in (1usize..40, 1usize..12).prop_flat_map(|(w, h)| coherent_image(w, h)),
    ) {
        let lights: Vec<Light> = lights
            .iter()
            .map(|&(x, y, z, r)| {
                let l = Light::point(Vec3::new(x, y, z), Vec3::new(0.9, 0.7, 0.5), Attenuation::windowed(r).unwrap());
                if ambient { l.with_ambient(Vec3::splat(0.05)) } else { l }
            })
            .collect();
        let scene = Scene::new(&lights, Viewer::Local(Vec3::new(5.0, 1.5, 6.0)));
        let m = Material::from_coefficients(Vec3::new(0.8, 0.6, 0.4), 0.1, 0.7, 0.5, shininess);
        let n = img.len();
        let surf = img.surfaces(None);
        let mut t = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        let mut b = t.clone();
        tiles::shade(&scene, &m, &surf, img.width, t.each_mut().map(|c| &mut c[..])).unwrap();
        batch::shade(&scene, &m, &surf, b.each_mut().map(|c| &mut c[..])).unwrap();
        for c in 0..3 {
            for i in 0..n {
                prop_assert_eq!(t[c][i].to_bits(), b[c][i].to_bits(), "point {} channel {}", i, c);
            }
        }
        // Not vacuous: some point is lit (the lights in front of it reach it).
        prop_assume!(t.iter().flatten().any(|&c| c > 0.1));
    }
}

#[cfg(feature = "rayon")]
proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// `par_shade_covered` is `shade_covered`, bit for bit, and leaves the uncovered points.
    #[test]
    fn par_shade_covered_is_shade_covered(
        (s, img) in scene_and_image(1usize..40, 1usize..40, 0..90),
        seed in any::<u32>(),
    ) {
        let n = img.len();
        let covered: Vec<bool> = (0..n).map(|i| (i as u32).wrapping_mul(2_654_435_761) ^ seed > u32::MAX / 3).collect();
        let vis = img.vis();
        let surf = img.surfaces(vis.as_deref());
        let scene = s.scene();
        let mut a = [vec![-3.0; n], vec![-3.0; n], vec![-3.0; n]];
        let mut b = a.clone();
        tiles::shade_covered(&scene, &s.material, &surf, img.width, &covered, a.each_mut().map(|c| &mut c[..])).unwrap();
        tiles::par_shade_covered(&scene, &s.material, &surf, img.width, &covered, b.each_mut().map(|c| &mut c[..])).unwrap();
        for c in 0..3 {
            for i in 0..n {
                prop_assert_eq!(a[c][i].to_bits(), b[c][i].to_bits());
                prop_assert!(covered[i] || a[c][i] == -3.0);
            }
        }
    }
}

#[cfg(feature = "rayon")]
proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// `par_shade` is `shade`, bit for bit.
    #[test]
    fn par_shade_is_shade(
        (s, img) in scene_and_image(1usize..40, 1usize..70, 0..120)
    ) {
        let (t, _) = shade_both(&s, &img, tiles::shade);
        let (p, _) = shade_both(&s, &img, tiles::par_shade);
        for c in 0..3 {
            for i in 0..img.len() {
                prop_assert_eq!(t[c][i].to_bits(), p[c][i].to_bits());
            }
        }
    }
}

/// A fixed scene of local lights plus one directional light.
fn fixed_scene() -> SceneSpec {
    let mut lights = vec![Light::directional(
        Vec3::new(0.3, 0.2, 1.0),
        Vec3::splat(0.2),
    )];
    for i in 0..30 {
        let f = i as f32;
        lights.push(Light::point(
            Vec3::new((f * 1.7) % 6.0, (f * 0.9) % 4.0, -1.0 - (f * 0.37) % 3.0),
            Vec3::new(0.5, 0.4 + 0.01 * f, 0.3),
            Attenuation::windowed(0.3 + (f * 0.13) % 1.0).unwrap(),
        ));
    }
    SceneSpec {
        lights,
        ambient: Vec3::splat(0.05),
        viewer: Viewer::Local(Vec3::new(2.0, 2.0, 5.0)),
        specular: phong::Specular::BlinnPhong,
        two_sided: false,
        back: None,
        material: Material {
            emissive: Vec3::new(0.01, 0.02, 0.03),
            ..Material::from_coefficients(Vec3::ONE, 0.2, 0.7, 0.4, 24.0)
        },
    }
}

/// A `w × h` plane at `z = -2` facing +z, spanning about 6 × 4 units.
fn plane(w: usize, h: usize) -> Image {
    let n = w * h;
    let col = |f: &dyn Fn(usize) -> f32| (0..n).map(f).collect::<Vec<f32>>();
    Image {
        width: w,
        position: [
            col(&|i| (i % w) as f32 * 6.0 / w as f32),
            col(&|i| (i / w) as f32 * 4.0 / h.max(1) as f32),
            col(&|i| -2.0 - 0.1 * ((i % 7) as f32)),
        ],
        normal: [col(&|_| 0.0), col(&|_| 0.0), col(&|_| 1.0)],
        albedo: None,
        visibility: None,
    }
}

#[test]
fn every_image_size_works() {
    let s = fixed_scene();
    for (w, h) in [
        (1, 1),
        (1, 2),
        (2, 1),
        (15, 1),
        (16, 16),
        (17, 17),
        (33, 5),
        (5, 40),
        (1, 70),
        (200, 1),
        (31, 33),
        (65, 9),
        (64, 8),
        (3, 0),
    ] {
        let img = plane(w, h);
        let (t, b) = shade_both(&s, &img, tiles::shade);
        assert_eq!(t, b, "{w} x {h}");
    }
}

/// More lights than the reach spheres cached per call (1024): the rest are tested one by one,
/// with the same answers.
#[test]
fn more_lights_than_the_cache_holds() {
    let mut s = fixed_scene();
    for i in 0..1100 {
        let f = i as f32;
        s.lights.push(Light::point(
            Vec3::new(
                (f * 0.731) % 6.0,
                (f * 0.377) % 4.0,
                -1.5 - (f * 0.19) % 1.5,
            ),
            Vec3::splat(0.01),
            Attenuation::windowed(0.2 + (f * 0.07) % 0.6).unwrap(),
        ));
    }
    // A few lights past the cache in every tile's reach, and one far from every point.
    for i in 0..70 {
        s.lights.push(Light::point(
            Vec3::new(3.0, 2.0, -2.0 + 0.001 * i as f32),
            Vec3::splat(0.02),
            Attenuation::windowed(9.0).unwrap(),
        ));
    }
    s.lights.push(Light::point(
        Vec3::new(0.0, 0.0, 40.0),
        Vec3::ONE,
        Attenuation::windowed(1.0).unwrap(),
    ));
    let img = plane(45, 9);
    let (t, b) = shade_both(&s, &img, tiles::shade);
    check(&s, &img, &t, &b).unwrap();
}

#[test]
fn a_non_finite_point_gets_what_batch_gives_it() {
    let s = fixed_scene();
    let mut img = plane(37, 21);
    img.position[2][3 * 37 + 20] = f32::NAN;
    img.position[0][17] = f32::INFINITY;
    img.normal[1][20 * 37 + 36] = f32::NAN;
    img.normal[0][40] = 3.0; // too long a normal: that tile keeps every light
    let (t, b) = shade_both(&s, &img, tiles::shade);
    for c in 0..3 {
        for i in 0..img.len() {
            let (x, y) = (t[c][i], b[c][i]);
            assert!(x == y || (x.is_nan() && y.is_nan()), "{i}: {x} vs {y}");
        }
    }
    assert!(t[0][3 * 37 + 20].is_nan());
}

#[test]
fn no_light_or_only_far_ones_leave_emission_and_ambient() {
    let mut s = fixed_scene();
    s.lights.clear();
    let img = plane(20, 20);
    let (t, b) = shade_both(&s, &img, tiles::shade);
    assert_eq!(t, b);
    s.lights.push(Light::point(
        Vec3::new(0.0, 0.0, 50.0),
        Vec3::ONE,
        Attenuation::windowed(1.0).unwrap(),
    ));
    let (t, b) = shade_both(&s, &img, tiles::shade);
    assert_eq!(t, b);
}

#[test]
fn bad_input_is_an_error_and_nothing_is_written() {
    let s = fixed_scene();
    let scene = s.scene();
    let img = plane(6, 4);
    let surf = img.surfaces(None);
    let run = |width: usize, surf: &Surfaces, scene: &Scene, len: usize| {
        let mut o = [vec![7.0f32; len], vec![7.0; len], vec![7.0; len]];
        let r = tiles::shade(
            scene,
            &s.material,
            surf,
            width,
            o.each_mut().map(|c| &mut c[..]),
        );
        assert!(o.iter().all(|c| c.iter().all(|&x| x == 7.0)));
        r
    };
    assert_eq!(run(0, &surf, &scene, 24), Err(Error::ZeroWidth));
    assert_eq!(
        run(5, &surf, &scene, 24),
        Err(Error::NotRectangular { len: 24, width: 5 })
    );
    assert_eq!(
        run(25, &surf, &scene, 24),
        Err(Error::NotRectangular { len: 24, width: 25 })
    );
    assert!(matches!(
        run(6, &surf, &scene, 23),
        Err(Error::LengthMismatch {
            slice: "out[0]",
            ..
        })
    ));
    let short = vec![0.0; 23];
    let bad = Surfaces {
        normal: [&short, &img.normal[1], &img.normal[2]],
        ..surf
    };
    assert!(matches!(
        run(6, &bad, &scene, 24),
        Err(Error::LengthMismatch {
            slice: "normal[0]",
            ..
        })
    ));
    let mut lights = s.lights.clone();
    lights[3].diffuse.x = f32::NAN;
    let bad_scene = Scene {
        lights: &lights,
        ..scene
    };
    assert!(matches!(
        run(6, &surf, &bad_scene, 24),
        Err(Error::NotFinite(_))
    ));
    let vis: Vec<&[f32]> = vec![&short; 2];
    let bad_vis = Surfaces {
        visibility: Some(&vis),
        ..surf
    };
    assert!(matches!(
        run(6, &bad_vis, &scene, 24),
        Err(Error::VisibilityCount { .. })
    ));
    // Empty: any nonzero width.
    let empty = plane(4, 0);
    assert_eq!(run(4, &empty.surfaces(None), &scene, 0), Ok(()));
    assert_eq!(
        run(0, &empty.surfaces(None), &scene, 0),
        Err(Error::ZeroWidth)
    );
    for e in [
        Error::ZeroWidth,
        Error::NotRectangular { len: 24, width: 5 },
    ] {
        assert!(!e.to_string().is_empty());
    }
    assert_eq!(
        Error::NotRectangular { len: 24, width: 5 }.to_string(),
        "24 points do not make whole rows of width 5 (24 is not a multiple of 5)"
    );
}

/// A scene of `light` alone, no global ambient, the viewer at infinity along +z.
fn lone_light(light: Light, specular: phong::Specular, material: Material) -> SceneSpec {
    SceneSpec {
        lights: vec![light],
        ambient: Vec3::ZERO,
        viewer: Viewer::Infinite(Vec3::Z),
        specular,
        two_sided: false,
        back: None,
        material,
    }
}

/// An image `width` wide of points at `(x, 0, 0)` facing +z.
fn on_the_x_axis(width: usize, x: Vec<f32>) -> Image {
    let n = x.len();
    let (zero, one) = (vec![0.0; n], vec![1.0; n]);
    Image {
        width,
        position: [x, zero.clone(), zero.clone()],
        normal: [zero.clone(), zero, one],
        albedo: None,
        visibility: None,
    }
}

/// A spot of cutoff 1 (a cone of zero angle) whose axis passes through the points, and
/// narrow cones with the points on their rim: where `batch::shade` lights a point, so does
/// the tile (the fuzzer's `specular/spot-cutoff-1-culled`: the cull measured the distance
/// from the axis as `sqrt(|v|² - a²)`, which cancels, and culled a light the kernels keep).
#[test]
fn narrow_spots_are_never_culled_where_batch_lights_them() {
    let m = Material::from_coefficients(Vec3::ONE, 0.0, 0.8, 0.0, 16.0);
    let mut lit = 0;
    for k in 0..40u32 {
        let t = k as f32;
        let apex = Vec3::new(14.75 + t, 14.75 - 0.3 * t, 14.75 + 0.7 * t);
        let axis = -apex;
        for cutoff in [1.0, 0.999_999_9, 0.999_999, 0.999_99, 0.9999] {
            let spot = phong::Spot {
                direction: axis,
                cos_cutoff: cutoff,
                exponent: 0.0,
            };
            let light = Light::point(apex, Vec3::ONE, Attenuation::new(1.0, 0.22, 0.2).unwrap())
                .with_spot(spot);
            let s = lone_light(light, phong::Specular::BlinnPhong, m);
            // Points at the origin (on the axis) and around it, a rim's width apart.
            let n = 8;
            let r = apex.length() * (1.0 - cutoff * cutoff).max(0.0).sqrt();
            let x: Vec<f32> = (0..n).map(|i| r * (i as f32 / 4.0 - 0.75)).collect();
            let img = on_the_x_axis(n, x);
            let (tt, bb) = shade_both(&s, &img, tiles::shade);
            assert_eq!(tt, bb, "apex {apex}, cutoff {cutoff}");
            lit += bb[0].iter().filter(|&&v| v > 0.0).count();
        }
    }
    assert!(
        lit > 0,
        "no point was lit: the test would not see a culled light"
    );
}

/// A hard 90° spot (`cos_cutoff = 0`) whose apex is within `2⁻⁶⁰` of the points, behind them
/// as its axis goes: the kernels take such a point as at the light (`L = 0`, so `-L·S = 0`,
/// inside the cone), so the light's ambient term reaches it, and the tile must keep the light
/// (the fuzzer's `tiles` case: a point at the origin, the light `2.6·10⁻²⁷` from it, culled
/// by the cone test, which measured the exact geometry).
#[test]
fn a_90_degree_spot_at_the_points_is_never_culled() {
    let m = Material {
        ambient: Vec3::new(1.75, 1.25, 0.75),
        ..Material::GL_DEFAULT
    };
    let mut lit = 0;
    for k in 0..24u32 {
        let t = k as f32;
        let apex = Vec3::new(1.0 + 0.1 * t, -2.25 + 0.2 * t, 1.0 - 0.15 * t) * 1e-27;
        // The axis from the apex away from the points, turned a little: the points lie
        // behind the apex.
        let spot = phong::Spot {
            direction: apex * 1e27 + Vec3::new(0.25, -0.5, 0.125) * (t / 24.0),
            cos_cutoff: 0.0,
            exponent: 0.0,
        };
        let light = Light::point(apex, Vec3::new(1.5, 0.0, 0.0), Attenuation::NONE)
            .with_ambient(Vec3::new(0.25, 0.5, 1.0))
            .with_spot(spot);
        let s = lone_light(light, phong::Specular::Phong, m);
        // Points at the origin: each tile's box is that one point, the apex outside it.
        let img = on_the_x_axis(1 << (k % 4), vec![0.0; 8]);
        let (tt, bb) = shade_both(&s, &img, tiles::shade);
        assert_eq!(tt, bb, "apex {apex}");
        lit += bb[2].iter().filter(|&&v| v > 0.0).count();
    }
    assert!(lit > 0, "no point got the light's ambient term");
}

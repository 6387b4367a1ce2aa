//! The kernels' skips (`model::terms::add_light_deferred`, `beyond_reach`) against the same
//! kernels with them off (`model::prepare::no_skips`), bit for bit, on every lane type and
//! level, over random coherent scenes where they fire: points on a plane with one normal (some
//! lanes NaN or too long), lights behind it, spots aimed away, windowed lights out of reach,
//! grazing highlights below the `pow` flush, with and without per-light ambient terms,
//! visibility, two-sided lighting and per-point specular data. And that each kind of skip did
//! fire (the counters of `model::prepare::fired`), so the comparison is not vacuous.

extern crate std;

use std::vec::Vec;

use glam::Vec3;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

use crate::batch::{self, Surfaces};
use crate::dispatch::{Isa, Level};
use crate::lanes::Lane;
use crate::model::prepare::{Skip, no_skips, tests::FIRED};
use crate::{Attenuation, Light, Material, Scene, Specular, Spot, Viewer};

/// A deterministic generator (xorshift64*), seeded by proptest.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f32 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        ((self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 40) as f32) / (1u64 << 24) as f32
    }
    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.next()
    }
    fn chance(&mut self, p: f32) -> bool {
        self.next() < p
    }
    fn unit(&mut self) -> Vec3 {
        loop {
            let v = Vec3::new(
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
            );
            if (0.01..=1.0).contains(&v.length_squared()) {
                return v.normalize();
            }
        }
    }
}

/// One random coherent scene, shaded through every path with and without the skips.
struct Case {
    lights: Vec<Light>,
    material: Material,
    back: Option<Material>,
    viewer: Viewer,
    specular: Specular,
    two_sided: bool,
    p: [Vec<f32>; 3],
    n: [Vec<f32>; 3],
    vis: Option<Vec<Vec<f32>>>,
    amount: Option<Vec<f32>>,
    power: Option<Vec<f32>>,
}

impl Case {
    fn new(seed: u64) -> Case {
        let mut r = Rng(seed | 1);
        let m = r.unit();
        let a = m.any_orthonormal_vector();
        let b = m.cross(a);
        let o = Vec3::new(r.range(-2.0, 2.0), r.range(-2.0, 2.0), r.range(-2.0, 2.0));
        let count = 16 * (1 + (r.next() * 4.0) as usize) + (r.next() * 16.0) as usize;
        let (mut p, mut n) = ([(); 3].map(|_| Vec::new()), [(); 3].map(|_| Vec::new()));
        let spread = r.range(0.05, 2.0);
        for i in 0..count {
            let at = o + a * spread * r.range(-1.0, 1.0) + b * spread * r.range(-1.0, 1.0);
            // Mostly the plane's normal; now and then a NaN one, a long one, or a flipped one.
            let normal = match (r.chance(0.03), r.chance(0.03), i % 37 == 5) {
                (true, _, _) => Vec3::new(f32::NAN, m.y, m.z),
                (_, true, _) => m * 1.2,
                (_, _, true) => -m,
                _ => m,
            };
            for c in 0..3 {
                p[c].push(at[c]);
                n[c].push(normal[c]);
            }
        }
        let mut lights = Vec::new();
        for _ in 0..(1 + (r.next() * 6.0) as usize) {
            // Behind the plane (facing away) most of the time.
            let side = if r.chance(0.7) { -1.0 } else { 1.0 };
            // Now and then just off the plane, where the decisions are close.
            let off = if r.chance(0.3) {
                r.range(0.0, 0.05)
            } else {
                r.range(0.1, 3.0)
            };
            let at = o + m * side * off + a * r.range(-2.0, 2.0);
            let color = Vec3::new(r.next(), r.next(), r.next());
            let mut light = match (r.next() * 5.0) as u32 {
                0 => Light::directional(-m * side + a * r.range(-0.3, 0.3), color),
                1 => Light::point(at, color, Attenuation::NONE),
                2 => Light::point(at, color, Attenuation::windowed(r.range(0.2, 3.0)).unwrap()),
                3 => Light::point(at, color, Attenuation::unclamped(0.0, 0.0, 1.0).unwrap()),
                _ => Light::point(at, color, Attenuation::new(1.0, 0.09, 0.032).unwrap()),
            };
            if r.chance(0.3) {
                light = light.with_ambient(Vec3::splat(r.range(0.0, 0.3)));
            }
            if matches!(light.source, crate::Source::Point(_)) && r.chance(0.4) {
                // Aimed away from the plane or at it.
                let dir = if r.chance(0.6) { m * side } else { -m * side } + a * r.range(-0.5, 0.5);
                let spot = Spot::from_degrees(dir, r.range(10.0, 80.0), r.range(0.0, 8.0)).unwrap();
                light = light.with_spot(spot);
                if r.chance(0.5) {
                    light = light.with_smooth_edge(spot.cos_cutoff + 0.5 * (1.0 - spot.cos_cutoff));
                }
            }
            lights.push(light);
        }
        // Integer exponents mostly (the squaring path, whose flush the skip follows).
        let shininess = match (r.next() * 6.0) as u32 {
            0 => 32.5,
            1 => 1.0,
            2 => 0.0,
            3 => 128.0,
            _ => (1 + (r.next() * 64.0) as u32) as f32,
        };
        let material = Material {
            emissive: Vec3::splat(0.01),
            ..Material::from_coefficients(Vec3::ONE, 0.1, 0.7, 0.5, shininess)
        };
        let back = r.chance(0.3).then(|| Material {
            shininess: (r.next() * 20.0).floor(),
            ..material
        });
        let viewer = if r.chance(0.5) {
            Viewer::Local(o + m * r.range(-3.0, 3.0) + b * r.range(-3.0, 3.0))
        } else {
            Viewer::Infinite(r.unit())
        };
        let specular = [
            Specular::BlinnPhong,
            Specular::Phong,
            Specular::NormalizedBlinnPhong,
        ][(r.next() * 3.0) as usize % 3];
        let two_sided = r.chance(0.4);
        let vis = r.chance(0.3).then(|| {
            (0..lights.len())
                .map(|_| {
                    (0..count)
                        .map(|i| if i == 7 { f32::NAN } else { r.next() })
                        .collect()
                })
                .collect()
        });
        let specular_data = r.chance(0.2);
        let amount = specular_data.then(|| (0..count).map(|_| r.next()).collect());
        let power = (specular_data && r.chance(0.5))
            .then(|| (0..count).map(|_| r.range(0.0, 64.0)).collect());
        Case {
            lights,
            material,
            back,
            viewer,
            specular,
            two_sided,
            p,
            n,
            vis,
            amount,
            power,
        }
    }

    fn scene(&self) -> Scene<'_> {
        let mut scene = Scene::new(&self.lights, self.viewer);
        scene.ambient = Vec3::splat(0.2);
        scene.specular = self.specular;
        scene.two_sided = self.two_sided;
        scene.back = self.back;
        scene
    }

    /// `shade` on the lanes `L` (`None`: at `level`), as bits.
    fn shade<L: Lane>(&self, level: Option<Level>, vis: &[&[f32]]) -> Vec<u32> {
        let [p0, p1, p2] = &self.p;
        let [n0, n1, n2] = &self.n;
        let mut s = Surfaces::new([p0, p1, p2], [n0, n1, n2]);
        if self.vis.is_some() {
            s.visibility = Some(vis);
        }
        s.specular_amount = self.amount.as_deref();
        s.specular_power = self.power.as_deref();
        let count = p0.len();
        let (mut r, mut g, mut b) = (
            std::vec![0.0; count],
            std::vec![0.0; count],
            std::vec![0.0; count],
        );
        let scene = self.scene();
        let res = match level {
            Some(level) => {
                batch::shade_with(level, &scene, &self.material, &s, [&mut r, &mut g, &mut b])
            }
            None => batch::shade_lanes::<L>(&scene, &self.material, &s, [&mut r, &mut g, &mut b]),
        };
        assert_eq!(res, Ok(()));
        r.iter().chain(&g).chain(&b).map(|x| x.to_bits()).collect()
    }

    /// `shade_point` at every point, as bits (no visibility or per-point data: its inputs).
    fn points(&self) -> Vec<u32> {
        let scene = self.scene();
        (0..self.p[0].len())
            .flat_map(|i| {
                let at = |c: &[Vec<f32>; 3]| Vec3::new(c[0][i], c[1][i], c[2][i]);
                let c =
                    crate::shade_point(&scene, &self.material, at(&self.p), at(&self.n), Vec3::ONE);
                [c.x.to_bits(), c.y.to_bits(), c.z.to_bits()]
            })
            .collect()
    }

    /// Every path with the skips equals itself without them (and skips nothing without them).
    fn check(&self) -> Result<(), TestCaseError> {
        let vis: Vec<&[f32]> = self.vis.iter().flatten().map(Vec::as_slice).collect();
        macro_rules! same {
            ($what:expr, $e:expr) => {
                let with = $e;
                // With the skips off, none fires: the two runs take different paths.
                let before = FIRED.with(core::cell::Cell::get);
                let without = no_skips(|| $e);
                prop_assert_eq!(
                    FIRED.with(core::cell::Cell::get),
                    before,
                    "{} skipped with the skips off",
                    $what
                );
                prop_assert!(with == without, "{} differs with the skips", $what);
            };
        }
        same!("f32", self.shade::<f32>(None, &vis));
        same!("f32x4", self.shade::<wide::f32x4>(None, &vis));
        same!("f32x8", self.shade::<wide::f32x8>(None, &vis));
        same!("f32x16", self.shade::<wide::f32x16>(None, &vis));
        let best = Level::detect_or_baseline();
        for isa in [Isa::Baseline, Isa::Avx2Fma, Isa::Avx512] {
            let level = best.at_most(isa);
            same!(
                std::format!("{:?}", level.isa()),
                self.shade::<f32>(Some(level), &vis)
            );
        }
        if self.vis.is_none() && self.amount.is_none() {
            same!("shade_point", self.points());
        }
        Ok(())
    }
}

/// The skips give the bits of not skipping, and every kind of them fires.
///
/// Not under Miri: it compares the bits of two runs, and Miri makes float results
/// non-deterministic on purpose (NaN payloads, a few ulps on operations IEEE does not require
/// to be exact), so two runs of the same arithmetic may differ there; the test checks
/// arithmetic, not memory safety, and `cargo test` runs it natively (and it took 4 of Miri's 5
/// minutes).
#[test]
#[cfg_attr(
    miri,
    ignore = "bit comparison of two runs; Miri's floats are non-deterministic by design"
)]
fn skips_are_bit_exact() {
    FIRED.with(|c| c.set([0; 4]));
    let mut runner = TestRunner::new(Config {
        cases: 96,
        failure_persistence: None,
        ..Config::default()
    });
    runner
        .run(&any::<u64>(), |seed| Case::new(seed).check())
        .unwrap();
    let fired = FIRED.with(core::cell::Cell::get);
    std::eprintln!("skips fired (light, lit, flush, reach): {fired:?}");
    for kind in [Skip::Light, Skip::Lit, Skip::Flush, Skip::Reach] {
        assert!(fired[kind as usize] > 0, "{kind:?} never fired: {fired:?}");
    }
}

/// The uniform kernels test for skips only where a group's normals agree (`At::coherent`):
/// lights behind a plane are skipped there, and not in groups whose lanes all face away from
/// the lights but whose normals are more than 90° apart (the test is not made at all). With 4
/// lights (`AllLights`) and with 20 (`Blocked`, whose chunks of one kind of light take the
/// uniform kernel too: a tile's survivors).
#[test]
fn the_uniform_kernels_test_skips_in_coherent_groups() {
    for k in [4u64, 20] {
        uniform_skips_with(k);
    }
}

/// [`the_uniform_kernels_test_skips_in_coherent_groups`] with `k` lights.
fn uniform_skips_with(k: u64) {
    let lights: Vec<Light> = (0..k)
        .map(|i| {
            Light::point(
                Vec3::new(0.1 * i as f32, 0.0, 100.0),
                Vec3::ONE,
                Attenuation::NONE,
            )
        })
        .collect();
    let scene = Scene::new(&lights, Viewer::Local(Vec3::new(0.0, 0.0, -5.0)));
    let material = Material::from_coefficients(Vec3::ONE, 0.1, 0.7, 0.5, 32.0);
    let count = 64;
    let p = grid(count);
    // Every normal faces away from every light (`N·d < 0`: the lights are far above, the
    // normals point down: `N·d <= 0.995 · 1 - 0.0999 · 100 < 0`); `spread`: alternately tilted
    // left and right by almost 90°.
    let fired_with = |spread: bool| {
        let n: [Vec<f32>; 3] = [
            (0..count)
                .map(|i| match (spread, i % 2) {
                    (false, _) => 0.0,
                    (true, 0) => 0.995,
                    (true, _) => -0.995,
                })
                .collect(),
            std::vec![0.0; count],
            std::vec![if spread { -0.0999 } else { -1.0 }; count],
        ];
        let s = Surfaces::new([&p[0], &p[1], &p[2]], [&n[0], &n[1], &n[2]]);
        let mut out = [(); 3].map(|_| std::vec![0.0; count]);
        let [r, g, b] = &mut out;
        FIRED.with(|c| c.set([0; 4]));
        batch::shade_lanes::<wide::f32x16>(&scene, &material, &s, [r, g, b]).unwrap();
        FIRED.with(core::cell::Cell::get)
    };
    assert_eq!(
        fired_with(false),
        [4 * k, 0, 0, 0],
        "{k} lights, coherent: every light of every group skipped"
    );
    // (`compact` builds run every scene through the general kernel, which tests every group.)
    let expected = if crate::lanes::COMPACT { 4 * k } else { 0 };
    assert_eq!(
        fired_with(true),
        [expected, 0, 0, 0],
        "{k} lights, normals 168° apart: no skip tested"
    );
}

/// `count` points of the plane `z = 0`, 8 to a row, `0.1` apart.
fn grid(count: usize) -> [Vec<f32>; 3] {
    [
        (0..count).map(|i| (i % 8) as f32 * 0.1).collect(),
        (0..count).map(|i| (i / 8) as f32 * 0.1).collect(),
        std::vec![0.0; count],
    ]
}

/// As [`the_uniform_kernels_test_skips_in_coherent_groups`], for the highlight's skip: lit
/// lanes whose highlights are all below the `pow` flush skip it where the group's normals
/// agree, and do not test it where they are 168° apart.
#[test]
fn the_uniform_kernels_test_the_flush_in_coherent_groups() {
    // A light and a viewer straight above (`H = +z`); every normal tilted 84° from `+z`, so
    // `N·L = N·H = 0.1045`, lit, and `(N·H)^128 ≈ 3e-126`, far below the flush (`2⁻¹²⁶` is
    // the smallest normal `f32`; the flush is at `y^64 < 2⁻¹²⁶` or above).
    let lights = [Light::directional(Vec3::Z, Vec3::ONE); 4];
    let scene = Scene::new(&lights, Viewer::Infinite(Vec3::Z));
    let material = Material::from_coefficients(Vec3::ONE, 0.1, 0.7, 0.5, 128.0);
    let count = 64;
    let p = grid(count);
    let (sin, cos) = 84f32.to_radians().sin_cos();
    let fired_with = |spread: bool| {
        let nx = (0..count)
            .map(|i| if spread && i % 2 == 1 { -sin } else { sin })
            .collect::<Vec<f32>>();
        let n: [Vec<f32>; 3] = [nx, std::vec![0.0; count], std::vec![cos; count]];
        let s = Surfaces::new([&p[0], &p[1], &p[2]], [&n[0], &n[1], &n[2]]);
        let mut out = [(); 3].map(|_| std::vec![0.0; count]);
        let [r, g, b] = &mut out;
        FIRED.with(|c| c.set([0; 4]));
        batch::shade_lanes::<wide::f32x16>(&scene, &material, &s, [r, g, b]).unwrap();
        assert!(out[0].iter().all(|&c| c > 0.0), "the lanes are lit");
        FIRED.with(core::cell::Cell::get)
    };
    assert_eq!(
        fired_with(false),
        [0, 0, 4 * 4, 0],
        "coherent: every highlight of every group skipped"
    );
    let expected = if crate::lanes::COMPACT { 4 * 4 } else { 0 };
    assert_eq!(
        fired_with(true),
        [0, 0, expected, 0],
        "normals 168° apart: no skip tested"
    );
}

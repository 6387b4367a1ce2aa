//! The `approx` impls compare every field and every lane, and nothing that is not a float
//! approximately.

use super::*;
use approx::{
    abs_diff_eq, abs_diff_ne, assert_abs_diff_eq, assert_relative_eq, assert_ulps_eq, relative_eq,
    relative_ne, ulps_eq, ulps_ne,
};
use wide::{f32x4, f32x8, f32x16};

/// `x` moved by `k` ulps (toward +∞ for positive `x` and `k`).
fn ulps(x: f32, k: i32) -> f32 {
    f32::from_bits(x.to_bits().wrapping_add_signed(k))
}

/// A value with distinct, non-trivial components in every lane.
fn base<T: Lane>() -> Vec3x<T> {
    let mut a = [[0.0f32; 16]; 3];
    for (c, comp) in a.iter_mut().enumerate() {
        for (i, v) in comp.iter_mut().enumerate() {
            *v = 0.1 + 0.37 * c as f32 + 0.05 * i as f32;
        }
    }
    Vec3x::new(T::load(&a[0]), T::load(&a[1]), T::load(&a[2]))
}

/// `v` with lane `lane` of component `comp` replaced by `f(old)`.
fn with_lane<T: Lane>(v: Vec3x<T>, comp: usize, lane: usize, f: impl Fn(f32) -> f32) -> Vec3x<T> {
    let mut a = [[0.0f32; 16]; 3];
    let [x, y, z] = &mut a;
    v.store([&mut x[..], &mut y[..], &mut z[..]]);
    a[comp][lane] = f(a[comp][lane]);
    Vec3x::new(T::load(&a[0]), T::load(&a[1]), T::load(&a[2]))
}

/// One lane of one component off, in every position: each comparison must notice it.
fn every_lane_counts<T: Lane + PartialEq>() {
    let a = base::<T>();
    assert_abs_diff_eq!(a, a, epsilon = 0.0);
    assert_relative_eq!(a, a, epsilon = 0.0, max_relative = 0.0);
    assert_ulps_eq!(a, a, epsilon = 0.0, max_ulps = 0);
    for comp in 0..3 {
        for lane in 0..T::LANES {
            // 1e-3 off: beyond epsilon 1e-4, within 1e-2.
            let b = with_lane(a, comp, lane, |x| x + 1e-3);
            assert!(abs_diff_ne!(a, b, epsilon = 1e-4), "{comp} {lane}");
            assert!(abs_diff_eq!(a, b, epsilon = 1e-2), "{comp} {lane}");
            assert!(abs_diff_ne!(b, a, epsilon = 1e-4), "{comp} {lane}");
            assert!(relative_ne!(a, b), "{comp} {lane}");
            assert!(relative_eq!(a, b, max_relative = 1e-2), "{comp} {lane}");
            assert!(ulps_ne!(a, b), "{comp} {lane}");
            // 4 ulps off: ulps_eq by default max_ulps, 5 not (with no absolute epsilon,
            // which would accept a few ulps of a value below 1 on its own).
            let c = with_lane(a, comp, lane, |x| ulps(x, 4));
            assert!(ulps_eq!(a, c, epsilon = 0.0), "{comp} {lane}");
            assert!(ulps_ne!(a, c, epsilon = 0.0, max_ulps = 3), "{comp} {lane}");
            let d = with_lane(a, comp, lane, |x| ulps(x, 5));
            assert!(ulps_ne!(a, d, epsilon = 0.0), "{comp} {lane}");
            // 5 ulps is more than f32::EPSILON relative, less than 1e-6.
            assert!(relative_ne!(a, d, epsilon = 0.0), "{comp} {lane}");
            assert!(
                relative_eq!(a, d, epsilon = 0.0, max_relative = 1e-6),
                "{comp} {lane}"
            );
            // NaN is equal to nothing.
            let n = with_lane(a, comp, lane, |_| f32::NAN);
            assert!(abs_diff_ne!(n, n, epsilon = 1.0), "{comp} {lane}");
            assert!(relative_ne!(n, n, epsilon = 1.0, max_relative = 1.0));
            assert!(ulps_ne!(n, n, epsilon = 1.0, max_ulps = u32::MAX));
        }
    }
}

#[test]
fn vec3x_compares_every_lane() {
    every_lane_counts::<f32>();
    every_lane_counts::<f32x4>();
    every_lane_counts::<f32x8>();
    every_lane_counts::<f32x16>();
}

#[test]
fn lane_13_of_f32x16_counts() {
    let a = base::<f32x16>();
    let b = with_lane(a, 1, 13, |x| x + 1e-3);
    assert!(abs_diff_ne!(a, b, epsilon = 1e-4));
    assert_eq!(a.lane(12), b.lane(12));
    assert_eq!(a.lane(14), b.lane(14));
}

#[test]
fn vec3x_defaults_are_glams() {
    assert_eq!(Vec3x::<f32x8>::default_epsilon(), f32::EPSILON);
    assert_eq!(Vec3x::<f32x8>::default_max_relative(), f32::EPSILON);
    assert_eq!(Vec3x::<f32x8>::default_max_ulps(), 4);
    assert_eq!(Material::default_epsilon(), Vec3::default_epsilon());
    assert_eq!(Light::default_max_relative(), Vec3::default_max_relative());
    assert_eq!(Light::default_max_ulps(), Vec3::default_max_ulps());
}

#[test]
fn vec3x_f32_agrees_with_glam() {
    let pairs = [
        (Vec3::new(1.0, 2.0, 3.0), Vec3::new(1.0, 2.0, ulps(3.0, 3))),
        (
            Vec3::new(1e6, 0.0, -1.0),
            Vec3::new(1e6 + 0.0625, 0.0, -1.0),
        ),
        (Vec3::new(0.0, -0.0, 1e-30), Vec3::new(-0.0, 1e-38, 0.0)),
        (Vec3::new(1.0, 2.0, 3.0), Vec3::new(1.0, 2.0, 3.001)),
    ];
    for (a, b) in pairs {
        let (x, y) = (Vec3x::<f32>::from(a), Vec3x::<f32>::from(b));
        for eps in [0.0, f32::EPSILON, 1e-3] {
            assert_eq!(x.abs_diff_eq(&y, eps), AbsDiffEq::abs_diff_eq(&a, &b, eps));
            for rel in [0.0, f32::EPSILON, 1e-6] {
                assert_eq!(x.relative_eq(&y, eps, rel), a.relative_eq(&b, eps, rel));
            }
            for u in [0, 4, 100] {
                assert_eq!(x.ulps_eq(&y, eps, u), a.ulps_eq(&b, eps, u));
            }
        }
    }
}

fn material() -> Material {
    Material {
        emissive: Vec3::new(0.01, 0.02, 0.03),
        ambient: Vec3::new(0.1, 0.2, 0.3),
        diffuse: Vec3::new(0.4, 0.5, 0.6),
        specular: Vec3::new(0.7, 0.8, 0.9),
        shininess: 32.0,
    }
}

/// `f` must make `a` and `f(a)` unequal at `1e-4` but equal at `1e-2` (a change of `1e-3`).
fn one_field_counts<T: AbsDiffEq<Epsilon = f32> + RelativeEq + UlpsEq + Copy>(a: T, b: T) {
    assert!(abs_diff_eq!(a, a, epsilon = 0.0));
    assert!(relative_eq!(a, a, epsilon = 0.0, max_relative = 0.0));
    assert!(ulps_eq!(a, a, epsilon = 0.0, max_ulps = 0));
    assert!(abs_diff_ne!(a, b, epsilon = 1e-4));
    assert!(abs_diff_ne!(b, a, epsilon = 1e-4));
    assert!(abs_diff_eq!(a, b, epsilon = 1e-2));
    assert!(relative_ne!(a, b, max_relative = 1e-6));
    assert!(relative_eq!(a, b, epsilon = 1e-2));
    assert!(ulps_ne!(a, b, max_ulps = 4));
    assert!(ulps_eq!(a, b, epsilon = 1e-2));
}

#[test]
fn material_compares_every_field() {
    let m = material();
    let d = Vec3::new(0.0, 1e-3, 0.0);
    let (emissive, ambient, diffuse) = (m.emissive + d, m.ambient + d, m.diffuse + d);
    let (specular, shininess) = (m.specular + d, m.shininess + 1e-3);
    for changed in [
        Material { emissive, ..m },
        Material { ambient, ..m },
        Material { diffuse, ..m },
        Material { specular, ..m },
        Material { shininess, ..m },
    ] {
        one_field_counts(m, changed);
    }
    // 4 ulps of shininess: equal by ulps, not by default epsilon.
    let n = Material {
        shininess: ulps(32.0, 4),
        ..m
    };
    assert!(ulps_eq!(m, n));
    assert!(abs_diff_ne!(m, n));
}

fn light() -> Light {
    Light {
        source: Source::Point(Vec3::new(1.0, 2.0, 3.0)),
        ambient: Vec3::new(0.1, 0.1, 0.2),
        diffuse: Vec3::new(0.9, 0.8, 0.7),
        specular: Vec3::new(0.6, 0.5, 0.4),
        attenuation: Attenuation::new(1.0, 0.1, 0.01).unwrap(),
        spot: Some(Spot {
            direction: Vec3::new(0.0, -1.0, 0.0),
            cos_cutoff: 0.8,
            exponent: 4.0,
        }),
        spot_edge: SpotEdge::Smooth { cos_inner: 0.9 },
    }
}

#[test]
fn light_compares_every_field() {
    let l = light();
    let d = Vec3::new(0.0, 0.0, 1e-3);
    let dir = Light {
        source: Source::Directional(Vec3::new(0.0, 1.0, 0.0)),
        ..l
    };
    let dir_moved = Source::Directional(Vec3::new(0.0, 1.001, 0.0));
    one_field_counts(
        dir,
        Light {
            source: dir_moved,
            ..l
        },
    );
    let spot = l.spot.unwrap();
    let with = |s: Spot| Light { spot: Some(s), ..l };
    let (ambient, diffuse, specular) = (l.ambient + d, l.diffuse + d, l.specular + d);
    let (direction, cos_cutoff) = (spot.direction + d, spot.cos_cutoff + 1e-3);
    let exponent = spot.exponent + 1e-3;
    let spot_edge = SpotEdge::Smooth { cos_inner: 0.901 };
    for changed in [
        Light {
            source: Source::Point(Vec3::new(1.0, 2.0, 3.001)),
            ..l
        },
        Light { ambient, ..l },
        Light { diffuse, ..l },
        Light { specular, ..l },
        with(Spot { direction, ..spot }),
        with(Spot { cos_cutoff, ..spot }),
        with(Spot { exponent, ..spot }),
        Light { spot_edge, ..l },
    ] {
        one_field_counts(l, changed);
    }
    for (c1, c2, c3) in [(1.001, 0.1, 0.01), (1.0, 0.101, 0.01), (1.0, 0.1, 0.011)] {
        let attenuation = Attenuation::new(c1, c2, c3).unwrap();
        one_field_counts(l, Light { attenuation, ..l });
        one_field_counts(l.attenuation, attenuation);
    }
    let w = Attenuation::windowed(5.0).unwrap();
    one_field_counts(w, Attenuation::windowed(5.001).unwrap());
}

/// Equal at every tolerance, however large: what is not a float must match exactly.
fn never_equal<T: AbsDiffEq<Epsilon = f32> + RelativeEq + UlpsEq + Copy>(a: T, b: T) {
    for (x, y) in [(a, b), (b, a)] {
        assert!(abs_diff_ne!(x, y, epsilon = f32::MAX));
        assert!(relative_ne!(
            x,
            y,
            epsilon = f32::MAX,
            max_relative = f32::MAX
        ));
        assert!(ulps_ne!(x, y, epsilon = f32::MAX, max_ulps = u32::MAX));
    }
}

#[test]
fn kinds_must_match() {
    let l = light();
    let p = Vec3::new(1.0, 2.0, 3.0);
    // The same vector as a point and as a direction.
    never_equal(
        l,
        Light {
            source: Source::Directional(p),
            ..l
        },
    );
    never_equal(Source::Point(p), Source::Directional(p));
    // Clamped and unclamped with the same coefficients.
    let unclamped = Attenuation::unclamped(1.0, 0.1, 0.01).unwrap();
    never_equal(
        l,
        Light {
            attenuation: unclamped,
            ..l
        },
    );
    never_equal(l.attenuation, unclamped);
    // Polynomial, windowed and none.
    let w = Attenuation::windowed(1.0).unwrap();
    let one = Attenuation::new(1.0, 0.0, 0.0).unwrap();
    never_equal(one, w);
    never_equal(one, Attenuation::NONE);
    never_equal(w, Attenuation::NONE);
    never_equal(
        l,
        Light {
            attenuation: Attenuation::NONE,
            ..l
        },
    );
    // A cone and none; a hard edge and a smooth one.
    never_equal(l, Light { spot: None, ..l });
    never_equal(
        l,
        Light {
            spot_edge: SpotEdge::Hard,
            ..l
        },
    );
    never_equal(SpotEdge::Hard, SpotEdge::Smooth { cos_inner: 1.0 });
    // Equal kinds with equal parameters are equal.
    assert_abs_diff_eq!(Attenuation::NONE, Attenuation::NONE, epsilon = 0.0);
    assert_ulps_eq!(unclamped, Attenuation::unclamped(1.0, 0.1, 0.01).unwrap());
    assert_relative_eq!(SpotEdge::Hard, SpotEdge::Hard);
}

#[test]
fn equal_values_are_approximately_equal() {
    let pairs = [
        (light(), light()),
        (
            Light::directional(Vec3::X, Vec3::ONE),
            Light::directional(Vec3::X, Vec3::ONE),
        ),
    ];
    for (a, b) in pairs {
        assert_eq!(a, b);
        assert_abs_diff_eq!(a, b, epsilon = 0.0);
        assert_relative_eq!(a, b, epsilon = 0.0, max_relative = 0.0);
        assert_ulps_eq!(a, b, epsilon = 0.0, max_ulps = 0);
    }
    assert_abs_diff_eq!(Material::GL_DEFAULT, Material::GL_DEFAULT, epsilon = 0.0);
}

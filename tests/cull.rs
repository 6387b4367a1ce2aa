//! Light culling is conservative: wherever `cull::reach` or a box or frustum test says a light
//! cannot contribute, the crate's own kernels give exactly zero for it.

use glam::{Mat4, Vec3};
use phong::batch::{self, Surfaces};
use phong::cull::{self, Frustum, Reach};
use phong::decode::DepthRange;
use phong::{Attenuation, Light, Material, Scene, Viewer};
use proptest::prelude::*;

mod common;
use common::fixtures::{self, soa};

/// OpenGL's perspective projection (`gluPerspective`): vertical field of view `fovy` radians,
/// right-handed, looking down -z, depth to `[-1, 1]`.
fn perspective(fovy: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
    fixtures::perspective(fovy, aspect, near, far, DepthRange::MinusOneToOne)
}

/// Shades `points` with only `light` (no global ambient, no emission), on the batch kernels.
fn lit(light: Light, points: &[Vec3], n: Vec3) -> Vec<Vec3> {
    let lights = [light.with_ambient(Vec3::splat(0.5))];
    let scene = Scene::new(&lights, Viewer::Local(Vec3::new(0.0, 0.0, 9.0)));
    let m = Material::from_coefficients(Vec3::ONE, 0.3, 0.7, 0.5, 8.0);
    let pos = soa::from_points(points);
    let nrm = soa::from_points(&vec![n; points.len()]);
    let s = Surfaces::new(soa::slices(&pos), soa::slices(&nrm));
    let mut out = soa::zeros(points.len());
    batch::shade(&scene, &m, &s, soa::slices_mut(&mut out)).unwrap();
    (0..points.len()).map(|i| soa::at(&out, i)).collect()
}

/// A sphere touching face `face` of the frustum of `vp` from outside: a point `on` of the face
/// (NDC coordinate `face / 2` at -1 or 1, the others `ndc`) in world space, the unit outward
/// normal of the face, the center `radius` out from `on`, and the exact distance of that center
/// to the plane, rounded up to `f32`.
fn tangent(vp: Mat4, face: usize, ndc: (f32, f32), radius: f32) -> (Vec3, Vec3, Vec3, f32) {
    let f = Frustum::from_matrix(vp);
    let mut q = [ndc.0, ndc.1, 0.0];
    q.rotate_right(2 - face / 2);
    q[face / 2] = if face.is_multiple_of(2) { -1.0 } else { 1.0 };
    let on = vp.inverse().project_point3(Vec3::from(q));
    let plane = f.planes[face];
    let n = plane.truncate();
    let unit = -n.normalize();
    let center = on + unit * radius;
    let dist = -(0..3)
        .map(|i| f64::from(n[i]) * f64::from(center[i]))
        .sum::<f64>()
        - f64::from(plane.w);
    let dist = dist / (0..3).map(|i| f64::from(n[i]).powi(2)).sum::<f64>().sqrt();
    let mut r = dist.max(0.0) as f32;
    if f64::from(r) < dist {
        r = r.next_up();
    }
    (on, unit, center, r)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Outside the padded sphere the light adds exactly nothing, on every lane and at the
    /// sphere's edge too (points a few ulps either side of it).
    #[test]
    fn a_windowed_light_is_zero_outside_its_reach(
        c in (-4.0f32..4.0, -4.0f32..4.0, -4.0f32..4.0),
        r in phong::strategies::float_in(0.1f32..20.0),
        dirs in proptest::collection::vec(phong::strategies::unit_vector(), 1..40),
        ulps in -8i32..64,
    ) {
        let center = Vec3::new(c.0, c.1, c.2);
        let light = Light::point(center, Vec3::ONE, Attenuation::windowed(r).unwrap());
        let Reach::Sphere { center: rc, radius } = cull::reach(&light) else {
            return Err(TestCaseError::fail("a windowed point light has a sphere"));
        };
        prop_assert_eq!(rc, center);
        prop_assert!(radius >= r);
        // And no more than the documented pad, `r (1 + 2⁻²⁰)`, within its rounding (half an
        // ulp, `2⁻²⁴` relative): a wider reach would cull and skip less than it may.
        let padded = f64::from(r) * (1.0 + 2f64.powi(-20));
        prop_assert!(
            (f64::from(radius) - padded).abs() <= padded * 2f64.powi(-24),
            "radius {} for r = {}: not r (1 + 2^-20) = {}", radius, r, padded
        );
        let d = f32::from_bits((radius.to_bits() as i32 + ulps) as u32);
        let points: Vec<Vec3> = dirs.iter().map(|u| center + *u * d).collect();
        let out = lit(light, &points, Vec3::Z);
        for (p, o) in points.iter().zip(&out) {
            if (*p - center).length() > radius {
                prop_assert_eq!(*o, Vec3::ZERO, "{:?} at {} of radius {}", p, (*p - center).length(), radius);
            }
        }
    }

    /// A box the sphere test rejects holds no point within the radius.
    #[test]
    fn the_box_test_is_conservative(
        c in (-4.0f32..4.0, -4.0f32..4.0, -4.0f32..4.0),
        radius in 0.0f32..3.0,
        lo in (-4.0f32..4.0, -4.0f32..4.0, -4.0f32..4.0),
        size in (0.0f32..2.0, 0.0f32..2.0, 0.0f32..2.0),
        t in (0.0f32..=1.0, 0.0f32..=1.0, 0.0f32..=1.0),
    ) {
        let center = Vec3::new(c.0, c.1, c.2);
        let min = Vec3::new(lo.0, lo.1, lo.2);
        let max = min + Vec3::new(size.0, size.1, size.2);
        // A point of the box, and the box's point nearest the center.
        let p = min + (max - min) * Vec3::new(t.0, t.1, t.2);
        let nearest = center.clamp(min, max);
        let hit = cull::sphere_intersects_box(center, radius, min, max);
        for q in [p, nearest] {
            if f64::from((q - center).length()) <= f64::from(radius) {
                prop_assert!(hit, "{:?} is within {} of {:?} but the box was rejected", q, radius, center);
            }
        }
        // A box beyond the radius, along the diagonal from the center: rejected.
        let far = center + Vec3::splat(radius + 1.0);
        prop_assert!(!cull::sphere_intersects_box(center, radius, far, far + Vec3::ONE));
    }

    /// A sphere through the box's point nearest its center (the radius is that exact distance,
    /// rounded up to `f32`) touches the box, and is kept however the `f32` distance rounds:
    /// that is the margin's job (without it, or with it the wrong way, the rounded `d²` lands
    /// above the rounded `r²` about half the time).
    #[test]
    fn a_sphere_touching_the_box_is_kept(
        c in (-4.0f32..4.0, -4.0f32..4.0, -4.0f32..4.0),
        lo in (-4.0f32..4.0, -4.0f32..4.0, -4.0f32..4.0),
        size in (0.0f32..2.0, 0.0f32..2.0, 0.0f32..2.0),
    ) {
        let center = Vec3::new(c.0, c.1, c.2);
        let min = Vec3::new(lo.0, lo.1, lo.2);
        let max = min + Vec3::new(size.0, size.1, size.2);
        let nearest = center.clamp(min, max);
        let exact = (0..3)
            .map(|i| (f64::from(nearest[i]) - f64::from(center[i])).powi(2))
            .sum::<f64>()
            .sqrt();
        let mut radius = exact as f32;
        if f64::from(radius) < exact {
            radius = radius.next_up();
        }
        prop_assert!(
            cull::sphere_intersects_box(center, radius, min, max),
            "{:?} r {} touches [{:?}, {:?}] at {:?} but was rejected", center, radius, min, max, nearest
        );
    }

    /// A sphere touching a plane of the frustum from outside (its center off a point of the
    /// frustum's face, the radius the exact distance to the plane rounded up) is kept, however
    /// far from the origin; one a radius beyond a face, on the outer side of that face only,
    /// is rejected, for each of the six faces.
    #[test]
    fn the_frustum_keeps_tangent_spheres_and_rejects_each_side(
        ndc in (-1.0f32..=1.0, -1.0f32..=1.0),
        face in 0usize..6,
        radius in phong::strategies::float_in(0.001f32..2.0),
        eye in (-20.0f32..20.0, -20.0f32..20.0, -20.0f32..20.0),
    ) {
        let proj = perspective(1.0, 16.0 / 9.0, 0.5, 18.0);
        let view = Mat4::from_translation(-Vec3::new(eye.0, eye.1, eye.2));
        let vp = proj * view;
        let f = Frustum::from_matrix(vp);
        let (on, unit, center, r) = tangent(vp, face, ndc, radius);
        prop_assert!(f.intersects_sphere(center, r), "{:?} r {} touches face {} but was rejected", center, r, face);
        // Twice as far out, with half the reach: apart, on the outer side of this face only.
        let out = on + unit * (4.0 * radius + 0.01);
        prop_assert!(!f.intersects_sphere(out, radius), "{:?} r {} is beyond face {}", out, radius, face);
    }

    /// The same in view space (the eye at the origin), far from the eye and with a small
    /// radius: the four side planes pass through the origin (`w = 0`), so the whole rounding
    /// slack of `n·c + w` comes from `|n|·|c|`, and it is much larger than the radius's margin.
    #[test]
    fn the_view_space_frustum_keeps_small_tangent_spheres_far_out(
        depth in 0.9f32..=1.0,
        face in 0usize..4,
        radius in phong::strategies::float_in(0.0001f32..0.01),
    ) {
        let vp = perspective(1.0, 16.0 / 9.0, 0.5, 18.0);
        let f = Frustum::from_matrix(vp);
        // (The face's own NDC coordinate is ±1, the depth `depth`, the third 0.)
        let (_, _, center, r) = tangent(vp, face, (depth, depth), radius);
        prop_assert!(f.intersects_sphere(center, r), "{:?} r {} touches face {} but was rejected", center, r, face);
    }

    /// A sphere that holds a point of the frustum is never rejected by it.
    #[test]
    fn the_frustum_test_is_conservative(
        ndc in (-1.0f32..=1.0, -1.0f32..=1.0, -1.0f32..=1.0),
        offset in (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0),
        radius in 0.0f32..2.0,
    ) {
        let proj = perspective(1.0, 16.0 / 9.0, 0.5, 18.0);
        let view = Mat4::from_translation(-Vec3::new(0.0, 1.0, 5.0));
        let vp = proj * view;
        let f = Frustum::from_matrix(vp);
        // A point inside the frustum: an NDC point taken back to world space.
        let inside = vp.inverse().project_point3(Vec3::new(ndc.0, ndc.1, ndc.2));
        let center = inside + Vec3::new(offset.0, offset.1, offset.2).clamp_length_max(radius);
        prop_assert!(f.intersects_sphere(center, radius), "{:?} r {} holds {:?}", center, radius, inside);
        // Behind the eye and far outside: rejected.
        prop_assert!(!f.intersects_sphere(Vec3::new(0.0, 1.0, 50.0), radius));
    }
}

#[test]
fn lights_of_unbounded_reach_are_kept_everywhere() {
    for light in [
        Light::point(Vec3::ONE, Vec3::ONE, Attenuation::NONE),
        Light::point(
            Vec3::ONE,
            Vec3::ONE,
            Attenuation::new(1.0, 0.1, 0.01).unwrap(),
        ),
        Light::point(
            Vec3::ONE,
            Vec3::ONE,
            Attenuation::unclamped(1.0, 0.1, 0.01).unwrap(),
        ),
        Light::point(Vec3::ONE, Vec3::ONE, Attenuation::for_range(50.0).unwrap()),
        Light::directional(Vec3::Y, Vec3::ONE),
        // A windowed directional light: directional lights are never attenuated.
        Light {
            attenuation: Attenuation::windowed(1.0).unwrap(),
            ..Light::directional(Vec3::Y, Vec3::ONE)
        },
        // A windowed point light whose position is not finite has no sphere to cull by (its
        // terms are NaN, and a culled light would hide them).
        Light::point(
            Vec3::new(f32::INFINITY, 0.0, 0.0),
            Vec3::ONE,
            Attenuation::windowed(1.0).unwrap(),
        ),
        Light::point(
            Vec3::new(0.0, f32::NAN, 0.0),
            Vec3::ONE,
            Attenuation::windowed(1.0).unwrap(),
        ),
    ] {
        assert_eq!(cull::reach(&light), Reach::Everywhere, "{light:?}");
    }
    // NaN input culls nothing.
    assert!(cull::sphere_intersects_box(
        Vec3::NAN,
        1.0,
        Vec3::ZERO,
        Vec3::ONE
    ));
    let f = Frustum::from_matrix(perspective(1.0, 1.0, 0.1, 10.0));
    assert!(f.intersects_sphere(Vec3::NAN, 1.0));
}

/// A sphere of radius 0 on a face of the frustum touches it (the faces are closed), also where
/// the plane passes through the origin and the sphere is at the origin, so that `n·c + w` and
/// every term of its rounding slack are exactly 0.
#[test]
fn a_point_on_a_face_is_kept() {
    let f = Frustum {
        planes: [glam::Vec4::new(1.0, 0.0, 0.0, 0.0); 6],
    };
    assert!(f.intersects_sphere(Vec3::ZERO, 0.0));
    assert!(f.intersects_sphere(Vec3::new(0.0, 3.0, -2.0), 0.0));
    assert!(!f.intersects_sphere(Vec3::new(-1.0, 0.0, 0.0), 0.5));
}

//! The spot cone against a tile's box ([`cone_meets`]): a light whose cone misses the box is
//! culled, where the kernels give its every term exactly zero.

use glam::Vec3;

use super::region::axis_gap;
use crate::types::geometry::normalize_robust;
use crate::types::{Light, Source};

/// Whether a point light's spot cone may reach the box `[lo, hi]` (`true` for a light without
/// a cone). Outside the cone (`-L·S < cos_cutoff`, hard or smooth edge) the spot factor, and
/// with it every term of the light, is exactly zero. The test bounds the box by its sphere
/// (center `m`, radius `ρ`) and, with `V = m - apex`, `a = V·S`, `q = |V - a S|` (the distance
/// from the axis), takes `cos θ · q - sin θ · a` (`|V| sin(φ - θ)`, `φ` the angle of `V` to the
/// axis): at most the distance from `m` to the cone, so the box is outside where it exceeds
/// `ρ`. Culled only past a margin of `(2⁻¹⁷ + 2⁻¹⁰)(|V| + ρ)`: the rounding of this test, and
/// the kernels' own edge, which their cosine's few ulps move by about `kε / sin θ` radians, up
/// to `√(2kε)` for a cutoff near 1 (a cone of zero angle, `cos θ = 1`, lights the points its
/// cosine rounds to 1 at). NaN anywhere keeps the light.
///
/// A box within [`AT_APEX`] of the apex on every axis is kept first: it may hold points the
/// kernels take as at the light (closer than `2⁻⁶⁰`, [`NEAR2`](crate::model::terms::NEAR2)),
/// where `L = 0`, so `-L·S = 0`, which a 90° cone (`cos_cutoff = 0`, hard edge) counts as
/// inside whatever side of the apex the point lies on; and this test's lengths would
/// underflow there.
pub(super) fn cone_meets(light: &Light, lo: Vec3, hi: Vec3) -> bool {
    let (Source::Point(apex), Some(spot)) = (light.source, light.spot) else {
        return true;
    };
    let Some(axis) = normalize_robust(spot.direction) else {
        return true;
    };
    // Each gap ([`axis_gap`] on one `f32`) is exact or rounded toward it (one of its two terms is 0), and rounding is
    // monotonic: a gap above `AT_APEX` is a true one, so every point of the box is farther
    // than `2⁻⁵⁹` on that axis, its squared distance at least `2⁻¹¹⁸` with the kernels'
    // rounding, above their `2⁻¹²⁰`. NaN gives a gap of 0: kept.
    if axis_gap(apex.x, lo.x, hi.x) <= AT_APEX
        && axis_gap(apex.y, lo.y, hi.y) <= AT_APEX
        && axis_gap(apex.z, lo.z, hi.z) <= AT_APEX
    {
        return true;
    }
    let cos = spot.cos_cutoff;
    let sin = libm::sqrtf((1.0 - cos * cos).max(0.0));
    let m = (lo + hi) * 0.5;
    let rho = (hi - lo).length() * 0.5;
    let v = m - apex;
    let a = v.dot(axis);
    // The perpendicular part's length, not `sqrt(|v|² - a²)`, which cancels (`2√ε·|v|` off).
    let q = (v - axis * a).length();
    let outside = cos * q - sin * a;
    let margin = rho + (v.length() + rho) * (1.0 / 131_072.0 + 1.0 / 1024.0);
    // Outside only where the comparison holds: NaN compares false, and is kept.
    let apart = outside > margin;
    !apart
}

/// `2⁻⁵⁹`: a box this close to a spot's apex on every axis keeps the light ([`cone_meets`]),
/// twice the distance (`2⁻⁶⁰`) below which the kernels take a point as at the light.
const AT_APEX: f32 = 1.0 / 576_460_752_303_423_488.0;

// Tied to the kernels' threshold at build time: `AT_APEX²` is `4 · NEAR2` (`2⁻¹¹⁸`), exactly.
const _: () = assert!(AT_APEX * AT_APEX == 4.0 * crate::model::terms::NEAR2);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Attenuation;
    use crate::cull::uniform;

    /// Where the cone test culls, no point of the box is inside the cone (sampled: corners,
    /// center, random points), and it does cull boxes well away from the cone.
    #[test]
    fn the_cone_test_is_conservative() {
        let mut next = uniform(0x0bad_5eed_1234_5678u64);
        let mut culled = 0;
        let boxes = if cfg!(miri) { 30 } else { 3000 };
        for _ in 0..boxes {
            let mut v = || Vec3::new(next(), next(), next());
            let apex = (v() * 2.0 - Vec3::ONE) * 3.0;
            let dir = v() * 2.0 - Vec3::ONE;
            let lo = (v() * 2.0 - Vec3::ONE) * 4.0;
            let hi = lo + v() * 2.0;
            let Ok(spot) = crate::Spot::from_degrees(dir, (next() * 90.0).max(1.0), 1.0) else {
                continue;
            };
            let light = Light::point(apex, Vec3::ONE, Attenuation::NONE).with_spot(spot);
            if cone_meets(&light, lo, hi) {
                continue;
            }
            culled += 1;
            let axis = normalize_robust(spot.direction).unwrap();
            for k in 0..40 {
                let f = if k < 8 {
                    Vec3::new((k & 1) as f32, ((k >> 1) & 1) as f32, (k >> 2) as f32)
                } else if k == 8 {
                    Vec3::splat(0.5)
                } else {
                    Vec3::new(next(), next(), next())
                };
                let p = lo + (hi - lo) * f;
                let c = kernel_cosine(apex, p, axis);
                assert!(c < spot.cos_cutoff, "{p} is inside the cone of {light:?}");
            }
        }
        assert!(culled > boxes / 10, "only {culled} boxes culled");
    }

    /// A unit vector at the angle `phi` (radians) to the unit `axis`, turned about it by
    /// `turn` (radians).
    fn at_angle(axis: Vec3, phi: f32, turn: f32) -> Vec3 {
        let (u, v) = axis.any_orthonormal_pair();
        let side = u * libm::cosf(turn) + v * libm::sinf(turn);
        axis * libm::cosf(phi) + side * libm::sinf(phi)
    }

    /// A random apex in `[-3, 3]³` and spot direction in `[-1, 1]³` (six draws of `next`).
    fn apex_and_direction(next: &mut impl FnMut() -> f32) -> (Vec3, Vec3) {
        let apex = (Vec3::new(next(), next(), next()) * 2.0 - Vec3::ONE) * 3.0;
        let dir = Vec3::new(next(), next(), next()) * 2.0 - Vec3::ONE;
        (apex, dir)
    }

    /// A white point light at `apex` with the hard spot `(dir, degrees)`, its unit axis, its
    /// cutoff angle (radians) and cosine; `None` where the spot is invalid.
    fn spot_light(apex: Vec3, dir: Vec3, degrees: f32) -> Option<(Light, Vec3, f32, f32)> {
        let spot = crate::Spot::from_degrees(dir, degrees, 1.0).ok()?;
        let axis = normalize_robust(spot.direction)?;
        let light = Light::point(apex, Vec3::ONE, Attenuation::NONE).with_spot(spot);
        Some((light, axis, libm::acosf(spot.cos_cutoff), spot.cos_cutoff))
    }

    /// The kernels' cosine of `p` in the cone of a light at `apex` along the unit `axis`:
    /// `-L·S = -(d / |d|)·S`, `d = apex - p`; `0` where `|d|² <= 2⁻¹²⁰` (the kernels' `L = 0`
    /// at the light).
    fn kernel_cosine(apex: Vec3, p: Vec3, axis: Vec3) -> f32 {
        let d = apex - p;
        if d.length_squared() <= crate::model::terms::NEAR2 {
            return 0.0;
        }
        -(d / d.length()).dot(axis)
    }

    /// A box that holds points the kernels take as at the light (closer than `2⁻⁶⁰`: `L = 0`,
    /// so `-L·S = 0`, inside a hard 90° cone) is kept, on whatever side of the apex, though
    /// the exact geometry puts it outside the cone (the fuzzer's case: a point at the origin,
    /// the light `2.6·10⁻²⁷` from it); a point `2⁻⁵⁷` behind the apex is still culled.
    #[test]
    fn a_box_at_the_apex_of_a_90_degree_cone_is_kept() {
        let mut next = uniform(0x0a9e_c0de_0090_0001_u64);
        let tiny = 1.0 / 4_611_686_018_427_387_904.0; // 2^-62
        let (mut behind, cases) = (0, if cfg!(miri) { 40 } else { 4000 });
        for i in 0..cases {
            let mut v = || Vec3::new(next(), next(), next()) * 2.0 - Vec3::ONE;
            // Apexes and points of the scale of 2^-62 (or 1e-27), each axis of `d` at most 2^-61.
            let scale = if i % 2 == 0 { tiny } else { 1e-27 };
            let apex = v() * scale;
            let dir = v();
            let p = v() * scale;
            let Some(axis) = normalize_robust(dir) else {
                continue;
            };
            let spot = crate::Spot {
                direction: dir,
                cos_cutoff: 0.0,
                exponent: 0.0,
            };
            let light = Light::point(apex, Vec3::ONE, Attenuation::NONE).with_spot(spot);
            assert_eq!(kernel_cosine(apex, p, axis), 0.0, "{p} is not at the light");
            if (p - apex).dot(axis) < 0.0 {
                behind += 1;
            }
            assert!(
                cone_meets(&light, p, p) && cone_meets(&light, p.min(apex), p.max(apex)),
                "{p} is at the light {light:?} but its box was culled"
            );
            // 2^-57 behind the apex along the axis's largest component: culled.
            let k = axis.abs().max_element();
            let step = Vec3::select(axis.abs().cmpeq(Vec3::splat(k)), -axis.signum(), Vec3::ZERO);
            let far = apex + step * (4.0 * AT_APEX);
            assert!(kernel_cosine(apex, far, axis) < 0.0);
            assert!(!cone_meets(&light, far, far), "{far} is behind {light:?}");
        }
        assert!(behind > cases / 4, "only {behind} points behind the apex");
    }

    /// A box that holds a point inside the cone (strictly: at most 0.99 of the cutoff angle
    /// from the axis), or holds the apex itself (points just in front of it are inside), is
    /// never culled, however the point sits in the box (near a corner too, where the box's
    /// sphere is loosest).
    #[test]
    fn a_box_holding_a_point_of_the_cone_is_kept() {
        let mut next = uniform(0x51ab_c0de_7e57_0001u64);
        let cases = if cfg!(miri) { 30 } else { 4000 };
        for i in 0..cases {
            let (apex, dir) = apex_and_direction(&mut next);
            let Some((light, axis, theta, _)) = spot_light(apex, dir, 1.0 + next() * 89.0) else {
                continue;
            };
            let p = if i % 4 == 0 {
                apex
            } else {
                let d = at_angle(axis, theta * 0.99 * next(), next() * core::f32::consts::TAU);
                apex + d * (0.05 + next() * 8.0)
            };
            // The point at a random place of a random box, near a corner one time in two.
            let size = Vec3::new(next(), next(), next()) * 2.0 + Vec3::splat(0.001);
            let f = Vec3::new(next(), next(), next());
            let f = if i % 2 == 0 { f * 0.02 } else { f };
            let lo = p - size * f;
            let hi = lo + size;
            assert!(
                cone_meets(&light, lo, hi),
                "[{lo}, {hi}] holds {p}, inside the cone of {light:?}"
            );
        }
    }

    /// Where the kernels' cosine puts a point inside the cone (`-L·S >= cos_cutoff`, with their
    /// rounding), a small box around it is kept: points at the edge of the cone, a few ulps of
    /// the cosine either side, for cutoffs down to 0 (a cone of zero angle lights the points its
    /// cosine rounds to 1 at, up to about `√(2ε)` off the axis).
    #[test]
    fn a_box_around_a_point_the_kernels_light_is_kept() {
        let mut next = uniform(0x00ed_6e0f_c0e5_0003_u64);
        let (mut lit, cases) = (0, if cfg!(miri) { 60 } else { 8000 });
        for i in 0..cases {
            let (apex, dir) = apex_and_direction(&mut next);
            let degrees = match i % 4 {
                0 => 0.0,
                1 => next() * 0.1,
                _ => next() * 90.0,
            };
            let Some((light, axis, theta, cos_cutoff)) = spot_light(apex, dir, degrees) else {
                continue;
            };
            // At the edge: the cutoff angle moved by up to 2^-11 radians either way.
            let phi = (theta + (next() * 2.0 - 1.0) / 2048.0).max(0.0);
            let t = 0.5 + next() * 8.0;
            let p = apex + at_angle(axis, phi, next() * core::f32::consts::TAU) * t;
            let c = kernel_cosine(apex, p, axis);
            if c < cos_cutoff {
                continue;
            }
            lit += 1;
            let half = Vec3::splat(t * 1e-6);
            assert!(
                cone_meets(&light, p - half, p + half),
                "{p} is lit by the cone of {light:?} (cosine {c}) but its box was culled"
            );
        }
        assert!(lit > cases / 8, "only {lit} points lit");
    }

    /// The margin for the kernels' edge grows with the distance from the apex of the box's
    /// farthest point, `|V| + ρ`, not of its center: a cone of zero angle lights a point
    /// `r · 3·10⁻⁴` off its axis (where its cosine rounds to 1), and a large box with that point
    /// at its corner nearest the apex, the rest of the box beyond it and off the axis, is kept.
    #[test]
    fn a_large_box_with_a_lit_corner_is_kept() {
        // The axis perpendicular to the box's diagonal (1, 1, 1), along which the box extends.
        let dir = Vec3::new(1.0, -1.0, 0.0);
        let spot = crate::Spot::from_degrees(dir, 0.0, 1.0).unwrap();
        let axis = normalize_robust(dir).unwrap();
        let diagonal = Vec3::ONE.normalize();
        let mut found = 0;
        for k in 0..40 {
            let apex = Vec3::new(0.25 * k as f32, -0.5, 1.0 + 0.125 * k as f32);
            // The widest angle off the axis at which the kernels' cosine still rounds to 1.
            let lit = (0..400).map(|i| 4e-4 - 1e-6 * i as f32).find_map(|phi| {
                let p = apex + (axis * libm::cosf(phi) + diagonal * libm::sinf(phi));
                (kernel_cosine(apex, p, axis) >= spot.cos_cutoff).then_some((p, phi))
            });
            let Some((p, phi)) = lit else { continue };
            if phi < 2e-4 {
                continue;
            }
            found += 1;
            let light = Light::point(apex, Vec3::ONE, Attenuation::NONE).with_spot(spot);
            // ρ = 5: the box's center 5 beyond its lit corner, along the diagonal.
            let hi = p + Vec3::splat(10.0 / 3.0f32.sqrt());
            assert!(
                cone_meets(&light, p, hi),
                "[{p}, {hi}]: {p} is lit ({phi} off the axis)"
            );
        }
        assert!(found > 10, "only {found} lit points found");
    }

    /// A box whose sphere is well outside the cone, by twice the test's margin or more, is
    /// culled: the sphere's distance from the cone is `|V| sin(φ - θ)` for a center at the
    /// angle `φ` in `(θ, θ + 90°)` from the axis, and the test must find it.
    #[test]
    fn a_box_well_outside_the_cone_is_culled() {
        let mut next = uniform(0x0c0f_fee0_5eed_0002u64);
        let (mut tested, cases) = (0, if cfg!(miri) { 30 } else { 4000 });
        for _ in 0..cases {
            let (apex, dir) = apex_and_direction(&mut next);
            let Some((light, axis, theta, _)) = spot_light(apex, dir, 1.0 + next() * 89.0) else {
                continue;
            };
            let past = 0.05 + next() * 1.5;
            let t = 0.5 + next() * 8.0;
            let m = apex + at_angle(axis, theta + past, next() * core::f32::consts::TAU) * t;
            let half = Vec3::new(next(), next(), next()) * 0.3 * t * libm::sinf(past);
            let (lo, hi) = (m - half, m + half);
            let (v, rho) = (f64::from(t), f64::from(half.length()));
            let distance = v * f64::from(past).sin();
            let margin = rho + (v + rho) * (1.0 / 131_072.0 + 1.0 / 1024.0);
            if distance < 2.0 * margin + 1e-3 {
                continue;
            }
            tested += 1;
            assert!(
                !cone_meets(&light, lo, hi),
                "[{lo}, {hi}] is {distance} from the cone of {light:?}, margin {margin}"
            );
        }
        assert!(tested > cases / 4, "only {tested} boxes tested");
    }
}

//! Where a light can reach: [`reach`], and the tests of that region against a box
//! ([`sphere_intersects_box`]) or a frustum ([`Frustum`]).

use glam::{Mat4, Vec3, Vec4};

use crate::lanes::Lane;
use crate::types::{Light, Source};

/// Where a light can contribute.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Reach {
    /// Anywhere (no finite bound).
    Everywhere,
    /// Only inside this sphere (outside it, every term of the light is exactly zero).
    Sphere {
        /// The light's position.
        center: Vec3,
        /// The radius, padded for `f32` rounding.
        radius: f32,
    },
}

/// `1 + 2⁻²⁰`: the margin of the tests below for the rounding of the distances they compare.
pub(super) const MARGIN: f32 = 1.0 + 1.0 / 1_048_576.0;

/// The region `light` can contribute to: a sphere for a point light with windowed falloff
/// (`radius · (1 + 2⁻²⁰)`), [`Reach::Everywhere`] otherwise. Its per-light ambient term is under
/// the same attenuation, so it vanishes outside the sphere too.
#[must_use]
pub fn reach(light: &Light) -> Reach {
    match (light.source, light.attenuation.reach()) {
        (Source::Point(center), Some(radius)) if center.is_finite() => {
            Reach::Sphere { center, radius }
        }
        _ => Reach::Everywhere,
    }
}

/// Whether the sphere `(center, radius)` meets the axis-aligned box `[min, max]` (closed):
/// the squared distance from the center to the box, `Σ max(min - c, 0, c - max)²`, is at most
/// `radius²` (Arvo, *A Simple Method for Box-Sphere Intersection Testing*, Graphics Gems, 1990).
/// Conservative under rounding: the distance is rounded down by at most a few ulps, so a sphere
/// that touches the box is never reported apart from it. NaN anywhere gives `true` (nothing is
/// culled on bad input).
#[must_use]
pub fn sphere_intersects_box(center: Vec3, radius: f32, min: Vec3, max: Vec3) -> bool {
    let below = (min - center).max(Vec3::ZERO);
    let above = (center - max).max(Vec3::ZERO);
    let d = below + above;
    let d2 = d.dot(d);
    let r2 = radius * radius;
    // Apart only if d2 > r2 · (1 + 2⁻²⁰) (a margin for the rounding of d2 and r2); a NaN
    // compares false, so it meets. A radius whose square is not a normal number (below about
    // 2⁻⁶³) always meets: a subnormal square has lost the precision the margin allows for.
    let apart = r2 >= f32::MIN_POSITIVE && d2 > r2 * MARGIN;
    !apart
}

/// `max(lo - c, 0) + max(c - hi, 0)`: how far `c` is outside `[lo, hi]` on one axis, on any
/// lanes (the cached spheres' lane test, `tiles.rs`; one `f32` for the cone test's apex,
/// `cone.rs`). A function, not a closure: it runs inside the dispatched kernels (`lanes::run`).
#[inline(always)]
pub(super) fn axis_gap<L: Lane>(c: L, lo: L, hi: L) -> L {
    let z = L::splat(0.0);
    (lo - c).max(z) + (c - hi).max(z)
}

/// A view frustum as six planes `n·p + w >= 0` inside (left, right, bottom, top, near, far).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frustum {
    /// The planes `(n, w)`, normals pointing inward, not normalized.
    pub planes: [Vec4; 6],
}

impl Frustum {
    /// The frustum of a view-projection (or projection) matrix `m` that maps the frustum to
    /// OpenGL's clip cube `-w <= x, y, z <= w`: the planes are the rows of `m` added to and
    /// subtracted from its last row (Gribb and Hartmann, *Fast Extraction of Viewing Frustum
    /// Planes from the World-View-Projection Matrix*, 2001). Points in the space `m` takes.
    #[must_use]
    pub fn from_matrix(m: Mat4) -> Frustum {
        let (r0, r1, r2, r3) = (m.row(0), m.row(1), m.row(2), m.row(3));
        Frustum {
            planes: [r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 + r2, r3 - r2],
        }
    }

    /// Whether the sphere `(center, radius)` may meet the frustum: it is not entirely on the
    /// outer side of any plane (`n·c + w >= -radius |n|`). Conservative: a sphere beyond a
    /// corner (outside, but within `radius` of two planes) counts as meeting it, as in every
    /// plane-by-plane test; NaN gives `true`.
    #[must_use]
    pub fn intersects_sphere(&self, center: Vec3, radius: f32) -> bool {
        self.planes.iter().all(|p| {
            let n = p.truncate();
            let d = n.dot(center) + p.w;
            // Outside only if d < -radius |n| with margins for rounding: `radius |n|` padded
            // by `2⁻²⁰` of itself, and `d` (three products and three sums, each rounded) by
            // `2⁻²⁰` of the magnitude of its terms, `|n|·|c| + |w|`, sixteen times the error
            // bound of `d`: the test is conservative for a center far from the origin and a
            // small radius too. NaN compares false.
            let terms = n.abs().dot(center.abs()) + p.w.abs();
            let slack = terms * (MARGIN - 1.0) + f32::MIN_POSITIVE;
            let outside = d < -radius * n.length() * MARGIN - slack;
            !outside
        })
    }
}

//! [`approx`] 0.5 comparisons (feature `approx`): [`AbsDiffEq`], [`RelativeEq`] and [`UlpsEq`]
//! for [`Vec3x`] (every lane type), [`Material`] and [`Light`] (and the parts of a light:
//! [`Source`], [`Spot`], [`SpotEdge`], [`Attenuation`]).
//!
//! Every impl is the conjunction of [`f32`]'s (equivalently [`glam::Vec3`]'s, which is
//! component-wise `f32`) over every float field, with one tolerance for all of them, and
//! exact equality for what is not a float (which variant, which kind of attenuation, whether it is
//! clamped). The defaults are glam's and `f32`'s: `epsilon = f32::EPSILON`,
//! `max_relative = f32::EPSILON`, `max_ulps = 4`. So two values are approximately equal exactly
//! when `==` would say so after moving each float by the tolerance, and `a == b` implies every
//! approximate equality (NaN aside, which is equal to nothing either way).

use approx::{AbsDiffEq, RelativeEq, UlpsEq};
use glam::Vec3;

use crate::lanes::{Lane, Vec3x};
use crate::types::{Attenuation, Light, Material, Source, Spot, SpotEdge};

/// One of approx's three comparisons with its tolerances bound: the impls below are written
/// once, over this.
trait Cmp {
    fn f32(&self, a: f32, b: f32) -> bool;
    fn vec3(&self, a: Vec3, b: Vec3) -> bool;
}

/// [`AbsDiffEq::abs_diff_eq`] with this `epsilon`.
struct Abs(f32);
/// [`RelativeEq::relative_eq`] with this `epsilon` and `max_relative`.
struct Rel(f32, f32);
/// [`UlpsEq::ulps_eq`] with this `epsilon` and `max_ulps`.
struct Ulps(f32, u32);

impl Cmp for Abs {
    fn f32(&self, a: f32, b: f32) -> bool {
        a.abs_diff_eq(&b, self.0)
    }
    fn vec3(&self, a: Vec3, b: Vec3) -> bool {
        // The trait's, not glam's inherent `Vec3::abs_diff_eq` (which has no NaN handling of its
        // own and takes its arguments by value).
        AbsDiffEq::abs_diff_eq(&a, &b, self.0)
    }
}

impl Cmp for Rel {
    fn f32(&self, a: f32, b: f32) -> bool {
        a.relative_eq(&b, self.0, self.1)
    }
    fn vec3(&self, a: Vec3, b: Vec3) -> bool {
        RelativeEq::relative_eq(&a, &b, self.0, self.1)
    }
}

impl Cmp for Ulps {
    fn f32(&self, a: f32, b: f32) -> bool {
        a.ulps_eq(&b, self.0, self.1)
    }
    fn vec3(&self, a: Vec3, b: Vec3) -> bool {
        UlpsEq::ulps_eq(&a, &b, self.0, self.1)
    }
}

/// Types compared field by field with one [`Cmp`].
trait Fields {
    fn fields_eq(&self, other: &Self, c: &impl Cmp) -> bool;
}

/// The three traits for a [`Fields`] type, with glam's defaults; the docs go on the
/// [`AbsDiffEq`] impl.
macro_rules! approx_by_fields {
    ($(#[$doc:meta])* $t:ty) => {
        $(#[$doc])*
        #[cfg_attr(docsrs, doc(cfg(feature = "approx")))]
        impl AbsDiffEq for $t {
            type Epsilon = f32;
            fn default_epsilon() -> f32 {
                f32::default_epsilon()
            }
            fn abs_diff_eq(&self, other: &Self, epsilon: f32) -> bool {
                self.fields_eq(other, &Abs(epsilon))
            }
        }

        /// Field by field, as the [`AbsDiffEq`] impl.
        #[cfg_attr(docsrs, doc(cfg(feature = "approx")))]
        impl RelativeEq for $t {
            fn default_max_relative() -> f32 {
                f32::default_max_relative()
            }
            fn relative_eq(&self, other: &Self, epsilon: f32, max_relative: f32) -> bool {
                self.fields_eq(other, &Rel(epsilon, max_relative))
            }
        }

        /// Field by field, as the [`AbsDiffEq`] impl.
        #[cfg_attr(docsrs, doc(cfg(feature = "approx")))]
        impl UlpsEq for $t {
            fn default_max_ulps() -> u32 {
                f32::default_max_ulps()
            }
            fn ulps_eq(&self, other: &Self, epsilon: f32, max_ulps: u32) -> bool {
                self.fields_eq(other, &Ulps(epsilon, max_ulps))
            }
        }
    };
}

impl<T: Lane + PartialEq> Fields for Vec3x<T> {
    fn fields_eq(&self, other: &Self, c: &impl Cmp) -> bool {
        (0..T::LANES).all(|i| c.vec3(self.lane(i), other.lane(i)))
    }
}

/// Lane-wise: every lane's vector, as a [`glam::Vec3`], must satisfy the comparison (so one lane
/// out of tolerance makes the whole value unequal). `Epsilon = f32`, one tolerance for every lane;
/// the defaults are glam's.
///
/// ```
/// use approx::{assert_abs_diff_eq, assert_relative_ne};
/// use glam::Vec3;
/// use phong::{Vec3x, wide::f32x4};
///
/// let a = Vec3x::<f32x4>::splat(Vec3::new(0.25, 0.5, 1.0));
/// let b = Vec3x::new(a.x, a.y + f32x4::from([0.0, 0.0, 1e-6, 0.0]), a.z);
/// assert_abs_diff_eq!(a, b, epsilon = 1e-5);
/// assert_relative_ne!(a, b); // lane 2's y is off by 1e-6, 17 ulps of 0.5
/// ```
#[cfg_attr(docsrs, doc(cfg(feature = "approx")))]
impl<T: Lane + PartialEq> AbsDiffEq for Vec3x<T> {
    type Epsilon = f32;
    fn default_epsilon() -> f32 {
        Vec3::default_epsilon()
    }
    fn abs_diff_eq(&self, other: &Self, epsilon: f32) -> bool {
        self.fields_eq(other, &Abs(epsilon))
    }
}

/// Lane-wise, as the [`AbsDiffEq`] impl.
#[cfg_attr(docsrs, doc(cfg(feature = "approx")))]
impl<T: Lane + PartialEq> RelativeEq for Vec3x<T> {
    fn default_max_relative() -> f32 {
        Vec3::default_max_relative()
    }
    fn relative_eq(&self, other: &Self, epsilon: f32, max_relative: f32) -> bool {
        self.fields_eq(other, &Rel(epsilon, max_relative))
    }
}

/// Lane-wise, as the [`AbsDiffEq`] impl.
#[cfg_attr(docsrs, doc(cfg(feature = "approx")))]
impl<T: Lane + PartialEq> UlpsEq for Vec3x<T> {
    fn default_max_ulps() -> u32 {
        Vec3::default_max_ulps()
    }
    fn ulps_eq(&self, other: &Self, epsilon: f32, max_ulps: u32) -> bool {
        self.fields_eq(other, &Ulps(epsilon, max_ulps))
    }
}

impl Fields for Material {
    fn fields_eq(&self, o: &Self, c: &impl Cmp) -> bool {
        c.vec3(self.emissive, o.emissive)
            && c.vec3(self.ambient, o.ambient)
            && c.vec3(self.diffuse, o.diffuse)
            && c.vec3(self.specular, o.specular)
            && c.f32(self.shininess, o.shininess)
    }
}

impl Fields for Source {
    fn fields_eq(&self, o: &Self, c: &impl Cmp) -> bool {
        match (self, o) {
            (Source::Point(a), Source::Point(b)) => c.vec3(*a, *b),
            (Source::Directional(a), Source::Directional(b)) => c.vec3(*a, *b),
            _ => false,
        }
    }
}

impl Fields for Attenuation {
    fn fields_eq(&self, o: &Self, c: &impl Cmp) -> bool {
        self.is_clamped() == o.is_clamped()
            && match (self.coefficients(), o.coefficients()) {
                (Some(a), Some(b)) => a.iter().zip(&b).all(|(x, y)| c.f32(*x, *y)),
                (None, None) => match (self.radius(), o.radius()) {
                    (Some(a), Some(b)) => c.f32(a, b),
                    (None, None) => true,
                    _ => false,
                },
                _ => false,
            }
    }
}

impl Fields for Spot {
    fn fields_eq(&self, o: &Self, c: &impl Cmp) -> bool {
        c.vec3(self.direction, o.direction)
            && c.f32(self.cos_cutoff, o.cos_cutoff)
            && c.f32(self.exponent, o.exponent)
    }
}

impl Fields for SpotEdge {
    fn fields_eq(&self, o: &Self, c: &impl Cmp) -> bool {
        match (self, o) {
            (SpotEdge::Hard, SpotEdge::Hard) => true,
            (SpotEdge::Smooth { cos_inner: a }, SpotEdge::Smooth { cos_inner: b }) => c.f32(*a, *b),
            _ => false,
        }
    }
}

impl Fields for Light {
    fn fields_eq(&self, o: &Self, c: &impl Cmp) -> bool {
        self.source.fields_eq(&o.source, c)
            && c.vec3(self.ambient, o.ambient)
            && c.vec3(self.diffuse, o.diffuse)
            && c.vec3(self.specular, o.specular)
            && self.attenuation.fields_eq(&o.attenuation, c)
            && match (&self.spot, &o.spot) {
                (Some(a), Some(b)) => a.fields_eq(b, c),
                (None, None) => true,
                _ => false,
            }
            && self.spot_edge.fields_eq(&o.spot_edge, c)
    }
}

approx_by_fields!(
    /// Every field, with one tolerance: the four colors (as [`glam::Vec3`]) and the shininess.
    /// `Epsilon = f32`; the defaults are glam's.
    ///
    /// ```
    /// use approx::{assert_relative_eq, assert_relative_ne};
    /// use glam::Vec3;
    /// use phong::Material;
    ///
    /// let a = Material::from_coefficients(Vec3::new(0.8, 0.2, 0.1), 0.1, 0.7, 0.5, 32.0);
    /// let b = Material { shininess: 32.0 + 1e-5, ..a };
    /// assert_relative_eq!(a, b, max_relative = 1e-6);
    /// assert_relative_ne!(a, Material { diffuse: a.diffuse * 1.001, ..a });
    /// ```
    Material
);

approx_by_fields!(
    /// Every field, with one tolerance: the source as [`Source`]'s impl (a point light never
    /// equals a directional one), the three colors, the attenuation as [`Attenuation`]'s impl
    /// (kind and clamping exactly, then the coefficients or the radius), the spot (both `None`,
    /// or both cones equal as [`Spot`]'s impl) and the spot edge as [`SpotEdge`]'s impl
    /// (compared even where `spot` is `None` and the edge has no effect, as `==` does).
    /// `Epsilon = f32`; the defaults are glam's.
    ///
    /// ```
    /// use approx::{assert_abs_diff_eq, assert_abs_diff_ne};
    /// use glam::Vec3;
    /// use phong::{Attenuation, Light};
    ///
    /// let att = Attenuation::new(1.0, 0.1, 0.01)?;
    /// let a = Light::point(Vec3::new(1.0, 2.0, 3.0), Vec3::ONE, att);
    /// let b = Light::point(Vec3::new(1.0, 2.0, 3.0 + 1e-6), Vec3::ONE, att);
    /// assert_abs_diff_eq!(a, b, epsilon = 1e-5);
    ///
    /// // The same coefficients, clamped and not: never equal, whatever the tolerance.
    /// let c = Light { attenuation: Attenuation::unclamped(1.0, 0.1, 0.01)?, ..a };
    /// assert_abs_diff_ne!(a, c, epsilon = f32::MAX);
    ///
    /// // The same vector as a position and as a direction: never equal.
    /// let p = Light::point(Vec3::X, Vec3::ONE, Attenuation::NONE);
    /// let d = Light::directional(Vec3::X, Vec3::ONE);
    /// assert_abs_diff_ne!(p, d, epsilon = f32::MAX);
    /// # Ok::<(), phong::Error>(())
    /// ```
    Light
);

approx_by_fields!(
    /// The same kind of source and its position or direction, compared as given (not
    /// normalized: a directional light toward `2 X` shines as one toward `X`, but they are not
    /// equal). A point light never equals a directional one.
    ///
    /// ```
    /// use approx::{assert_ulps_eq, assert_ulps_ne};
    /// use glam::Vec3;
    /// use phong::Source;
    ///
    /// assert_ulps_eq!(Source::Directional(Vec3::Y), Source::Directional(Vec3::Y));
    /// assert_ulps_ne!(Source::Directional(Vec3::Y), Source::Point(Vec3::Y), epsilon = f32::MAX);
    /// ```
    Source
);

approx_by_fields!(
    /// The same kind of falloff with the same clamping ([`Attenuation::new`] and
    /// [`Attenuation::unclamped`] of the same coefficients are never equal; [`Attenuation::new`]
    /// and [`Attenuation::for_range`] are the same kind), then its parameters: the coefficients
    /// ([`Attenuation::coefficients`]) or the radius ([`Attenuation::radius`]).
    ///
    /// ```
    /// use approx::{assert_abs_diff_eq, assert_abs_diff_ne};
    /// use phong::Attenuation;
    ///
    /// let a = Attenuation::for_range(50.0)?; // (1, 0.09, 0.032) from the table
    /// assert_abs_diff_eq!(a, Attenuation::new(1.0, 0.09, 0.032)?, epsilon = 1e-6);
    /// assert_abs_diff_ne!(a, Attenuation::windowed(50.0)?, epsilon = f32::MAX);
    /// # Ok::<(), phong::Error>(())
    /// ```
    Attenuation
);

approx_by_fields!(
    /// The axis (as given, not normalized), `cos_cutoff` and `exponent`.
    Spot
);

approx_by_fields!(
    /// The same kind of edge and, for a smooth one, `cos_inner`.
    SpotEdge
);

#[cfg(test)]
mod tests {
    use super::*;
    use approx::{
        abs_diff_eq, abs_diff_ne, assert_abs_diff_eq, assert_relative_eq, assert_ulps_eq,
        relative_eq, relative_ne, ulps_eq, ulps_ne,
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
    fn with_lane<T: Lane>(
        v: Vec3x<T>,
        comp: usize,
        lane: usize,
        f: impl Fn(f32) -> f32,
    ) -> Vec3x<T> {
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
}

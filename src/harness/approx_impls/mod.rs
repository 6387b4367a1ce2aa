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
mod tests;

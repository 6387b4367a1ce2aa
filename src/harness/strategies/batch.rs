//! Batches of surface points: [`SurfaceBatch`], the owned data a [`Surfaces`] borrows, and the
//! [`surfaces`] strategy.

use std::vec::Vec;

use core::ops::RangeInclusive;

use glam::Vec3;
use proptest::prelude::*;

use super::values::surface_point;
use crate::batch::Surfaces;
use crate::types::debug::F;

/// An owned structure-of-arrays batch: what [`Surfaces`] borrows. Its `Debug` is the Rust that
/// builds it (one line, also under `{:#?}`).
#[derive(Clone, PartialEq)]
pub struct SurfaceBatch {
    /// Positions `[x, y, z]`.
    pub position: [Vec<f32>; 3],
    /// Unit normals `[x, y, z]`.
    pub normal: [Vec<f32>; 3],
    /// Albedo `[r, g, b]`, if any.
    pub albedo: Option<[Vec<f32>; 3]>,
    /// Per-light visibility in `[0, 1]`, if any.
    pub visibility: Option<Vec<Vec<f32>>>,
}

impl core::fmt::Debug for SurfaceBatch {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let three = |f: &mut core::fmt::Formatter<'_>, a: &[Vec<f32>; 3]| {
            let [x, y, z] = a;
            write!(f, "[{:?}, {:?}, {:?}]", Floats(x), Floats(y), Floats(z))
        };
        f.write_str("SurfaceBatch { position: ")?;
        three(f, &self.position)?;
        f.write_str(", normal: ")?;
        three(f, &self.normal)?;
        f.write_str(", albedo: ")?;
        match &self.albedo {
            Some(a) => {
                f.write_str("Some(")?;
                three(f, a)?;
                f.write_str(")")?;
            }
            None => f.write_str("None")?,
        }
        f.write_str(", visibility: ")?;
        match &self.visibility {
            Some(v) => {
                f.write_str("Some(vec![")?;
                for (i, l) in v.iter().enumerate() {
                    if i > 0 {
                        f.write_str(", ")?;
                    }
                    write!(f, "{:?}", Floats(l))?;
                }
                f.write_str("])")?;
            }
            None => f.write_str("None")?,
        }
        f.write_str(" }")
    }
}

/// `f32`s as the Rust of a `vec![..]`.
struct Floats<'a>(&'a [f32]);

impl core::fmt::Debug for Floats<'_> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("vec![")?;
        for (i, x) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            write!(f, "{}", F(*x))?;
        }
        f.write_str("]")
    }
}

impl SurfaceBatch {
    /// The number of points.
    #[must_use]
    pub fn len(&self) -> usize {
        self.surfaces(None).len()
    }

    /// Whether there are no points.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Slices of the visibility arrays, to hand to [`SurfaceBatch::surfaces`].
    #[must_use]
    pub fn visibility_slices(&self) -> Option<Vec<&[f32]>> {
        self.visibility
            .as_ref()
            .map(|v| v.iter().map(Vec::as_slice).collect())
    }

    /// The [`Surfaces`] borrowing this batch (`visibility` from
    /// [`SurfaceBatch::visibility_slices`]).
    #[must_use]
    pub fn surfaces<'a>(&'a self, visibility: Option<&'a [&'a [f32]]>) -> Surfaces<'a> {
        let s = |a: &'a [Vec<f32>; 3]| [a[0].as_slice(), a[1].as_slice(), a[2].as_slice()];
        Surfaces {
            albedo: self.albedo.as_ref().map(s),
            visibility,
            ..Surfaces::new(s(&self.position), s(&self.normal))
        }
    }

    /// Point `i`: `(position, normal, albedo)` (albedo white when there is none).
    #[must_use]
    pub fn point(&self, i: usize) -> (Vec3, Vec3, Vec3) {
        let g = |a: &[Vec<f32>; 3]| Vec3::new(a[0][i], a[1][i], a[2][i]);
        (
            g(&self.position),
            g(&self.normal),
            self.albedo.as_ref().map_or(Vec3::ONE, g),
        )
    }
}

/// Batches of `len` points from [`surface_point`], with or without albedo, with or without
/// visibility for `lights` lights.
pub fn surfaces(len: RangeInclusive<usize>, lights: usize) -> impl Strategy<Value = SurfaceBatch> {
    len.prop_flat_map(move |n| {
        (
            proptest::collection::vec(surface_point(), n),
            any::<bool>(),
            proptest::option::of(proptest::collection::vec(
                proptest::collection::vec(0.0f32..=1.0, n),
                lights,
            )),
        )
    })
    .prop_map(|(points, with_albedo, visibility)| {
        let col = |f: &dyn Fn(&(Vec3, Vec3, Vec3)) -> Vec3| {
            let v: Vec<Vec3> = points.iter().map(f).collect();
            [
                v.iter().map(|p| p.x).collect(),
                v.iter().map(|p| p.y).collect(),
                v.iter().map(|p| p.z).collect(),
            ]
        };
        SurfaceBatch {
            position: col(&|p| p.0),
            normal: col(&|p| p.1),
            albedo: with_albedo.then(|| col(&|p| p.2)),
            visibility,
        }
    })
}

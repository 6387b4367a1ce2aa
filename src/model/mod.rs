//! The model: a scene and material prepared once into plain plans ([`prepare`], with each light's
//! kernel key ([`bits`]) and its spot [`cone`]), the terms of the equation written once over
//! [`crate::Lane`] ([`terms`]), the specialization of the kernels per kind of light
//! ([`specialize`]), the scalar reference built from them ([`point`]: `shade_point`), and the
//! error bounds it documents, at a point ([`bound`]: for test harnesses).
//!
//! Imports [`crate::types`] and [`crate::lanes`] only.

pub(crate) mod bits;
pub(crate) mod bound;
pub(crate) mod cone;
pub(crate) mod point;
pub(crate) mod prepare;
pub(crate) mod specialize;
pub(crate) mod terms;

pub use bound::{ErrorBound, error_bound};
pub use point::{shade_point, shade_point_split, shade_point_with};

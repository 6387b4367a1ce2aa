//! A spot's cone, prepared ([`Cone`]), and its factor ([`cone_factor`]): what both the
//! preparation (a directional spot's constant factor, folded into its colors) and the terms (a
//! point spot's factor per lane) compute.

use glam::Vec3;

use super::bits::{has, key};
use crate::lanes::{Exponent, Lane};

/// A spot cone ready to shade with (its exponent apart: [`cone_factor`] takes both).
///
/// Kept small (20 bytes) on purpose: a light's plan is copied field by field when it is made,
/// and at opt-level `"z"` LLVM copies an aggregate of more than 32 bytes with a `memcpy` call,
/// which pulls `compiler_builtins`' 730-byte `memcpy` into a program that shades with
/// `shade_point` alone (`ci/nopanic.sh`'s footprint).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Cone {
    /// The unit axis `S`, from the light into the scene.
    pub(crate) axis: Vec3,
    /// `cos` of the cutoff half-angle.
    pub(crate) cos_cutoff: f32,
    /// `1 / (cos_inner - cos_cutoff)` of a smooth edge (`0` for a hard one).
    pub(crate) inv_width: f32,
}

impl Cone {
    /// No cone (a light without a spot).
    pub(crate) const NONE: Cone = Cone {
        axis: Vec3::ZERO,
        cos_cutoff: 0.0,
        inv_width: 0.0,
    };
}

/// The spot factor for `c = -L·S`: `max(c, 0)^e` (`e` = `exponent`) inside the cone (`c >= cos_cutoff`, the edge
/// inside), 0 outside; times `smoothstep(cos_cutoff, cos_inner, c)` for a smooth edge (key `k`
/// with [`key::SMOOTH`]).
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
pub(crate) fn cone_factor<T: Lane>(cone: &Cone, exponent: &Exponent, k: u32, c: T) -> T {
    let zero = T::splat(0.0);
    let f = c.max(zero).pow(exponent);
    if !has(k, key::SMOOTH) {
        T::select(c.ge(T::splat(cone.cos_cutoff)), f, zero)
    } else {
        let t = ((c - T::splat(cone.cos_cutoff)) * T::splat(cone.inv_width)).max(zero);
        let t = t.min(T::splat(1.0));
        f * (t * t * (T::splat(3.0) - (t + t)))
    }
}

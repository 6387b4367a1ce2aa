//! Where a kernel's results go ([`Sink`]): one RGB array ([`Sum`], `primary + secondary`) or
//! two ([`Split`], OpenGL's separate specular color), and the checks that make them.

use super::surfaces::{Surfaces, check};
use crate::lanes::{Lane, Vec3x};
use crate::model::terms::total;
use crate::types::checks::{OUT, check_out};
use crate::types::{Error, Material, Scene};

/// Where a kernel's results go.
pub(crate) trait Sink {
    /// Whether every output slice has length `n`.
    fn len_is(&self, n: usize) -> bool;

    /// Writes lane group results at point index `at` (only the lanes that exist; `FULL`: all
    /// of them do).
    fn put<L: Lane, const FULL: bool>(&mut self, at: usize, primary: Vec3x<L>, secondary: Vec3x<L>);
}

/// Writes `v` at `at` into three slices.
#[cfg_attr(debug_assertions, inline)]
#[cfg_attr(not(debug_assertions), inline(always))]
fn put3<L: Lane, const FULL: bool>(out: &mut [&mut [f32]; 3], at: usize, v: Vec3x<L>) {
    let [x, y, z] = out;
    if FULL {
        v.x.store_full(x, at);
        v.y.store_full(y, at);
        v.z.store_full(z, at);
    } else {
        v.x.store_at(x, at);
        v.y.store_at(y, at);
        v.z.store_at(z, at);
    }
}

/// `primary + secondary` into one RGB array (clamped again where the scene clamps the lit
/// color, as GL's color sum: `terms::total`).
pub(crate) struct Sum<'o> {
    pub(crate) out: [&'o mut [f32]; 3],
    clamp: bool,
}

impl<'o> Sum<'o> {
    /// The sum sink of `scene` into `out`.
    pub(crate) fn new(scene: &Scene, out: [&'o mut [f32]; 3]) -> Self {
        Sum {
            out,
            clamp: scene.clamp_color,
        }
    }
}

/// `primary` and `secondary` into two RGB arrays.
pub(crate) struct Split<'o>(pub(crate) [&'o mut [f32]; 3], pub(crate) [&'o mut [f32]; 3]);

impl Sink for Sum<'_> {
    fn len_is(&self, n: usize) -> bool {
        self.out.iter().all(|c| c.len() == n)
    }
    #[inline(always)]
    fn put<L: Lane, const FULL: bool>(&mut self, at: usize, p: Vec3x<L>, s: Vec3x<L>) {
        put3::<L, FULL>(&mut self.out, at, total(self.clamp, p, s));
    }
}

impl Sink for Split<'_> {
    fn len_is(&self, n: usize) -> bool {
        self.0.iter().chain(&self.1).all(|c| c.len() == n)
    }
    #[inline(always)]
    fn put<L: Lane, const FULL: bool>(&mut self, at: usize, p: Vec3x<L>, s: Vec3x<L>) {
        put3::<L, FULL>(&mut self.0, at, p);
        put3::<L, FULL>(&mut self.1, at, s);
    }
}

/// The checks of [`super::shade`] and its variants, in their order (the inputs, then `out`): the
/// number of points and the sink that writes them.
pub(crate) fn sum_sink<'o>(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    out: [&'o mut [f32]; 3],
) -> Result<(usize, Sum<'o>), Error> {
    let n = check(scene, material, surfaces)?;
    check_out(&out, OUT, n)?;
    Ok((n, Sum::new(scene, out)))
}

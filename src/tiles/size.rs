//! The sizes: a tile's ([`TILE_WIDTH`] × [`TILE_HEIGHT`]), a pass's light list
//! ([`MAX_TILE_LIGHTS`], `VIS_LIGHTS`), and the checked image's ([`check`]: its width and
//! height).

use crate::batch::{self, Surfaces};
use crate::types::checks::{OUT, check_out, expect_len};
use crate::types::{Error, Material, Scene};

/// The width of a tile, in points: tiles are `TILE_WIDTH × TILE_HEIGHT` = `32 × 4`. Of the
/// shapes measured on `examples/deferred.rs`'s frame (1024 lights; `BENCHMARKS.md`), from
/// `16 × 16` (ISPC's) and `32 × 32` down to `64 × 2` and `16 × 4`, it was the fastest: small
/// enough that few lights reach a tile's box (21 per point against 23.5 for `16 × 16`), large
/// enough (128 points, 8 groups of 16 lanes) to amortize the per-tile culling and preparation;
/// and wide and short, so each tile reads few rows of the image.
pub const TILE_WIDTH: usize = 32;
/// The height of a tile, in points (see [`TILE_WIDTH`]).
pub const TILE_HEIGHT: usize = 4;

/// The lights one pass over a tile takes: the length of the per-tile light list on the stack.
pub const MAX_TILE_LIGHTS: usize = 64;

/// The lights one pass takes when `visibility` is given (their slices are copied per tile).
pub(super) const VIS_LIGHTS: usize = 8;

/// The checks of [`shade`](super::shade) and `par_shade` (`coverage`: `None`), and of
/// [`shade_covered`](super::shade_covered) and `par_shade_covered`, in their order: returns the
/// height.
pub(super) fn check(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    width: usize,
    coverage: Option<&[bool]>,
    out: &[&mut [f32]; 3],
) -> Result<usize, Error> {
    let n = batch::check(scene, material, surfaces)?;
    check_out(out, OUT, n)?;
    let height = n.checked_div(width).ok_or(Error::ZeroWidth)?;
    if height.saturating_mul(width) != n {
        return Err(Error::NotRectangular { len: n, width });
    }
    if let Some(coverage) = coverage {
        expect_len(surfaces.len(), "coverage", coverage.len())?;
    }
    Ok(height)
}

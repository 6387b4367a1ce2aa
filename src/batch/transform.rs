//! [`transform_normals`]: normals under a transform, a structure-of-arrays array at a time.

use crate::lanes::dispatch::Level;
use crate::lanes::{Body, Exec, Lane, Vec3x};
use crate::types::checks::same_length;
use crate::types::{Error, NormalMatrix};

/// Transforms every normal of a structure-of-arrays array in place: `n ← normalize(M⁻ᵀ n)`
/// (lecture pages 21-23), as [`NormalMatrix::transform`] does for one (bit-identical), at the
/// best instruction-set level of this CPU, as [`shade`](super::shade).
///
/// # Errors
/// [`Error::LengthMismatch`] (nothing written) if the three slices differ in length.
pub fn transform_normals(m: &NormalMatrix, normal: [&mut [f32]; 3]) -> Result<(), Error> {
    transform_normals_with(Level::detect_or_baseline(), m, normal)
}

/// [`transform_normals`] at the instruction-set level `level` ([`crate::dispatch`]), as
/// [`shade_with`](super::shade_with). Every level gives the same bits (the transform is multiplies, adds, a
/// square root and a division, each IEEE and unfused in every lane type).
///
/// # Errors
/// As [`transform_normals`].
pub fn transform_normals_with(
    level: Level,
    m: &NormalMatrix,
    normal: [&mut [f32]; 3],
) -> Result<(), Error> {
    let [x, y, z] = normal;
    let n = same_length(&[
        ("normal[0]", x.len()),
        ("normal[1]", y.len()),
        ("normal[2]", z.len()),
    ])?;
    level.run(Transform {
        m,
        normal: [x, y, z],
        n,
    });
    Ok(())
}

/// The loop of [`transform_normals`]: the first `n` normals of each slice.
struct Transform<'a> {
    m: &'a NormalMatrix,
    normal: [&'a mut [f32]; 3],
    n: usize,
}

impl Body for Transform<'_> {
    #[inline(always)]
    fn run<L: Lane>(self) {
        let Transform { m, normal, n } = self;
        let [x, y, z] = normal;
        // An index loop over `get`/`get_mut` (no `chunks_mut(..).zip(..)`, whose size hint divides
        // by the chunk length): its bounds need no inlining to be proven, so no panic path is
        // left at any opt-level.
        let mut at = 0;
        while at < n {
            let v = Vec3x::new(L::load_at(x, at), L::load_at(y, at), L::load_at(z, at));
            let v = m.transform_lanes(v);
            v.x.store_at(x, at);
            v.y.store_at(y, at);
            v.z.store_at(z, at);
            at = at.saturating_add(<L as Lane>::LANES);
        }
    }
}

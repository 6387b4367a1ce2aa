//! [`par_shade`]: a batch across threads (feature `rayon`).

use super::kernel::run;
use super::sink::{Sum, sum_sink};
use super::surfaces::Surfaces;
use crate::lanes::dispatch::Level;
use crate::types::{Error, Material, Scene};

/// The fewest and the most points per task of [`par_shade`].
///
/// A batch is cut into one task per thread where that gives each at most `PAR_MAX` points
/// (a small batch: as few tasks as threads, since every task costs a hand-off between
/// threads), else into tasks of `PAR_MAX` (16,384 points, 576 KiB of input and output: a
/// share of an L2, and many tasks for the pool to balance). On the Intel Xeon of
/// BENCHMARKS.md, 16,384 points on 2 threads: 1.08x [`shade`](super::shade) in 4 tasks of 4096, 1.34x in 2.
const PAR_MIN: usize = 1024;
const PAR_MAX: usize = 16_384;

/// Points per task of [`par_shade`] for `n` points on `threads` threads: `n / threads`
/// rounded up to whole lane groups of 16, within `[PAR_MIN, PAR_MAX]`.
fn par_chunk(n: usize, threads: usize) -> usize {
    n.div_ceil(threads.max(1))
        .next_multiple_of(16)
        .clamp(PAR_MIN, PAR_MAX)
}

/// [`shade`](super::shade) across threads (feature `rayon`): the batch is split into chunks (one per thread
/// of rayon's global pool for up to 16,384 points per thread, else of 16,384 points), shaded in
/// parallel on that pool. Same contract and the same results, bit for bit,
/// as [`shade`](super::shade).
///
/// # Errors
/// As [`shade`](super::shade), before any thread starts.
pub fn par_shade(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    out: [&mut [f32]; 3],
) -> Result<(), Error> {
    use rayon::prelude::*;
    let level = Level::detect();
    let (n, sum) = sum_sink(scene, material, surfaces, out)?;
    let [r, g, b] = sum.out;
    let chunk = par_chunk(n, rayon::current_num_threads());
    r.par_chunks_mut(chunk)
        .zip(g.par_chunks_mut(chunk))
        .zip(b.par_chunks_mut(chunk))
        .enumerate()
        .for_each(|(i, ((r, g), b))| {
            let (start, len) = (i * chunk, r.len());
            let vis: Option<std::vec::Vec<&[f32]>> = surfaces.visibility.map(|v| {
                v.iter()
                    .map(|s| s.get(start..start + len).unwrap_or(&[]))
                    .collect()
            });
            let part = range(surfaces, start, len, vis.as_deref());
            run(
                level,
                scene,
                material,
                &part,
                len,
                &mut Sum::new(scene, [r, g, b]),
            );
        });
    Ok(())
}

/// Points `start..start + len` of `s`, with `visibility` replaced by `vis` (the caller slices it).
fn range<'v>(
    s: &Surfaces<'v>,
    start: usize,
    len: usize,
    vis: Option<&'v [&'v [f32]]>,
) -> Surfaces<'v> {
    let t = |c: &'v [f32]| c.get(start..start + len).unwrap_or(&[]);
    let t3 = |c: [&'v [f32]; 3]| [t(c[0]), t(c[1]), t(c[2])];
    Surfaces {
        position: t3(s.position),
        normal: t3(s.normal),
        albedo: s.albedo.map(t3),
        visibility: vis,
        specular_amount: s.specular_amount.map(t),
        specular_power: s.specular_power.map(t),
        occlusion: s.occlusion.map(t),
    }
}

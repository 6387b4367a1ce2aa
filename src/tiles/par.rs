//! [`par_shade`]: an image's rows of tiles across threads (feature `rayon`).

use super::tile::{Buffers, Image, Out};
use super::{TILE_HEIGHT, check};
use crate::batch::Surfaces;
use crate::cull::LightCull;
use crate::lanes::dispatch::Level;
use crate::types::checks::expect_len;
use crate::types::{Error, Material, Scene};

/// [`shade`](super::shade) across threads (feature `rayon`): bands of [`TILE_HEIGHT`](super::TILE_HEIGHT) rows (one row of tiles) shaded in
/// parallel on rayon's global pool, each with its own buffers. The same tiles, lights and
/// passes as [`shade`](super::shade), so the same results, bit for bit.
///
/// # Errors
/// As [`shade`](super::shade), before any thread starts.
#[cfg_attr(docsrs, doc(cfg(feature = "rayon")))]
pub fn par_shade(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    width: usize,
    out: [&mut [f32]; 3],
) -> Result<(), Error> {
    let height = check(scene, material, surfaces, width, &out)?;
    bands(scene, material, surfaces, width, height, None, out);
    Ok(())
}

/// [`shade_covered`](super::shade_covered) across threads (feature `rayon`), as
/// [`par_shade`]: the same results, bit for bit.
///
/// # Errors
/// As [`shade_covered`](super::shade_covered), before any thread starts.
#[cfg_attr(docsrs, doc(cfg(feature = "rayon")))]
pub fn par_shade_covered(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    width: usize,
    coverage: &[bool],
    out: [&mut [f32]; 3],
) -> Result<(), Error> {
    let height = check(scene, material, surfaces, width, &out)?;
    expect_len(surfaces.len(), "coverage", coverage.len())?;
    bands(
        scene,
        material,
        surfaces,
        width,
        height,
        Some(coverage),
        out,
    );
    Ok(())
}

/// The bands of `height / TILE_HEIGHT` rows across threads (the inputs checked).
fn bands(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    width: usize,
    height: usize,
    coverage: Option<&[bool]>,
    out: [&mut [f32]; 3],
) {
    use rayon::prelude::*;
    if height == 0 {
        return;
    }
    let band_len = width * TILE_HEIGHT;
    let cull = std::boxed::Box::new(LightCull::new(scene.lights));
    let level = Level::detect_or_baseline();
    let image = Image::new(level, scene, material, surfaces, width, &cull).with_coverage(coverage);
    let [r, g, bl] = out;
    r.par_chunks_mut(band_len)
        .zip(g.par_chunks_mut(band_len))
        .zip(bl.par_chunks_mut(band_len))
        .enumerate()
        .for_each(|(i, ((r, g), bl))| {
            let rows = r.len() / width;
            let mut b = std::boxed::Box::new(Buffers::new());
            image.band(i * TILE_HEIGHT, rows, &mut Out::Linear([r, g, bl]), &mut b);
        });
}

//! [`par_shade`], [`par_shade_covered`], [`par_shade_gbuffer`]: an image's rows of tiles
//! across threads (feature `rayon`).

use super::gbuffer::{GBuffer, Pixels};
use super::size::{TILE_HEIGHT, check};
use super::tile::{Buffers, Image, Out};
use crate::batch::Surfaces;
use crate::cull::LightCull;
use crate::encode::ToneMap;
use crate::lanes::dispatch::Level;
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
    bands(scene, material, surfaces, width, None, out)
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
    bands(scene, material, surfaces, width, Some(coverage), out)
}

/// A band's buffers, made once per piece of work rayon splits off (`for_each_init`) and
/// reused for the bands it runs, as the one-thread calls reuse theirs: a band leaves nothing
/// in them that the next one reads (the light lists only give their plans where the next
/// tile has the same light, and those plans are the same whichever tile made them). On the
/// heap, so a thread's stack need not hold them.
fn buffers() -> std::boxed::Box<Buffers> {
    std::boxed::Box::new(Buffers::new())
}

/// [`par_shade`] (`coverage`: `None`) and [`par_shade_covered`]: the checks, then the bands of
/// [`TILE_HEIGHT`](super::TILE_HEIGHT) rows across threads.
fn bands(
    scene: &Scene,
    material: &Material,
    surfaces: &Surfaces,
    width: usize,
    coverage: Option<&[bool]>,
    out: [&mut [f32]; 3],
) -> Result<(), Error> {
    use rayon::prelude::*;
    let height = check(scene, material, surfaces, width, coverage, &out)?;
    if height == 0 {
        return Ok(());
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
        .for_each_init(buffers, |b, (i, ((r, g), bl))| {
            let rows = r.len() / width;
            image.band(i * TILE_HEIGHT, rows, &mut Out::Linear([r, g, bl]), b);
        });
    Ok(())
}

/// [`shade_gbuffer`](super::shade_gbuffer) across threads (feature `rayon`): bands of
/// [`TILE_HEIGHT`](super::TILE_HEIGHT) rows of the frame decoded, shaded and encoded in
/// parallel on rayon's global pool, each with its own buffers. The same tiles, lights and
/// passes as [`shade_gbuffer`](super::shade_gbuffer), so the same pixels, bit for bit.
///
/// # Errors
/// As [`shade_gbuffer`](super::shade_gbuffer), before any thread starts.
#[cfg_attr(docsrs, doc(cfg(feature = "rayon")))]
pub fn par_shade_gbuffer(
    scene: &Scene,
    material: &Material,
    gbuffer: &GBuffer,
    tone: ToneMap,
    out: Pixels,
) -> Result<(), Error> {
    use rayon::prelude::*;
    let height = super::frame::check(scene, material, gbuffer, &out)?;
    if height == 0 {
        return Ok(());
    }
    let band_len = gbuffer.width * TILE_HEIGHT;
    let cull = std::boxed::Box::new(LightCull::new(scene.lights));
    let level = Level::detect_or_baseline();
    let image = Image::gbuffer(level, scene, material, gbuffer, height, &cull);
    let band = |b: &mut Buffers, i: usize, rows: usize, out: Pixels| {
        image.band(i * TILE_HEIGHT, rows, &mut Out::Pixels(out, tone), b);
    };
    let width = gbuffer.width;
    match out {
        Pixels::Rgba8 { pixels, alpha } => {
            pixels
                .par_chunks_mut(band_len)
                .enumerate()
                .for_each_init(buffers, |b, (i, p)| {
                    band(b, i, p.len() / width, Pixels::Rgba8 { pixels: p, alpha })
                });
        }
        Pixels::Xrgb8888(words) => {
            words
                .par_chunks_mut(band_len)
                .enumerate()
                .for_each_init(buffers, |b, (i, w)| {
                    band(b, i, w.len() / width, Pixels::Xrgb8888(w))
                });
        }
    }
    Ok(())
}

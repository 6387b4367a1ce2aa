//! The `specular` target: a [`BatchCase`] with per-point specular amount and power
//! (`Surfaces::specular_amount`, `specular_power`: a G-buffer's), through every lane type,
//! the dispatched `batch::shade` and `tiles::shade` ([`check`]), against
//! `Surfaces::validate` and the `f64` model with per-point data
//! (`phong_reference::reference_per_point`).
//!
//! The amounts are mostly in `[0, 4]`, the powers from [`exponent`] (integers, fractions,
//! past 128 up to 4096), with invalid ones (negative, NaN, `±∞`, beyond 4096) and slices of
//! another length now and then.
//!
//! # Properties
//! - the result is `Surfaces::validate`'s (after the scene's and material's): the documented
//!   `PointOutOfRange` or `LengthMismatch`, and on an error nothing is written;
//! - for points of `batch_shade`'s finite domain (amounts up to `2²⁰`), every lane type
//!   within `shade_point`'s bound of the model (`f32`) or that bound plus the lanes' and
//!   their flush (SIMD, dispatched): as `tests/specular.rs`;
//! - `tiles::shade` as one row is `batch::shade`'s result, bit for bit (a zero's sign aside),
//!   where every tile takes one pass (at most 64 lights, or 8 with visibility), but where
//!   `batch` gives NaN from a non-finite visibility of a light the tile culls (module docs of
//!   `tiles`; corpus `culled-nan-visibility`).

use std::vec::Vec;

use phong::batch::{self, Surfaces};
use phong::wide::{f32x4, f32x8, f32x16};
use phong::{Lane, Scene, tiles};
use phong_reference::{PerPoint, Point, U, excess, tolerance};

use super::batch_shade::{BatchCase, lengths, run_total};
use super::read::{BIG, Reader, exponent, len_near, scalar};
use super::same;

/// A per-point specular amount: `[0, 4]` on a grid mostly, 0 and 1, large, negative, specials.
fn amount(r: &mut Reader) -> f32 {
    match r.u8() {
        0..=179 => f32::from(r.u8()) / 64.0,
        180..=209 => [0.0, 1.0, 4.0, 1e6, -0.0][usize::from(r.u8() % 5)],
        _ => scalar(r, 4.0),
    }
}

/// A per-point specular power: the readers' exponents, past 128 up to and beyond 4096.
fn power(r: &mut Reader) -> f32 {
    match r.u8() {
        0..=159 => exponent(r),
        160..=219 => f32::from(r.u16()) / 65535.0 * 4096.0,
        _ => [4096.0, 4096.5, 128.5, 1e-40, -1.0, f32::NAN][usize::from(r.u8() % 6)],
    }
}

/// `shade_lanes::<L>` on the case.
fn lanes<L: Lane>(
    scene: &Scene,
    case: &BatchCase,
    surf: &Surfaces,
    want: Result<usize, phong::Error>,
) -> Option<[Vec<f32>; 3]> {
    let name = format!(
        "shade_lanes::<{}>",
        phong_reference::fixtures::lane_name::<L>()
    );
    run_total(&name, case.out_len, want, &|o| {
        batch::shade_lanes::<L>(scene, &case.spec.material, surf, o)
    })
}

/// Decodes a case and checks the properties of the module docs.
pub fn check(data: &[u8]) {
    let r = &mut Reader::new(data);
    let which = r.u8();
    let case = BatchCase::read(r);
    let n = case.points.len();
    let mut amounts: Option<Vec<f32>> =
        (which & 1 == 1).then(|| (0..n).map(|_| amount(r)).collect());
    let mut powers: Option<Vec<f32>> = (which & 2 == 2).then(|| (0..n).map(|_| power(r)).collect());
    if let Some(a) = amounts.as_mut() {
        a.resize(len_near(r, n), 1.0);
    }
    if let Some(p) = powers.as_mut() {
        p.resize(len_near(r, n), 16.0);
    }
    let scene = case.spec.scene();
    let m = &case.spec.material;
    let vis_refs = case.points.visibility_slices();
    let surf = Surfaces {
        specular_amount: amounts.as_deref(),
        specular_power: powers.as_deref(),
        ..case.points.surfaces(vis_refs.as_deref())
    };
    let k = scene.lights.len();
    let valid = scene
        .validate()
        .and_then(|()| m.validate())
        .and_then(|()| surf.validate(k));
    let total = valid.and_then(|n| lengths(&case.out_len, ["out[0]", "out[1]", "out[2]"], n));
    let outs = [
        ("f32", lanes::<f32>(&scene, &case, &surf, total)),
        ("f32x4", lanes::<f32x4>(&scene, &case, &surf, total)),
        ("f32x8", lanes::<f32x8>(&scene, &case, &surf, total)),
        ("f32x16", lanes::<f32x16>(&scene, &case, &surf, total)),
        (
            "batch::shade",
            run_total("batch::shade", case.out_len, total, &|o| {
                batch::shade(&scene, m, &surf, o)
            }),
        ),
    ];
    let width = n.max(1);
    let tiled = run_total("tiles::shade", case.out_len, total, &|o| {
        tiles::shade(&scene, m, &surf, width, o)
    });
    let (Some(tiled), Some(flat)) = (tiled, &outs[4].1) else {
        return;
    };
    // (One pass takes 8 lights with visibility, 64 without.)
    let one_pass = k <= if surf.visibility.is_some() { 8 } else { 64 };
    for i in (0..n).filter(|_| one_pass) {
        let want = [flat[0][i], flat[1][i], flat[2][i]];
        if super::tiles::culled_visibility_may_differ(&case, i, want) {
            continue;
        }
        for c in 0..3 {
            let (t, b) = (tiled[c][i], flat[c][i]);
            assert!(
                same(t, b) || (t == 0.0 && b == 0.0),
                "point {i}[{c}]: tiles {t} != batch {b}\n{case:?}"
            );
        }
    }
    let in_scene = case.scene_in_domain();
    for i in 0..n {
        let (p, nrm, albedo, vis) = case.point(i);
        let pp = PerPoint {
            amount: amounts.as_ref().map(|a| a[i]),
            power: powers.as_ref().map(|a| a[i]),
            occlusion: None,
        };
        if !(in_scene
            && case.point_in_domain(p, nrm, albedo, vis.as_deref())
            && pp.amount.is_none_or(|a| a <= BIG))
        {
            continue;
        }
        let at = Point {
            p,
            n: nrm,
            albedo,
            visibility: vis.as_deref(),
            per_point: pp,
        };
        let r = phong_reference::reference_per_point(&scene, m, at, tolerance::SCALAR);
        let flush = phong_reference::flush_magnitude_per_point(&scene, m, albedo, pp);
        for (name, out) in &outs {
            let out = out.as_ref().expect("valid input, an output");
            let simd = if *name == "f32" {
                0.0
            } else {
                tolerance::LANES_IN_U
            };
            for c in 0..3 {
                let mag = r.magnitude[c];
                let tol =
                    (tolerance::SCALAR + simd) * U * mag + flush[c] * tolerance::FLUSH + 1e-30;
                let outside = excess(out[c][i], r.total()[c], mag) * U * mag.max(1e-30);
                assert!(
                    outside <= tol,
                    "{name} point {i}[{c}]: {} outside the model's [{}, {}] by {outside:e} > {tol:e} ({pp:?})\n{case:?}",
                    out[c][i],
                    r.total()[c].lo,
                    r.total()[c].hi
                );
            }
        }
    }
}

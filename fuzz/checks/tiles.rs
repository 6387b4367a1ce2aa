//! The `tiles` target: a [`BatchCase`] (scene, material, points) shaded as an image of some
//! width by `tiles::shade` ([`check`]), against `batch::shade` on the same points.
//!
//! The lights are repeated up to 4 times (up to 80), so that a tile's survivors can overflow
//! its list and take several passes (more than 64 lights, or more than 8 with visibility);
//! the width is 0, 1, the whole row, a divisor of the length, a non-divisor, or about a
//! tile's width (32, 33); one output now and then has another length.
//!
//! # Properties
//! - the result is `batch::shade`'s checks, then `ZeroWidth` for width 0, then
//!   `NotRectangular` for a length that is not whole rows; on an error nothing is written;
//! - where no tile can take more than one pass (at most 64 lights, 8 with visibility), every
//!   output is `batch::shade`'s, bit for bit (a zero's sign aside): culling is exact (but where
//!   `batch` gives NaN from a non-finite visibility, which `tiles` reads only for the lights
//!   it keeps);
//! - otherwise, for points of `batch_shade`'s finite domain, within the module's multi-pass
//!   bound `(2k + 3p)·2⁻²⁴·S` of `batch::shade` (`k` the lights, `p` their passes, `S` from
//!   above by the reference model's magnitude, plus 1);
//! - `tiles::par_shade` (feature `rayon`) gives `tiles::shade`'s result and error, bit for bit.

use std::vec::Vec;

use phong::glam::Vec3;
use phong::tiles::{self, MAX_TILE_LIGHTS};
use phong::{Error, batch};
use phong_reference::U;

use super::batch_shade::{BatchCase, lengths, magnitude, run_total};
use super::read::Reader;
use super::same;

/// The lights one pass takes with visibility (`tiles`' private `VIS_LIGHTS`).
const VIS_LIGHTS: usize = 8;

/// `a` and `b` are the same bits, or both zero.
fn same_or_zero(a: f32, b: f32) -> bool {
    same(a, b) || (a == 0.0 && b == 0.0)
}

/// The image's width for `n` points, from the byte `sel` (and more bytes of `r`).
fn width_of(r: &mut Reader, sel: u8, n: usize) -> usize {
    match sel % 8 {
        0 => 0,
        1 => n.max(1),
        2 => 1,
        3 | 4 => {
            let divisors: Vec<usize> = (1..=n.max(1)).filter(|d| n.is_multiple_of(*d)).collect();
            divisors[usize::from(r.u8()) % divisors.len()]
        }
        5 => 1 + usize::from(r.u8() % 70),
        6 => 33,
        _ => 32,
    }
}

/// Whether point `i`'s one-pass tile may differ from `batch::shade`'s `flat` output: a culled
/// light's visibility is not read (module docs of `tiles`), so where a non-finite one made
/// `batch`'s output NaN, the tile may give a number.
pub fn culled_visibility_may_differ(case: &BatchCase, i: usize, flat: [f32; 3]) -> bool {
    let (.., vis) = case.point(i);
    let bad_vis = vis.is_some_and(|v| v.iter().any(|x| !x.is_finite()));
    bad_vis && flat.iter().any(|x| x.is_nan())
}

/// Decodes a case and checks the properties of the module docs.
pub fn check(data: &[u8]) {
    let r = &mut Reader::new(data);
    let width_sel = r.u8();
    let copies = 1 + usize::from(r.u8() % 4);
    let resize = r.u8();
    let mut case = BatchCase::read(r);
    let count = case.spec.lights.len();
    let lights = case.spec.lights.clone();
    for _ in 1..copies {
        case.spec.lights.extend_from_slice(&lights);
    }
    if let Some(v) = case.points.visibility.as_mut()
        && v.len() == count
    {
        let vis = v.clone();
        for _ in 1..copies {
            v.extend(vis.iter().cloned());
        }
    }
    let n = case.points.len();
    let width = width_of(r, width_sel, n);
    let mut out_len = [n; 3];
    if resize >= 240 {
        out_len[usize::from(resize % 3)] = if resize & 2 == 0 {
            n + 1
        } else {
            n.saturating_sub(1)
        };
    }

    let scene = case.spec.scene();
    let m = &case.spec.material;
    let vis_refs = case.points.visibility_slices();
    let surf = case.points.surfaces(vis_refs.as_deref());
    let k = scene.lights.len();
    let total = scene
        .validate()
        .and_then(|()| m.validate())
        .and_then(|()| surf.validate(k))
        .and_then(|n| lengths(&out_len, ["out[0]", "out[1]", "out[2]"], n));
    let expected = total.and_then(|n| match n.checked_rem(width) {
        None => Err(Error::ZeroWidth),
        Some(0) => Ok(n),
        Some(_) => Err(Error::NotRectangular { len: n, width }),
    });
    let tiled = run_total("tiles::shade", out_len, expected, &|o| {
        tiles::shade(&scene, m, &surf, width, o)
    });
    #[cfg(feature = "rayon")]
    {
        let par = run_total("tiles::par_shade", out_len, expected, &|o| {
            tiles::par_shade(&scene, m, &surf, width, o)
        });
        if let (Some(t), Some(p)) = (&tiled, &par) {
            let bits = |o: &[Vec<f32>; 3]| -> Vec<u32> {
                o.iter().flatten().map(|x| x.to_bits()).collect()
            };
            assert_eq!(bits(t), bits(p), "par_shade differs from shade");
        }
    }
    let Some(tiled) = tiled else { return };
    let flat = run_total("batch::shade", out_len, total, &|o| {
        batch::shade(&scene, m, &surf, o)
    })
    .expect("batch::shade accepts what tiles::shade accepts");

    let cap = if surf.visibility.is_some() {
        VIS_LIGHTS
    } else {
        MAX_TILE_LIGHTS
    };
    let passes = k.div_ceil(cap).max(1);
    let scene_ok = case.scene_in_domain();
    for i in 0..n {
        let got = Vec3::new(tiled[0][i], tiled[1][i], tiled[2][i]);
        let want = Vec3::new(flat[0][i], flat[1][i], flat[2][i]);
        if passes == 1 {
            if culled_visibility_may_differ(&case, i, [want.x, want.y, want.z]) {
                continue;
            }
            assert!(
                (0..3).all(|c| same_or_zero(got[c], want[c])),
                "point {i} (width {width}, {k} lights, one pass): tiles {got} != batch {want}\n{case:?}"
            );
            continue;
        }
        let (p, nrm, albedo, vis) = case.point(i);
        if !(scene_ok && case.point_in_domain(p, nrm, albedo, vis.as_deref())) {
            continue;
        }
        let s = magnitude(&scene, m, p, nrm, albedo, vis.as_deref());
        for c in 0..3 {
            let tol = (2.0 * k as f64 + 3.0 * passes as f64) * U * (1.0 + s[c]);
            let diff = (f64::from(got[c]) - f64::from(want[c])).abs();
            assert!(
                diff <= tol,
                "point {i} channel {c} ({k} lights, {passes} passes): tiles {} vs batch {}: {diff:e} > {tol:e}\n{case:?}",
                got[c],
                want[c]
            );
        }
    }
}

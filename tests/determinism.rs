//! The reference gives the same bits on every target: a table of `to_bits` recorded on x86_64
//! (`tests/data/determinism.txt`) and compared exactly, wherever this test runs (`ci/cross.sh`
//! runs it on aarch64 and wasm32; `ci/m4f` prints the same table on a Cortex-M4F).
//!
//! Recording (after a deliberate change of the reference's results, on x86_64):
//! `PHONG_RECORD=1 cargo test --test determinism`, then commit the file.
//!
//! Also: `shade_lanes::<f32>` equals the table bit for bit, every SIMD lane type is within the
//! documented `2⁻¹⁶ · S` of it, and `batch::transform_normals` (any lane type) equals
//! `NormalMatrix::transform`'s bits.

#![allow(clippy::needless_range_loop)]

mod cases;
mod common;

use std::collections::BTreeMap;

use glam::Vec3;
use phong::Lane;
use phong::batch::{self, Surfaces};
use phong::wide::{f32x4, f32x8, f32x16};

/// The recorded table.
const TABLE: &str = include_str!("data/determinism.txt");

/// The documented bound between the SIMD lanes and `shade_point`: `2⁻¹⁶ · S` per channel.
const BOUND: f64 = 1.0 / 65536.0;

fn text(f: impl FnOnce(&mut String) -> std::fmt::Result) -> String {
    let mut s = String::new();
    f(&mut s).expect("the cases are valid");
    s
}

/// `key -> values` for the lines of a table (`key` is every word before the first hex word).
fn parse(t: &str) -> BTreeMap<String, Vec<f32>> {
    let mut m = BTreeMap::new();
    for l in t.lines().filter(|l| !l.is_empty() && !l.starts_with('#')) {
        let words: Vec<&str> = l.split(' ').collect();
        let first_hex = words
            .iter()
            .position(|w| w.len() == 8 && u32::from_str_radix(w, 16).is_ok())
            .unwrap_or_else(|| panic!("no values in {l:?}"));
        let key = words[..first_hex].join(" ");
        let vals = words[first_hex..]
            .iter()
            .map(|w| f32::from_bits(u32::from_str_radix(w, 16).expect("hex")))
            .collect();
        assert!(m.insert(key.clone(), vals).is_none(), "duplicate key {key}");
    }
    m
}

/// The same bits, or both NaN: IEEE leaves the sign and payload of a NaN result to the hardware
/// (x86 makes `0xffc00000`, ARM `0x7fc00000`), so the table records that a value is NaN, not
/// which NaN.
fn same(a: f32, b: f32) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

#[test]
fn reference_matches_the_recorded_bits() {
    let now = text(|s| cases::reference(s));
    if std::env::var_os("PHONG_RECORD").is_some_and(|v| v == "1") {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/determinism.txt");
        std::fs::write(path, &now).expect("write the table");
        eprintln!("recorded {} lines to {path}", now.lines().count());
        return;
    }
    let (want, got) = (parse(TABLE), parse(&now));
    assert!(want.len() > 300, "the table has only {} lines", want.len());
    assert_eq!(
        want.keys().collect::<Vec<_>>(),
        got.keys().collect::<Vec<_>>(),
        "the table's keys"
    );
    let differ: Vec<String> = want
        .iter()
        .filter(|(k, w)| {
            let g = &got[*k];
            g.len() != w.len() || g.iter().zip(w.iter()).any(|(a, b)| !same(*a, *b))
        })
        .map(|(k, w)| format!("{k}: recorded {w:?}, now {:?}", got[k]))
        .collect();
    assert!(
        differ.is_empty(),
        "{} of {} lines differ from the table recorded on x86_64 (first: {:#?})",
        differ.len(),
        want.len(),
        &differ[..differ.len().min(8)]
    );
}

/// Runs `shade_lanes::<L>` and `shade_split_lanes::<L>` (`L = None`: `batch::shade` and
/// `batch::shade_split`) on scene `i` over the fixed points: `(total, primary, secondary)`.
fn run<L: Lane>(i: usize, auto: bool) -> Vec<[Vec3; 3]> {
    let n = cases::POINTS;
    let col = |c: usize, normal: bool| -> Vec<f32> {
        cases::AT
            .iter()
            .map(|(p, nn)| if normal { nn[c] } else { p[c] })
            .collect()
    };
    let (p, nn) = (
        [col(0, false), col(1, false), col(2, false)],
        [col(0, true), col(1, true), col(2, true)],
    );
    let alb: [Vec<f32>; 3] = [0, 1, 2].map(|c| (0..n).map(|j| cases::albedo(j)[c]).collect());
    cases::scene(i, |s, m| {
        let mut surf = Surfaces::new([&p[0], &p[1], &p[2]], [&nn[0], &nn[1], &nn[2]]);
        surf.albedo = Some([&alb[0], &alb[1], &alb[2]]);
        let mut t = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        let mut a = t.clone();
        let mut b = t.clone();
        {
            let [t0, t1, t2] = &mut t;
            let [a0, a1, a2] = &mut a;
            let [b0, b1, b2] = &mut b;
            if auto {
                batch::shade(s, m, &surf, [t0, t1, t2]).expect("valid");
                batch::shade_split(s, m, &surf, [a0, a1, a2], [b0, b1, b2]).expect("valid");
            } else {
                batch::shade_lanes::<L>(s, m, &surf, [t0, t1, t2]).expect("valid");
                batch::shade_split_lanes::<L>(s, m, &surf, [a0, a1, a2], [b0, b1, b2])
                    .expect("valid");
            }
        }
        let at = |v: &[Vec<f32>; 3], j: usize| Vec3::new(v[0][j], v[1][j], v[2][j]);
        (0..n).map(|j| [at(&t, j), at(&a, j), at(&b, j)]).collect()
    })
}

/// The table's `shade` and `split` values of scene `i`, point `j`: `(total, primary, secondary)`.
fn recorded(table: &BTreeMap<String, Vec<f32>>, i: usize, j: usize) -> [Vec3; 3] {
    let t = &table[&format!("shade s{i} p{j:02}")];
    let s = &table[&format!("split s{i} p{j:02}")];
    [
        Vec3::from_slice(t),
        Vec3::from_slice(&s[..3]),
        Vec3::from_slice(&s[3..]),
    ]
}

#[test]
fn f32_lanes_equal_the_recorded_bits() {
    let table = parse(TABLE);
    for i in 0..cases::SCENES {
        for (j, got) in run::<f32>(i, false).iter().enumerate() {
            let want = recorded(&table, i, j);
            for k in 0..3 {
                for c in 0..3 {
                    assert_eq!(
                        got[k][c].to_bits(),
                        want[k][c].to_bits(),
                        "scene {i} point {j} part {k} channel {c}: {} vs recorded {}",
                        got[k][c],
                        want[k][c]
                    );
                }
            }
        }
    }
}

fn simd_within_bound<L: Lane>(auto: bool) {
    let table = parse(TABLE);
    for i in 0..cases::SCENES {
        let out = run::<L>(i, auto);
        cases::scene(i, |s, m| {
            for (j, got) in out.iter().enumerate() {
                let (p, n) = cases::AT[j];
                let r = common::reference(s, m, p, n, cases::albedo(j), None, 16.0);
                let want = recorded(&table, i, j);
                for k in 0..3 {
                    for c in 0..3 {
                        let diff = (f64::from(got[k][c]) - f64::from(want[k][c])).abs();
                        assert!(
                            diff <= BOUND * r.magnitude[c],
                            "{} lanes, scene {i} point {j} part {k} channel {c}: {} vs \
                             recorded {}, diff {diff:e} > 2^-16 S = {:e}",
                            L::LANES,
                            got[k][c],
                            want[k][c],
                            BOUND * r.magnitude[c]
                        );
                    }
                }
            }
        });
    }
}

#[test]
fn f32x4_within_the_bound_of_the_recorded_bits() {
    simd_within_bound::<f32x4>(false);
}

#[test]
fn f32x8_within_the_bound_of_the_recorded_bits() {
    simd_within_bound::<f32x8>(false);
}

#[test]
fn f32x16_within_the_bound_of_the_recorded_bits() {
    simd_within_bound::<f32x16>(false);
}

#[test]
fn batch_shade_within_the_bound_of_the_recorded_bits() {
    simd_within_bound::<f32>(true);
}

/// What the firmware prints: `tbatch` equals the table's `transform` bits exactly, `batch` is
/// within `2⁻¹⁶` of the table's `shade` value (the check `ci/check_bits.py` makes): no looser
/// than the documented `2⁻¹⁶ · S`, since every color in the cases is non-negative so that the
/// value is at most `S` (checked below against the `f64` reference's magnitude).
#[test]
fn the_firmware_lines_against_the_recorded_bits() {
    let table = parse(TABLE);
    let lines = parse(&text(|s| cases::batch(s)));
    let mut checked = 0;
    for (key, got) in &lines {
        let (kind, rest) = key.split_once(' ').expect("a key has words");
        match kind {
            "tbatch" => {
                let want = &table[&format!("transform {rest}")];
                assert!(
                    got.len() == want.len() && got.iter().zip(want).all(|(a, b)| same(*a, *b)),
                    "{key}: batch::transform_normals {got:?} vs NormalMatrix::transform {want:?}"
                );
            }
            "batch" => {
                let want = &table[&format!("shade {rest}")];
                for c in 0..3 {
                    let diff = (f64::from(got[c]) - f64::from(want[c])).abs();
                    assert!(
                        diff <= BOUND * f64::from(want[c]).abs() * (1.0 + 1e-6),
                        "{key} channel {c}: {} vs {}",
                        got[c],
                        want[c]
                    );
                }
            }
            _ => panic!("unexpected line {key}"),
        }
        checked += 1;
    }
    assert_eq!(
        checked,
        (cases::SCENES + cases::MATRICES) * cases::POINTS,
        "lines checked"
    );
    // The value is at most S for these cases (non-negative colors).
    for i in 0..cases::SCENES {
        cases::scene(i, |s, m| {
            for (j, &(p, n)) in cases::AT.iter().enumerate() {
                let r = common::reference(s, m, p, n, cases::albedo(j), None, 16.0);
                let want = recorded(&table, i, j)[0];
                for c in 0..3 {
                    let v = f64::from(want[c]);
                    assert!(
                        v <= r.magnitude[c] * (1.0 + 1e-5),
                        "scene {i} point {j} channel {c}: S = {} but the value is {v}",
                        r.magnitude[c]
                    );
                }
            }
        });
    }
}

/// The table is not trivial: its scenes light most points, with highlights.
#[test]
fn the_cases_exercise_the_model() {
    let table = parse(TABLE);
    let (mut lit, mut highlights) = (0, 0);
    for i in 0..cases::SCENES {
        for j in 0..cases::POINTS {
            let [_, _, spec] = recorded(&table, i, j);
            lit += usize::from(
                table[&format!("shade s{i} p{j:02}")]
                    .iter()
                    .any(|&x| x > 0.0),
            );
            highlights += usize::from(spec.max_element() > 0.0);
        }
    }
    let total = cases::SCENES * cases::POINTS;
    assert!(lit * 10 >= total * 7, "{lit} of {total} points lit");
    assert!(
        highlights * 2 >= total,
        "{highlights} of {total} points with a highlight"
    );
}

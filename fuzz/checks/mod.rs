//! The properties the fuzz targets check, shared by `fuzz/fuzz_targets/*.rs` (libFuzzer) and by
//! `tests/fuzz_corpus.rs` (plain `cargo test`, replaying `fuzz/corpus/*/`), so that an input
//! that once broke a property stays in the corpus and keeps being checked on stable.
//!
//! One module per target ([`batch_shade`], [`normal_matrix`], [`attenuation`], [`tiles`],
//! [`shader`], [`levels`], [`specular`], [`decode`], [`encode`]), each with a
//! `check(data)` entry point that decodes arbitrary bytes with the readers of [`read`] into
//! parameters of every kind, valid and invalid, and panics if a property fails; each module's
//! docs say which properties, and for which inputs.
//!
//! A new target is a new module here, its line in [`TARGETS`], and (outside this folder) its
//! `fuzz_targets/<name>.rs`, its `[[bin]]` in `fuzz/Cargo.toml` and its seed corpus
//! `fuzz/corpus/<name>/`, which `tests/fuzz_corpus.rs` then replays.

#![allow(
    dead_code,
    clippy::too_many_lines,
    clippy::many_single_char_names,
    clippy::type_complexity
)]

pub mod attenuation;
pub mod batch_shade;
pub mod decode;
pub mod encode;
pub mod levels;
pub mod normal_matrix;
pub mod read;
pub mod shader;
pub mod specular;
pub mod tiles;

use phong::Error;
use phong::dispatch::{Isa, Level};
use phong::glam::Vec3;

/// Every target: its name (the corpus directory's and the fuzz binary's) and its check.
pub const TARGETS: &[(&str, fn(&[u8]))] = &[
    ("batch_shade", batch_shade::check),
    ("normal_matrix", normal_matrix::check),
    ("attenuation", attenuation::check),
    ("tiles", tiles::check),
    ("shader", shader::check),
    ("levels", levels::check),
    ("specular", specular::check),
    ("decode", decode::check),
    ("encode", encode::check),
];

/// Runs the check named by a corpus directory (one of [`TARGETS`]).
pub fn run(target: &str, data: &[u8]) {
    match TARGETS.iter().find(|(name, _)| *name == target) {
        Some((_, check)) => check(data),
        None => panic!("unknown fuzz target {target}"),
    }
}

/// The same `f32`, bit for bit (any NaN equals any NaN).
pub fn same(a: f32, b: f32) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

/// [`same`] for every component.
pub fn same3(a: Vec3, b: Vec3) -> bool {
    (0..3).all(|c| same(a[c], b[c]))
}

/// Every instruction-set level this CPU has, each once (on other architectures than x86_64
/// only the baseline).
pub fn levels() -> std::vec::Vec<Level> {
    let best = Level::detect_or_baseline();
    let mut l: std::vec::Vec<Level> = [Isa::Baseline, Isa::Avx2Fma, Isa::Avx512]
        .into_iter()
        .map(|i| best.at_most(i))
        .collect();
    l.dedup();
    l
}

/// The length three slices share, as the crate's length checks define it: the one most of
/// them have (the first one's on a tie), or `LengthMismatch` naming the first slice that
/// differs from it.
pub fn outvote(lens: [usize; 3], names: [&'static str; 3]) -> Result<usize, Error> {
    let votes = |l: usize| lens.iter().filter(|&&x| x == l).count();
    let best = if votes(lens[1]) > votes(lens[0]) {
        lens[1]
    } else {
        lens[0]
    };
    match lens.iter().zip(names).find(|(l, _)| **l != best) {
        Some((&found, slice)) => Err(Error::LengthMismatch {
            slice,
            expected: best,
            found,
        }),
        None => Ok(best),
    }
}

/// `Ok` where an output of `found` values has the `expected` length, else the documented
/// `LengthMismatch` naming `slice`.
pub fn mismatch(slice: &'static str, expected: usize, found: usize) -> Result<(), Error> {
    if expected == found {
        Ok(())
    } else {
        Err(Error::LengthMismatch {
            slice,
            expected,
            found,
        })
    }
}

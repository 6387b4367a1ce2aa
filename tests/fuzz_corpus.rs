//! Replays the committed fuzz corpus through the fuzz targets' own checks, on stable and without
//! libFuzzer: every file of `fuzz/corpus/<target>/` is decoded and checked exactly as
//! `cargo +nightly fuzz run <target>` does (`fuzz/checks.rs`), so an input that once broke a
//! property keeps being checked by plain `cargo test`.
//!
//! Inputs that once found a bug are kept in the corpus under a name that says what it was
//! (`fuzz/corpus/batch_shade/blinn-opposite-nan`, ...).

#[path = "../fuzz/checks.rs"]
mod checks;

use std::panic;
use std::path::{Path, PathBuf};

const TARGETS: [&str; 3] = ["batch_shade", "normal_matrix", "attenuation"];

/// The files of `dir`, sorted, without dotfiles (libFuzzer's temporary files).
fn files(dir: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut files: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.is_file())
        .filter(|p| {
            p.file_name()
                .is_some_and(|n| !n.to_string_lossy().starts_with('.'))
        })
        .collect();
    files.sort();
    files
}

/// Runs every file of `root/<target>/` through the target's checks; returns how many ran and
/// the names of those that failed.
fn replay(root: &str, target: &str) -> (usize, Vec<String>) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(root)
        .join(target);
    let mut failed = Vec::new();
    let files = files(&dir);
    for path in &files {
        let data = std::fs::read(path).expect("readable corpus file");
        if panic::catch_unwind(|| checks::run(target, &data)).is_err() {
            failed.push(path.display().to_string());
        }
    }
    (files.len(), failed)
}

fn corpus(target: &str) {
    let (ran, failed) = replay("fuzz/corpus", target);
    assert!(ran > 0, "no corpus files for {target}");
    assert!(
        failed.is_empty(),
        "{target}: failing corpus files: {failed:#?}"
    );
    println!("{target}: {ran} corpus files pass");
}

#[test]
fn batch_shade_corpus() {
    corpus("batch_shade");
}

#[test]
fn normal_matrix_corpus() {
    corpus("normal_matrix");
}

#[test]
fn attenuation_corpus() {
    corpus("attenuation");
}

/// The `empty` seed of each target decodes (all bytes zero) to a valid, in-domain input.
#[test]
fn empty_input_is_checked() {
    for target in TARGETS {
        checks::run(target, &[]);
    }
}

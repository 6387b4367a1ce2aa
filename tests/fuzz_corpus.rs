//! Replays the committed fuzz corpus through the fuzz targets' own checks, on stable and without
//! libFuzzer: every file of `fuzz/corpus/<target>/` is decoded and checked exactly as
//! `cargo +nightly fuzz run <target>` does (`fuzz/checks/<target>.rs`), so an input that once
//! broke a property keeps being checked by plain `cargo test`. The targets are the checks'
//! own list (`checks::TARGETS`): a new one is replayed here without a change to this file.
//!
//! Inputs that once found a bug are kept in the corpus under a name that says what it was
//! (`fuzz/corpus/batch_shade/blinn-opposite-nan`, ...).

#[path = "../fuzz/checks/mod.rs"]
mod checks;

use std::panic;
use std::path::{Path, PathBuf};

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

/// Every target's corpus passes its checks (all targets run, then every failure is reported).
#[test]
fn every_target_replays_its_corpus() {
    let mut problems = Vec::new();
    for (target, _) in checks::TARGETS {
        let (ran, failed) = replay("fuzz/corpus", target);
        if ran == 0 {
            problems.push(format!("no corpus files for {target}"));
        } else if failed.is_empty() {
            println!("{target}: {ran} corpus files pass");
        } else {
            problems.push(format!("{target}: failing corpus files: {failed:#?}"));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// Every corpus directory belongs to a target (a renamed target leaves none behind unchecked).
#[test]
fn every_corpus_has_a_target() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus");
    for dir in std::fs::read_dir(&root).expect("fuzz/corpus") {
        let path = dir.expect("an entry").path();
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if path.is_dir() && !name.starts_with('.') {
            assert!(
                checks::TARGETS.iter().any(|(t, _)| *t == name),
                "fuzz/corpus/{name} has no target in fuzz/checks/mod.rs"
            );
        }
    }
}

/// The `empty` seed of each target decodes (all bytes zero) to a valid, in-domain input.
#[test]
fn empty_input_is_checked() {
    for (target, _) in checks::TARGETS {
        checks::run(target, &[]);
    }
}

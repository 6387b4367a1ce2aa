//! The no-panic link check (`ci/nopanic`) proves something only for the functions it calls, so
//! its list of calls is checked here: every public function and method of the crate (a `pub fn`
//! outside a `pub(crate)` item, in any file under `src/`) must be called by name in the program
//! (any file under `ci/nopanic/src/`), or be named below with the reason it is not.
//!
//! The check is textual (a `pub fn name` in `src/`, a `name(` or `name::<` in the program),
//! which is enough to catch the usual miss: a new public function that nobody added to the
//! program.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// Public functions the no-panic program does not call, and why.
const EXEMPT: &[(&str, &str)] = &[
    (
        "par_shade",
        "feature `rayon` needs std and threads: not on a microcontroller",
    ),
    (
        "par_shade_covered",
        "feature `rayon` needs std and threads: not on a microcontroller",
    ),
    (
        "par_shade_gbuffer",
        "feature `rayon` needs std and threads: not on a microcontroller",
    ),
    (
        "detect",
        "feature `std` (CPU detection): not on a microcontroller (detect_or_baseline is called)",
    ),
];

/// Source files that are not part of a `no_std` build (std-only harness support): files of
/// these names, and every file under a folder named [`STD_ONLY_DIR`].
const STD_ONLY: &[&str] = &["strategies.rs", "approx_impls.rs"];
/// A folder of `src/` whose files are all std-only harness support.
const STD_ONLY_DIR: &str = "harness";

/// Every `.rs` file under `dir`, recursively, sorted; none under a folder named `skip_dir`.
fn rust_files(dir: &Path, skip_dir: Option<&str>) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    for entry in entries {
        let path = entry.expect("an entry").path();
        let name = path.file_name().and_then(|f| f.to_str()).unwrap_or("");
        if path.is_dir() {
            if skip_dir != Some(name) {
                out.extend(rust_files(&path, skip_dir));
            }
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
    out.sort();
    out
}

/// The names of the `pub fn`s of one source file (not `pub(crate)`, not in test modules).
fn public_fns(src: &str) -> Vec<String> {
    let mut out = Vec::new();
    for line in src.lines() {
        if line.trim_start().starts_with("#[cfg(test)]") {
            break;
        }
        let t = line.trim_start();
        let rest = t
            .strip_prefix("pub fn ")
            .or_else(|| t.strip_prefix("pub const fn "))
            .or_else(|| t.strip_prefix("pub unsafe fn "))
            .or_else(|| t.strip_prefix("pub const unsafe fn "));
        if let Some(rest) = rest {
            let name: String = rest
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            if !name.is_empty() {
                out.push(name);
            }
        }
    }
    out
}

#[test]
fn every_public_function_is_in_the_no_panic_program() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let program_files = rust_files(&root.join("ci/nopanic/src"), None);
    assert!(
        program_files.iter().any(|p| p.ends_with("main.rs")),
        "no ci/nopanic/src/main.rs among {program_files:?}"
    );
    let program: String = program_files
        .iter()
        .map(|p| std::fs::read_to_string(p).expect("a program file"))
        .collect::<Vec<_>>()
        .join("\n");
    let mut names = BTreeSet::new();
    for path in rust_files(&root.join("src"), Some(STD_ONLY_DIR)) {
        let file = path.file_name().and_then(|f| f.to_str()).unwrap_or("");
        if STD_ONLY.contains(&file) {
            continue;
        }
        let src = std::fs::read_to_string(&path).expect("a source file");
        names.extend(public_fns(&src));
    }
    assert!(names.len() > 20, "found only {names:?}: the scan is broken");
    let called = |name: &str| {
        [
            format!("{name}("),
            format!("{name}::<"),
            format!("::{name})"),
            format!("::{name},"),
        ]
        .iter()
        .any(|p| program.contains(p.as_str()))
    };
    let missing: Vec<&String> = names
        .iter()
        .filter(|n| !EXEMPT.iter().any(|(e, _)| e == n) && !called(n))
        .collect();
    assert!(
        missing.is_empty(),
        "public functions the no-panic program (ci/nopanic/src/) never calls: {missing:?}; \
         call them there, or add them to EXEMPT with a reason"
    );
    for (name, _) in EXEMPT {
        assert!(
            names.contains(*name),
            "EXEMPT names {name}, which is not a public function"
        );
    }
}

//! Fuzz target `tiles`: its properties are in `fuzz/checks/tiles.rs`, shared with
//! `tests/fuzz_corpus.rs`, which replays the committed corpus under plain `cargo test`.
#![no_main]

#[path = "../checks/mod.rs"]
mod checks;

libfuzzer_sys::fuzz_target!(|data: &[u8]| checks::tiles::check(data));

//! Fuzz target `attenuation`: the properties are in `fuzz/checks.rs` (`checks::attenuation`), shared with
//! `tests/fuzz_corpus.rs`, which replays the committed corpus under plain `cargo test`.
#![no_main]

#[path = "../checks.rs"]
mod checks;

libfuzzer_sys::fuzz_target!(|data: &[u8]| checks::attenuation(data));

#!/usr/bin/env bash
# The safe core under Miri (`cargo +nightly miri test`): the library's unit tests (among them
# the intrinsics lanes against `wide`'s, `lanes::run::tests`) and `tests/miri.rs` (the
# reference, `batch` at the baseline level, `tiles`, `Shader`, `decode`, `encode`), in a few
# minutes. Built with `-C target-feature=+avx2,+fma`, so that Miri may run the AVX2 kernels'
# lanes (`Y16`: Miri implements the SSE to AVX2 and FMA intrinsics they use); `Z16` (AVX-512)
# is not run under Miri (see `src/lanes/x86.rs`, "Safety"). Installs Miri if it can, or says
# why it skips (exit 0).
#
#   bash ci/miri.sh
set -euo pipefail
cd "$(dirname "$0")/.."

if ! cargo +nightly --version >/dev/null 2>&1; then
    echo "!! Miri SKIPPED: no usable nightly toolchain (cargo +nightly)"
    exit 0
fi
if ! cargo +nightly miri --version >/dev/null 2>&1; then
    echo "Miri is not installed: rustup +nightly component add miri rust-src"
    if ! rustup +nightly component add miri rust-src; then
        echo "!! Miri SKIPPED: the miri component could not be installed"
        exit 0
    fi
fi
rustup +nightly component add rust-src >/dev/null 2>&1 || true
export CARGO_TARGET_DIR=target/miri
export RUSTFLAGS="-C target-feature=+avx2,+fma"
# Miri's own build of the standard library, once per toolchain.
cargo +nightly miri setup >/dev/null
# (`libm/force-soft-floats`: Miri runs no inline assembly, which `libm` uses for `sqrtf` on
# x86; its software square root is correctly rounded too, the same bits.)
cargo +nightly miri test --features libm/force-soft-floats --lib --test miri

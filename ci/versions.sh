#!/usr/bin/env bash
# Both ends of every version range in Cargo.toml, as users resolve them (the committed
# Cargo.lock stays as it is, for reproducible CI; this works on scratch copies):
#   newest: a fresh `cargo update` that ignores rust-version (what a user on a current
#           toolchain gets from `cargo add phong`), then clippy with warnings as errors (a
#           deprecation in a newer dependency fails it) and the test suite;
#   oldest: `cargo +nightly update -Z direct-minimal-versions` (the lowest versions
#           Cargo.toml claims), then `check` of the library with all features, and for
#           thumbv7em without default features.
#
#   bash ci/versions.sh            # VERSIONS_SKIP_TESTS=1: newest builds, tests not run
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

copy() { # a scratch copy of the crate (no target directories), in $scratch/$1
    mkdir -p "$scratch/$1"
    tar -C "$root" --exclude=./target --exclude=./fuzz/target --exclude=./ci/nopanic/target --exclude=./.git -cf - . | tar -C "$scratch/$1" -xf -
}

echo "== newest versions Cargo.toml allows (rust-version ignored)"
copy newest
(
    cd "$scratch/newest"
    CARGO_RESOLVER_INCOMPATIBLE_RUST_VERSIONS=allow cargo update 2>&1 | grep -v "^\s*Locking\|^note:" || true
    echo "resolved: $(grep -A1 -E '^name = "(wide|glam|libm|proptest|approx|rayon)"$' Cargo.lock | grep -o '"[^"]*"' | paste -sd' ' -)"
    cargo clippy --all-targets --all-features -- -D warnings
    if [ "${VERSIONS_SKIP_TESTS:-0}" = 1 ]; then
        cargo test --all-features --no-run
    else
        cargo test --all-features
    fi
)

echo "== oldest versions Cargo.toml claims (-Z direct-minimal-versions)"
if ! cargo +nightly -V >/dev/null 2>&1 && ! rustup toolchain install nightly --profile minimal; then
    echo "!! no nightly toolchain could be installed: the minimal-versions check is SKIPPED"
    exit 0
fi
copy oldest
(
    cd "$scratch/oldest"
    cargo +nightly update -Z direct-minimal-versions 2>&1 | grep -v "^\s*Locking\|^note:" || true
    echo "resolved: $(grep -A1 -E '^name = "(wide|glam|libm|proptest|approx|rayon)"$' Cargo.lock | grep -o '"[^"]*"' | paste -sd' ' -)"
    cargo check --lib --all-features
    if rustup target list --installed 2>/dev/null | grep -qx thumbv7em-none-eabihf \
        || rustup target add thumbv7em-none-eabihf; then
        cargo check --lib --no-default-features --target thumbv7em-none-eabihf
    else
        echo "!! could not install the thumbv7em-none-eabihf target: its minimal-versions check is SKIPPED"
    fi
)
echo "ok: newest and oldest versions build"

#!/usr/bin/env bash
# Fuzzes phong for FUZZ_SECONDS (default 60) per target with cargo-fuzz (libFuzzer, nightly),
# starting from the committed corpus fuzz/corpus/<target>/. The corpus is copied to a temporary
# directory first, so nothing new is written into the repository (crash reproducers go to
# fuzz/artifacts/<target>/, which git ignores). A crash, a panic or a failed property fails the
# script. Without a usable `cargo +nightly`, or if cargo-fuzz is missing and cannot be
# installed, fuzzing is skipped (exit 0) with a message saying so.
#
#   bash ci/fuzz.sh                  # every target, 60 s each
#   FUZZ_SECONDS=600 bash ci/fuzz.sh batch_shade
#
# The same properties run on stable over the committed corpus in `cargo test --test fuzz_corpus`.
set -euo pipefail
cd "$(dirname "$0")/../fuzz"
secs=${FUZZ_SECONDS:-60}
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
    targets=(batch_shade normal_matrix attenuation tiles shader levels specular decode encode)
fi

if ! cargo +nightly --version >/dev/null 2>&1; then
    echo "!! fuzzing SKIPPED: no usable nightly toolchain (cargo +nightly)"
    exit 0
fi
if ! cargo +nightly fuzz --version >/dev/null 2>&1; then
    # A debug build of the tool (it only drives cargo and libFuzzer): half the install time of
    # an optimized one on a 2-core machine.
    echo "cargo-fuzz is not installed: cargo install --locked --debug cargo-fuzz"
    if ! cargo install --locked --debug cargo-fuzz; then
        echo "!! fuzzing SKIPPED: cargo-fuzz could not be installed"
        exit 0
    fi
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=()
for t in "${targets[@]}"; do
    mkdir -p "$tmp/corpus"
    cp -r "corpus/$t" "$tmp/corpus/$t"
    log="$tmp/$t.log"
    echo "== fuzz $t for ${secs} s (seed corpus: $(ls "corpus/$t" | wc -l) files)"
    if cargo +nightly fuzz run "$t" "$tmp/corpus/$t" -- \
        -max_total_time="$secs" -print_final_stats=1 >"$log" 2>&1; then
        grep -E "^#[0-9]+[[:space:]]+DONE|stat::number_of_executed_units|stat::peak_rss_mb" "$log" || true
        echo "ok: $t, no crash"
    else
        tail -n 60 "$log"
        echo "!! $t FAILED: reproducer in fuzz/artifacts/$t/; replay it with"
        echo "!!   cargo +nightly fuzz run $t fuzz/artifacts/$t/<file>   (from fuzz/)"
        failed+=("$t")
    fi
done
if [ ${#failed[@]} -ne 0 ]; then
    echo "!! fuzzing found failures in: ${failed[*]}"
    exit 1
fi
echo "fuzzing: all targets passed"

#!/usr/bin/env bash
# Runs phong's tests where the crate claims to run, and checks that the reference gives the
# bits recorded on x86_64 there (tests/data/determinism.txt):
#
#   1. aarch64-unknown-linux-gnu under qemu-aarch64 (user mode);
#   2. wasm32-wasip1 under wasmtime (the PyPI package; ci/wasi_run.py), without and with simd128;
#   3. thumbv7em-none-eabihf: the ci/m4f firmware in qemu-system-arm (mps2-an386, Cortex-M4F),
#      whose printed bits ci/check_bits.py compares with the table, and which prints the
#      instruction counts of BENCHMARKS.md's "Cortex-M4F (QEMU mps2-an386)" section.
#
# Installs what it needs (Debian packages, the wasmtime package, rustup targets). A target whose
# tools cannot be installed is skipped with a `!!` message, not failed; a test that fails on a
# target fails the script.
#
# The test suites run in the dev profile without debug info: under emulation the optimized
# builds cost more to compile (minutes per target on 2 cores) than the debug ones cost to run.
# proptest keeps the case counts the tests set.
#
#   bash ci/cross.sh                 # every target
#   bash ci/cross.sh aarch64 m4f     # some: aarch64, wasm, m4f
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
start=$(date +%s)
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
    targets=(aarch64 wasm m4f)
fi
want() { [[ " ${targets[*]} " == *" $1 "* ]]; }
export CARGO_PROFILE_DEV_DEBUG=false
# Its own target directories (target/cross, target/cross-simd128, ci/m4f/target): `.ci/run`
# runs this script beside other builds, and cargo locks a target directory while it builds in
# it (the host's build scripts of a cross build live there too).
cross_dir=target/cross
# The test files that run everywhere: the crate's unit tests and every suite but stack.rs (it
# spawns threads, which wasm32-wasip1 has not), par.rs (needs the rayon feature: threads) and
# strategies.rs (its should_panic tests need unwinding; wasm32-wasip1 aborts).
tests=(--lib --test determinism --test batch --test reference --test gl --test lecture
    --test bad_input --test fuzz_corpus --test encode --test cull --test dispatch --test tiles
    --test decode --test specular)

apt_updated=0
# apt_install PACKAGE... : installs the missing ones; false if that fails.
apt_install() {
    local missing=()
    for p in "$@"; do
        dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    command -v apt-get >/dev/null 2>&1 || return 1
    if [ $apt_updated = 0 ]; then
        apt-get update -qq >/dev/null 2>&1 || return 1
        apt_updated=1
    fi
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null 2>&1
}
rust_target() {
    rustup target list --installed 2>/dev/null | grep -qx "$1" || rustup target add "$1"
}
failed=()

if want aarch64; then
    echo "== aarch64-unknown-linux-gnu under qemu-aarch64"
    t0=$(date +%s)
    if apt_install qemu-user gcc-aarch64-linux-gnu libc6-dev-arm64-cross \
        && rust_target aarch64-unknown-linux-gnu; then
        export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER=aarch64-linux-gnu-gcc
        export CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_RUNNER="qemu-aarch64 -L /usr/aarch64-linux-gnu"
        # Optimized a little (opt-level 1, debug assertions and overflow checks still on): the
        # emulated debug build spent 4 of its 6 minutes running batch.rs and tiles.rs.
        # Without tests/batch.rs, the costliest suite to build (every kernel for five lane
        # types): here specular.rs holds every lane type to the bound against the f64 model,
        # gl.rs and determinism.rs the dispatched lanes, and the unit tests each lane type's
        # operations; batch.rs itself runs on the host and on wasm32 with and without simd128.
        aarch64_tests=()
        for t in "${tests[@]}"; do [ "$t" = batch ] && unset 'aarch64_tests[-1]' || aarch64_tests+=("$t"); done
        CARGO_PROFILE_DEV_OPT_LEVEL=1 \
            cargo test --target aarch64-unknown-linux-gnu --target-dir "$cross_dir" \
            "${aarch64_tests[@]}" || failed+=(aarch64)
        echo "(aarch64: $(($(date +%s) - t0)) s)"
    else
        echo "!! aarch64 SKIPPED: could not install qemu-user, gcc-aarch64-linux-gnu," \
            "libc6-dev-arm64-cross or the aarch64-unknown-linux-gnu target"
    fi
fi

if want wasm; then
    echo "== wasm32-wasip1 under wasmtime"
    if ! python3 -c 'import wasmtime' >/dev/null 2>&1; then
        python3 -m pip install --quiet wasmtime >/dev/null 2>&1 \
            || python3 -m pip install --quiet --break-system-packages wasmtime >/dev/null 2>&1 \
            || true
    fi
    if python3 -c 'import wasmtime' >/dev/null 2>&1 && rust_target wasm32-wasip1; then
        export CARGO_TARGET_WASM32_WASIP1_RUNNER="python3 $root/ci/wasi_run.py"
        # 16 MiB of stack (the default is 1 MiB): proptest's strategy trees are deep in debug
        # builds, and a wasm stack overflow shows only as "out of bounds memory access".
        wasm_flags="-C link-arg=-zstack-size=16777216"
        # The runner's exit code is the program's: check that a failure gets through.
        probe=$(mktemp -d)
        printf '(module (import "wasi_snapshot_preview1" "proc_exit" (func $e (param i32)))
            (func (export "_start") (call $e (i32.const 3))) (memory (export "memory") 1))' \
            > "$probe/exit3.wat"
        if python3 - "$probe" <<'EOF'
import sys, wasmtime
d = sys.argv[1]
open(d + "/exit3.wasm", "wb").write(wasmtime.wat2wasm(open(d + "/exit3.wat").read()))
EOF
        then
            set +e
            python3 ci/wasi_run.py "$probe/exit3.wasm"
            rc=$?
            set -e
            if [ $rc != 3 ]; then
                echo "!! ci/wasi_run.py returned $rc for a program that exits with 3"
                failed+=(wasm-runner)
            fi
        fi
        rm -rf "$probe"
        # Panics abort on wasm32 (no unwinding): the first failing test ends its test binary, and
        # libtest would keep the panic message in its capture buffer, so --nocapture shows it.
        for simd in off on; do
            t0=$(date +%s)
            if [ $simd = on ]; then
                echo "-- simd128 on"
                # Its own target directory: the flags differ, so the artifacts do too.
                CARGO_TARGET_WASM32_WASIP1_RUSTFLAGS="$wasm_flags -C target-feature=+simd128" \
                    cargo test --target wasm32-wasip1 --target-dir target/cross-simd128 \
                    "${tests[@]}" -- --nocapture || failed+=(wasm32-simd128)
            else
                echo "-- simd128 off"
                CARGO_TARGET_WASM32_WASIP1_RUSTFLAGS="$wasm_flags" \
                    cargo test --target wasm32-wasip1 --target-dir "$cross_dir" "${tests[@]}" \
                    -- --nocapture || failed+=(wasm32)
            fi
            echo "(wasm32, simd128 $simd: $(($(date +%s) - t0)) s)"
        done
    else
        echo "!! wasm32-wasip1 SKIPPED: could not install the wasmtime Python package" \
            "(pip install wasmtime) or the wasm32-wasip1 target"
    fi
fi

if want m4f; then
    echo "== thumbv7em-none-eabihf: ci/m4f in qemu-system-arm (mps2-an386, Cortex-M4F)"
    t0=$(date +%s)
    if apt_install qemu-system-arm && rust_target thumbv7em-none-eabihf; then
        (cd ci/m4f && cargo build --release)
        elf=ci/m4f/target/thumbv7em-none-eabihf/release/phong-m4f
        out=ci/m4f/target/m4f.out
        # -icount shift=0: one instruction per virtual nanosecond (the firmware's counts).
        if timeout 300 qemu-system-arm -M mps2-an386 -nographic -monitor none \
            -semihosting-config enable=on,target=native -icount shift=0 \
            -kernel "$elf" > "$out" 2>&1 </dev/null; then
            python3 ci/check_bits.py tests/data/determinism.txt "$out" || failed+=(m4f)
            # The cost per light, as the footprint has its budget (ci/nopanic.sh): executed
            # instructions per lane-light on the reference workload, every shininess printed.
            # Targets of issue 22: batch::shade 300, shade_point 500 (BENCHMARKS.md).
            if ! awk -v batch="${M4F_BUDGET_BATCH:-300}" -v point="${M4F_BUDGET_POINT:-500}" '
                /^# \| (batch::shade|shade_point) \|/ {
                    split($0, f, "|"); name = f[2]; gsub(/ /, "", name); v = f[5] + 0
                    limit = (name == "shade_point") ? point : batch
                    seen[name] = 1
                    if (v > limit) { printf "!! %s: %d instructions per lane-light > %d (n = %s)\n", name, v, limit, f[3]; bad = 1 }
                }
                END {
                    if (!seen["batch::shade"] || !seen["shade_point"]) { print "!! no instruction counts in the firmware output"; bad = 1 }
                    if (!bad) printf "ok: per lane-light within budget (batch::shade %d, shade_point %d)\n", batch, point
                    exit bad
                }' "$out"; then
                failed+=(m4f-budget)
            fi
        else
            tail -n 20 "$out"
            echo "!! the firmware failed or timed out"
            failed+=(m4f)
        fi
        echo "(m4f: $(($(date +%s) - t0)) s)"
    else
        echo "!! Cortex-M4F SKIPPED: could not install qemu-system-arm or the" \
            "thumbv7em-none-eabihf target"
    fi
fi

echo "== cross: $(($(date +%s) - start)) s"
if [ ${#failed[@]} -gt 0 ]; then
    echo "!! FAILED on: ${failed[*]}"
    exit 1
fi
echo "ok: ${targets[*]}"

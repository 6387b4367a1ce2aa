#!/usr/bin/env bash
# Link-time check that no public function of phong can reach a panic, on thumbv7em-none-eabihf
# (release, LTO): builds ci/nopanic, whose panic handler calls a symbol defined nowhere, so the
# link fails if any panic survives optimization. Then checks the check (a build with one
# deliberate panic must fail to link; NOPANIC_SKIP_CANARY=1 skips that), and prints the code
# size of `shade_point` and `batch::shade` for the target (skipped if no `nm` is found).
#
#   bash ci/nopanic.sh
set -euo pipefail
cd "$(dirname "$0")/nopanic"
target=thumbv7em-none-eabihf

if ! rustup target list --installed 2>/dev/null | grep -qx "$target"; then
    if ! rustup target add "$target"; then
        echo "!! could not install the $target target: no-panic check SKIPPED"
        exit 0
    fi
fi

echo "== no-panic link check ($target, release, LTO)"
if ! cargo build --release --target "$target"; then
    echo "!! FAILED: a panic is reachable from phong's public API (undefined symbol"
    echo "!! phong_nopanic_a_panic_is_reachable above). To find it, link with the symbol"
    echo "!! defined and look for the callers of core::panicking::* / slice_index_fail:"
    echo "!!   CARGO_PROFILE_RELEASE_DEBUG=line-tables-only CARGO_TARGET_THUMBV7EM_NONE_EABIHF_RUSTFLAGS=\\"
    echo "!!   '-C link-arg=--entry=_start -C link-arg=--defsym=phong_nopanic_a_panic_is_reachable=_start' \\"
    echo "!!   cargo build --release --target $target --target-dir /tmp/nopanic-find"
    echo "!!   llvm-objdump -d -l -C /tmp/nopanic-find/$target/release/phong-nopanic | less"
    exit 1
fi
echo "ok: no panic path"

if [ "${NOPANIC_SKIP_CANARY:-0}" != 1 ]; then
    echo "== canary: one deliberate panic must fail the link"
    if cargo build --release --target "$target" --features canary --target-dir target/canary \
        > target/canary.log 2>&1; then
        echo "!! FAILED: the canary build linked: the check cannot see panics"
        exit 1
    elif grep -q "undefined symbol: phong_nopanic_a_panic_is_reachable" target/canary.log; then
        echo "ok: the canary's panic fails the link"
    else
        cat target/canary.log
        echo "!! FAILED: the canary build failed for another reason"
        exit 1
    fi
fi

echo "== code size ($target, release, LTO): shade_point and batch::shade"
nm=""
for c in arm-none-eabi-nm llvm-nm; do
    if command -v "$c" >/dev/null 2>&1; then nm=$c; break; fi
done
if [ -z "$nm" ]; then
    for c in "$(rustc --print sysroot)"/lib/rustlib/*/bin/llvm-nm; do
        if [ -x "$c" ]; then nm=$c; break; fi
    done
fi
if [ -z "$nm" ]; then
    echo "(no arm-none-eabi-nm or llvm-nm found: size report skipped;"
    echo " apt-get install binutils-arm-none-eabi, or rustup component add llvm-tools)"
    exit 0
fi
report() { # $1: features, $2: what
    echo "-- $2"
    if ! cargo build --release --target "$target" --features "$1" --target-dir target/size; then
        echo "!! the size build failed: size report skipped"
        return 0
    fi
    bin=target/size/$target/release/phong-nopanic
    # Legacy-mangled names demangle to `phong::batch::all_lights::h<hash>`: sum by function.
    { "$nm" -C -t d --size-sort -S "$bin" 2>/dev/null | awk '
        $3 ~ /^[tT]$/ {
            name = $4; for (i = 5; i <= NF; i++) name = name " " $i
            sub(/::h[0-9a-f]+$/, "", name)
            if (name ~ /^(<)?phong::/) { size[name] += $2 + 0; count[name]++ }
        }
        END {
            for (n in size) {
                printf "%8d bytes  %s%s\n", size[n], n, (count[n] > 1 ? "  (" count[n] " instances)" : "")
                if (n ~ /^phong::batch::/) batch += size[n]
                if (n ~ /^phong::shade::/) point += size[n]
            }
            printf "%8d bytes  total phong::batch (batch::shade with its kernels)\n", batch
            printf "%8d bytes  total phong::shade (shade_point)\n", point
        }' | sort -n; } || echo "(the size report failed; the no-panic check passed)"
}
report size "default features"
report size,compact "phong's feature compact (the general kernel only)"

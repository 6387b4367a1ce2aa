#!/usr/bin/env bash
# Link-time check that no public function of phong can reach a panic, on thumbv7em-none-eabihf,
# at every opt-level an embedded user picks (2, 3, "s", "z"), with and without LTO: builds
# ci/nopanic, whose panic handler calls a symbol defined nowhere, so the link fails if any panic
# survives optimization. Then checks the check (a build with one deliberate panic must fail to
# link; NOPANIC_SKIP_CANARY=1 skips that), and prints the footprint table: `.text` of a program
# calling `shade_point` alone and of one calling the whole API, at opt-levels 3 and "z" (LTO).
#
#   bash ci/nopanic.sh            # NOPANIC_LEVELS="z 3" to check fewer opt-levels
set -euo pipefail
cd "$(dirname "$0")/nopanic"
target=thumbv7em-none-eabihf

if ! rustup target list --installed 2>/dev/null | grep -qx "$target"; then
    if ! rustup target add "$target"; then
        echo "!! could not install the $target target: no-panic check SKIPPED"
        exit 0
    fi
fi

# $1 opt-level, $2 lto (true/false), rest: cargo arguments. Profile from the environment, so
# the check sees the code a user's own profile gets; one target directory per profile.
build() {
    local o=$1 l=$2
    shift 2
    CARGO_PROFILE_RELEASE_OPT_LEVEL=$o CARGO_PROFILE_RELEASE_LTO=$l \
        cargo build -q --release --target "$target" --target-dir "target/o$o-lto$l" "$@"
}

failed=0
mkdir -p target
for o in ${NOPANIC_LEVELS:-2 3 s z}; do
    for l in true false; do
        log="target/nopanic-o$o-lto$l.log"
        built=0
        build "$o" "$l" > "$log" 2>&1 || built=$?
        cat "$log"
        if [ "$built" = 0 ]; then
            echo "ok: no panic path (opt-level $o, lto $l)"
        elif ! grep -q "undefined symbol: phong_nopanic_a_panic_is_reachable" "$log"; then
            # Not the check's own failure (a compile error, a killed build): say so, not "a
            # panic is reachable".
            failed=1
            echo "!! FAILED: the build at opt-level $o, lto $l failed for another reason (above)"
        else
            failed=1
            echo "!! FAILED: a panic is reachable from phong's public API at opt-level $o, lto $l"
            echo "!! (undefined symbol phong_nopanic_a_panic_is_reachable above). To find it, link"
            echo "!! with the symbol defined and look for the callers of core::panicking::*:"
            echo "!!   CARGO_PROFILE_RELEASE_OPT_LEVEL=$o CARGO_PROFILE_RELEASE_LTO=$l CARGO_PROFILE_RELEASE_DEBUG=line-tables-only \\"
            echo "!!   CARGO_TARGET_THUMBV7EM_NONE_EABIHF_RUSTFLAGS='-C link-arg=--entry=_start -C link-arg=--defsym=phong_nopanic_a_panic_is_reachable=_start' \\"
            echo "!!   cargo build --release --target $target --target-dir /tmp/nopanic-find"
            echo "!!   llvm-objdump -d -l -C /tmp/nopanic-find/$target/release/phong-nopanic | less"
        fi
    done
done
[ "$failed" = 0 ] || exit 1

if [ "${NOPANIC_SKIP_CANARY:-0}" != 1 ]; then
    echo "== canary: one deliberate panic must fail the link"
    if build 3 true --features canary > target/canary.log 2>&1; then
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

echo "== footprint ($target, LTO, codegen-units 1, panic abort): .text in bytes"
text_of() { # the .text size of an ELF, or "?"
    if command -v size >/dev/null 2>&1; then
        size -A "$1" | awk '$1 == ".text" { print $2 }'
    elif command -v llvm-size >/dev/null 2>&1; then
        llvm-size -A "$1" | awk '$1 == ".text" { print $2 }'
    else
        echo "?"
    fi
}
printf '| program | opt-level 3 | opt-level "z" |\n| --- | ---: | ---: |\n'
over=0
for prog in size-point size-api; do
    row=""
    for o in 3 z; do
        if build "$o" true --features "$prog" > /dev/null 2>&1; then
            t=$(text_of "target/o$o-ltotrue/$target/release/phong-nopanic")
        else
            t="build failed"
        fi
        row="$row | $t"
        if [ "$o" = z ]; then
            # Budgets moved three times since 8 KiB and 32 KiB, each for what the bytes buy
            # (BENCHMARKS.md): issue 20's color material modes and GL's clamp of the lit color
            # are in every `shade_point` (+288 B), issue 22's per-group skips, `vsqrt.f32` and
            # exponent floors without `powf` (+408 B) cut the Cortex-M4F's instructions per
            # lane-light from 828 to 464. Together at opt-level "z": 8,798 and 34,338 B. Then
            # `batch::shade` on `lanes::Single` (the SIMD lanes' `pow`, not `libm::powf`: 330 to
            # 257 instructions per lane-light at n = 32) took the whole API to 35,818 B.
            case $prog in size-point) limit=8960 ;; *) limit=36864 ;; esac
            case $t in
                ''|*[!0-9]*) ;;
                *) if [ "$t" -gt "$limit" ]; then over=1; echo "!! $prog at opt-level z: $t B > $limit B"; fi ;;
            esac
        fi
    done
    case $prog in
        size-point) what='`shade_point` alone, lights of every kind (with the attenuation constructors, `reflect`, `half_vector`)' ;;
        *) what='the whole API (`shade_point`, `batch::shade`, `transform_normals`, `NormalMatrix`, the attenuation constructors and factor, `reflect`, `half_vector`)' ;;
    esac
    echo "| $what$row |"
done
echo "(budgets at opt-level \"z\": shade_point alone 8.75 KiB = 8960 B, the whole API 36 KiB = 36864 B)"
if [ "$over" = 1 ]; then
    echo "!! FAILED: a footprint is over its budget"
    exit 1
fi

#!/usr/bin/env bash
# The dispatched kernels are whole: every `#[target_feature]` compilation of a kernel
# (`lanes::run::avx512_body`, `avx2_body`, one per kernel) inlines all it runs, so no call
# leaves it but `memcpy`/`memset`.
#
# Why: a closure (or a generic helper LLVM declines to inline) is compiled without the kernel's
# instruction set. Called from the kernel, each lane operation inside it becomes a function
# call on spilled registers. The AVX2 kernels once made 372 such calls (`Neg`, `flush_weight`,
# the exponent split: 429 against 582 M lane-lights/s once they were macros), and a
# `[&[f32]; 3].map(closure)` made `encode::xrgb8888` 24x slower. Tests cannot see it (the bits
# are right); the disassembly can.
#
# Reads the optimized bench binaries that `cargo bench --no-run` left in target/release/deps
# (or in $DEPS), and the optimized `dispatch` test binary (`cargo test --release --test
# dispatch`), which runs every dispatched entry point at every level (shade_with,
# shade_split_with, tiles::shade_with, transform_normals_with, the encoders' `_at` forms), so
# every kind of body is compiled into it, including those no bench builds. A call through a
# register counts too, unless the register was loaded from the GOT entry of `memcpy`,
# `memset` or `memmove` in the same kernel (or of an allowed helper; directly or by a copy of
# the register that was); so does a call through a
# GOT slot itself (`call *0x...(%rip)`), named by the slot's relocation. And no kernel holds
# SSE4a's `insertq`/`extrq` (below).
#
#   bash ci/inlined.sh
#   BINARIES=dispatch DEPS=target/native/release/deps bash ci/inlined.sh   # one binary
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "$(uname -m)" != x86_64 ]; then
    echo "ok: not x86_64 (no dispatched kernels)"
    exit 0
fi
if ! command -v objdump >/dev/null 2>&1; then
    if command -v apt-get >/dev/null 2>&1; then
        apt-get update -qq >/dev/null 2>&1 || true
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq binutils >/dev/null 2>&1 || true
    fi
fi
command -v objdump >/dev/null 2>&1 || { echo "FAIL: objdump (binutils) is needed" >&2; exit 1; }

# Scalar helpers a kernel may call out of line: they touch no lanes, and run once per chunk of
# lights, not per lane group.
ALLOWED=(
    "<phong::model::prepare::LightPlan::new>"  # blocked_body: a chunk of 16 lights prepared
)

status=0
for bench in ${BINARIES:-shade tiles encode dispatch}; do
    bin=$(ls -t "${DEPS:-target/release/deps}"/"$bench"-* 2>/dev/null | grep -v '\.d$' | head -1 || true)
    if [ -z "$bin" ]; then
        echo "FAIL: no optimized binary for $bench (run cargo bench --no-run and cargo test --release --test dispatch first)" >&2
        status=1
        continue
    fi
    # Call targets inside the kernels' bodies, but the C library's memory functions and the
    # allowed scalar helpers ($ALLOWED). A call through a register is followed to the load of
    # that register from the GOT (`mov ...(%rip),%reg  # ADDR`), whose slot the dynamic
    # relocations resolve: a symbol (GLOB_DAT) or an address in the binary (RELATIVE), named by
    # the symbol table.
    kernels=$(mktemp)
    got=$(mktemp)
    { objdump -R "$bin" | awk '$2 ~ /GLOB_DAT|JUMP_SLOT/ { print "got", $1, $3 }
                               $2 ~ /RELATIVE/ { t = $3; sub(/.*\+0x/, "", t); print "got", $1, "@" t }'
      nm -C "$bin" | awk '$2 ~ /^[tTwW]$/ { a = $1; $1 = ""; $2 = ""; sub(/^  /, ""); print "sym", a, $0 }'
    } >"$got"
    dis=$(mktemp)
    objdump -d --no-show-raw-insn -C "$bin" >"$dis"
    report=$(awk -v counts="$kernels" -v table="$got" '
        function hex(h) { sub(/^0+/, "", h); return h == "" ? "0" : h }
        BEGIN {
            while ((getline line < table) > 0) {
                split(line, f, " ")
                if (f[1] == "got") slot[hex(f[2])] = f[3]
                else { name = line; sub(/^sym [0-9a-f]+ /, "", name); sym[hex(f[2])] = name }
            }
        }
        function resolve(a,   t) {
            t = slot[hex(a)]
            if (t ~ /^@/) { t = sym[hex(substr(t, 2))]; }
            return t == "" ? "an unknown slot " a : t
        }
        /^[0-9a-f]+ <.*phong::lanes::run::(avx512|avx2)_body/ { k = $0; n++; delete loaded; next }
        /^[0-9a-f]+ </ { k = ""; next }
        k != "" && /\tmov[a-z]*[ \t]+0x[0-9a-f]+\(%rip\),%[a-z0-9]+[ \t]+#/ {
            reg = $0; sub(/.*\(%rip\),/, "", reg); sub(/[ \t].*/, "", reg)
            a = $0; sub(/.*#[ \t]*/, "", a); sub(/[ \t].*/, "", a)
            loaded[reg] = resolve(a)
        }
        # A register copied to another (`mov %r15,%rbx`, then `call *%rbx`): the copy holds
        # what the first was loaded with.
        k != "" && /\tmov[ \t]+%[a-z0-9]+,%[a-z0-9]+[ \t]*$/ {
            pair = $0; sub(/.*\tmov[ \t]+%/, "", pair); sub(/[ \t]+$/, "", pair)
            split(pair, rr, ",%")
            if (("%" rr[1]) in loaded) loaded["%" rr[2]] = loaded["%" rr[1]]
            else delete loaded["%" rr[2]]
        }
        k != "" && /\tcall/ {
            target = $0; sub(/.*\tcall[a-z]*[ \t]*/, "", target)
            if (target ~ /^\*%/) {
                reg = substr(target, 2); sub(/[ \t].*/, "", reg)
                target = "*" reg " -> <" (reg in loaded ? loaded[reg] : "an unknown register") ">"
            } else if (target ~ /^\*0x[0-9a-f]+\(%rip\)[ \t]+#/) {
                # A call through the GOT slot itself (`call *0x...(%rip)  # ADDR`).
                a = target; sub(/.*#[ \t]*/, "", a); sub(/[ \t].*/, "", a)
                target = "*" a " -> <" resolve(a) ">"
            }
            print k " -> " target
        }
        END { print n > counts }
    ' "$dis" | grep -v -e '<\(mem\(cpy\|set\|move\)\)[@>]' | grep -v -F -f <(printf '%s\n' "${ALLOWED[@]}") || true)
    rm -f "$got"
    n=$(cat "$kernels"); rm -f "$kernels"
    if [ "${n:-0}" -eq 0 ]; then
        echo "FAIL: $bench: no dispatched kernel found (avx512_body / avx2_body): the check sees nothing" >&2
        status=1
    elif [ -n "$report" ]; then
        echo "FAIL: $bench: the dispatched kernels call out of line:" >&2
        echo "$report" | sed 's/^[0-9a-f]* <\(.*\)>:/\1/' | sort | uniq -c | sort -rn | head -20 >&2
        status=1
    else
        echo "ok: $bench: $n kernels, no call leaves a dispatched kernel"
    fi
    # SSE4a's `insertq`/`extrq`, which LLVM picks where the build's target CPU has them
    # (`-C target-cpu=native` on AMD) and Zen runs slowly: packing byte codes with them made a
    # native build's `encode::xrgb8888` 2.8x slower than the default build's. None in a kernel.
    sse4a=$(awk '
        /^[0-9a-f]+ <.*phong::lanes::run::(avx512|avx2)_body/ { k = 1; next }
        /^[0-9a-f]+ </ { k = 0 }
        k && /\t(insertq|extrq)[ \t]/ { c++ }
        END { print c + 0 }' "$dis")
    rm -f "$dis"
    if [ "$sse4a" -gt 0 ]; then
        echo "FAIL: $bench: $sse4a SSE4a insertq/extrq in the dispatched kernels (slow on Zen)" >&2
        status=1
    fi
done
exit $status

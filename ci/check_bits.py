#!/usr/bin/env python3
"""Compares the lines a target printed (ci/m4f's firmware) with the host's determinism table.

    python3 ci/check_bits.py tests/data/determinism.txt firmware-output.txt

- every line of the table must be printed, with the same bits (a NaN matches any NaN: IEEE
  leaves the sign and payload of a NaN result to the hardware, and x86 and ARM differ);
- `tbatch K` (batch::transform_normals) must equal the table's `transform K` bits exactly;
- `batch K` (batch::shade) must equal the table's `shade K` bits, or, since its lanes
  (`lanes::Single` on a target without SIMD) evaluate `pow` as the SIMD lanes do (squaring or
  the polynomial, not `libm::powf`), lie within 2^-16 of the value: no looser than the documented
  2^-16 * S, since the cases' colors are non-negative, so that the value is at most S
  (tests/determinism.rs checks that on the host).

Lines starting with `#` are printed, not compared. Exit status 1 on any difference.
"""
import math
import struct
import sys


def parse(path):
    table = {}
    comments = []
    with open(path, encoding="utf-8", errors="replace") as f:
        for line in f:
            line = line.rstrip("\n")
            if not line:
                continue
            if line.startswith("#"):
                comments.append(line)
                continue
            words = line.split(" ")
            first = next(
                (i for i, w in enumerate(words) if len(w) == 8 and all(c in "0123456789abcdef" for c in w)),
                None,
            )
            if first is None:
                continue  # not a table line (QEMU's own messages)
            table[" ".join(words[:first])] = [int(w, 16) for w in words[first:]]
    return table, comments


def f32(bits):
    return struct.unpack("<f", struct.pack("<I", bits))[0]


def same(a, b):
    fa, fb = f32(a), f32(b)
    return a == b or (math.isnan(fa) and math.isnan(fb))


def main():
    want, _ = parse(sys.argv[1])
    got, comments = parse(sys.argv[2])
    for c in comments:
        print(c)
    bad = []
    exact = 0
    for key, w in want.items():
        g = got.get(key)
        if g is None:
            bad.append(f"{key}: missing")
        elif len(g) != len(w) or not all(same(x, y) for x, y in zip(g, w)):
            bad.append(f"{key}: {' '.join(f'{x:08x}' for x in g)} (table: {' '.join(f'{x:08x}' for x in w)})")
        else:
            exact += 1
    tb = bexact = bbound = 0
    for key, g in got.items():
        kind, _, rest = key.partition(" ")
        if kind == "tbatch":
            w = want.get("transform " + rest)
            if w is None or len(g) != len(w) or not all(same(x, y) for x, y in zip(g, w)):
                bad.append(f"{key}: batch::transform_normals differs from NormalMatrix::transform")
            tb += 1
        elif kind == "batch":
            w = want.get("shade " + rest)
            if w is None or len(w) != len(g):
                bad.append(f"{key}: no shade line in the table")
            elif all(same(x, y) for x, y in zip(g, w)):
                bexact += 1
            elif all(abs(f32(x) - f32(y)) <= abs(f32(y)) * 2.0**-16 for x, y in zip(g, w)):
                bbound += 1
            else:
                bad.append(f"{key}: batch::shade beyond 2^-16 S of shade_point")
    print(f"reference: {exact} of {len(want)} table lines bit-identical")
    print(f"batch::transform_normals: {tb} lines checked (bit-identical required)")
    print(f"batch::shade: {bexact} lines bit-identical to shade_point, {bbound} within 2^-16 S")
    if tb == 0 or bexact + bbound == 0:
        bad.append("no batch lines printed")
    for b in bad[:20]:
        print("!! " + b)
    if bad:
        print(f"!! {len(bad)} differences")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

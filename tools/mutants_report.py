#!/usr/bin/env python3
"""What `cargo mutants` found, over one run or several (ARCHITECTURE.md, "Checks").

    python3 tools/mutants_report.py [--list FILE] DIR [DIR ...]

Each DIR is a `mutants.out` directory (or one holding it), oldest first: a later run's verdict
on a mutant replaces an earlier one's (`--iterate` runs retest what was missed). Prints the
verdicts per file (caught, missed, timeout, unviable), the share of the viable mutants caught
(a timeout counts as caught: the tests did not pass), and every missed mutant that
`mutants-equivalent.txt` does not explain. Exits 1 if there is one.

With `--list FILE` (the output of `cargo mutants --list` on the tree being judged), only the
mutants of that tree count: a verdict on a mutant the tree no longer has (its code changed or
moved since that run) is dropped, and every mutant of the tree without a verdict is counted
as untested.
"""

import collections
import pathlib
import sys

VERDICTS = ("caught", "timeout", "unviable", "missed")


def out_dir(arg):
    d = pathlib.Path(arg)
    return d / "mutants.out" if (d / "mutants.out").is_dir() else d


def lines(path):
    if not path.exists():
        return []
    return [l.strip() for l in path.read_text().splitlines() if l.strip()]


def verdicts(dirs):
    """The latest verdict on each mutant, by its name."""
    seen = {}
    for d in dirs:
        d = out_dir(d)
        # `previously_caught.txt` (an `--iterate` run's carried list) holds caught and unviable
        # mutants alike; an earlier run's own files, when given, say which.
        for name in lines(d / "previously_caught.txt"):
            seen.setdefault(name, "caught")
        for verdict in VERDICTS:
            for name in lines(d / f"{verdict}.txt"):
                seen[name] = verdict
    return seen


def equivalents(path):
    """The mutants `mutants-equivalent.txt` explains: its lines that name one (they start with
    `src/`; the name ends where a run of three spaces begins its note)."""
    names = set()
    for line in path.read_text().splitlines():
        if line.startswith("src/"):
            names.add(line.split("   ")[0].strip())
    return names


def main():
    args = sys.argv[1:]
    current = None
    if len(args) >= 2 and args[0] == "--list":
        current = set(lines(pathlib.Path(args[1])))
        args = args[2:]
    if not args:
        sys.exit(__doc__)
    seen = verdicts(args)
    if current is not None:
        stale = [n for n in seen if n not in current]
        seen = {n: v for n, v in seen.items() if n in current}
        untested = sorted(current - seen.keys())
        print(f"{len(stale)} verdicts on mutants the tree no longer has, dropped; "
              f"{len(untested)} of its {len(current)} mutants untested")
        for n in untested:
            print(f"untested: {n}")
    root = pathlib.Path(__file__).resolve().parent.parent
    explained = equivalents(root / "mutants-equivalent.txt")
    per_file = collections.defaultdict(collections.Counter)
    for name, verdict in seen.items():
        per_file[name.split(":")[0]][verdict] += 1
    total = collections.Counter()
    print(f"{'file':32} " + " ".join(f"{v:>8}" for v in VERDICTS))
    for f in sorted(per_file):
        c = per_file[f]
        total += c
        print(f"{f:32} " + " ".join(f"{c[v]:>8}" for v in VERDICTS))
    print(f"{'all':32} " + " ".join(f"{total[v]:>8}" for v in VERDICTS))
    viable = total["caught"] + total["timeout"] + total["missed"]
    missed = sorted(n for n, v in seen.items() if v == "missed")
    unexplained = [n for n in missed if n not in explained]
    equivalent = len(missed) - len(unexplained)
    if viable:
        print(
            f"{len(seen)} mutants, {viable} viable: {viable - len(missed)} caught or timed out "
            f"({100.0 * (viable - len(missed)) / viable:.1f}%), {equivalent} missed and "
            f"explained in mutants-equivalent.txt, {len(unexplained)} missed and not"
        )
    for n in unexplained:
        print(f"not explained: {n}")
    sys.exit(1 if unexplained else 0)


if __name__ == "__main__":
    main()

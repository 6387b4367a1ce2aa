#!/usr/bin/env python3
"""Runs a wasm32-wasip1 program under wasmtime (the `wasmtime` PyPI package, which embeds the
runtime): cargo's CARGO_TARGET_WASM32_WASIP1_RUNNER for ci/cross.sh.

    python3 ci/wasi_run.py program.wasm [args...]

The program gets the arguments, the environment, stdout and stderr, and the crate directory
(this script's parent's parent) preopened at its own absolute path, so the paths that
`env!("CARGO_MANIFEST_DIR")` builds in (tests/data, fuzz/corpus) resolve; its working directory
is `/` in WASI terms, so a relative path does not resolve (libstd has no cwd on WASI). The exit
code is the program's: `exit(n)` gives n, a trap (a Rust panic aborts with `unreachable`) gives
134, and a runner failure gives 125.
"""
import os
import sys


def main() -> int:
    if len(sys.argv) < 2:
        print("usage: wasi_run.py program.wasm [args...]", file=sys.stderr)
        return 125
    try:
        import wasmtime
    except ImportError:
        print("!! the wasmtime Python package is missing (pip install wasmtime)", file=sys.stderr)
        return 125
    program = sys.argv[1]
    crate = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    engine = wasmtime.Engine()
    store = wasmtime.Store(engine)
    linker = wasmtime.Linker(engine)
    linker.define_wasi()
    wasi = wasmtime.WasiConfig()
    wasi.argv = [os.path.basename(program)] + sys.argv[2:]
    wasi.env = [(k, v) for k, v in os.environ.items()]
    wasi.inherit_stdin()
    wasi.inherit_stdout()
    wasi.inherit_stderr()
    wasi.preopen_dir(crate, crate)
    store.set_wasi(wasi)
    module = wasmtime.Module.from_file(engine, program)
    instance = linker.instantiate(store, module)
    start = instance.exports(store)["_start"]
    try:
        start(store)
    except wasmtime.ExitTrap as e:
        return e.code
    except wasmtime.Trap as e:
        print(f"wasi_run.py: the program trapped: {e}", file=sys.stderr)
        return 134
    except wasmtime.WasmtimeError as e:
        print(f"wasi_run.py: {e}", file=sys.stderr)
        return 134
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Runs one fuzz harness of this folder with atheris (docs/fuzzing.md).

    python fuzz/run.py NAME [libFuzzer flags, e.g. -max_total_time=300 -runs=2000]

NAME is a module here (urdf, toml_config, arrays) with TestOneInput(data)
and seeds(). The corpus is $MOBMAN_FUZZ_DIR/NAME/corpus (default
build/fuzz), seeded from the shipped files on every start and grown by the
run; a finding is written to $MOBMAN_FUZZ_DIR/NAME/ as crash-<sha1> (or
timeout-<sha1>, oom-<sha1>), and `python fuzz/run.py NAME FILE` reruns it.
mobman's Python code is instrumented for coverage; the C++ extension is not
(its crashes are still caught, as signals).
"""
from __future__ import annotations

import hashlib
import importlib
import os
import sys

import atheris

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


OUT = os.environ.get("MOBMAN_FUZZ_DIR") or os.path.join(ROOT, "build", "fuzz")


def _corpus(name: str, seeds: list[bytes]) -> str:
    out = os.path.join(OUT, name, "corpus")
    os.makedirs(out, exist_ok=True)
    for s in seeds:
        with open(os.path.join(out, "seed-" + hashlib.sha1(s).hexdigest()), "wb") as f:
            f.write(s)
    return out


def main() -> None:
    name, flags = sys.argv[1], sys.argv[2:]
    sys.path.insert(0, HERE)
    with atheris.instrument_imports(include=["mobman", "oracle", name]):
        harness = importlib.import_module(name)
    rerun = [f for f in flags if os.path.isfile(f)]
    inputs = [] if rerun else [_corpus(name, harness.seeds())]
    artifacts = os.path.join(OUT, name) + os.sep
    atheris.Setup([sys.argv[0], f"-artifact_prefix={artifacts}", *flags, *inputs], harness.TestOneInput)
    atheris.Fuzz()


if __name__ == "__main__":
    main()

"""Throughput of mobman sweep's executors (bench/RESULTS.md, "mobman sweep"): one study, each executor, the
samples per second, the per-sample overhead against the simulation time, and the scaling efficiency.

    .venv/bin/python bench/sweep_bench.py [STUDY] [--samples N]

Every executor runs the same samples (the same table, tests/python/test_sweep.py); the wall time counts from the
first submission to the last row written, including the executor's start (pool processes, LocalCluster)."""
from __future__ import annotations

import argparse
import platform
import tempfile
import time
from pathlib import Path

import numpy as np

from mobman import sweep


def measure(study, kind: str, workers: int) -> dict:
    with tempfile.TemporaryDirectory() as out:
        start = time.perf_counter()
        outcome = sweep.run(study, Path(out), executor=kind, workers=workers, figures_too=False)
        wall = time.perf_counter() - start
    per_sample = outcome.table.column("wall_time_s").to_numpy()  # inside the worker: the run itself
    runs = outcome.table.num_rows
    return {"executor": f"{kind} x{workers}", "workers": workers, "runs": runs, "wall_s": wall,
            "samples_per_s": runs / wall, "sample_s": float(np.mean(per_sample)),
            # the busy time the workers had beyond the runs themselves, per sample
            "overhead_ms": 1e3 * (wall * workers - per_sample.sum()) / runs}


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("study", nargs="?", default="mrac-robustness")
    parser.add_argument("--samples", type=int, default=24)
    args = parser.parse_args()
    study = sweep.load(args.study, args.samples)
    rows = [measure(study, "serial", 1), measure(study, "local", 1), measure(study, "local", 2),
            measure(study, "dask-local", 2)]
    one = rows[1]["samples_per_s"]
    print(f"{args.study}, {study.runs} samples; {platform.processor() or platform.machine()}, "
          f"{sweep.executors.default_workers()} cores")
    print(f"| executor | samples | wall s | samples/s | mean run s | overhead ms/sample | efficiency |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        eff = r["samples_per_s"] / (one * r["workers"])
        print(f"| {r['executor']} | {r['runs']} | {r['wall_s']:.2f} | {r['samples_per_s']:.2f} | {r['sample_s']:.3f} | "
              f"{r['overhead_ms']:.0f} | {eff:.2f} |")


if __name__ == "__main__":
    main()

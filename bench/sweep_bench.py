"""Throughput of mobman sweep's executors (bench/RESULTS.md, "mobman sweep"): one study on each executor, with
N and 2N draws.

Wall clock (what other work on the machine slows down): samples per second of the 2N run, from the first
submission to the last row, the executor's start included; scaling efficiency = rate / (workers x the rate of
one local process). CPU time (what it does not change): the mean CPU time of a run, measured inside the worker,
and the executor's CPU beyond the runs -- this process's and its child processes' (the workers, reaped when the
executor closes) minus the runs' -- split by the two sizes into a start-up (the intercept: worker processes,
imports, the LocalCluster) and a steady overhead per sample (the slope).

    .venv/bin/python bench/sweep_bench.py [STUDY] [--samples N]

Every executor runs the same samples (the same table: tests/python/test_sweep.py)."""
from __future__ import annotations

import argparse
import dataclasses
import os
import platform
import resource
import tempfile
import time
from pathlib import Path

import numpy as np

from mobman import sweep


def _children_cpu() -> float:
    u = resource.getrusage(resource.RUSAGE_CHILDREN)
    return u.ru_utime + u.ru_stime


def _one(study, kind: str, workers: int) -> dict:
    with tempfile.TemporaryDirectory() as out:
        cpu0, children0, start = time.process_time(), _children_cpu(), time.perf_counter()
        t = sweep.run(study, Path(out), executor=kind, workers=workers, figures_too=False).table
        wall = time.perf_counter() - start
        cpu = time.process_time() - cpu0 + _children_cpu() - children0
    run_cpu = t.column("cpu_time_s").to_numpy()
    return {"n": t.num_rows, "wall": wall, "cpu": cpu, "run_cpu": run_cpu.sum(),
            "run_wall": float(np.mean(t.column("wall_time_s").to_numpy()))}


def measure(study, kind: str, workers: int) -> dict:
    a, b = _one(study, kind, workers), _one(dataclasses.replace(study, samples=2 * study.samples), kind, workers)
    extra = ((b["cpu"] - b["run_cpu"]) - (a["cpu"] - a["run_cpu"])) / (b["n"] - a["n"])  # per sample
    return {"executor": f"{kind} x{workers}", "workers": workers, "runs": b["n"], "wall_s": b["wall"],
            "rate": b["n"] / b["wall"], "run_wall_s": b["run_wall"], "run_cpu_s": b["run_cpu"] / b["n"],
            "overhead_cpu_ms": 1e3 * extra, "startup_cpu_s": (a["cpu"] - a["run_cpu"]) - a["n"] * extra,
            "cpu_efficiency": b["run_cpu"] / b["cpu"]}


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("study", nargs="?", default="mrac-robustness")
    parser.add_argument("--samples", type=int, default=24)
    args = parser.parse_args()
    study = sweep.load(args.study, args.samples)
    load0 = os.getloadavg()[0]
    rows = [measure(study, kind, workers) for kind, workers in
            (("serial", 1), ("local", 1), ("local", 2), ("dask-local", 2))]
    one = rows[1]["rate"]
    print(f"{args.study}: {study.runs} and {2 * study.runs} samples; {platform.machine()}, {sweep.executors.default_workers()} cores, "
          f"load average {load0:.1f} before, {os.getloadavg()[0]:.1f} after")
    print("| executor | wall s (2N) | samples/s | efficiency | run wall s | run CPU s | start-up CPU s | "
          "overhead CPU ms/sample | CPU in runs |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['executor']} | {r['wall_s']:.1f} | {r['rate']:.2f} | {r['rate'] / (one * r['workers']):.2f} | "
              f"{r['run_wall_s']:.3f} | {r['run_cpu_s']:.3f} | {r['startup_cpu_s']:.2f} | {r['overhead_cpu_ms']:.1f} | "
              f"{100 * r['cpu_efficiency']:.0f} % |")


if __name__ == "__main__":
    main()

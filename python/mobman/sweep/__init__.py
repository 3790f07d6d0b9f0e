"""Monte Carlo robustness studies: `mobman sweep STUDY.toml` (docs/sweeps.md).

A study file (sweep/study.py) names a scenario, its mode, distributions over its configuration keys, the number
of samples, a master seed and thresholds on its metrics. Each sample is the scenario's run without figures
(scenarios.simulate) with its drawn values; the values come from numpy's SeedSequence.spawn (sweep/samples.py), so
a sample's result does not depend on where or in which order it runs. The samples run on an executor
(sweep/executors.py: serial, a local process pool -- the default --, or Dask), their rows stream into Parquet
(sweep/store.py), and a rerun into the same directory resumes. At the end: the summary (sweep/report.py) and the
figures (sweep/figures.py).
"""
from __future__ import annotations

import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import pyarrow as pa

from mobman.sweep import figures, report
from mobman.sweep.executors import KINDS, check, default_workers, imap_unordered, open_executor
from mobman.sweep.samples import Task, row, run_sample, tasks
from mobman.sweep.store import TABLE, Store
from mobman.sweep.study import Study, is_timing, load, shipped

__all__ = ["KINDS", "Outcome", "Study", "SweepIncomplete", "is_timing", "load", "run", "shipped"]


class SweepIncomplete(RuntimeError):
    """Some samples did not run because the executor failed (not the samples): a rerun resumes them."""


@dataclass
class Outcome:
    study: Study
    table: pa.Table
    summary: str
    figures: list[Path] = field(default_factory=list)
    ran: int = 0             # samples run by this call (the others were in OUT already)
    wall_time_s: float = 0.0


def run(study: Study | str | os.PathLike, out: str | os.PathLike, *, executor: str = "local",
        workers: int | None = None, scheduler: str | None = None, samples: int | None = None,
        progress: bool = False, figures_too: bool = True, on_row=None, pool=None) -> Outcome:
    """Runs the study's samples that OUT does not hold yet, then writes OUT/samples.parquet, OUT/summary.txt
    and the figures. `executor`: one of KINDS ("dask" with `scheduler`); or `pool`: any
    concurrent.futures.Executor (e.g. a Dask client's get_executor()). on_row(row) is called as each finishes."""
    if pool is None:
        check(executor if not scheduler else "dask", workers, scheduler)
    study = study if isinstance(study, Study) else load(study, samples)
    store = Store(out, study)
    done = store.done()
    todo = [t for t in tasks(study) if t.sample_id not in done]
    start = time.perf_counter()
    lost = _run_tasks(study, store, todo, executor, workers, scheduler, progress, on_row, pool)
    wall = time.perf_counter() - start
    if lost:
        first = lost[0]
        raise SweepIncomplete(f"{len(lost)} of {len(todo)} samples did not run (the executor failed: "
                              f"{type(first).__name__}: {first}); the others are in {out}: rerun the same command "
                              "to resume")
    table = store.finish()
    text = report.summary(table, study)
    out = Path(out)
    (out / "summary.txt").write_text(text + "\n\nevery metric:\n" + report.all_quantiles(table, study) + "\n")
    paths = _figures(table, study, out) if figures_too and table.num_rows else []
    return Outcome(study, table, text, paths, len(todo), wall)


def _run_tasks(study, store, todo, executor, workers, scheduler, progress, on_row, pool) -> list[BaseException]:
    """Runs `todo`, each row into the store as it finishes; the executor's own failures (not the samples')."""
    lost: list[BaseException] = []
    bar = _bar(len(todo), progress)
    failed = 0
    try:
        with _executor(executor, workers, scheduler, pool) as ex:
            window = max(64, 8 * (workers or default_workers()))
            for task, result, error in imap_unordered(ex, run_sample, todo, window):
                if error is not None:
                    lost.append(error)
                    continue
                r = row(study, task, result)
                store.add(r)
                failed += r["status"] != "ok"
                if bar is not None:
                    bar.set_postfix(failed=failed, refresh=False)
                    bar.update()
                if on_row is not None:
                    on_row(r)
    finally:
        store.flush()
        if bar is not None:
            bar.close()
    return lost


def _executor(kind, workers, scheduler, pool):
    from contextlib import nullcontext
    if pool is not None:
        return nullcontext(pool)
    return open_executor(kind if not scheduler else "dask", workers, scheduler)


def _bar(total: int, progress: bool):
    if not progress:
        return None
    from tqdm import tqdm
    return tqdm(total=total, unit="sample", file=sys.stderr, dynamic_ncols=True, desc="mobman sweep")


def _figures(table, study: Study, out: Path) -> list[Path]:
    paths = [figures.histograms(table, study, out / "histograms.png"),
             figures.scatter(table, study, out / "scatter.png")]
    if study.envelope:
        paths.append(figures.envelope(table, study, out / "envelope.png"))
    return paths

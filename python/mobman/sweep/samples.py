"""The samples of a study: their values (drawn in the client, from numpy SeedSequence.spawn: sample d's values
depend on the master seed and d only, never on the executor, the worker count or the order) and the run of one
(run_sample, in a worker)."""
from __future__ import annotations

import json
import math
import time
import traceback
import warnings
from dataclasses import dataclass

import numpy as np

from mobman import scenarios
from mobman.sweep.study import Study, flatten, without_timing

SEED_LIMIT = 2**31 - 1  # a scenario's noise seed is an int32 (plants/arm_plant.hpp's between(0, 2147483647))


@dataclass(frozen=True)
class Task:
    sample_id: int
    draw: int             # the index of the random draw (every grid point of a draw shares its values)
    grid_point: str       # the grid values' labels ("" without a grid)
    values: dict          # dotted key -> value (the sampled parameters, the seed key)
    scenario: str
    mode: str | None
    overrides: dict       # the nested configuration table of the run


def tasks(study: Study) -> list[Task]:
    """Every sample of the study: draw d (child d of SeedSequence(seed).spawn) at every grid point;
    sample_id = d * (number of grid points) + the point's index."""
    points = study.grid_points
    out = []
    for d, child in enumerate(np.random.SeedSequence(study.seed).spawn(study.samples)):
        values_seq, noise_seq = child.spawn(2)
        rng = np.random.default_rng(values_seq)
        drawn = {k: dist.draw(rng) for k, dist in study.parameters.items() if not dist.is_grid}
        if study.sample_seed_key:
            drawn[study.sample_seed_key] = int(noise_seq.generate_state(1, np.uint32)[0]) % SEED_LIMIT
        for g, point in enumerate(points):
            values = dict(drawn, **{k: study.parameters[k].values[i] for k, i in point.items()})
            label = ", ".join(study.parameters[k].labels[i] for k, i in point.items())
            out.append(Task(d * len(points) + g, d, label, values, study.scenario, study.mode,
                            study.overrides(values)))
    return out


def simulate(scenario: str, mode: str | None, overrides: dict) -> tuple[dict, str | None]:
    """The run's metrics and the warnings it raised (numpy's on an empty window, say), one line each, kept with
    the row rather than printed once per sample."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        metrics = scenarios.simulate(scenario, mode, overrides)
    return metrics, "; ".join(dict.fromkeys(f"{w.category.__name__}: {w.message}" for w in caught)) or None


def run_sample(task: Task) -> dict:
    """One sample's run: {'metrics': its metrics.json row} or, when it raised or diverged, {'error': why}; and
    its wall time. Never raises for a failure of the run itself: a failed sample is a result."""
    start, cpu = time.perf_counter(), time.process_time()
    try:
        metrics, caught = simulate(task.scenario, task.mode, task.overrides)
        out = {"metrics": metrics, "warnings": caught}
    except Exception as e:  # noqa: BLE001 - recorded with the sample
        last = traceback.extract_tb(e.__traceback__)[-1:] or [None]
        where = f" (at {last[0].filename.rsplit('/', 1)[-1]}:{last[0].lineno})" if last[0] else ""
        out = {"error": f"{type(e).__name__}: {e}{where}"}
    out["wall_time_s"], out["cpu_time_s"] = time.perf_counter() - start, time.process_time() - cpu
    return out


def column_kind(dist) -> str:
    """The table type of a parameter's column: "bool", "float" (numbers) or "string" (anything else, as JSON
    unless a string)."""
    values = dist.values if not dist.continuous else (0.0,)
    if all(isinstance(v, bool) for v in values):
        return "bool"
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        return "float"
    return "string"


def cell(value, kind: str = "string"):
    """A parameter's value as a cell of a column of `kind`."""
    if kind == "string" and not isinstance(value, str):
        return json.dumps(value)
    return float(value) if kind == "float" else value


def row(study: Study, task: Task, result: dict) -> dict:
    """The table row of a finished sample: ids, parameters, status and error, pass/fail, its metrics."""
    metrics = result.get("metrics")
    flat = flatten(metrics) if metrics is not None else {}
    checks = [t.violation(flat.get(t.metric, math.nan)) for t in study.thresholds] if metrics is not None else []
    failed = [c for c in checks if c]
    out = {"sample_id": task.sample_id, "draw": task.draw, "grid_point": task.grid_point,
           "status": "ok" if metrics is not None else "failed", "error": result.get("error"),
           "warnings": result.get("warnings"),
           "passed": metrics is not None and not failed, "failed_checks": "; ".join(failed) or None,
           "wall_time_s": float(result["wall_time_s"]), "cpu_time_s": float(result["cpu_time_s"])}
    if study.sample_seed_key:
        out["sample_seed"] = task.values[study.sample_seed_key]
    out.update({f"param.{k}": cell(task.values[k], column_kind(d)) for k, d in study.parameters.items()})
    out.update({f"metric.{m}": flat.get(m, math.nan) for m in study.metric_names()})
    out["metrics_json"] = json.dumps(without_timing(metrics), sort_keys=True) if metrics is not None else None
    return out

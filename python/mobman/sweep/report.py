"""The summary of a study's table: failures, threshold failure rates, quantiles of each metric, the worst samples
with their parameters (text), and the study's figures (sweep/figures.py)."""
from __future__ import annotations

import math

import numpy as np
import pyarrow as pa

from mobman.sweep.study import Study, flatten, is_timing

QUANTILES = (0.05, 0.5, 0.95)
WORST = 5


def column(table: pa.Table, name: str) -> np.ndarray:
    """A column as a numpy array (float columns: null -> nan)."""
    col = table.column(name)
    if pa.types.is_floating(col.type) or pa.types.is_integer(col.type):
        return col.to_numpy(zero_copy_only=False).astype(float)
    return np.array(col.to_pylist(), dtype=object)


def groups(table: pa.Table, study: Study) -> dict[str, np.ndarray]:
    """{grid point label: row mask}; one group "" without a grid."""
    points = column(table, "grid_point")
    labels = list(dict.fromkeys(points.tolist())) if study.grid else [""]
    return {label: (points == label) if study.grid else np.ones(len(points), bool) for label in labels}


def _quantile_lines(table: pa.Table, study: Study, metrics: list[str]) -> list[str]:
    ok = column(table, "status") == "ok"
    width = max([len(m) for m in metrics] + [6])
    gw = max([len(g) for g in groups(table, study)] + [5]) if study.grid else 0
    head = (f"  {'metric':<{width}}  " + (f"{'grid':<{gw}}  " if gw else "") + f"{'nominal':>10} {'min':>10} "
            + " ".join(f"{'p' + format(q * 100, 'g'):>10}" for q in QUANTILES) + f" {'max':>10} {'nan':>4}")
    lines = [head]
    for m in metrics:
        nominal = study_value(study, m)
        for label, mask in groups(table, study).items():
            v = column(table, f"metric.{m}")[ok & mask]
            finite = v[np.isfinite(v)]
            stats = ([finite.min(), *np.quantile(finite, QUANTILES), finite.max()] if finite.size
                     else [math.nan] * (len(QUANTILES) + 2))
            lines.append(f"  {m:<{width}}  " + (f"{label:<{gw}}  " if gw else "") + f"{nominal:>10.4g} "
                         + " ".join(f"{s:>10.4g}" for s in stats) + f" {int(v.size - finite.size):>4}")
    return lines


def study_value(study: Study, metric: str) -> float:
    """The nominal run's value of a metric."""
    return flatten(study.nominal).get(metric, math.nan)


def _threshold_lines(table: pa.Table, study: Study) -> list[str]:
    ok = column(table, "status") == "ok"
    lines = []
    for t in study.thresholds:
        v = column(table, f"metric.{t.metric}")
        fails = np.array([ok[i] and t.violation(v[i]) is not None for i in range(len(v))])
        bound = " and ".join(([f">= {t.low:g}"] if t.low is not None else []) + ([f"<= {t.high:g}"] if t.high is not None else []))
        per = ", ".join(f"{g or 'all'} {int(fails[m].sum())}/{int((ok & m).sum())}" for g, m in groups(table, study).items())
        lines.append(f"  {t.metric} {bound}: fails {int(fails.sum())} of {int(ok.sum())} runs ({per})")
    return lines


def _worst_lines(table: pa.Table, study: Study) -> list[str]:
    """The samples furthest past a threshold (failed runs first), with their parameters."""
    status, ids = column(table, "status"), column(table, "sample_id")
    score = np.full(len(ids), -math.inf)
    for t in study.thresholds:
        v = column(table, f"metric.{t.metric}")
        score = np.maximum(score, [t.excess(x) for x in v])
    score[status != "ok"] = math.inf
    order = [i for i in np.argsort(-score, kind="stable") if score[i] > 0][:WORST]
    params = {k: column(table, f"param.{k}") for k in study.parameters}
    lines = []
    for i in order:
        why = table.column("error")[i].as_py() if status[i] != "ok" else table.column("failed_checks")[i].as_py()
        values = ", ".join(f"{k} = {_fmt(p[i])}" for k, p in params.items())
        grid = column(table, "grid_point")[i]
        lines.append(f"  sample {int(ids[i])}{' [' + grid + ']' if grid else ''}: {why}; {values}")
    return lines or ["  none"]


def _fmt(value) -> str:
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def summary(table: pa.Table, study: Study) -> str:
    """The study's summary table (text)."""
    n = table.num_rows
    status, passed = column(table, "status"), column(table, "passed").astype(bool)
    failed = int((status != "ok").sum())
    grid = f" x {len(study.grid_points)} grid points" if study.grid else ""
    lines = [f"study {study.name}: {study.scenario}{' --mode ' + study.mode if study.mode else ''}, "
             f"{study.samples} draws{grid} = {study.runs} samples, seed {study.seed}; {n} in the table",
             f"failed runs (raised or diverged): {failed} of {n}"]
    if study.thresholds:
        lines.append(f"failing the thresholds: {int(n - passed.sum())} of {n} ({100 * (n - passed.sum()) / max(n, 1):.1f} %,"
                     " failed runs included)")
        lines += _threshold_lines(table, study)
    metrics = study.report_metrics or [m for m in study.metric_names() if not is_timing(m)]
    lines += ["", "quantiles (runs that finished; nan: a metric never reached, e.g. a convergence time):"]
    lines += _quantile_lines(table, study, metrics)
    if study.thresholds:
        lines += ["", f"worst samples (furthest past a threshold, at most {WORST}):"] + _worst_lines(table, study)
    return "\n".join(lines)


def all_quantiles(table: pa.Table, study: Study) -> str:
    """The quantiles of every metric the scenario writes (but its measured times)."""
    return "\n".join(_quantile_lines(table, study, [m for m in study.metric_names() if not is_timing(m)]))

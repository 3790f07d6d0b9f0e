"""The figures of a study: a histogram per reported metric, each metric against each continuous parameter with
the failing region marked, and the robustness envelope (the worst value of a metric against a parameter, per
grid point or choice: adaptive against nominal, say). Each function writes one PNG and returns its path."""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from mobman.sweep.report import column, groups  # noqa: E402
from mobman.sweep.samples import cell, column_kind  # noqa: E402
from mobman.sweep.study import Study  # noqa: E402

_MAX_PANELS = 6  # metrics or parameters per figure side: a page stays readable


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def _threshold_lines(ax, study: Study, metric: str, vertical: bool) -> None:
    """The thresholds of `metric` as lines, the failing side shaded."""
    line = ax.axvline if vertical else ax.axhline
    span = ax.axvspan if vertical else ax.axhspan
    for t in study.thresholds:
        if t.metric != metric:
            continue
        for bound, beyond in ((t.high, np.inf), (t.low, -np.inf)):
            if bound is None:
                continue
            line(bound, color="tab:red", lw=1)
            lim = ax.get_xlim() if vertical else ax.get_ylim()
            far = max(lim) if beyond > 0 else min(lim)
            if (far - bound) * beyond > 0:
                span(bound, far, color="tab:red", alpha=0.08)
            (ax.set_xlim if vertical else ax.set_ylim)(lim)


def histograms(table, study: Study, path: Path) -> Path:
    metrics = study.report_metrics[:_MAX_PANELS * 2] or study.metric_names()[:4]
    cols = min(3, len(metrics))
    rows = -(-len(metrics) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.2 * rows), squeeze=False)
    ok = column(table, "status") == "ok"
    for ax, m in zip(axes.flat, metrics):
        v = column(table, f"metric.{m}")
        for label, mask in groups(table, study).items():
            x = v[ok & mask]
            x = x[np.isfinite(x)]
            if x.size:
                ax.hist(x, bins=min(30, max(5, x.size // 3)), alpha=0.6, label=label or None)
        _threshold_lines(ax, study, m, vertical=True)
        ax.set_xlabel(m, fontsize=8)
        ax.set_ylabel("samples")
        ax.grid(alpha=0.3)
        if study.grid:
            ax.legend(fontsize=7)
    for ax in axes.flat[len(metrics):]:
        ax.axis("off")
    fig.suptitle(f"{study.name}: distribution of the metrics ({int(ok.sum())} runs)")
    return _save(fig, path)


def scatter(table, study: Study, path: Path) -> Path:
    """Each reported metric against each continuous parameter; failing samples (any threshold, or the run) red."""
    metrics = study.report_metrics[:_MAX_PANELS] or study.metric_names()[:3]
    params = [k for k, d in study.parameters.items() if d.continuous][:_MAX_PANELS]
    if not params:
        params = [k for k in study.parameters][:_MAX_PANELS]
    fig, axes = plt.subplots(len(metrics), len(params), figsize=(3.4 * len(params), 2.8 * len(metrics)),
                             squeeze=False)
    passed = column(table, "passed").astype(bool)
    for i, m in enumerate(metrics):
        v = column(table, f"metric.{m}")
        for j, k in enumerate(params):
            ax = axes[i, j]
            x = column(table, f"param.{k}")
            x = x.astype(float) if x.dtype != object else np.unique(x, return_inverse=True)[1]
            ax.scatter(x[passed], v[passed], s=9, color="tab:blue", label="passes")
            ax.scatter(x[~passed], v[~passed], s=14, marker="x", color="tab:red", label="fails")
            _threshold_lines(ax, study, m, vertical=False)
            ax.grid(alpha=0.3)
            if i == len(metrics) - 1:
                ax.set_xlabel(k, fontsize=8)
            if j == 0:
                ax.set_ylabel(m, fontsize=8)
    axes[0, 0].legend(fontsize=7)
    fig.suptitle(f"{study.name}: metrics against the parameters (red: failing sample, shaded: failing region)")
    return _save(fig, path)


def envelope(table, study: Study, path: Path, bins: int = 8) -> Path:
    """The worst (max) and median of the envelope's metric in bins of its parameter, per series."""
    env = study.envelope
    x_all, y_all = column(table, f"param.{env['parameter']}").astype(float), column(table, f"metric.{env['metric']}")
    series = column(table, f"param.{env['series']}") if env["series"] else np.zeros(len(x_all))
    labels = (list(zip(study.parameters[env["series"]].values, study.parameters[env["series"]].labels))
              if env["series"] else [(0.0, "")])
    edges = np.linspace(np.nanmin(x_all), np.nanmax(x_all), bins + 1) if len(x_all) else np.zeros(2)
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    for value, label in labels:
        kind = column_kind(study.parameters[env["series"]]) if env["series"] else "float"
        mask = np.array([s == cell(value, kind) for s in series], dtype=bool)
        x, y = x_all[mask], y_all[mask]
        line = ax.scatter(x, y, s=8, alpha=0.35, label=None)
        centres, worst, median = [], [], []
        for a, b in zip(edges[:-1], edges[1:]):
            inside = (x >= a) & (x <= b) & np.isfinite(y)
            if inside.any():
                centres.append(0.5 * (a + b))
                worst.append(y[inside].max())
                median.append(np.median(y[inside]))
        color = line.get_facecolor()[0][:3]  # opaque: the points are faint, the envelope is not
        ax.plot(centres, worst, "-o", color=color, lw=2, ms=4, label=f"{label} worst" if label else "worst")
        ax.plot(centres, median, "--", color=color, lw=1, label=f"{label} median" if label else "median")
    _threshold_lines(ax, study, env["metric"], vertical=False)
    ax.set_xlabel(env["parameter"])
    ax.set_ylabel(env["metric"])
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"{study.name}: robustness envelope (worst per bin of {env['parameter']})")
    return _save(fig, path)

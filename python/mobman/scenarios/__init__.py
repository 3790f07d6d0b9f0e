"""Scenario registry: `mobman run NAME` and `mobman demo`.

A scenario module defines NAME, DEFAULTS (the name of its TOML file in
mobman/data) and run(config, out, mode) -> Result; the named variants of its
data file ([modes.*], mobman/config.py) are its modes, and `mobman demo` runs
each (or the scenario once when it has none). Adding a scenario is adding a
module and its data file and listing the module in _MODULES. A simulated scenario
returns its robot and log as Result.replay = (model, log): run() writes them as
OUT/NAME/replay.html (mobman.viewer.replay; docs/design.md, "Replay viewer").
"""
from __future__ import annotations

import importlib
import json
import math
import os
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from mobman import plots
from mobman._core.sim import SimulationOptions
from mobman.config import Domain, load, modes

_MODULES = ["kinematics", "base_tracking", "mrac", "arm_tracking", "arm_hold", "whole_body", "mobile_manipulation",
            "traction", "identification"]


@dataclass
class Result:
    name: str
    metrics: dict
    figures: list[str] = field(default_factory=list)
    headline: str = ""  # one short sentence for the summary table
    table: str = ""     # a comparison of variants, printed by `mobman demo` below the summary
    replay: tuple | None = None  # (model, log) of a simulated run: drawn as replay.html (mobman.viewer)

    def summary_line(self) -> str:
        return f"{self.name}: {self.headline} ({self.metrics.get('wall_time_s', 0):.2f} s)"


def _module(name: str):
    if name not in names():
        raise ValueError(f"scenario: unknown name {name!r}; known: {names()}")
    return importlib.import_module(f"mobman.scenarios.{name.replace('-', '_')}")


def defaults_of(name: str) -> str:
    """The name of the scenario's data file in mobman/data."""
    return _module(name).DEFAULTS


def names() -> list[str]:
    return [m.replace("_", "-") for m in _MODULES]


def run(name: str, config: str | os.PathLike | None = None, out: str | os.PathLike = "mobman-out",
        mode: str | None = None) -> Result:
    """Run one scenario; writes OUT/NAME/metrics.json and its figures."""
    module = _module(name)
    cfg = load(module.DEFAULTS, config, mode)
    out_dir = Path(out) / (name if mode is None else f"{name}-{mode}")
    out_dir.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    result = module.run(cfg, out_dir, mode)
    result.metrics.setdefault("wall_time_s", time.perf_counter() - start)
    if result.replay is not None:
        _write_replay(result, out_dir / "replay.html")
    _write_metrics(out_dir / "metrics.json", result.metrics)
    return result


def _write_replay(result: Result, path: Path) -> None:
    """The run's 3-D replay page; its size and the time it took go into the metrics."""
    from mobman import viewer

    start = time.perf_counter()
    model, log = result.replay
    viewer.replay(model, log, path, title=result.name)
    result.metrics["replay_wall_time_s"] = time.perf_counter() - start
    result.metrics["replay_bytes"] = path.stat().st_size


def simulate(name: str, mode: str | None = None, overrides: dict | None = None) -> dict:
    """The metrics of one run without figures (what run() writes to metrics.json), `overrides` applied over the
    defaults and the mode (config.load); whatever the run writes goes to a temporary directory. A sample of
    mobman sweep."""
    module = _module(name)
    cfg = load(module.DEFAULTS, None, mode, overrides)
    with tempfile.TemporaryDirectory(prefix="mobman-sample-") as out, plots.disabled():
        start = time.perf_counter()
        result = module.run(cfg, Path(out), mode)
    result.metrics.setdefault("wall_time_s", time.perf_counter() - start)
    return _strict_json(result.metrics)


def _strict_json(value):
    """value with every non-finite float (a time that never came, a ratio of nothing) as None:
    metrics.json is strict JSON (null), which NaN and Infinity are not."""
    if isinstance(value, dict):
        return {k: _strict_json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_strict_json(v) for v in value]
    if hasattr(value, "tolist"):  # numpy scalars and arrays
        return _strict_json(value.tolist())
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _write_metrics(path: Path, metrics: dict) -> None:
    path.write_text(json.dumps(_strict_json(metrics), indent=2, allow_nan=False) + "\n")


def run_all(out: str | os.PathLike = "mobman-out") -> list[Result]:
    """Every scenario (and every mode of those that have modes); also OUT/metrics.json."""
    results = []
    for name in names():
        for mode in modes(_module(name).DEFAULTS) or [None]:
            results.append(run(name, out=out, mode=mode))
            results[-1].replay = None  # written: the logs of every run would add up in memory
    combined = {r.name: r.metrics for r in results}
    _write_metrics(Path(out, "metrics.json"), combined)
    return results


def require_ok(run, name: str, hint: str) -> None:
    """The one convention for a run that diverged (status 'non_finite'): a ValueError saying when, and what to change."""
    if run.status != "ok":
        raise ValueError(f"{name}: the simulation diverged (non-finite state) by t = {run.t_end:.3f} s; {hint}")


def run_length(duration: float, dt: float, where: str) -> SimulationOptions:
    """A run of `duration` at period dt whose errors name where.duration (dt is checked before, under its own key)."""
    return SimulationOptions.from_dict({"duration": duration, "dt": dt}, where)


def settle_time(config: dict) -> float:
    """config's settle_time, in [0, duration): the metrics after settling need samples. (A duration that is
    not > 0 is refused by the run's options, under its own key.)"""
    duration = config["duration"]
    valid = Domain.positive().contains(duration) if isinstance(duration, (int, float)) else False
    domain = Domain(0.0, duration, upper_open=True) if valid else Domain.non_negative()
    return domain.number(config["settle_time"], "settle_time")


def summary_table(results: list[Result]) -> str:
    width = max(len(r.name) for r in results)
    lines = [f"{'scenario':<{width}}  {'wall s':>7}  result", f"{'-' * width}  {'-' * 7}  {'-' * 40}"]
    for r in results:
        lines.append(f"{r.name:<{width}}  {r.metrics.get('wall_time_s', 0):>7.2f}  {r.headline}")
    return "\n".join(lines)

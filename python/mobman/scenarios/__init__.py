"""Scenario registry: `mobman run NAME` and `mobman demo`.

A scenario module defines NAME, DEFAULTS (the name of its TOML file in
mobman/data, or None) and run(config, out, mode) -> Result. Adding a scenario
is adding a module and listing it in _MODULES.
"""
from __future__ import annotations

import importlib
import json
import math
import os
import time
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from mobman.toml_file import read_toml

_MODULES = ["kinematics", "base_tracking", "mrac", "arm_tracking"]


@dataclass
class Result:
    name: str
    metrics: dict
    figures: list[str] = field(default_factory=list)
    headline: str = ""  # one short sentence for the summary table

    def summary_line(self) -> str:
        return f"{self.name}: {self.headline} ({self.metrics.get('wall_time_s', 0):.2f} s)"


def _module(name: str):
    if name not in names():
        raise ValueError(f"scenario: unknown name {name!r}; known: {names()}")
    return importlib.import_module(f"mobman.scenarios.{name.replace('-', '_')}")


def names() -> list[str]:
    return [m.replace("_", "-") for m in _MODULES]


def load_config(defaults: dict, user_file: str | os.PathLike | None) -> dict:
    """Defaults overridden by a user TOML file; unknown keys and wrong types are refused."""
    config = json.loads(json.dumps(defaults))
    if user_file is None:
        return config
    _merge(config, read_toml(user_file), "")
    return config


def _merge(base: dict, user: dict, prefix: str) -> None:
    for key, value in user.items():
        where = f"{prefix}{key}"
        if key not in base:
            raise ValueError(f"config: unknown key '{where}'; allowed: {sorted(base)}")
        if isinstance(base[key], dict):
            if not isinstance(value, dict):
                raise ValueError(f"config: '{where}' must be a table")
            _merge(base[key], value, where + ".")
        else:
            if not _same_kind(base[key], value):
                raise ValueError(f"config: '{where}' must be {type(base[key]).__name__}, got {value!r}")
            base[key] = value


def _same_kind(default, value) -> bool:
    if isinstance(default, bool) or isinstance(value, bool):
        return isinstance(default, bool) and isinstance(value, bool)
    if isinstance(default, (int, float)):
        return isinstance(value, (int, float))
    return isinstance(value, type(default))


def run(name: str, config: str | os.PathLike | None = None, out: str | os.PathLike = "mobman-out",
        mode: str | None = None) -> Result:
    """Run one scenario; writes OUT/NAME/metrics.json and its figures."""
    module = _module(name)
    defaults = {}
    if module.DEFAULTS:
        with (Path(__file__).parent.parent / "data" / module.DEFAULTS).open("rb") as f:
            defaults = tomllib.load(f)
    cfg = load_config(defaults, config)
    out_dir = Path(out) / (name if mode is None else f"{name}-{mode}")
    out_dir.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    result = module.run(cfg, out_dir, mode)
    result.metrics.setdefault("wall_time_s", time.perf_counter() - start)
    _write_metrics(out_dir / "metrics.json", result.metrics)
    return result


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
        module = _module(name)
        for mode in getattr(module, "DEMO_MODES", [None]):
            results.append(run(name, out=out, mode=mode))
    combined = {r.name: r.metrics for r in results}
    _write_metrics(Path(out, "metrics.json"), combined)
    return results


def summary_table(results: list[Result]) -> str:
    width = max(len(r.name) for r in results)
    lines = [f"{'scenario':<{width}}  {'wall s':>7}  result", f"{'-' * width}  {'-' * 7}  {'-' * 40}"]
    for r in results:
        lines.append(f"{r.name:<{width}}  {r.metrics.get('wall_time_s', 0):>7.2f}  {r.headline}")
    return "\n".join(lines)

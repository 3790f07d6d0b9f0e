"""A study file: a scenario and its mode, distributions over its configuration keys (dotted), the number of
samples, a master seed and pass/fail thresholds on its metrics (docs/sweeps.md).

Everything is checked here, before any sample runs: the keys against the scenario's configuration (the merge of
mobman/config.py, which names the key), the distributions' parameters, and the metric names against the metrics
of the nominal run (every parameter at its distribution's centre), which the summary also reports.
"""
from __future__ import annotations

import difflib
import math
import os
import re
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

from mobman import config, scenarios
from mobman.toml_file import read_toml

STUDIES = resources.files("mobman") / "data" / "studies"
_TOP = {"scenario", "mode", "samples", "seed", "sample_seed_key", "description", "set", "parameters", "thresholds",
        "report"}
_INDEXED = re.compile(r"^(?P<key>[^\[\]]+)\[(?P<index>\d+)\]$")


def shipped() -> list[str]:
    """The names of the studies in mobman/data/studies."""
    return sorted(p.name[:-5] for p in STUDIES.iterdir() if p.name.endswith(".toml"))


def resolve(name_or_path: str | os.PathLike) -> Path:
    """A study file: a path, or the name of a shipped study."""
    path = Path(name_or_path)
    if path.exists() or path.suffix == ".toml" or os.sep in str(name_or_path):
        return path
    if str(name_or_path) in shipped():
        return Path(str(STUDIES / f"{name_or_path}.toml"))
    raise ValueError(f"study: no file {name_or_path!r} and no shipped study of that name; shipped: {shipped()}")


def _real(value, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"{where}: must be a finite number, got {value!r}")
    return float(value)


def _integer(value, where: str, low: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < low:
        raise ValueError(f"{where}: must be an integer >= {low}, got {value!r}")
    return value


# ---- distributions ------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Distribution:
    """One parameter's distribution. draw(rng) for the random kinds; values for the grid (every draw runs at every
    grid point) and the choices; representatives: the values checked against the key before the study runs."""

    kind: str
    args: dict
    values: tuple = ()
    labels: tuple = ()

    @property
    def is_grid(self) -> bool:
        return self.kind == "grid"

    @property
    def continuous(self) -> bool:
        return self.kind in ("uniform", "normal", "log-uniform")

    def draw(self, rng: np.random.Generator):
        a = self.args
        if self.kind == "uniform":
            return float(rng.uniform(a["low"], a["high"]))
        if self.kind == "normal":
            return float(rng.normal(a["mean"], a["std"]))
        if self.kind == "log-uniform":
            return float(math.exp(rng.uniform(math.log(a["low"]), math.log(a["high"]))))
        return self.values[int(rng.integers(len(self.values)))]  # choice

    def centre(self):
        """The nominal value: the middle (log-uniform: geometric), the mean, the first choice or grid value."""
        a = self.args
        if self.kind == "uniform":
            return 0.5 * (a["low"] + a["high"])
        if self.kind == "log-uniform":
            return math.sqrt(a["low"] * a["high"])
        return a["mean"] if self.kind == "normal" else self.values[0]

    def representatives(self) -> tuple:
        a = self.args
        if self.kind in ("uniform", "log-uniform"):
            return (a["low"], a["high"])
        if self.kind == "normal":
            return (a["mean"],)
        return self.values


_PARAMETERS = {"uniform": ("low", "high"), "normal": ("mean", "std"), "log-uniform": ("low", "high"),
               "choice": ("values", "labels"), "grid": ("values", "low", "high", "count", "labels")}


def distribution(spec: dict, where: str) -> Distribution:
    """A distribution table {distribution = KIND, ...}; ValueError naming `where` and the parameter."""
    kind = spec.get("distribution")
    if kind not in _PARAMETERS:
        raise ValueError(f"{where}.distribution: must be one of {list(_PARAMETERS)}, got {kind!r}")
    unknown = sorted(set(spec) - {"distribution", *_PARAMETERS[kind]})
    if unknown:
        raise ValueError(f"{where}.{unknown[0]}: not a parameter of a {kind} distribution; allowed: "
                         f"{list(_PARAMETERS[kind])}")
    if kind in ("choice", "grid"):
        return _discrete(kind, spec, where)
    missing = [k for k in _PARAMETERS[kind] if k not in spec]
    if missing:
        raise ValueError(f"{where}.{missing[0]}: missing (a {kind} distribution needs {list(_PARAMETERS[kind])})")
    args = {k: _real(spec[k], f"{where}.{k}") for k in _PARAMETERS[kind]}
    if kind == "normal" and not args["std"] > 0:
        raise ValueError(f"{where}.std: must be > 0, got {spec['std']!r}")
    if kind == "log-uniform" and not args["low"] > 0:
        raise ValueError(f"{where}.low: must be > 0 (log-uniform), got {spec['low']!r}")
    if kind != "normal" and not args["low"] < args["high"]:
        raise ValueError(f"{where}: low must be < high, got low = {spec['low']!r}, high = {spec['high']!r}")
    return Distribution(kind, args)


def _discrete(kind: str, spec: dict, where: str) -> Distribution:
    if "values" in spec:
        if kind == "grid" and ({"low", "high", "count"} & set(spec)):
            raise ValueError(f"{where}: give values or low, high, count, not both")
        values = spec["values"]
        if not isinstance(values, list) or not values:
            raise ValueError(f"{where}.values: must be a non-empty list, got {values!r}")
    elif kind == "grid":
        low, high = _real(spec.get("low"), f"{where}.low"), _real(spec.get("high"), f"{where}.high")
        if not low < high:
            raise ValueError(f"{where}: low must be < high, got low = {low!r}, high = {high!r}")
        values = np.linspace(low, high, _integer(spec.get("count"), f"{where}.count", 2)).tolist()
    else:
        raise ValueError(f"{where}.values: missing (a choice distribution needs values)")
    labels = spec.get("labels", [str(v) for v in values])
    if (not isinstance(labels, list) or len(labels) != len(values) or not all(isinstance(x, str) for x in labels)
            or len(set(labels)) != len(labels)):
        raise ValueError(f"{where}.labels: must be {len(values)} distinct strings (one per value), got {labels!r}")
    return Distribution(kind, {}, tuple(values), tuple(labels))


# ---- configuration keys -------------------------------------------------------------------------------------

def _leaf(base: dict, key: str, where: str):
    """(default value, list index or None) of a dotted key 'a.b.c' or 'a.b.c[i]' of the merged configuration."""
    m = _INDEXED.match(key)
    path, index = (m["key"], int(m["index"])) if m else (key, None)
    table, walked = base, []
    for part in path.split("."):
        if not isinstance(table, dict) or part not in table:
            at = ".".join(walked)
            allowed = sorted(table) if isinstance(table, dict) else []
            raise ValueError(f"{where}: unknown configuration key '{key}' (no '{part}' in "
                             f"{'the configuration' if not at else repr(at)}; allowed: {allowed})")
        table = table[part]
        walked.append(part)
    if isinstance(table, dict):
        raise ValueError(f"{where}: '{key}' is a table, not a value; its keys: {sorted(table)}")
    if index is not None and (not isinstance(table, list) or index >= len(table)):
        raise ValueError(f"{where}: '{path}' has no entry {index}"
                         + (f" (it has {len(table)})" if isinstance(table, list) else " (not a list)"))
    return table, index


def assign(overrides: dict, base: dict, key: str, value, where: str) -> None:
    """Sets a dotted key in the nested table `overrides`: an entry [i] of a list, or a whole list from a list or
    from one number (every entry)."""
    default, index = _leaf(base, key, where)
    m = _INDEXED.match(key)
    parts = (m["key"] if m else key).split(".")
    table = overrides
    for part in parts[:-1]:
        table = table.setdefault(part, {})
    if index is not None:
        current = list(table.get(parts[-1], default))
        current[index] = value
        value = current
    elif isinstance(default, list) and not isinstance(value, list):
        value = [value] * len(default)
    table[parts[-1]] = value


def _nest(flat: dict, base: dict, where: str) -> dict:
    out: dict = {}
    for key, value in flat.items():
        assign(out, base, key, value, f"{where} '{key}'")
    return out


def _dotted(table: dict, where: str, leaf, prefix: str = "") -> dict:
    """{dotted key: value} of a table whose keys may be quoted ("a.b") or nested (a.b = ...); leaf(value) says
    whether a table is a value (a distribution, a threshold) rather than a level of keys."""
    out = {}
    for key, value in table.items():
        full = f"{prefix}{key}"
        if isinstance(value, dict) and not leaf(value):
            if not value:
                raise ValueError(f"{where} '{full}': an empty table")
            out.update(_dotted(value, where, leaf, full + "."))
        else:
            out[full] = value
    return out


# ---- metrics ------------------------------------------------------------------------------------------------

_TIMING = re.compile(r"(wall_time_s|cpu_time_s|_ns_p\d+)$")


def is_timing(name: str) -> bool:
    """A measured time (wall clock), not a result: differs from run to run; left out of the reproducible table."""
    return bool(_TIMING.search(name))


def flatten(metrics: dict, prefix: str = "") -> dict:
    """The numeric leaves of a metrics.json row: nested tables joined with '.', list entries as name[i]; a null
    (a time that never came) is nan."""
    out = {}
    for key, value in metrics.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            out.update(flatten(value, name + "."))
        elif isinstance(value, list):
            for i, v in enumerate(value):
                if isinstance(v, dict):
                    out.update(flatten(v, f"{name}[{i}]."))
                elif v is None or isinstance(v, (int, float)):
                    out[f"{name}[{i}]"] = math.nan if v is None else float(v)
        elif value is None or isinstance(value, (int, float)):
            out[name] = math.nan if value is None else float(value)
    return out


def without_timing(metrics):
    """The metrics.json row without its measured times (is_timing)."""
    if isinstance(metrics, dict):
        return {k: without_timing(v) for k, v in metrics.items() if not is_timing(k)}
    if isinstance(metrics, list):
        return [without_timing(v) for v in metrics]
    return metrics


@dataclass(frozen=True)
class Threshold:
    metric: str
    low: float | None = None
    high: float | None = None

    def violation(self, value: float) -> str | None:
        """None if value passes; else why (a metric that is nan -- never reached -- fails)."""
        if math.isnan(value):
            return f"{self.metric} is null"
        if self.high is not None and value > self.high:
            return f"{self.metric} = {value:.4g} > {self.high:g}"
        if self.low is not None and value < self.low:
            return f"{self.metric} = {value:.4g} < {self.low:g}"
        return None

    def excess(self, value: float) -> float:
        """How far past the threshold, relative to it (inf if nan): orders the worst samples."""
        if math.isnan(value):
            return math.inf
        over = [(value - self.high) / max(abs(self.high), 1e-300)] if self.high is not None else []
        under = [(self.low - value) / max(abs(self.low), 1e-300)] if self.low is not None else []
        return max(over + under)


def _threshold(metric: str, spec, where: str) -> Threshold:
    if not isinstance(spec, dict) or not spec or set(spec) - {"min", "max"}:
        raise ValueError(f"{where} '{metric}': must be a table of min and/or max, got {spec!r}")
    low = _real(spec["min"], f"{where} '{metric}'.min") if "min" in spec else None
    high = _real(spec["max"], f"{where} '{metric}'.max") if "max" in spec else None
    if low is not None and high is not None and not low < high:
        raise ValueError(f"{where} '{metric}': min must be < max, got {low!r}, {high!r}")
    return Threshold(metric, low, high)


# ---- the study ----------------------------------------------------------------------------------------------

@dataclass
class Study:
    name: str
    scenario: str
    mode: str | None
    samples: int
    seed: int
    fixed: dict                      # [set]: dotted key -> value
    parameters: dict                 # dotted key -> Distribution, sorted by key
    thresholds: list[Threshold]
    sample_seed_key: str | None = None
    report_metrics: list[str] = field(default_factory=list)
    envelope: dict | None = None
    description: str = ""
    nominal: dict = field(default_factory=dict)   # the metrics of the nominal run
    base: dict = field(default_factory=dict)      # the configuration with [set] applied

    @property
    def grid(self) -> list[tuple[str, Distribution]]:
        return [(k, d) for k, d in self.parameters.items() if d.is_grid]

    @property
    def grid_points(self) -> list[dict]:
        """Every combination of the grid parameters' values (row-major in key order): {key: index}."""
        points = [{}]
        for key, d in self.grid:
            points = [dict(p, **{key: i}) for p in points for i in range(len(d.values))]
        return points

    @property
    def runs(self) -> int:
        return self.samples * len(self.grid_points)

    def fingerprint(self) -> dict:
        """What decides the samples' values and results (not their number): a resumed study must match it."""
        return {"scenario": self.scenario, "mode": self.mode, "seed": self.seed, "set": self.fixed,
                "sample_seed_key": self.sample_seed_key,
                "parameters": {k: [d.kind, d.args, list(d.values)] for k, d in self.parameters.items()},
                "thresholds": [[t.metric, t.low, t.high] for t in self.thresholds]}

    def overrides(self, values: dict) -> dict:
        """The nested configuration table of one sample: [set], then the sampled values."""
        return _nest({**self.fixed, **values}, self.base, f"study {self.name}: sample")

    def nominal_values(self) -> dict:
        """The values of the nominal run: each distribution's centre."""
        return {k: d.centre() for k, d in self.parameters.items()}

    def metric_names(self) -> list[str]:
        return sorted(flatten(self.nominal))


def load(path: str | os.PathLike, samples: int | None = None) -> Study:
    """The study file, checked (ValueError naming the file and the key) and its nominal run done."""
    path = resolve(path)
    data = read_toml(path, "study")
    where = f"study {path}"
    unknown = sorted(set(data) - _TOP)
    if unknown:
        raise ValueError(f"{where}: unknown key '{unknown[0]}'; allowed: {sorted(_TOP)}")
    scenario = data.get("scenario")
    if scenario not in scenarios.names():
        raise ValueError(f"{where}: scenario: must be one of {scenarios.names()}, got {scenario!r}")
    mode = data.get("mode")
    if mode is not None and not isinstance(mode, str):
        raise ValueError(f"{where}: mode: must be a string, got {mode!r}")
    n = (_integer(samples, "--samples", 1) if samples is not None
         else _integer(data.get("samples"), f"{where}: samples", 1))
    seed = _integer(data.get("seed"), f"{where}: seed", 0)
    base = config.load(scenarios.defaults_of(scenario), None, mode)  # the mode's own errors
    fixed = _dotted(_table(data, "set", where), f"{where}: [set]", lambda v: False)
    dists = {k: distribution(v, f"{where}: [parameters] '{k}'") if isinstance(v, dict) else _not_table(v, where, k)
             for k, v in _dotted(_table(data, "parameters", where), f"{where}: [parameters]",
                                 lambda v: "distribution" in v).items()}
    if not dists:
        raise ValueError(f"{where}: [parameters]: no distribution (at least one key to sample)")
    both = sorted(set(fixed) & set(dists))
    if both:
        raise ValueError(f"{where}: '{both[0]}' is in both [set] and [parameters]")
    study = Study(path.stem, scenario, mode, n, seed, fixed, dict(sorted(dists.items())), [],
                  description=str(data.get("description", "")))
    study.base = config.load(scenarios.defaults_of(scenario), None, mode,
                             _checked(study, base, fixed, f"{where}: [set]"))
    _check_keys(study, where)
    if "sample_seed_key" in data:
        study.sample_seed_key = _seed_key(study, data["sample_seed_key"], where)
    study.nominal = _nominal(study, where)
    names = set(flatten(study.nominal))
    at = f"{where}: [thresholds]"
    thresholds = [_threshold(m, spec, at) for m, spec in _dotted(_table(data, "thresholds", where), at,
                                                                  lambda v: bool(set(v) & {"min", "max"})).items()]
    study.thresholds = [t for t in thresholds if _metric(t.metric, names, study, at)]
    _report(study, _table(data, "report", where), names, where)
    return study


def _table(data: dict, key: str, where: str) -> dict:
    value = data.get(key, {})
    if not isinstance(value, dict):
        raise ValueError(f"{where}: {key}: must be a table, got {value!r}")
    return value


def _not_table(value, where: str, key: str):
    raise ValueError(f"{where}: [parameters] '{key}': must be a distribution table {{distribution = ...}}, "
                     f"got {value!r}")


def _checked(study: Study, base: dict, flat: dict, where: str) -> dict:
    """flat's nested table, checked by the configuration's merge (unknown keys, wrong types: named)."""
    nested = _nest(flat, base, where)
    try:
        config.load(scenarios.defaults_of(study.scenario), None, study.mode, nested)
    except ValueError as e:
        raise ValueError(f"{where}: {e}") from None
    return nested


def _check_keys(study: Study, where: str) -> None:
    """Every parameter's key exists, and each value the distribution can give has the key's kind."""
    for key, d in study.parameters.items():
        at = f"{where}: [parameters] '{key}'"
        default, index = _leaf(study.base, key, at)
        entry = default[index] if index is not None else (default[0] if isinstance(default, list) and default
                                                           and d.continuous else default)
        if d.continuous and (isinstance(entry, bool) or not isinstance(entry, (int, float))):
            raise ValueError(f"{at}: a {d.kind} distribution gives numbers; the key holds {entry!r} "
                             "(use choice or grid)")
        if d.continuous and isinstance(entry, int):
            raise ValueError(f"{at}: the key is an integer ({entry!r}); a {d.kind} distribution gives real numbers "
                             "(use choice or grid)")
        for value in d.representatives():
            _checked(study, study.base, {key: value}, at)


def _seed_key(study: Study, key, where: str) -> str:
    at = f"{where}: sample_seed_key"
    if not isinstance(key, str):
        raise ValueError(f"{at}: must be a dotted configuration key, got {key!r}")
    default, index = _leaf(study.base, key, at)
    if index is not None or isinstance(default, bool) or not isinstance(default, int):
        raise ValueError(f"{at}: '{key}' must be an integer key, it holds {default!r}")
    if key in study.parameters or key in study.fixed:
        raise ValueError(f"{at}: '{key}' is also in [set] or [parameters]")
    return key


def _nominal(study: Study, where: str) -> dict:
    try:
        from mobman.sweep.samples import simulate
        return simulate(study.scenario, study.mode, study.overrides(study.nominal_values()))[0]
    except Exception as e:  # noqa: BLE001 - any failure of the nominal run refuses the study
        raise ValueError(f"{where}: the nominal run (every parameter at its distribution's centre) fails: "
                         f"{e}") from None


def _metric(name: str, names: set[str], study: Study, where: str) -> str:
    if name not in names:
        close = difflib.get_close_matches(name, sorted(names), n=5)
        raise ValueError(f"{where} '{name}': scenario {study.scenario}"
                         f"{' (mode ' + study.mode + ')' if study.mode else ''} writes no metric '{name}'"
                         f"{'; close: ' + str(close) if close else ''}")
    return name


def _report(study: Study, table: dict, names: set[str], where: str) -> None:
    at = f"{where}: [report]"
    unknown = sorted(set(table) - {"metrics", "envelope"})
    if unknown:
        raise ValueError(f"{at}: unknown key '{unknown[0]}'; allowed: ['envelope', 'metrics']")
    metrics = table.get("metrics", [])
    if not isinstance(metrics, list):
        raise ValueError(f"{at}.metrics: must be a list of metric names, got {metrics!r}")
    thresholded = [t.metric for t in study.thresholds]
    study.report_metrics = list(dict.fromkeys(thresholded + [_metric(m, names, study, f"{at}.metrics")
                                                             for m in metrics]))
    env = table.get("envelope")
    if env is None:
        return
    if not isinstance(env, dict) or set(env) - {"parameter", "metric", "series"} or not {"parameter", "metric"} <= set(env):
        raise ValueError(f"{at}.envelope: must be a table of parameter, metric and optionally series, got {env!r}")
    if env["parameter"] not in study.parameters or not study.parameters[env["parameter"]].continuous:
        raise ValueError(f"{at}.envelope.parameter: must be a sampled key with a continuous distribution, got "
                         f"{env['parameter']!r}")
    series = env.get("series")
    if series is not None and (series not in study.parameters or study.parameters[series].continuous):
        raise ValueError(f"{at}.envelope.series: must be a grid or choice parameter, got {series!r}")
    study.envelope = {"parameter": env["parameter"], "metric": _metric(env["metric"], names, study,
                                                                       f"{at}.envelope.metric"), "series": series}
    if env["metric"] not in study.report_metrics:
        study.report_metrics.append(env["metric"])

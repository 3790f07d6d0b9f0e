"""Fuzz harness: a user's TOML configuration, through the path of
`mobman run NAME --config FILE`: mobman.config.load (reading the file,
merging it over the data file's defaults and a --mode) and then the typed
options of the C++ core built from every table of the result (each
`from_dict` of mobman._core, with the table's key as its place in errors),
the arm and the base models. Seeded with the shipped data files.

An input is one byte choosing the data file and mode, one choosing the
options class (one per input, so that an execution stays cheap), then the
file's bytes.
"""
from __future__ import annotations

import inspect
import os

import mobman
from mobman import _core, config
from oracle import SCRATCH, call

DATA = os.path.join(os.path.dirname(mobman.__file__), "data")
NAMES = sorted(f for f in os.listdir(DATA) if f.endswith(".toml"))
_FILE = os.path.join(SCRATCH, "user.toml")


def _options_classes() -> list:
    """Every class of mobman._core (and its submodules) with a from_dict."""
    found, modules = [], [_core]
    while modules:
        m = modules.pop()
        for _, v in inspect.getmembers(m):
            if inspect.ismodule(v) and v.__name__.startswith(_core.__name__):
                modules.append(v)
            elif inspect.isclass(v) and hasattr(v, "from_dict"):
                found.append(v)
    return sorted(set(found), key=lambda c: c.__qualname__)


OPTIONS = _options_classes()


def seeds() -> list[bytes]:
    files = [open(os.path.join(DATA, n), "rb").read() for n in NAMES]
    return [bytes([i, k]) + f for i, f in enumerate(files) for k in range(len(OPTIONS))]


def _tables(table: dict, where: str = ""):
    for key, value in table.items():
        if isinstance(value, dict):
            yield f"{where}{key}", value
            yield from _tables(value, f"{where}{key}.")


def _build(merged: dict, cls) -> None:
    call(mobman.Arm.from_dh_config, merged)
    call(mobman.SkidSteer.from_config, merged)
    for where, table in _tables(merged):
        call(cls.from_dict, table, where)


def TestOneInput(data: bytes) -> None:
    if len(data) < 2:
        return
    name = NAMES[data[0] % len(NAMES)]
    modes = [None] + config.modes(name)
    mode = modes[(data[0] // len(NAMES)) % len(modes)]
    with open(_FILE, "wb") as f:
        f.write(data[2:])
    merged = call(config.load, name, _FILE, mode)
    if merged is not None:
        _build(merged, OPTIONS[data[1] % len(OPTIONS)])

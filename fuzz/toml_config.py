"""Fuzz harness: a user's TOML configuration, through the path of
`mobman run NAME --config FILE`: mobman.config.load (reading the file,
merging it over the data file's defaults and a --mode) and then the typed
options of the C++ core built from every table of the result (each
`from_dict` of mobman._core, with the table's key as its place in errors),
the arm and the base models. Seeded with the shipped data files.

An input is one byte choosing the data file and mode, then the file's bytes.
"""
from __future__ import annotations

import inspect
import os
import tempfile

import mobman
from mobman import _core, config
from oracle import call

DATA = os.path.join(os.path.dirname(mobman.__file__), "data")
NAMES = sorted(f for f in os.listdir(DATA) if f.endswith(".toml"))
_FILE = os.path.join(tempfile.mkdtemp(prefix="mobman-fuzz-toml-"), "user.toml")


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
    return [bytes([i]) + open(os.path.join(DATA, n), "rb").read() for i, n in enumerate(NAMES)]


def _tables(table: dict, where: str = ""):
    for key, value in table.items():
        if isinstance(value, dict):
            yield f"{where}{key}", value
            yield from _tables(value, f"{where}{key}.")


def _build(merged: dict) -> None:
    call(mobman.Arm.from_dh_config, merged)
    call(mobman.SkidSteer.from_config, merged)
    for where, table in _tables(merged):
        for cls in OPTIONS:
            call(cls.from_dict, table, where)


def TestOneInput(data: bytes) -> None:
    if not data:
        return
    name = NAMES[data[0] % len(NAMES)]
    modes = [None] + config.modes(name)
    mode = modes[(data[0] // len(NAMES)) % len(modes)]
    with open(_FILE, "wb") as f:
        f.write(data[1:])
    merged = call(config.load, name, _FILE, mode)
    if merged is not None:
        _build(merged)

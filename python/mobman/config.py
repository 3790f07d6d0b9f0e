"""Configuration: the data files in mobman/data are the only defaults.

A scenario's configuration is its TOML file in mobman/data, then the named
variant chosen with --mode ([modes.<name>] of the same file: a table of
overrides), then the user's file (--config). Every override is checked
against the defaults: an unknown key or a value of the wrong type is refused
with the key's path. The scenarios then build the typed options of the C++
core from the merged tables (`Options.from_dict(table, where)` of the
mobman._core classes, declared once in C++), which check every value against
its declared domain and name the key in their errors.
"""
from __future__ import annotations

import copy
import os
import tomllib
from functools import lru_cache
from importlib import resources

from mobman.toml_file import read_toml

DATA = resources.files("mobman") / "data"
MODES = "modes"


@lru_cache(maxsize=None)
def _parsed(name: str) -> dict:
    with (DATA / name).open("rb") as f:
        return tomllib.load(f)


def defaults(name: str) -> dict:
    """The parsed data file mobman/data/<name> (a fresh copy)."""
    return copy.deepcopy(_parsed(name))


def modes(name: str) -> list[str]:
    """The named variants of a data file, in file order."""
    return list(_parsed(name).get(MODES, {}))


def load(name: str, user_file: str | os.PathLike | None = None, mode: str | None = None) -> dict:
    """The defaults of `name`, with the variant `mode` and then the user's file applied."""
    config = defaults(name)
    variants = config.pop(MODES, {})
    if mode is not None:
        if mode not in variants:
            raise ValueError(f"{name}: --mode must be one of {list(variants)}, got {mode!r}" if variants
                             else f"{name}: has no modes, got --mode {mode!r}")
        merge(config, variants[mode], f"{MODES}.{mode}.")
    if user_file is not None:
        merge(config, read_toml(user_file), "")
    return config


def merge(base: dict, override: dict, prefix: str = "") -> None:
    """Applies `override` to `base` in place; unknown keys and wrong types raise ValueError naming the key."""
    for key, value in override.items():
        where = f"{prefix}{key}"
        if key not in base:
            raise ValueError(f"config: unknown key '{where}'; allowed: {sorted(base)}")
        if isinstance(base[key], dict):
            if not isinstance(value, dict):
                raise ValueError(f"config: '{where}' must be a table")
            merge(base[key], value, where + ".")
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


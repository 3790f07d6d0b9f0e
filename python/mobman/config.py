"""Configuration: the data files in mobman/data are the only defaults.

A scenario's configuration is its TOML file in mobman/data, then the named
variant chosen with --mode ([modes.<name>] of the same file: a table of
overrides), then the user's file (--config). Every override is checked
against the defaults: an unknown key or a value of the wrong type is refused
with the key's path. The scenarios then build the typed options of the C++
core from the merged tables (`Options.from_dict(table, where)` of the
mobman._core classes, declared once in C++), which check every value against
its declared domain and name the key in their errors. The keys a scenario
reads itself are declared as Key (a kind and a mobman._core.options.Domain,
the domains of the C++ options) and read with settings(), so that their
check and message are those of the options. When the scenario puts values of
several tables into one options struct, renamed() makes its errors name the
table the user wrote.

Overrides: load() records every key that a mode or the user's file set
(given()); a scenario that would replace such a key with a value of its own
refuses it instead (refuse_override()), so that nothing the user wrote is
silently ignored.
"""
from __future__ import annotations

import copy
import os
from contextlib import contextmanager
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

from mobman._core.options import Domain
from mobman.toml_file import parse_toml, read_toml

DATA = resources.files("mobman") / "data"
MODES = "modes"
INHERIT = "inherit"  # [inherit] "dotted.destination" = "other.toml:dotted.source"


@lru_cache(maxsize=None)
def _parsed(name: str) -> dict:
    return parse_toml((DATA / name).read_bytes(), f"mobman/data/{name}")


def defaults(name: str) -> dict:
    """The parsed data file mobman/data/<name> (a fresh copy), with the tables and keys it takes from
    other data files ([inherit]: one home for every default; what the file sets itself wins)."""
    config = copy.deepcopy(_parsed(name))
    for destination, source in config.pop(INHERIT, {}).items():
        file, _, path = source.partition(":")
        value = defaults(file)
        for key in path.split("."):
            value = value[key]
        *tables, last = destination.split(".")
        table = config
        for key in tables:
            table = table.setdefault(key, {})
        table[last] = _filled(table[last], value) if last in table else value
    return config


def _filled(own, inherited):
    """own, with what it lacks taken from inherited (tables recursively)."""
    if not (isinstance(own, dict) and isinstance(inherited, dict)):
        return own
    return {**inherited, **{k: _filled(v, inherited.get(k)) for k, v in own.items()}}


def modes(name: str) -> list[str]:
    """The named variants of a data file, in file order."""
    return list(_parsed(name).get(MODES, {}))


class Config(dict):
    """A scenario's merged tables, which also know the keys a mode or the user set (given)."""

    given: frozenset[str] = frozenset()


def load(name: str, user_file: str | os.PathLike | None = None, mode: str | None = None,
         overrides: dict | None = None) -> Config:
    """The defaults of `name`, with the variant `mode`, then the user's file, then `overrides` (a table as the
    user's file: the values of a sample of mobman sweep) applied."""
    config = Config(defaults(name))
    variants = config.pop(MODES, {})
    given: set[str] = set()
    if mode is not None:
        if mode not in variants:
            raise ValueError(f"{name}: --mode must be one of {list(variants)}, got {mode!r}" if variants
                             else f"{name}: has no modes, got --mode {mode!r}")
        merge(config, variants[mode], f"{MODES}.{mode}.")
        given |= set(_leaves(variants[mode]))
    if user_file is not None:
        user = read_toml(user_file)
        merge(config, user, "")
        given |= set(_leaves(user))
    if overrides:
        merge(config, overrides, "")
        given |= set(_leaves(overrides))
    config.given = frozenset(given)
    return config


def _leaves(table: dict, prefix: str = ""):
    """The dotted paths of the values (not tables) of a table."""
    for key, value in table.items():
        if isinstance(value, dict):
            yield from _leaves(value, f"{prefix}{key}.")
        else:
            yield f"{prefix}{key}"


def refuse_override(config: dict, key: str, why: str) -> None:
    """ValueError if a mode or the user set `key`, which the scenario replaces (`why`: by what)."""
    if key in getattr(config, "given", ()):
        raise ValueError(f"{key}: not used {why}; remove it (the scenario would ignore it)")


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
                raise ValueError(f"config: '{where}' must be {_kind_text(base[key])}, got {value!r}")
            base[key] = value


def _same_kind(default, value) -> bool:
    """value may replace default: a bool for a bool, a number (not a bool) for a number, a list whose every entry
    may replace the default's first entry for a list (so that no true hides among numbers), else the same type."""
    if isinstance(default, bool) or isinstance(value, bool):
        return isinstance(default, bool) and isinstance(value, bool)
    if isinstance(default, (int, float)):
        return isinstance(value, (int, float))
    if isinstance(default, list) and default:
        return isinstance(value, list) and all(_same_kind(default[0], x) for x in value)
    return isinstance(value, type(default))


def _kind_text(default) -> str:
    if isinstance(default, list) and default:
        return f"a list of {_kind_text(default[0])}"
    return type(default).__name__



@dataclass(frozen=True)
class Key:
    """A key a scenario reads itself: a number, an integer or a vector of `size` numbers, each in `domain`."""

    domain: Domain
    kind: str = "number"
    size: int = 0

    def read(self, value, key: str):
        """value checked against the declaration; ValueError 'key: must be ...' (the options' wording)."""
        if self.kind == "vector":
            return self.domain.vector(value, key, self.size)
        return getattr(self.domain, self.kind)(value, key)


def number(domain: Domain) -> Key:
    return Key(domain)


def integer(domain: Domain) -> Key:
    return Key(domain, "integer")


def vector(size: int, domain: Domain | None = None) -> Key:
    return Key(domain or Domain.finite(), "vector", size)


def join(where: str, key: str) -> str:
    return f"{where}.{key}" if where else key


def settings(table: dict, declared: dict[str, Key], where: str = "") -> dict:
    """The declared keys of `table` (at `where`), each read through its declaration."""
    return {key: decl.read(table[key], join(where, key)) for key, decl in declared.items()}


@contextmanager
def renamed(sources: dict[str, str]):
    """Errors of an options struct put together from several tables name the key the user wrote: a message
    'path.key: ...' whose path starts with a key of `sources` (the struct's path) names its value (the TOML
    path) instead; the longest match wins."""
    try:
        yield
    except (ValueError, TypeError) as e:
        message = str(e)
        key, sep, rest = message.partition(": ")
        for prefix in sorted(sources, key=len, reverse=True):
            if sep and (key == prefix or key.startswith(prefix + ".") or key.startswith(prefix + "[")):
                raise type(e)(f"{sources[prefix]}{key[len(prefix):]}: {rest}") from None
        raise

"""The fuzz harnesses' common oracle (docs/fuzzing.md).

A call may raise only the documented errors; anything else, a crash, a hang
or a non-finite output for finite input is a finding. A finding of a kind
named in MOBMAN_FUZZ_KNOWN (comma-separated, e.g. "nonfinite,OverflowError")
is printed once and the run goes on, so that a long run on a branch where
that kind is still open can look for others; every other finding stops the
run (atheris saves the input as crash-<sha1>).
"""
from __future__ import annotations

import os
import sys
import tempfile

import numpy as np

import mobman

# ModelError is a ValueError; UnicodeError is one too, but it hides the
# real message (the file's name, the position), so it is a finding.
ALLOWED = (ValueError, TypeError, MemoryError, mobman.ModelError)
NOT_ALLOWED = (UnicodeError,)
KNOWN = {k for k in os.environ.get("MOBMAN_FUZZ_KNOWN", "").split(",") if k}
_reported: set[str] = set()
# The harnesses' input files: in memory where there is /dev/shm (writing a
# disk file per execution costs more than the execution).
SCRATCH = tempfile.mkdtemp(prefix="mobman-fuzz-", dir="/dev/shm" if os.path.isdir("/dev/shm") else None)


class Finding(Exception):
    """An outcome the documentation does not allow (kind: a short name of its class)."""

    def __init__(self, kind: str, message: str):
        super().__init__(f"[{kind}] {message}")
        self.kind = kind


def report(kind: str, message: str) -> None:
    """Raises the finding, unless its kind is known (then printed once)."""
    if kind not in KNOWN:
        raise Finding(kind, message[:400])
    if kind not in _reported:
        _reported.add(kind)
        print(f"fuzz: known finding [{kind}] {message[:400]}", file=sys.stderr)


def call(fn, *args, **kwargs):
    """fn(*args, **kwargs), or None if it raised an allowed error."""
    try:
        return fn(*args, **kwargs)
    except NOT_ALLOWED as e:
        report(type(e).__name__, f"{getattr(fn, '__name__', fn)}: {e!r}")
    except ALLOWED:
        return None
    except Finding:
        raise
    except Exception as e:  # noqa: BLE001 -- every other error is the finding
        report(type(e).__name__, f"{getattr(fn, '__name__', fn)}: {e!r}")
    return None


def floats_of(value):
    """Every float array or number in a result (tuples, lists and dicts opened)."""
    if isinstance(value, dict):
        value = list(value.values())
    if isinstance(value, (tuple, list)):
        for v in value:
            yield from floats_of(v)
    elif isinstance(value, (float, np.floating)):
        yield np.asarray(value)
    elif isinstance(value, np.ndarray) and value.dtype.kind in "fc":
        yield value


def expect_finite(value, what: str) -> None:
    """Reports a non-finite number in a result as a finding."""
    for a in floats_of(value):
        if not np.all(np.isfinite(a)):
            report("nonfinite", f"{what}: non-finite output for finite input")

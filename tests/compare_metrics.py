#!/usr/bin/env python3
"""Compare the metrics.json trees of two `mobman demo` runs.

    python tests/compare_metrics.py BEFORE_DIR AFTER_DIR [--rtol R]
    python tests/compare_metrics.py --demo-ref GIT_REF [--rtol R]

Every metrics.json under BEFORE_DIR must have a twin under AFTER_DIR with the
same keys and the same values, except the timing fields (wall-clock and
per-step compute times, which measure the machine, not the model). With
--rtol 0 (the default) numbers must be identical bit for bit: a change that
only moves code must not change a single result.

--demo-ref REF runs the demo twice: once from a clean checkout of REF (built
into its own venv) and once with the current checkout's .venv, then
compares the two. That is the before/after check of a restructuring.
Exit status 0 when they agree, 1 with one line per difference otherwise.
"""
from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

# Keys that measure the machine: wall-clock times and control-step timings.
_TIMING_SUFFIXES = ("wall_time_s",)
_TIMING_PREFIXES = ("control_step_ns",)


def is_timing(key: str) -> bool:
    return key.endswith(_TIMING_SUFFIXES) or key.startswith(_TIMING_PREFIXES)


def differences(before, after, rtol: float, where: str = "") -> list[str]:
    """One line per value that differs (timing keys skipped)."""
    if isinstance(before, dict) and isinstance(after, dict):
        out = []
        for key in sorted(set(before) | set(after)):
            if is_timing(key):
                continue
            at = f"{where}.{key}" if where else key
            if key not in after:
                out.append(f"{at}: missing after")
            elif key not in before:
                out.append(f"{at}: new after")
            else:
                out.extend(differences(before[key], after[key], rtol, at))
        return out
    if isinstance(before, list) and isinstance(after, list):
        if len(before) != len(after):
            return [f"{where}: length {len(before)} -> {len(after)}"]
        out = []
        for i, (b, a) in enumerate(zip(before, after)):
            out.extend(differences(b, a, rtol, f"{where}[{i}]"))
        return out
    numbers = (int, float)
    if isinstance(before, numbers) and isinstance(after, numbers) and not isinstance(before, bool) \
            and not isinstance(after, bool):
        if before == after or (rtol > 0 and math.isclose(before, after, rel_tol=rtol, abs_tol=0.0)):
            return []
        return [f"{where}: {before!r} -> {after!r}"]
    return [] if before == after else [f"{where}: {before!r} -> {after!r}"]


def compare_dirs(before: Path, after: Path, rtol: float) -> list[str]:
    files = sorted(p.relative_to(before) for p in before.rglob("metrics.json"))
    if not files:
        return [f"{before}: no metrics.json"]
    out = []
    for rel in files:
        if not (after / rel).exists():
            out.append(f"{rel}: missing after")
            continue
        b, a = (json.loads((d / rel).read_text()) for d in (before, after))
        out.extend(f"{rel}: {line}" for line in differences(b, a, rtol))
    out.extend(f"{p.relative_to(after)}: new after" for p in sorted(after.rglob("metrics.json"))
               if not (before / p.relative_to(after)).exists())
    return out


def _run(cmd: list[str], cwd: Path) -> None:
    print("+", " ".join(cmd), f"(in {cwd})", flush=True)
    subprocess.run(cmd, cwd=cwd, check=True)


def demo_before_after(ref: str, work: Path) -> tuple[Path, Path]:
    """Runs `mobman demo` from a clean checkout of `ref` and from this checkout's .venv."""
    root = Path(__file__).resolve().parents[1]
    old = work / "before-src"
    _run(["git", "worktree", "add", "--detach", str(old), ref], root)
    try:
        _run([sys.executable, "-m", "venv", str(old / ".venv")], old)
        _run([str(old / ".venv/bin/pip"), "install", "-q", "."], old)
        _run([str(old / ".venv/bin/mobman"), "demo", "--out", str(work / "before")], old)
    finally:
        _run(["git", "worktree", "remove", "--force", str(old)], root)
    _run([str(root / ".venv/bin/mobman"), "demo", "--out", str(work / "after")], root)
    return work / "before", work / "after"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dirs", nargs="*", help="BEFORE_DIR AFTER_DIR")
    parser.add_argument("--demo-ref", help="git ref to run the demo from as 'before'")
    parser.add_argument("--rtol", type=float, default=0.0, help="relative tolerance (default 0: identical)")
    args = parser.parse_args(argv)
    if args.demo_ref:
        before, after = demo_before_after(args.demo_ref, Path(tempfile.mkdtemp(prefix="mobman-compare-")))
    elif len(args.dirs) == 2:
        before, after = map(Path, args.dirs)
    else:
        parser.error("give BEFORE_DIR AFTER_DIR or --demo-ref REF")
    diffs = compare_dirs(before, after, args.rtol)
    for line in diffs:
        print(line)
    n = len(list(before.rglob("metrics.json")))
    print(f"{n} metrics.json files compared: {'identical' if not diffs else f'{len(diffs)} differences'}"
          f"{'' if args.rtol == 0 else f' (rtol {args.rtol:g})'}", file=sys.stderr)
    return 0 if not diffs else 1


if __name__ == "__main__":
    sys.exit(main())

"""mobman command line: argparse only, no maths (docs/design.md, layers).

Every expected failure -- a bad value or file (ValueError, which includes
malformed TOML or URDF and undecodable bytes), a path that cannot be read or
written (OSError), a run too large for the memory (MemoryError) -- ends the
command with one line `mobman: error: ...` on stderr and exit status 2.
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from mobman import scenarios

PROG = "mobman"
EXIT_ERROR = 2  # argparse's status for a usage error: every refusal of the command line


class _Parser(argparse.ArgumentParser):
    """argparse whose usage errors (of the subcommands too) are one line, as every other error."""

    def error(self, message: str):
        self.exit(EXIT_ERROR, f"{PROG}: error: {message} (see {self.prog} --help)\n")


def _output_dir(path: str) -> Path:
    """--out as a directory that exists and is writable (created if missing)."""
    out = Path(path)
    if out.exists() and not out.is_dir():
        raise ValueError(f"--out: {path} exists and is not a directory")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise ValueError(f"--out: cannot create {path}: {e.strerror or e}") from None
    if not os.access(out, os.W_OK | os.X_OK):
        raise ValueError(f"--out: {path} is not writable")
    return out


def _info(args: argparse.Namespace) -> int:
    from mobman.arm import Arm
    from mobman.report import model_report

    if not args.urdf and (args.lock or args.without_below_tip):
        raise ValueError("--lock and --without-below-tip apply to --urdf")
    arm = (Arm.from_urdf(args.urdf, args.base_link, args.tip_link, locked=_locked(args.lock),
                         include_below_tip=not args.without_below_tip) if args.urdf else Arm.lwa3())
    print(model_report(arm))
    return 0


def _locked(pairs: list[str]) -> dict[str, float]:
    """--lock NAME=POSITION (repeatable) as {name: position}."""
    out = {}
    for pair in pairs:
        name, sep, value = pair.rpartition("=")
        if not sep or not name:
            raise ValueError(f"--lock: expected NAME=POSITION, got {pair!r}")
        try:
            out[name] = float(value)
        except ValueError:
            raise ValueError(f"--lock {name}: expected a number, got {value!r}") from None
    return out


def _run(args: argparse.Namespace) -> int:
    result = scenarios.run(args.name, config=args.config, out=_output_dir(args.out), mode=args.mode)
    print(result.summary_line())
    return 0


# The studies `mobman demo` runs (a few dozen samples each, on every core; docs/sweeps.md).
DEMO_STUDIES = ("mrac-robustness", "arm-mismatch")


def _demo(args: argparse.Namespace) -> int:
    out = _output_dir(args.out)
    results = scenarios.run_all(out=out)
    print(scenarios.summary_table(results))
    for r in results:
        if r.table:
            print(f"\n{r.name}:\n{r.table}")
    for name in DEMO_STUDIES:
        print(f"\nsweep {name}:\n{_demo_sweep(name, out / f'sweep-{name}')}")
    print(f"figures and metrics.json in {args.out}/")
    return 0


def _replay(args: argparse.Namespace) -> int:
    """DIR's replay.html (DIR may be the page itself) in the default browser; its path is printed either way."""
    import webbrowser

    page = Path(args.dir)
    if page.is_dir():
        page = page / "replay.html"
    if not page.is_file():
        raise ValueError(f"{args.dir}: no replay.html (a simulated scenario writes one: mobman run NAME --out DIR)")
    uri = page.resolve().as_uri()
    opened = False
    if not args.print_only:
        try:
            opened = webbrowser.open(uri)
        except webbrowser.Error:
            opened = False
    print(f"{'opened' if opened else 'replay'}: {page.resolve()}")
    return 0


def _demo_sweep(name: str, out: Path) -> str:
    """A shipped study run afresh into `out` (the demo's own directory: a previous demo's samples are replaced,
    not resumed, so that a changed study file runs as it is now)."""
    import shutil

    from mobman import sweep

    if out.exists():
        shutil.rmtree(out)
    return sweep.run(name, out).summary


def _sweep(args: argparse.Namespace) -> int:
    from mobman import sweep

    if args.samples is not None and args.samples < 1:
        raise ValueError(f"--samples: must be >= 1, got {args.samples}")
    if args.workers is not None and args.workers < 1:
        raise ValueError(f"--workers: must be >= 1, got {args.workers}")
    study = sweep.load(args.study, args.samples)
    out = _output_dir(args.out or str(Path("mobman-out") / f"sweep-{study.name}"))
    try:
        outcome = sweep.run(study, out, executor="dask-local" if args.cluster else "local", workers=args.workers,
                            scheduler=args.scheduler, progress=not args.quiet)
    except sweep.SweepIncomplete as e:
        raise ValueError(str(e)) from None
    print(outcome.summary)
    print(f"\n{outcome.ran} samples run in {outcome.wall_time_s:.1f} s; table {out}/samples.parquet, "
          f"summary {out}/summary.txt, figures: {', '.join(p.name for p in outcome.figures)}")
    return 0


def _message(error: BaseException) -> str:
    """The error as one line: what went wrong, never a traceback."""
    if isinstance(error, UnicodeDecodeError):  # a text (file, error message) that is not UTF-8
        text = (f"text that is not {error.encoding}: byte 0x{error.object[error.start]:02x} at offset "
                f"{error.start} ({error.reason})")
    elif isinstance(error, MemoryError):
        text = f"out of memory{': ' + str(error) if str(error) else ''} (reduce the size of the run)"
    elif isinstance(error, OSError) and error.strerror:
        text = f"{error.filename}: {error.strerror}" if error.filename else error.strerror
    else:
        text = str(error) or type(error).__name__
    return "; ".join(line.strip() for line in text.splitlines() if line.strip())


def main(argv: list[str] | None = None) -> int:
    parser = _Parser(prog=PROG, description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("info", help="print the arm model: DH table, masses, limits, reach")
    p.add_argument("--urdf", help="a URDF file instead of the packaged LWA3")
    p.add_argument("--base-link", default="base_link")
    p.add_argument("--tip-link", default="flange")
    p.add_argument("--lock", action="append", default=[], metavar="JOINT=POSITION",
                   help="position [rad, m] of a joint off the chain or above the base (default 0); repeatable")
    p.add_argument("--without-below-tip", action="store_true",
                   help="leave out what hangs below the tip link (default: merged into the last body)")
    p.set_defaults(func=_info)

    p = sub.add_parser("run", help="run one scenario")
    p.add_argument("name", choices=scenarios.names())
    p.add_argument("--config", help="TOML file overriding the scenario's defaults")
    p.add_argument("--mode", help="scenario mode, where the scenario has modes")
    p.add_argument("--out", default="mobman-out", help="output directory (default: mobman-out)")
    p.set_defaults(func=_run)

    p = sub.add_parser("demo", help="run every scenario into --out and print a summary table")
    p.add_argument("--out", default="mobman-out")
    p.set_defaults(func=_demo)

    p = sub.add_parser("replay", help="open the 3-D replay page of a finished run (DIR/replay.html)")
    p.add_argument("dir", metavar="DIR", help="a run's output directory, e.g. mobman-out/arm-hold")
    p.add_argument("--print", dest="print_only", action="store_true",
                   help="only print the page's path (also what happens where there is no browser)")
    p.set_defaults(func=_replay)
    p = sub.add_parser("sweep", help="a Monte Carlo robustness study: samples of a scenario under uncertainty "
                                     "(docs/sweeps.md)")
    p.add_argument("study", help="the study file (TOML), or the name of a shipped one: mrac-robustness, arm-mismatch")
    p.add_argument("--samples", type=int, help="the number of draws (default: the study's)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="ADDR", help="run on this Dask scheduler (tcp://HOST:PORT)")
    where.add_argument("--cluster", choices=["local"], help="start a Dask LocalCluster and run on it")
    p.add_argument("--workers", type=int, help="processes of the local pool or the LocalCluster (default: every core)")
    p.add_argument("--out", help="output directory (default: mobman-out/sweep-STUDY); a rerun into it resumes")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=_sweep)

    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except (ValueError, OSError, MemoryError) as e:  # UnicodeDecodeError is a ValueError
        print(f"mobman: error: {_message(e)}", file=sys.stderr)
        return EXIT_ERROR
    except KeyboardInterrupt:
        print("mobman: error: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())

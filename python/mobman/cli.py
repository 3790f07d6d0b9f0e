"""mobman command line: argparse only, no maths (docs/design.md, layers)."""
from __future__ import annotations

import argparse
import sys

from mobman import scenarios


def _info(args: argparse.Namespace) -> int:
    from mobman.arm import Arm
    from mobman.report import model_report

    arm = Arm.from_urdf(args.urdf, args.base_link, args.tip_link) if args.urdf else Arm.lwa3()
    print(model_report(arm))
    return 0


def _run(args: argparse.Namespace) -> int:
    result = scenarios.run(args.name, config=args.config, out=args.out, mode=args.mode)
    print(result.summary_line())
    return 0


def _demo(args: argparse.Namespace) -> int:
    results = scenarios.run_all(out=args.out)
    print(scenarios.summary_table(results))
    print(f"figures and metrics.json in {args.out}/")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="mobman", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("info", help="print the arm model: DH table, masses, limits, reach")
    p.add_argument("--urdf", help="a URDF file instead of the packaged LWA3")
    p.add_argument("--base-link", default="base_link")
    p.add_argument("--tip-link", default="flange")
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

    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except ValueError as e:
        print(f"mobman: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())

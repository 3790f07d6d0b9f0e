"""One control period of each whole-body resolver in the scenario's own 1 kHz loop.

    taskset -c 1 .venv/bin/python bench/whole_body_resolvers.py [--duration 40] [--rounds 3]

Runs `mobman run whole-body`'s simulation (the default helix, data/whole_body.toml)
once per resolver per round, the resolvers interleaved within a round so that the
host's changing speed reaches them all alike, and prints per resolver the step's
p50 and p99 (the run's monotonic-clock `step_ns`) of its best round, the spread
of p50 over the rounds, and the run's wall time. bench/RESULTS.md records them.
"""
import argparse

import numpy as np

from mobman import config
from mobman.scenarios import whole_body

KINDS = ["pinv", "wpinv", "dls", "priority", "rg", "pg", "qp"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=40.0, help="simulated seconds per run")
    parser.add_argument("--rounds", type=int, default=3, help="runs per resolver, interleaved")
    args = parser.parse_args()
    defaults = config.load(whole_body.DEFAULTS)
    defaults.pop(config.MODES, None)
    mm = whole_body.robot_of(defaults)
    runs: dict[str, list[tuple[float, float, float]]] = {kind: [] for kind in KINDS}
    for _ in range(args.rounds):
        for kind in KINDS:
            options = whole_body.options_of(dict(defaults, duration=args.duration))
            options.resolver_kind = kind
            _, log, wall = whole_body.simulate(mm, options)
            steps = np.asarray(log["step_ns"]) / 1e3
            runs[kind].append((float(np.percentile(steps, 50)), float(np.percentile(steps, 99)), wall))
    print(f"{args.duration:g} s of the helix at 1 kHz, {args.rounds} interleaved rounds")
    print("resolver   p50 [us]  p99 [us]  p50 over rounds [us]  wall [s]")
    for kind, results in runs.items():
        p50, p99, wall = min(results)
        spread = [r[0] for r in results]
        print(f"{kind:9s} {p50:8.2f} {p99:9.2f}   {min(spread):6.2f} .. {max(spread):6.2f}   {wall:8.3f}")


if __name__ == "__main__":
    main()

"""Whole-body kinematic tracking of the mobile manipulator (seed §3.4,
(3.139)-(3.140), Fig 4.1's outer loop): the LWA3 on the RMP400 as one
kinematic robot at 1 kHz. A redundancy resolver (control/whole_body/) turns
the end-effector task into eta_d = [v, omega, qd_a]; the plant integrates it
through the skid-steer velocity map (with x_ICR) and the joint rates, and
enforces the wheel-speed, base-speed, joint-rate and joint-position limits
as a real drive does (plants/whole_body_kinematic_plant.hpp).

Modes (data/whole_body.toml [modes.*]): one per resolver -- pinv (the seed's
law (3.140)), wpinv, dls, priority, rg, pg, qp -- on the default task, a
helix (3.59) moved into reach, advancing along y for several arm reaches so
that the base must carry it; and corner, a 6-D path around a corner that the
base must turn with. The pinv run also runs the other resolvers on the same
task (no figures of their own) and compares them on one figure and in a
table, which `mobman demo` prints. Every run checks the seed's literal
(3.59), which is out of reach for the mobile manipulator too, and says why.
"""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from mobman import _core, plots
from mobman.mobile_manipulator import MobileManipulator
from mobman.scenarios import Result, require_ok, settle_time

NAME = "whole-body"
DEFAULTS = "whole_body.toml"
DEFAULT_MODE = "pinv"
RESOLVERS = ("pinv", "wpinv", "dls", "priority", "rg", "pg", "qp")
_SCENARIO_KEYS = ("settle_time", "literal_3_59", "robot")  # read here, not by the experiment
Options = _core.experiments.WholeBodyOptions

# (3.59): x = 1 + sin t, y = t, z = 2 + cos t [m], in the world
_LITERAL_3_59 = {"centre": [1.0, 0.0, 2.0], "velocity": [0.0, 1.0, 0.0], "amplitude": [1.0, 0.0, 1.0],
                 "phase": [0.0, 0.0, np.pi / 2], "angular_frequency": 1.0}


def options_of(config: dict):
    """The experiment's typed options from the configuration (without the scenario's own keys)."""
    return Options.from_dict({k: v for k, v in config.items() if k not in _SCENARIO_KEYS})


def robot_of(config: dict) -> MobileManipulator:
    return MobileManipulator.lwa3_rmp400() if config.get("robot", "lwa3_rmp400") == "lwa3_rmp400" else \
        MobileManipulator.from_toml(config["robot"])


def literal_3_59_reach(mm: MobileManipulator, config: dict) -> dict:
    """The reach report of the seed's literal helix (never simulated: it is out of reach)."""
    lit = config["literal_3_59"]
    task = dict(config["task"], kind="helix", helix=dict(config["task"]["helix"], **_LITERAL_3_59,
                                                         orientation_rpy=lit["orientation_rpy"]))
    options = options_of(dict(config, task=task, duration=lit["duration"]))
    reach, run = _core.experiments.run_whole_body(mm, options)
    assert run is None or reach["feasible"]
    return reach


def simulate(mm: MobileManipulator, options) -> tuple[dict, dict | None, float]:
    """(reach, log or None when out of reach, wall time of the simulation [s])."""
    start = time.perf_counter()
    reach, run = _core.experiments.run_whole_body(mm, options)
    wall = time.perf_counter() - start
    if run is None:
        return reach, None, wall
    require_ok(run, NAME, "check the resolver's gains (resolver.*)")
    log = run.log
    log["t_end"] = run.t_end
    return reach, log, wall


def joint_limit_margin(mm: MobileManipulator, q_a: np.ndarray) -> np.ndarray:
    """min over the joints of the distance to the nearer limit [rad], per sample (joints with finite limits)."""
    lo, hi = mm.arm.joint_limits
    finite = np.isfinite(lo) & np.isfinite(hi)
    margin = np.minimum(q_a - lo, hi - q_a)[:, finite]
    return margin.min(axis=1) if margin.size else np.full(len(q_a), np.inf)


def commanded_wheel_speeds(mm: MobileManipulator, eta_d: np.ndarray) -> np.ndarray:
    """(n, 2) left and right wheel speeds [rad/s] of the commanded (v, omega)."""
    return mm.base.wheel_speeds(eta_d[:, 0], eta_d[:, 1])


def metrics_of(log: dict, mm: MobileManipulator, settle: float) -> dict:
    t = log["t"]
    late = t >= settle
    e = log["pose_error"]
    position = np.linalg.norm(e[:, :3], axis=1)
    orientation = np.linalg.norm(e[:, 3:], axis=1)
    q = log["q"]
    m = mm.arm.manipulability(q[:, 3:])
    margin = joint_limit_margin(mm, q[:, 3:])
    wheels = commanded_wheel_speeds(mm, log["eta_d"])
    base_step = np.linalg.norm(np.diff(q[:, :2], axis=0), axis=1)
    step_ns = log["step_ns"]
    return {
        "sim_time_s": float(log["t_end"]),
        "max_position_error_m": float(position[late].max()),
        "rms_position_error_m": float(np.sqrt(np.mean(position[late] ** 2))),
        "max_orientation_error_rad": float(orientation[late].max()),
        "initial_position_error_m": float(position[0]),
        "final_position_error_m": float(position[-1]),
        "min_manipulability": float(m.min()),
        "mean_manipulability": float(m.mean()),
        "min_joint_limit_margin_rad": float(margin.min()),
        "max_wheel_speed_ratio": float(np.abs(wheels).max() / mm.limits.wheel_speed),
        "base_path_length_m": float(base_step.sum()),
        "base_heading_change_rad": float(q[-1, 2] - q[0, 2]),
        "singular_fraction": float(np.mean(log["singular"] > 0)),
        "rate_scaled_fraction": float(np.mean(log["rate_scale"] < 1.0)),
        "qp_unsolved_steps": int(np.sum(log["qp_solved"] == 0)),
        "control_step_ns_p50": float(np.percentile(step_ns, 50)),
        "control_step_ns_p99": float(np.percentile(step_ns, 99)),
        "metrics_after_s": settle,
    }


def _headline(metrics: dict) -> str:
    return (f"max |e_p| {metrics['max_position_error_m']:.1e} m, |e_R| {metrics['max_orientation_error_rad']:.1e} "
            f"rad, min w {metrics['min_manipulability']:.3f}, joint margin "
            f"{metrics['min_joint_limit_margin_rad']:.2f} rad, step p50 {metrics['control_step_ns_p50'] / 1e3:.1f} us")


def comparison_table(rows: dict[str, dict]) -> str:
    """One line per resolver: errors, manipulability, joint-limit margin, step time."""
    head = (f"{'resolver':<9} {'max e_p m':>10} {'rms e_p m':>10} {'max e_R rad':>11} {'min w':>7} "
            f"{'margin rad':>10} {'wheel/lim':>9} {'base m':>7} {'step p50 us':>11} {'p99 us':>8}")
    lines = [head, "-" * len(head)]
    for name, m in rows.items():
        lines.append(f"{name:<9} {m['max_position_error_m']:>10.2e} {m['rms_position_error_m']:>10.2e} "
                     f"{m['max_orientation_error_rad']:>11.2e} {m['min_manipulability']:>7.4f} "
                     f"{m['min_joint_limit_margin_rad']:>10.3f} {m['max_wheel_speed_ratio']:>9.2f} "
                     f"{m['base_path_length_m']:>7.2f} {m['control_step_ns_p50'] / 1e3:>11.2f} "
                     f"{m['control_step_ns_p99'] / 1e3:>8.2f}")
    return "\n".join(lines)


def run(config: dict, out: Path, mode: str | None) -> Result:
    mode = mode or DEFAULT_MODE
    mm = robot_of(config)
    options = options_of(config)
    settle = settle_time(config)
    literal = literal_3_59_reach(mm, config)
    reach, log, wall = simulate(mm, options)
    kind = options.resolver_kind
    metrics = {
        "mode": mode,
        "resolver": kind,
        "task": options.task.kind,
        "feasible": bool(reach["feasible"]),
        "reach": reach,
        "literal_3_59_feasible": bool(literal["feasible"]),
        "literal_3_59_reason": literal["summary"],
        "simulation_wall_time_s": wall,
    }
    if log is None:
        metrics["sim_time_s"] = 0.0
        return Result(f"{NAME}-{mode}", metrics, [], f"{mode}: not simulated, {reach['summary']}")
    metrics.update(metrics_of(log, mm, settle))
    title = f"{kind} on the {options.task.kind} task"
    figures = plots.whole_body_figures(mm, log, out, title)
    result = Result(f"{NAME}-{mode}", metrics, [str(f) for f in figures], f"{kind}: {_headline(metrics)}",
                    replay=(mm, log))
    if kind == DEFAULT_MODE and mode == DEFAULT_MODE:
        logs, rows = {kind: log}, {kind: dict(metrics_of(log, mm, settle), simulation_wall_time_s=wall)}
        for other in RESOLVERS:
            if other == kind:
                continue
            _, other_log, other_wall = simulate(mm, options.replace(resolver_kind=other))
            logs[other] = other_log
            rows[other] = dict(metrics_of(other_log, mm, settle), simulation_wall_time_s=other_wall)
        metrics["comparison"] = rows
        result.table = comparison_table(rows)
        (out / "comparison.txt").write_text(result.table + "\n")
        result.figures.append(str(plots.whole_body_comparison(mm, logs, out / "whole_body_comparison.png",
                                                              f"Every resolver on the {options.task.kind} task")))
    return result

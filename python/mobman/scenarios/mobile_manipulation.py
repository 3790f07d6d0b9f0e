"""The seed's adaptive whole-body loop (Fig 4.1, §4.1): the LWA3 on the RMP400 as one
dynamic robot (the coupled plant, plants/whole_body_plant.hpp) carrying the helix task of the
whole-body scenario, picking up a payload at the flange at t1 and putting it down at t2, at 1 kHz.
The controller (control/whole_body/mobile_manipulation_controller.hpp): the resolver (3.140) on a
reference configuration, Kanayama's law and the consistent-mode MRAC on the base, whose m and J
change as the arm moves and as the payload comes and goes, and computed torque on the moving base
for the arm.

Modes (data/mobile_manipulation.toml [modes.*]): adaptive (m_hat, J_hat adapted from the bare
base's values), nominal (frozen there), oracle (the true m(t), J(t)). The adaptive run also runs
the other two (no figures of their own) and prints the three side by side.
"""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from mobman import _core, plots
from mobman.metrics import reconvergence_time, rms
from mobman.config import DATA, Domain, Key, settings
from mobman.mobile_manipulator import MobileManipulator
from mobman.scenarios import Result, require_ok, settle_time
from mobman.toml_file import parse_toml

NAME = "mobile-manipulation"
DEFAULTS = "mobile_manipulation.toml"
MODES = ("adaptive", "nominal", "oracle")
_SCENARIO_KEYS = ("settle_time", "reconverge_band", "robot")  # read here, not by the experiment
_DECLARED = {"reconverge_band": Key(Domain(0.0, 1.0, lower_open=True, upper_open=True))}
Options = _core.experiments.MobileManipulationOptions


def options_of(config: dict):
    return Options.from_dict({k: v for k, v in config.items() if k not in _SCENARIO_KEYS})


def robot_of(config: dict) -> MobileManipulator:
    """The robot file of [robot] with its mount's position replaced by mount_xyz."""
    table = config["robot"]
    robot = parse_toml((DATA / table["file"]).read_bytes(), table["file"])
    robot["mount"] = dict(robot["mount"], xyz=table["mount_xyz"])
    return MobileManipulator.from_config(robot, Path(str(DATA)), "robot")


def simulate(mm: MobileManipulator, options) -> tuple[dict, float]:
    start = time.perf_counter()
    run = _core.experiments.run_mobile_manipulation(mm, options)
    wall = time.perf_counter() - start
    require_ok(run, NAME, "check the controller's gains (controller.*)")
    log = run.log
    log["t_end"] = run.t_end
    log["ee_position"] = mm.fk(log["q"])[:, :3, 3]
    return log, wall


def metrics_of(log: dict, mm: MobileManipulator, config: dict) -> dict:
    t = log["t"]
    late = t >= settle_time(config)
    ee = np.linalg.norm(log["ee_position"] - log["desired_position"], axis=1)
    q, q_d = log["q"], log["reference_configuration"]
    base = np.linalg.norm(q[:, :2] - q_d[:, :2], axis=1)
    x_icr = config["controller"]["x_icr"]
    m, I = log["mass"], log["yaw_inertia"]
    m_hat, J_hat = log["estimates"][:, 0], log["estimates"][:, 1]
    I_hat = J_hat - m_hat * x_icr ** 2
    m_rel, I_rel = (m_hat - m) / m, (I_hat - I) / I
    payload = config["payload"]
    events = [payload["pick_time"], payload["release_time"]]
    ends = [events[1], float(t[-1]) + 1e-9]
    band = settings(config, _DECLARED)["reconverge_band"]
    step_ns = log["step_ns"]
    v_y, omega = log["nu"][late, 1], log["nu"][late, 2]  # B's lateral velocity and yaw rate
    return {
        "sim_time_s": float(log["t_end"]),
        "max_ee_position_error_m": float(ee[late].max()),
        "rms_ee_position_error_m": rms(ee[late]),
        "rms_base_tracking_error_m": rms(base[late]),
        "rms_arm_joint_error_rad": rms(q[late, 3:] - q_d[late, 3:]),
        "rms_ee_position_error_after_events_m": [rms(ee[(t >= a) & (t < b)]) for a, b in zip(events, ends)],
        "rms_base_tracking_error_after_events_m": [rms(base[(t >= a) & (t < b)]) for a, b in zip(events, ends)],
        "rms_m_error_pct": 100.0 * rms(m_rel),
        "rms_I_error_pct": 100.0 * rms(I_rel),
        "reconverge_time_s": [reconvergence_time(t, m_hat, m, a, b, band) for a, b in zip(events, ends)],
        "payload_events_s": events,
        "m_range_kg": [float(m.min()), float(m.max())],
        # where the plant's base really turned: the least-squares x of v_y = -x omega (3.87), against the
        # controller's controller.x_icr
        "plant_x_icr_m": float(-np.dot(v_y, omega) / np.dot(omega, omega)),
        "I_range_kg_m2": [float(I.min()), float(I.max())],
        "max_joint_torque_ratio": float(np.max(np.abs(log["joint_torque"]) / mm.arm.torque_limits)),
        # the two motors of a side share its current (3.68)-(3.70)
        "max_wheel_torque_ratio": float(np.abs(log["side_torque"] / 2).max() / mm.base.peak_wheel_torque),
        "min_tip_over_margin_m": float(log["tip_margin"].min()),
        "control_step_ns_p50": float(np.percentile(step_ns, 50)),
        "control_step_ns_p99": float(np.percentile(step_ns, 99)),
        "control_step_ns_p999": float(np.percentile(step_ns, 99.9)),
        "metrics_after_s": settle_time(config),
    }


def comparison_table(rows: dict) -> str:
    keys = [("rms_ee_position_error_m", "EE rms m", ".4f"), ("max_ee_position_error_m", "EE max m", ".4f"),
            ("rms_base_tracking_error_m", "base rms m", ".4f"), ("rms_m_error_pct", "m err %", ".1f"),
            ("rms_I_error_pct", "I err %", ".1f"), ("max_wheel_torque_ratio", "wheel/lim", ".2f"),
            ("control_step_ns_p99", "step p99 ns", ".0f")]
    lines = [f"{'mode':<9}" + "".join(f"{label:>12}" for _, label, _ in keys)]
    for mode, m in rows.items():
        lines.append(f"{mode:<9}" + "".join(f"{m[k]:>12{fmt}}" for k, _, fmt in keys))
    return "\n".join(lines)


def run(config: dict, out: Path, mode: str | None) -> Result:
    parameters = config["controller"]["parameters"]  # the mode's, or a sweep's draw
    mm = robot_of(config)
    options = options_of(config)
    log, wall = simulate(mm, options)
    metrics = dict(mode=parameters, simulation_wall_time_s=wall, **metrics_of(log, mm, config))
    title = f"{parameters}: {options.controller.resolver_kind} on the {options.task.kind} task, payload at the flange"
    figures = plots.mobile_manipulation_figures(mm, log, config, out, title, animation=parameters == "adaptive")
    headline = (f"{parameters}: EE rms {metrics['rms_ee_position_error_m']:.3f} m, base rms "
                f"{metrics['rms_base_tracking_error_m']:.3f} m, m err {metrics['rms_m_error_pct']:.1f} %, "
                f"I err {metrics['rms_I_error_pct']:.1f} %")
    result = Result(f"{NAME}-{parameters}", metrics, [str(f) for f in figures], headline, replay=(mm, log))
    if mode == "adaptive" and parameters == "adaptive":  # `mobman run/demo`'s adaptive mode: the three side by side
        rows = {parameters: dict(metrics)}
        for other in MODES[1:]:
            other_log, _ = simulate(mm, options_of(dict(config, controller=dict(config["controller"],
                                                                                 parameters=other))))
            rows[other] = metrics_of(other_log, mm, config)
        metrics["comparison"] = rows
        result.table = comparison_table(rows)
        (out / "comparison.txt").write_text(result.table + "\n")
    return result

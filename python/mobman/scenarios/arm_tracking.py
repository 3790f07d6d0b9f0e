"""Computed-torque trajectory tracking of the LWA3 arm in simulation (seed
§3.2.7-3.2.8, Figs 3.6-3.14), corrected as in docs/seed-errata.md: the
controller (3.60)-(3.61) with C(q, qd) qd (erratum 6) drives the true arm
(forward dynamics, joint friction, optional disturbance, peak-torque
saturation) along a flange path turned into joint references by the
closed-form IK at a constant arm angle.

Modes:
  computed-torque  the default configuration: exact model, no noise;
  pd-gravity       PD + gravity compensation with the same per-joint natural
                   frequency and damping (gains scaled by diag M(q_0)): no
                   inertial feed-forward, visibly worse;
  mismatch         computed torque on a model whose link masses are
                   [modes.mismatch.model] mass_scale of the true ones (10 % off).
The modes are named variants of data/arm_tracking.toml ([modes.*]).
Every run also checks the seed's literal path (3.59), which is out of reach
(erratum 9), and reports why (metrics literal_3_59_*); it is never simulated.
"""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from mobman import _core, plots
from mobman.arm import Arm
from mobman.config import renamed
from mobman.scenarios import Result, require_ok, run_length, settle_time

NAME = "arm-tracking"
DEFAULTS = "arm_tracking.toml"
DEFAULT_MODE = "computed-torque"
_SCENARIO_KEYS = ("settle_time", "literal_3_59")  # read here, not by the experiment
Options = _core.experiments.ArmTrackingOptions

# (3.59): x = 1 + sin t, y = t, z = 2 + cos t [m]
_LITERAL_3_59 = {"centre": [1.0, 0.0, 2.0], "velocity": [0.0, 1.0, 0.0], "amplitude": [1.0, 0.0, 1.0],
                 "phase": [0.0, 0.0, np.pi / 2], "angular_frequency": 1.0}


def literal_3_59_report(arm: Arm, config: dict) -> dict:
    """Feasibility of the seed's literal (3.59), in metres, from t = 0."""
    lit = config["literal_3_59"]
    length = run_length(lit["duration"], config["dt"], "literal_3_59")
    traj = dict(config["trajectory"], **_LITERAL_3_59, orientation_rpy=lit["orientation_rpy"])
    with renamed({"trajectory.orientation_rpy": "literal_3_59.orientation_rpy"}):
        path = _core.references.ArmPathOptions.from_dict(traj, "trajectory")
    return _core.experiments.arm_path_feasibility(arm, path, length.duration, length.dt)


def path_speed(trajectory: dict, duration: float, dt: float) -> float:
    """Largest flange speed |p'(t)| of a path over [0, duration] [m/s] (analytic derivative, sampled every dt)."""
    t = np.arange(0.0, duration + dt / 2, dt)[:, None]
    w = float(trajectory["angular_frequency"])
    v = np.asarray(trajectory["velocity"]) + w * np.asarray(trajectory["amplitude"]) * np.cos(
        w * t + np.asarray(trajectory["phase"]))
    return float(np.linalg.norm(v, axis=1).max())


def options_of(config: dict):
    """The experiment's typed options from the configuration (without the scenario's own keys)."""
    return Options.from_dict({k: v for k, v in config.items() if k not in _SCENARIO_KEYS})


def _simulate(arm: Arm, options) -> tuple[dict, dict | None, str]:
    """(report, log or None, status) of one run."""
    report, run = _core.experiments.run_arm_tracking(arm, options)
    if run is None:
        return report, None, "not_simulated"
    require_ok(run, NAME, "reduce dt or raise substeps or plant.friction_smoothing_velocity")
    log = run.log
    log["t_end"] = run.t_end
    return report, log, run.status


def metrics_of(log: dict, arm: Arm, settle_time: float) -> dict:
    """Tracking metrics of a simulate_arm_tracking log."""
    t = log["t"]
    late = t >= settle_time
    e = log["q_d"] - log["q"]
    ee = np.linalg.norm(log["ee_position"] - log["ee_desired"], axis=1)
    peak = arm.torque_limits
    return {
        "sim_time_s": float(log["t_end"]),
        "rms_joint_error_rad": np.sqrt(np.mean(e[late] ** 2, axis=0)).tolist(),
        "max_joint_error_rad": np.abs(e[late]).max(axis=0).tolist(),
        "max_ee_position_error_m": float(ee[late].max()),
        "rms_ee_position_error_m": float(np.sqrt(np.mean(ee[late] ** 2))),
        "initial_ee_position_error_m": float(ee[0]),
        "final_ee_position_error_m": float(ee[-1]),
        "max_torque_ratio": (np.abs(log["tau"]).max(axis=0) / peak).tolist(),
        "max_demand_ratio": (np.abs(log["tau_demand"]).max(axis=0) / peak).tolist(),
        "saturated_fraction": float(np.mean(np.any(np.abs(log["tau_demand"]) > peak, axis=1))),
        "max_velocity_ratio": (np.abs(log["qd"]).max(axis=0) / arm.velocity_limits).tolist(),
        "metrics_after_s": settle_time,
    }


def run(config: dict, out: Path, mode: str | None) -> Result:
    mode = mode or DEFAULT_MODE
    arm = Arm.lwa3()
    options = options_of(config)
    settle = settle_time(config)
    literal = literal_3_59_report(arm, config)
    start = time.perf_counter()
    report, log, status = _simulate(arm, options)
    sim_wall = time.perf_counter() - start
    controller, model = config["controller"], config["model"]
    metrics = {
        "mode": mode,
        "controller": controller["kind"],
        "mass_scale": model["mass_scale"],
        "feasible": bool(report["feasible"]),
        "violations": report["violations"],
        "feasibility": {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in report.items()
                        if k not in ("violations",)},
        "literal_3_59_feasible": bool(literal["feasible"]),
        "literal_3_59_reason": literal["summary"],
        "literal_3_59_max_out_of_reach_m": literal["max_out_of_reach_m"],
        "literal_3_59_violations": literal["violations"],
        "literal_3_59_flange_speed_m_s": path_speed(dict(config["trajectory"], **_LITERAL_3_59),
                                                    float(config["literal_3_59"]["duration"]), float(config["dt"])),
        "flange_speed_max_m_s": path_speed(config["trajectory"], float(config["duration"]), float(config["dt"])),
        "status": status,
        "simulation_wall_time_s": sim_wall,
    }
    if log is None:
        metrics["sim_time_s"] = 0.0
        headline = f"{mode}: not simulated, {report['summary'].splitlines()[0]}"
        return Result(f"{NAME}-{mode}", metrics, [], headline)
    metrics.update(metrics_of(log, arm, settle))
    exact_model = model["mass_scale"] == model["inertia_scale"] == model["friction_scale"] == 1.0
    title = ("computed torque, exact model" if controller["kind"] == "computed_torque" and exact_model
             else "PD + gravity compensation" if controller["kind"] == "pd_gravity"
             else f"computed torque, model masses x {model['mass_scale']:g}")
    figures = [
        plots.arm_ee_path(log, out / "arm_ee_path.png", title, arm=arm),
        plots.arm_joint_angles(log, out / "arm_joint_angles.png", title),
        plots.arm_joint_errors(log, out / "arm_joint_errors.png", title),
        plots.arm_torques(log, arm.torque_limits, out / "arm_torques.png", title),
    ]
    if not (controller["kind"] == "computed_torque" and exact_model):  # beside the exact computed-torque run
        exact = options.replace(controller=dict(options.controller.to_dict(), kind="computed_torque"),
                                model=dict(mass_scale=1.0, inertia_scale=1.0, friction_scale=1.0))
        base = _simulate(arm, exact)[1]
        be = np.linalg.norm(base["ee_position"] - base["ee_desired"], axis=1)
        metrics["max_ee_position_error_exact_computed_torque_m"] = float(be[base["t"] >= settle].max())
        figures.append(plots.arm_error_comparison({"computed torque, exact model": base, title: log},
                                                  out / "arm_error_comparison.png",
                                                  f"Flange position error: {title} vs exact computed torque"))
    first = literal["violations"][0] if literal["violations"] else None
    why = (f" ({first['kind']} at t = {first['time_s']:g} s, {first['value']:.2f} m)"
           if first and first["kind"] == "reach" else "")
    headline = (f"{mode}: max |e_ee| after {config['settle_time']:g} s {metrics['max_ee_position_error_m']:.2e} m, "
                f"peak |tau|/limit {max(metrics['max_torque_ratio']):.2f}; literal (3.59) "
                f"{'feasible' if literal['feasible'] else 'infeasible'}{why}")
    return Result(f"{NAME}-{mode}", metrics, [str(f) for f in figures], headline, replay=(arm, log))

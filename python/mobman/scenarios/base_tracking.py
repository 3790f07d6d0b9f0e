"""Trajectory tracking of the Segway RMP400 skid-steer base (seed §3.3.4-3.3.5,
Figs 3.23-3.25): the kinematic tracking law and the dynamic velocity
controller drive the free-body friction plant (or the constrained model)
through the electrical drive, on the seed's sine or any other reference."""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from mobman import _core, plots
from mobman.base import SkidSteer
from mobman.config import Domain, number, settings
from mobman.scenarios import Result, settle_time
from mobman.toml_file import read_toml

NAME = "base-tracking"
DEFAULTS = "base_tracking.toml"
# The controller's model relative to the true vehicle (friction too: the velocity loop divides by the model's).
MODEL = {key: number(Domain.positive()) for key in ("mass_scale", "inertia_scale", "friction_scale")}


def _vehicle(config: dict) -> SkidSteer:
    return SkidSteer.from_toml(config["vehicle"]) if config["vehicle"] else SkidSteer.rmp400()


def _reference(config: dict) -> tuple[dict, str]:
    """The chosen reference table and its key (errors in it name that key)."""
    name = config["reference"]
    if name == "file":
        path = config["reference_file"]
        if not path:
            raise ValueError("reference_file: needed by reference = 'file'")
        return read_toml(path, "reference_file"), str(path)
    refs = config["references"]
    if name not in refs:
        raise ValueError(f"reference: must be one of {sorted(refs) + ['file']}, got {name!r}")
    return refs[name], f"references.{name}"


def _check_references(config: dict) -> None:
    """Every [references.*] table, chosen or not, read through its declaration: a bad value in a table the run
    does not use is refused too, not silently ignored."""
    for name, table in config["references"].items():
        _core.references.BaseTrajectory.from_dict(dict(table), 0.0, f"references.{name}")


def _model(vehicle: SkidSteer, table: dict) -> SkidSteer:
    scales = settings(table, MODEL, "model")
    p = vehicle.params
    return vehicle.with_params(mass=p["mass"] * scales["mass_scale"],
                               yaw_inertia=p["yaw_inertia"] * scales["inertia_scale"],
                               mu_lateral=p["mu_lateral"] * scales["friction_scale"],
                               mu_longitudinal=p["mu_longitudinal"] * scales["friction_scale"])


def metrics_of(log: dict, vehicle: SkidSteer, settle_time: float) -> dict:
    """Tracking metrics of a simulate() log (errors of the guide point, body frame)."""
    t, e = log["t"], log["tracking_error"]
    pos = np.hypot(e[:, 0], e[:, 1])
    late = t >= settle_time
    slip = np.abs(log["lateral_slip"])
    w = log["body_velocity"][:, 2]
    turning = np.abs(w) > 0.05
    windows = {}
    edges = [0.0, 5.0, 10.0, 20.0, 50.0, float(t[-1]) + 1e-9]
    for a, b in zip(edges[:-1], edges[1:]):
        m = (t >= a) & (t < b)
        if m.any():
            windows[f"{a:g}-{min(b, t[-1]):.0f}s"] = float(pos[m].max())
    return {
        "status": log["status"],
        "sim_time_s": float(log["t_end"]),
        "rms_position_error_m": float(np.sqrt(np.mean(pos ** 2))),
        "max_position_error_m": float(pos.max()),
        "rms_heading_error_rad": float(np.sqrt(np.mean(e[:, 2] ** 2))),
        "initial_position_error_m": float(pos[0]),
        "final_position_error_m": float(pos[-1]),
        "rms_position_error_after_settle_m": float(np.sqrt(np.mean(pos[late] ** 2))),
        "max_position_error_after_settle_m": float(pos[late].max()),
        "max_heading_error_after_settle_rad": float(np.abs(e[late, 2]).max()),
        "max_position_error_by_window_m": windows,
        "max_wheel_torque_Nm": float(np.abs(log["wheel_torque"]).max()),
        "peak_wheel_torque_limit_Nm": vehicle.peak_wheel_torque,
        "continuous_wheel_torque_Nm": vehicle.continuous_wheel_torque,
        "max_current_A": float(np.abs(log["current"]).max()),
        "max_voltage_V": float(np.abs(log["voltage"]).max()),
        "max_lateral_slip_mps": float(slip.max()),
        "max_lateral_slip_after_settle_mps": float(slip[late].max()),
        "max_body_lateral_velocity_mps": float(np.abs(log["body_velocity"][:, 1]).max()),
        "constraint_residual_rms": float(np.sqrt(np.mean(log["constraint_residual"] ** 2))),
        "x_icr_median_m": float(np.median(log["x_icr"][turning])) if turning.any() else float("nan"),
        "x_icr_range_m": ([float(np.min(log["x_icr"][turning])), float(np.max(log["x_icr"][turning]))]
                          if turning.any() else []),
    }


def run(config: dict, out: Path, mode: str | None) -> Result:
    if mode is not None:
        raise ValueError(f"base-tracking: has no modes, got --mode {mode!r}")
    vehicle = _vehicle(config)
    model = _model(vehicle, config["model"])
    _check_references(config)
    reference, where = _reference(config)
    trajectory = _core.references.BaseTrajectory.from_dict(dict(reference), model.params["x_icr"], where)
    settle = settle_time(config)
    start = time.perf_counter()
    log = vehicle.simulate(trajectory, config["duration"], config["dt"], gains=config["controller"], model=model,
                           plant=config["plant"], integrator=config["integrator"], substeps=config["substeps"],
                           initial_pose=config["initial_pose"], initial_velocity=config["initial_velocity"])
    sim_wall = time.perf_counter() - start
    if log["status"] != "ok":
        raise ValueError(f"base-tracking: the simulation diverged (non-finite state) at t = {log['t'][-1]:.3f} s; "
                         "reduce dt or smooth_sign_gain, or raise substeps")
    metrics = metrics_of(log, vehicle, settle)
    metrics["reference"] = reference.get("type", "?")
    metrics["plant"] = config["plant"]
    metrics["simulation_wall_time_s"] = sim_wall
    p = vehicle.params
    title = f"{reference.get('type', '?')} reference, {config['plant'].replace('_', '-')} plant"
    figures = [
        plots.base_path(log, out / "base_path.png", title),
        plots.base_states(log, out / "base_states.png"),
        plots.base_errors(log, out / "base_errors.png", settle),
        plots.base_torques(log, vehicle.peak_wheel_torque, vehicle.continuous_wheel_torque,
                           p["gear_ratio"] * p["torque_constant"], out / "base_torques.png"),
        plots.base_icr(log, p["rear_axle"], p["front_axle"], model.params["x_icr"], out / "base_icr.png"),
    ]
    headline = (f"{metrics['reference']}: max |e| after {config['settle_time']:g} s "
                f"{metrics['max_position_error_after_settle_m'] * 1e3:.2f} mm (initial {metrics['initial_position_error_m']:.2f} m), "
                f"max wheel torque {metrics['max_wheel_torque_Nm']:.0f}/{vehicle.peak_wheel_torque:.0f} N m")
    return Result(NAME, metrics, [str(f) for f in figures], headline, replay=(vehicle, log))

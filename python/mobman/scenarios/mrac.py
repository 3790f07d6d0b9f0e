"""Model reference adaptive control with unknown mass and inertia (seed
chapters 4-5, Figs 5.1-5.5), corrected as in docs/seed-errata.md.

Modes:
  seed          the thesis's design on the model it assumes: x, y, theta as
                decoupled double integrators (4.11)-(4.13), r = x_d;
  seed-exact    the same with the reference pre-filter r = W_m^-1 x_d, so that
                the tracking error itself, not only the model-following error,
                goes to zero;
  seed-payload  seed mode with a payload put on board at t = 30 s
                (150 -> 190 kg, inertia with it), the mass estimated from both
                axes at once ("joint"): the estimates re-converge. The seed's
                averaged estimate is run beside it: after the start-up the x
                axis is not excited (x_d'' = 0), so its m1_hat cannot follow
                and the average stalls half-way.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from mobman import _core, plots
from mobman.scenarios import Result

NAME = "mrac"
DEFAULTS = "mrac.toml"
MODES = ["seed", "seed-exact", "seed-payload"]
DEMO_MODES = MODES


def _plant(config: dict, payload: bool) -> dict:
    plant = dict(config["plant"])
    if payload:
        p = config["payload"]
        plant.update(payload_time=p["time"], payload_mass=p["mass"], payload_yaw_inertia=p["yaw_inertia"])
    return plant


def convergence_time(t: np.ndarray, estimate: np.ndarray, truth: np.ndarray, tol: float = 0.01) -> float:
    """First time after which |estimate - truth| <= tol |truth| for good (nan if never)."""
    outside = np.abs(estimate - truth) > tol * np.abs(truth)
    if outside[-1]:
        return float("nan")
    idx = np.nonzero(outside)[0]
    return float(t[0]) if idx.size == 0 else float(t[idx[-1] + 1])


def step_metrics(t: np.ndarray, y: np.ndarray, size: float, band: float = 0.02) -> dict:
    """Settling time (last exit from the +-2 % band) and percent overshoot of a step response."""
    err = np.abs(y - size) > band * abs(size)
    settle = float(t[np.nonzero(err)[0][-1] + 1]) if err.any() and not err[-1] else (
        float("nan") if err.any() else 0.0)
    return {"step_settling_time_s": settle,
            "step_overshoot_pct": float(max(0.0, (np.max(y * np.sign(size)) - abs(size)) / abs(size) * 100.0))}


def run(config: dict, out: Path, mode: str | None) -> Result:
    mode = mode or "seed"
    if mode not in MODES:
        raise ValueError(f"mrac: --mode must be one of {MODES}, got {mode!r}")
    payload = mode == "seed-payload"
    controller = dict(config["controller"])
    if mode == "seed-exact":
        controller["prefilter"] = True
    if payload:
        controller["mass_estimation"] = "joint"
    plant = _plant(config, payload)
    sim = config["simulation"]

    def simulate(ctrl: dict) -> dict:
        return _core.simulate_planar_mrac(plant, ctrl, config["mass_estimator"], config["inertia_estimator"],
                                          config["reference"], sim["duration"], sim["dt"], sim["substeps"],
                                          sim["initial_pose"], sim["initial_velocity"])

    log = simulate(controller)
    t, est, truth = log["t"], log["estimates"], log["truth"]
    m_hat, I_hat = est[:, 0], est[:, 2]
    err = log["pose"] - log["reference_pose"]
    step = config["step"]
    # Fig 5.5 on the vehicle as it is at the end (with the payload, if any).
    final_plant = {"mass": float(truth[-1, 0]), "yaw_inertia": float(truth[-1, 1])}
    step_log = _core.planar_step_response(final_plant, controller, float(m_hat[-1]), float(I_hat[-1]),
                                          step["size"], step["duration"], sim["dt"])
    metrics = {
        "mode": mode,
        "m_true": float(truth[-1, 0]), "m_hat_final": float(m_hat[-1]),
        "I_true": float(truth[-1, 1]), "I_hat_final": float(I_hat[-1]),
        "m_error_pct": float(abs(m_hat[-1] - truth[-1, 0]) / truth[-1, 0] * 100),
        "I_error_pct": float(abs(I_hat[-1] - truth[-1, 1]) / truth[-1, 1] * 100),
        "t_converge_1pct_m_s": convergence_time(t, m_hat, truth[:, 0]),
        "t_converge_1pct_I_s": convergence_time(t, I_hat, truth[:, 1]),
        "rms_tracking_error": {k: float(np.sqrt(np.mean(err[:, i] ** 2))) for i, k in enumerate(["x", "y", "theta"])},
        "final_tracking_error": {k: float(err[-1, i]) for i, k in enumerate(["x", "y", "theta"])},
        "max_abs_input": {k: float(np.abs(log["input"][:, i]).max()) for i, k in enumerate(["u_x", "u_y", "u_theta"])},
        "prefilter": bool(controller["prefilter"]),
        "sim_time_s": float(sim["duration"]),
    }
    metrics.update(step_metrics(step_log["t"], step_log["pose"][:, 0], step["size"]))
    if payload:
        t_p = config["payload"]["time"]
        after = t >= t_p
        metrics["payload_time_s"] = t_p
        metrics["t_reconverge_1pct_m_s"] = convergence_time(t[after], m_hat[after], truth[after, 0]) - t_p
        metrics["t_reconverge_1pct_I_s"] = convergence_time(t[after], I_hat[after], truth[after, 1]) - t_p
        metrics["mass_estimation"] = "joint"
        seed_avg = simulate(dict(controller, mass_estimation="average"))
        metrics["m_hat_final_seed_average"] = float(seed_avg["estimates"][-1, 0])
        metrics["m1_hat_final_seed_average"] = float(seed_avg["mass_estimates"][-1, 0])
    model = _core.ReferenceModel(controller["wn"], controller["zeta"])
    bounds = {"m": (config["mass_estimator"]["lower"], config["mass_estimator"]["upper"]),
              "I": (config["inertia_estimator"]["lower"], config["inertia_estimator"]["upper"])}
    figures = [
        plots.mrac_trajectory(log, out / "mrac_trajectory.png"),
        plots.mrac_states(log, out / "mrac_states.png"),
        plots.mrac_errors(log, out / "mrac_errors.png"),
        plots.mrac_parameters(log, bounds, out / "mrac_parameters.png"),
        plots.mrac_step(step_log, model, step["size"], out / "mrac_step.png"),
    ]
    headline = (f"{mode}: m_hat {metrics['m_hat_final']:.2f}/{metrics['m_true']:g} kg "
                f"(1 % at {metrics['t_converge_1pct_m_s']:.2f} s), I_hat {metrics['I_hat_final']:.3f}/"
                f"{metrics['I_true']:g}, step {metrics['step_settling_time_s']:.2f} s / "
                f"{metrics['step_overshoot_pct']:.1f} %")
    return Result(f"{NAME}-{mode}", metrics, [str(f) for f in figures], headline)

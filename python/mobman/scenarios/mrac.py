"""Model reference adaptive control with unknown mass and inertia (seed
chapters 4-5, Figs 5.1-5.5), corrected as in docs/seed-errata.md.

The configuration (data/mrac.toml) chooses the variant with its [variant] keys:
  design = "seed"   the thesis's design on the model it assumes: x, y, theta as
                    decoupled double integrators (4.11)-(4.13), r = x_d
                    (controller.prefilter = true: r = W_m^-1 x_d, so that the
                    tracking error itself, not only the model-following error,
                    goes to zero);
  design = "consistent"  the same estimator and model reference adaptive
                    control on the reduced eta = [v, omega] dynamics (3.121) of
                    the real skid-steer base (free-body friction plant,
                    electrical drive with its current limits), inside the
                    kinematic tracking loop; estimates m and J = I + m x_ICR^2
                    (docs/mrac.md). A straight-line run beside it measures what
                    the estimates do without excitation of omega. slalom = true:
                    a path that excites the yaw inertia persistently (a sine
                    with +-45 deg heading swings at 0.2 m/s): J_hat converges;
                    beside it the same run with the constrained model's
                    friction (v_y = -x_ICR omega) and on the constrained plant;
  design = "direct" the direct form of the seed's MRAC (controller parameters
                    adapted from the tracking error, control/adaptive/
                    direct_mrac.hpp) on the seed design's plant, trajectory and
                    step, against the indirect form (docs/mrac.md, "Direct form");
  payload = true    a payload put on board at [payload].time (150 -> 190 kg,
                    inertia with it); the estimates re-converge. With the seed
                    design the seed's averaged estimate is run beside the joint
                    one: after the start-up the x axis is not excited (x_d'' =
                    0), so its m1_hat cannot follow and the average stalls.
The modes are these variants by name ([modes.*]: seed, seed-exact,
seed-payload, consistent, consistent-payload, consistent-slalom,
consistent-slalom-payload, seed-direct).
"""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from mobman import _core, plots
from mobman.config import Domain, number, refuse_override, renamed
from mobman.metrics import convergence_time, reconvergence_time, time_in_band
from mobman.scenarios import Result, require_ok, run_length

NAME = "mrac"
DEFAULTS = "mrac.toml"
DEFAULT_MODE = "seed"
_control, _experiments, _references = _core.control, _core.experiments, _core.references
_HINT = "reduce the estimator gains or the time step"


def logged(run, x_icr: float | None = None) -> dict:
    """The log of a run that did not diverge, with truth = [m, I] (and J = I + m x_ICR^2 for the real base) and
    t_end, the simulated time reached [s]."""
    require_ok(run, NAME, _HINT)
    log = run.log
    log["t_end"] = run.t_end
    m, I = log["mass"], log["yaw_inertia"]
    log["truth"] = np.column_stack([m, I] if x_icr is None else [m, I, I + m * x_icr * x_icr])
    return log


def planar_plant(config: dict, payload: bool):
    """The seed design's plant, with the payload of [payload] if `payload`."""
    table = dict(config["plant"], payload=config["payload"]) if payload else config["plant"]
    with renamed({"plant.payload": "payload"}):
        return _core.plants.PlanarPlantOptions.from_dict(table, "plant")


def planar_controller(config: dict, controller: dict):
    estimator = _control.GradientEstimatorOptions.from_dict
    table = dict(controller, mass=estimator(config["mass_estimator"], "mass_estimator"),
                 inertia=estimator(config["inertia_estimator"], "inertia_estimator"))
    with renamed({"controller.mass": "mass_estimator", "controller.inertia": "inertia_estimator"}):
        return _control.PlanarMracOptions.from_dict(table, "controller")


def planar_run(config: dict):
    return _experiments.PlanarRunOptions.from_dict(config["simulation"], "simulation")


def _at(t: float) -> str:
    """A convergence time for a headline: "at 0.23 s", or "never" (nan)."""
    return "never" if np.isnan(t) else f"at {t:.2f} s"


def step_metrics(t: np.ndarray, y: np.ndarray, size: float, band: float = 0.02) -> dict:
    """Settling time (last exit from the +-2 % band) and percent overshoot of a step response."""
    settle = time_in_band(t, np.abs(y - size) <= band * abs(size)) - t[0]
    return {"step_settling_time_s": settle,
            "step_overshoot_pct": float(max(0.0, (np.max(y * np.sign(size)) - abs(size)) / abs(size) * 100.0))}


# The tables each design reads besides [variant] ([payload] only with variant.payload = true).
_TABLES = {"seed": {"plant", "payload", "controller", "mass_estimator", "inertia_estimator", "reference", "simulation",
                    "step"},
           "consistent": {"plant", "payload", "consistent"},
           "direct": {"plant", "controller", "mass_estimator", "inertia_estimator", "reference", "simulation", "step",
                      "direct"}}


def _unread_subtables(variant: dict) -> set[str]:
    """The tables of [consistent] that its runs do not read with these variant keys."""
    if not variant["slalom"]:
        return {"consistent.slalom"} | ({"consistent.saturation_study"} if variant["payload"] else set())
    return {"consistent.line", "consistent.saturation_study", "consistent.reference"}


def _refuse_unread(config: dict, design: str) -> None:
    """A key a mode or the user set in a table this variant does not read would be ignored: refused."""
    v = config["variant"]
    payload = v["payload"] and design != "direct"
    unread = _unread_subtables(v) if design == "consistent" else set()
    for key in sorted(getattr(config, "given", ())):
        table = key.split(".")[0]
        if any(key.startswith(t + ".") for t in unread):
            refuse_override(config, key, f"with variant.slalom = {str(v['slalom']).lower()} and variant.payload = "
                                         f"{str(v['payload']).lower()}")
        elif table == "payload" and not payload:
            refuse_override(config, key, f"with variant.design = {design!r} and variant.payload = "
                                         f"{str(config['variant']['payload']).lower()}")
        elif table != "variant" and table not in _TABLES[design]:
            refuse_override(config, key, f"with variant.design = {design!r}")


def run(config: dict, out: Path, mode: str | None) -> Result:
    design = config["variant"]["design"]
    mode = mode or (DEFAULT_MODE if design == "seed" else design)  # the label of the run: what ran
    if design in _TABLES:
        _refuse_unread(config, design)
    if design == "consistent":
        return _run_consistent(config, out, mode)
    if design == "direct":
        return _run_seed_direct(config, out)
    if design != "seed":
        raise ValueError(f"variant.design: expected 'seed', 'consistent' or 'direct', got {design!r}")
    payload = config["variant"]["payload"]
    controller = dict(config["controller"])
    plant = planar_plant(config, payload)
    sim = config["simulation"]
    reference = _references.BaseTrajectory.from_dict(config["reference"], 0.0)

    def simulate(ctrl: dict) -> dict:
        return logged(_experiments.run_planar_mrac(plant, planar_controller(config, ctrl), reference,
                                                    planar_run(config)))

    step = config["step"]
    step_opts = step_options(step, planar_run(config).simulation.dt, "step")  # checked before the runs
    log = simulate(controller)
    t, est, truth = log["t"], log["estimates"], log["truth"]
    m_hat, I_hat = est[:, 0], est[:, 2]
    err = log["pose"] - log["reference_pose"]
    # Fig 5.5 on the vehicle as it is at the end (with the payload, if any).
    final_plant = _core.plants.PlanarPlantOptions(mass=float(truth[-1, 0]), yaw_inertia=float(truth[-1, 1]))
    step_log = logged(_experiments.planar_step_response(
        final_plant, planar_controller(config, controller), float(m_hat[-1]), float(I_hat[-1]),
        step_opts, sim["dt"]))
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
        "sim_time_s": float(log["t_end"]),
    }
    metrics.update(step_metrics(step_log["t"], step_log["pose"][:, 0], step["size"]))
    if payload:
        t_p = config["payload"]["time"]
        metrics["payload_time_s"] = t_p
        metrics["t_reconverge_1pct_m_s"] = reconvergence_time(t, m_hat, truth[:, 0], t_p)
        metrics["t_reconverge_1pct_I_s"] = reconvergence_time(t, I_hat, truth[:, 1], t_p)
        metrics["mass_estimation"] = controller["mass_estimation"]
        seed_avg = simulate(dict(controller, mass_estimation="average"))
        metrics["m_hat_final_seed_average"] = float(seed_avg["estimates"][-1, 0])
        metrics["m1_hat_final_seed_average"] = float(seed_avg["mass_estimates"][-1, 0])
    model = _control.ReferenceModel(controller["wn"], controller["zeta"])
    bounds = {"m": (config["mass_estimator"]["lower"], config["mass_estimator"]["upper"]),
              "I": (config["inertia_estimator"]["lower"], config["inertia_estimator"]["upper"])}
    figures = [
        plots.mrac_trajectory(log, out / "mrac_trajectory.png"),
        plots.mrac_states(log, out / "mrac_states.png"),
        plots.mrac_errors(log, out / "mrac_errors.png"),
        plots.mrac_parameters(log, bounds, out / "mrac_parameters.png"),
        plots.mrac_step({"estimated parameters": step_log}, model, step["size"], out / "mrac_step.png"),
    ]
    headline = (f"{mode}: m_hat {metrics['m_hat_final']:.2f}/{metrics['m_true']:g} kg "
                f"(1 % {_at(metrics['t_converge_1pct_m_s'])}), I_hat {metrics['I_hat_final']:.3f}/"
                f"{metrics['I_true']:g}, step {metrics['step_settling_time_s']:.2f} s / "
                f"{metrics['step_overshoot_pct']:.1f} %")
    return Result(f"{NAME}-{mode}", metrics, [str(f) for f in figures], headline,
                  replay=(_consistent_vehicle(config), log))


# ---- design "consistent" (docs/mrac.md) ---------------------------------------------------------------

def _table(config: dict, key: str) -> dict:
    """The table at a dotted path of the configuration."""
    for part in key.split("."):
        config = config[part]
    return config


def _consistent_vehicle(config: dict):
    """The RMP400 with the plant's mass and inertia (the seed design's planar body is drawn as it too)."""
    from mobman.base import SkidSteer
    plant = _core.plants.PlanarPlantOptions.from_dict(config["plant"], "plant")  # the declaration of [plant]
    return SkidSteer.rmp400().with_params(mass=plant.mass, yaw_inertia=plant.yaw_inertia)


def _true_base(config: dict, vehicle):
    """The simulated base: `vehicle` (the controller's model) with its friction coefficients times
    consistent.friction_scale (a friction the controller does not know; 1: the model's)."""
    scale = number(Domain.positive()).read(config["consistent"]["friction_scale"], "consistent.friction_scale")
    p = vehicle.params
    return vehicle.with_params(mu_lateral=p["mu_lateral"] * scale, mu_longitudinal=p["mu_longitudinal"] * scale)


def step_options(step: dict, dt: float, where: str):
    """A step response's options (its duration at the run's dt, checked under `where`)."""
    run_length(step["duration"], dt, where)
    return _experiments.StepOptions.from_dict(step, where)


def _estimator(config: dict) -> dict:
    """The estimator of the consistent design: the slalom path has its own adaptation gains (so a gamma given
    in [consistent.estimator] would be ignored: refused)."""
    c = config["consistent"]
    if not config["variant"]["slalom"]:
        return dict(c["estimator"])
    refuse_override(config, "consistent.estimator.gamma",
                    "with variant.slalom = true (the slalom's gains are consistent.slalom.gamma)")
    return dict(c["estimator"], gamma=c["slalom"]["gamma"])


def _estimator_sources(config: dict) -> dict:
    """Where the consistent estimator's values come from (the slalom's gamma has its own key)."""
    sources = {"consistent.estimator": "consistent.estimator"}
    if config["variant"]["slalom"]:
        sources["consistent.estimator.gamma"] = "consistent.slalom.gamma"
    return sources


def velocity_mrac(config: dict, estimator: dict, **changes):
    c = config["consistent"]
    with renamed(_estimator_sources(config)):
        e = _control.GradientEstimatorOptions.from_dict(estimator, "consistent.estimator")
    with renamed({"consistent.controller.estimator": "consistent.estimator"}):
        return _control.VelocityMracOptions.from_dict(dict(c["controller"], **changes, estimator=e),
                                                      "consistent.controller")


def _simulate_consistent(config: dict, vehicle, reference_key: str, payload: dict | None,
                         estimator: dict | None = None, plant_kind: str = "free_body",
                         study: str = "consistent.saturation_study", **changes) -> dict:
    """A run of the consistent design on the reference table at `reference_key` (a dotted path of config)."""
    reference = _table(config, reference_key)
    c = config["consistent"]
    controller = {k: v for k, v in changes.items() if k in c["controller"]}
    options = {"duration": changes.get("duration", c["duration"]), "dt": c["dt"], "plant": plant_kind,
               "initial_pose": changes.get("initial_pose", c["initial_pose"]),
               "initial_velocity": c["initial_velocity"], "kinematic": c["kinematic"],
               "controller": velocity_mrac(config, estimator or c["estimator"], **controller), "payload": payload}
    sources = {"consistent.payload": "payload", "consistent.controller.estimator": "consistent.estimator"}
    if "duration" in changes:  # a study of its own length and start
        sources.update({"consistent.duration": f"{study}.duration", "consistent.initial_pose": f"{study}.initial_pose"})
    with renamed(sources):
        options = _experiments.BaseMracOptions.from_dict(options, "consistent")
    trajectory = _references.BaseTrajectory.from_dict(dict(reference), vehicle.params["x_icr"], reference_key)
    return logged(_experiments.run_base_mrac(_true_base(config, vehicle), vehicle, trajectory, options),
                  vehicle.params["x_icr"])


def _excitation(log: dict, estimator: dict, t0: float = 10.0) -> dict:
    """Adaptation rates gamma_i sum_ch phi_i,ch^2 / m_s^2 [1/s] after the start-up (t >= t0), the mean: how fast
    the normalised gradient forgets an initial error of that parameter (time constant 1/rate)."""
    phi = log["regressor"][log["t"] >= t0]  # [Phi_m,v, Phi_J,v, Phi_m,w, Phi_J,w]
    ms2 = 1.0 + estimator["alpha"] * np.sum(phi ** 2, axis=1)
    rate_m = estimator["gamma"][0] * np.mean((phi[:, 0] ** 2 + phi[:, 2] ** 2) / ms2)
    rate_J = estimator["gamma"][1] * np.mean((phi[:, 1] ** 2 + phi[:, 3] ** 2) / ms2)
    return {"from_s": t0, "rate_m_per_s": float(rate_m), "rate_J_per_s": float(rate_J),
            "time_constant_J_s": float(1.0 / rate_J) if rate_J > 0 else float("inf"),
            "rms_omega_dot_rad_s2": float(np.sqrt(np.mean(np.gradient(log["body_velocity"][:, 2], log["t"])[
                log["t"] >= t0] ** 2)))}


def _estimate_summary(log: dict) -> dict:
    """Final estimates of a comparison run and their errors against its own truth."""
    e, truth = log["estimates"][-1], log["truth"][-1]
    return {"m_hat_final": float(e[0]), "J_hat_final": float(e[1]), "J_true": float(truth[2]),
            "m_error_pct": float(abs(e[0] - truth[0]) / truth[0] * 100),
            "J_error_pct": float(abs(e[1] - truth[2]) / truth[2] * 100),
            "J_signed_error_pct": float((e[1] - truth[2]) / truth[2] * 100)}


def _saturation_study(config: dict, vehicle) -> dict:
    """A large start-up offset that drives the currents into the limit, with and without the freeze."""
    c, study = config["consistent"], config["consistent"]["saturation_study"]
    out = {}
    for freeze in (True, False):
        log = _simulate_consistent(config, vehicle, "consistent.reference", None, freeze_when_saturated=freeze,
                                   initial_pose=study["initial_pose"], duration=study["duration"])
        est, t = log["estimates"], log["t"]
        first = t < 1.0
        out["freeze" if freeze else "no_freeze"] = {
            "saturation_fraction": float(np.mean(log["saturated"])),
            "saturation_fraction_first_1s": float(np.mean(log["saturated"][first])),
            "m_hat_range": [float(est[:, 0].min()), float(est[:, 0].max())],
            "J_hat_range": [float(est[:, 1].min()), float(est[:, 1].max())],
            "m_hat_final": float(est[-1, 0]), "J_hat_final": float(est[-1, 1]),
            "t_converge_1pct_m_s": convergence_time(t, est[:, 0], log["truth"][:, 0]),
        }
    return out


def _run_consistent(config: dict, out: Path, mode: str) -> Result:
    start = time.perf_counter()
    c = config["consistent"]
    payload = dict(config["payload"]) if config["variant"]["payload"] else None
    vehicle = _consistent_vehicle(config)
    x_icr = vehicle.params["x_icr"]
    slalom = config["variant"]["slalom"]
    reference = "consistent.slalom.reference" if slalom else "consistent.reference"
    estimator = _estimator(config)
    step = c["step"]
    dt = run_length(c["duration"], c["dt"], "consistent").dt  # checked before the step's duration at this dt
    step_opts = step_options(step, dt, "consistent.step")  # before the runs
    log = _simulate_consistent(config, vehicle, reference, payload, estimator)
    t, est, truth = log["t"], log["estimates"], log["truth"]
    m_hat, J_hat = est[:, 0], est[:, 1]
    m_true, I_true, J_true = truth[:, 0], truth[:, 1], truth[:, 2]
    err = log["pose"] - log["reference_pose"]
    err[:, 2] = np.remainder(err[:, 2] + np.pi, 2 * np.pi) - np.pi
    # Step response of v on the vehicle as it is at the end, with the final estimates.
    final = vehicle.with_params(mass=float(m_true[-1]), yaw_inertia=float(I_true[-1]))
    step_log = logged(_experiments.base_mrac_step_response(
        _true_base(config, final), final, velocity_mrac(config, estimator), [float(m_hat[-1]), float(J_hat[-1])],
        step_opts, c["dt"]))
    # The excitation and saturation studies run with mode consistent only (the
    # payload does not change them); their straight line is also plotted. The
    # slalom modes compare with the constrained model's friction instead
    # (the same path, v_y = -x_ICR omega in the regressor and the law).
    line = None if slalom else _simulate_consistent(config, vehicle, "consistent.line", None)
    constraint_model = _simulate_consistent(config, vehicle, reference, payload, estimator,
                                            measured_lateral_velocity=False)
    metrics = {
        "mode": mode,
        "m_true": float(m_true[-1]), "m_hat_final": float(m_hat[-1]),
        # I_true is the plant's yaw inertia about the CoM; the estimated parameter is J = I + m x_ICR^2.
        "I_true": float(I_true[-1]), "J_true": float(J_true[-1]), "x_icr_m": float(x_icr),
        "I_hat_final": float(J_hat[-1] - m_hat[-1] * x_icr ** 2), "J_hat_final": float(J_hat[-1]),
        "m_error_pct": float(abs(m_hat[-1] - m_true[-1]) / m_true[-1] * 100),
        "I_error_pct": float(abs(J_hat[-1] - J_true[-1]) / J_true[-1] * 100),
        "t_converge_1pct_m_s": convergence_time(t, m_hat, m_true),
        "t_converge_1pct_I_s": convergence_time(t, J_hat, J_true),
        "t_converge_10pct_I_s": convergence_time(t, J_hat, J_true, 0.10),
        "t_converge_2pct_I_s": convergence_time(t, J_hat, J_true, 0.02),
        "rms_tracking_error": {k: float(np.sqrt(np.mean(err[:, i] ** 2))) for i, k in enumerate(["x", "y", "theta"])},
        "final_tracking_error": {k: float(err[-1, i]) for i, k in enumerate(["x", "y", "theta"])},
        "rms_model_following_error": {k: float(np.sqrt(np.mean((log["body_velocity"][:, j] - log["model_velocity"][:, i]) ** 2)))
                                      for i, (k, j) in enumerate([("v", 0), ("omega", 2)])},
        "saturation_fraction": float(np.mean(log["saturated"])),
        "adapting_fraction": float(np.mean(log["adapting"])),
        "max_abs_current_A": float(np.abs(log["current"]).max()),
        "step_saturation_fraction": float(np.mean(step_log["saturated"])),
        "reference_model_pole_per_s": [float(-np.log(0.02) / c["controller"]["settling_time_v"]),
                                       float(-np.log(0.02) / c["controller"]["settling_time_w"])],
        "excitation": _excitation(log, estimator),
        "measured_lateral_velocity": bool(c["controller"]["measured_lateral_velocity"]),
        # the same run with the resistance at v_y = -x_ICR omega (the constraint 3.87), as (3.121) assumes
        "constraint_model": _estimate_summary(constraint_model),
        # the same run on the constrained plant (3.121) itself: the estimator's own model, no skid
        "constrained_plant": _estimate_summary(_simulate_consistent(config, vehicle, reference, None, estimator,
                                                                    plant_kind="constrained"))
        if slalom and not payload else None,
        "max_abs_lateral_velocity_m_s": float(np.abs(log["body_velocity"][:, 1]).max()),
        "straight_line": None if payload or slalom else {
            "m_hat_final": float(line["estimates"][-1, 0]), "J_hat_final": float(line["estimates"][-1, 1]),
            "m_error_pct": float(abs(line["estimates"][-1, 0] - m_true[0]) / m_true[0] * 100),
            "J_error_pct": float(abs(line["estimates"][-1, 1] - J_true[0]) / J_true[0] * 100),
            # after the start-up transient omega = 0: nothing excites J any more
            "J_hat_change_after_10s_pct": float(abs(line["estimates"][-1, 1] - line["estimates"][line["t"] >= 10.0][0, 1])
                                                / J_true[0] * 100),
            "t_converge_1pct_m_s": convergence_time(line["t"], line["estimates"][:, 0], line["truth"][:, 0]),
            "rms_omega_rad_s": float(np.sqrt(np.mean(line["body_velocity"][:, 2] ** 2))),
        },
        "saturation_study": None if payload or slalom else _saturation_study(config, vehicle),
        "sim_time_s": float(log["t_end"]),
    }
    metrics.update(step_metrics(step_log["t"], step_log["body_velocity"][:, 0], step["size"]))
    if payload:
        t_p = payload["time"]
        metrics["payload_time_s"] = t_p
        metrics["t_reconverge_1pct_m_s"] = reconvergence_time(t, m_hat, m_true, t_p)
        metrics["t_reconverge_1pct_I_s"] = reconvergence_time(t, J_hat, J_true, t_p)
        metrics["t_reconverge_10pct_I_s"] = reconvergence_time(t, J_hat, J_true, t_p, tol=0.10)
        metrics["t_reconverge_2pct_I_s"] = reconvergence_time(t, J_hat, J_true, t_p, tol=0.02)
        late = t >= t_p + 10.0
        metrics["rms_tracking_error_after_payload_10s"] = {
            k: float(np.sqrt(np.mean(err[late, i] ** 2))) for i, k in enumerate(["x", "y", "theta"])}
    metrics["wall_time_s"] = time.perf_counter() - start
    e = c["estimator"]
    bounds = {"m": (e["lower"][0], e["upper"][0]), "I": (e["lower"][1], e["upper"][1])}
    figures = [
        plots.mrac_trajectory(log, out / "mrac_trajectory.png"),
        plots.mrac_states(log, out / "mrac_states.png"),
        plots.mrac_errors(log, out / "mrac_errors.png"),
        plots.mrac_consistent_parameters(log, line if line is not None else constraint_model, bounds,
                                         out / "mrac_parameters.png", label="slalom" if slalom else "sine",
                                         line_label="straight line" if line is not None else
                                         "constrained model's friction, v_y = -x_ICR ω"),
        plots.mrac_velocity_step(step_log, metrics["reference_model_pole_per_s"][0], step["size"],
                                 out / "mrac_step.png"),
        plots.mrac_consistent_drive(log, out / "mrac_drive.png"),
    ]
    headline = (f"{mode}: m_hat {metrics['m_hat_final']:.2f}/{metrics['m_true']:g} kg "
                f"(1 % {_at(metrics['t_converge_1pct_m_s'])}), J_hat {metrics['J_hat_final']:.3f}/"
                f"{metrics['J_true']:g} ({metrics['I_error_pct']:.2f} %; 2 % {_at(metrics['t_converge_2pct_I_s'])}), step of v "
                f"{metrics['step_settling_time_s']:.2f} s / {metrics['step_overshoot_pct']:.1f} %, "
                f"saturated {metrics['saturation_fraction'] * 100:.1f} %")
    return Result(f"{NAME}-{mode}", metrics, [str(f) for f in figures], headline, replay=(vehicle, log))


# ---- design "direct" (docs/mrac.md, "Direct form") -----------------------------------------------------

_FORMS = ("full", "structured")  # the direct designs compared; [direct] parametrization is the headline


def direct_settings(config: dict, parametrization: str) -> dict:
    """[direct] for one of the compared forms: the structured form's gains are [direct.structured]'s."""
    d = {k: v for k, v in config["direct"].items() if k != "structured"}
    d["parametrization"] = parametrization
    if parametrization == "structured":
        d.update(config["direct"]["structured"])
    return d


def _direct_sources(parametrization: str) -> dict:
    """The TOML key of each field of PlanarDirectMracOptions put together by direct_controller."""
    gains = "direct.structured." if parametrization == "structured" else "direct."
    sources = {"direct.prefilter": "controller.prefilter"}
    for axis, estimator in (("mass", "mass_estimator"), ("inertia", "inertia_estimator")):
        at = f"direct.{axis}"
        sources.update({f"{at}.{k}": f"controller.{k}" for k in ("wn", "zeta", "settling_time", "overshoot_pct",
                                                               "lambda")})
        sources.update({f"{at}.{k}": f"direct.{k}" for k in ("parametrization", "spr_pole", "box_margin", "sigma",
                                                           "dead_zone")})
        sources[f"{at}.gamma"] = f"{gains}{axis}_gamma"
        sources.update({f"{at}.mass_{k}": f"{estimator}.{k}" for k in ("initial", "lower", "upper")})
        sources[at] = f"direct.{axis}_gamma"  # a rule of the law as a whole
    return sources


def _form_summary(t, m_hat, I_hat, truth, err, step_log, size) -> dict:
    """The seed mode's comparison numbers of one adaptive form (m from the x law, I from the theta law)."""
    out = {"m_hat_final": float(m_hat[-1]), "I_hat_final": float(I_hat[-1]),
           "m_error_pct": float(abs(m_hat[-1] - truth[-1, 0]) / truth[-1, 0] * 100),
           "I_error_pct": float(abs(I_hat[-1] - truth[-1, 1]) / truth[-1, 1] * 100),
           "t_converge_1pct_m_s": convergence_time(t, m_hat, truth[:, 0]),
           "t_converge_1pct_I_s": convergence_time(t, I_hat, truth[:, 1]),
           "rms_tracking_error": {k: float(np.sqrt(np.mean(err[:, i] ** 2))) for i, k in enumerate(["x", "y", "theta"])},
           "final_tracking_error": {k: float(err[-1, i]) for i, k in enumerate(["x", "y", "theta"])}}
    out.update(step_metrics(step_log["t"], step_log["pose"][:, 0], size))
    return out


_DIRECT_KEYS = {"parametrization", "spr_pole", "box_margin", "mass_gamma", "inertia_gamma", "sigma", "dead_zone"}


def direct_controller(config: dict, direct: dict):
    """The direct form's options: the reference model and pre-filter of [controller], the law of [direct], the
    priors of [mass_estimator] and [inertia_estimator]."""
    unknown = sorted(set(direct) - _DIRECT_KEYS)
    if unknown:
        raise ValueError(f"direct.{unknown[0]}: unknown key; allowed: {sorted(_DIRECT_KEYS)}")
    c = config["controller"]
    axis = {k: c[k] for k in _control.ReferenceModelOptions.keys() + ["lambda"] if k in c}
    axis.update({k: direct[k] for k in ("parametrization", "spr_pole", "box_margin", "sigma", "dead_zone")})

    def law(gamma: str, estimator: str) -> dict:
        e = config[estimator]
        return dict(axis, gamma=direct[gamma], mass_initial=e["initial"], mass_lower=e["lower"], mass_upper=e["upper"])
    with renamed(_direct_sources(direct["parametrization"])):
        return _control.PlanarDirectMracOptions.from_dict(
            {"mass": law("mass_gamma", "mass_estimator"), "inertia": law("inertia_gamma", "inertia_estimator"),
             "prefilter": c["prefilter"]}, "direct")


def _run_seed_direct(config: dict, out: Path) -> Result:
    start = time.perf_counter()
    controller, sim, step = dict(config["controller"]), config["simulation"], config["step"]
    mass, inertia = config["mass_estimator"], config["inertia_estimator"]
    plant = planar_plant(config, False)
    reference = _references.BaseTrajectory.from_dict(config["reference"], 0.0)
    run_options = planar_run(config)  # before the step: its duration is checked at this dt
    step_opts = step_options(step, sim["dt"], "step")
    logs, steps, forms = {}, {}, {}
    headline_form = config["direct"]["parametrization"]
    if headline_form not in _FORMS:
        raise ValueError(f"direct.parametrization: expected one of {list(_FORMS)}, got {headline_form!r}")
    for form in _FORMS:
        direct = direct_controller(config, direct_settings(config, form))
        log = logged(_experiments.run_planar_direct_mrac(plant, direct, reference, run_options))
        steps[form] = logged(_experiments.planar_direct_step_response(plant, direct, log["parameters"][-1, :4],
                                                                       step_opts, sim["dt"]))
        logs[form] = log
        err = log["pose"] - log["reference_pose"]
        # m implied by the x law's parameters (the comparison's axis), I by the theta law's.
        forms["direct_" + form] = _form_summary(log["t"], log["estimates"][:, 0], log["estimates"][:, 2],
                                                log["truth"], err, steps[form], step["size"])
        forms["direct_" + form]["m_hat_final_y_axis"] = float(log["estimates"][-1, 1])
        forms["direct_" + form]["t_converge_1pct_m_y_axis_s"] = convergence_time(log["t"], log["estimates"][:, 1],
                                                                                 log["truth"][:, 0])
        forms["direct_" + form]["theta_x_final"] = [float(v) for v in log["parameters"][-1, :4]]
        forms["direct_" + form]["max_abs_input"] = {
            k: float(np.abs(log["input"][:, i]).max()) for i, k in enumerate(["u_x", "u_y", "u_theta"])}
    # The indirect form of mode seed, on the same plant, trajectory and step.
    ind = logged(_experiments.run_planar_mrac(plant, planar_controller(config, controller), reference,
                                               run_options))
    ind_m, ind_I = ind["estimates"][:, 0], ind["estimates"][:, 2]
    steps["indirect"] = logged(_experiments.planar_step_response(
        plant, planar_controller(config, controller), float(ind_m[-1]), float(ind_I[-1]), step_opts, sim["dt"]))
    forms["indirect"] = _form_summary(ind["t"], ind_m, ind_I, ind["truth"], ind["pose"] - ind["reference_pose"],
                                      steps["indirect"], step["size"])
    forms["indirect"]["m1_hat_final_x_axis"] = float(ind["mass_estimates"][-1, 0])
    forms["indirect"]["t_converge_1pct_m1_x_axis_s"] = convergence_time(ind["t"], ind["mass_estimates"][:, 0],
                                                                        ind["truth"][:, 0])
    log, head = logs[headline_form], forms["direct_" + headline_form]
    truth = log["truth"]
    metrics = {
        "mode": "seed-direct",
        "parametrization": headline_form,
        "axes": {"m": "x (implied by the x law's parameters)", "I": "theta (implied by the theta law's parameters)"},
        "m_true": float(truth[-1, 0]), "I_true": float(truth[-1, 1]),
        **{k: head[k] for k in ("m_hat_final", "I_hat_final", "m_error_pct", "I_error_pct", "t_converge_1pct_m_s",
                                "t_converge_1pct_I_s", "rms_tracking_error", "final_tracking_error",
                                "step_settling_time_s", "step_overshoot_pct")},
        "comparison": forms,
        "prefilter": bool(controller["prefilter"]),
        "sim_time_s": float(log["t_end"]),
    }
    metrics["wall_time_s"] = time.perf_counter() - start
    model = _control.ReferenceModel(controller["wn"], controller["zeta"])
    bounds = {"m": (mass["lower"], mass["upper"]), "I": (inertia["lower"], inertia["upper"])}
    figures = [
        plots.mrac_trajectory(log, out / "mrac_trajectory.png"),
        plots.mrac_states(log, out / "mrac_states.png"),
        plots.mrac_errors(log, out / "mrac_errors.png"),
        plots.mrac_direct_parameters({"direct (full)": logs["full"], "direct (structured)": logs["structured"],
                                      "indirect (seed)": ind}, bounds, out / "mrac_parameters.png"),
        plots.mrac_step({"direct (full)": steps["full"], "direct (structured)": steps["structured"],
                         "indirect (seed)": steps["indirect"]}, model, step["size"], out / "mrac_step.png",
                        "Step response of x with the final parameters"),
    ]
    other = next(f for f in _FORMS if f != headline_form)
    s = forms["direct_" + other]
    headline = (f"seed-direct: {headline_form} m_hat(x) {head['m_hat_final']:.2f}/{metrics['m_true']:g} kg, step "
                f"{head['step_settling_time_s']:.2f} s / {head['step_overshoot_pct']:.1f} %; {other} "
                f"{s['m_hat_final']:.2f} kg (1 % {_at(s['t_converge_1pct_m_s'])}); indirect "
                f"{forms['indirect']['m_hat_final']:.2f} kg (1 % {_at(forms['indirect']['t_converge_1pct_m_s'])})")
    return Result(f"{NAME}-seed-direct", metrics, [str(f) for f in figures], headline,
                  replay=(_consistent_vehicle(config), logs[headline_form]))

"""The LWA3 holding a flange pose under PD + gravity compensation against an
unknown constant torque: the example of a scenario put together in Python from
a plant, a controller and a reference (mobman.sim.run; docs/design.md, "How to
add a scenario"). PD + gravity cannot reject the disturbance: the steady joint
error is -T_d / K_P per joint, which the metrics compare with the run."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from mobman import control, plants, plots, references, sim
from mobman.arm import Arm
from mobman.config import Domain, number, renamed, settings, vector
from mobman.scenarios import Result, require_ok, settle_time

NAME = "arm-hold"
DEFAULTS = "arm_hold.toml"
SETTINGS = {"initial_error": vector(7)}
HOLD = {"position": vector(3), "orientation_rpy": vector(3), "initial_guess": vector(7)}
PLANT = {"friction_smoothing_velocity": number(Domain.positive())}


def _reference(arm: Arm, config: dict, steps: int) -> references.JointReference:
    """The joint reference of the held pose: a path that does not move."""
    hold = settings(config["hold"], HOLD, "hold")
    with renamed({"centre": "hold.position", "orientation_rpy": "hold.orientation_rpy",
                  "initial_guess": "hold.initial_guess"}):
        path = references.ArmPathOptions(centre=hold["position"], velocity=[0.0] * 3, amplitude=[0.0] * 3,
                                         phase=[0.0] * 3, angular_frequency=0.0,
                                         orientation_rpy=hold["orientation_rpy"], initial_guess=hold["initial_guess"],
                                         ik_weights=[1.0] * 7)
    reference = references.JointReference(arm, path, 0.0, config["dt"], steps)
    if not reference.report["complete"]:
        raise ValueError(f"hold: the pose is out of reach: {reference.report['summary']}")
    return reference


def run(config: dict, out: Path, mode: str | None) -> Result:
    arm = Arm.lwa3()
    loop = sim.SimulationOptions.from_dict({k: config[k] for k in ("duration", "dt")}, "").loop()
    settle = settle_time(config)
    initial_error = settings(config, SETTINGS)["initial_error"]
    reference = _reference(arm, config, loop.steps)
    q_d = reference.sample(0.0)["q"]
    p, c = config["plant"], config["controller"]
    truth = arm.with_friction_smoothing(settings(p, PLANT, "plant")["friction_smoothing_velocity"])
    disturbance = plants.ArmDisturbance.from_dict({k: p[k] for k in plants.ArmDisturbance.keys()}, "plant")
    plant = plants.ArmPlant(truth, disturbance)
    with renamed({"natural_frequency": "controller.natural_frequency", "damping": "controller.damping"}):
        controller = control.PdGravity(truth, c["natural_frequency"], c["damping"], q_d, c["friction_compensation"])
    arm.require_within_limits(q_d - initial_error, "initial_error: q(0) = q_d - initial_error")
    x0 = plants.ArmPlant.state(q_d - initial_error, np.zeros(7))
    result = sim.run(plant, controller, reference, x0, loop)
    require_ok(result, NAME, "reduce dt or raise plant.friction_smoothing_velocity")
    log = result.log
    # The closed loop at rest: K_P e + g(q) + T_d = g(q) with K_P = diag(M(q_d)) w^2, so e = -T_d / K_P.
    kp = np.diag(arm.mass_matrix(q_d)) * np.asarray(c["natural_frequency"]) ** 2
    predicted = -np.asarray(p["disturbance_bias"]) / kp
    e = log["q_d"] - log["q"]
    late = log["t"] >= settle
    metrics = {
        "max_joint_error_rad": np.abs(e).max(axis=0).tolist(),
        "steady_joint_error_rad": e[-1].tolist(),
        "predicted_steady_joint_error_rad": predicted.tolist(),
        "max_steady_error_deviation_rad": float(np.abs(e[late] - predicted).max()),
        "flange_offset_m": float(np.linalg.norm(log["ee_position"][-1] - log["ee_desired"][-1])),
        "max_torque_ratio": (np.abs(log["tau"]).max(axis=0) / arm.torque_limits).tolist(),
        "sim_time_s": result.t_end,
    }
    figures = [plots.arm_joint_errors(log, out / "arm_joint_errors.png", "PD + gravity holding a pose")]
    headline = (f"steady error {np.abs(e[-1]).max():.2e} rad (predicted -T_d/K_P: {np.abs(predicted).max():.2e}), "
                f"flange offset {metrics['flange_offset_m'] * 1e3:.2f} mm")
    return Result(NAME, metrics, [str(f) for f in figures], headline, replay=(arm, log))

"""Identification of the dynamic parameters from simulated measurements (docs/identification.md; the seed's
"full model identification", §1, §3.2.1, which it does not show).

Modes:
  arm   the LWA3: base parameters, an optimised exciting trajectory, measurements of the simulated arm under
        computed torque (quantised encoders, noisy torques, zero-phase filtering), OLS / WLS / physically
        consistent estimates with friction and confidence intervals, held-out validation, the identified model
        written back as TOML and URDF and tracked with (mobman.identification.arm).
  base  the RMP400: m, I, the friction coefficients and x_ICR from logged runs of the free-body plant (currents,
        encoders, IMU, pose with noise), weighted least squares on the reduced dynamics (3.121), held-out
        validation, and the MRAC's online estimates on the same run (mobman.identification.base).
The modes are named variants of data/identification.toml ([modes.*]).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from mobman import _core, plots
from mobman.arm import Arm
from mobman.config import defaults
from mobman.identification import arm as ida
from mobman.identification import base as idb
from mobman.scenarios import Result

NAME = "identification"
DEFAULTS = "identification.toml"
DEFAULT_MODE = "arm"
MODES = ("arm", "base")
CONSISTENT = "physically consistent"  # the estimate that is written back


def run(config: dict, out: Path, mode: str | None) -> Result:
    mode = mode or DEFAULT_MODE
    if mode == "arm":
        return run_arm(config["arm"], out)
    if mode == "base":
        return run_base(config["base"], out)
    raise ValueError(f"mode: unknown {mode!r}; known: {list(MODES)}")


def models(settings: dict) -> tuple[Arm, Arm]:
    """(truth, prior): the simulated "real" arm ([arm.truth] scalings of the prior), and the packaged LWA3, both
    with the simulated smooth friction."""
    prior = Arm.lwa3().with_friction_smoothing(settings["run"]["friction_smoothing_velocity"])
    truth = prior.scaled(_core.ModelScaling.from_dict(settings["truth"], "arm.truth"))
    return truth, prior


def write_back(prior: Arm, pi: np.ndarray, out: Path, smoothing: float) -> tuple[Path, Path, Arm, Arm]:
    """The identified parameters as out/lwa3_identified.toml (data/lwa3.toml's layout) and .urdf, each loaded back
    (the TOML one with the simulated friction smoothing)."""
    header = ("The LWA3 identified by `mobman run identification --mode arm` (docs/identification.md): the\n"
              "geometry and limits of data/lwa3.toml; per link the identified mass (motor_mass), CoM and\n"
              "inertia about the CoM (link axes); the identified friction. Read by mobman.Arm.from_toml.")
    toml_path = ida.write_toml(ida.identified_config(defaults("lwa3.toml"), pi, "lwa3_identified"),
                               out / "lwa3_identified.toml", header)
    from_toml = Arm.from_toml(toml_path).with_friction_smoothing(smoothing)
    urdf_path = out / "lwa3_identified.urdf"
    urdf_path.write_text(from_toml.to_urdf())
    return toml_path, urdf_path, from_toml, Arm.from_urdf(urdf_path, prior.base_link, prior.tip_link)


def run_arm(settings: dict, out: Path) -> Result:
    settings = ida.read_settings(settings, Arm.lwa3().dof)
    truth, prior = models(settings)
    result = ida.identify(truth, prior, settings)
    consistent = result.estimates[CONSISTENT]
    errors = result.errors[CONSISTENT]
    toml_path, urdf_path, identified, from_urdf = write_back(prior, consistent.parameters, out,
                                                             settings["run"]["friction_smoothing_velocity"])
    tracking = ida.tracking_errors(truth, {"truth": truth, "identified": identified, "prior": prior},
                                   result.heldout_trajectory, settings["run"])
    n = prior.dof
    friction_true = result.truth[10 * n:].reshape(n, 3)
    friction_rel = (consistent.parameters[10 * n:].reshape(n, 3) - friction_true) / friction_true
    metrics = {
        "mode": "arm",
        "n_base_parameters": result.basis.count,
        "n_parameters": len(result.basis.names),
        "base_parameter_groupings": result.basis.groupings(),
        "condition_number_initial": result.excitation_report["condition_number_initial"],
        "condition_number_optimised": result.excitation_report["condition_number_optimised"],
        "excitation_optimiser": result.excitation_report["optimiser"],
        "heldout_torque_rel_rms": result.heldout_rel_rms[CONSISTENT].tolist(),
        "heldout_torque_rel_rms_by_method": {k: v.tolist() for k, v in result.heldout_rel_rms.items()},
        "max_param_rel_error_identifiable": errors["max_relative_error_identifiable"],
        "max_param_rel_error_identifiable_by_method": {k: e["max_relative_error_identifiable"]
                                                       for k, e in result.errors.items()},
        "n_identifiable": int(errors["identifiable"].sum()),
        "truth_within_confidence_fraction": float(errors["within_confidence"].mean()),
        "physically_consistent": ida.physically_consistent(consistent.parameters, n),
        "friction_rel_error": float(np.abs(friction_rel[:, :2]).max()),
        "friction_rel_error_per_joint": {name: friction_rel[:, k].tolist()
                                         for k, name in enumerate(ida.FRICTION_NAMES)},
        "residual_std_Nm": consistent.residual_std.tolist(),
        "consistent_optimiser": consistent.report["optimiser"],
        "tracking_max_error_rad": {k: float(v.max()) for k, v in tracking.items()},
        "tracking_factor_identified_over_truth": float(tracking["identified"].max() / tracking["truth"].max()),
        "urdf_parameters_max_abs_difference": float(np.abs(from_urdf.inertial_parameters()
                                                           - identified.inertial_parameters()).max()),
        "written": [toml_path.name, urdf_path.name],
        "pipeline_wall_time_s": result.timings,
    }
    figures = figures_of(result, prior, out)
    worst = int(np.argmax(result.heldout_rel_rms[CONSISTENT]))
    headline = (f"arm: {result.basis.count} base parameters, cond {metrics['condition_number_initial']:.3g} -> "
                f"{metrics['condition_number_optimised']:.3g}, held-out torque error <= "
                f"{100 * result.heldout_rel_rms[CONSISTENT][worst]:.2f} % (joint {worst + 1}), "
                f"physically consistent: {metrics['physically_consistent']}")
    return Result(f"{NAME}-arm", metrics, [str(f) for f in figures if f is not None], headline)


def run_base(settings: dict, out: Path) -> Result:
    result = idb.identify_base(settings)
    return Result(f"{NAME}-base", dict(result.metrics, mode="base"), plots.identification_base_figures(result, out),
                  result.headline())


def figures_of(result: ida.ArmIdentification, arm: Arm, out: Path) -> list:
    samples = 200
    sv = {name: ida.singular_values(arm, result.basis, traj, samples)
          for name, traj in (("initial (random)", result.initial), ("optimised", result.trajectory))}
    consistent = result.estimates[CONSISTENT]
    predicted = result.basis.regressor(arm.regressor(result.heldout.q, result.heldout.qd, result.heldout.qdd,
                                                     smooth=True)) @ consistent.base
    return [
        plots.identification_trajectory(result.trajectory, arm, out / "identification_trajectory.png"),
        plots.identification_heldout_torque(result.heldout.t, result.heldout.tau, predicted,
                                            out / "identification_heldout_torque.png"),
        plots.identification_parameters(result.basis.base_names, consistent.base, consistent.half_width,
                                        result.basis.of(result.truth), out / "identification_parameters.png"),
        plots.identification_singular_values(sv, out / "identification_singular_values.png"),
    ]

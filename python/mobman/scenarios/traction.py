"""Adaptive traction control of the skid-steer base (the seed's §3.3 end and second Fig 3.29;
docs/traction.md). Three cases, chosen by [case] name (the modes):

single-wheel  one wheel tracks a speed reference while its road goes dry -> wet -> snow, under the
              direct MRAC, the same law frozen at theta(0) and a fixed-gain PI;
split-mu      the seed's 4WD case: the base on the track (a straight, then the sine), the left
              side's friction dropping to ice at 50 s, under the MRAC with the coordinated cut,
              per-wheel PIs and no traction control;
mu-step       the slip-control literature's quarter vehicle (Magic Formula tyre, kappa_ref = 0.1, the
              PVDC script's surfaces mu_x = 0.3 -> 0.15 -> 0.6), each controller's slip-tracking RMSE.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from mobman import experiments, plants, plots
from mobman._core import TyreModel
from mobman.base import SkidSteer
from mobman.config import Domain, number, settings
from mobman.metrics import time_in_band
from mobman.scenarios import Result, require_ok

NAME = "traction"
DEFAULTS = "traction.toml"
CASES = ("single-wheel", "split-mu", "mu-step")
KINDS = {"single-wheel": ("mrac", "frozen", "pi"), "split-mu": ("mrac", "pi", "none"), "mu-step": ("mrac", "frozen", "pi")}
SINGLE = {"settle": number(Domain.positive())}
SPLIT = {"deviation_bound": number(Domain.positive())}
STEP = {"from_time": number(Domain.non_negative())}
RECOVERY_BAND = 0.1  # [rad/s] a phase's speed error is recovered once it stays within this band


def tyre_table(table: dict, where: str) -> dict:
    """The tyre's table with a Burckhardt road set named by `road` replaced by its coefficients."""
    table = dict(table)
    road = table.pop("road", None)
    if road is not None:
        if table.get("kind") != "burckhardt":
            raise ValueError(f"{where}.road: a road set needs kind = \"burckhardt\", got kind = {table.get('kind')!r}")
        if not isinstance(road, str):
            raise ValueError(f"{where}.road: must be one of {TyreModel.road_names()}, got {road!r}")
        try:
            table["burckhardt"] = TyreModel.burckhardt(road).options.to_dict()["burckhardt"]
        except ValueError as e:
            raise ValueError(f"{where}.{e}") from None
    return table


def _with_tyre(case: dict, where: str) -> dict:
    """The case's table, its plant's tyre table resolved (tyre_table), its own keys removed."""
    table = {k: v for k, v in case.items() if k in ("simulation", "plant", "controller", "reference", "track")}
    plant = dict(table["plant"])
    wheel = dict(plant["wheel"])
    wheel["tyre"] = tyre_table(wheel["tyre"], f"{where}.plant.wheel.tyre")
    plant["wheel"] = wheel
    table["plant"] = plant
    return table


def _controllers(case: dict, case_name: str, where: str) -> list[str]:
    kinds = case["controllers"]
    allowed = KINDS[case_name]
    if not isinstance(kinds, list) or not kinds or any(k not in allowed for k in kinds):
        raise ValueError(f"{where}.controllers: must be a non-empty list of {list(allowed)}, got {kinds!r}")
    return kinds


def _runs(config: dict, key: str, case_name: str, options_class, runner) -> dict:
    """Each controller's run of a case: kind -> log."""
    case = config[key]
    table = _with_tyre(case, key)
    logs = {}
    for kind in _controllers(case, case_name, key):
        table["controller"] = dict(table["controller"], kind=kind)
        result = runner(options_class.from_dict(table, key))
        require_ok(result, NAME, f"raise {key}.simulation.substeps")
        logs[kind] = dict(result.log, t_end=result.t_end)
    return logs


def phase_metrics(log: dict, phase_times: list[float], settle: float) -> dict:
    """Per road phase: the speed error's RMS, its RMS from `settle` after the change (final), and the time the
    error takes to stay within RECOVERY_BAND from the change (nan if it is not by the phase's end)."""
    t, e = log["t"], log["omega"] - log["omega_m"]
    ends = list(phase_times[1:]) + [log["t_end"]]
    rms, final, recover = [], [], []
    for start, end in zip(phase_times, ends):
        phase = (t >= start) & (t < end)
        late = phase & (t >= start + settle)
        rms.append(float(np.sqrt(np.mean(e[phase] ** 2))))
        final.append(float(np.sqrt(np.mean(e[late] ** 2))) if late.any() else float("nan"))
        recover.append(time_in_band(t[phase], np.abs(e[phase]) <= RECOVERY_BAND) - start)
    return {"speed_error_rms": rms, "speed_error_final": final, "recovery_time_s": recover,
            "peak_slip": float(np.max(np.abs(log["slip"])))}


def _single_wheel(config: dict, out: Path) -> Result:
    own = settings(config["single_wheel"], SINGLE, "single_wheel")
    logs = _runs(config, "single_wheel", "single-wheel", experiments.SingleWheelOptions, experiments.run_single_wheel)
    phases = list(config["single_wheel"]["plant"]["road"]["phase_times"])
    metrics = {kind: phase_metrics(log, phases, own["settle"]) for kind, log in logs.items()}
    first = next(iter(logs))
    figures = [plots.traction_wheel_speeds(logs, out / "traction_wheel_speeds.png", "One wheel, dry -> wet -> snow"),
               plots.traction_wheel_slip(logs, out / "traction_slip.png", "Slip of the wheel"),
               plots.traction_wheel_torque(logs, out / "traction_torque.png", "Driving torque"),
               _tyre_curves(config, out)]
    finals = ", ".join(f"{k} {max(m['speed_error_final']):.3f}" for k, m in metrics.items())
    headline = f"single-wheel: worst phase's final speed error [rad/s] {finals} ({first} first)"
    return Result(NAME, {"case": "single-wheel", "controllers": metrics, "sim_time_s": logs[first]["t_end"]},
                  [str(f) for f in figures], headline)


def split_metrics(log: dict, slip_limit: float) -> dict:
    """The track's deviations, slips and torques of one run, and the distance lost against the reference."""
    t = log["t"]
    dt = float(t[1] - t[0])
    slip = np.abs(log["slip"])
    return {"max_lateral_deviation_m": float(np.max(np.abs(log["track_offset"][:, 0]))),
            "max_heading_deviation_rad": float(np.max(np.abs(log["track_offset"][:, 1]))),
            "peak_slip": slip.max(axis=0).tolist(),
            "time_above_slip_limit_s": float(np.count_nonzero((slip > slip_limit).any(axis=1)) * dt),
            "distance_lost_m": float(log["pose_d"][-1, 0] - log["pose"][-1, 0]),
            "max_torque_nm": np.abs(log["tau"]).max(axis=0).tolist(),
            "rms_torque_nm": np.sqrt(np.mean(log["tau"] ** 2, axis=0)).tolist(),
            # The left wheels' (1, 2) estimated peak mu at the end (0 with the fixed slip limit).
            "estimated_peak_mu_left_end": float(np.mean(log["peak_mu"][-1, :2]))}


def _split_mu(config: dict, out: Path) -> Result:
    own = settings(config["split_mu"], SPLIT, "split_mu")
    vehicle = SkidSteer.rmp400()
    logs = _runs(config, "split_mu", "split-mu", experiments.SplitMuOptions,
                 lambda o: experiments.run_split_mu(vehicle, o))
    limit = config["split_mu"]["controller"]["slip_limit"]
    metrics = {kind: split_metrics(log, limit) for kind, log in logs.items()}
    first = next(iter(logs))
    left_time = config["split_mu"]["plant"]["road"]["left_time"]
    figures = [plots.traction_path(logs, left_time, out / "traction_path.png", "Split-mu: the left side icy from 50 s"),
               plots.traction_base_wheels(logs, "omega", "wheel speed [rad/s]", out / "traction_wheel_speeds.png"),
               plots.traction_base_wheels(logs, "slip", "slip ratio [-]", out / "traction_slips.png"),
               plots.traction_base_wheels(logs, "tau", "torque [N m]", out / "traction_torques.png"),
               plots.traction_base_wheels(logs, "mu_scale", "road friction scale [-]", out / "traction_mu.png"),
               _tyre_curves(config, out)]
    dev = {k: m["max_lateral_deviation_m"] for k, m in metrics.items()}
    within = dev[first] <= own["deviation_bound"]
    headline = ("split-mu: max lateral deviation [m] " + ", ".join(f"{k} {v:.2f}" for k, v in dev.items()) +
                f" ({first} {'within' if within else 'BEYOND'} the bound {own['deviation_bound']} m)")
    return Result(NAME, {"case": "split-mu", "controllers": metrics, "deviation_bound_m": own["deviation_bound"],
                         "within_bound": bool(within), "sim_time_s": logs[first]["t_end"]},
                  [str(f) for f in figures], headline,
                  replay=(vehicle, {"t": logs[first]["t"], "pose": logs[first]["pose"],
                                    "reference_pose": logs[first]["pose_d"]}))


def reachable(config: dict) -> list[bool]:
    """Per road phase of the mu-step case: whether T_max can hold kappa_ref, R m g s mu(kappa_ref) < T_max (the
    torque of the steady slip, without the wheel's acceleration)."""
    case = config["mu_step"]
    plant, kappa = case["plant"], case["reference"]["slip"]
    tyre = TyreModel(plants.TyreOptions.from_dict(tyre_table(plant["wheel"]["tyre"], "mu_step.plant.wheel.tyre"),
                                                  "mu_step.plant.wheel.tyre"))
    need = plant["wheel_radius"] * plant["mass"] * plant["gravity"] * float(tyre.mu(kappa))
    return [s * need < case["controller"]["torque_limit"] for s in plant["road"]["phase_scales"]]


def step_metrics(log: dict, kappa: float, phase_times: list[float], reach: list[bool], from_time: float) -> dict:
    """Slip-tracking RMSE per road phase (the first from `from_time`), over the phases where kappa_ref is
    reachable, and the controller's own speed error against the reference model, omega - omega_m."""
    t, err, own = log["t"], log["slip"] - kappa, log["omega"] - log["omega_m"]
    ends = list(phase_times[1:]) + [np.inf]
    phases = [(t >= max(a, from_time)) & (t < b) for a, b in zip(phase_times, ends)]
    held = np.any([p for p, r in zip(phases, reach) if r], axis=0)
    rms = lambda x, m: float(np.sqrt(np.mean(x[m] ** 2)))  # noqa: E731
    return {"slip_rmse": rms(err, held), "slip_rmse_per_phase": [rms(err, p) for p in phases],
            "speed_error_rms_per_phase": [rms(own, p) for p in phases], "peak_slip": float(np.max(np.abs(log["slip"])))}


def _mu_step(config: dict, out: Path) -> Result:
    own = settings(config["mu_step"], STEP, "mu_step")
    logs = _runs(config, "mu_step", "mu-step", experiments.SingleWheelOptions, experiments.run_single_wheel)
    kappa = config["mu_step"]["reference"]["slip"]
    phases, reach = list(config["mu_step"]["plant"]["road"]["phase_times"]), reachable(config)
    metrics = {kind: step_metrics(log, kappa, phases, reach, own["from_time"]) for kind, log in logs.items()}
    first = next(iter(logs))
    figures = [plots.traction_wheel_slip(logs, out / "traction_slip.png", f"Slip control, kappa_ref = {kappa}", kappa)]
    headline = ("mu-step: slip RMSE where kappa_ref is reachable " +
                ", ".join(f"{k} {m['slip_rmse']:.4f}" for k, m in metrics.items()))
    return Result(NAME, {"case": "mu-step", "controllers": metrics, "reachable": reach,
                         "sim_time_s": logs[first]["t_end"]}, [str(f) for f in figures], headline)


def _tyre_curves(config: dict, out: Path) -> Path:
    """The mu-slip curves of the three models: Burckhardt's sets, the mu-step case's Magic Formula and the UniTire
    of [tyre_curves]."""
    models = {f"Burckhardt {r}": TyreModel.burckhardt(r) for r in TyreModel.road_names()}
    mf = tyre_table(config["mu_step"]["plant"]["wheel"]["tyre"], "mu_step.plant.wheel.tyre")
    models["Magic Formula (mu-step)"] = TyreModel(plants.TyreOptions.from_dict(mf, "mu_step.plant.wheel.tyre"))
    unitire = {"kind": "unitire", "unitire": config["tyre_curves"]["unitire"]}
    models["UniTire"] = TyreModel(plants.TyreOptions.from_dict(unitire, "tyre_curves"))
    return plots.tyre_curves(models, out / "tyre_curves.png")


def run(config: dict, out: Path, mode: str | None) -> Result:
    name = config["case"]["name"]
    if name not in CASES:
        raise ValueError(f"case.name: must be one of {list(CASES)}, got {name!r}")
    result = {"single-wheel": _single_wheel, "split-mu": _split_mu, "mu-step": _mu_step}[name](config, out)
    result.name = NAME if mode is None else f"{NAME}-{mode}"  # as the output directory is named
    return result

"""The skid-steering base seen from Python: mobman.SkidSteer.

The kernels (kinematics, plants, the tracking simulation) are C++ in
mobman._core; this module adds the constructors that read data files and
the array conveniences. Frames: world (X, Y, heading theta); body frame at
the centre of mass, x forward, y left; wheels 1 rear-left, 2 front-left,
3 front-right, 4 rear-right (seed Fig 3.16). Units SI, angles radians.
"""
from __future__ import annotations

import os

import numpy as np

from mobman import _core, config
from mobman.toml_file import read_toml


class SkidSteer(_core.SkidSteer):
    """Four-wheel skid-steering base (Segway RMP400 by default).

    ``wheel_speeds``/``body_velocity`` convert between eta = [v_x, omega]
    and the left/right wheel angular speeds (3.86); ``icr`` gives the
    instantaneous centre of rotation in the body frame; ``simulate`` runs the
    closed-loop tracking experiment and returns numpy logs.
    """

    @classmethod
    def rmp400(cls) -> "SkidSteer":
        """The Segway RMP400 of the seed (data/rmp400.toml: Tables 2.9-2.10 and stated assumptions)."""
        return cls.from_config(config.defaults("rmp400.toml"))

    @classmethod
    def from_toml(cls, path: str | os.PathLike) -> "SkidSteer":
        """A base from a TOML file laid out as data/rmp400.toml; errors start with the path."""
        cfg = read_toml(path, os.fspath(path))
        try:
            return cls.from_config(cfg)
        except ValueError as e:
            raise ValueError(f"{os.fsdecode(path)}: {e}") from None

    @classmethod
    def from_config(cls, cfg: dict, where: str = "") -> "SkidSteer":
        """A base from the parsed tables of a vehicle file ([geometry], [friction], [drive]), checked against the
        declarations of the C++ BaseParams; errors name the key as 'where.table.key'."""
        return cls(_core.SkidSteer.from_dict(cfg, where))

    def with_params(self, **changes) -> "SkidSteer":
        """A copy with some parameters changed (validated like a file; errors name the key with its table)."""
        return type(self)(dict(self.params, **changes))

    def wheel_speeds(self, v, w) -> np.ndarray:
        """Left/right wheel angular speeds [rad/s] for forward speed v [m/s] and yaw rate w [rad/s]
        (inverse of 3.86); broadcasts, output (..., 2)."""
        return self._wheel_speeds(_stack(v, w, "v, w"))

    def body_velocity(self, w_left, w_right) -> np.ndarray:
        """eta = [v_x, omega] (3.86) from the wheel angular speeds; broadcasts, output (..., 2)."""
        return self._body_velocity(_stack(w_left, w_right, "w_left, w_right"))

    @staticmethod
    def icr(v_x, v_y, omega) -> np.ndarray:
        """ICR (x_ICR, y_ICR) in the body frame of the motion (v_x, v_y, omega) (3.81 corrected:
        v_x / y_ICR = -v_y / x_ICR = omega); NaN where omega == 0. Output (..., 2)."""
        return _core.SkidSteer._icr(_stack3(v_x, v_y, omega))

    def lateral_slip(self, body_velocity) -> np.ndarray:
        """Lateral velocity [m/s] of each wheel's contact point (wheels 1-4) for body velocities
        (..., 3) = [v_x, v_y, omega]; output (..., 4)."""
        return self._lateral_slip(body_velocity)

    def reference(self, reference, t) -> dict:
        """Samples of a reference trajectory (a table as data/base_tracking.toml's [references.*], or a
        mobman.references.BaseTrajectory) at times t: q, q_dot, q_ddot (CoM pose, world frame),
        eta = [v_d, omega_d], eta_dot."""
        return self.trajectory(reference).sample(t)

    def trajectory(self, reference) -> "_core.references.BaseTrajectory":
        """A reference table as a BaseTrajectory for this base (its guide point at x_icr)."""
        if isinstance(reference, _core.references.BaseTrajectory):
            return reference
        return _core.references.BaseTrajectory.from_dict(dict(reference), self.params["x_icr"])

    def simulate(self, reference, duration: float, dt: float | None = None, *, gains: dict | None = None,
                 model: "SkidSteer | None" = None, plant: str | None = None, integrator: str | None = None,
                 substeps: int | None = None, initial_pose=None, initial_velocity=None) -> dict:
        """Closed-loop trajectory tracking (seed Fig 3.23) for `duration` s at period `dt`.

        This base is the true vehicle; `model` (default: the same) is the controller's model of it.
        `plant` is "free_body" (friction plant, 3.94-3.117) or "constrained" (3.121); `integrator`
        "rk4" or "semi_implicit_euler"; `gains` overrides some of the controller's gains. Everything
        not given is data/base_tracking.toml's. Returns a dict of numpy arrays, one row per control
        period: t and the channels of the plant, the reference and the controller (pose (world
        [X, Y, theta]), body_velocity ([v_x, v_y, omega]), current, wheel_speed, voltage,
        side_torque, reference_pose, reference_eta, velocity_command, tracking_error ([e_x, e_y,
        e_theta], body frame), torque_demand, current_reference, current_limit, ...), plus
        lateral_slip (..., 4) [m/s], x_icr [m] (NaN while |omega| < 1e-3 rad/s),
        constraint_residual (v_y + x_icr_model omega, 3.87) [m/s], wheel_torque (per wheel of each
        side) [N m], status ("ok", or "non_finite" when the state diverged and the run stopped early) and
        t_end, the simulated time reached [s] (short of `duration` when the run stopped early).
        """
        table = config.defaults("base_tracking.toml")
        options = {key: table[key] for key in _core.experiments.BaseTrackingOptions.keys()}
        given = dict(duration=duration, dt=dt, plant=plant, integrator=integrator, substeps=substeps,
                     initial_pose=initial_pose, initial_velocity=initial_velocity)
        options.update({k: v for k, v in given.items() if v is not None})
        options["controller"] = dict(options["controller"], **(gains or {}))
        m = self if model is None else model
        run = _core.experiments.run_base_tracking(
            self, m, m.trajectory(reference), _core.experiments.BaseTrackingOptions.from_dict(options))
        log = run.log
        log["status"] = run.status
        log["t_end"] = run.t_end
        v = log["body_velocity"]
        log["lateral_slip"] = self.lateral_slip(v)
        with np.errstate(divide="ignore", invalid="ignore"):
            log["x_icr"] = np.where(np.abs(v[:, 2]) > 1e-3, -v[:, 1] / v[:, 2], np.nan)
        log["constraint_residual"] = v[:, 1] + m.params["x_icr"] * v[:, 2]
        log["wheel_torque"] = log["side_torque"] / 2  # the two motors of a side share the current (3.68)-(3.70)
        return log

    def __repr__(self) -> str:
        p = self.params
        return (f"SkidSteer(m={p['mass']} kg, I={p['yaw_inertia']} kg m^2, r={p['wheel_radius']} m, "
                f"c={p['half_track']} m, a={p['rear_axle']} m, b={p['front_axle']} m)")


def _stack(a, b, names: str) -> np.ndarray:
    return _stack_named([a, b], names.split(", "))


def _stack3(a, b, c) -> np.ndarray:
    return _stack_named([a, b, c], ["v_x", "v_y", "omega"])


def _stack_named(values: list, names: list[str]) -> np.ndarray:
    """The arguments (each checked by the C++ boundary under its name) broadcast and stacked along a last axis."""
    arrays = [_core._real_array(v, n) for v, n in zip(values, names)]
    try:
        return np.stack(np.broadcast_arrays(*arrays), axis=-1)
    except ValueError:
        shapes = ", ".join(str(a.shape) for a in arrays)
        raise ValueError(f"{', '.join(names)}: shapes do not broadcast: {shapes}") from None

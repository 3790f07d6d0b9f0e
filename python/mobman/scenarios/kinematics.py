"""Kinematics report of the LWA3: flange pose, reach, centre of mass, and a
workspace/manipulability survey over random configurations within the limits,
with a self-check of the Jacobian against central differences of FK."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from mobman import plots
from mobman.arm import Arm
from mobman.config import Domain, integer, settings, vector
from mobman.scenarios import Result

NAME = "kinematics"
DEFAULTS = "kinematics.toml"
# The survey holds (samples, 7) configurations and their 4x4 poses and 6x7 Jacobians: ~1 kB each.
SETTINGS = {"samples": integer(Domain.between(10, 1_000_000)), "seed": integer(Domain.non_negative()),
            "pose_q": vector(7)}


def _jacobian_fd_error(arm: Arm, Q: np.ndarray, h: float = 1e-6) -> float:
    """Largest |J - dFK/dq| (linear rows) over Q, by central differences."""
    J = arm.jacobian(Q)
    err = 0.0
    for i in range(arm.dof):
        dq = np.zeros(arm.dof)
        dq[i] = h
        dp = (arm.fk(Q + dq)[:, :3, 3] - arm.fk(Q - dq)[:, :3, 3]) / (2 * h)
        err = max(err, float(np.abs(J[:, :3, i] - dp).max()))
    return err


def run(config: dict, out: Path, mode: str | None) -> Result:
    if mode is not None:
        raise ValueError(f"kinematics: has no modes, got --mode {mode!r}")
    s = settings(config, SETTINGS)
    samples = s["samples"]
    arm = Arm.lwa3()
    arm.require_within_limits(s["pose_q"], "pose_q")
    rng = np.random.default_rng(s["seed"])
    lo, hi = arm.joint_limits
    Q = rng.uniform(np.maximum(lo, -np.pi), np.minimum(hi, np.pi), size=(samples, arm.dof))
    T = arm.fk(Q)
    J = arm.jacobian(Q)
    manip = np.sqrt(np.maximum(np.linalg.det(J @ J.transpose(0, 2, 1)), 0.0))
    q0 = np.zeros(arm.dof)
    metrics = {
        "flange_at_zero_m": arm.fk(q0)[:3, 3].tolist(),
        "stretched_reach_m": arm.stretched_reach,
        "mass_kg": arm.mass,
        "com_at_zero_m": arm.com(q0).tolist(),
        "samples": samples,
        "workspace_max_radius_m": float(np.linalg.norm(T[:, :3, 3], axis=1).max()),
        "manipulability_median": float(np.median(manip)),
        "manipulability_min": float(manip.min()),
        "jacobian_fd_max_error": _jacobian_fd_error(arm, Q[:200]),
    }
    figures = [
        plots.workspace(T[:, :3, 3], manip, out / "workspace.png"),
        plots.arm_pose(arm, s["pose_q"], out / "arm_pose.png"),
    ]
    headline = (f"flange at q=0 z={metrics['flange_at_zero_m'][2]:.4f} m, mass {arm.mass:.3f} kg, "
                f"J vs FD {metrics['jacobian_fd_max_error']:.1e}")
    return Result(NAME, metrics, [str(f) for f in figures], headline)

"""Which drawing a model gets, and the poses of its nodes along a motion.

A motion is what a run logged, sampled at the displayed frames: ``q`` (k, dof) for an arm,
``q`` (k, 3 + dof) = [x, y, beta, q_a] for a mobile manipulator, ``pose`` (k, 3) = [x, y,
heading] for a base, and for a base optionally ``wheel_angle`` (k, 2) [rad] of its left and
right wheels.
"""
from __future__ import annotations

import numpy as np

from mobman import _core
from mobman.viewer import scene

ROOT = "robot"


class Figure:
    """A model drawn: .drawing (paths under 'robot/'), .poses(motion) -> {path: (k, 4, 4)}."""

    def __init__(self, model):
        if isinstance(model, _core.MobileManipulator):
            self.kind, self._arm, self._base = "mobile_manipulator", model.arm, model.base
            mount = np.asarray(model.mount)
            parts = [scene.base_drawing(self._base, float(mount[2, 3])), scene.arm_drawing(self._arm)]
        elif isinstance(model, _core.Arm):
            self.kind, self._arm, self._base, mount = "arm", model, None, np.eye(4)
            parts = [scene.arm_drawing(model)]
        elif isinstance(model, _core.SkidSteer):
            self.kind, self._arm, self._base = "base", None, model
            parts = [scene.base_drawing(model, 2 * model.params["wheel_radius"])]
        else:
            raise TypeError(f"model: expected a mobman.Arm, SkidSteer or MobileManipulator, got {type(model).__name__}")
        self.drawing = scene.merged(*parts, under=f"{ROOT}/")
        self.drawing.nodes = {ROOT: [], **({f"{ROOT}/arm": []} if self._arm is not None else {}), **self.drawing.nodes}
        if self._arm is not None:
            self.drawing.placements[f"{ROOT}/arm"] = mount

    @property
    def flange(self) -> str:
        """The node at the arm's flange (None without an arm)."""
        return f"{ROOT}/arm/link_{self._arm.dof}" if self._arm is not None else None

    @property
    def configuration_size(self) -> int:
        """Columns of the log's q: the arm's joints, after [x, y, beta] on a base."""
        return self._arm.dof + (3 if self.kind == "mobile_manipulator" else 0)

    def poses(self, motion: dict) -> dict[str, np.ndarray]:
        out = {}
        if self.kind == "base":
            out[ROOT] = scene.planar_pose(motion["pose"])
            angle = motion.get("wheel_angle")
            if angle is not None:
                centres = scene.wheel_centres(self._base.params)
                for k, c in enumerate(centres, start=1):
                    side = 0 if c[1] > 0 else 1  # wheels 1, 2 on the left
                    out[f"{ROOT}/base/wheel_{k}"] = scene.translation(c) @ scene.wheel_spin(angle[:, side])
            return out
        q = np.asarray(motion["q"], dtype=float)
        q_a = q if self.kind == "arm" else q[:, 3:]
        if self.kind == "mobile_manipulator":
            out[ROOT] = scene.planar_pose(q[:, :3])
        frames = self._arm.frames(q_a)
        for i in range(1, self._arm.dof + 1):
            out[f"{ROOT}/arm/link_{i}"] = frames[:, i]
        return out

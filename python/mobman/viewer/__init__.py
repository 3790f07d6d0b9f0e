"""3-D views of mobman's robots: a pose or a whole run as one self-contained web page.

    mobman.viewer.show(model, q, "pose.html")          # one configuration
    mobman.viewer.replay(model, log, "replay.html")    # a run's log, animated

model is a mobman.Arm, SkidSteer or MobileManipulator, drawn with simple shapes sized from its
data (mobman/viewer/scene.py); the page is meshcat's three.js viewer with the scene and the
animation inside it (mobman/viewer/page.py): it opens from disk with no network and no server,
and has play/pause, a time slider and a speed control (meshcat's "Animations" panel). Every
simulated scenario writes one as replay.html (mobman/scenarios/__init__.py).

A log is a dict of arrays, one row per sample, as the simulations return them: ``t`` [s] and
the configuration -- ``q`` (n, dof) of an arm, ``q`` (n, 3 + dof) = [x, y, beta, q_a] of a
mobile manipulator, ``pose`` (n, 3) = [x, y, heading] of a base -- and, where there are,
``ee_position`` (n, 3) and ``ee_desired`` or ``desired_position`` (n, 3) (the actual and desired
end-effector paths, drawn as lines), ``reference_pose`` (n, >= 2) (a base's desired path) and
``wheel_speed`` (n, 2) [rad/s] of a base's left and right wheels (they spin with it).
"""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from mobman.viewer import page, scene
from mobman.viewer.robots import Figure

__all__ = ["DISPLAY_RATE", "show", "replay", "display_indices"]

DISPLAY_RATE = 30.0  # [frames/s] of simulated time: what a screen shows; more only grows the page
_DESIRED_KEYS = ("ee_desired", "desired_position")


def show(model, q, path: str | os.PathLike, title: str = "") -> Path:
    """A page of the model at one configuration q (an arm's joints, a base's [x, y, heading] or a
    mobile manipulator's [x, y, beta, q_a]); returns its path."""
    figure = Figure(model)
    q = _array(q, "q")
    if q.ndim != 1:
        raise ValueError(f"q: expected one configuration (a 1-D array), got shape {q.shape}")
    key = "pose" if figure.kind == "base" else "q"
    return _write(figure, {"t": np.zeros(1), key: q[None, :]}, path, title or f"{figure.kind}", animate=False)


def replay(model, log: dict, path: str | os.PathLike, title: str = "", fps: float = DISPLAY_RATE) -> Path:
    """An animated page of a run of the model (log: see the module's docstring), sampled at `fps`
    frames per simulated second; returns its path."""
    if not (isinstance(fps, (int, float)) and not isinstance(fps, bool) and np.isfinite(fps) and fps > 0):
        raise ValueError(f"fps: must be a finite number > 0 frames/s, got {fps!r}")
    return _write(Figure(model), log, path, title or "replay", animate=True, fps=float(fps))


def display_indices(t: np.ndarray, fps: float) -> np.ndarray:
    """Indices of the samples shown at `fps`: the first sample at or after each frame time, and the last."""
    frames = np.arange(t[0], t[-1], 1.0 / fps)
    index = np.searchsorted(t, frames - 1e-9 / fps).clip(0, len(t) - 1)
    return np.unique(np.append(index, len(t) - 1))


def _array(value, name: str) -> np.ndarray:
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{name}: expected an array of numbers, got {type(value).__name__}") from None
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name}: has non-finite values")
    return a


def _channel(log: dict, key: str, n: int, width: int | None, minimum: int | None = None) -> np.ndarray:
    """log[key] as (n, width) (or (n, >= minimum)), refused with the key's name otherwise."""
    a = _array(log[key], f"log[{key!r}]")
    ok = a.ndim == 2 and len(a) == n and (a.shape[1] == width if width is not None else a.shape[1] >= minimum)
    if not ok:
        want = f"({n}, {width})" if width is not None else f"({n}, >= {minimum})"
        raise ValueError(f"log[{key!r}]: expected shape {want} (one row per sample of log['t']), got {a.shape}")
    return a


def _times(log: dict) -> np.ndarray:
    if not isinstance(log, dict):
        raise TypeError(f"log: expected a dict of arrays, got {type(log).__name__}")
    if "t" not in log:
        raise ValueError("log: missing 't' (the sample times [s])")
    t = _array(log["t"], "log['t']")
    if t.ndim != 1 or len(t) == 0 or np.any(np.diff(t) <= 0):
        raise ValueError(f"log['t']: expected increasing sample times (a non-empty 1-D array), got shape {t.shape}")
    return t


def _motion(figure: Figure, log: dict, t: np.ndarray) -> dict:
    """The configuration channel (and a base's wheel angles) of the log, all samples."""
    n = len(t)
    if figure.kind == "base":
        if "pose" not in log:
            raise ValueError("log: missing 'pose' (n, 3) [x, y, heading] of the base")
        motion = {"pose": _channel(log, "pose", n, 3)}
        if "wheel_speed" in log:
            w = _channel(log, "wheel_speed", n, 2)
            dt = np.diff(t, prepend=t[0])[:, None]
            motion["wheel_angle"] = np.cumsum(0.5 * (w + np.vstack([w[:1], w[:-1]])) * dt, axis=0)
        return motion
    if "q" not in log:
        raise ValueError(f"log: missing 'q' (the {figure.kind.replace('_', ' ')}'s configuration per sample)")
    return {"q": _channel(log, "q", n, figure.configuration_size)}


def _paths(figure: Figure, log: dict, motion: dict, n: int) -> list[tuple[str, np.ndarray, int]]:
    """(name, points (k, 3), colour) of the lines drawn: end-effector actual and desired, base path
    and the base's desired path."""
    lines = []
    if "ee_position" in log:
        lines.append(("paths/end_effector", _channel(log, "ee_position", n, 3), scene.ACTUAL))
    for key in _DESIRED_KEYS:
        if key in log:
            lines.append(("paths/end_effector_desired", _channel(log, key, n, 3), scene.DESIRED))
            break
    base = motion["pose"][:, :2] if "pose" in motion else motion["q"][:, :2] if figure.kind != "arm" else None
    if base is not None:
        lines.append(("paths/base", np.column_stack([base, np.full(n, 0.005)]), scene.BASE_PATH))
        if "reference_pose" in log:
            ref = _channel(log, "reference_pose", n, None, minimum=2)[:, :2]
            lines.append(("paths/base_desired", np.column_stack([ref, np.full(n, 0.005)]), scene.DESIRED))
    return lines


def _write(figure: Figure, log: dict, path, title: str, animate: bool, fps: float = DISPLAY_RATE) -> Path:
    t = _times(log)
    motion = _motion(figure, log, t)
    shown = display_indices(t, fps) if animate else np.array([0])
    sampled = {k: v[shown] for k, v in motion.items()}
    poses = figure.poses(sampled)
    lines = _paths(figure, log, motion, len(t))
    commands = page.drawing_commands(figure.drawing)
    for name, points, colour in lines:
        commands.append(page.line_command(name, points[shown] if animate else points, colour))
    # Everything drawn, for the camera and the grid: the paths, the robot's nodes and its reach.
    nodes = np.concatenate([T[:, :3, 3] for T in poses.values()]) if poses else np.zeros((1, 3))
    drawn = np.vstack([nodes, np.zeros((1, 3))] + [p for _, p, _ in lines])
    commands = page.ground_commands(drawn[:, :2].min(axis=0), drawn[:, :2].max(axis=0)) + commands
    times = t[shown] - t[0]
    if animate and len(times) > 1:
        commands.append(page.animation_command(times, poses))
    else:
        for node, T in poses.items():
            commands.append(page.set_transform(f"{page.ROOT}/{node}", T[0]))
    view = page.view_of(drawn, {"fps": fps, "duration": float(times[-1]), "start": float(t[0]),
                                "title": title, "frames": int(len(times))})
    return page.write(path, commands, view, title)

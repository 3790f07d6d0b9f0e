"""matplotlib figures (no simulation here). Each function writes one PNG and
returns its path; inside `disabled()` (a sample of `mobman sweep`) every such
function draws nothing and returns None."""
from __future__ import annotations

import contextvars
import functools
from contextlib import contextmanager
from pathlib import Path

import matplotlib
import matplotlib.ticker

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _save_single(fig, ax, path: Path, title: str, xlabel: str, ylabel: str, grid: str = "major") -> Path:
    """Labels, grid (`grid`: at which ticks), legend and title of a one-axes figure, then _save."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3, which=grid)
    ax.legend()
    ax.set_title(title)
    return _save(fig, path)


def workspace(points: np.ndarray, manipulability: np.ndarray, path: Path) -> Path:
    """Flange positions (base frame) coloured by Yoshikawa manipulability."""
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.5))
    r = np.hypot(points[:, 0], points[:, 1])
    for ax, (x, xl) in zip(axes, [(points[:, 0], "x [m]"), (r, "radial distance sqrt(x²+y²) [m]")]):
        sc = ax.scatter(x, points[:, 2], c=manipulability, s=4, cmap="viridis")
        ax.set_xlabel(xl)
        ax.set_ylabel("z [m]")
        ax.set_aspect("equal")
        ax.grid(alpha=0.3)
    fig.colorbar(sc, ax=axes, label="manipulability sqrt(det(J Jᵀ))")
    axes[0].set_title("Flange positions, random q within limits")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def draw_robot(ax, model, q) -> np.ndarray:
    """The model at configuration q as the replay page draws it (mobman.viewer's scene: the same
    shapes and sizes), on a 3-D axis; returns the drawn points (k, 3), for the axis limits, which the
    caller sets (_equal_box): the axis is not autoscaled to them."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    from mobman.viewer import scene
    from mobman.viewer.robots import Figure

    figure = Figure(model)
    key = "pose" if figure.kind == "base" else "q"
    poses = {k: v[0] for k, v in figure.poses({key: np.asarray(q, dtype=float)[None, :]}).items()}
    world = scene.world_poses(figure.drawing, poses)
    faces, colours = [], []
    for node, shapes in figure.drawing.nodes.items():
        for shape in shapes:
            polygons = scene.surface(shape, world[node])
            colour = np.array([((shape.color >> s) & 0xFF) / 255 for s in (16, 8, 0)])
            light = np.ones(len(polygons)) if shape.unlit else _lambert(polygons)
            faces += polygons
            colours.append(colour * light[:, None])
    # One collection: mplot3d orders the faces by depth within a collection, not across them. No
    # autoscale: on a fresh axis it overflowed inside mplot3d (a RuntimeWarning in 2 of 21 runs of the
    # suite, docs/testing.md), and the caller sets the limits anyway.
    ax.add_collection3d(Poly3DCollection(faces, facecolors=np.concatenate(colours), edgecolors="none"),
                        autolim=False)
    return np.concatenate(faces)


def _lambert(faces: list[np.ndarray], light=(0.4, -0.5, 0.77)) -> np.ndarray:
    """Per face, the brightness of a matte face lit from `light` (either side): flat shading."""
    normals = np.array([np.cross(f[1] - f[0], f[2] - f[0]) for f in faces])
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-12)
    return 0.45 + 0.55 * np.abs(normals @ (np.asarray(light) / np.linalg.norm(light)))


def _equal_box(ax, points: np.ndarray, floor: float | None = 0.0) -> None:
    """Axis limits around the points at one scale on every axis (z from the floor)."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    if floor is not None:
        lo[2] = min(lo[2], floor)
    span = max(float(np.max(hi - lo)), 1e-3) / 2
    mid = (hi + lo) / 2
    for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), mid):
        setter(c - span, c + span)
    ax.set_box_aspect((1, 1, 1))


def arm_pose(arm, q, path: Path) -> Path:
    """The arm at q as the replay page draws it, with its joint frames' axes (x red, y green, z blue)."""
    fig = plt.figure(figsize=(6, 6))
    ax = fig.add_subplot(projection="3d")
    points = draw_robot(ax, arm, q)
    scale = 0.08
    for F in arm.frames(q):
        for k, c in enumerate("rgb"):
            a = F[:3, 3] + scale * F[:3, k]
            ax.plot([F[0, 3], a[0]], [F[1, 3], a[1]], [F[2, 3], a[2]], color=c, lw=1.2, zorder=10)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    _equal_box(ax, points)
    ax.set_title("Arm pose and joint frames (x red, y green, z blue)")
    return _save(fig, path)


# ------------------------------------------------------------ mobile base
def _unwrap(theta: np.ndarray) -> np.ndarray:
    return np.unwrap(theta)


def base_path(log: dict, path: Path, title: str = "") -> Path:
    """Desired and actual CoM path in the world plane (seed Fig 3.24)."""
    fig, ax = plt.subplots(figsize=(9, 4.8))
    r, q = log["reference_pose"], log["pose"]
    ax.plot(r[:, 0], r[:, 1], "--", color="0.35", lw=1.6, label="desired")
    ax.plot(q[:, 0], q[:, 1], color="tab:blue", lw=1.4, label="actual")
    ax.plot(*r[0, :2], "o", color="0.35", ms=5)
    ax.plot(*q[0, :2], "o", color="tab:blue", ms=5, label="start")
    # heading arrows along the actual path
    n = len(q)
    for k in np.linspace(0, n - 1, 12).astype(int):
        ax.annotate("", xy=(q[k, 0] + 0.25 * np.cos(q[k, 2]), q[k, 1] + 0.25 * np.sin(q[k, 2])), xytext=q[k, :2],
                    arrowprops=dict(arrowstyle="->", color="tab:blue", lw=0.8))
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("X [m] (world)")
    ax.set_ylabel("Y [m] (world)")
    ax.grid(alpha=0.3)
    ax.legend(loc="best")
    ax.set_title("RMP400 path" + (f": {title}" if title else "") + " (arrows: heading)")
    return _save(fig, path)


def base_states(log: dict, path: Path) -> Path:
    """X, Y, theta desired and actual against time (seed Fig 3.25)."""
    t, r, q = log["t"], log["reference_pose"], log["pose"]
    fig, axes = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
    labels = ["X [m]", "Y [m]", "θ [rad]"]
    for i, ax in enumerate(axes):
        rd = _unwrap(r[:, i]) if i == 2 else r[:, i]
        qa = _unwrap(q[:, i]) if i == 2 else q[:, i]
        if i == 2:  # same branch of the angle for both curves
            qa = qa + 2 * np.pi * np.round((rd[-1] - qa[-1]) / (2 * np.pi))
        ax.plot(t, rd, "--", color="0.35", lw=1.5, label="desired")
        ax.plot(t, qa, color="tab:blue", lw=1.2, label="actual")
        ax.set_ylabel(labels[i])
        ax.grid(alpha=0.3)
    axes[0].legend(loc="best")
    axes[0].set_title("States of the base, desired and actual")
    axes[-1].set_xlabel("t [s]")
    return _save(fig, path)


def base_errors(log: dict, path: Path, settle_time: float | None = None) -> Path:
    """Tracking errors (body frame, guide point): linear, and |e| on a log scale."""
    t, e = log["t"], log["tracking_error"]
    fig, axes = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    ax = axes[0]
    ax.plot(t, e[:, 0], label="e_x (along) [m]")
    ax.plot(t, e[:, 1], label="e_y (lateral) [m]")
    ax.plot(t, e[:, 2], label="e_θ [rad]")
    ax.axhline(0, color="k", lw=0.6)
    ax.set_ylabel("error")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right")
    ax.set_title("Tracking errors in the body frame")
    ax = axes[1]
    floor = 1e-9
    ax.semilogy(t, np.maximum(np.hypot(e[:, 0], e[:, 1]), floor), label="position |(e_x, e_y)| [m]")
    ax.semilogy(t, np.maximum(np.abs(e[:, 2]), floor), label="heading |e_θ| [rad]", alpha=0.8)
    if settle_time is not None:
        ax.axvline(settle_time, color="0.5", ls=":", lw=1)
        ax.text(settle_time, ax.get_ylim()[1], " settle", va="top", fontsize=8, color="0.4")
    ax.set_ylabel("|error| (log scale)")
    ax.set_xlabel("t [s]")
    ax.grid(alpha=0.3, which="both")
    ax.legend(loc="upper right")
    return _save(fig, path)


def base_torques(log: dict, peak: float, continuous: float, torque_per_amp: float, path: Path) -> Path:
    """Wheel torques (one wheel of each side) with the drive's peak, continuous and I²t limits."""
    t, tau = log["t"], log["wheel_torque"]
    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True, gridspec_kw=dict(height_ratios=[3, 1]))
    ax = axes[0]
    ax.plot(t, tau[:, 0], color="tab:blue", lw=1, label="left wheels")
    ax.plot(t, tau[:, 1], color="tab:orange", lw=1, label="right wheels")
    lim = torque_per_amp * log["current_limit"][:, 0]
    ax.plot(t, lim, color="tab:red", lw=0.9, ls="-", alpha=0.6, label="I²t limit")
    ax.plot(t, -lim, color="tab:red", lw=0.9, ls="-", alpha=0.6)
    for v, ls, lab in [(peak, "--", f"peak {peak:.0f} N m"), (continuous, ":", f"continuous {continuous:.0f} N m")]:
        ax.axhline(v, color="k", ls=ls, lw=0.9, label=lab)
        ax.axhline(-v, color="k", ls=ls, lw=0.9)
    ax.set_ylabel("wheel torque [N m]")
    ax.set_ylim(-1.2 * peak, 1.45 * peak)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=8, ncol=3)
    ax.set_title("Wheel torques (Table 2.10 limits: n k_t i)")
    ax = axes[1]
    ax.plot(t, log["voltage"][:, 0], color="tab:blue", lw=0.8, label="u_L")
    ax.plot(t, log["voltage"][:, 1], color="tab:orange", lw=0.8, label="u_R")
    ax.set_ylabel("side voltage [V]")
    ax.set_xlabel("t [s]")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    return _save(fig, path)


def base_icr(log: dict, a: float, b: float, x_icr_model: float, path: Path) -> Path:
    """x position of the ICR in the body frame (emerging from friction in the free-body plant)."""
    t, x, w = log["t"], log["x_icr"], log["body_velocity"][:, 2]
    fig, axes = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True)
    ax = axes[0]
    turning = np.abs(w) > 0.05
    ax.plot(t[turning], x[turning], ".", ms=1.5, color="tab:purple", label="x_ICR = -v_y/ω (|ω| > 0.05 rad/s)")
    ax.axhline(x_icr_model, color="k", lw=0.9, ls="--", label=f"model x_ICR = {x_icr_model:g} m")
    ax.axhline(b, color="0.5", lw=0.8, ls=":", label=f"front axle b = {b:g} m")
    ax.axhline(-a, color="0.5", lw=0.8, ls="-.", label=f"rear axle -a = {-a:g} m")
    ax.set_ylabel("x_ICR [m] (body)")
    ax.set_ylim(-1.2 * a, 1.2 * b)
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=8, ncol=2)
    ax.set_title("Instantaneous centre of rotation, body x coordinate")
    ax = axes[1]
    ax.plot(t, w, color="tab:green", lw=1)
    ax.set_ylabel("ω [rad/s]")
    ax.set_xlabel("t [s]")
    ax.grid(alpha=0.3)
    return _save(fig, path)


# ---- MRAC (seed Figs 5.1-5.5) -------------------------------------------------

_STATE_LABELS = ["x [m]", "y [m]", "θ [rad]"]


def mrac_trajectory(log: dict, path: Path) -> Path:
    """Fig 5.1: desired and actual path in the plane (world frame)."""
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(log["reference_pose"][:, 0], log["reference_pose"][:, 1], "k--", lw=1.5, label="desired")
    ax.plot(log["pose"][:, 0], log["pose"][:, 1], color="tab:blue", lw=1.2, label="actual")
    ax.set_aspect("equal")
    return _save_single(fig, ax, path, "MRAC: desired and actual trajectory", "X [m]", "Y [m]")


def mrac_states(log: dict, path: Path) -> Path:
    """Fig 5.2: the three states, desired and actual, against time."""
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for i, ax in enumerate(axes):
        ax.plot(log["t"], log["reference_pose"][:, i], "k--", lw=1.5, label="desired")
        ax.plot(log["t"], log["pose"][:, i], color="tab:blue", lw=1.0, label="actual")
        ax.set_ylabel(_STATE_LABELS[i])
        ax.grid(alpha=0.3)
    axes[0].legend(loc="upper left")
    axes[-1].set_xlabel("t [s]")
    axes[0].set_title("MRAC: states x, y, θ")
    return _save(fig, path)


def mrac_errors(log: dict, path: Path) -> Path:
    """Fig 5.3: tracking errors q - q_d (linear, and |e| on a log scale)."""
    e = log["pose"] - log["reference_pose"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for i, lab in enumerate(["e_x [m]", "e_y [m]", "e_θ [rad]"]):
        axes[0].plot(log["t"], e[:, i], label=lab)
        axes[1].semilogy(log["t"], np.maximum(np.abs(e[:, i]), 1e-12), label=lab)
    for ax in axes:
        ax.set_xlabel("t [s]")
        ax.grid(alpha=0.3, which="both")
        ax.legend()
    axes[0].set_title("Tracking errors")
    axes[1].set_title("|tracking errors| (log)")
    return _save(fig, path)


def _mass_inertia_axes(axes, bounds: dict, set_label: str, fontsize: int) -> None:
    """Labels, grid, legend and the parameter set (bounds["m"], bounds["I"]) of an m / I figure pair."""
    for ax, key, unit in [(axes[0], "m", "kg"), (axes[1], "I", "kg m²")]:
        lo, hi = bounds[key]
        ax.axhspan(lo, hi, color="0.9", zorder=0, label=set_label)
        ax.set_ylabel(f"{key} [{unit}]")
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=fontsize)


def mrac_parameters(log: dict, bounds: dict, path: Path) -> Path:
    """Fig 5.4: estimates of m (m1 from x, m2 from y, their mean) and I against the truth."""
    t = log["t"]
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    axes[0].plot(t, log["mass_estimates"][:, 0], color="tab:orange", lw=0.8, alpha=0.7, label="m̂₁ (from x)")
    axes[0].plot(t, log["mass_estimates"][:, 1], color="tab:green", lw=0.8, alpha=0.7, label="m̂₂ (from y)")
    axes[0].plot(t, log["estimates"][:, 0], color="tab:blue", lw=1.5, label="m̂ used")
    axes[0].plot(t, log["truth"][:, 0], "k--", lw=1.2, label="true m")
    axes[1].plot(t, log["estimates"][:, 2], color="tab:blue", lw=1.5, label="Î")
    axes[1].plot(t, log["truth"][:, 1], "k--", lw=1.2, label="true I")
    _mass_inertia_axes(axes, bounds, "projection set", fontsize=8)
    axes[1].set_xlabel("t [s]")
    axes[0].set_title("Parameter convergence")
    return _save(fig, path)


def mrac_step(logs: dict, model, size: float, path: Path, title: str = "Step response of x") -> Path:
    """Fig 5.5: step response of x of each run (label -> log, the run's final parameters frozen),
    against W_m's."""
    fig, ax = plt.subplots(figsize=(8, 4))
    for (name, log), c in zip(logs.items(), ["tab:blue", "tab:green", "tab:orange"]):
        ax.plot(log["t"], log["pose"][:, 0], color=c, lw=1.4, label=f"x, {name}")
    t = next(iter(logs.values()))["t"]
    ax.plot(t, size * model.step_response(t), "k--", lw=1.0, label="reference model W_m")
    ax.axhspan(size * 0.98, size * 1.02, color="0.85", label="±2 % band")
    ax.axvline(2.0, color="tab:red", lw=0.8, ls=":", label="2 s specification")
    return _save_single(fig, ax, path, title, "t [s]", "x [m]")


def mrac_consistent_parameters(log: dict, line: dict, bounds: dict, path: Path, label: str = "sine",
                               line_label: str = "straight line") -> Path:
    """Consistent modes: estimates of m and J = I + m x_ICR^2 on the run (`label`) and on a comparison run
    (`line_label`: the straight line, or the same path with the constrained model's friction)."""
    t = log["t"]
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for i, (key, unit, lab) in enumerate([("m", "kg", "m"), ("I", "kg m²", "J = I + m x_ICR²")]):
        ax = axes[i]
        ax.plot(t, log["estimates"][:, i], color="tab:blue", lw=1.5, label=f"{lab} estimate ({label})")
        ax.plot(line["t"], line["estimates"][:, i], color="tab:orange", lw=1.0, label=f"{lab} estimate ({line_label})")
        ax.plot(t, log["truth"][:, 0 if i == 0 else 2], "k--", lw=1.2, label=f"true {lab}")
        lo, hi = bounds[key]
        ax.axhspan(lo, hi, color="0.9", zorder=0, label="projection set")
        ax.set_ylabel(f"{lab} [{unit}]")
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    axes[1].set_xlabel("t [s]")
    axes[0].set_title("Parameter convergence (MRAC on the reduced dynamics 3.121)")
    return _save(fig, path)


def mrac_velocity_step(log: dict, pole: float, size: float, path: Path) -> Path:
    """Consistent mode: step response of v with the estimated parameters, against a/(s+a)."""
    t = log["t"]
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, log["body_velocity"][:, 0], color="tab:blue", lw=1.5, label="v, estimated parameters")
    ax.plot(t, size * (1 - np.exp(-pole * t)), "k--", lw=1.0, label="reference model a/(s+a)")
    ax.axhspan(size * 0.98, size * 1.02, color="0.85", label="±2 % band")
    return _save_single(fig, ax, path, "Step response of v (free-body plant, drive limits)", "t [s]", "v [m/s]")


def mrac_consistent_drive(log: dict, path: Path) -> Path:
    """Consistent mode: currents against the drive's limit, and where the estimator was frozen."""
    t = log["t"]
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    for i, lab in enumerate(["left", "right"]):
        axes[0].plot(t, log["current"][:, i], lw=1.0, label=f"i {lab}")
    axes[0].plot(t, log["current_limit"][:, 0], "k--", lw=0.8, label="I²t limit")
    axes[0].plot(t, -log["current_limit"][:, 0], "k--", lw=0.8)
    axes[0].set_ylabel("current [A]")
    axes[0].legend(fontsize=8)
    axes[1].plot(t, log["body_velocity"][:, 0], label="v")
    axes[1].plot(t, log["model_velocity"][:, 0], "--", label="v_m (model)")
    axes[1].plot(t, log["body_velocity"][:, 2], label="ω")
    axes[1].plot(t, log["model_velocity"][:, 1], "--", label="ω_m (model)")
    sat = log["saturated"] > 0.5
    if sat.any():
        axes[1].fill_between(t, 0, 1, where=sat, color="tab:red", alpha=0.2, transform=axes[1].get_xaxis_transform(),
                             label="saturated (estimator frozen)")
    axes[1].set_ylabel("[m/s], [rad/s]")
    axes[1].set_xlabel("t [s]")
    axes[1].legend(fontsize=8)
    for ax in axes:
        ax.grid(alpha=0.3)
    axes[0].set_title("Drive currents and model following")
    return _save(fig, path)


# ---- Arm computed-torque tracking (seed Figs 3.7-3.14) -------------------------


def arm_ee_path(log: dict, path: Path, title: str = "", arm=None) -> Path:
    """Fig 3.7: desired and actual flange path in 3D (base frame), with the error along the path;
    with `arm`, the arm at the run's start as the replay page draws it."""
    d, p, t = log["ee_desired"], log["ee_position"], log["t"]
    fig = plt.figure(figsize=(11, 4.8))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    drawn = draw_robot(ax, arm, log["q"][0]) if arm is not None else np.empty((0, 3))
    ax.plot(d[:, 0], d[:, 1], d[:, 2], "k--", lw=1.5, label="desired", zorder=10)
    ax.plot(p[:, 0], p[:, 1], p[:, 2], color="tab:blue", lw=1.0, label="actual", zorder=10)
    ax.scatter(*p[0], color="tab:red", s=15, label="start (actual)", zorder=11)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    _equal_box(ax, np.vstack([d, drawn]), floor=0.0 if arm is not None else None)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(matplotlib.ticker.MaxNLocator(4))
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("Flange path (base frame)")
    ax2 = fig.add_subplot(1, 2, 2)
    err = np.linalg.norm(p - d, axis=1)
    ax2.semilogy(t, np.maximum(err, 1e-12), color="tab:blue")
    ax2.set_xlabel("t [s]")
    ax2.set_ylabel("|p - p_d| [m]")
    ax2.grid(alpha=0.3, which="both")
    ax2.set_title("Flange position error (log)")
    if title:
        fig.suptitle(title)
    return _save(fig, path)


def _joint_panels():
    """A 4 x 2 grid for the seven joints (the eighth panel off), shared time axis."""
    fig, axes = plt.subplots(4, 2, figsize=(11, 9), sharex=True)
    axes = axes.ravel()
    axes[7].axis("off")
    return fig, axes


def _finish_joint_panels(fig, axes, name: str, title: str, legend_loc: str) -> None:
    for ax in axes[:7]:
        ax.grid(alpha=0.3)
    axes[0].legend(loc=legend_loc, fontsize=8)
    axes[5].set_xlabel("t [s]")
    axes[5].tick_params(labelbottom=True)
    axes[6].set_xlabel("t [s]")
    fig.suptitle(name + (f" — {title}" if title else ""))


def arm_joint_angles(log: dict, path: Path, title: str = "") -> Path:
    """Figs 3.8-3.14: the seven joint angles, desired and actual, against time."""
    t = log["t"]
    fig, axes = _joint_panels()
    for i in range(7):
        ax = axes[i]
        ax.plot(t, log["q_d"][:, i], "k--", lw=1.5, label="desired")
        ax.plot(t, log["q"][:, i], color="tab:blue", lw=1.0, label="actual")
        ax.set_ylabel(f"q{i + 1} [rad]")
    _finish_joint_panels(fig, axes, "Joint angles", title, "best")
    return _save(fig, path)


def arm_joint_errors(log: dict, path: Path, title: str = "") -> Path:
    """Joint tracking errors e = q_d - q (linear, and |e| on a log scale)."""
    t, e = log["t"], log["q_d"] - log["q"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for i in range(7):
        axes[0].plot(t, e[:, i], lw=1.0, label=f"e{i + 1}")
        axes[1].semilogy(t, np.maximum(np.abs(e[:, i]), 1e-14), lw=0.8, label=f"e{i + 1}")
    for ax in axes:
        ax.set_xlabel("t [s]")
        ax.grid(alpha=0.3, which="both")
    axes[0].set_ylabel("q_d - q [rad]")
    axes[0].legend(ncol=4, fontsize=8)
    axes[0].set_title("Joint errors")
    axes[1].set_title("|joint errors| (log)")
    if title:
        fig.suptitle(title)
    return _save(fig, path)


def arm_torques(log: dict, peak, path: Path, title: str = "") -> Path:
    """Applied joint torques against their peak limits (Table 2.2), one panel per joint."""
    t = log["t"]
    fig, axes = _joint_panels()
    for i in range(7):
        ax = axes[i]
        ax.plot(t, log["tau"][:, i], color="tab:blue", lw=1.0, label="applied τ")
        ax.axhline(peak[i], color="tab:red", ls=":", lw=1.0, label="± peak")
        ax.axhline(-peak[i], color="tab:red", ls=":", lw=1.0)
        lim = max(np.abs(log["tau"][:, i]).max(), 1e-6)
        ax.set_ylim(-min(1.3 * peak[i], 1.5 * lim + 0.05 * peak[i]), min(1.3 * peak[i], 1.5 * lim + 0.05 * peak[i]))
        ax.set_ylabel(f"τ{i + 1} [N m]")
        ax.text(0.99, 0.95, f"peak ±{peak[i]:g} N m, max |τ| {lim:.2f}", transform=ax.transAxes, ha="right",
                va="top", fontsize=8)
    _finish_joint_panels(fig, axes, "Joint torques", title, "lower left")
    return _save(fig, path)


def arm_error_comparison(logs: dict, path: Path, title: str = "") -> Path:
    """Flange position error of several runs (label -> log) on one log-scale axis."""
    fig, ax = plt.subplots(figsize=(9, 4.2))
    for label, log in logs.items():
        err = np.linalg.norm(log["ee_position"] - log["ee_desired"], axis=1)
        ax.semilogy(log["t"], np.maximum(err, 1e-12), lw=1.2, label=label)
    return _save_single(fig, ax, path, title or "Flange position error", "t [s]", "|p - p_d| [m]", grid="both")


def mrac_direct_parameters(logs: dict, bounds: dict, path: Path) -> Path:
    """Mode seed-direct: m implied by the x law (and the y law) and I by the theta law, per adaptive form."""
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    colors = ["tab:blue", "tab:green", "tab:orange", "tab:purple"]
    for (name, log), c in zip(logs.items(), colors):
        axes[0].plot(log["t"], log["estimates"][:, 0], color=c, lw=1.4, label=f"m̂ (x law), {name}")
        if name.startswith("direct"):
            axes[0].plot(log["t"], log["estimates"][:, 1], color=c, lw=0.8, ls=":", label=f"m̂ (y law), {name}")
        axes[1].plot(log["t"], log["estimates"][:, 2], color=c, lw=1.4, label=f"Î, {name}")
    first = next(iter(logs.values()))
    axes[0].plot(first["t"], first["truth"][:, 0], "k--", lw=1.2, label="true m")
    axes[1].plot(first["t"], first["truth"][:, 1], "k--", lw=1.2, label="true I")
    _mass_inertia_axes(axes, bounds, "prior", fontsize=7)
    axes[1].set_xlabel("t [s]")
    axes[0].set_title("Parameter convergence: direct and indirect forms (implied m, I)")
    return _save(fig, path)


# ---------------------------------------------------------------- the mobile manipulator (whole-body runs)

def _base_outline(mm) -> np.ndarray:
    """The base's footprint in its frame B, (5, 2) closed: the wheel contact rectangle (axles a and b,
    half track c) grown by the tyre radius, the outline drawn for the RMP400 (its body is not modelled)."""
    p = mm.base.params
    r = p["wheel_radius"]
    x0, x1, y = -p["rear_axle"] - r, p["front_axle"] + r, p["half_track"] + 0.3 * r
    return np.array([[x0, -y], [x1, -y], [x1, y], [x0, y], [x0, -y]])


def _in_world(q_b: np.ndarray, points_B: np.ndarray) -> np.ndarray:
    """Points (k, 2) of B in the world at base pose q_b = [x, y, beta]."""
    c, s = np.cos(q_b[2]), np.sin(q_b[2])
    return points_B @ np.array([[c, s], [-s, c]]) + q_b[:2]


def _arm_points(mm, q: np.ndarray) -> np.ndarray:
    """(..., n + 2, 3): the mount point on the deck, the joint origins and the flange, in the world."""
    frames = mm.arm.frames(q[..., 3:])                       # (..., n + 1, 4, 4) in the arm's frame A
    c, s = np.cos(q[..., 2]), np.sin(q[..., 2])
    B = np.zeros(q.shape[:-1] + (4, 4))
    B[..., 0, 0], B[..., 0, 1], B[..., 1, 0], B[..., 1, 1] = c, -s, s, c
    B[..., 2, 2] = B[..., 3, 3] = 1.0
    B[..., 0, 3], B[..., 1, 3] = q[..., 0], q[..., 1]
    A = B @ mm.mount                                          # (..., 4, 4)
    joints = (A[..., None, :, :] @ frames)[..., :3, 3]
    return np.concatenate([A[..., None, :3, 3], joints], axis=-2)


def whole_body_path(log: dict, path: Path, title: str = "") -> Path:
    """The end-effector path in 3-D (desired and actual) with the base's path on the ground."""
    d, p, q = log["desired_position"], log["ee_position"], log["q"]
    fig = plt.figure(figsize=(7.5, 6))
    ax = fig.add_subplot(projection="3d")
    ax.plot(d[:, 0], d[:, 1], d[:, 2], "k--", lw=1.2, label="desired end-effector")
    ax.plot(p[:, 0], p[:, 1], p[:, 2], color="tab:blue", lw=1.0, label="end-effector")
    ax.plot(q[:, 0], q[:, 1], np.zeros(len(q)), color="tab:orange", lw=1.5, label="base (on the ground)")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    # Each axis spans its data (z from the ground), at true scale: a path 8 m long and 0.6 m wide
    # in a cube would flatten the helix.
    pts = np.vstack([d, p, np.column_stack([q[:, :2], np.zeros(len(q))])])
    lo, hi = pts.min(axis=0) - 0.2, pts.max(axis=0) + 0.2
    lo[2] = 0.0
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(lo[2], hi[2])
    ax.set_box_aspect(hi - lo)
    for axis in (ax.xaxis, ax.zaxis):
        axis.set_major_locator(matplotlib.ticker.MaxNLocator(3))
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title(title or "End-effector and base paths (world)")
    return _save(fig, path)


def whole_body_top_view(mm, log: dict, path: Path, title: str = "", footprints: int = 9) -> Path:
    """Top view: the paths, and the base's footprint and arm (projected) at `footprints` instants."""
    q, p, d = log["q"], log["ee_position"], log["desired_position"]
    fig, ax = plt.subplots(figsize=(7, 6.5))
    ax.plot(d[:, 0], d[:, 1], "k--", lw=1.0, label="desired end-effector")
    ax.plot(p[:, 0], p[:, 1], color="tab:blue", lw=0.8, label="end-effector")
    ax.plot(q[:, 0], q[:, 1], color="tab:orange", lw=1.5, label="base")
    outline = _base_outline(mm)
    for k, i in enumerate(np.linspace(0, len(q) - 1, footprints).astype(int)):
        ax.plot(*_in_world(q[i], outline).T, color="tab:gray", lw=1.0, label="footprint" if k == 0 else None)
        ax.plot(*_arm_points(mm, q[i])[:, :2].T, color="tab:green", lw=1.0, marker=".", ms=3,
                label="arm (projected)" if k == 0 else None)
        ax.annotate(f"{log['t'][i]:.0f} s", q[i, :2], fontsize=7, color="tab:gray")
    ax.set_aspect("equal", adjustable="datalim")
    return _save_single(fig, ax, path, title or "Top view (world)", "x [m]", "y [m]")


def whole_body_joints(mm, log: dict, path: Path, title: str = "") -> Path:
    """The arm's joint angles against their limits."""
    t, q_a = log["t"], log["q"][:, 3:]
    lo, hi = mm.arm.joint_limits
    n = q_a.shape[1]
    fig, axes = plt.subplots((n + 1) // 2, 2, figsize=(10, 1.9 * ((n + 1) // 2)), sharex=True)
    for i, ax in enumerate(axes.flat):
        if i >= n:
            ax.axis("off")
            continue
        ax.plot(t, q_a[:, i], color="tab:blue", lw=1.0)
        for limit in (lo[i], hi[i]):
            if np.isfinite(limit):
                ax.axhline(limit, color="tab:red", ls="--", lw=0.8)
        ax.set_ylabel(f"q{i + 1} [rad]")
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    fig.suptitle(title or "Joint angles and their limits (dashed)")
    return _save(fig, path)


def whole_body_comparison(mm, logs: dict, path: Path, title: str = "") -> Path:
    """The arm's manipulability and the joint-limit margin against time for every resolver."""
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    lo, hi = mm.arm.joint_limits
    finite = np.isfinite(lo) & np.isfinite(hi)
    for name, log in logs.items():
        q_a = log["q"][:, 3:]
        ax1.plot(log["t"], mm.arm.manipulability(q_a), lw=1.0, label=name)
        ax2.plot(log["t"], np.minimum(q_a - lo, hi - q_a)[:, finite].min(axis=1), lw=1.0, label=name)
    ax1.set_ylabel("manipulability w")
    ax2.set_ylabel("joint-limit margin [rad]")
    ax2.set_xlabel("t [s]")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
    ax1.legend(ncol=4, fontsize=8)
    fig.suptitle(title or "Manipulability and joint-limit margin of every resolver")
    return _save(fig, path)


def whole_body_animation(mm, log: dict, path: Path, title: str = "", fps: float = 1.0, dpi: int = 80) -> Path:
    """A GIF of the whole robot (base box, wheels, arm links) and the end-effector's trail,
    sampled at `fps` frames per simulated second and played at 10 frames per second
    (matplotlib's animation, Pillow writer). mplot3d draws a frame in ~0.1 s: one per simulated
    second keeps a 40 s run at ~4 s."""
    from matplotlib.animation import FuncAnimation, PillowWriter

    t, q = log["t"], log["q"]
    index = np.unique(np.searchsorted(t, np.arange(t[0], t[-1] + 1e-9, 1.0 / fps)).clip(0, len(t) - 1))
    arm = _arm_points(mm, q[index])                            # (frames, n + 2, 3)
    p = mm.base.params
    outline = _base_outline(mm)
    deck = mm.mount[2, 3]
    wheels_B = np.array([[p["front_axle"], p["half_track"]], [p["front_axle"], -p["half_track"]],
                         [-p["rear_axle"], p["half_track"]], [-p["rear_axle"], -p["half_track"]]])
    fig = plt.figure(figsize=(5, 4.5))
    ax = fig.add_subplot(projection="3d")
    ax.grid(False)
    # The view follows the base (a window of +-1.5 m around it): the robot stays large on a long path.
    half = 1.5
    ax.set_zlim(0.0, max(2.0, float(np.max(arm[..., 2]))))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    d = log["desired_position"][:: max(1, len(t) // 2000)]
    desired, = ax.plot([], [], [], "k--", lw=0.8)
    bottom, = ax.plot([], [], [], color="tab:gray", lw=1.2)
    top, = ax.plot([], [], [], color="tab:gray", lw=1.2)
    wheels, = ax.plot([], [], [], "o", color="black", ms=5)
    links, = ax.plot([], [], [], "-o", color="tab:green", lw=2.5, ms=3)
    trail, = ax.plot([], [], [], color="tab:blue", lw=1.0)
    label = ax.set_title("")

    def draw(k):
        qb = q[index[k], :3]
        ax.set_xlim(qb[0] - half, qb[0] + half)
        ax.set_ylim(qb[1] - half, qb[1] + half)
        # mplot3d does not clip to the axes: only what is inside the window is drawn.
        seen = np.all(np.abs(d[:, :2] - qb[:2]) <= half, axis=1)
        desired.set_data_3d(*np.where(seen[:, None], d, np.nan).T)
        box = _in_world(qb, outline)
        bottom.set_data_3d(box[:, 0], box[:, 1], np.full(5, p["wheel_radius"]))
        top.set_data_3d(box[:, 0], box[:, 1], np.full(5, deck))
        w = _in_world(qb, wheels_B)
        wheels.set_data_3d(w[:, 0], w[:, 1], np.full(4, p["wheel_radius"]))
        links.set_data_3d(arm[k, :, 0], arm[k, :, 1], arm[k, :, 2])
        tip = arm[: k + 1, -1]
        tip = np.where(np.all(np.abs(tip[:, :2] - qb[:2]) <= half, axis=1)[:, None], tip, np.nan)
        trail.set_data_3d(tip[:, 0], tip[:, 1], tip[:, 2])
        label.set_text(f"{title}  t = {t[index[k]]:.1f} s" if title else f"t = {t[index[k]]:.1f} s")
        return desired, bottom, top, wheels, links, trail

    FuncAnimation(fig, draw, frames=len(index), blit=False).save(path, writer=PillowWriter(fps=10), dpi=dpi)
    plt.close(fig)
    return path


def whole_body_figures(mm, log: dict, out: Path, title: str) -> list[Path]:
    """Every figure of one whole-body run."""
    return [whole_body_path(log, out / "whole_body_path.png", title),
            whole_body_top_view(mm, log, out / "whole_body_top_view.png", title),
            whole_body_joints(mm, log, out / "whole_body_joints.png", title),
            whole_body_animation(mm, log, out / "whole_body.gif", title)]


def _events(ax, events) -> None:
    for k, te in enumerate(events):
        ax.axvline(te, color="tab:gray", ls=":", lw=1.0, label="payload picked up / put down" if k == 0 else None)


def mobile_manipulation_parameters(log: dict, x_icr: float, events, path: Path, title: str = "") -> Path:
    """The seed's Fig 5.4 for parameters that vary: m_hat against m(t), I_hat against I(t) (J = I + m x_icr^2)."""
    t, est = log["t"], log["estimates"]
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    i_hat = est[:, 1] - est[:, 0] * x_icr ** 2
    for ax, true, hat, label in [(axes[0], log["mass"], est[:, 0], "m [kg]"),
                                 (axes[1], log["yaw_inertia"], i_hat, "I [kg m²] (about B's vertical axis)")]:
        ax.plot(t, true, "k", lw=1.2, label="true")
        ax.plot(t, hat, color="tab:blue", lw=1.0, label="controller's")
        _events(ax, events)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_title(title or "Estimates against the time-varying parameters")
    axes[1].set_xlabel("t [s]")
    return _save(fig, path)


def mobile_manipulation_errors(log: dict, events, path: Path, title: str = "") -> Path:
    """End-effector error against the task and the base's error against its reference, over time."""
    t = log["t"]
    ee = np.linalg.norm(log["ee_position"] - log["desired_position"], axis=1)
    base = np.linalg.norm(log["q"][:, :2] - log["reference_configuration"][:, :2], axis=1)
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.semilogy(t, np.maximum(ee, 1e-9), color="tab:blue", lw=1.0, label="end-effector |p - p_d|")
    ax.semilogy(t, np.maximum(base, 1e-9), color="tab:orange", lw=1.0, label="base |(x, y) - (x_d, y_d)|")
    _events(ax, events)
    return _save_single(fig, ax, path, title or "Tracking errors", "t [s]", "error [m]", grid="both")


def mobile_manipulation_wheel_torques(log: dict, peak: float, continuous: float, path: Path, title: str = "") -> Path:
    """Each side's wheel torque (its two motors share the current) against the drive's limits."""
    t, tau = log["t"], log["side_torque"] / 2
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, tau[:, 0], lw=1.0, label="left wheels")
    ax.plot(t, tau[:, 1], lw=1.0, label="right wheels")
    for limit, style, label in [(peak, "--", "peak"), (continuous, ":", "continuous")]:
        ax.axhline(limit, color="tab:red", ls=style, lw=0.8, label=f"{label} limit")
        ax.axhline(-limit, color="tab:red", ls=style, lw=0.8)
    return _save_single(fig, ax, path, title or "Wheel torques", "t [s]", "torque per wheel [N m]")


def mobile_manipulation_joint_torques(log: dict, limits: np.ndarray, path: Path, title: str = "") -> Path:
    """The arm's applied joint torques against their peak limits."""
    t, tau = log["t"], log["joint_torque"]
    n = tau.shape[1]
    fig, axes = plt.subplots((n + 1) // 2, 2, figsize=(10, 1.9 * ((n + 1) // 2)), sharex=True)
    for i, ax in enumerate(axes.flat):
        if i >= n:
            ax.axis("off")
            continue
        ax.plot(t, tau[:, i], color="tab:blue", lw=1.0)
        ax.axhline(limits[i], color="tab:red", ls="--", lw=0.8)
        ax.axhline(-limits[i], color="tab:red", ls="--", lw=0.8)
        ax.set_ylabel(f"tau{i + 1} [N m]")
        ax.grid(alpha=0.3)
    fig.suptitle(title or "Joint torques and their peak limits")
    return _save(fig, path)


def mobile_manipulation_figures(mm, log: dict, config: dict, out: Path, title: str, animation: bool) -> list[Path]:
    """Every figure of one mobile-manipulation run (the GIF only when `animation`)."""
    events = [config["payload"]["pick_time"], config["payload"]["release_time"]]
    figures = [
        mobile_manipulation_parameters(log, config["controller"]["x_icr"], events, out / "parameters.png", title),
        mobile_manipulation_errors(log, events, out / "errors.png", title),
        whole_body_top_view(mm, log, out / "base_path.png", title),
        mobile_manipulation_wheel_torques(log, mm.base.peak_wheel_torque, mm.base.continuous_wheel_torque,
                                          out / "wheel_torques.png", title),
        mobile_manipulation_joint_torques(log, mm.arm.torque_limits, out / "joint_torques.png", title),
    ]
    if animation:
        figures.append(whole_body_animation(mm, log, out / "mobile_manipulation.gif", title))
    return figures


_DISABLED = contextvars.ContextVar("mobman_plots_disabled", default=False)


@contextmanager
def disabled():
    """No figure drawn inside: the figure functions (those returning a Path) return None (a run's metrics without
    its plotting time, mobman/sweep)."""
    token = _DISABLED.set(True)
    try:
        yield
    finally:
        _DISABLED.reset(token)


def _skippable(draw):
    @functools.wraps(draw)
    def figure(*args, **kwargs):
        return None if _DISABLED.get() else draw(*args, **kwargs)
    return figure


# Every figure function of this module, also one added later, honours disabled().
for _name, _function in list(globals().items()):
    if (callable(_function) and not _name.startswith("_") and getattr(_function, "__module__", "") == __name__
            and getattr(_function, "__annotations__", {}).get("return") == "Path"):
        globals()[_name] = _skippable(_function)


def _thin(log: dict, points: int = 4000) -> dict:
    """Every k-th sample of a long log, for figures (100 s at 1 kHz is 100 000 points per line)."""
    step = max(1, len(log["t"]) // points)
    return {k: v[::step] if isinstance(v, np.ndarray) and v.shape[:1] == log["t"].shape else v for k, v in log.items()}


def _traction_time(logs: dict, channel: str, path: Path, title: str, ylabel: str, ref: str | None = None,
                   level: float | None = None) -> Path:
    """One channel of each controller's run against time (and its reference channel, or a level)."""
    fig, ax = plt.subplots(figsize=(9, 4))
    for kind, log in logs.items():
        log = _thin(log)
        line, = ax.plot(log["t"], log[channel], lw=1, label=kind)
        if ref is not None:
            ax.plot(log["t"], log[ref], lw=0.8, ls="--", color=line.get_color(), label=f"{kind}: {ref}")
    if level is not None:
        ax.axhline(level, color="k", lw=0.8, ls=":", label="reference")
    return _save_single(fig, ax, path, title, "t [s]", ylabel)


def traction_wheel_speeds(logs: dict, path: Path, title: str = "") -> Path:
    return _traction_time(logs, "omega", path, title, "wheel speed [rad/s]", ref="omega_m")


def traction_wheel_slip(logs: dict, path: Path, title: str = "", level: float | None = None) -> Path:
    return _traction_time(logs, "slip", path, title, "slip ratio [-]", level=level)


def traction_wheel_torque(logs: dict, path: Path, title: str = "") -> Path:
    return _traction_time(logs, "tau", path, title, "torque [N m]")


def traction_path(logs: dict, left_time: float, path: Path, title: str = "") -> Path:
    """Each controller's path and the track, the region left of the track shaded from left_time on."""
    fig, ax = plt.subplots(figsize=(10, 4))
    logs = {kind: _thin(log) for kind, log in logs.items()}
    first = next(iter(logs.values()))
    track = first["pose_d"]
    ax.plot(track[:, 0], track[:, 1], "k--", lw=1, label="track")
    icy = first["t"] >= left_time
    if icy.any():
        ax.fill_between(track[icy, 0], track[icy, 1], track[icy, 1] + 3.0, color="tab:cyan", alpha=0.25,
                        label="low mu (left of the track)")
    for kind, log in logs.items():
        ax.plot(log["pose"][:, 0], log["pose"][:, 1], lw=1.2, label=kind)
    ax.set_ylim(min(track[:, 1].min() - 2.0, -3.0), track[:, 1].max() + 3.5)
    return _save_single(fig, ax, path, title, "x [m]", "y [m]")


def traction_base_wheels(logs: dict, channel: str, ylabel: str, path: Path) -> Path:
    """A per-wheel channel of each controller's run: one panel per controller, one line per wheel."""
    fig, axes = plt.subplots(len(logs), 1, figsize=(9, 2.6 * len(logs)), sharex=True, squeeze=False)
    names = ["1 rear-left", "2 front-left", "3 front-right", "4 rear-right"]
    for ax, (kind, log) in zip(axes[:, 0], ((k, _thin(v)) for k, v in logs.items())):
        for i in range(4):
            ax.plot(log["t"], log[channel][:, i], lw=0.9, label=names[i])
        if channel == "omega":
            ax.plot(log["t"], log["omega_ref"][:, 0], "k:", lw=0.8, label="reference (left)")
            ax.plot(log["t"], log["omega_ref"][:, 3], "k--", lw=0.8, label="reference (right)")
        ax.set_ylabel(ylabel)
        ax.set_title(kind)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7, ncol=3)
    axes[-1, 0].set_xlabel("t [s]")
    return _save(fig, path)


def tyre_curves(models: dict, path: Path) -> Path:
    """mu against the slip ratio of each tyre model, its peak marked."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    s = np.linspace(0.0, 1.0, 401)
    for name, model in models.items():
        line, = ax.plot(s, model.mu(s), lw=1.2, label=name)
        s_peak, mu_peak = model.peak()
        ax.plot([s_peak], [mu_peak], "o", color=line.get_color(), ms=4)
    return _save_single(fig, ax, path, "mu-slip curves of the tyre models (peaks marked)", "slip ratio [-]", "mu [-]")


# ---- identification of the base's parameters (mobman.identification.base, docs/identification.md, "The base") ----------
@_skippable
def identification_base_heldout(held_out: dict, path: Path) -> Path:
    """Held-out run: the measured side torques (3.70, filtered currents) and those the identified model, the MRAC's
    final estimates and the true parameters predict along the same measured motion; below, each prediction's
    error (they overlap at the scale of the torques)."""
    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True, gridspec_kw={"height_ratios": [2, 2, 1.5]})
    t = held_out["t"]
    models = (("identified", "identified model", "tab:blue", "-"), ("mrac", "MRAC's final m̂, Ĵ", "tab:orange", "--"),
              ("truth", "true parameters", "k", ":"))
    for i, (ax, side) in enumerate(zip(axes[:2], ("left", "right"))):
        ax.plot(t, held_out["measured"][:, i], color="0.3", lw=1.6, label="measured")
        for key, label, color, ls in models:
            ax.plot(t, held_out[key][:, i], color=color, lw=0.9, ls=ls, label=label)
        ax.set_ylabel(f"τ_{side} [N m]")
        ax.grid(alpha=0.3)
    for key, label, color, ls in models:
        axes[2].plot(t, held_out[key][:, 0] - held_out["measured"][:, 0], color=color, lw=0.9, ls=ls, label=label)
    axes[2].set_ylabel("predicted − measured,\nleft [N m]")
    axes[2].grid(alpha=0.3)
    axes[0].legend(fontsize=8, ncol=2)
    axes[-1].set_xlabel("t [s]")
    axes[0].set_title("Held-out run: measured and predicted side torques")
    return _save(fig, path)


@_skippable
def identification_base_estimates(estimates: dict, ci: dict, truth: dict, confidence: float, path: Path) -> Path:
    """Each estimate with its confidence interval against the truth: m, I and the friction coefficients as
    estimate / truth, x_ICR in millimetres."""
    ratios = ("m", "I", "mu_longitudinal", "mu_lateral")
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4), gridspec_kw={"width_ratios": [4, 1]})
    y = [estimates[k] / truth[k] for k in ratios]
    ax.errorbar(range(len(ratios)), y, yerr=[ci[k] / abs(truth[k]) for k in ratios], fmt="o", capsize=5,
                color="tab:blue", label=f"estimate, {confidence:.0%} interval")
    ax.axhline(1.0, color="k", ls="--", lw=1, label="truth")
    ax.set_xticks(range(len(ratios)), ["m", "I", "μ_longitudinal", "μ_lateral"])
    ax.set_ylabel("estimate / truth")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    bx.errorbar([0], [estimates["x_icr"] * 1e3], yerr=[ci["x_icr"] * 1e3], fmt="o", capsize=5, color="tab:blue")
    bx.axhline(truth["x_icr"] * 1e3, color="k", ls="--", lw=1)
    bx.set_xticks([0], ["x_ICR"])
    bx.set_ylabel("x_ICR [mm]")
    bx.grid(alpha=0.3)
    ax.set_title("Batch estimates against the truth")
    return _save(fig, path)


@_skippable
def identification_base_history(history: dict, mrac: dict, truth: dict, path: Path) -> Path:
    """The MRAC's online m̂, Î against the batch estimate on the data up to t (with its interval; absent while
    the data do not identify it)."""
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    t = mrac["t"]
    step = max(1, len(t) // 4000)
    for ax, key, online, unit in ((axes[0], "m", "m_hat", "kg"), (axes[1], "I", "I_hat", "kg m²")):
        ax.plot(t[::step], mrac[online][::step], color="tab:orange", lw=1.2, label="MRAC (online)")
        ax.errorbar(history["t_end"], history[key], yerr=history[f"{key}_ci"], fmt="o", ms=4, capsize=3,
                    color="tab:blue", label="batch least squares on [0, t]")
        ax.axhline(truth[key], color="k", ls="--", lw=1, label="truth")
        ax.set_ylabel(f"{key} [{unit}]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[-1].set_xlabel("t [s]")
    axes[0].set_title("Online (MRAC) and batch estimates on the identification run")
    return _save(fig, path)


def identification_base_figures(result, out_dir: Path) -> list[str]:
    """The base identification's figures (a mobman.identification.base.BaseIdentification) in out_dir."""
    m = result.metrics
    out_dir = Path(out_dir)
    paths = [identification_base_heldout(result.held_out, out_dir / "identification_base_heldout.png"),
             identification_base_estimates(m["estimates"], m["ci"], m["truth"], m["confidence"],
                                           out_dir / "identification_base_estimates.png"),
             identification_base_history(result.history, result.mrac, m["truth"],
                                         out_dir / "identification_base_history.png")]
    return [str(p) for p in paths if p is not None]


# ---- Identification of the arm's dynamic parameters (docs/identification.md) -------------------------------
@_skippable
def identification_trajectory(trajectory, arm, path: Path, samples: int = 1000) -> Path:
    """The exciting trajectory over one period: per joint q, qd and qdd as fractions of their limits (the
    position about the middle of its range, over half the range), the limits at +-1."""
    t = np.linspace(0.0, trajectory.period, samples)
    q, qd, qdd = trajectory.sample(t)
    lower, upper = arm.joint_limits
    rows = [((q - (upper + lower) / 2) / ((upper - lower) / 2), "position (q - mid) / half range"),
            (qd / arm.velocity_limits, "velocity qd / limit"), (qdd / arm.acceleration_limits, "acceleration qdd / limit")]
    fig, axes = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    for ax, (x, label) in zip(axes, rows):
        for j in range(x.shape[1]):
            ax.plot(t, x[:, j], lw=1.0, label=f"joint {j + 1}")
        for level in (-1.0, 1.0):
            ax.axhline(level, color="tab:red", ls=":", lw=1.0)
        ax.set_ylabel(label, fontsize=9)
        ax.grid(alpha=0.3)
    axes[0].legend(ncol=7, fontsize=7, loc="upper center")
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(f"Exciting trajectory (Fourier, {trajectory.harmonics} harmonics, period {trajectory.period:g} s); "
                 "limits dotted")
    return _save(fig, path)


@_skippable
def identification_heldout_torque(t, measured, predicted, path: Path) -> Path:
    """Measured (filtered) and predicted joint torques on the held-out trajectory, one panel per joint."""
    fig, axes = _joint_panels()
    for i in range(measured.shape[1]):
        ax = axes[i]
        ax.plot(t, measured[:, i], color="k", lw=1.5, label="measured")
        ax.plot(t, predicted[:, i], color="tab:orange", lw=1.0, ls="--", label="predicted")
        err = np.sqrt(np.mean((predicted[:, i] - measured[:, i]) ** 2) / np.mean(measured[:, i] ** 2))
        ax.set_ylabel(f"τ{i + 1} [N m]")
        ax.text(0.99, 0.95, f"rel. RMS error {100 * err:.2f} %", transform=ax.transAxes, ha="right", va="top",
                fontsize=8)
    _finish_joint_panels(fig, axes, "Held-out trajectory: measured vs predicted torque", "", "lower left")
    return _save(fig, path)


@_skippable
def identification_parameters(names, estimate, half_width, truth, path: Path) -> Path:
    """Each base parameter's estimate with its confidence interval against the truth (symmetric log scale)."""
    fig, ax = plt.subplots(figsize=(13, 5))
    x = np.arange(len(names))
    ax.errorbar(x, estimate, yerr=half_width, fmt="o", ms=3, color="tab:blue", ecolor="tab:blue", capsize=2,
                label="estimate ± confidence interval")
    ax.plot(x, truth, "x", color="tab:red", ms=5, label="truth")
    ax.set_yscale("symlog", linthresh=1e-3)
    ax.set_xticks(x)
    ax.set_xticklabels(names, rotation=90, fontsize=6)
    return _save_single(fig, ax, path, "Base parameters: physically consistent estimate vs truth", "",
                        "value [SI]")


@_skippable
def identification_singular_values(values: dict, path: Path) -> Path:
    """Singular values of the base regressor along trajectories (name -> descending values)."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for name, s in values.items():
        ax.semilogy(np.arange(1, len(s) + 1), s, "o-", ms=3, lw=1.0, label=f"{name}: cond {s[0] / s[-1]:.3g}")
    return _save_single(fig, ax, path, "Singular values of the base regressor Y_b", "index", "singular value",
                        grid="both")

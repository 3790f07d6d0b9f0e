"""matplotlib figures (no simulation here). Each function writes one PNG and
returns its path."""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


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


def arm_frames(frames: np.ndarray, path: Path) -> Path:
    """Stick figure of the chain through its joint frames, with each frame's axes."""
    fig = plt.figure(figsize=(6, 6))
    ax = fig.add_subplot(projection="3d")
    p = frames[:, :3, 3]
    ax.plot(p[:, 0], p[:, 1], p[:, 2], "-o", color="k", lw=2)
    scale = 0.08
    for F in frames:
        for k, c in enumerate("rgb"):
            a = F[:3, 3] + scale * F[:3, k]
            ax.plot([F[0, 3], a[0]], [F[1, 3], a[1]], [F[2, 3], a[2]], color=c, lw=1)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    lim = max(np.abs(p).max(), 0.5)
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_zlim(0, 2 * lim)
    ax.set_title("Joint frames (x red, y green, z blue)")
    return _save(fig, path)

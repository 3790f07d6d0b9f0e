"""Text report of an arm model (mobman info)."""
from __future__ import annotations

import numpy as np

from mobman.arm import Arm


def model_report(arm: Arm) -> str:
    lo, hi = arm.joint_limits
    lines = [repr(arm), ""]
    if arm.dh is not None:
        lines.append("DH table (standard; d, a in m, alpha, offset in deg)")
        lines.append(f"  {'joint':<10}{'d':>9}{'a':>9}{'alpha':>9}{'offset':>9}")
        for name, (d, a, alpha, off) in zip(arm.joint_names, arm.dh):
            lines.append(f"  {name:<10}{d:>9.4f}{a:>9.4f}{np.degrees(alpha):>9.1f}{np.degrees(off):>9.1f}")
        lines.append("")
    lines.append("Links (mass in kg, CoM in m in the link frame) and limits")
    lines.append(f"  {'joint':<10}{'mass':>8}  {'com':<24}{'lower':>8}{'upper':>8}"
                 f"{'vel rad/s':>10}{'acc':>8}{'tau nom':>9}{'tau max':>9}")
    for i, (name, inert) in enumerate(zip(arm.joint_names, arm.link_inertials)):
        com = " ".join(f"{c:+.4f}" for c in inert["com"])
        lines.append(f"  {name:<10}{inert['mass']:>8.3f}  {com:<24}{lo[i]:>8.2f}{hi[i]:>8.2f}"
                     f"{arm.velocity_limits[i]:>10.3f}{arm.acceleration_limits[i]:>8.3f}"
                     f"{arm.nominal_torque_limits[i]:>9.1f}{arm.torque_limits[i]:>9.1f}")
    lines += _extraction(arm)
    flange = arm.fk(np.zeros(arm.dof))[:3, 3]
    lines += ["", f"total mass      {arm.mass:.3f} kg",
              f"stretched reach {arm.stretched_reach:.4f} m",
              f"flange at q=0   {np.array2string(flange, precision=4, suppress_small=True)} m"]
    return "\n".join(lines)


def _extraction(arm: Arm) -> list[str]:
    """What a model taken from a URDF took from beyond its chain (nothing for a DH model)."""
    lines = []
    if arm.merged_links:
        lines += ["", "Links merged into the moving bodies (link -> body)"]
        lines += [f"  {link} -> {body}" for link, body in arm.merged_links.items()]
    if arm.locked_joints:
        lines += ["", "Locked joints (position in rad, m if prismatic)"]
        lines += [f"  {name:<30}{q:>10.4f}" for name, q in arm.locked_joints.items()]
    if arm.root_link and arm.root_link != arm.base_link:
        g = np.array2string(arm.root_gravity, precision=4, suppress_small=True)
        lines += ["", f"base below the root {arm.root_link!r}: root gravity in the base frame {g} m/s^2"]
    return lines

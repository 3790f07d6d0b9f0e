#!/usr/bin/env python3
"""The parts of mobman.MobileManipulator.lwa3_rmp400() as files the C++ loaders read.

C++ has no loader of data/lwa3_rmp400.toml (its [arm] names a DH file, its
[mount] holds arrays), so bench/bench_whole_body.cpp rebuilds the robot from
what Python loaded, through the C++ readers that exist:
  arm.urdf         mm.arm.to_urdf()            -> load_urdf_file: the joints (17 digits: masses,
                                                  inertias, limits, friction back exactly)
  dh.toml          mm.arm.dh, if the arm has one -> ArmModel::from_dh on those joints, as
                   the DH data file builds it (its placements; rpy in a URDF does not give
                   the DH rotations back to the last bit)
  base.toml        mm.base.to_dict()           -> load_base_params (the vehicle-file layout)
  whole_body.toml  [mount] r_ij, p_i; [base_body]; [limits]  -> read_number_table
  names.txt        the robot's name, its base link, the arm's base and tip links
  robot.urdf       mm.to_urdf(): the bench refuses to run unless C++ writes the same text
Run by the bench build (bench/CMakeLists.txt): python whole_body_model.py OUT_DIR
"""
from __future__ import annotations

import sys
from pathlib import Path

import mobman


def number_table(tables: dict[str, dict[str, float]]) -> str:
    """The flat TOML subset of io/number_table.hpp, every double with 17 significant digits."""
    lines = []
    for name, values in tables.items():
        lines.append(f"[{name}]")
        lines += [f"{key} = {float(v)!r}" for key, v in values.items()]
    return "\n".join(lines) + "\n"


def main(out: Path) -> None:
    mm = mobman.MobileManipulator.lwa3_rmp400()
    out.mkdir(parents=True, exist_ok=True)
    M = mm.mount
    mount = {f"r{i}{j}": M[i, j] for i in range(3) for j in range(3)}
    mount.update({f"p{i}": M[i, 3] for i in range(3)})
    files = {
        "arm.urdf": mm.arm.to_urdf(),
        "dh.toml": number_table({f"row{i}": dict(zip(("d", "a", "alpha", "theta_offset"), row))
                                 for i, row in enumerate(mm.arm.dh if mm.arm.dh is not None else [])}),
        "base.toml": number_table(mm.base.to_dict()),
        "whole_body.toml": number_table(dict(mount=mount, base_body=mm.base_body.to_dict(),
                                             limits=mm.limits.to_dict())),
        "names.txt": "\n".join([mm.name, mm.base_link, mm.arm.base_link, mm.arm.tip_link]) + "\n",
        "robot.urdf": mm.to_urdf(),
    }
    for name, text in files.items():
        (out / name).write_text(text)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(f"usage: {sys.argv[0]} OUT_DIR")
    main(Path(sys.argv[1]))

"""Fuzz harness: the URDF loader (Arm.from_urdf_string, and Arm.from_urdf on the
same bytes as a file), seeded with the shipped URDF.

The chain's end links are taken from the document itself (its first <link>,
and one chosen by the input's length), so that mutated documents get past
the name lookup into the tree, the fixed-link merge and the inertials. A
model that loads must give finite kinematics and dynamics at q = 0, and its
export (to_urdf) must load again to the same model.
"""
from __future__ import annotations

import os
import re

import numpy as np

import mobman
from oracle import SCRATCH, call, expect_finite, report

DATA = os.path.join(os.path.dirname(mobman.__file__), "data")
_LINK = re.compile(r'<link\s+name\s*=\s*"([^"]*)"')
_FILE = os.path.join(SCRATCH, "fuzz.urdf")


def seeds() -> list[bytes]:
    return [open(os.path.join(DATA, f), "rb").read() for f in sorted(os.listdir(DATA)) if f.endswith(".urdf")]


def _ends(xml: str, n: int) -> tuple[str, str]:
    names = _LINK.findall(xml) or ["base_link", "flange"]
    return names[0], names[n % len(names)] if n % 3 else names[-1]


def _check(arm, base: str, tip: str) -> None:
    z = np.zeros(arm.dof)
    expect_finite(call(arm.fk, z), "fk(0)")
    expect_finite(call(arm.mass_matrix, z), "mass_matrix(0)")
    expect_finite(call(arm.rnea, z, z, z), "rnea(0, 0, 0)")
    again = call(mobman.Arm.from_urdf_string, arm.to_urdf(), base, tip)
    if again is None:
        report("roundtrip", "to_urdf() of a loaded model does not load")
    # The export writes each placement as xyz/rpy text: the rpy round trip costs a few ulps.
    elif again.dof != arm.dof or not np.allclose(again.fk(z), arm.fk(z), rtol=1e-12, atol=1e-12):
        report("roundtrip", "to_urdf() then from_urdf_string changes the model")


def TestOneInput(data: bytes) -> None:
    xml = data.decode("utf-8", "replace")
    base, tip = _ends(xml, len(data))
    arm = call(mobman.Arm.from_urdf_string, xml, base, tip)
    if len(data) % 4 == 0:  # the file loader reads bytes itself (decoding, paths)
        with open(_FILE, "wb") as f:
            f.write(data)
        call(mobman.Arm.from_urdf, _FILE, base, tip)
    if arm is not None:
        _check(arm, base, tip)

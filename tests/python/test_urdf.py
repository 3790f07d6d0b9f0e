"""URDF in and out: the shipped file, round trips and refusals."""
from importlib import resources

import numpy as np
import pytest

import mobman
from conftest import random_q

URDF = resources.files("mobman") / "data" / "lwa3.urdf"


def test_shipped_urdf_is_generated_from_the_toml(lwa3):
    assert URDF.read_text() == lwa3.to_urdf(), (
        "data/lwa3.urdf is stale: python -m mobman.lwa3 > python/mobman/data/lwa3.urdf")


def test_round_trip_to_1e_12(lwa3):
    back = mobman.Arm.from_urdf(str(URDF), "base_link", "flange")
    Q = random_q(lwa3, 1000)
    np.testing.assert_allclose(back.fk(Q), lwa3.fk(Q), rtol=0, atol=1e-12)
    assert back.mass == pytest.approx(lwa3.mass, abs=1e-12)
    for a, b in zip(back.link_inertials, lwa3.link_inertials):
        np.testing.assert_allclose(a["inertia"], b["inertia"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(a["com"], b["com"], rtol=0, atol=1e-12)
    np.testing.assert_array_equal(back.joint_limits[0], lwa3.joint_limits[0])
    np.testing.assert_allclose(back.torque_limits, lwa3.torque_limits)
    assert back.joint_names == lwa3.joint_names


def test_sub_chain(lwa3):
    sub = mobman.Arm.from_urdf(str(URDF), "base_link", "link_4")
    assert sub.dof == 4
    q = random_q(lwa3, 3)
    np.testing.assert_allclose(sub.frames(q[:, :4])[:, 3, :3, 3], lwa3.frames(q)[:, 3, :3, 3], atol=1e-14)


def _robot(body):
    return f'<robot name="r">{body}</robot>'


LINK = ('<link name="{}"><inertial><mass value="1"/>'
        '<inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>')
JOINT = ('<joint name="{0}" type="{1}"><parent link="{2}"/><child link="{3}"/><axis xyz="0 0 1"/>'
         '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>')


@pytest.mark.parametrize("xml, base, tip, match", [
    ("<robot", "a", "b", "cannot parse"),
    ("not xml at all", "a", "b", "cannot parse"),
    (_robot(LINK.format("a") + LINK.format("b") + JOINT.format("j", "revolute", "a", "b")), "x", "b",
     "base_link: unknown link 'x'"),
    (_robot(LINK.format("a") + LINK.format("b") + JOINT.format("j", "revolute", "a", "b")), "a", "y",
     "tip_link: unknown link 'y'"),
    (_robot(LINK.format("a") + LINK.format("b") + JOINT.format("j", "prismatic", "a", "b")), "a", "b",
     "prismatic"),
    (_robot(LINK.format("a") + '<link name="b"/>' + JOINT.format("j", "revolute", "a", "b")), "a", "b",
     "no <inertial>"),
    (_robot(LINK.format("a") + LINK.format("b") + LINK.format("c") + JOINT.format("j", "revolute", "a", "b")
            + JOINT.format("k", "revolute", "b", "c") + LINK.format("d") + JOINT.format("m", "revolute", "b", "d")),
     "a", "c", "side branch"),
])
def test_urdf_refusals(xml, base, tip, match):
    with pytest.raises(ValueError, match=match):
        mobman.Arm.from_urdf_string(xml, base, tip)


def test_missing_file():
    with pytest.raises(ValueError, match="cannot read file"):
        mobman.Arm.from_urdf("/no/such/file.urdf", "a", "b")

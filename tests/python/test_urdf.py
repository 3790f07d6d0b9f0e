"""URDF in and out: the shipped file, round trips and refusals."""
import os
from importlib import resources

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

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


def test_a_sub_chain_carries_the_rest_of_the_arm_locked(lwa3):
    """The joints below the tip are locked (at 0 or as given) and their links merged into the last body."""
    sub = mobman.Arm.from_urdf(str(URDF), "base_link", "link_4", locked={"joint_6": 0.7})
    assert sub.mass == pytest.approx(lwa3.mass, abs=1e-12)
    assert sub.locked_joints == {"joint_5": 0.0, "joint_6": 0.7, "joint_7": 0.0}
    assert sub.merged_links == {"link_5": "link_4", "link_6": "link_4", "link_7": "link_4", "flange": "link_4"}
    q = random_q(lwa3, 5)
    q[:, 4:] = [0.0, 0.7, 0.0]
    np.testing.assert_allclose(sub.gravity(q[:, :4]), lwa3.gravity(q)[:, :4], rtol=0, atol=1e-12)
    np.testing.assert_allclose(sub.mass_matrix(q[:, :4]), lwa3.mass_matrix(q)[:, :4, :4], rtol=0, atol=1e-12)
    bare = mobman.Arm.from_urdf(str(URDF), "base_link", "link_4", include_below_tip=False)
    assert bare.mass == pytest.approx(sum(i["mass"] for i in lwa3.link_inertials[:4]), abs=1e-12)
    assert bare.locked_joints == {} and bare.merged_links == {}


def test_a_model_not_taken_from_a_urdf_reports_nothing_taken(lwa3):
    assert lwa3.merged_links == {} and lwa3.locked_joints == {} and lwa3.root_link == ""
    np.testing.assert_array_equal(lwa3.base_in_root, np.eye(4))
    np.testing.assert_array_equal(lwa3.root_gravity, [0, 0, -9.81])


def test_a_movable_side_branch_is_locked_and_merged():
    xml = _robot(LINK.format("a") + LINK.format("b") + LINK.format("c") + LINK.format("d")
                 + JOINT.format("j", "revolute", "a", "b") + JOINT.format("k", "revolute", "b", "c")
                 + JOINT.format("m", "revolute", "b", "d"))
    arm = mobman.Arm.from_urdf_string(xml, "a", "c", locked={"m": 0.5})
    assert arm.locked_joints == {"m": 0.5} and arm.merged_links == {"d": "b"}
    assert arm.mass == pytest.approx(3.0)
    with pytest.raises(ValueError, match=r"locked: joint 'm' at 1.5 rad: outside its limits \[-1, 1\]"):
        mobman.Arm.from_urdf_string(xml, "a", "c", locked={"m": 1.5})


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
            + JOINT.format("k", "revolute", "b", "c") + LINK.format("d") + JOINT.format("m", "floating", "b", "d")),
     "a", "c", "joint 'm' is floating and off the chain: it cannot be locked"),
])
def test_urdf_refusals(xml, base, tip, match):
    with pytest.raises(ValueError, match=match):
        mobman.Arm.from_urdf_string(xml, base, tip)


THREE = _robot(LINK.format("a") + LINK.format("b") + JOINT.format("j", "revolute", "a", "b"))


# ---- Paths: each failure the system's OSError naming the path, or a ValueError prefixed with it.

def test_paths_that_cannot_be_read_raise_the_os_error_naming_the_path(tmp_path):
    with pytest.raises(IsADirectoryError, match=str(tmp_path)):
        mobman.Arm.from_urdf(tmp_path, "a", "b")
    with pytest.raises(FileNotFoundError, match="no_such.urdf"):
        mobman.Arm.from_urdf(tmp_path / "no_such.urdf", "a", "b")
    locked = tmp_path / "locked.urdf"
    locked.write_text(THREE)
    locked.chmod(0)
    if os.geteuid() != 0:  # root reads any file
        with pytest.raises(PermissionError, match="locked.urdf"):
            mobman.Arm.from_urdf(locked, "a", "b")


@pytest.mark.parametrize("bad", [b"\xff", b"\xe9", b"\xc0\xaf", b"\xed\xa0\x80", b"\xf4\x90\x80\x80", b"\xe2\x82"])
@pytest.mark.parametrize("at", [0, 7, 100, len(THREE)])
def test_bytes_that_are_not_utf8_name_the_path_and_offset(tmp_path, bad, at):
    data = THREE.encode()
    path = tmp_path / "latin.urdf"
    path.write_bytes(data[:at] + bad + data[at:])
    with pytest.raises(ValueError, match=f"{path}: .*invalid byte 0x{bad[0]:02x} at offset {at}$"):
        mobman.Arm.from_urdf(path, "a", "b")
    with pytest.raises(ValueError, match=f"offset {at}$"):
        mobman.Arm.from_urdf_string(data[:at] + bad + data[at:], "a", "b")


def test_lone_surrogates_and_nul_in_text_are_refused_with_their_offset():
    for bad in ["\ud800", "\udfff", "\x00"]:
        with pytest.raises(ValueError, match="offset 5$"):
            mobman.Arm.from_urdf_string(THREE[:5] + bad + THREE[5:], "a", "b")


def test_a_model_error_in_a_file_names_the_path(tmp_path):
    path = tmp_path / "r.urdf"
    path.write_text(THREE)
    with pytest.raises(mobman.ModelError, match=f"^{path}: base_link: unknown link 'x'"):
        mobman.Arm.from_urdf(path, "x", "b")
    assert mobman.Arm.from_urdf(path, "a", "b").dof == 1


# ---- Structure: cycles, depth, deep chains (generated).

def _chain_with_ring(n):
    body = LINK.format("base") + LINK.format("l0") + JOINT.format("j0", "revolute", "base", "l0")
    for i in range(n):
        body += LINK.format(f"c{i}") + JOINT.format(f"r{i}", "fixed" if i % 2 else "revolute", f"c{i}", f"c{(i + 1) % n}")
    return _robot(body)


@pytest.mark.parametrize("n", [1, 2, 3, 9, 200])
def test_cycles_are_refused_naming_a_joint_and_a_link(n, tmp_path):
    xml = _chain_with_ring(n)
    for tip in ["c0", f"c{n - 1}", "l0"]:
        with pytest.raises(ValueError, match=r"cycle: link 'c\d+' is its own ancestor through joint 'r\d+'"):
            mobman.Arm.from_urdf_string(xml, "base", tip)
    path = tmp_path / "ring.urdf"
    path.write_text(xml)
    from mobman.cli import main
    assert main(["info", "--urdf", str(path), "--base-link", "base", "--tip-link", "c0"]) == 2


def test_a_link_with_two_parent_joints_is_refused():
    body = LINK.format("base") + LINK.format("a") + LINK.format("b") + JOINT.format("j", "revolute", "base", "a")
    body += JOINT.format("k", "revolute", "a", "b") + JOINT.format("back", "revolute", "b", "a")
    with pytest.raises(ValueError, match="link 'a' is the child of two joints, 'back' and 'j'"):
        mobman.Arm.from_urdf_string(_robot(body), "base", "b")


def test_a_fixed_side_chain_30000_deep_is_merged():
    n = 30000
    body = [LINK.format("base"), LINK.format("a"), JOINT.format("j", "revolute", "base", "a")]
    for i in range(n):
        parent = f"s{i - 1}" if i else "a"
        body.append(LINK.format(f"s{i}").replace('value="1"', 'value="0.001"'))
        body.append(f'<joint name="f{i}" type="fixed"><parent link="{parent}"/><child link="s{i}"/>'
                    '<origin xyz="0.001 0 0"/></joint>')
    body.append('<link name="t"/><joint name="ft" type="fixed"><parent link="a"/><child link="t"/></joint>')
    arm = mobman.Arm.from_urdf_string(_robot("".join(body)), "base", "t")
    assert arm.mass == pytest.approx(1 + n * 0.001, abs=1e-9)


@pytest.mark.parametrize("open_tag", ["<a>", '<a x="/>">', "<a x='>'>", "<_\n>", "<é>"])
def test_nesting_deeper_than_the_limit_is_refused_before_parsing(open_tag):
    with pytest.raises(ValueError, match="nested deeper than 100"):
        mobman.Arm.from_urdf_string('<robot name="r">' + open_tag * 100_000, "a", "b")
    extension = "<g>" * 90 + "</g>" * 90  # within the limit: ignored by the loader
    assert mobman.Arm.from_urdf_string(THREE.replace("</robot>", extension + "</robot>"), "a", "b").dof == 1


# ---- Values: inertials merged or loaded, the model's numeric domain.

BAD_INERTIALS = [
    ('value="-1"', "mass"), ('value="0"', "mass"), ('value="1e300"', "mass"), ('value="1e-9"', "mass"),
    ('ixx="0.01"', None), ('ixx="-0.01"', "positive definite"), ('izz="0.05"', "triangle"),
    ('ixy="0.02"', "positive definite"), ('ixx="1e300" iyy="1e300" izz="1e300"', "principal moments"),
]


def _set(xml, assignment):
    """xml with the attribute values of `assignment` ('ixx="1" iyy="2"') replaced."""
    for part in assignment.split(" "):
        key = part.split("=")[0]
        start = xml.index(key + "=")
        xml = xml[:start] + part + xml[xml.index('"', start + len(key) + 2) + 1:]
    return xml


@pytest.mark.parametrize("change, match", BAD_INERTIALS)
def test_bad_inertials_of_fixed_children_are_refused(change, match):
    fixed = ('<joint name="f" type="fixed"><parent link="b"/><child link="cam"/></joint>'
             '<link name="t"/><joint name="ft" type="fixed"><parent link="b"/><child link="t"/></joint>')
    xml = THREE.replace("</robot>", _set(LINK.format("cam"), change) + fixed + "</robot>")
    if match is None:  # the unchanged value: accepted, and merged
        assert mobman.Arm.from_urdf_string(xml, "a", "t").mass == pytest.approx(2)
        return
    with pytest.raises(ValueError, match=f"link 'cam' <inertial>.*{match}"):
        mobman.Arm.from_urdf_string(xml, "a", "t")


@pytest.mark.parametrize("xyz", ["1e300 0 0", "0 -1e300 0", "0 0 1001", "1e4 1e4 1e4"])
def test_huge_origins_are_refused_naming_the_joint_and_the_bound(xyz):
    xml = THREE.replace('<axis xyz="0 0 1"/>', f'<origin xyz="{xyz}"/><axis xyz="0 0 1"/>')
    with pytest.raises(ValueError, match=r"joint 'j' origin xyz: \|[xyz]\| must be <= 1000 m"):
        mobman.Arm.from_urdf_string(xml, "a", "b")


@pytest.mark.parametrize("limit", ['upper="1e300"', 'velocity="1e300"', 'effort="1e300"'])
def test_huge_limits_are_refused_stating_the_domain(limit):
    xml = _robot(LINK.format("a") + LINK.format("b") + _set(JOINT, limit).format("j", "revolute", "a", "b"))
    with pytest.raises(ValueError, match="the model's domain"):
        mobman.Arm.from_urdf_string(xml, "a", "b")


# ---- Names: duplicates refused everywhere, every name written so that it reads back.

def _dh_joints(names, links):
    inertia = np.diag([0.02, 0.02, 0.03])
    return [dict(name=n, link=l, mass=1.0, com=[0, 0, 0.1], inertia=inertia, lower=-1, upper=1)
            for n, l in zip(names, links)]


@pytest.mark.parametrize("names, links, base, tip, match", [
    (["j", "j"], ["a", "b"], "base", "tip", "joints\\[1\\].name: duplicate joint name 'j'"),
    (["j", "k"], ["a", "a"], "base", "tip", "joints\\[1\\].link_name: duplicate link name 'a'"),
    (["j", "k"], ["a", "b"], "a", "tip", "duplicate link name 'a'"),
    (["j", "k"], ["a", "b"], "base", "base", "tip_link: duplicate link name 'base'"),
    (["j", "k"], ["a", "b"], "base", "b", "tip_link: 'b' is also the last joint's link"),
    (["", "k"], ["a", "b"], "base", "tip", "joints\\[0\\].name: must not be empty"),
    (["j", "k"], ["a", "b\n"], "base", "tip", "joints\\[1\\].link_name: must not contain control characters"),
])
def test_from_dh_table_refuses_names_that_do_not_round_trip(names, links, base, tip, match):
    dh = np.array([[0.1, 0.2, 0.3, 0.0]] * len(names))
    with pytest.raises(ValueError, match=match):
        mobman.Arm.from_dh_table("arm", dh, _dh_joints(names, links), base, tip)


NAME_CHARS = list("aZ09_-. /=:&<>\"'#;") + ["é", "€", "中", "😀", "&amp;", "<!--", "]]>"]
NAMES = st.lists(st.sampled_from(NAME_CHARS), min_size=1, max_size=6).map("".join)


@st.composite
def dh_arms(draw):
    n = draw(st.integers(1, 7))
    names = draw(st.lists(NAMES, min_size=2 * n + 2, max_size=2 * n + 2, unique=True))
    joint_names = draw(st.lists(NAMES, min_size=n, max_size=n, unique=True))
    real = st.floats(-1, 1)
    dh = [[draw(real), draw(real), draw(st.floats(-np.pi, np.pi)), draw(st.floats(-np.pi, np.pi))] for _ in range(n)]
    joints = []
    for i in range(n):
        a, b = draw(st.floats(1e-3, 1)), draw(st.floats(1e-3, 1))
        c = abs(a - b) + draw(st.floats(0.01, 0.99)) * (a + b - abs(a - b))
        quat = np.array([draw(st.floats(-1, 1)) for _ in range(4)]) + [1e-3, 0, 0, 0]
        w, x, y, z = quat / np.linalg.norm(quat)
        R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                      [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                      [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
        joint = dict(name=joint_names[i], link=names[i], mass=draw(st.floats(0.01, 10)),
                     com=[draw(st.floats(-0.5, 0.5)) for _ in range(3)], inertia=R @ np.diag([a, b, c]) @ R.T,
                     velocity=draw(st.floats(0.1, 10)), torque_peak=draw(st.floats(1, 100)),
                     viscous=draw(st.floats(0, 5)), coulomb=draw(st.floats(0, 5)))
        if draw(st.booleans()):
            joint.update(lower=draw(st.floats(-3, -0.1)), upper=draw(st.floats(0.1, 3)))
        joints.append(joint)
    return mobman.Arm.from_dh_table(draw(NAMES), np.array(dh), joints, names[2 * n], names[2 * n + 1])


@settings(max_examples=60, deadline=None)
@given(dh_arms())
def test_export_then_import_is_the_identity_on_generated_models(arm):
    back = mobman.Arm.from_urdf_string(arm.to_urdf(), arm.base_link, arm.tip_link)
    for attr in ["name", "base_link", "tip_link", "dof", "joint_names", "link_names"]:
        assert getattr(back, attr) == getattr(arm, attr), attr
    np.testing.assert_allclose(np.array(back.placements), np.array(arm.placements), rtol=0, atol=1e-12)
    for got, want in zip(back.link_inertials, arm.link_inertials):
        assert got["mass"] == want["mass"]
        np.testing.assert_allclose(got["com"], want["com"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(got["inertia"], want["inertia"], rtol=0, atol=1e-12)
    for attr in ["joint_limits", "velocity_limits", "acceleration_limits", "torque_limits", "nominal_torque_limits"]:
        np.testing.assert_array_equal(getattr(back, attr), getattr(arm, attr), attr)
    assert back.joint_friction == arm.joint_friction

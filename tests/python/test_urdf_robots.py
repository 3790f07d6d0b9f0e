"""Real robots from their own URDFs (example-robot-data): every serial arm
that can be extracted agrees with Pinocchio's reduced model of the same file
(every joint off the chain locked at the same configuration) in FK, Jacobian,
RNEA, mass matrix and gravity to 1e-9 at random states, and its export
round-trips through mobman and through Pinocchio with the same dynamics."""
import importlib.metadata
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import mobman
from conftest import random_q

pin = pytest.importorskip("pinocchio")
try:
    ROBOTS = importlib.metadata.distribution("example-robot-data").locate_file(
        "cmeel.prefix/share/example-robot-data/robots")
except importlib.metadata.PackageNotFoundError:
    pytest.skip("example-robot-data is not installed (pip install '.[test]')", allow_module_level=True)

TOL = 1e-9
STATES = 25

# (file, base_link, tip_link, positions of joints off the chain or above the base)
ARMS = {
    "panda": ("panda_description/urdf/panda.urdf", "panda_link0", "panda_link8", {"panda_finger_joint1": 0.03}),
    "panda-hand-tip": ("panda_description/urdf/panda.urdf", "panda_link0", "panda_hand", {}),
    "ur5": ("ur_description/urdf/ur5_robot.urdf", "base_link", "tool0", {}),
    "ur5-gripper": ("ur_description/urdf/ur5_gripper.urdf", "base_link", "tool0", {}),
    "kinova": ("kinova_description/robots/kinova.urdf", "j2s6s200_link_base", "j2s6s200_end_effector", {}),
    "z1": ("z1_description/urdf/z1.urdf", "link00", "link06", {"jointGripper": -0.7}),
    "talos-left-arm": ("talos_data/robots/talos_left_arm.urdf", "arm_left_1_link", "arm_left_7_link",
                       {"gripper_left_joint": -0.4}),
    # Bases below the root: the torso's joints are locked (revolute; prismatic for Tiago).
    "talos-on-torso": ("talos_data/robots/talos_full_v2.urdf", "torso_2_link", "arm_left_7_link",
                       {"torso_1_joint": 0.5, "torso_2_joint": 0.3, "gripper_left_joint": -0.6}),
    "baxter-left": ("baxter_description/urdf/baxter.urdf", "left_arm_mount", "left_hand_link",
                    {"l_gripper_l_finger_joint": 0.01}),
    "tiago": ("tiago_description/robots/tiago.urdf", "torso_lift_link", "arm_7_link",
              {"torso_lift_joint": 0.2, "hand_index_flex_1_joint": 0.5}),
    "xarm7": ("xarm_description/urdf/xarm7.urdf", "link_base", "link_eef", {}),
}


def _mimics(path):
    """{mimic joint: (master, multiplier, offset)} of a URDF, read here independently of the loader."""
    out = {}
    for j in ET.parse(path).getroot().findall("joint"):
        m = j.find("mimic")
        if m is not None and j.get("type") != "fixed":
            out[j.get("name")] = (m.get("joint"), float(m.get("multiplier", 1)), float(m.get("offset", 0)))
    return out


def _pin_q(model, positions):
    """Pinocchio configuration with the given joint positions (continuous joints as (cos, sin)), others neutral."""
    q = pin.neutral(model)
    for name, x in positions.items():
        j = model.joints[model.getJointId(name)]
        q[j.idx_q:j.idx_q + j.nq] = [np.cos(x), np.sin(x)] if j.nq == 2 else [x]
    return q


class Case:
    def __init__(self, key):
        file, self.base, self.tip, self.locked = ARMS[key]
        self.path = str(ROBOTS / file)
        self.arm = mobman.Arm.from_urdf(self.path, self.base, self.tip, locked=self.locked)
        full = pin.buildModelFromUrdf(self.path)
        # The configuration of what is locked: the given positions (0 if not given), mimics following
        # their masters; locked are the joints above the base and those below a joint of the chain.
        chain = {full.getJointId(n) for n in self.arm.joint_names}
        above = set(full.supports[full.frames[full.getFrameId(self.base, pin.FrameType.BODY)].parentJoint])
        mimics = _mimics(self.path)
        off_chain = [i for i in range(1, full.njoints) if i not in chain]
        positions = {}
        for i in off_chain:
            name = full.names[i]
            master, k, offset = mimics.get(name, (name, 1.0, 0.0))
            positions[name] = k * self.locked.get(master, 0.0) + offset
        self.expected_locks = {full.names[i]: positions[full.names[i]] for i in off_chain
                               if i in above or chain & set(full.supports[i])}
        self.model = pin.buildReducedModel(full, off_chain, _pin_q(full, positions))
        assert list(self.model.names)[1:] == self.arm.joint_names
        self.data = self.model.createData()
        self.tip_id = self.model.getFrameId(self.tip, pin.FrameType.BODY)
        pin.framesForwardKinematics(self.model, self.data, pin.neutral(self.model))
        self.base_in_root = self.data.oMf[self.model.getFrameId(self.base, pin.FrameType.BODY)].homogeneous

    def pin_q(self, q):
        return _pin_q(self.model, dict(zip(self.arm.joint_names, q)))


_CASES = {}


@pytest.fixture(params=sorted(ARMS))
def case(request):
    if request.param not in _CASES:
        _CASES[request.param] = Case(request.param)
    return _CASES[request.param]


def test_kinematics_and_dynamics_match_the_reduced_model(case):
    arm, model, data = case.arm, case.model, case.data
    rng = np.random.default_rng(1)
    Q = random_q(arm, STATES, seed=2)
    Qd, Qdd = rng.normal(size=Q.shape), rng.normal(size=Q.shape)
    g = arm.root_gravity
    T, J = arm.fk(Q), arm.jacobian(Q)
    tau, M, G = arm.rnea(Q, Qd, Qdd, gravity=g), arm.mass_matrix(Q), arm.gravity(Q, gravity=g)
    Rb = case.base_in_root[:3, :3]
    np.testing.assert_allclose(arm.base_in_root, case.base_in_root, rtol=0, atol=1e-12)
    for k, q in enumerate(Q):
        qp = case.pin_q(q)
        pin.framesForwardKinematics(model, data, qp)
        np.testing.assert_allclose(T[k], np.linalg.solve(case.base_in_root, data.oMf[case.tip_id].homogeneous),
                                   rtol=0, atol=TOL)
        Jp = pin.computeFrameJacobian(model, data, qp, case.tip_id, pin.LOCAL_WORLD_ALIGNED)
        np.testing.assert_allclose(J[k], np.vstack([Rb.T @ Jp[:3], Rb.T @ Jp[3:]]), rtol=0, atol=TOL)
        np.testing.assert_allclose(tau[k], pin.rnea(model, data, qp, Qd[k], Qdd[k]), rtol=0, atol=TOL)
        np.testing.assert_allclose(M[k], pin.crba(model, data, qp, pin.Convention.WORLD), rtol=0, atol=TOL)
        np.testing.assert_allclose(G[k], pin.computeGeneralizedGravity(model, data, qp), rtol=0, atol=TOL)
    assert arm.mass == pytest.approx(sum(i.mass for i in model.inertias[1:]), abs=1e-12)


def test_the_model_reports_what_it_locked_and_merged(case):
    assert case.arm.locked_joints.keys() == case.expected_locks.keys()
    for name, q in case.expected_locks.items():
        assert case.arm.locked_joints[name] == pytest.approx(q, abs=1e-15)
    # The links of the reduced model's moving bodies are the joints' links and the merged ones.
    moving = {f.name for f in case.model.frames if f.type == pin.FrameType.BODY and f.parentJoint > 0}
    assert set(case.arm.link_names) <= moving
    assert set(case.arm.merged_links) == moving - set(case.arm.link_names)
    assert set(case.arm.merged_links.values()) <= set(case.arm.link_names)
    doc = ET.parse(case.path).getroot()
    children = {j.find("child").get("link") for j in doc.findall("joint")}
    assert [case.arm.root_link] == [l.get("name") for l in doc.findall("link") if l.get("name") not in children]


def test_export_round_trips_through_mobman_and_pinocchio(case):
    arm, g = case.arm, case.arm.root_gravity
    xml = arm.to_urdf()
    back = mobman.Arm.from_urdf_string(xml, arm.base_link, arm.tip_link)
    exported = pin.buildModelFromXML(xml)
    exported.gravity.linear = g  # the exported base is its root
    data = exported.createData()
    rng = np.random.default_rng(3)
    Q = random_q(arm, STATES, seed=4)
    Qd, Qdd = rng.normal(size=Q.shape), rng.normal(size=Q.shape)
    tau = arm.rnea(Q, Qd, Qdd, gravity=g)
    np.testing.assert_allclose(back.rnea(Q, Qd, Qdd, gravity=g), tau, rtol=0, atol=1e-12)
    np.testing.assert_allclose(back.mass_matrix(Q), arm.mass_matrix(Q), rtol=0, atol=1e-12)
    np.testing.assert_allclose(back.fk(Q), arm.fk(Q), rtol=0, atol=1e-12)
    for k, q in enumerate(Q):
        qp = _pin_q(exported, dict(zip(arm.joint_names, q)))
        np.testing.assert_allclose(pin.rnea(exported, data, qp, Qd[k], Qdd[k]), tau[k], rtol=0, atol=TOL)


def test_the_torques_do_not_depend_on_which_rigidly_attached_link_is_the_tip():
    """The issue's Panda: 16.06 kg with tip panda_link8, 16.79 kg with panda_hand, before."""
    at8, hand = Case("panda").arm, mobman.Arm.from_urdf(str(ROBOTS / ARMS["panda"][0]), "panda_link0",
                                                        "panda_hand", locked={"panda_finger_joint1": 0.03})
    Q = random_q(at8, 10)
    assert at8.mass == pytest.approx(hand.mass, abs=1e-12)
    np.testing.assert_allclose(at8.gravity(Q), hand.gravity(Q), rtol=0, atol=1e-12)
    np.testing.assert_allclose(at8.mass_matrix(Q), hand.mass_matrix(Q), rtol=0, atol=1e-12)
    assert at8.tip_link == "panda_link8" and at8.merged_links["panda_hand"] == "panda_link7"


def test_what_hangs_below_the_tip_can_be_left_out():
    path = str(ROBOTS / ARMS["panda"][0])
    bare = mobman.Arm.from_urdf(path, "panda_link0", "panda_link8", include_below_tip=False)
    full = mobman.Arm.from_urdf(path, "panda_link0", "panda_link8")
    assert bare.locked_joints == {} and bare.merged_links == {"panda_link8": "panda_link7"}
    hand = pin.buildModelFromUrdf(path)
    below = sum(hand.inertias[hand.getJointId(n)].mass for n in ("panda_finger_joint1", "panda_finger_joint2"))
    hand_link = ET.parse(path).getroot().find("link[@name='panda_hand']/inertial/mass")
    assert full.mass - bare.mass == pytest.approx(below + float(hand_link.get("value")), abs=1e-12)
    np.testing.assert_array_equal(bare.placements[-1], full.placements[-1])  # the tip frame is the same


def test_a_base_below_the_root_gets_the_root_gravity():
    talos = Case("talos-on-torso").arm
    assert talos.root_link == "base_link"
    R = talos.base_in_root[:3, :3]
    np.testing.assert_allclose(talos.root_gravity, R.T @ [0, 0, -9.81], rtol=0, atol=1e-15)
    assert np.linalg.norm(talos.root_gravity - [0, 0, -9.81]) > 1.0  # the torso's joints do turn it
    assert list(talos.locked_joints)[:2] == ["torso_1_joint", "torso_2_joint"]  # above the base, root first
    ur5 = Case("ur5").arm
    np.testing.assert_array_equal(ur5.root_gravity, [0, 0, -9.81])


@pytest.mark.parametrize("locked, match", [
    ({"no_such_joint": 0.0}, "locked: 'no_such_joint' is not a joint of the document; "
                             "joints locked here: panda_finger_joint1, panda_finger_joint2"),
    ({"panda_joint3": 0.0}, "'panda_joint3' is a joint of the chain"),
    ({"panda_finger_joint1": 0.1}, r"joint 'panda_finger_joint1' at 0.1 m: outside its limits \[0, 0.04\]"),
    ({"panda_finger_joint2": 0.01}, "'panda_finger_joint2' mimics 'panda_finger_joint1': give the position of"),
    ({"panda_finger_joint1": float("inf")}, "must be finite"),
])
def test_bad_locked_positions_name_the_joint(locked, match):
    with pytest.raises(ValueError, match=match):
        mobman.Arm.from_urdf(str(ROBOTS / ARMS["panda"][0]), "panda_link0", "panda_link8", locked=locked)


@pytest.mark.parametrize("locked, error", [
    ([("a", 1.0)], TypeError), ({1: 0.0}, TypeError), ({"panda_finger_joint1": "x"}, TypeError)])
def test_locked_must_be_a_dict_of_numbers(locked, error):
    with pytest.raises(error, match="locked"):
        mobman.Arm.from_urdf(str(ROBOTS / ARMS["panda"][0]), "panda_link0", "panda_link8", locked=locked)


def test_a_tip_not_below_the_base_names_both_and_the_path():
    with pytest.raises(ValueError, match="tip_link: 'arm_left_7_link' is not below base_link 'arm_right_1_link': "
                                         "the path up from the tip, 'arm_left_7_link' -> 'arm_left_6_link' -> .* -> "
                                         "'torso_2_link' -> 'torso_1_link' -> 'base_link', ends at the root"):
        mobman.Arm.from_urdf(str(ROBOTS / ARMS["talos-on-torso"][0]), "arm_right_1_link", "arm_left_7_link")


def test_mobman_info_prints_what_was_merged_and_locked(capsys):
    from mobman import cli
    panda = str(ROBOTS / ARMS["panda"][0])
    assert cli.main(["info", "--urdf", panda, "--base-link", "panda_link0", "--tip-link", "panda_link8",
                     "--lock", "panda_finger_joint1=0.02"]) == 0
    out = capsys.readouterr().out
    for needle in ["Links merged into the moving bodies", "  panda_hand -> panda_link7", "  panda_leftfinger -> panda_link7",
                   "Locked joints", "panda_finger_joint1", "0.0200"]:
        assert needle in out
    talos, base, tip, _ = ARMS["talos-on-torso"]
    assert cli.main(["info", "--urdf", str(ROBOTS / talos), "--base-link", base, "--tip-link", tip,
                     "--lock", "torso_2_joint=0.3"]) == 0
    assert "base below the root 'base_link': root gravity in the base frame" in capsys.readouterr().out
    assert cli.main(["info", "--urdf", panda, "--base-link", "panda_link0", "--tip-link", "panda_link8",
                     "--lock", "panda_finger_joint1"]) == 2
    assert "mobman: error: --lock: expected NAME=POSITION, got 'panda_finger_joint1'" in capsys.readouterr().err
    assert cli.main(["info", "--without-below-tip"]) == 2
    assert "--lock and --without-below-tip apply to --urdf" in capsys.readouterr().err

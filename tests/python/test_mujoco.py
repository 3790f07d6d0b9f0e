"""MuJoCo as a second, independent simulator (docs/mobile-manipulator.md,
"Coupled dynamics"): the MJCF export (cpp/include/mobman/io/mjcf.hpp) loaded
in MuJoCo gives the arm's forward dynamics on a fixed base and the coupled
system's (the base on planar joints, no wheel contact) to 1e-6 in
accelerations and their mass matrices to 1e-9, at random states under random
generalized forces."""
import numpy as np
import pytest

import mobman
from conftest import oracle, random_q

mujoco = oracle("mujoco")

N = 300


@pytest.fixture(scope="module")
def mm():
    return mobman.MobileManipulator.lwa3_rmp400()


def _load(xml):
    model = mujoco.MjModel.from_xml_string(xml)
    return model, mujoco.MjData(model)


def _forward(model, data, qpos, qvel, qfrc):
    """MuJoCo's acceleration and (dense) mass matrix at (qpos, qvel) under generalized forces qfrc."""
    data.qpos[:], data.qvel[:], data.qfrc_applied[:] = qpos, qvel, qfrc
    mujoco.mj_forward(model, data)
    M = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, M)  # MuJoCo 4's signature (pyproject.toml pins it)
    return data.qacc.copy(), M


def _relative(a, b):
    return np.abs(a - b).max() / max(1.0, np.abs(b).max())


def test_arm_forward_dynamics_on_a_fixed_base_match_mujoco(lwa3):
    model, data = _load(lwa3.to_mjcf())
    assert model.nv == lwa3.dof
    rng = np.random.default_rng(11)
    q = random_q(lwa3, N, seed=12)
    qd = rng.uniform(-2, 2, (N, lwa3.dof))
    tau = rng.uniform(-30, 30, (N, lwa3.dof))
    qdd, M = lwa3.forward_dynamics(q, qd, tau), lwa3.mass_matrix(q)
    flange = lwa3.fk(q)
    worst = dict.fromkeys(["qdd", "M", "flange"], 0.0)
    for k in range(N):
        qdd_mj, M_mj = _forward(model, data, q[k], qd[k], tau[k])
        worst["qdd"] = max(worst["qdd"], _relative(qdd_mj, qdd[k]))
        worst["M"] = max(worst["M"], _relative(M_mj, M[k]))
        pose = np.eye(4)
        pose[:3, :3], pose[:3, 3] = data.site_xmat[0].reshape(3, 3), data.site_xpos[0]
        worst["flange"] = max(worst["flange"], np.abs(pose - flange[k]).max())
    assert worst["qdd"] < 1e-6 and worst["M"] < 1e-9 and worst["flange"] < 1e-12, worst


def _rotation(beta):
    c, s = np.cos(beta), np.sin(beta)
    return np.array([[c, -s], [s, c]])


def _velocity_map(n, beta):
    """T with MuJoCo's qvel = [x', y', beta', qd_a] = T nu: R(beta) on the base's body-frame velocity."""
    T = np.eye(n)
    T[:2, :2] = _rotation(beta)
    return T


def _nu_dot(qacc, nu, beta):
    """mobman's nud from MuJoCo's qacc: [v_x, v_y] = R^T [x', y'], so with R' = omega R S
    (S = [[0, -1], [1, 0]], which commutes with R), [v_x, v_y]' = R^T [x'', y''] - omega S [v_x, v_y]."""
    S = np.array([[0.0, -1.0], [1.0, 0.0]])
    out = qacc.copy()
    out[:2] = _rotation(beta).T @ qacc[:2] - nu[2] * S @ nu[:2]
    return out


def _states(mm, n, seed):
    rng = np.random.default_rng(seed)
    q = np.hstack([rng.uniform(-5, 5, (n, 2)), rng.uniform(-np.pi, np.pi, (n, 1)), random_q(mm.arm, n, seed=seed + 1)])
    nu = np.hstack([rng.uniform(-1.5, 1.5, (n, 3)), rng.uniform(-2, 2, (n, mm.arm.dof))])
    tau = np.hstack([rng.uniform(-300, 300, (n, 2)), rng.uniform(-100, 100, (n, 1)), rng.uniform(-30, 30, (n, mm.arm.dof))])
    return q, nu, tau


def test_coupled_dynamics_on_planar_joints_match_mujoco(mm):
    """MuJoCo's slides move along the world's axes: its velocity is T nu and, by power
    (tau . nu = qfrc . T nu), its generalized force T^-T tau = T tau (T orthogonal)."""
    model, data = _load(mm.to_mjcf())
    n = mm.configuration_size
    assert model.nv == n
    q, nu, tau = _states(mm, N, seed=21)
    nud, M = mm.forward_dynamics(q, nu, tau), mm.mass_matrix(q)
    worst = dict.fromkeys(["nud", "M"], 0.0)
    for k in range(N):
        T = _velocity_map(n, q[k, 2])
        qacc, M_mj = _forward(model, data, q[k], T @ nu[k], T @ tau[k])
        worst["nud"] = max(worst["nud"], _relative(_nu_dot(qacc, nu[k], q[k, 2]), nud[k]))
        worst["M"] = max(worst["M"], _relative(T.T @ M_mj @ T, M[k]))
    assert worst["nud"] < 1e-6 and worst["M"] < 1e-9, worst


def test_mjcf_carries_the_whole_robots_mass_and_gravity(mm, lwa3):
    model, _ = _load(mm.to_mjcf())
    base = mm.base.params
    assert model.body_mass.sum() == pytest.approx(base["mass"] + mm.arm.mass, rel=1e-14)
    np.testing.assert_array_equal(model.opt.gravity, [0.0, 0.0, -base["gravity"]])
    arm_model, _ = _load(lwa3.to_mjcf())
    assert arm_model.body_mass.sum() == pytest.approx(lwa3.mass, rel=1e-14)
    np.testing.assert_array_equal(arm_model.opt.gravity, [0.0, 0.0, -9.81])
    assert model.ngeom == 0 and arm_model.ngeom == 0  # no contacts


def _arm_with(link_name, joint_name, inertia):
    """A 2-joint arm whose first link and joint are named as given, its first link's inertia `inertia`."""
    dh = [[0.3, 0.0, np.pi / 2, 0.0], [0.0, 0.4, 0.0, 0.0]]
    joints = [dict(name=joint_name, link=link_name, mass=2.0, com=[0.0, 0.0, -0.1], inertia=inertia),
              dict(name="j2", link="l2", mass=1.0, com=[0.2, 0.0, 0.0], inertia=np.diag([1e-3, 2e-2, 2e-2]))]
    return mobman.Arm(mobman._core.Arm.from_dh_table("edge", dh, joints))


def test_valid_models_at_mujocos_edges_load_and_agree(mm):
    """MuJoCo's own names and its exact triangle inequality: a link named "world", joints
    named as the base's, and principal moments that violate A + B >= C by rounding (which
    mobman accepts) still give a model MuJoCo loads, with the same mass matrix."""
    R = np.linalg.qr(np.random.default_rng(5).normal(size=(3, 3)))[0]
    disc = R @ np.diag([1e-2, 1e-2, 2e-2 * (1 + 5e-13)]) @ R.T
    arm = _arm_with("world", "base_x", disc)
    robot = mobman.MobileManipulator(mobman._core.MobileManipulator(
        arm, mm.base, mm.mount, mm.base_body, mm.limits, "edge_robot"))
    q = np.hstack([[0.5, -1.0, 0.7], random_q(arm, 1, seed=3)[0]])
    for model_of, q_k, M in [(arm, q[3:], arm.mass_matrix(q[3:])), (robot, q, robot.mass_matrix(q))]:
        model, data = _load(model_of.to_mjcf())
        assert "world_" in [model.body(i).name for i in range(model.nbody)]
        T = _velocity_map(model.nv, q[2]) if model_of is robot else np.eye(model.nv)
        _, M_mj = _forward(model, data, q_k, np.zeros(model.nv), np.zeros(model.nv))
        assert _relative(T.T @ M_mj @ T, M) < 1e-9

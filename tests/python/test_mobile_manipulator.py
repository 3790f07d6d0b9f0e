"""The mobile manipulator's whole-body kinematics against Pinocchio on the
exported whole-robot URDF with a planar root joint (FK, holonomic Jacobian,
J_n and J_n' eta at 10,000 random configurations), and its data file,
batches and refusals."""
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import mobman
from conftest import pinocchio_configuration, pinocchio_whole_robot, random_q

N = 10_000


@pytest.fixture(scope="module")
def mm():
    return mobman.MobileManipulator.lwa3_rmp400()


def _with_x_icr(mm, x_icr):
    base = mm.base.with_params(x_icr=x_icr)
    return mobman.MobileManipulator(mobman._core.MobileManipulator(mm.arm, base, mm.mount, mm.base_body, mm.limits,
                                                                   mm.name))


def _pin_robot(mm):
    model = pinocchio_whole_robot(mm)
    return model, model.createData(), model.getFrameId(mm.arm.tip_link)


def _random_configurations(mm, n, seed):
    rng = np.random.default_rng(seed)
    base = np.column_stack([rng.uniform(-5, 5, (n, 2)), rng.uniform(-np.pi, np.pi, n)])
    return np.hstack([base, random_q(mm.arm, n, seed=seed + 1)])


@pytest.mark.parametrize("x_icr", [0.0, 0.15])
def test_fk_and_jacobians_match_pinocchio(mm, x_icr):
    mm = _with_x_icr(mm, x_icr)
    model, data, fid = _pin_robot(mm)
    assert model.nv == 3 + mm.arm.dof
    Q = _random_configurations(mm, N, seed=7)
    T, J, Jn = mm.fk(Q), mm.holonomic_jacobian(Q), mm.jacobian(Q)
    # eta -> the planar joint's velocity [v_x, v_y, omega] in B: v_y = -x_ICR omega (3.87).
    to_planar = np.array([[1.0, 0.0], [0.0, -x_icr], [0.0, 1.0]])
    for k in range(N):
        q = pinocchio_configuration(model, Q[k])
        pin.framesForwardKinematics(model, data, q)
        np.testing.assert_allclose(T[k], data.oMf[fid].homogeneous, rtol=0, atol=1e-12)
        Jp = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)
        c, s = np.cos(Q[k, 2]), np.sin(Q[k, 2])
        world_to_b = np.array([[c, s], [-s, c]])  # [x', y'] -> [v_x, v_y] in B
        np.testing.assert_allclose(J[k][:, :2], Jp[:, :2] @ world_to_b, rtol=0, atol=1e-12)
        np.testing.assert_allclose(J[k][:, 2:], Jp[:, 2:], rtol=0, atol=1e-12)
        np.testing.assert_allclose(Jn[k], np.hstack([Jp[:, :3] @ to_planar, Jp[:, 3:]]), rtol=0, atol=1e-12)


@pytest.mark.parametrize("x_icr", [0.0, -0.1])
def test_jacobian_derivative_times_eta_is_pinocchios_classical_acceleration(mm, x_icr):
    mm = _with_x_icr(mm, x_icr)
    model, data, fid = _pin_robot(mm)
    Q = _random_configurations(mm, 500, seed=9)
    eta = np.random.default_rng(10).uniform(-1, 1, (500, mm.input_size))
    A = mm.jacobian_derivative_times_eta(Q, eta)
    for k in range(len(Q)):
        v = np.concatenate([[eta[k, 0], -x_icr * eta[k, 1], eta[k, 1]], eta[k, 2:]])
        pin.forwardKinematics(model, data, pinocchio_configuration(model, Q[k]), v, np.zeros(model.nv))
        pin.updateFramePlacements(model, data)
        a = pin.getFrameClassicalAcceleration(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
        np.testing.assert_allclose(A[k], np.concatenate([a.linear, a.angular]), rtol=0, atol=1e-11)


def test_configuration_rate_is_the_skid_steer_velocity_map(mm):
    mm = _with_x_icr(mm, 0.2)
    Q = _random_configurations(mm, 100, seed=1)
    eta = np.random.default_rng(2).normal(size=(100, mm.input_size))
    qd = mm.configuration_rate(Q, eta)
    beta, v, w = Q[:, 2], eta[:, 0], eta[:, 1]
    # body velocity [v, -x_ICR w] rotated into the world by beta
    np.testing.assert_allclose(qd[:, 0], np.cos(beta) * v + 0.2 * np.sin(beta) * w, atol=1e-15)
    np.testing.assert_allclose(qd[:, 1], np.sin(beta) * v - 0.2 * np.cos(beta) * w, atol=1e-15)
    np.testing.assert_array_equal(qd[:, 2], w)
    np.testing.assert_array_equal(qd[:, 3:], eta[:, 2:])
    # and J q' = J_n eta
    np.testing.assert_allclose(np.einsum("kij,kj->ki", mm.holonomic_jacobian(Q), qd),
                               np.einsum("kij,kj->ki", mm.jacobian(Q), eta), atol=1e-13)


def test_task_vector_is_the_position_and_roll_pitch_yaw(mm):
    Q = _random_configurations(mm, 200, seed=3)
    T, xi = mm.fk(Q), mm.task_vector(Q)
    np.testing.assert_array_equal(xi[:, :3], T[:, :3, 3])
    roll, pitch, yaw = xi[:, 3], xi[:, 4], xi[:, 5]
    for k in range(len(Q)):
        R = pin.utils.rpyToMatrix(roll[k], pitch[k], yaw[k])
        np.testing.assert_allclose(R, T[k, :3, :3], atol=1e-12)
    assert np.all(np.abs(pitch) <= np.pi / 2)


def test_the_exported_urdf_loads_back_as_the_mounted_arm(mm):
    """Base link to flange as a mobman arm: the mount is folded into the first placement."""
    chain = mobman.Arm.from_urdf_string(mm.to_urdf(), mm.base_link, mm.arm.tip_link)
    Q = _random_configurations(mm, 100, seed=4)
    Q[:, :3] = 0.0
    np.testing.assert_allclose(chain.fk(Q[:, 3:]), mm.fk(Q), atol=1e-12)
    assert chain.mass == pytest.approx(mm.arm.mass, abs=1e-12)


def test_manipulability_is_yoshikawas_measure_and_its_gradient(mm):
    arm = mm.arm
    Q = random_q(arm, 50, seed=5)
    w, g = arm.manipulability(Q), arm.manipulability_gradient(Q)
    J = arm.jacobian(Q)
    np.testing.assert_allclose(w, np.sqrt(np.linalg.det(J @ np.swapaxes(J, 1, 2))), rtol=1e-10)
    h = 1e-6
    for i in range(arm.dof):
        dq = np.zeros(arm.dof)
        dq[i] = h
        fd = (arm.manipulability(Q + dq) - arm.manipulability(Q - dq)) / (2 * h)
        np.testing.assert_allclose(g[:, i], fd, rtol=0, atol=1e-7)


def test_batches_are_leading_dimensions(mm):
    Q = _random_configurations(mm, 6, seed=6).reshape(2, 3, 10)
    eta = np.ones((2, 3, 9))
    assert mm.fk(Q).shape == (2, 3, 4, 4)
    assert mm.task_vector(Q).shape == (2, 3, 6)
    assert mm.jacobian(Q).shape == (2, 3, 6, 9)
    assert mm.holonomic_jacobian(Q).shape == (2, 3, 6, 10)
    assert mm.configuration_rate(Q, eta).shape == (2, 3, 10)
    assert mm.jacobian_derivative_times_eta(Q, eta).shape == (2, 3, 6)
    np.testing.assert_array_equal(mm.jacobian(Q)[1, 2], mm.jacobian(Q[1, 2]))


def test_data_file_values(mm):
    np.testing.assert_allclose(mm.mount[:3, 3], [0.30, 0.0, 0.53])
    assert mm.limits.wheel_speed == pytest.approx(8.06 / 0.265, rel=2e-3)
    assert mm.arm.dof == 7 and mm.input_size == 9 and mm.configuration_size == 10
    assert mm.base.params["mass"] == 100.0


@pytest.mark.parametrize("call, message", [
    (lambda mm: mm.fk(np.zeros(9)), "q"),
    (lambda mm: mm.jacobian(np.full(10, np.nan)), "q"),
    (lambda mm: mm.configuration_rate(np.zeros(10), np.zeros(10)), "eta"),
    (lambda mm: mm.configuration_rate(np.zeros((2, 10)), np.zeros((3, 9))), "eta"),
])
def test_bad_arrays_are_refused_naming_the_argument(mm, call, message):
    with pytest.raises(ValueError, match=message):
        call(mm)


def _write_robot(tmp_path, text):
    path = tmp_path / "robot.toml"
    base = (Path(mobman.__file__).parent / "data" / "lwa3_rmp400.toml").read_text()
    path.write_text(text(base))
    return path


@pytest.mark.parametrize("edit, message", [
    (lambda s: s.replace("base_speed = 1.5", "base_speed = -1.5"), r"limits\.base_speed: must be > 0"),
    (lambda s: s.replace("xyz = [0.30, 0.0, 0.53]", "xyz = [0.30, 0.0]"), r"mount\.xyz"),
    (lambda s: s.replace("xyz = [0.30, 0.0, 0.53]", "xyz = [1e300, 0.0, 0.53]"), r"mount\.p"),
    (lambda s: s.replace("com_height = 0.265", "com_height = 0.0"), r"base_body\.com_height: must be > 0"),
    (lambda s: s.replace('dh = "lwa3.toml"', 'dh = "nothere.toml"'), r"arm\.dh: no file"),
    (lambda s: s.replace("[limits]", "[limits]\nspeed = 3"), r"speed"),
    (lambda s: s + "\n[extra]\n", r"unknown key"),
])
def test_bad_robot_files_are_refused_naming_the_key(tmp_path, edit, message):
    with pytest.raises(ValueError, match=message):
        mobman.MobileManipulator.from_toml(_write_robot(tmp_path, edit))

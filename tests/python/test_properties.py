"""Property tests over random valid chains and random configurations."""
import numpy as np
from hypothesis import given, settings, strategies as st
from hypothesis.extra.numpy import arrays

import mobman


def _rotation(v):
    q = v / np.linalg.norm(v)
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


@st.composite
def chains(draw):
    """A random chain built from a random DH table and random valid inertials."""
    n = draw(st.integers(1, 9))
    f = st.floats(-0.5, 0.5, allow_nan=False)
    dh = np.array([[draw(f), draw(f), draw(st.floats(-3.2, 3.2)), draw(st.floats(-3.2, 3.2))] for _ in range(n)])
    joints = []
    for i in range(n):
        a, b = draw(st.floats(0.01, 1.0)), draw(st.floats(0.01, 1.0))
        c = draw(st.floats(abs(a - b) + 1e-3, a + b))
        R = _rotation(np.array([draw(st.floats(0.1, 1.0))] + [draw(st.floats(-1, 1)) for _ in range(3)]))
        joints.append(dict(name=f"j{i}", link=f"l{i}", mass=draw(st.floats(0.1, 10.0)),
                           com=[draw(f), draw(f), draw(f)], inertia=R @ np.diag([a, b, c]) @ R.T * 0.01))
    return mobman.Arm.from_dh_table("random", dh, joints)


angles = st.floats(-np.pi, np.pi, allow_nan=False)


@settings(max_examples=60, deadline=None)
@given(chains(), st.data())
def test_jacobian_is_the_derivative_of_fk(arm, data):
    q = np.array(data.draw(st.lists(angles, min_size=arm.dof, max_size=arm.dof)))
    J = arm.jacobian(q)
    h = 1e-6
    for i in range(arm.dof):
        dq = np.zeros(arm.dof)
        dq[i] = h
        Tp, Tm, T = arm.fk(q + dq), arm.fk(q - dq), arm.fk(q)
        np.testing.assert_allclose(J[:3, i], (Tp[:3, 3] - Tm[:3, 3]) / (2 * h), atol=1e-8)
        W = (Tp[:3, :3] - Tm[:3, :3]) / (2 * h) @ T[:3, :3].T
        np.testing.assert_allclose(J[3:, i], [W[2, 1], W[0, 2], W[1, 0]], atol=1e-8)


@settings(max_examples=60, deadline=None)
@given(chains(), st.data())
def test_poses_are_rigid_and_batches_agree(arm, data):
    Q = np.array([data.draw(st.lists(angles, min_size=arm.dof, max_size=arm.dof)) for _ in range(3)])
    T = arm.fk(Q)
    for k in range(3):
        R = T[k, :3, :3]
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-13)
        assert np.linalg.det(R) > 0
        np.testing.assert_array_equal(T[k], arm.fk(Q[k]))
    np.testing.assert_allclose(arm.frames(Q)[:, -1], T, atol=1e-15)


@settings(max_examples=40, deadline=None)
@given(chains())
def test_urdf_round_trip(arm):
    back = mobman.Arm.from_urdf_string(arm.to_urdf(), arm.base_link, arm.tip_link)
    Q = np.random.default_rng(0).uniform(-3, 3, (20, arm.dof))
    np.testing.assert_allclose(back.fk(Q), arm.fk(Q), atol=1e-12)
    np.testing.assert_allclose(back.com(Q), arm.com(Q), atol=1e-12)
    assert abs(back.mass - arm.mass) < 1e-12


@settings(max_examples=100, deadline=None)
@given(arrays(np.float64, 7, elements=st.floats(-10, 10)))
def test_com_is_within_the_arm(q):
    arm = mobman.Arm.lwa3()
    assert np.linalg.norm(arm.com(q)) <= arm.stretched_reach

"""Closed-form SRS inverse kinematics from Python: round trips, properties,
intervals, ik_nearest along a path, bad input."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import mobman
from conftest import random_q


def rot_err(Ra, Rb):
    E = np.swapaxes(Ra, -1, -2) @ Rb
    v = np.stack([E[..., 2, 1] - E[..., 1, 2], E[..., 0, 2] - E[..., 2, 0], E[..., 1, 0] - E[..., 0, 1]], -1)
    return np.arctan2(0.5 * np.linalg.norm(v, axis=-1), 0.5 * (np.trace(E, axis1=-2, axis2=-1) - 1))


def wrapped(a):
    return np.abs(np.remainder(a + np.pi, 2 * np.pi) - np.pi)


def srs_arm(d, signs, lim=2.9):
    dh = np.array([[d[0], 0, signs[0] * np.pi / 2, 0], [0, 0, signs[1] * np.pi / 2, 0],
                   [d[1], 0, signs[2] * np.pi / 2, 0], [0, 0, signs[3] * np.pi / 2, 0],
                   [d[2], 0, signs[4] * np.pi / 2, 0], [0, 0, signs[5] * np.pi / 2, 0], [d[3], 0, 0, 0]])
    joints = [dict(name=f"j{i}", link=f"l{i}", mass=1.0, com=[0, 0, 0], inertia=0.01 * np.eye(3),
                   lower=-lim, upper=lim) for i in range(7)]
    return mobman.Arm(mobman.Arm.from_dh_table("srs", dh, joints))


def check_round_trips(arm, Q):
    T = arm.fk(Q)
    psi = arm.arm_angle(Q)
    assert psi.shape == (len(Q),)
    for q, Tq, p in zip(Q, T, psi):
        S, ok = arm.ik(Tq, p)
        assert S.shape == (8, 7) and ok.shape == (8,) and ok.dtype == bool
        F = arm.fk(S)
        assert np.abs(F[:, :3, 3] - Tq[:3, 3]).max() < 1e-10
        assert rot_err(F[:, :3, :3], Tq[:3, :3]).max() < 1e-10
        match = wrapped(S - q).max(axis=1) < 1e-7
        assert match.any(), q
        assert ok[np.argmax(match)]


def test_lwa3_round_trip_10k(lwa3):
    check_round_trips(lwa3, random_q(lwa3, 10000, seed=1))


@pytest.mark.parametrize("signs", [(-1, 1, -1, 1, -1, 1), (1, -1, 1, -1, 1, -1), (1, 1, -1, -1, 1, 1)])
def test_other_srs_chains(signs):
    rng = np.random.default_rng(abs(hash(signs)) % 1000)
    arm = srs_arm(rng.uniform(0.1, 0.6, 4), signs)
    check_round_trips(arm, random_q(arm, 500, seed=2))


def test_urdf_loaded_arm(lwa3):
    arm = mobman.Arm.from_urdf_string(lwa3.to_urdf(), "base_link", "flange")
    check_round_trips(arm, random_q(arm, 200, seed=3))


@settings(max_examples=200, deadline=None)
@given(q=st.lists(st.floats(-1.9, 1.9), min_size=7, max_size=7), psi=st.floats(-np.pi, np.pi))
def test_every_arm_angle_reproduces_the_pose(q, psi):
    arm = mobman.Arm.lwa3()
    T = arm.fk(np.array(q))
    S, ok = arm.ik(T, psi)
    F = arm.fk(S)
    assert np.abs(F - T).max() < 1e-10
    assert np.all(np.isfinite(S))
    # psi's reference x_E = z_1 x z_E / |..| has a pole on joint 1's axis: within
    # 1e-6 rad of it, rounding in fk moves arm_angle's reference (not ik's pose),
    # so there the pose is the whole promise (no filtering: every input is checked).
    u = T[:3, :3] @ [0, 0, -0.3857] + T[:3, 3] - [0, 0, 0.3]
    if np.linalg.norm(np.cross([0, 0, 1], u / np.linalg.norm(u))) > 1e-6:
        # the positive-elbow solutions carry the requested arm angle
        assert np.all(wrapped(arm.arm_angle(S[:4]) - psi) < 1e-8)


def _away_from_zero():
    """Joint angles v in [-1.9, 1.9] with |v| > 1e-4, generated directly (filtering
    hypothesis's zeros and tiny floats with assume() tripped its health check)."""
    magnitude = st.floats(1e-4, 1.9, exclude_min=True)
    return st.tuples(magnitude, st.sampled_from((-1.0, 1.0))).map(lambda m: m[0] * m[1])


ANGLE = st.floats(-1.9, 1.9)


# Away from the stretched elbow (where the pose fixes q4 only to ~5e-8, dq4/dL
# being infinite there) and from the singular shoulder/wrist angles. Close to
# both at once the arm angle is ill-conditioned: the error grows as
# eps / (sin q2 sin q4), measured 7.6e-8 at |q2| = |q4| = 1e-4 and 7e-10 at
# 1e-3 (docs/testing.md); the inputs filtered with assume() had hidden it.
@settings(max_examples=100, deadline=None)
@given(q=st.tuples(ANGLE, _away_from_zero(), ANGLE, _away_from_zero(), ANGLE, _away_from_zero(), ANGLE))
def test_nearest_to_a_solution_is_itself(q):
    arm = mobman.Arm.lwa3()
    q = np.array(q)
    T = arm.fk(q)
    qn = arm.ik_nearest(T, q)
    assert np.abs(arm.fk(qn) - T).max() < 1e-10
    conditioning = min(abs(np.sin(q[1])), abs(np.sin(q[5]))) * abs(np.sin(q[3]))
    assert np.abs(qn - q).max() < max(1e-8, 3e-15 / conditioning)


# Exact zeros of q2 or q6, the degenerate cases proper: a one-parameter family
# of solutions (ZYZ singularity). Near the stretched elbow the distance is
# nearly flat along the family and the arm angle, so the promise is the
# distance itself, not the argument. Known failure (docs/testing.md, "Open
# findings"): with |q4| in (1e-4, 1e-3) Brent's refinement stops up to
# |qn - q|^2 = 6e-9 away, e.g. 1.2e-9 at q = (0, 0, 0, 1e-4, 0, 0, 0); found once
# the inputs were generated rather than filtered.
@pytest.mark.xfail(strict=False, reason="ik_nearest's refinement in the singular family near the stretched elbow")
@settings(max_examples=100, deadline=None)
@given(q=st.tuples(ANGLE, st.one_of(st.just(0.0), _away_from_zero()), ANGLE, _away_from_zero(), ANGLE,
                   st.just(0.0), ANGLE))
def test_nearest_in_the_singular_family_is_at_distance_zero(q):
    arm = mobman.Arm.lwa3()
    q = np.array(q)
    T = arm.fk(q)
    qn = arm.ik_nearest(T, q)
    assert np.abs(arm.fk(qn) - T).max() < 1e-10
    assert np.sum((qn - q) ** 2) < 1e-9


def test_degenerate_cases_are_finite(lwa3):
    for q in ([0, 0, 0, 0, 0, 0, 0], [0.3, 0, 0.2, 0, 0.1, 0, 0.5], [0.3, 0.4, 0.2, 0, 0.1, 0, 0.5],
              [0.3, 0.4, 0.2, 1.0, 0.1, 0.0, 0.5]):
        T = lwa3.fk(np.array(q, float))
        for psi in (0.0, 1.0, -2.5):
            S, ok = lwa3.ik(T, psi)
            assert np.all(np.isfinite(S))
            assert np.abs(lwa3.fk(S) - T).max() < 1e-10
        assert np.isfinite(lwa3.arm_angle(np.array(q, float)))


def test_intervals_consistent_with_limits():
    base = mobman.Arm.lwa3()
    # tighter roll limits so that more than the pitch joints bind
    arm = srs_arm([0.3, 0.328, 0.2765, 0.3857], (-1, 1, -1, 1, -1, 1), lim=2.2)
    for a in (base, arm):
        lo, hi = a.joint_limits
        for q in random_q(a, 30, seed=5):
            T = a.fk(q)
            intervals = a.arm_angle_intervals(T)
            assert len(intervals) == 8
            psis = np.linspace(-np.pi, np.pi, 361)[:-1] + 0.004
            for p in psis:
                S, ok = a.ik(T, p)
                for b in range(8):
                    I = intervals[b]
                    assert I.ndim == 2 and I.shape[1] == 2
                    if np.any(np.abs(I - p) < 1e-6):
                        continue
                    inside = bool(np.any((I[:, 0] <= p) & (p <= I[:, 1])))
                    assert inside == ok[b]
                    if inside:
                        assert np.all((S[b] >= lo - 1e-12) & (S[b] <= hi + 1e-12))


def test_nearest_is_continuous_along_a_cartesian_path(lwa3):
    q = np.array([0.2, 0.6, -0.3, 1.1, 0.4, -0.8, 0.3])
    T0 = lwa3.fk(q)
    steps = []
    for t in np.linspace(0, 1, 200):
        T = T0.copy()
        T[:3, 3] += np.array([-0.1 * t, 0.05 * t, -0.05 * np.sin(3 * t)])
        c, s = np.cos(0.5 * t), np.sin(0.5 * t)
        T[:3, :3] = T0[:3, :3] @ np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
        qn = lwa3.ik_nearest(T, q)
        assert np.abs(lwa3.fk(qn) - T).max() < 1e-10
        steps.append(np.abs(qn - q).max())
        q = qn
    # pose steps of ~1 mm / 2.5 mrad give joint steps of the same order: no branch jump
    assert max(steps) < 0.05


def test_weights_change_the_choice(lwa3):
    q = np.array([0.2, 0.6, -0.3, 1.1, 0.4, -0.8, 0.3])
    T = lwa3.fk(q)
    ref = q + np.array([0.3, 0, 0, 0, 0, 0, 0])
    a = lwa3.ik_nearest(T, ref)
    b = lwa3.ik_nearest(T, ref, weights=[100, 1, 1, 1, 1, 1, 1])
    assert abs(b[0] - ref[0]) < abs(a[0] - ref[0])


def test_unreachable_and_bad_input(lwa3):
    T = np.eye(4)
    T[2, 3] = 0.3 + 0.328 + 0.2765 + 0.3857 + 0.5  # W 0.5 m beyond the stretched reach
    with pytest.raises(ValueError, match="out of reach.*by 0.5"):
        lwa3.ik(T, 0.0)
    with pytest.raises(ValueError, match="out of reach"):
        lwa3.ik_nearest(T, np.zeros(7))
    with pytest.raises(ValueError, match="out of reach"):
        lwa3.arm_angle_intervals(T)
    good = lwa3.fk(np.full(7, 0.3))
    with pytest.raises(ValueError, match="T"):
        lwa3.ik(np.eye(3), 0.0)
    bad = good.copy()
    bad[0, 0] += 1e-6
    with pytest.raises(ValueError, match="proper rotation"):
        lwa3.ik(bad, 0.0)
    mirror = good.copy()
    mirror[:3, 0] *= -1
    with pytest.raises(ValueError, match="proper rotation"):
        lwa3.ik(mirror, 0.0)
    nan = good.copy()
    nan[0, 3] = np.nan
    with pytest.raises(ValueError, match="finite"):
        lwa3.ik(nan, 0.0)
    row = good.copy()
    row[3, 0] = 1.0
    with pytest.raises(ValueError, match="last row"):
        lwa3.ik(row, 0.0)
    with pytest.raises(ValueError, match="psi"):
        lwa3.ik(good, np.nan)
    with pytest.raises(ValueError, match="psi"):
        lwa3.ik(good, [0.0, 1.0])
    with pytest.raises(ValueError, match="q_ref"):
        lwa3.ik_nearest(good, np.zeros(6))
    with pytest.raises(ValueError, match="weights"):
        lwa3.ik_nearest(good, np.zeros(7), weights=-np.ones(7))
    with pytest.raises(ValueError, match="q"):
        lwa3.arm_angle(np.zeros(6))


def test_no_solution_within_limits():
    arm = srs_arm([0.3, 0.328, 0.2765, 0.3857], (-1, 1, -1, 1, -1, 1), lim=0.2)
    T = arm.fk(np.array([0.1, 0.15, -0.1, 0.19, 0.1, -0.15, 0.1]))
    T2 = mobman.Arm.lwa3().fk(np.array([0, 1.0, 0, 1.5, 0, 0, 0]))  # q4 = 1.5 > 0.2
    with pytest.raises(ValueError, match="no solution within the joint limits"):
        arm.ik_nearest(T2, np.zeros(7))
    assert arm.ik_nearest(T, np.zeros(7)).shape == (7,)


def test_non_srs_arm_is_refused():
    dh = np.array([[0.3, 0.05, -np.pi / 2, 0]] + [[0.3, 0, np.pi / 2, 0]] * 6)
    joints = [dict(name=f"j{i}", link=f"l{i}", mass=1.0, com=[0, 0, 0], inertia=0.01 * np.eye(3)) for i in range(7)]
    arm = mobman.Arm(mobman.Arm.from_dh_table("bad", dh, joints))
    for call in (lambda: arm.ik(np.eye(4), 0.0), lambda: arm.arm_angle(np.zeros(7)),
                 lambda: arm.ik_nearest(np.eye(4), np.zeros(7)), lambda: arm.arm_angle_intervals(np.eye(4))):
        with pytest.raises(ValueError, match="SRS inverse kinematics"):
            call()
    assert arm.fk(np.zeros(7)).shape == (4, 4)  # the model itself stays usable

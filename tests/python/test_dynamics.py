"""Arm dynamics against Pinocchio (built from the exported URDF) at 10,000
random states, base motion against Pinocchio's free-flyer model, invariants,
batching and input validation, and hypothesis property tests on random chains."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import mobman
from conftest import oracle, random_q

pin = oracle("pinocchio")

N = 10_000
TOL = 1e-9


@pytest.fixture(scope="module")
def pin_model(lwa3):
    model = pin.buildModelFromXML(lwa3.to_urdf())
    return model, model.createData()


@pytest.fixture(scope="module")
def states(lwa3):
    rng = np.random.default_rng(7)
    Q = random_q(lwa3, N, seed=5)
    return Q, rng.uniform(-2, 2, (N, 7)), rng.uniform(-5, 5, (N, 7)), rng.uniform(-50, 50, (N, 7))


def _assert_close(ours, ref, what, scale=1.0):
    err = np.abs(np.asarray(ours) - np.asarray(ref)).max() / scale
    assert err < TOL, f"{what}: max error {err:.3g}"


def test_inverse_dynamics_mass_coriolis_gravity_match_pinocchio(lwa3, pin_model, states):
    model, data = pin_model
    Q, V, A, _ = states
    tau, M, C, g, h = (lwa3.rnea(Q, V, A), lwa3.mass_matrix(Q), lwa3.coriolis_matrix(Q, V), lwa3.gravity(Q),
                       lwa3.nonlinear_effects(Q, V))
    T, P = lwa3.energy(Q, V)
    ref = {k: np.empty_like(v) for k, v in dict(tau=tau, M=M, C=C, g=g, h=h, T=T, P=P).items()}
    for k in range(N):
        q, v, a = Q[k], V[k], A[k]
        ref["tau"][k] = pin.rnea(model, data, q, v, a)
        Mp = pin.crba(model, data, q)  # upper triangle only
        ref["M"][k] = np.triu(Mp) + np.triu(Mp, 1).T
        ref["C"][k] = pin.computeCoriolisMatrix(model, data, q, v)
        ref["g"][k] = pin.computeGeneralizedGravity(model, data, q)
        ref["h"][k] = pin.nonLinearEffects(model, data, q, v)
        ref["T"][k] = pin.computeKineticEnergy(model, data, q, v)
        ref["P"][k] = pin.computePotentialEnergy(model, data, q)
    for name, ours in dict(tau=tau, M=M, C=C, g=g, h=h, T=T, P=P).items():
        _assert_close(ours, ref[name], name)


def test_forward_dynamics_matches_pinocchio_aba(lwa3, pin_model, states):
    model, data = pin_model
    Q, V, _, Tau = states
    ours, chol = lwa3.forward_dynamics(Q, V, Tau, method="aba"), lwa3.forward_dynamics(Q, V, Tau, method="cholesky")
    ref = np.array([pin.aba(model, data, Q[k], V[k], Tau[k]) for k in range(N)])
    scale = 1 + np.abs(ref).max()  # accelerations of the light wrist reach 1e4 rad/s^2
    _assert_close(ours, ref, "aba", scale)
    _assert_close(chol, ref, "cholesky", scale)
    _assert_close(lwa3.forward_dynamics(Q, V, Tau), ref, "default", scale)
    _assert_close(lwa3.rnea(Q, V, ours), Tau, "rnea(fd(tau))", 1 + np.abs(Tau).max())


def test_derivatives_and_regressor_match_pinocchio(lwa3, pin_model, states):
    model, data = pin_model
    Q, V, A, _ = states
    Dq, Dv = lwa3.rnea_derivatives(Q, V, A)
    Y = lwa3.regressor(Q, V, A)
    for k in range(N):
        dq, dv, _ = pin.computeRNEADerivatives(model, data, Q[k], V[k], A[k])
        _assert_close(Dq[k], dq, "dtau/dq")
        _assert_close(Dv[k], dv, "dtau/dqd")
        _assert_close(Y[k, :, :70], pin.computeJointTorqueRegressor(model, data, Q[k], V[k], A[k]), "regressor")
    pi_pin = np.concatenate([I.toDynamicParameters() for I in model.inertias[1:]])
    np.testing.assert_allclose(lwa3.inertial_parameters(), pi_pin, rtol=0, atol=1e-15)
    pi = lwa3.dynamic_parameters()
    _assert_close(np.einsum("nij,j->ni", Y, pi), lwa3.rnea(Q, V, A) + lwa3.friction(V), "Y pi", 1e2)


def test_moving_base_matches_pinocchio_free_flyer(lwa3):
    """The arm on a free-flyer: its joint torques for a given base motion."""
    model = pin.buildModelFromXML(lwa3.to_urdf(), pin.JointModelFreeFlyer())
    data = model.createData()
    rng = np.random.default_rng(3)
    for k in range(200):
        R = pin.Quaternion(*rng.normal(size=4)).normalized()
        q_ff = np.concatenate([rng.normal(size=3), R.coeffs(), random_q(lwa3, 1, seed=k)[0]])
        v, a = rng.uniform(-2, 2, 13), rng.uniform(-5, 5, 13)
        tau_ff = pin.rnea(model, data, q_ff, v, a)
        g_base = R.toRotationMatrix().T @ np.array([0, 0, -9.81])  # world gravity in the base frame
        tau = lwa3.rnea(q_ff[7:], v[6:], a[6:], gravity=g_base, base_velocity=v[:6], base_acceleration=a[:6])
        _assert_close(tau, tau_ff[6:], "moving-base rnea")
        qdd = lwa3.forward_dynamics(q_ff[7:], v[6:], tau, gravity=g_base, base_velocity=v[:6],
                                    base_acceleration=a[:6])
        _assert_close(qdd, a[6:], "moving-base forward dynamics", 1e2)
        T, _ = lwa3.energy(q_ff[7:], v[6:], base_velocity=v[:6])
        base_T = 0.0  # the free-flyer's own body (base_link) has no mass in the exported URDF
        assert abs(T - base_T - pin.computeKineticEnergy(model, data, q_ff, v)) < TOL


def test_linearize_matches_finite_differences(lwa3):
    q, qd, qdd = random_q(lwa3, 1, seed=9)[0], np.full(7, 0.3), np.linspace(-1, 1, 7)
    for friction in (None, "smooth"):
        A, B = lwa3.linearize(q, qd, qdd, friction=friction)
        tau0 = lwa3.rnea(q, qd, qdd) + (lwa3.friction(qd, smooth=True) if friction else 0)

        def f(x, u):
            F = lwa3.friction(x[7:], smooth=True) if friction else 0
            return np.concatenate([x[7:], lwa3.forward_dynamics(x[:7], x[7:], u - F)])

        x0, h = np.concatenate([q, qd]), 1e-6
        A_fd = np.column_stack([(f(x0 + h * e, tau0) - f(x0 - h * e, tau0)) / (2 * h) for e in np.eye(14)])
        B_fd = np.column_stack([(f(x0, tau0 + h * e) - f(x0, tau0 - h * e)) / (2 * h) for e in np.eye(7)])
        np.testing.assert_allclose(A, A_fd, atol=1e-6 * (1 + np.abs(A_fd).max()))
        np.testing.assert_allclose(B, B_fd, atol=1e-6 * (1 + np.abs(B_fd).max()))
        np.testing.assert_array_equal(A[:7, 7:], np.eye(7))
        np.testing.assert_allclose(B[7:] @ lwa3.mass_matrix(q), np.eye(7), atol=1e-9)


def test_skew_symmetry_of_mdot_minus_2c(lwa3):
    Q, rng = random_q(lwa3, 200, seed=2), np.random.default_rng(2)
    V, h = rng.uniform(-2, 2, (200, 7)), 1e-6
    Mdot = (lwa3.mass_matrix(Q + h * V) - lwa3.mass_matrix(Q - h * V)) / (2 * h)
    N_ = Mdot - 2 * lwa3.coriolis_matrix(Q, V)
    np.testing.assert_allclose(N_ + np.swapaxes(N_, 1, 2), 0, atol=1e-7)
    np.testing.assert_allclose(np.einsum("ni,nij,nj->n", V, N_, V), 0, atol=1e-7)


def test_friction_values_and_dissipation(lwa3):
    f = lwa3.joint_friction
    qd = np.array([0.0, 1e-9, -0.2, 0.05, 0.4, -0.4, 1.0])
    F = lwa3.friction(qd)
    assert F[0] == 0.0 and F[1] == pytest.approx(f[1]["static_friction"], rel=1e-6)
    for k in range(2, 7):
        p, v = f[k], qd[k]
        ref = p["viscous"] * v + np.sign(v) * (p["coulomb"] + (p["static_friction"] - p["coulomb"])
                                               * np.exp(-abs(v) / p["stribeck_velocity"]))
        assert F[k] == pytest.approx(ref, rel=1e-14)
    V = np.random.default_rng(1).uniform(-1, 1, (1000, 7))
    assert np.all(lwa3.friction(V) * V >= 0) and np.all(lwa3.friction(V, smooth=True) * V >= 0)


def test_friction_survives_the_urdf_round_trip(lwa3):
    back = mobman.Arm.from_urdf_string(lwa3.to_urdf(), "base_link", "flange")
    for a, b in zip(back.joint_friction, lwa3.joint_friction):
        assert (a["viscous"], a["coulomb"]) == (b["viscous"], b["coulomb"])
        assert a["static_friction"] == a["coulomb"]  # URDF has no static friction


def test_batches_and_shapes(lwa3):
    Q = random_q(lwa3, 6, seed=1).reshape(2, 3, 7)
    V = np.ones((2, 3, 7))
    assert lwa3.rnea(Q, V, V).shape == (2, 3, 7)
    assert lwa3.mass_matrix(Q).shape == (2, 3, 7, 7)
    A, B = lwa3.linearize(Q, V, V)
    assert A.shape == (2, 3, 14, 14) and B.shape == (2, 3, 14, 7)
    assert lwa3.regressor(Q, V, V).shape == (2, 3, 7, 91)
    T, P = lwa3.energy(Q, V)
    assert T.shape == P.shape == (2, 3)
    np.testing.assert_array_equal(lwa3.rnea(Q, V, V)[1, 2], lwa3.rnea(Q[1, 2], V[1, 2], V[1, 2]))
    assert lwa3.rnea(Q[0, 0], V[0, 0], V[0, 0]).shape == (7,)


def test_bad_input_is_refused_by_name(lwa3):
    q = np.zeros(7)
    with pytest.raises(ValueError, match="qd"):
        lwa3.rnea(q, np.zeros(6), q)
    with pytest.raises(ValueError, match="qdd.*batch shape"):
        lwa3.rnea(q, q, np.zeros((2, 7)))
    with pytest.raises(ValueError, match="tau"):
        lwa3.forward_dynamics(q, q, [0, 0, 0, 0, 0, 0, np.nan])
    with pytest.raises(ValueError, match="gravity"):
        lwa3.rnea(q, q, q, gravity=[0, 0])
    with pytest.raises(ValueError, match="base_acceleration"):
        lwa3.rnea(q, q, q, base_acceleration=np.zeros((2, 6)))
    with pytest.raises(ValueError, match="method"):
        lwa3.forward_dynamics(q, q, q, method="lu")
    with pytest.raises(ValueError, match="friction"):
        lwa3.linearize(q, q, q, friction="viscous")


def test_friction_data_is_validated():
    import tomllib
    from mobman.arm import DATA
    with (DATA / "lwa3.toml").open("rb") as f:
        cfg = tomllib.load(f)
    cfg["friction"]["coulomb"][3] = -0.1
    with pytest.raises(ValueError, match=r"joints\[3\].*friction.coulomb"):
        mobman.Arm.from_dh_config(cfg)
    cfg["friction"]["coulomb"] = [1.0, 2.0]
    with pytest.raises(ValueError, match="friction.coulomb: expected a list of 7"):
        mobman.Arm.from_dh_config(cfg)


angles = st.floats(-np.pi, np.pi, allow_nan=False)
rates = st.floats(-3, 3, allow_nan=False)


@settings(max_examples=100, deadline=None)
@given(st.lists(angles, min_size=7, max_size=7), st.lists(rates, min_size=7, max_size=7),
       st.lists(st.floats(-50, 50), min_size=7, max_size=7))
def test_properties_of_the_lwa3(q, qd, tau):
    arm = mobman.Arm.lwa3()
    q, qd, tau = map(np.asarray, (q, qd, tau))
    M = arm.mass_matrix(q)
    np.testing.assert_array_equal(M, M.T)
    assert np.linalg.eigvalsh(M).min() > 0
    qdd = arm.forward_dynamics(q, qd, tau)
    np.testing.assert_allclose(arm.rnea(q, qd, qdd), tau, atol=1e-9 * (1 + np.abs(tau).max()))
    np.testing.assert_allclose(arm.nonlinear_effects(q, qd), arm.coriolis_matrix(q, qd) @ qd + arm.gravity(q),
                               atol=1e-10)
    T, _ = arm.energy(q, qd)
    assert T == pytest.approx(0.5 * qd @ M @ qd, rel=1e-12, abs=1e-14)
    Y = arm.regressor(q, qd, qdd)
    np.testing.assert_allclose(Y @ arm.dynamic_parameters(), tau + arm.friction(qd),
                               atol=1e-9 * (1 + np.abs(tau).max()))

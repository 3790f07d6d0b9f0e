"""The mobile manipulator's coupled dynamics (docs/mobile-manipulator.md,
"Coupled dynamics") against Pinocchio on the exported whole-robot URDF with a
planar root joint (mass matrix, inverse dynamics, the mount's reaction wrench,
the support wrench, centre of mass at 10,000 random states), and against
invariants and closed forms: energy conservation of the passive system (RK4,
10 s at 1 kHz), the wheel loads' balance and their closure's (3.94) at rest,
the ZMP of a uniformly accelerated rigid robot, the statics of tipping, the
reduced model as explicit products, dI/dt by central differences."""
import numpy as np
import pinocchio as pin
import pytest

import mobman
from conftest import pinocchio_configuration, pinocchio_whole_robot, random_q

N = 10_000


@pytest.fixture(scope="module")
def mm():
    return mobman.MobileManipulator.lwa3_rmp400()


def _pin_robot(mm):
    model = pinocchio_whole_robot(mm)
    return model, model.createData()


def _states(mm, n, seed):
    rng = np.random.default_rng(seed)
    q = np.hstack([rng.uniform(-5, 5, (n, 2)), rng.uniform(-np.pi, np.pi, (n, 1)), random_q(mm.arm, n, seed=seed + 1)])
    nu = np.hstack([rng.uniform(-1.5, 1.5, (n, 2)), rng.uniform(-1.5, 1.5, (n, 1)), rng.uniform(-1, 1, (n, mm.arm.dof))])
    nud = rng.uniform(-3, 3, (n, 3 + mm.arm.dof))
    return q, nu, nud


def _force_to_base(mm, wrench_in_a):
    """A wrench about A's origin in A's axes, as about B's origin in B's axes."""
    T = mm.mount
    f = wrench_in_a[..., :3] @ T[:3, :3].T
    return np.concatenate([f, wrench_in_a[..., 3:] @ T[:3, :3].T + np.cross(T[:3, 3], f)], axis=-1)


def test_mass_matrix_inverse_dynamics_and_wrenches_match_pinocchio(mm):
    model, data = _pin_robot(mm)
    assert model.nv == 3 + mm.arm.dof
    q, nu, nud = _states(mm, N, seed=3)
    M, tau, h = mm.mass_matrix(q), mm.inverse_dynamics(q, nu, nud), mm.nonlinear_effects(q, nu)
    mount = _force_to_base(mm, mm.reaction_wrench(q, nu, nud))
    zmp = mm.support(q, nu, nud)["zmp"]
    worst = dict.fromkeys(["M", "tau", "h", "mount", "zmp"], 0.0)
    for k in range(N):
        qp = pinocchio_configuration(model, q[k])
        Mp = pin.crba(model, data, qp)
        Mp = np.triu(Mp) + np.triu(Mp, 1).T
        worst["M"] = max(worst["M"], np.abs(M[k] - Mp).max() / np.abs(Mp).max())
        worst["h"] = max(worst["h"], np.abs(h[k] - pin.nonLinearEffects(model, data, qp, nu[k])).max())
        tp = pin.rnea(model, data, qp, nu[k], nud[k])
        worst["tau"] = max(worst["tau"], np.abs(tau[k] - tp).max() / max(1.0, np.abs(tp).max()))
        # The base exerts data.f[2] on the arm (joint 2's frame): the arm's reaction on the base is its opposite.
        on_arm = data.liMi[2].act(data.f[2]).vector
        worst["mount"] = max(worst["mount"], np.abs(mount[k] + on_arm).max() / max(1.0, np.abs(on_arm).max()))
        s = data.f[1].vector  # everything the world exerts on the base through the planar joint, in B
        worst["zmp"] = max(worst["zmp"], np.abs(zmp[k] - np.array([-s[4], s[3]]) / s[2]).max())
    assert max(worst.values()) < 1e-9, worst


def test_energy_is_conserved_without_friction_or_drive(mm):
    """RK4 at 1 kHz over 10 s on the passive system (no friction, no drive, tau = 0): the
    kinetic energy 1/2 nu^T M nu plus the potential m g z_com stays constant to 1e-6 relative."""
    n = mm.configuration_size
    q = np.concatenate([[0.3, -0.2, 0.4], [0.2, 0.6, -0.3, 1.2, 0.4, -0.5, 0.3]])
    nu = np.concatenate([[0.4, -0.1, 0.5], [0.3, -0.4, 0.5, -0.2, 0.6, 0.3, -0.5]])
    zero = np.zeros(n)

    def rate(x):
        qk, vk = x[:n], x[n:]
        c, s = np.cos(qk[2]), np.sin(qk[2])
        qd = np.concatenate([[c * vk[0] - s * vk[1], s * vk[0] + c * vk[1], vk[2]], vk[3:]])
        return np.concatenate([qd, mm.forward_dynamics(qk, vk, zero)])

    def energy(x):
        qk, vk = x[:n], x[n:]
        p = mm.effective_base_parameters(qk[3:])
        return 0.5 * vk @ mm.mass_matrix(qk) @ vk + p["mass"] * 9.81 * p["com"][2]

    x, dt = np.concatenate([q, nu]), 1e-3
    e0, worst = energy(x), 0.0
    for step in range(10_000):
        k1 = rate(x)
        k2 = rate(x + 0.5 * dt * k1)
        k3 = rate(x + 0.5 * dt * k2)
        k4 = rate(x + dt * k3)
        x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if step % 100 == 99:
            worst = max(worst, abs(energy(x) - e0) / abs(e0))
    assert worst < 1e-6
    assert np.abs(x[n:] - nu).max() > 0.05  # the motion did exchange energy (not a trivially constant state)


def test_forward_dynamics_inverts_inverse_dynamics(mm):
    q, nu, nud = _states(mm, 500, seed=11)
    tau = mm.inverse_dynamics(q, nu, nud)
    assert np.abs(mm.forward_dynamics(q, nu, tau) - nud).max() < 1e-8


def test_wheel_loads_sum_to_the_weight_and_follow_the_arm(mm):
    n = mm.configuration_size
    zero = np.zeros(n)
    m_total = mm.base.params["mass"] + mm.arm.mass
    loads = {}
    for side, q1 in (("left", np.pi / 2), ("right", -np.pi / 2)):
        q = np.zeros(n)
        q[3], q[4] = q1, np.pi / 2  # the arm's first link stretched out sideways
        s = mm.support(q, zero, zero)
        assert s["normal"].sum() == pytest.approx(m_total * 9.81, rel=1e-12)
        loads[side] = s["normal"]
    left, right = [0, 1], [2, 3]
    assert loads["left"][left].sum() > loads["left"][right].sum() + 10.0
    assert loads["right"][right].sum() > loads["right"][left].sum() + 10.0


def test_loads_at_rest_are_the_bare_base_s_3_94_when_the_arm_weighs_nothing_extra(mm):
    """The closure reproduces (3.94): with the CoM above B's origin the loads are b/(2L) and
    a/(2L) of the weight. The arm is put so that the whole CoM is above B's origin by
    measuring it; the loads must then equal (3.94) of the total weight."""
    p = mm.base.params
    a, b = p["rear_axle"], p["front_axle"]
    n = mm.configuration_size
    zero = np.zeros(n)
    q = np.zeros(n)
    com = mm.effective_base_parameters(q[3:])["com"]
    s = mm.support(q, zero, zero)
    m_g = (p["mass"] + mm.arm.mass) * 9.81
    np.testing.assert_allclose(s["zmp"], com[:2], atol=1e-12)
    # Independent of the closure: the balances.
    x = np.array([-a, b, b, -a])
    y = np.array([1, 1, -1, -1]) * p["half_track"]
    np.testing.assert_allclose([s["normal"] @ x, s["normal"] @ y], m_g * com[:2], atol=1e-9)
    # (3.94) with the CoM at x: the closure's linear field.
    L = a + b
    front = (a + com[0]) / L * m_g  # moment balance about the rear axle
    np.testing.assert_allclose(s["normal"][[1, 2]].sum(), front, rtol=1e-12)


def test_zmp_of_a_uniformly_accelerated_rigid_robot(mm):
    """Arm at rest on a base accelerating forward at a: every body has acceleration a, so the
    ZMP is the CoM's ground projection moved back by z_com a / g."""
    n = mm.configuration_size
    q = np.concatenate([[0.0, 0.0, 0.0], [0.3, 0.7, 0.0, 1.1, 0.0, 0.4, 0.0]])
    com = mm.effective_base_parameters(q[3:])["com"]
    for a in (-2.0, 1.0, 3.0):
        nud = np.zeros(n)
        nud[0] = a
        zmp = mm.support(q, np.zeros(n), nud)["zmp"]
        np.testing.assert_allclose(zmp, [com[0] - com[2] * a / 9.81, com[1]], atol=1e-12)


def test_a_stretched_arm_with_a_heavy_payload_tips_the_robot(mm):
    """The case: the arm stretched horizontally to the left at the shoulder's height (q1 = pi/2,
    q2 = pi/2), a point payload at the flange. Statics: the robot tips when the CoM's y passes
    the half track c; the payload mass m* that puts it there follows from the measured CoM of
    the empty robot and the flange's position. Margin > 0 below 0.9 m*, < 0 above 1.1 m*."""
    n = mm.configuration_size
    q = np.zeros(n)
    q[3], q[4] = np.pi / 2, np.pi / 2
    c = mm.base.params["half_track"]
    empty = mm.effective_base_parameters(q[3:])
    flange_y = mm.fk(q)[1, 3]
    assert flange_y > 0.9
    m_star = empty["mass"] * (c - empty["com"][1]) / (flange_y - c)
    zero = np.zeros(n)
    for factor, tips in ((0.9, False), (1.1, True)):
        loaded = mm.with_payload(factor * m_star)
        s = loaded.support(q, zero, zero)
        assert bool(s["tipping"]) is tips
        assert bool(s["margin"] < 0) is tips
        assert s["normal"].min() >= 0.0
    assert bool(mm.support(q, zero, zero)["lifted"].any()) is False


def test_effective_base_parameters_match_pinocchio_and_differences(mm):
    model, data = _pin_robot(mm)
    rng = np.random.default_rng(5)
    qa = random_q(mm.arm, 200, seed=9)
    qda = rng.uniform(-1, 1, qa.shape)
    p = mm.effective_base_parameters(qa, qda)
    q = np.hstack([np.zeros((len(qa), 3)), qa])
    h = 1e-6
    up = mm.effective_base_parameters(qa + h * qda)["yaw_inertia"]
    down = mm.effective_base_parameters(qa - h * qda)["yaw_inertia"]
    np.testing.assert_allclose(p["yaw_inertia_rate"], (up - down) / (2 * h), atol=1e-7)
    M = mm.mass_matrix(q)
    np.testing.assert_allclose(p["yaw_inertia"], M[:, 2, 2], rtol=1e-13)
    for k in range(len(qa)):
        qp = pinocchio_configuration(model, q[k])
        com = pin.centerOfMass(model, data, qp)
        np.testing.assert_allclose(p["com"][k], com, atol=1e-12)
        assert p["mass"][k] == pytest.approx(pin.computeTotalMass(model), rel=1e-13)
    np.testing.assert_allclose(p["yaw_inertia_about_com"],
                               p["yaw_inertia"] - p["mass"] * (p["com"][:, :2] ** 2).sum(-1), rtol=1e-13)


def test_payload_matches_pinocchio_with_the_body_appended(mm):
    """with_payload against Pinocchio's model with the payload's inertia added to the last
    joint's body through the flange frame's placement (an independent composition)."""
    mass, com, inertia = 3.0, np.array([0.01, -0.02, 0.08]), np.diag([0.02, 0.03, 0.015])
    loaded = mm.with_payload(mass, com, inertia)
    model, data = _pin_robot(mm)
    frame = model.frames[model.getFrameId(mm.arm.tip_link)]
    model.inertias[frame.parentJoint] += frame.placement.act(pin.Inertia(mass, com, inertia))
    data = model.createData()
    q, nu, nud = _states(mm, 200, seed=21)
    M, tau = loaded.mass_matrix(q), loaded.inverse_dynamics(q, nu, nud)
    for k in range(len(q)):
        qp = pinocchio_configuration(model, q[k])
        Mp = pin.crba(model, data, qp)
        np.testing.assert_allclose(M[k], np.triu(Mp) + np.triu(Mp, 1).T, atol=1e-9)
        np.testing.assert_allclose(tau[k], pin.rnea(model, data, qp, nu[k], nud[k]), atol=1e-8)
    params = mm.effective_base_parameters(q[:, 3:], payload={"mass": mass, "com": com, "inertia": inertia})
    np.testing.assert_allclose(params["mass"], mm.base.params["mass"] + mm.arm.mass + mass, rtol=1e-14)


@pytest.mark.parametrize("x_icr", [0.0, 0.12])
def test_reduced_model_is_the_projection_of_the_full_one(mm, x_icr):
    base = mm.base.with_params(x_icr=x_icr)
    mm = mobman.MobileManipulator(mobman._core.MobileManipulator(mm.arm, base, mm.mount, mm.base_body, mm.limits))
    rng = np.random.default_rng(2)
    q, _, _ = _states(mm, 50, seed=31)
    eta = rng.uniform(-1, 1, (50, mm.input_size))
    eta_dot = rng.uniform(-2, 2, (50, mm.input_size))
    n = mm.arm.dof
    S = np.zeros((n + 3, n + 2))
    S[0, 0], S[1, 1], S[2, 1] = 1.0, -x_icr, 1.0
    S[3:, 2:] = np.eye(n)
    Mbar, Ceta, Rbar, Bbar = mm.reduced_dynamics(q, eta, eta_dot)
    nu, nud = eta @ S.T, eta_dot @ S.T
    np.testing.assert_allclose(mm.constrained_velocity(eta), nu, atol=0)
    np.testing.assert_allclose(Mbar, S.T @ mm.mass_matrix(q) @ S, atol=1e-12)
    g = mm.nonlinear_effects(q, np.zeros_like(nu))
    np.testing.assert_allclose(Ceta, (mm.nonlinear_effects(q, nu) - g) @ S, atol=1e-10)
    p = base.params
    r = p["wheel_radius"]
    B = np.eye(n + 2)
    B[:2, :2] = [[1 / r, 1 / r], [-p["half_track"] / r, p["half_track"] / r]]
    np.testing.assert_allclose(Bbar, np.broadcast_to(B, Bbar.shape), rtol=1e-15)
    # Rbar: the seed's per-wheel resistance (3.95)-(3.99) with the loads at (eta, eta_dot), written out here.
    N = mm.wheel_loads(q, nu, nud)
    x = np.array([-p["rear_axle"], p["front_axle"], p["front_axle"], -p["rear_axle"]])
    y = np.array([1, 1, -1, -1]) * p["half_track"]
    vx = nu[:, [0]] - nu[:, [2]] * y
    vy = nu[:, [1]] + nu[:, [2]] * x
    sgn = lambda s: 2 / np.pi * np.arctan(p["smooth_sign_gain"] * s)  # noqa: E731
    fs, fl = p["mu_longitudinal"] * N * sgn(vx), p["mu_lateral"] * N * sgn(vy)
    moment = (x * fl - y * fs).sum(-1)
    np.testing.assert_allclose(Rbar[:, 0], fs.sum(-1), rtol=1e-10, atol=1e-9)
    np.testing.assert_allclose(Rbar[:, 1], -x_icr * fl.sum(-1) + moment, rtol=1e-10, atol=1e-9)
    friction = mm.arm.friction(eta[:, 2:], smooth=True)
    np.testing.assert_allclose(Rbar[:, 2:], g[:, 3:] + friction, atol=1e-10)


def test_bad_payloads_and_states_are_refused(mm):
    with pytest.raises(ValueError, match="payload.inertia.*positive definite"):
        mm.with_payload(2.0, inertia=np.diag([0.01, -0.01, 0.01]))
    with pytest.raises(ValueError, match="payload.inertia.*triangle"):
        mm.with_payload(2.0, inertia=np.diag([0.01, 0.01, 0.05]))
    with pytest.raises(ValueError, match="payload.mass"):
        mm.with_payload(-1.0)
    with pytest.raises(ValueError, match="payload.mass"):
        mm.with_payload(float("nan"))
    n = mm.configuration_size
    bad = np.zeros(n)
    bad[5] = np.nan
    for call in (lambda: mm.mass_matrix(bad), lambda: mm.inverse_dynamics(bad, np.zeros(n), np.zeros(n)),
                 lambda: mm.support(np.zeros(n), bad, np.zeros(n)),
                 lambda: mm.effective_base_parameters(bad[3:])):
        with pytest.raises(ValueError):
            call()
    with pytest.raises(ValueError, match="nu"):
        mm.inverse_dynamics(np.zeros(n), np.zeros(n - 1), np.zeros(n))


def test_base_body_that_is_not_a_rigid_body_is_refused(mm):
    body = mobman._core.BaseBody.from_dict({"com_height": 0.265, "roll_inertia": 1.0, "pitch_inertia": 1.0})
    with pytest.raises(ValueError, match="base_body.inertia.*triangle"):
        mobman._core.MobileManipulator(mm.arm, mm.base, mm.mount, body, mm.limits)


def test_a_robot_pulled_off_the_ground_is_reported_not_nan(mm):
    """The arm stretched sideways, its shoulder swung so hard that the arm's reaction exceeds
    the weight: upwards (nothing presses the wheels: every wheel lifted, margin -inf) or
    downwards (the moment tips the robot onto its left wheels)."""
    n = mm.configuration_size
    q = np.zeros(n)
    q[3], q[4] = np.pi / 2, np.pi / 2
    nud = np.zeros(n)
    nud[4] = 4000.0
    up = mm.support(q, np.zeros(n), nud)
    assert up["lifted"].all() and up["margin"] == -np.inf and up["tipping"]
    assert np.all(up["normal"] == 0.0)
    nud[4] = -4000.0
    down = mm.support(q, np.zeros(n), nud)
    assert down["tipping"] and -1.0 < down["margin"] < 0.0
    assert down["lifted"].tolist() == [False, False, True, True]
    assert not np.isnan(down["normal"]).any()


def test_passive_simulation_only_loses_energy_and_keeps_the_wheels_loaded(mm):
    """Left to itself (zero voltages and torques) the arm falls and swings; joint friction, the
    ground and the armatures dissipate: the plant's energy never grows (RK4, 4 substeps at
    1 kHz), the base is pushed around by the arm's reaction, the wheels carry the robot."""
    q0 = np.zeros(mm.configuration_size)
    q0[4], q0[6] = 0.8, 1.0
    run = mm.simulate(3.0, 1e-3, q0=q0, substeps=4)
    assert run["status"] == "ok" and run["t_end"] == pytest.approx(3.0)
    assert np.diff(run["energy"]).max() <= 1e-9 * run["energy"][0]
    assert run["energy"][-1] < run["energy"][0] - 10.0
    assert np.abs(run["q"][:, :2]).max() > 1e-3  # the base moved under the arm's reaction
    assert run["tip_margin"].min() > 0 and not run["lifted"].any()
    weight = (mm.base.params["mass"] + mm.arm.mass) * 9.81
    assert run["wheel_load"].sum(axis=1).max() > weight + 1.0  # the arm's swing presses the wheels, then relieves them
    assert run["wheel_load"].sum(axis=1).min() < weight - 1.0


def test_simulation_carries_a_payload_between_its_times_and_refuses_bad_input(mm):
    arm = mm.arm
    q0 = np.zeros(mm.configuration_size)
    q0[4] = 0.5

    def hold(t, y):  # computed torque about q0 (the arm's fixed-base model) and a steady push on the base
        qa, qda = y["q"][3:], y["nu"][3:]
        tau = arm.gravity(qa) + arm.mass_matrix(qa) @ (100 * (q0[3:] - qa) - 20 * qda)
        return np.concatenate([[10.0, 10.0], tau])

    payload = dict(mass=3.0, com=[0, 0, 0.05], principal_inertia=[0.01, 0.01, 0.01], pick_time=0.5, release_time=1.0)
    run = mm.simulate(1.5, 1e-3, controller=hold, q0=q0, payload=payload)
    bare = mm.base.params["mass"] + mm.arm.mass
    held = (run["t"] >= 0.5) & (run["t"] < 1.0)
    np.testing.assert_allclose(run["mass"], np.where(held, bare + 3.0, bare), rtol=1e-14)
    assert run["nu"][-1, 0] > 0.1  # the base drives forward
    bare_run = mm.simulate(1.5, 1e-3, controller=hold, q0=q0)
    before = run["t"] <= 0.5
    np.testing.assert_array_equal(run["q"][before], bare_run["q"][before])  # the same robot until the pick
    assert np.abs(bare_run["q"][:, 3:] - q0[3:]).max() < 0.05  # the arm holds its pose on the accelerating base
    sag = np.abs(run["q"][:, 3:] - bare_run["q"][:, 3:]).max(axis=1)
    assert sag[held].max() > 0.1  # the payload its controller does not know pulls the arm down
    with pytest.raises(ValueError, match="controller output"):
        mm.simulate(0.01, 1e-3, controller=lambda t, y: np.zeros(3))
    with pytest.raises(ValueError, match="duration"):
        mm.simulate(-1.0)
    with pytest.raises(ValueError, match="payload.release_time"):
        mm.simulate(0.01, payload=dict(payload, release_time=0.1))
    kept = mm.simulate(0.01, payload=dict(payload, pick_time=0.0, release_time=np.inf))  # held to the end
    np.testing.assert_allclose(kept["mass"], bare + 3.0, rtol=1e-14)

"""Whole-body redundancy resolution and `mobman run whole-body` (seed §3.4,
(3.139)-(3.140)): the null-space basis against J_n (Pinocchio is J_n's oracle
in test_mobile_manipulator.py), the resolver's Python API and its refusals,
and the scenario's outcomes -- every resolver tracks the helix moved into
reach while the base carries it, the qp keeps every limit, the corner makes
the base turn, and the literal (3.59) is reported out of reach."""
import json

import numpy as np
import pytest

import mobman
from mobman import _core, scenarios
from mobman.config import load, merge
from mobman.scenarios import whole_body
from mobman.whole_body import KINDS

MM = mobman.MobileManipulator.lwa3_rmp400()


def random_configurations(n, seed=0):
    rng = np.random.default_rng(seed)
    q = np.zeros((n, 10))
    q[:, :3] = rng.uniform(-2, 2, (n, 3))
    lo, hi = MM.arm.joint_limits
    q[:, 3:] = rng.uniform(0.8 * lo, 0.8 * hi)
    return q


def test_null_space_is_annihilated_by_the_jacobian_batched():
    q = random_configurations(500).reshape(20, 25, 10)
    N = MM.null_space(q)
    assert N.shape == (20, 25, 9, 3)
    Jn = MM.jacobian(q)
    assert np.abs(Jn @ N).max() < 1e-12
    eye = np.broadcast_to(np.eye(3), N.shape[:-2] + (3, 3))
    assert np.abs(np.swapaxes(N, -1, -2) @ N - eye).max() < 1e-12
    # An end-effector at rest: moving along the null space leaves the pose (first order).
    q0, c = q[0, 0], np.array([0.3, -0.2, 0.5])
    eta = N[0, 0] @ c
    h = 1e-6
    T1, T0 = MM.fk(q0 + h * MM.configuration_rate(q0, eta)), MM.fk(q0 - h * MM.configuration_rate(q0, eta))
    assert np.abs(T1 - T0).max() / (2 * h) < 1e-7


def test_null_space_at_a_singular_configuration_is_still_in_the_kernel():
    q = np.zeros(10)  # the arm stretched straight up
    N = MM.null_space(q)
    assert np.abs(MM.jacobian(q) @ N).max() < 1e-12


@pytest.mark.parametrize("kind", KINDS)
def test_resolver_realises_the_twist_from_a_pose_or_a_task_vector(kind):
    r = mobman.WholeBodyResolver(kind, MM, null_space_gain=0.0, priority={"heading_gain": 0.0},
                                 qp={"manipulability_gain": 0.0, "heading_gain": 0.0})
    q = np.array([0.5, -0.3, 0.4, 0.2, 0.7, -0.1, 1.1, 0.3, -0.9, 0.2])
    T = MM.fk(q)
    twist = np.array([0.02, -0.01, 0.015, 0.01, -0.02, 0.01])
    eta = r.step(q, T, twist)
    assert eta.shape == (9,)
    tol = 1e-4 if kind == "qp" else 1e-10
    assert np.abs(MM.jacobian(q) @ eta - twist).max() < tol
    assert r.report["solved"] and r.report["rate_scale"] == 1.0 and not r.report["singular"]
    # The task vector (3.131) names the same pose.
    r2 = mobman.WholeBodyResolver(kind, MM, null_space_gain=0.0, priority={"heading_gain": 0.0},
                                  qp={"manipulability_gain": 0.0, "heading_gain": 0.0})
    assert np.abs(r2.step(q, MM.task_vector(q), twist) - eta).max() < 1e-6
    np.testing.assert_allclose(r.task_command(q, T, twist), twist, atol=1e-12)


def test_resolver_refuses_bad_kinds_options_and_inputs():
    with pytest.raises(ValueError, match="kind: must be one of"):
        mobman.WholeBodyResolver("newton", MM)
    with pytest.raises(ValueError, match="unknown key 'gain'"):
        mobman.WholeBodyResolver("pinv", MM, gain=1.0)
    with pytest.raises(ValueError, match="qp.damper_stop"):
        mobman.WholeBodyResolver("qp", MM, qp={"damper_stop": 1.0})
    with pytest.raises(ValueError, match="position_gain: must be >= 0"):
        mobman.WholeBodyResolver("dls", MM, position_gain=-1.0)
    with pytest.raises(ValueError, match="obstacle_circles"):
        mobman.WholeBodyResolver("pg", MM, objective={"obstacle_circles": [1.0, 2.0]})
    r = mobman.WholeBodyResolver("pinv", MM)
    q = np.zeros(10)
    with pytest.raises(ValueError, match="q"):
        r.step(np.zeros(9), MM.fk(q), np.zeros(6))
    with pytest.raises(ValueError, match="q"):
        r.step(np.full(10, np.nan), MM.fk(q), np.zeros(6))
    with pytest.raises(ValueError, match="xi_d"):
        r.step(q, np.eye(3), np.zeros(6))
    bad = MM.fk(q)
    bad[0, 1] = 0.5
    with pytest.raises(ValueError, match="xi_d: the rotation block"):
        r.step(q, bad, np.zeros(6))
    with pytest.raises(ValueError, match="xi_d_dot"):
        r.step(q, MM.fk(q), np.zeros(5))


@pytest.mark.parametrize("t", [0.0, 0.01, 0.05, 0.1, 0.2, 0.5])
def test_dls_damps_by_its_law_only_below_the_threshold(t):
    """dls (Maciejewski and Klein 1988): eta = J_n^T (J_n J_n^T + lambda^2 I)^-1 nu with
    lambda^2 = (1 - (s / eps)^2) lambda_max^2 for s = sigma_min(J_n) below eps, 0 above; against numpy's
    SVD and solve, along a line from the singular q_a = 0 (the arm straight up) out of the threshold."""
    eps, lambda_max = 0.02, 0.05
    r = mobman.WholeBodyResolver("dls", MM, null_space_gain=0.0, singular_threshold=eps, max_damping=lambda_max)
    q = np.r_[0.5, -0.2, 0.3, t * np.array([0.7, -0.5, 0.3, 0.9, -0.4, 0.8, 0.2])]
    twist = np.array([0.01, 0.02, -0.01, 0.02, 0.01, 0.03])
    eta = r.step(q, MM.fk(q), twist)
    J = MM.jacobian(q)
    s = np.linalg.svd(J, compute_uv=False)[-1]
    lambda2 = (1.0 - (s / eps) ** 2) * lambda_max ** 2 if s < eps else 0.0
    assert r.report["rate_scale"] == 1.0  # nothing scaled: eta is the law's
    assert r.report["damping"] == pytest.approx(np.sqrt(lambda2), abs=1e-12)
    np.testing.assert_allclose(eta, J.T @ np.linalg.solve(J @ J.T + lambda2 * np.eye(6), twist), atol=1e-9)


@pytest.mark.parametrize("kind", KINDS)
def test_singular_and_unreachable_targets_give_finite_rates_within_the_limits(kind):
    r = mobman.WholeBodyResolver(kind, MM)
    q = np.zeros(10)
    far = MM.fk(q)
    far[2, 3] += 5.0
    eta = r.step(q, far, np.array([3.0, -2.0, 1.0, 2.0, 0.5, -1.0]))
    assert np.isfinite(eta).all()
    assert r.report["singular"]
    plant = mobman.plants.WholeBodyKinematicPlant(MM)
    np.testing.assert_allclose(plant.applied(q, eta), eta, atol=1e-7)  # nothing for the drive to clamp


# ---- the scenario: the experiment without figures for every resolver, one full run with figures

def _options(**changes):
    cfg = load(whole_body.DEFAULTS)
    merge(cfg, changes)
    return whole_body.options_of(cfg)


@pytest.fixture(scope="module")
def helix_runs():
    out = {}
    for kind in KINDS:
        reach, log, wall = whole_body.simulate(MM, _options(resolver_kind=kind))
        assert reach["feasible"], reach["summary"]
        out[kind] = whole_body.metrics_of(log, MM, 2.0), log
    return out


@pytest.mark.parametrize("kind", KINDS)
def test_every_resolver_tracks_the_helix_while_the_base_carries_it(helix_runs, kind):
    m, log = helix_runs[kind]
    assert m["sim_time_s"] == pytest.approx(40.0)
    assert m["max_position_error_m"] < 5e-3, m
    assert m["max_orientation_error_rad"] < 1e-2, m
    # 8 m of task along y with an arm of 1.3 m: the base went most of the way.
    assert m["base_path_length_m"] > 6.0
    assert m["min_joint_limit_margin_rad"] > 0.0


def test_qp_keeps_every_limit_and_the_others_are_scaled_into_them(helix_runs):
    m, log = helix_runs["qp"]
    assert m["qp_unsolved_steps"] == 0
    assert m["max_wheel_speed_ratio"] <= 1.0 + 1e-6
    assert np.all(np.abs(log["eta_d"][:, 2:]) <= MM.arm.velocity_limits + 1e-6)
    for kind in KINDS:
        m, log = helix_runs[kind]
        # The plant applied what was commanded: no limit had to act.
        np.testing.assert_allclose(log["eta"], log["eta_d"], atol=1e-6)


def test_the_step_time_is_measured(helix_runs):
    for kind, (m, _) in helix_runs.items():
        assert 0 < m["control_step_ns_p50"] <= m["control_step_ns_p99"], kind


def test_corner_turns_the_base_with_the_path():
    reach, log, _ = whole_body.simulate(MM, _options(resolver_kind="qp", task={"kind": "corner"}))
    m = whole_body.metrics_of(log, MM, 2.0)
    assert m["max_position_error_m"] < 5e-3
    assert m["base_heading_change_rad"] == pytest.approx(np.pi / 2, abs=0.3)


def test_literal_3_59_is_out_of_reach_and_not_simulated():
    reach = whole_body.literal_3_59_reach(MM, load(whole_body.DEFAULTS))
    assert reach["feasible"] is False
    assert reach["task_highest_m"] == pytest.approx(3.0)
    assert reach["reach_highest_m"] < 2.0
    assert "out of reach" in reach["summary"]


def test_scenario_writes_metrics_figures_and_the_comparison(tmp_path):
    cfg = tmp_path / "short.toml"
    cfg.write_text("duration = 6.0\n")
    result = scenarios.run("whole-body", config=cfg, out=tmp_path, mode="pinv")
    m = json.loads((tmp_path / "whole-body-pinv" / "metrics.json").read_text())
    for key in ["feasible", "max_position_error_m", "rms_position_error_m", "max_orientation_error_rad",
                "min_manipulability", "min_joint_limit_margin_rad", "max_wheel_speed_ratio",
                "base_path_length_m", "control_step_ns_p50", "control_step_ns_p99", "wall_time_s"]:
        assert key in m, key
    assert m["literal_3_59_feasible"] is False and "out of reach" in m["literal_3_59_reason"]
    assert set(m["comparison"]) == set(KINDS)
    for line, kind in zip(result.table.splitlines()[2:], m["comparison"]):
        assert line.startswith(kind)
    names = sorted(p.name for p in (tmp_path / "whole-body-pinv").iterdir())
    assert names == ["comparison.txt", "metrics.json", "replay.html", "whole_body.gif", "whole_body_comparison.png",
                     "whole_body_joints.png", "whole_body_path.png", "whole_body_top_view.png"]
    from PIL import Image
    with Image.open(tmp_path / "whole-body-pinv" / "whole_body.gif") as gif:
        assert gif.n_frames == 6  # one per simulated second of the 6 s run


def test_bad_configuration_is_refused_with_the_key(tmp_path):
    cfg = tmp_path / "bad.toml"
    cfg.write_text("[resolver.qp]\ndamper_gain = -1.0\n")
    with pytest.raises(ValueError, match="resolver.qp.damper_gain: must be > 0"):
        scenarios.run("whole-body", config=cfg, out=tmp_path, mode="qp")
    cfg.write_text("[task.helix]\nangular_frequency = -1.0\n")
    with pytest.raises(ValueError, match="task.helix.angular_frequency"):
        scenarios.run("whole-body", config=cfg, out=tmp_path, mode="pinv")

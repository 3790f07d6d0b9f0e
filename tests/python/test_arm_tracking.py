"""mobman run arm-tracking: computed-torque tracking of the LWA3 (seed
§3.2.7-3.2.8), acceptance: exact model below 1e-6 m after the transient,
10 % mass mismatch bounded, PD + gravity worse, the literal (3.59) infeasible
with the reason, bad configurations refused naming the key."""
import json
import tomllib
from importlib import resources
from pathlib import Path

import numpy as np
import pytest

from mobman import _core, config, scenarios
from mobman.arm import Arm
from mobman.scenarios import arm_tracking

SHORT = "duration = 8.0\n"  # two seconds of transient, six of tracking: keeps the test fast


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    out = tmp_path_factory.mktemp("arm")
    cfg = out / "short.toml"
    cfg.write_text(SHORT)
    return {mode: (scenarios.run("arm-tracking", config=cfg, out=out, mode=mode), out / f"arm-tracking-{mode}")
            for mode in config.modes(arm_tracking.DEFAULTS)}


def test_metrics_file_has_the_required_keys(runs):
    result, out = runs["computed-torque"]
    m = json.loads((out / "metrics.json").read_text())
    for key in ["feasible", "violations", "rms_joint_error_rad", "max_ee_position_error_m",
                "rms_ee_position_error_m", "max_torque_ratio", "sim_time_s", "wall_time_s"]:
        assert key in m, key
    assert len(m["rms_joint_error_rad"]) == 7 and len(m["max_torque_ratio"]) == 7
    assert m["feasible"] is True and m["violations"] == []
    assert m["sim_time_s"] == pytest.approx(8.0)
    assert max(m["max_torque_ratio"]) < 1.0
    assert m["rms_joint_error_rad"] == result.metrics["rms_joint_error_rad"]  # the file holds the run's numbers
    # RMS <= max (the same samples), and the flange's RMS within its maximum
    assert all(0 < r <= x for r, x in zip(m["rms_joint_error_rad"], m["max_joint_error_rad"]))
    assert 0 < m["rms_ee_position_error_m"] <= m["max_ee_position_error_m"]
    figures = [Path(f) for f in result.figures]
    assert [f.name for f in figures] == ["arm_ee_path.png", "arm_joint_angles.png", "arm_joint_errors.png",
                                         "arm_torques.png"]
    for f in figures:
        assert f.parent == out and f.stat().st_size > 10_000, f


def test_exact_model_tracks_below_one_micrometre(tmp_path):
    # The rigid arm (no joint friction) at 1 kHz: below 1e-6 m after the transient.
    cfg = tmp_path / "rigid.toml"
    cfg.write_text(SHORT + "[plant]\nfriction_scale = 0.0\n")
    m = scenarios.run("arm-tracking", config=cfg, out=tmp_path).metrics
    assert m["initial_ee_position_error_m"] > 1e-2  # the transient is real
    assert m["max_ee_position_error_m"] < 1e-6


def test_with_friction_the_held_torque_leaves_micrometres(runs):
    # The Coulomb friction's steep slope near qd = 0 cannot be cancelled by a torque
    # held for 1 ms: tens of micrometres at most, reported.
    m = runs["computed-torque"][0].metrics
    assert 1e-6 < m["max_ee_position_error_m"] < 5e-5


def test_mass_mismatch_is_bounded_and_pd_gravity_is_worse(runs):
    exact = runs["computed-torque"][0].metrics["max_ee_position_error_m"]
    mis = runs["mismatch"][0].metrics
    pd = runs["pd-gravity"][0].metrics["max_ee_position_error_m"]
    assert mis["mass_scale"] == 0.9
    assert 10 * exact < mis["max_ee_position_error_m"] < 0.05
    assert pd > 10 * exact


def test_literal_3_59_is_reported_infeasible_with_the_reason(runs):
    m = runs["computed-torque"][0].metrics
    assert m["literal_3_59_feasible"] is False
    assert "out of the arm's reach" in m["literal_3_59_reason"]
    assert m["literal_3_59_violations"][0]["kind"] == "reach"
    assert m["literal_3_59_violations"][0]["time_s"] == 0.0
    assert m["literal_3_59_max_out_of_reach_m"] > 1.0
    assert m["literal_3_59_flange_speed_m_s"] == pytest.approx(np.sqrt(2.0), rel=1e-6)  # |(cos t, 1, -sin t)|
    assert m["flange_speed_max_m_s"] < 0.05


def test_the_literal_path_as_the_trajectory_is_not_simulated(tmp_path):
    cfg = tmp_path / "literal.toml"
    cfg.write_text("duration = 2.0\nsettle_time = 1.0\n[trajectory]\ncentre = [1.0, 0.0, 2.0]\nvelocity = [0.0, 1.0, 0.0]\n"
                   "amplitude = [1.0, 0.0, 1.0]\nangular_frequency = 1.0\n")
    r = scenarios.run("arm-tracking", config=cfg, out=tmp_path)
    assert r.metrics["feasible"] is False and r.metrics["status"] == "not_simulated"
    assert r.metrics["violations"][0]["kind"] == "reach"
    assert "not simulated" in r.headline


def test_reference_is_consistent_with_fk_and_jacobian():
    arm = Arm.lwa3()
    d = tomllib.loads((resources.files("mobman") / "data" / "arm_tracking.toml").read_text())
    options = arm_tracking.options_of(config.load(arm_tracking.DEFAULTS)).replace(duration=0.5)
    report, run = _core.experiments.run_arm_tracking(arm, options)
    assert report["complete"] and run.status == "ok" and run.steps_done == 500
    log = run.log
    T = arm.fk(log["q_d"])
    assert np.abs(T[:, :3, 3] - log["ee_desired"]).max() < 1e-9
    J = arm.jacobian(log["q_d"])
    v = np.einsum("kij,kj->ki", J, log["qd_d"])
    assert np.abs(v[:, 3:]).max() < 1e-9  # constant orientation
    dq = np.gradient(log["q_d"], log["t"], axis=0)[1:-1]
    assert np.abs(dq - log["qd_d"][1:-1]).max() < 1e-6


@pytest.mark.parametrize("toml, key", [
    ("bogus = 1\n", "bogus"),
    ("[controller]\ngain = 3\n", "controller.gain"),
    ("[controller]\nnatural_frequency = [-1.0, 10.0, 10.0, 10.0, 10.0, 10.0, 10.0]\n", "controller.natural_frequency"),
    ("[controller]\ndamping = 'x'\n", "controller.damping"),
    ("[controller]\nkind = 'pid'\n", "controller.kind"),
    ("[model]\nmass_scale = -0.5\n", "model.mass_scale"),
    ("[trajectory]\ncentre = [1.0, 2.0]\n", "trajectory.centre"),
    ("dt = -0.001\n", "^dt: must be > 0"),
    ("[plant]\nfriction_smoothing_velocity = 0.0\n", "plant.friction_smoothing_velocity"),
    ("integrator = 'euler'\n", "^integrator: expected one of 'rk4', 'semi_implicit_euler'"),
])
def test_bad_configs_are_refused_naming_the_key(tmp_path, toml, key):
    cfg = tmp_path / "bad.toml"
    cfg.write_text(toml)
    with pytest.raises(ValueError, match=key if key.startswith("^") else key.replace(".", r"\.")):
        scenarios.run("arm-tracking", config=cfg, out=tmp_path)


@pytest.mark.parametrize("extra, lo, hi", [
    # semi-implicit Euler at 1 kHz: first order, still tracks to tens of micrometres
    ("integrator = 'semi_implicit_euler'\n", 1e-7, 1e-3),
    # 1e-4 rad of position noise: the error grows to the noise level times the lever arm
    ("[noise]\nposition_std = [1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4]\n", 1e-5, 5e-3),
    # a constant torque the controller does not know on the shoulder joints: e = M^-1 T_d / K_P
    # (a few mm; the light wrist joints, M ~ 1e-3 kg m^2, would give tens of cm per N m)
    ("[plant]\ndisturbance_bias = [2.1, 2.1, 0.0, 0.0, 0.0, 0.0, 0.0]\n", 1e-4, 5e-2),
])
def test_integrator_noise_and_disturbance_options(tmp_path, extra, lo, hi):
    cfg = tmp_path / "opt.toml"
    cfg.write_text("duration = 4.0\n" + extra)
    m = scenarios.run("arm-tracking", config=cfg, out=tmp_path).metrics
    assert m["status"] == "ok"
    assert lo < m["max_ee_position_error_m"] < hi


def test_torques_saturate_at_the_peak_limits(tmp_path):
    # A 1 rad initial error on joint 7 demands far more than its 9.6 N m peak.
    cfg = tmp_path / "sat.toml"
    cfg.write_text("duration = 3.0\ninitial_error = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]\n"
                   "[controller]\nnatural_frequency = [10.0, 10.0, 10.0, 10.0, 10.0, 10.0, 200.0]\n")
    r = scenarios.run("arm-tracking", config=cfg, out=tmp_path)
    m = r.metrics
    assert m["max_demand_ratio"][6] > 1.0
    assert m["max_torque_ratio"][6] == pytest.approx(1.0)
    assert m["saturated_fraction"] > 0.0

"""mobman run mrac: the seed's adaptive controller (chapters 4-5), acceptance."""
import json
import os

import numpy as np
import pytest

from mobman import _core, cli, config, scenarios
from mobman.scenarios import mrac


def _refusal(tmp_path, capsys, toml: str, *mode: str) -> str:
    """What `mobman run mrac [--mode ...]` prints on a config file holding `toml`, which it must refuse (exit 2)."""
    cfg = tmp_path / "c.toml"
    cfg.write_text(toml)
    assert cli.main(["run", "mrac", *mode, "--config", str(cfg), "--out", str(tmp_path)]) == 2
    return capsys.readouterr().err


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    out = tmp_path_factory.mktemp("mrac")
    return {mode: scenarios.run("mrac", out=out, mode=mode).metrics for mode in ["seed", "seed-exact", "seed-payload"]}


def test_seed_mode_meets_the_acceptance(runs):
    m = runs["seed"]
    assert m["m_true"] == 150.0 and m["I_true"] == 4.25
    assert m["t_converge_1pct_m_s"] < 20.0 and m["t_converge_1pct_I_s"] < 20.0
    assert m["m_error_pct"] < 1.0 and m["I_error_pct"] < 1.0
    assert m["step_settling_time_s"] < 2.0 and m["step_overshoot_pct"] < 5.0
    # r = x_d: the closed loop lags a ramp by 2 zeta / wn * v.
    assert m["final_tracking_error"]["x"] == pytest.approx(-2 * 0.707 / 10 * 0.1, abs=1e-4)


def test_headline_numbers(runs):
    """The scenario's figures, to how well they are known: times on the loop's
    1 ms grid to two samples (a 1 % band crossed by a slowly converging
    estimate), the step against the reference model's closed forms, the
    estimates to their converged 1e-9, RMS values of a deterministic run to 1e-4."""
    wm = _core.control.ReferenceModel(10.0, 0.707)
    for mode in ("seed", "seed-exact", "seed-payload"):
        m = runs[mode]
        assert m["step_settling_time_s"] == pytest.approx(wm.settling_time(), abs=2e-3), mode
        assert m["step_overshoot_pct"] == pytest.approx(wm.overshoot_pct, abs=1e-3), mode
        assert m["m_hat_final"] == pytest.approx(m["m_true"], rel=1e-9), mode
        assert m["I_hat_final"] == pytest.approx(m["I_true"], rel=1e-9), mode
    seed, payload = runs["seed"], runs["seed-payload"]
    assert seed["t_converge_1pct_m_s"] == pytest.approx(0.228, abs=2e-3)
    assert seed["t_converge_1pct_I_s"] == pytest.approx(0.027, abs=2e-3)
    # With the payload on board from 30 s, the estimates stay in their band only
    # from after it: 30 s plus the re-convergence (not their first entry, ~0.2 s).
    assert payload["payload_time_s"] == 30.0
    assert payload["t_converge_1pct_m_s"] == pytest.approx(35.353, abs=2e-3)
    assert payload["t_converge_1pct_I_s"] == pytest.approx(34.901, abs=2e-3)
    assert payload["t_reconverge_1pct_m_s"] == pytest.approx(payload["t_converge_1pct_m_s"] - 30.0, abs=1e-9)
    assert payload["t_reconverge_1pct_I_s"] == pytest.approx(payload["t_converge_1pct_I_s"] - 30.0, abs=1e-9)
    rms = seed["rms_tracking_error"]
    assert [rms["x"], rms["y"], rms["theta"]] == pytest.approx([0.0141263, 0.00975372, 0.0334924], rel=1e-4)
    assert runs["seed-exact"]["rms_tracking_error"]["x"] == pytest.approx(1.87872e-4, rel=1e-4)


def test_prefilter_gives_exact_tracking(runs):
    assert max(abs(e) for e in runs["seed-exact"]["final_tracking_error"].values()) < 1e-9


def test_payload_estimates_reconverge(runs):
    m = runs["seed-payload"]
    assert m["m_true"] == 190.0
    assert m["m_error_pct"] < 0.1 and m["I_error_pct"] < 0.1
    assert m["t_reconverge_1pct_m_s"] < 15.0 and m["t_reconverge_1pct_I_s"] < 15.0
    # The seed's average of an unexcited x estimate and the y estimate stalls half-way.
    assert m["m_hat_final_seed_average"] == pytest.approx(170.0, abs=1.0)


def test_true_parameters_give_the_reference_model():
    cfg = config.load(mrac.DEFAULTS)
    step = _core.experiments.StepOptions(size=1.0, duration=5.0)
    log = mrac.logged(_core.experiments.planar_step_response(
        mrac.planar_plant(cfg, False), mrac.planar_controller(cfg, cfg["controller"]), 150.0, 4.25, step, 1e-3))
    wm = _core.control.ReferenceModel(10.0, 0.707)
    np.testing.assert_allclose(log["pose"][:, 0], wm.step_response(log["t"]), atol=1e-6)


def test_metrics_file_and_figures(tmp_path):
    assert cli.main(["run", "mrac", "--mode", "seed", "--out", str(tmp_path)]) == 0
    d = tmp_path / "mrac-seed"
    m = json.loads((d / "metrics.json").read_text())
    for key in ["m_true", "m_hat_final", "I_true", "I_hat_final", "m_error_pct", "I_error_pct",
                "t_converge_1pct_m_s", "t_converge_1pct_I_s", "rms_tracking_error", "step_settling_time_s",
                "step_overshoot_pct", "wall_time_s"]:
        assert key in m
    # the file holds the run's figures (test_headline_numbers)
    assert m["m_true"] == 150.0 and m["t_converge_1pct_m_s"] == pytest.approx(0.228, abs=2e-3)
    assert m["m_hat_final"] == pytest.approx(150.0, rel=1e-9) and m["wall_time_s"] > 0
    for fig in ["mrac_trajectory", "mrac_states", "mrac_errors", "mrac_parameters", "mrac_step"]:
        assert (d / f"{fig}.png").stat().st_size > 10_000


@pytest.mark.parametrize("toml, match", [
    ("[controller]\nmass_estimation = 'median'\n", "mass_estimation: expected"),
    ("[controller]\nzeta = 'high'\n", "'controller.zeta' must be float"),
    ("[mass_estimator]\ngamma = -1.0\n", "gamma"),
    ("[mass_estimator]\ninitial = 300.0\n", "mass_estimator.initial: entry 0 must lie in [lower, upper]"),
    ("[plant]\nmass = 0.0\n", "plant.mass: must be > 0, got 0"),
    ("[simulation]\nduration = 0.0\n", "simulation.duration"),
    ("[simulaton]\nduration = 1.0\n", "unknown key 'simulaton'"),
])
def test_bad_configs_are_refused_with_the_key(tmp_path, capsys, toml, match):
    assert match in _refusal(tmp_path, capsys, toml)


def test_unknown_mode_is_refused(tmp_path, capsys):
    assert cli.main(["run", "mrac", "--mode", "bogus", "--out", str(tmp_path)]) == 2
    assert "--mode must be one of" in capsys.readouterr().err


# ---- design "consistent" (docs/mrac.md) ---------------------------------------------------------------

@pytest.fixture(scope="module")
def consistent_runs(tmp_path_factory):
    out = tmp_path_factory.mktemp("mrac-consistent")
    return {mode: scenarios.run("mrac", out=out, mode=mode) for mode in ["consistent", "consistent-payload"]}


def test_consistent_mode_converges(consistent_runs):
    m = consistent_runs["consistent"].metrics
    assert m["m_true"] == 150.0 and m["I_true"] == 4.25 and m["J_true"] == 4.25  # x_ICR = 0: J = I
    # m is excited by the rolling resistance and the accelerations: to 1 % within 10 s.
    assert m["t_converge_1pct_m_s"] < 10.0 and m["m_error_pct"] < 0.1
    # J hardly: after the start-up the sine's omega_dot excites it with an adaptation time constant
    # of ~900 s, so J_hat stays where the start-up left it (docs/mrac.md; the slalom modes identify it).
    assert m["excitation"]["time_constant_J_s"] > 100.0 and m["I_error_pct"] < 20.0
    # With the constrained model's friction (v_y = -x_ICR omega) the start-up's skid leaves another value.
    assert m["measured_lateral_velocity"] and abs(m["constraint_model"]["J_hat_final"] - m["J_hat_final"]) > 0.05
    # The tracking converges: final pose error below 1 mm / 1 mrad.
    assert max(abs(e) for e in m["final_tracking_error"].values()) < 1e-3
    # Step of v with the estimates: the first-order model's 0.4 s, no overshoot.
    assert m["step_settling_time_s"] == pytest.approx(0.4, abs=0.03) and m["step_overshoot_pct"] < 1.0
    # Straight line: m still identified (rolling resistance), J frozen where the start-up left it.
    line = m["straight_line"]
    assert line["m_error_pct"] < 0.1 and line["J_hat_change_after_10s_pct"] < 0.1
    # Saturation study: the current limit is reached during the start-up, m recovers.
    study = m["saturation_study"]["freeze"]
    assert study["saturation_fraction_first_1s"] > 0.1 and abs(study["m_hat_final"] - 150.0) < 1.5


def test_consistent_payload_reconverges(consistent_runs):
    m = consistent_runs["consistent-payload"].metrics
    assert m["m_true"] == 190.0 and m["I_true"] == pytest.approx(5.383)
    assert m["t_reconverge_1pct_m_s"] < 10.0 and m["m_error_pct"] < 0.1
    assert m["I_error_pct"] < 20.0
    assert max(m["rms_tracking_error_after_payload_10s"].values()) < 0.01


@pytest.fixture(scope="module")
def slalom_runs(tmp_path_factory):
    out = tmp_path_factory.mktemp("mrac-slalom")
    return {mode: scenarios.run("mrac", out=out, mode=mode)
            for mode in ["consistent-slalom", "consistent-slalom-payload"]}


def test_slalom_identifies_J(slalom_runs):
    m = slalom_runs["consistent-slalom"].metrics
    # Persistent yaw excitation (adaptation time constant < 1 s against the sine's ~900 s), within the drive limits.
    assert m["excitation"]["time_constant_J_s"] < 1.0 and m["saturation_fraction"] < 0.01
    # J_hat to 2 % within 10 s and to 1 % at the end (measured -0.55 %), m to 0.1 %.
    assert m["I_error_pct"] < 1.0 and m["t_converge_2pct_I_s"] < 10.0 and m["m_error_pct"] < 0.1
    # The estimator's own model (constrained plant) gives the same: the residual is the 1 kHz sampling.
    assert m["constrained_plant"]["J_error_pct"] < 1.5
    # The position is tracked to a few cm (the lateral skid, up to 0.6 m/s in the start-up, is outside the
    # kinematic law's model; the heading then differs from the path's by the side-slip angle).
    assert m["rms_tracking_error"]["x"] < 0.05 and m["rms_tracking_error"]["y"] < 0.05


def test_slalom_payload_reconverges_and_the_skid_model_matters(slalom_runs):
    m = slalom_runs["consistent-slalom-payload"].metrics
    assert m["J_true"] == pytest.approx(5.383) and m["m_true"] == 190.0
    assert m["t_reconverge_2pct_I_s"] < 15.0 and m["I_error_pct"] < 1.0 and m["t_reconverge_1pct_m_s"] < 10.0
    # Without the measured lateral velocity the skid's moment error biases J_hat (measured +41 %).
    assert m["constraint_model"]["J_error_pct"] > 10.0
    assert m["saturation_fraction"] < 0.01


def test_slalom_modes_are_in_the_demo():
    assert {"consistent-slalom", "consistent-slalom-payload"} <= set(config.modes(mrac.DEFAULTS))


def test_consistent_metrics_and_figures(consistent_runs):
    r = consistent_runs["consistent"]
    for key in ["m_true", "m_hat_final", "I_true", "I_hat_final", "J_true", "J_hat_final", "m_error_pct",
                "I_error_pct", "t_converge_1pct_m_s", "t_converge_1pct_I_s", "rms_tracking_error",
                "step_settling_time_s", "step_overshoot_pct", "wall_time_s", "saturation_fraction"]:
        assert key in r.metrics
    assert set(r.metrics["rms_tracking_error"]) == {"x", "y", "theta"}
    for f in r.figures:
        assert os.path.getsize(f) > 10_000


def test_consistent_true_parameters_give_the_reference_model():
    cfg = config.load(mrac.DEFAULTS)
    c = cfg["consistent"]
    from mobman.base import SkidSteer
    v = SkidSteer.rmp400().with_params(mass=150.0, yaw_inertia=4.25)
    step = _core.experiments.StepOptions(size=0.5, duration=2.0)
    log = mrac.logged(_core.experiments.base_mrac_step_response(v, v, mrac.velocity_mrac(cfg, c["estimator"]),
                                                                [150.0, 4.25], step, 1e-3))
    # On the free-body plant through the drive: a/(s+a) up to the current loop's lag
    # 1/w_c = 3.3 ms, which shifts the response by at most a / w_c * step = 0.016 m/s.
    a = -np.log(0.02) / c["controller"]["settling_time_v"]
    lag = a / c["controller"]["current_bandwidth"] * 0.5
    err = np.abs(log["body_velocity"][:, 0] - 0.5 * (1 - np.exp(-a * log["t"])))
    assert err.max() < lag
    assert err[log["t"] > 0.5].max() < 1e-3 * 0.5


@pytest.mark.parametrize("toml, match", [
    ("[consistent.controller]\nsettling_time_v = -1.0\n", "controller.settling_time_v"),
    ("[consistent.controller]\nbandwidth = 1.0\n", "unknown key 'consistent.controller.bandwidth'"),
    ("[consistent.estimator]\ninitial = [300.0, 5.0]\n", "consistent.estimator.initial: entry 0 must lie in [lower, upper]"),
    ("[consistent.estimator]\ngamma = [1.0, -1.0]\n", "consistent.estimator.gamma: entry 1 must be > 0"),
    ("[consistent.kinematic]\nk_x = 0.0\n", "k_x"),
    ("[consistent]\nduraton = 1.0\n", "unknown key 'consistent.duraton'"),
])
def test_consistent_bad_configs_are_refused_with_the_key(tmp_path, capsys, toml, match):
    assert match in _refusal(tmp_path, capsys, toml, "--mode", "consistent")

"""Identification of the base's m, I, friction coefficients and x_ICR (mobman.identification.base,
docs/identification.md, "The base"): against the free-body plant's true values, with and without sensor noise, the
model's rows against the plant's own dynamics, and the refusals."""
import copy

import numpy as np
import pytest

from mobman import config, plots
from mobman.base import SkidSteer
from mobman.identification import base as ib

NOISE_FREE = {"current_noise": 0.0, "gyro_noise": 0.0, "accelerometer_noise": 0.0, "pose_noise": [0.0, 0.0, 0.0],
              "encoder_counts": 10 ** 9}


def _defaults() -> dict:
    return config.defaults("identification.toml")["base"]


@pytest.fixture(scope="module")
def study():
    return ib.identify_base(_defaults())


@pytest.fixture(scope="module")
def noise_free():
    base = _defaults()
    base["sensors"].update(NOISE_FREE)
    return ib.identify_base(base)


def test_truth_is_the_mrac_plant(study):
    """The truth is the simulated vehicle (mrac.toml's [plant] on rmp400.toml), not anything the pipeline computes;
    x_ICR's is the plant's exact v_y against omega (it emerges from the friction: no parameter of the plant)."""
    t = study.metrics["truth"]
    assert (t["m"], t["I"], t["mu_longitudinal"], t["mu_lateral"]) == (150.0, 4.25, 0.05, 0.5)
    assert 0.10 < t["x_icr"] < 0.15  # the slalom's skid puts the ICR ~12 cm ahead of the CoM (nominal: 0)


def test_noisy_estimates_within_bounds(study):
    """With the sensors' noise (data/identification.toml), seed 1: measured m 0.04 %, I 0.85 %, mu 0.06 %,
    x_ICR 0.4 mm (the spread over seeds: test_intervals_over_noise_seeds)."""
    m = study.metrics
    assert m["m_error_pct"] < 1.0
    assert m["I_error_pct"] < 5.0
    assert m["mu_error_pct"] < 1.0
    assert m["x_icr_error_m"] < 2e-3
    # the intervals are those of the residual covariance: I's is wide (its regressor is J omega_dot ~ 1 N m against
    # a 170 N m friction moment)
    assert m["ci"]["I"] / m["truth"]["I"] < 0.12
    assert m["ci"]["m"] / m["truth"]["m"] < 0.01


def test_intervals_over_noise_seeds(study):
    """The same run read with 20 other noise seeds (the MRAC's loop sees the plant's exact state, so the run does
    not depend on the sensors' seed). Measured over 100 seeds: the truth inside the 95 % interval for 80 % (m),
    82 % (mu), 95 % (I), 100 % (x_ICR) of them (m's and mu's are optimistic: the residuals are correlated); I's
    error has a median of 2.6 %, a 95th percentile of 6.0 % and one outlier of 12.0 % (seed 218, among these);
    m's, mu's and x_ICR's at most 0.93 %, 0.95 % and 0.7 mm."""
    base = _defaults()
    s = ib.Settings.from_config(base)
    truth, vehicle = study.metrics["truth"], SkidSteer.rmp400()
    plant = vehicle.with_params(mass=truth["m"], yaw_inertia=truth["I"])
    inside = dict.fromkeys(truth, 0)
    errors = {k: [] for k in truth}
    for seed in range(200, 220):
        e = ib._identify(ib._measure(study.logs["identification"], plant, base["sensors"], seed), vehicle, s)
        for k in truth:
            inside[k] += abs(e.parameters[k] - truth[k]) <= e.ci[k]
            errors[k].append(abs(e.parameters[k] - truth[k]) / (abs(truth[k]) if k != "x_icr" else 1.0))
    # at least the 1 % binomial quantile of 20 draws at the rates measured over 100 seeds (80 %, 95 %, 100 %)
    assert min(inside["m"], inside["mu_longitudinal"], inside["mu_lateral"]) >= 11, inside
    assert inside["I"] >= 16 and inside["x_icr"] >= 19, inside
    assert np.median(errors["I"]) < 0.04 and max(errors["I"]) < 0.13
    assert max(errors["m"] + errors["mu_longitudinal"] + errors["mu_lateral"]) < 0.012
    assert max(errors["x_icr"]) < 1e-3


def test_noise_free_is_exact_to_the_filter(noise_free):
    """Without noise the model is the plant's (the rows are exact: test below); what is left is the zero-phase
    low-pass acting on the friction, which is nonlinear in the velocities (the smooth sign flips within 1 cm/s
    where omega changes sign), before the regression: measured m 0.01 %, I 0.4 %, mu 0.01 %, x_ICR 0.2 mm."""
    m = noise_free.metrics
    assert m["m_error_pct"] < 0.05
    assert m["I_error_pct"] < 1.0
    assert m["mu_error_pct"] < 0.05
    assert m["x_icr_error_m"] < 5e-4
    assert m["residual_rms"]["M_omega_N_m"] < 0.05  # against a friction moment of ~170 N m rms


def test_the_rows_are_the_plants_dynamics():
    """Y(eta, v_y, accelerations) theta = [F_v, M_omega] holds to rounding for the free-body plant's own
    accelerations (SkidSteer.free_body_derivative, 3.117) at random states, whatever constant x_ICR the rows use
    (J = I + m x_ICR^2): the reduced form (3.121) with the measured skid is exact."""
    rng = np.random.default_rng(4)
    truth = SkidSteer.rmp400().with_params(mass=150.0, yaw_inertia=4.25)
    p = truth.params
    n = 200
    v, v_y, w = rng.uniform(-1, 1, n), rng.uniform(-0.2, 0.2, n), rng.uniform(-1, 1, n)
    theta = rng.uniform(-np.pi, np.pi, n)
    current = rng.uniform(-30, 30, (n, 2))
    c, s = np.cos(theta), np.sin(theta)
    state = np.column_stack([np.zeros(n), np.zeros(n), theta, c * v - s * v_y, s * v + c * v_y, w, current])
    acc = truth.free_body_derivative(state, np.zeros(2))[:, 3:6]
    a_x, a_y = c * acc[:, 0] + s * acc[:, 1], -s * acc[:, 0] + c * acc[:, 1]  # body frame
    tau = 2 * p["gear_ratio"] * p["torque_constant"] * current  # (3.70)
    force = np.column_stack([tau.sum(1), p["half_track"] * (tau[:, 1] - tau[:, 0])]) / p["wheel_radius"]
    sig = ib.Signals(np.arange(n) * 1e-3, 1e-3, v, a_x + w * v_y, v_y, a_y - w * v, w, acc[:, 2], force)
    for x in (0.0, 0.12, -0.25):
        theta_x = np.array([150.0, 4.25 + 150.0 * x * x, 150.0 * 0.05, 150.0 * 0.5])
        np.testing.assert_allclose(ib.regressor(sig, x, truth) @ theta_x, force, rtol=1e-9, atol=1e-9)


def test_held_out_torques(study):
    """On the held-out run (another slalom, other noise) the identified model predicts the measured side torques
    within 1 % rms (measured 0.14 %), as well as the true parameters do (both see the same filtered motion)."""
    m = study.metrics
    for side in range(2):
        assert m["heldout_torque_rel_rms"][side] < 0.01
        assert m["heldout_torque_rel_rms"][side] < 1.5 * m["heldout_torque_rel_rms_truth"][side]


def test_mrac_comparison(study):
    """The MRAC's online estimates on the same run are those of `mobman run mrac --mode consistent-slalom`
    (docs/mrac.md: J_hat 4.226 / 4.25); it measures the plant's state exactly, the batch estimate noisy sensors."""
    m = study.metrics
    assert m["mrac_J_hat"] == pytest.approx(4.226, abs=1e-3)
    assert m["mrac_m_error_pct"] < 0.01 and m["mrac_I_error_pct"] < 1.0
    h = study.history
    last = h["t_end"] == h["t_end"].max()
    assert h["m"][last][0] == pytest.approx(m["estimates"]["m"], rel=1e-12)  # the last window is the whole run
    # the first 15 s do not identify I to 10 % (Unidentifiable: NaN); from 20 s on every window does
    assert np.isnan(h["I"][h["t_end"] <= 15.0]).all()
    after = h["t_end"] >= 20.0
    assert np.all(np.abs(h["m"][after] - 150.0) < 1.5) and np.all(np.abs(h["I"][after] - 4.25) < 0.45)


def test_straight_line_is_unidentifiable():
    """A straight line does not excite yaw: I and x_ICR are reported unidentifiable, never estimated."""
    for noise in ({}, NOISE_FREE):
        base = _defaults()
        base["sensors"].update(noise)
        base["runs"]["identification"]["reference"] = {"type": "line", "start": [0.0, 0.0], "heading": 0.0,
                                                       "speed": 0.2}
        base["mrac"]["initial_pose"] = [0.0, 0.0, 0.0]  # on the line: no start-up turn
        with pytest.raises(ib.Unidentifiable, match="min_rms_yaw_rate") as e:
            ib.identify_base(base)
        assert {"I", "x_icr"} <= set(e.value.parameters) and "m" not in e.value.parameters


def test_non_finite_measurement_names_the_sample(study):
    run = study.measured["held_out"]
    s = ib.Settings.from_config(_defaults())
    vehicle = SkidSteer.rmp400()
    for channel, column in (("current", (1234, 1)), ("yaw_rate", 1234), ("pose", (1234, 0))):
        args = {k: np.array(v, copy=True) for k, v in run.items()}
        args[channel][column] = np.nan
        with pytest.raises(ValueError, match=rf"^{channel}: sample 1234 \(t = 1\.234 s\) is not finite"):
            ib.identify(*(args[k] for k in ib._CHANNELS), vehicle, s)
    with pytest.raises(ValueError, match=r"^current: expected shape \(N, 2\) with N = 60000 samples"):
        ib.identify(*(run[k] if k != "current" else run[k][:, :1] for k in ib._CHANNELS), vehicle, s)
    with pytest.raises(TypeError, match="^yaw_rate: expected real numbers"):
        ib.identify(*(run[k] if k != "yaw_rate" else run[k] > 0 for k in ib._CHANNELS), vehicle, s)


@pytest.mark.parametrize("table, key, value, message", [
    ("sensors", "gyro_noise", -1.0, r"^base\.sensors\.gyro_noise: must be >= 0"),
    ("filter", "rate", 1.0, r"^base\.filter\.rate: must be >= 2 base\.filter\.regression_cutoff"),
    ("filter", "cutoff", 600.0, r"^base\.filter\.cutoff: must be < the Nyquist frequency 500 Hz"),
    ("identifiability", "confidence", 1.0, r"^base\.identifiability\.confidence: must be in"),
    ("mrac", "gamma", [-1.0, 1.0], r"^base\.mrac\.gamma"),
    ("history", "every", 0.0, r"^base\.history\.every: must be > 0"),
])
def test_config_errors_name_the_key(table, key, value, message):
    base = _defaults()
    base[table][key] = value
    with pytest.raises(ValueError, match=message):
        ib.identify_base(base)


def test_config_tables():
    base = _defaults()
    base["runs"]["held_out"]["reference"]["speed"] = -1.0
    with pytest.raises(ValueError, match=r"^base\.runs\.held_out\.reference\.speed: must be"):
        ib.identify_base(base)
    base = _defaults()
    del base["runs"]["held_out"]
    with pytest.raises(ValueError, match=r"^base\.runs\.held_out: missing"):
        ib.identify_base(base)
    base = _defaults()
    base["extra"] = {}
    with pytest.raises(ValueError, match=r"^base: unknown table 'extra'"):
        ib.identify_base(base)


def test_headline(study):
    assert study.headline() == ("base: m 0.04 %, I 0.85 %, mu 0.06 %, x_ICR 0.38 mm; held-out torque 0.16 % rms; "
                                "MRAC online m 0.00 %, I 0.55 %")


def test_figures(study, tmp_path):
    paths = plots.identification_base_figures(study, tmp_path)
    assert [p.rsplit("/", 1)[-1] for p in paths] == ["identification_base_heldout.png",
                                                      "identification_base_estimates.png",
                                                      "identification_base_history.png"]
    assert all((tmp_path / p.rsplit("/", 1)[-1]).stat().st_size > 10_000 for p in paths)
    with plots.disabled():
        assert plots.identification_base_figures(study, tmp_path / "none") == []


def test_the_scenario_runs_the_study(study, tmp_path):
    """`mobman run identification --mode base` writes the study's metrics (the issue's keys) and its figures."""
    import json

    from mobman import scenarios

    result = scenarios.run("identification", out=tmp_path, mode="base")
    written = json.loads((tmp_path / "identification-base" / "metrics.json").read_text())
    for key in ("m_error_pct", "I_error_pct", "mu_error_pct", "x_icr_error_m"):
        assert written[key] == pytest.approx(study.metrics[key], rel=1e-12), key
    assert written["mode"] == "base" and written["wall_time_s"] > 0
    assert result.headline == study.headline()
    assert sorted(p.rsplit("/", 1)[-1] for p in result.figures) == sorted(
        ["identification_base_heldout.png", "identification_base_estimates.png", "identification_base_history.png"])

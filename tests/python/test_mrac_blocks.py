"""Adaptive-control building blocks from Python: property tests."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import mobman


def test_seed_reference_model():
    wm = mobman.ReferenceModel(10.0, 0.707)
    assert wm.settling_time() < 2.0 and wm.overshoot_pct < 5.0
    t = np.linspace(0, 3, 301)
    y = wm.step_response(t)
    assert y.shape == t.shape and y[0] == 0.0 and abs(y[-1] - 1) < 1e-6


@settings(max_examples=50, deadline=None)
@given(st.floats(0.1, 20.0), st.floats(0.0, 60.0))
def test_from_specs_meets_the_specs(ts, po):
    wm = mobman.ReferenceModel.from_specs(ts, po)
    assert wm.settling_time() == pytest.approx(ts, rel=1e-8)
    assert wm.overshoot_pct == pytest.approx(po, abs=1e-8)


def test_seed_gains_errata_2():
    g = mobman.MrcGains.matching(mobman.ReferenceModel(10, 0.707), 1.0, 150.0)
    assert (g.theta1, g.theta2 / 150, g.theta3 / 150, g.c0 / 150) == pytest.approx((-14.14, 14.14, -114.14, 100))


@settings(max_examples=40, deadline=None)
@given(st.integers(1, 4), st.integers(0, 2**31 - 1), st.booleans())
def test_projection_never_leaves_the_set(n, seed, ball):
    rng = np.random.default_rng(seed)
    lower = rng.uniform(-5, 0, n)
    upper = lower + rng.uniform(0.1, 5, n)
    initial = (lower + upper) / 2
    kw = dict(ball_center=initial, ball_radius=float(np.min(upper - lower) / 3)) if ball else {}
    est = mobman.GradientEstimator(rng.uniform(1, 1e3, n), initial, lower, upper, **kw)
    for _ in range(300):
        est.update(float(rng.normal(0, 1e3)), rng.normal(0, 100, n), 0.05)
        assert est.contains(est.estimate)


@settings(max_examples=20, deadline=None)
@given(st.integers(1, 3), st.integers(0, 2**31 - 1))
def test_unbiased_on_persistently_exciting_data(n, seed):
    rng = np.random.default_rng(seed)
    truth = rng.uniform(-2, 2, n)
    est = mobman.GradientEstimator(np.full(n, 20.0), np.zeros(n), np.full(n, -3.0), np.full(n, 3.0))
    # Frequencies at least 0.8 rad/s apart: persistently exciting of order n.
    freqs = 0.7 + 1.1 * np.arange(n) + rng.uniform(0.0, 0.3, n)
    dt = 1e-3
    for k in range(100000):
        phi = np.sin(freqs * k * dt + np.arange(n))
        est.update(float(truth @ phi), phi, dt)
    np.testing.assert_allclose(est.estimate, truth, atol=1e-4)


@pytest.mark.parametrize("kw, match", [
    (dict(gamma=[0.0], initial=[1.0]), r"estimator\.gamma: entry 0 must be > 0"),
    (dict(gamma=[1.0], initial=[5.0], lower=[0.0], upper=[2.0]),
     r"estimator\.initial: entry 0 must lie in \[lower, upper\], got 5"),
    (dict(gamma=[1.0], initial=[np.nan]), "finite"),
    (dict(gamma=[1.0], initial=[1.0], sigma=-1.0), "sigma"),
])
def test_bad_estimator_options(kw, match):
    with pytest.raises(ValueError, match=match):
        mobman.GradientEstimator(**kw)


# ---- parameters refused outside their domain, under their own name (issue 15) ----------------------------------

# A non-finite number is refused at the array boundary under the Python argument's name, before the domain check.
@pytest.mark.parametrize("lam, match", [(-1.0, r"^lambda: must be > 0, got "), (0.0, r"^lambda: must be > 0, got "),
                                        (np.nan, r"^lambda_: values must be finite"),
                                        (np.inf, r"^lambda_: values must be finite")])
def test_matching_gains_need_a_stable_pole(lam, match):
    with pytest.raises(ValueError, match=match):
        mobman.MrcGains.matching(mobman.ReferenceModel(10, 0.707), lam, 150.0)


@pytest.mark.parametrize("m, match", [(-150.0, r"^m: must be > 0, got "), (0.0, r"^m: must be > 0, got "),
                                      (np.nan, r"^m: values must be finite"), (np.inf, r"^m: values must be finite")])
def test_matching_gains_need_a_positive_mass(m, match):
    with pytest.raises(ValueError, match=match):
        mobman.MrcGains.matching(mobman.ReferenceModel(10, 0.707), 1.0, m)


def test_contains_checks_the_length():
    est = mobman.GradientEstimator(np.full(2, 20.0), np.zeros(2), np.full(2, -3.0), np.full(2, 3.0))
    assert est.contains([0.0, 0.0]) and not est.contains([5.0, 0.0])
    for theta in ([0.0], [0.0, 0.0, 0.0], np.zeros(7)):
        with pytest.raises(ValueError, match=r"^theta: needs 2 entries \(the estimator's parameters\), got "):
            est.contains(theta)


def test_a_payload_event_is_during_the_run():
    from mobman import config, experiments, plants, references
    payload = dict(time=-5.0, mass=190.0, yaw_inertia=6.0)
    with pytest.raises(ValueError, match=r"^plant\.payload\.time: must be >= 0, got -5$"):
        plants.PlanarPlantOptions.from_dict(dict(mass=175.0, yaw_inertia=5.0, payload=payload), "plant")
    cfg = config.load("mrac.toml")
    from mobman.scenarios import mrac
    late = dict(cfg, payload=dict(cfg["payload"], time=cfg["simulation"]["duration"]))
    plant = mrac.planar_plant(late, True)
    with pytest.raises(ValueError, match=r"^plant\.payload\.time: must be < .* s, the end of the run"):
        experiments.run_planar_mrac(plant, mrac.planar_controller(cfg, cfg["controller"]),
                                    references.BaseTrajectory.from_dict(cfg["reference"]), mrac.planar_run(cfg))


def test_frozen_step_estimates_are_masses():
    from mobman import config, experiments
    cfg = config.load("mrac.toml")
    from mobman.scenarios import mrac
    args = (mrac.planar_plant(cfg, False), mrac.planar_controller(cfg, cfg["controller"]))
    step = experiments.StepOptions.from_dict(cfg["step"], "step")
    with pytest.raises(ValueError, match=r"^m_hat: must be > 0, got 0$"):
        experiments.planar_step_response(*args, 0.0, 5.0, step, 1e-3)
    with pytest.raises(ValueError, match=r"^m_hat: values must be finite"):
        experiments.planar_step_response(*args, np.inf, 5.0, step, 1e-3)
    with pytest.raises(ValueError, match=r"^I_hat: must be > 0, got -1$"):
        experiments.planar_step_response(*args, 175.0, -1.0, step, 1e-3)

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
    (dict(gamma=[1.0], initial=[5.0], lower=[0.0], upper=[2.0]), "initial: must lie inside"),
    (dict(gamma=[1.0], initial=[np.nan]), "finite"),
    (dict(gamma=[1.0], initial=[1.0], sigma=-1.0), "sigma"),
])
def test_bad_estimator_options(kw, match):
    with pytest.raises(ValueError, match=match):
        mobman.GradientEstimator(**kw)

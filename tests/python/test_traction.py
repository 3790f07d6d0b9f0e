"""Traction control (docs/traction.md): the TyreModel API, bad input, and the scenario's three cases."""
import json

import numpy as np
import pytest

import mobman
from mobman import config, experiments, plants
from mobman.scenarios import run, traction

TyreModel = mobman.TyreModel


def test_burckhardt_sets_peaks_are_published():
    # Kiencke & Nielsen 7.1 (Burckhardt 1993): peak mu and the slip at the peak.
    for road, mu, slip in [("dry_asphalt", 1.17, 0.17), ("wet_asphalt", 0.80, 0.13), ("snow", 0.19, 0.06)]:
        s_peak, mu_peak = TyreModel.burckhardt(road).peak()
        assert mu_peak == pytest.approx(mu, abs=0.005) and s_peak == pytest.approx(slip, abs=0.005), road
    assert TyreModel.burckhardt("ice").peak()[1] == pytest.approx(0.05, abs=1e-6)


def test_mu_and_forces_any_shape():
    t = TyreModel.magic_formula(17.16, 1.401, 1.2005, 0.0)
    s = np.linspace(-1, 1, 24).reshape(2, 3, 4)
    mu = t.mu(s)
    assert mu.shape == s.shape and np.allclose(mu, -t.mu(-s))
    assert np.max(np.abs(mu)) <= t.peak()[1] + 1e-12
    fx, fy = t.forces(s, 0.0, 3000.0)
    assert fx.shape == s.shape and np.all(fy == 0.0) and np.allclose(fx, 3000.0 * mu)
    fx, fy = t.forces(0.1, np.array([-0.2, 0.0, 0.2]), np.array([1000.0, 2000.0, 3000.0]))
    assert fy[0] == pytest.approx(-fy[2] / 3.0) and fy[1] == 0.0
    assert np.all(np.hypot(fx, fy) <= 1.2005 * np.array([1000.0, 2000.0, 3000.0]) + 1e-9)
    assert float(t.mu(0.0)) == 0.0 and np.shape(t.mu(0.3)) == ()
    with pytest.raises(ValueError, match="alpha"):
        t.forces(np.zeros(3), np.zeros(2), 1.0)


def test_unitire_bound_and_stiffness():
    t = TyreModel.unitire(0.9, 30.0, 18.0, 12.0, 0.3)
    kappa, alpha = np.meshgrid(np.linspace(-1, 1, 41), np.linspace(-1.4, 1.4, 29))
    for vs in (0.0, 10.0):
        fx, fy = t.forces(kappa, alpha, 1500.0, sliding_speed=vs)
        assert np.all(np.hypot(fx, fy) <= t.friction_bound(vs) * 1500.0 * (1 + 1e-12))
    h = 1e-7
    assert (t.mu(h) - t.mu(-h)) / (2 * h) == pytest.approx(t.stiffness(), rel=1e-5) == pytest.approx(18.0)


@pytest.mark.parametrize("make, key", [
    (lambda: TyreModel.unitire(0.0, 30.0, 18.0, 12.0, 0.3), "mu0"),
    (lambda: TyreModel.unitire(0.9, 30.0, -18.0, 12.0, 0.3), "kx"),
    (lambda: TyreModel.unitire(0.9, 30.0, 18.0, 12.0, 1.5), "ey"),
    (lambda: TyreModel.magic_formula(17.16, 1.401, -1.0, 0.0), "magic_formula.d"),
    (lambda: TyreModel.magic_formula(17.16, 1.401, 1.2, 1.2), "magic_formula.e"),
    (lambda: TyreModel.burckhardt("gravel"), "dry_asphalt"),
])
def test_bad_tyre_parameters_name_the_key(make, key):
    with pytest.raises(ValueError, match=key):
        make()


def _single_wheel_table(**changes):
    cfg = config.load(traction.DEFAULTS)
    table = traction._with_tyre(cfg["single_wheel"], "single_wheel")
    table["simulation"] = dict(table["simulation"], duration=0.5)
    for path, value in changes.items():
        node = table
        *head, last = path.split(".")
        for k in head:
            node[k] = dict(node[k])
            node = node[k]
        node[last] = value
    return table


@pytest.mark.parametrize("path, value, key", [
    ("plant.road.phase_scales", [1.0, -0.3, 0.2], "plant.road.phase_scales"),
    ("plant.wheel.wheel_inertia", 0.0, "plant.wheel.wheel_inertia"),
    ("plant.wheel.tyre.burckhardt.c1", -1.0, "plant.wheel.tyre.burckhardt.c1"),
])
def test_bad_plant_values_name_the_key(path, value, key):
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        experiments.run_single_wheel(experiments.SingleWheelOptions.from_dict(_single_wheel_table(**{path: value}),
                                                                               "single_wheel"))


def test_start_from_standstill_is_finite():
    # omega = v = 0 together at t = 0: the regularised slip is 0, never NaN.
    r = experiments.run_single_wheel(experiments.SingleWheelOptions.from_dict(_single_wheel_table(), "single_wheel"))
    assert r.status == "ok" and r.log["slip"][0] == 0.0 and np.all(np.isfinite(r.log["slip"]))


def test_road_set_needs_burckhardt():
    with pytest.raises(ValueError, match="tyre.road"):
        traction.tyre_table({"kind": "unitire", "road": "snow"}, "tyre")


def _metrics(tmp_path, mode):
    run("traction", out=tmp_path, mode=mode)
    return json.loads((tmp_path / f"traction-{mode}" / "metrics.json").read_text())["controllers"]


def test_single_wheel_adaptive_beats_the_baselines(tmp_path):
    m = _metrics(tmp_path, "single-wheel")
    worst = {k: max(v["speed_error_final"]) for k, v in m.items()}
    # The MRAC's speed error converges after each road change; the frozen law and the PI keep theirs.
    assert worst["mrac"] < 0.2 * worst["frozen"] and worst["mrac"] < 0.5 * worst["pi"]


def test_split_mu_adaptive_keeps_the_track(tmp_path):
    m = _metrics(tmp_path, "split-mu")
    dev = {k: v["max_lateral_deviation_m"] for k, v in m.items()}
    assert dev["mrac"] < 0.6 and dev["mrac"] < 0.9 * dev["pi"] and dev["none"] > 5.0
    # Without traction control the left wheels spin far longer.
    assert m["none"]["time_above_slip_limit_s"] > 2.0 * m["mrac"]["time_above_slip_limit_s"]


def test_mu_step_slip_tracking(tmp_path):
    # On dry road T_max = 500 N m cannot reach kappa_ref = 0.1 (that takes ~1500 N m); after the drop to
    # mu = 0.3 the slip is held near kappa_ref, without spinning.
    m = _metrics(tmp_path, "mu-step")["mrac"]
    assert m["slip_rmse_after_drop"] < 0.03 and m["peak_slip"] < 0.2

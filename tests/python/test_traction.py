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
    # The PVDC surfaces mu_x = 0.3 -> 0.15 -> 0.6: T_max = 500 N m holds kappa_ref = 0.1 on the first two
    # (~445 and ~223 N m), not on the third (~890 N m), where every controller sits at the limit alike.
    run("traction", out=tmp_path, mode="mu-step")
    d = json.loads((tmp_path / "traction-mu-step" / "metrics.json").read_text())
    assert d["reachable"] == [True, True, False]
    m = d["controllers"]
    third = [v["slip_rmse_per_phase"][2] for v in m.values()]
    assert max(third) - min(third) < 1e-3
    # Where it is reachable, the MRAC tracks its reference model far better than the baselines ...
    for phase in (0, 1):
        own = {k: v["speed_error_rms_per_phase"][phase] for k, v in m.items()}
        assert own["mrac"] < 0.5 * own["frozen"] and own["mrac"] < 0.2 * own["pi"], phase
    # ... and after the drop holds the slip near kappa_ref, better than the PI.
    after = {k: v["slip_rmse_per_phase"][1] for k, v in m.items()}
    assert after["mrac"] < 0.03 and after["mrac"] < 0.9 * after["pi"]


def _slip_sweep(road, dt=1e-3, duration=8.0, peak=0.4, period=4.0):
    """A wheel at 5 m/s whose slip sweeps 0 -> peak -> 0 every period on a Burckhardt road: omega, the torque
    from the wheel equation J_w omega' = tau - R F_z mu - b omega (held over each period: its midpoint), the slip."""
    v, r, j, b, fz = 5.0, 0.3, 1.0, 0.05, 3000.0
    tyre = TyreModel.burckhardt(road)
    t = np.arange(int(round(duration / dt)) + 1) * dt

    def kappa(t):
        ph = np.mod(t, period) / period
        return peak * np.where(ph < 0.5, 2 * ph, 2 - 2 * ph)

    def torque(t):
        k = kappa(t)
        rate = 2 * peak / period * np.where(np.mod(t, period) < 0.5 * period, 1.0, -1.0)
        return j * v * rate / (r * (1 - k) ** 2) + r * fz * tyre.mu(k) + b * v / (r * (1 - k))
    return v / (r * (1 - kappa(t))), torque(t - 0.5 * dt), fz, kappa(t), tyre


def test_mu_slip_estimator_batch_finds_each_roads_peak():
    opts = config.load(traction.DEFAULTS)["split_mu"]["controller"]["peak_seeking"]
    est = mobman.control.MuSlipEstimator(mobman.control.MuSlipEstimatorOptions.from_dict(opts, "peak_seeking"),
                                         1.0, 0.05, 0.3, 1e-3)
    roads = ["dry_asphalt", "wet_asphalt", "snow"]
    series = [_slip_sweep(r) for r in roads]
    omega, tau, kappa = (np.stack([s[i] for s in series]) for i in (0, 1, 3))
    out = est.run(omega, tau, 3000.0, kappa)
    assert out["peak_slip"].shape == omega.shape
    for i, (road, s) in enumerate(zip(roads, series)):
        s_peak, mu_peak = s[4].peak()
        # The stated tolerance (docs/traction.md): peak slip within 0.01, peak mu within 3 %.
        assert out["peak_slip"][i, -1] == pytest.approx(s_peak, abs=0.01), road
        assert out["peak_mu"][i, -1] == pytest.approx(mu_peak, rel=0.03), road
        assert out["slip_limit"][i, -1] == pytest.approx(opts["limit_fraction"] * out["peak_slip"][i, -1])
        # Each series of the batch starts from the prior: the same as its own run.
        alone = est.run(omega[i], tau[i], 3000.0, kappa[i])
        assert np.array_equal(alone["peak_slip"], out["peak_slip"][i])


def test_mu_slip_estimator_bad_input_names_the_key():
    opts = dict(config.load(traction.DEFAULTS)["split_mu"]["controller"]["peak_seeking"], forgetting=1.5)
    with pytest.raises(ValueError, match="peak_seeking.forgetting"):
        mobman.control.MuSlipEstimatorOptions.from_dict(opts, "peak_seeking")
    good = mobman.control.MuSlipEstimatorOptions.from_dict(dict(opts, forgetting=0.999), "peak_seeking")
    with pytest.raises(ValueError, match="wheel_inertia"):
        mobman.control.MuSlipEstimator(good, 0.0, 0.05, 0.3, 1e-3)
    est = mobman.control.MuSlipEstimator(good, 1.0, 0.05, 0.3, 1e-3)
    with pytest.raises(ValueError, match="omega"):
        est.run(5.0, 1.0, 3000.0, 0.0)
    with pytest.raises(ValueError, match="slip"):
        est.run(np.ones(4), np.ones(4), 3000.0, np.zeros(3))


def test_split_mu_with_estimated_slip_limits(tmp_path):
    # The mode split-mu-estimated: each wheel's kappa_lim from its estimated peak. The left wheels' estimated
    # peak mu after the drop is the ice's (0.05 within 0.015), and the adaptive controller stays within the bound.
    run("traction", out=tmp_path, mode="split-mu-estimated")
    m = json.loads((tmp_path / "traction-split-mu-estimated" / "metrics.json").read_text())["controllers"]
    assert m["mrac"]["max_lateral_deviation_m"] < 0.6 and m["none"]["max_lateral_deviation_m"] > 5.0
    assert m["mrac"]["estimated_peak_mu_left_end"] == pytest.approx(0.05, abs=0.015)


def test_estimated_slip_limit_needs_the_estimator():
    table = traction._with_tyre(config.load(traction.DEFAULTS)["split_mu"], "split_mu")
    controller = {k: v for k, v in table["controller"].items() if k != "peak_seeking"}
    table["controller"] = dict(controller, slip_limit_kind="estimated")
    with pytest.raises(ValueError, match=r"split_mu\.controller\.peak_seeking"):
        experiments.run_split_mu(mobman.SkidSteer.rmp400(), experiments.SplitMuOptions.from_dict(table, "split_mu"))

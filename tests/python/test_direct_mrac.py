"""mobman run mrac --mode seed-direct: the direct form of the seed's MRAC against the indirect form
(control/adaptive/direct_mrac.hpp, docs/mrac.md "Direct form")."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from mobman import _core, config, scenarios
from mobman.scenarios import mrac

experiments = _core.experiments


def _config():
    return config.load(mrac.DEFAULTS)


def _simulate(cfg, direct, plant=None, mass=None, duration=None):
    """A run of the direct form (the seed design's plant and reference)."""
    cfg = dict(cfg, mass_estimator=mass or cfg["mass_estimator"],
               simulation=dict(cfg["simulation"], duration=duration or cfg["simulation"]["duration"]))
    plant = _core.plants.PlanarPlantOptions(**plant) if plant else mrac.planar_plant(cfg, False)
    reference = _core.references.BaseTrajectory.from_dict(cfg["reference"])
    return mrac.logged(experiments.run_planar_direct_mrac(plant, mrac.direct_controller(cfg, direct), reference,
                                                          mrac.planar_run(cfg)))


def _direct(cfg, form="full", **changes):
    d = {k: v for k, v in cfg["direct"].items() if k != "structured"}
    d["parametrization"] = form
    if form == "structured":
        d.update(cfg["direct"]["structured"])
    d.update(changes)
    return d


def _ideal(cfg, m):
    c = cfg["controller"]
    w, z, lam = c["wn"], c["zeta"], c["lambda"]
    return np.array([-2 * z * w, 2 * z * w * lam ** 2 * m, -(w ** 2 + 2 * z * w * lam) * m, w ** 2 * m])


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    return scenarios.run("mrac", out=tmp_path_factory.mktemp("mrac-direct"), mode="seed-direct")


def test_seed_direct_reports_the_comparison(run):
    m = run.metrics
    for key in ["m_true", "m_hat_final", "I_true", "I_hat_final", "m_error_pct", "I_error_pct", "t_converge_1pct_m_s",
                "t_converge_1pct_I_s", "rms_tracking_error", "step_settling_time_s", "step_overshoot_pct",
                "wall_time_s"]:
        assert key in m
    assert m["axes"]["m"].startswith("x") and m["axes"]["I"].startswith("theta")
    c = m["comparison"]
    assert set(c) == {"direct_full", "direct_structured", "indirect"}
    # The indirect form is mode seed's run: it meets the seed acceptance.
    assert c["indirect"]["m_error_pct"] < 1.0 and c["indirect"]["t_converge_1pct_m_s"] < 20.0
    # The structured direct form identifies m and I on the seed's trajectory.
    assert c["direct_structured"]["m_error_pct"] < 1.0 and c["direct_structured"]["I_error_pct"] < 1.0
    assert c["direct_structured"]["step_settling_time_s"] < 2.0
    # Every form stays in its prior set.
    for form in c.values():
        assert 100.0 <= form["m_hat_final"] <= 250.0 and 3.125 <= form["I_hat_final"] <= 7.813
    assert len(run.figures) == 5


def test_ideal_frozen_parameters_give_the_reference_model():
    cfg = _config()
    model = _core.control.ReferenceModel(cfg["controller"]["wn"], cfg["controller"]["zeta"])
    log = mrac.logged(experiments.planar_direct_step_response(
        mrac.planar_plant(cfg, False), mrac.direct_controller(cfg, _direct(cfg)), _ideal(cfg, 150.0),
        experiments.StepOptions(size=1.0, duration=5.0), 1e-3))
    assert np.max(np.abs(log["pose"][:, 0] - model.step_response(log["t"]))) < 1e-6


@settings(max_examples=6, deadline=None)
@given(m0=st.floats(100.0, 250.0), m=st.floats(100.0, 250.0), form=st.sampled_from(["full", "structured"]))
def test_parameters_never_leave_their_set(m0, m, form):
    cfg = _config()
    mass = dict(cfg["mass_estimator"], initial=m0)
    d = _direct(cfg, form, box_margin=0.05)
    log = _simulate(cfg, d, plant={"mass": m, "yaw_inertia": 4.25}, mass=mass, duration=5.0)
    theta = log["parameters"][:, :8].reshape(-1, 2, 4)
    lo, hi = _ideal(cfg, 100.0), _ideal(cfg, 250.0)
    size = np.maximum(np.abs(lo), np.abs(hi))
    margin = 0.05 if form == "full" else 0.0
    lower, upper = np.minimum(lo, hi) - margin * size, np.maximum(lo, hi) + margin * size
    tol = 1e-9 * (1 + size)
    assert np.all(theta >= lower - tol) and np.all(theta <= upper + tol)
    assert np.all((log["mass_estimates"] >= 100.0 - 1e-6) & (log["mass_estimates"] <= 250.0 + 1e-6)) or form == "full"


def test_bad_direct_settings_are_refused():
    cfg = _config()
    with pytest.raises(ValueError, match="spr_pole"):
        _simulate(cfg, _direct(cfg, spr_pole=20.0), duration=1.0)
    with pytest.raises(ValueError, match="parametrization"):
        _simulate(cfg, _direct(cfg, parametrization="both"), duration=1.0)
    with pytest.raises(ValueError, match=r"^direct\.structured\.mass_gamma: needs 1 entry"):  # the structured form's gains
        _simulate(cfg, _direct(cfg, "structured", mass_gamma=[1.0, 1.0, 1.0, 1.0]), duration=1.0)
    with pytest.raises(ValueError, match="direct.gains: unknown key"):
        _simulate(cfg, _direct(cfg, gains=1.0), duration=1.0)

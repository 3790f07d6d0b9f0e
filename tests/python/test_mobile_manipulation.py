"""The adaptive whole-body loop (mobman run mobile-manipulation): the coupled plant picking up a
payload at the flange, with the base's m and J adapted, frozen at the bare base's values, or given.
The expected outcome (issue: adaptive beats nominal after each payload event, within a factor of
the oracle) is checked on the end-effector and on the base, with margins (docs/mobile-manipulator.md,
"The adaptive loop")."""
import copy
import json

import numpy as np
import pytest

from mobman import _core, config, scenarios
from mobman.scenarios import mobile_manipulation as mm_scenario


def _config(**controller):
    c = config.load(mm_scenario.DEFAULTS)
    c.pop(config.MODES, None)
    c["controller"].update(controller)
    return c


@pytest.fixture(scope="module")
def robot():
    return mm_scenario.robot_of(_config())


@pytest.fixture(scope="module")
def runs(robot):
    """(log, metrics) of each mode on the default run."""
    out = {}
    for mode in mm_scenario.MODES:
        c = _config(parameters=mode)
        log, _ = mm_scenario.simulate(robot, mm_scenario.options_of(c))
        out[mode] = (log, mm_scenario.metrics_of(log, robot, c))
    return out


@pytest.mark.parametrize("error", ["rms_ee_position_error_after_events_m", "rms_base_tracking_error_after_events_m"])
def test_adaptive_beats_nominal_after_each_payload_event_and_stays_near_the_oracle(runs, error):
    adaptive, nominal, oracle = (runs[m][1][error] for m in mm_scenario.MODES)
    for a, n, o in zip(adaptive, nominal, oracle):
        assert a < 0.85 * n, (adaptive, nominal)  # measured: EE 0.76 and 0.50 x, base 0.64 and 0.56 x
        assert a < 1.1 * o, (adaptive, oracle)    # measured: EE 1.00 and 1.07 x, base 1.01 and 1.04 x
    whole_run = error.replace("_after_events", "")
    assert runs["adaptive"][1][whole_run] < 0.85 * runs["nominal"][1][whole_run]


def test_the_controllers_centre_of_rotation_is_the_oracles_best(robot, runs):
    """controller.x_icr (0.21 m) was tuned on the oracle: its end-effector error is lower there than 0.04 m
    to either side (measured 0.0114 m against 0.0209 and 0.0287 m), and where the plant's base really turns
    is reported (0.23 m)."""
    best = runs["oracle"][1]["rms_ee_position_error_m"]
    for x_icr in (0.17, 0.25):
        c = _config(parameters="oracle", x_icr=x_icr)
        log, _ = mm_scenario.simulate(robot, mm_scenario.options_of(c))
        assert best < 0.8 * mm_scenario.metrics_of(log, robot, c)["rms_ee_position_error_m"], x_icr
    assert 0.15 < runs["oracle"][1]["plant_x_icr_m"] < 0.29


def _joint_rms(log: dict, after: float) -> np.ndarray:
    late = log["t"] >= after
    return np.sqrt(np.mean((log["q"][late, 3:] - log["reference_configuration"][late, 3:]) ** 2, axis=0))


def test_the_base_motion_fed_forward_cuts_the_arm_error(robot, runs):
    """The arm's law with the base's measured acceleration against the fixed-base law: lower on every joint,
    1.47x overall (measured; 4-13x on joints 1-4 and 6, 1.2-1.3x on the wrist's joints 5 and 7, whose
    error of ~6e-4 rad the base's motion does not cause)."""
    c = _config(base_motion_feedforward=False)
    log, _ = mm_scenario.simulate(robot, mm_scenario.options_of(c))
    after = c["settle_time"]
    assert np.all(_joint_rms(runs["adaptive"][0], after) < _joint_rms(log, after))
    fixed_base = mm_scenario.metrics_of(log, robot, c)["rms_arm_joint_error_rad"]
    assert runs["adaptive"][1]["rms_arm_joint_error_rad"] < 0.8 * fixed_base


def test_the_mass_estimate_follows_the_payload(runs):
    log, metrics = runs["adaptive"]
    t, m, m_hat = log["t"], log["mass"], log["estimates"][:, 0]
    pick, release = metrics["payload_events_s"]
    assert m[np.searchsorted(t, pick) + 1] - m[np.searchsorted(t, pick) - 1] == pytest.approx(5.0)
    for end in (pick, release, t[-1]):  # just before each event and at the end: within 1 % of the truth
        k = np.searchsorted(t, end) - 1
        assert abs(m_hat[k] - m[k]) < 0.01 * m[k], (end, m_hat[k], m[k])
    assert all(np.isfinite(metrics["reconverge_time_s"])) and max(metrics["reconverge_time_s"]) < 8.0
    assert metrics["rms_m_error_pct"] < 0.2 * runs["nominal"][1]["rms_m_error_pct"]
    assert np.isnan(runs["nominal"][1]["reconverge_time_s"]).all()  # never: null in metrics.json


def test_the_oracle_is_given_the_plants_mass(runs):
    """The oracle's m (effective_base_parameters of the model it holds) against the plant's logged mass
    (the base's and the arm's masses, plus the payload while held: another code path)."""
    log, _ = runs["oracle"]
    assert np.allclose(log["estimates"][:, 0], log["mass"], rtol=0, atol=1e-9)


def test_the_inertia_swings_with_the_arm(runs):
    low, high = runs["adaptive"][1]["I_range_kg_m2"]
    assert high - low > 5.0, (low, high)  # measured: 19.4 .. 30.9 kg m^2


def test_the_run_stays_within_the_limits(runs):
    for _, metrics in runs.values():
        assert metrics["max_joint_torque_ratio"] < 1.0
        assert metrics["max_wheel_torque_ratio"] < 1.0
        assert metrics["min_tip_over_margin_m"] > 0.0


@pytest.mark.parametrize("table, values, needle", [
    ("payload", {"release_time": 5.0}, "payload.release_time"),                     # before the pick
    ("payload", {"pick_time": -1.0}, "payload.pick_time"),                          # in the past
    ("payload", {"pick_time": 40.0, "release_time": 50.0}, "payload.pick_time"),    # after the end
    ("payload", {"mass": -5.0}, "payload.mass"),
    ("controller", {"x_icr": float("nan")}, "controller.x_icr"),
])
def test_bad_configuration_is_refused_naming_the_key(robot, table, values, needle):
    c = _config()
    c[table] = dict(c[table], **values)
    with pytest.raises(ValueError, match=needle.replace(".", r"\.")):
        _core.experiments.run_mobile_manipulation(robot, mm_scenario.options_of(c))


def test_a_task_out_of_reach_is_refused(robot):
    c = _config()
    c["task"] = copy.deepcopy(c["task"])
    c["task"]["helix"]["centre"] = [0.0, 0.9, 3.0]
    with pytest.raises(ValueError, match="task: out of reach"):
        _core.experiments.run_mobile_manipulation(robot, mm_scenario.options_of(c))


def test_scenario_writes_metrics_figures_and_the_comparison(tmp_path):
    result = scenarios.run("mobile-manipulation", out=tmp_path, mode="adaptive")
    folder = tmp_path / "mobile-manipulation-adaptive"
    metrics = json.loads((folder / "metrics.json").read_text())
    for key in ("max_ee_position_error_m", "rms_ee_position_error_m", "rms_base_tracking_error_m",
                "rms_m_error_pct", "rms_I_error_pct", "reconverge_time_s", "max_joint_torque_ratio",
                "max_wheel_torque_ratio", "min_tip_over_margin_m", "control_step_ns_p50", "control_step_ns_p99",
                "control_step_ns_p999", "wall_time_s"):
        assert key in metrics
    assert set(metrics["comparison"]) == set(mm_scenario.MODES)
    assert metrics["comparison"]["adaptive"]["rms_ee_position_error_m"] == metrics["rms_ee_position_error_m"]
    for name in ("parameters.png", "errors.png", "base_path.png", "wheel_torques.png", "joint_torques.png",
                 "mobile_manipulation.gif"):
        assert (folder / name).stat().st_size > 10_000, name
    assert "nominal" in result.table and (folder / "comparison.txt").read_text().strip() == result.table

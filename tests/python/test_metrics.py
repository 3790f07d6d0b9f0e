"""The reporting layer on synthetic arrays with known answers: convergence
times ("stays in the band from"), step settling time and overshoot, RMS and
maxima of the scenario metrics (issue 23: a metric that reports the first
entry into a band, or the wrong window, must fail here, not only move a
headline number)."""
import math
import warnings

import numpy as np
import pytest

import mobman
from mobman import metrics
from mobman.scenarios import arm_tracking, base_tracking, mrac, traction

T = np.arange(0.0, 10.0, 0.5)  # 20 samples, 0 .. 9.5 s


def test_convergence_time_is_the_time_from_which_it_stays_in_the_band():
    truth = np.full(T.size, 100.0)
    est = np.full(T.size, 100.5)  # inside the 1 % band ...
    est[T < 1.0] = 50.0           # ... from 1 s,
    est[(T >= 3.0) & (T < 4.5)] = 102.0  # out again 3 - 4 s,
    assert metrics.convergence_time(T, est, truth) == 4.5  # in for good from 4.5 s (not 1 s, the first entry)
    assert metrics.convergence_time(T, est, truth, tol=0.03) == 1.0  # a 3 % band holds 102 from 1 s


def test_convergence_time_edges():
    truth = np.full(T.size, -2.0)  # the band is relative to |truth|
    assert metrics.convergence_time(T, np.full(T.size, -2.01), truth) == 0.0  # inside from the first sample
    assert metrics.convergence_time(T, np.full(T.size, -2.5), truth, tol=0.25) == 0.0  # on the band's edge: inside
    est = np.full(T.size, -2.0)
    est[-1] = -2.1
    assert math.isnan(metrics.convergence_time(T, est, truth))  # out at the end: never
    est = np.full(T.size, -2.0)
    est[:-1] = 0.0
    assert metrics.convergence_time(T, est, truth) == 9.5  # the last sample only
    assert metrics.convergence_time(T + 7.0, np.full(T.size, -2.0), truth) == 7.0  # t[0], not 0


def test_rms_and_time_in_band_on_known_arrays():
    assert metrics.rms(np.array([3.0, -4.0])) == pytest.approx(math.sqrt(12.5))
    assert metrics.rms(np.array([[1.0, 1.0], [-1.0, 1.0]])) == 1.0  # every entry
    assert metrics.rms(np.array([3_000_000_000, 4_000_000_000])) == pytest.approx(math.sqrt(12.5) * 1e9)  # ints:
    with warnings.catch_warnings():                                            # squared as floats, no overflow
        warnings.simplefilter("error")
        assert math.isnan(metrics.rms(np.array([])))  # nan for no samples, without numpy's empty-mean warning
    assert metrics.time_in_band(np.array([2.0]), np.array([True])) == 2.0  # one sample, inside
    assert math.isnan(metrics.time_in_band(np.array([2.0]), np.array([False])))
    assert math.isnan(metrics.time_in_band(np.array([]), np.array([], dtype=bool)))


def test_reconvergence_counts_from_the_payload_time():
    truth = np.where(T < 5.0, 100.0, 130.0)
    est = np.where(T < 5.0, 100.0, 110.0)
    est[T >= 7.5] = 130.0
    assert metrics.reconvergence_time(T, est, truth, 5.0) == pytest.approx(2.5)
    assert metrics.reconvergence_time(T, np.where(T < 5.0, 100.0, 130.0), truth, 5.0) == 0.0
    assert metrics.reconvergence_time(T, est, truth, 5.0, tol=0.2) == 0.0  # 110 is within 20 % of 130


def test_reconvergence_within_a_window():
    truth = np.full(T.size, 100.0)
    est = np.full(T.size, 100.0)
    est[(T >= 2.0) & (T < 3.5)] = 90.0  # out 2 - 3.5 s: back from 3.5 s
    est[T >= 8.0] = 90.0                # out again from 8 s, after the window
    assert metrics.reconvergence_time(T, est, truth, 2.0, until=8.0) == pytest.approx(1.5)
    assert math.isnan(metrics.reconvergence_time(T, est, truth, 2.0))  # no end: out at the last sample
    assert math.isnan(metrics.reconvergence_time(T, est, truth, 2.0, until=3.0))  # not back by 3 s


def test_traction_phase_metrics():
    t = np.arange(0.0, 10.0, 0.5)
    e = np.zeros(t.size)
    e[(t >= 5.0) & (t < 6.5)] = 0.5   # the second phase (from 5 s): out of the 0.1 rad/s band until 6.5 s
    e[t >= 9.5] = 0.2                 # and out at its end
    e[(t >= 1.0) & (t < 2.0)] = 0.05  # the first: inside the band all along
    log = {"t": t, "omega": e, "omega_m": np.zeros(t.size), "slip": np.where(t < 5.0, 0.1, -0.3), "t_end": 10.0}
    m = traction.phase_metrics(log, [0.0, 5.0], settle=2.0)
    assert m["recovery_time_s"][0] == 0.0 and math.isnan(m["recovery_time_s"][1])
    log["omega"] = np.where(t >= 9.5, 0.0, e)
    m = traction.phase_metrics(log, [0.0, 5.0], settle=2.0)
    assert m["recovery_time_s"] == [0.0, 1.5]
    assert m["speed_error_rms"][1] == pytest.approx(math.sqrt(3 * 0.25 / 10))  # 3 of 10 samples at 0.5
    assert m["speed_error_final"][1] == 0.0 and m["peak_slip"] == 0.3  # from 7 s on; |slip| at most


def test_step_metrics_settling_and_overshoot():
    y = np.array([0.0, 0.6, 1.1, 1.03, 0.99, 1.01, 1.0, 1.0, 1.0, 1.0])
    t = np.arange(y.size) * 0.1
    m = mrac.step_metrics(t, y, 1.0)
    assert m["step_settling_time_s"] == pytest.approx(0.4)  # the last exit from +-2 % is after 0.3 s
    assert m["step_overshoot_pct"] == pytest.approx(10.0)
    m = mrac.step_metrics(t, -2 * y, -2.0)  # a negative step: the same figures
    assert m["step_settling_time_s"] == pytest.approx(0.4)
    assert m["step_overshoot_pct"] == pytest.approx(10.0)
    assert mrac.step_metrics(t, np.ones(t.size), 1.0) == {"step_settling_time_s": 0.0, "step_overshoot_pct": 0.0}
    assert mrac.step_metrics(t + 3.0, y, 1.0)["step_settling_time_s"] == pytest.approx(0.4)  # from the step's start
    late = mrac.step_metrics(t, np.minimum(y, 0.5), 1.0)  # never reaches the band
    assert math.isnan(late["step_settling_time_s"]) and late["step_overshoot_pct"] == 0.0


def _base_log(n=1001, dt=0.1):
    t = np.arange(n) * dt
    e = np.zeros((n, 3))
    e[:, 0] = 0.3 * np.exp(-t)  # position error decays from 0.3 m
    e[:, 1] = 0.4 * np.exp(-t)  # |e| = 0.5 exp(-t)
    e[:, 2] = np.where(t < 20.0, 0.2, -0.01)
    bv = np.zeros((n, 3))
    bv[:, 2] = np.where(t < 30.0, 0.0, 0.3)
    bv[:, 1] = np.where(t < 5.0, 0.02, -0.001)
    return dict(status="ok", t_end=t[-1], t=t, tracking_error=e,
                lateral_slip=np.where(t < 20.0, 0.1, -0.01), body_velocity=bv,
                wheel_torque=np.tile([30.0, -45.0], (n, 1)), current=np.tile([-3.0, 2.0], (n, 1)),
                voltage=np.tile([12.0, -13.0], (n, 1)), constraint_residual=np.full(n, 2.0),
                x_icr=np.where(t < 50.0, 0.01, 0.03))


def test_base_metrics_on_a_synthetic_log():
    vehicle = mobman.SkidSteer.rmp400()
    log = _base_log()
    t = log["t"]
    m = base_tracking.metrics_of(log, vehicle, settle_time=20.0)
    pos = 0.5 * np.exp(-t)
    assert m["max_position_error_m"] == pytest.approx(0.5)
    assert m["initial_position_error_m"] == pytest.approx(0.5)
    assert m["final_position_error_m"] == pytest.approx(0.5 * math.exp(-100.0))
    assert m["rms_position_error_m"] == pytest.approx(math.sqrt(np.mean(pos ** 2)))
    # by hand: the mean of 0.25 exp(-2t) over 1001 samples 0.1 s apart is a geometric series
    q = math.exp(-0.2)
    assert m["rms_position_error_m"] == pytest.approx(math.sqrt(0.25 * (1 - q ** 1001) / (1 - q) / 1001), rel=1e-12)
    assert m["max_position_error_after_settle_m"] == pytest.approx(0.5 * math.exp(-20.0))
    assert m["max_heading_error_after_settle_rad"] == pytest.approx(0.01)
    assert m["rms_heading_error_rad"] == pytest.approx(math.sqrt((200 * 0.04 + 801 * 1e-4) / 1001))
    assert m["max_wheel_torque_Nm"] == 45.0 and m["max_current_A"] == 3.0 and m["max_voltage_V"] == 13.0
    assert m["max_lateral_slip_mps"] == pytest.approx(0.1)
    assert m["max_lateral_slip_after_settle_mps"] == pytest.approx(0.01)
    assert m["max_body_lateral_velocity_mps"] == pytest.approx(0.02)
    assert m["constraint_residual_rms"] == pytest.approx(2.0)
    # x_icr over the turning samples only (|omega| > 0.05 from 30 s): 0.01 until 50 s, then 0.03
    assert m["x_icr_median_m"] == pytest.approx(0.03)  # 200 samples at 0.01, 501 at 0.03
    assert m["x_icr_range_m"] == pytest.approx([0.01, 0.03])
    windows = m["max_position_error_by_window_m"]
    assert list(windows) == ["0-5s", "5-10s", "10-20s", "20-50s", "50-100s"]
    assert windows["5-10s"] == pytest.approx(0.5 * math.exp(-5.0))
    assert windows["50-100s"] == pytest.approx(0.5 * math.exp(-50.0))
    assert m["peak_wheel_torque_limit_Nm"] == vehicle.peak_wheel_torque
    straight = dict(log, body_velocity=np.zeros((t.size, 3)))
    m = base_tracking.metrics_of(straight, vehicle, settle_time=20.0)
    assert math.isnan(m["x_icr_median_m"]) and m["x_icr_range_m"] == []


def test_arm_metrics_on_a_synthetic_log():
    arm = mobman.Arm.lwa3()
    n, dt = 101, 0.01
    t = np.arange(n) * dt
    q = np.zeros((n, 7))
    q_d = np.zeros((n, 7))
    q_d[:, 2] = np.where(t < 0.5, 0.1, 0.003 * np.sin(2 * np.pi * 10 * t))  # joint 3 only
    ee = np.zeros((n, 3))
    ee_d = np.zeros((n, 3))
    ee_d[:, 1] = np.where(t < 0.5, 0.02, 3e-6)
    ee_d[90:, 1] = 6e-6  # the last 11 of the 51 samples after settling
    peak = arm.torque_limits
    tau_demand = np.zeros((n, 7))
    tau_demand[:10, 0] = 2 * peak[0]  # 10 of 101 samples beyond the peak
    tau = np.clip(tau_demand, -peak, peak)
    qd = np.tile(0.5 * arm.velocity_limits, (n, 1))
    log = dict(t=t, t_end=t[-1], q=q, q_d=q_d, ee_position=ee, ee_desired=ee_d, tau=tau, tau_demand=tau_demand, qd=qd)
    m = arm_tracking.metrics_of(log, arm, settle_time=0.5)
    late = t >= 0.5
    assert m["max_ee_position_error_m"] == pytest.approx(6e-6)
    assert m["rms_ee_position_error_m"] == pytest.approx(1e-6 * math.sqrt((40 * 9 + 11 * 36) / 51))
    assert m["initial_ee_position_error_m"] == pytest.approx(0.02)
    assert m["final_ee_position_error_m"] == pytest.approx(6e-6)
    rms = m["rms_joint_error_rad"]
    assert rms[2] == pytest.approx(math.sqrt(np.mean((0.003 * np.sin(2 * np.pi * 10 * t[late])) ** 2)))
    assert rms[2] == pytest.approx(0.003 / math.sqrt(2), rel=0.02)  # a sine's RMS over 5 periods (51 samples)
    assert rms[:2] == [0.0, 0.0] and m["max_joint_error_rad"][2] == pytest.approx(0.003 * math.sin(0.4 * math.pi))  # samples 36 deg apart
    assert m["max_torque_ratio"][0] == pytest.approx(1.0) and m["max_demand_ratio"][0] == pytest.approx(2.0)
    assert m["saturated_fraction"] == pytest.approx(10 / 101)
    assert m["max_velocity_ratio"] == pytest.approx([0.5] * 7)
    assert m["metrics_after_s"] == 0.5

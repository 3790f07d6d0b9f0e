"""Identification of the skid-steer base's dynamic parameters from logged runs (docs/identification.md, "The base").

The base (RMP400, data/rmp400.toml) is driven along a slalom by the seed's adaptive velocity controller (the
MRAC of docs/mrac.md, consistent design) on the free-body plant (plants/free_body_plant.hpp: friction from
each wheel's contact velocity, no kinematic constraint). The sensors are the armature currents, the wheel
encoders (quantised angles), an IMU (yaw rate, lateral acceleration) and a pose, each with noise
(data/identification.toml). The signals are low-passed at zero phase and differentiated; the lateral
velocity v_y (body frame) comes from a complementary filter of the pose (slow) and the integrated lateral
acceleration (fast). From them, with the geometry, the drive constants and the friction's structure known:

- x_ICR from the kinematics: least squares of v_y = -x_ICR omega (3.87);
- theta = [m, J, m mu_longitudinal, m mu_lateral], J = I + m x_ICR^2, by weighted linear least squares on the
  reduced dynamics (3.121) in the form with the measured skid (docs/mrac.md, "Lateral skid"), which is exact
  for the free body at any v_y:
      m (v_dot - v_y omega) + m mu_s phi_s                                = F_v
      J omega_dot - m x (v omega + delta_dot) + m mu_s psi_s + m mu_l (psi_l - x phi_l) = M_omega
  delta = v_y + x omega; F_v, M_omega = Bbar tau (3.125), tau = 2 n k_t i (3.70); phi, psi the resistance per
  unit mass and coefficient (3.94)-(3.108), computed by the plant's own resistance (SkidSteer.free_body_derivative
  at zero current: the resistance is linear in each coefficient);
  both sides of which go through one more zero-phase low-pass before decimation (the parallel filter);
- [m, I, mu_longitudinal, mu_lateral] = [theta_0, theta_1 - theta_0 x^2, theta_2/theta_0, theta_3/theta_0], their
  covariance by the delta method from the residual covariance.

A run that does not excite a parameter (a straight line: no yaw) raises Unidentifiable naming the parameters,
never a silent least-squares answer. Frames: pose in the world frame [X, Y, theta]; velocities in the body frame
(origin at the CoM, x forward, y left); side quantities [left, right].
"""
from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
import scipy.integrate
import scipy.linalg
import scipy.stats

from mobman import _core
from mobman.base import SkidSteer
from mobman.config import Domain, integer, number, renamed, settings, vector
from mobman.identification.arm import torque_rel_rms
from mobman.identification.filtering import zero_phase_low_pass
from mobman.scenarios import require_ok

PARAMETERS = ("m", "I", "mu_longitudinal", "mu_lateral")       # the physical parameters identified (with x_ICR)
LINEAR = ("m", "J", "m mu_longitudinal", "m mu_lateral")       # theta, the linear parameters of (3.121)

_SENSORS = {"current_noise": number(Domain.non_negative()), "encoder_counts": integer(Domain.between(1, 1e9)),
            "gyro_noise": number(Domain.non_negative()), "accelerometer_noise": number(Domain.non_negative()),
            "pose_noise": vector(3, Domain.non_negative())}
_FILTER = {"cutoff": number(Domain.positive()), "pose_cutoff": number(Domain.positive()),
           "regression_cutoff": number(Domain.positive()), "order": integer(Domain.between(1, 10)),
           "rate": number(Domain.positive()), "edge": number(Domain.non_negative())}
_IDENTIFIABILITY = {"rank_tolerance": number(Domain(0.0, 1.0, lower_open=True, upper_open=True)),
                    "max_relative_std": number(Domain.positive()), "min_rms_yaw_rate": number(Domain.non_negative()),
                    "max_x_icr_std": number(Domain.positive()),
                    "confidence": number(Domain(0.0, 1.0, lower_open=True, upper_open=True))}
_RUN = {"seed": integer(Domain.non_negative())}
_X_ICR = number(Domain.between(-1e3, 1e3))  # [m] the model's length domain (model/model_domain.hpp)
_PARAMETERS = {"m": number(Domain.between(1e-6, 1e6)), "I": number(Domain.between(1e-12, 1e12)),
               "mu_longitudinal": number(Domain.non_negative()), "mu_lateral": number(Domain.non_negative())}
_HISTORY = {"every": number(Domain.positive())}
_TABLES = {"plant", "mrac", "runs", "sensors", "filter", "identifiability", "history"}
_RUNS = ("identification", "held_out")
_CHANNELS = ("t", "pose", "wheel_angle", "yaw_rate", "lateral_acceleration", "current")  # identify's arguments


class Unidentifiable(ValueError):
    """The run does not excite `parameters` (names of PARAMETERS and x_icr): no estimate is returned."""

    def __init__(self, parameters: list[str], why: str):
        self.parameters = parameters
        super().__init__(f"{', '.join(parameters)}: not identifiable from this run: {why}")


@dataclass(frozen=True)
class Settings:
    """The filter and the identifiability thresholds ([base.filter] and [base.identifiability])."""

    cutoff: float
    pose_cutoff: float
    regression_cutoff: float
    order: int
    rate: float
    edge: float
    rank_tolerance: float
    max_relative_std: float
    min_rms_yaw_rate: float
    max_x_icr_std: float
    confidence: float

    @classmethod
    def from_config(cls, base: Mapping, where: str = "base") -> "Settings":
        s = dict(settings(base["filter"], _FILTER, f"{where}.filter"),
                 **settings(base["identifiability"], _IDENTIFIABILITY, f"{where}.identifiability"))
        if s["rate"] < 2 * s["regression_cutoff"]:
            raise ValueError(f"{where}.filter.rate: must be >= 2 {where}.filter.regression_cutoff = "
                             f"{2 * s['regression_cutoff']:g} Hz (the decimated samples must carry the filtered "
                             f"band), got {s['rate']:g}")
        return cls(**s)


@dataclass
class Signals:
    """The filtered and differentiated signals of a run at its sample rate: body-frame v, v_y, omega and their
    rates, and the generalised forces [F_v, M_omega] = Bbar tau (3.125) of the side torques (3.70)."""

    t: np.ndarray
    dt: float
    v: np.ndarray
    v_dot: np.ndarray
    v_y: np.ndarray
    v_y_dot: np.ndarray
    omega: np.ndarray
    omega_dot: np.ndarray
    force: np.ndarray


@dataclass
class BaseEstimate:
    """The estimate of one run: `parameters`, `std` and `ci` (half-widths at settings.confidence) by name (PARAMETERS
    and x_icr), theta (LINEAR) and its covariance, the regression's signals and its fitted [F_v, M_omega]."""

    parameters: dict
    std: dict
    ci: dict
    theta: np.ndarray
    theta_covariance: np.ndarray
    residual_rms: np.ndarray  # [N, N m] of the two rows
    singular_value_ratio: float
    signals: Signals
    t: np.ndarray             # the regression's samples [s]
    force: np.ndarray         # [F_v, M_omega] measured (filtered) at t
    fitted_force: np.ndarray  # and fitted


@dataclass
class BaseIdentification:
    """identify_base's result: the metrics (metrics.json) and the arrays of the figures."""

    metrics: dict
    truth: dict
    estimate: BaseEstimate
    held_out: dict        # t, measured and predicted side torques (identified, MRAC's, true parameters)
    history: dict         # t_end, the batch estimates of m and I on [0, t_end] (NaN while unidentifiable), m_ci, I_ci
    mrac: dict            # t, m_hat, I_hat (= J_hat - m_hat x_ICR^2, its nominal x_ICR) of the MRAC on the same run
    measured: dict = field(default_factory=dict)  # each run's sensor readings (identify's arguments by name)
    logs: dict = field(default_factory=dict)      # each run's log (the plant's true signals)

    def headline(self) -> str:
        """One line for a scenario's summary: the errors, the held-out fit and the MRAC's."""
        m = self.metrics
        return (f"base: m {m['m_error_pct']:.2f} %, I {m['I_error_pct']:.2f} %, mu {m['mu_error_pct']:.2f} %, "
                f"x_ICR {m['x_icr_error_m'] * 1e3:.2f} mm; held-out torque {max(m['heldout_torque_rel_rms']) * 100:.2f} "
                f"% rms; MRAC online m {m['mrac_m_error_pct']:.2f} %, I {m['mrac_I_error_pct']:.2f} %")


# ---- the pipeline on measured arrays ---------------------------------------------------------------------------
def _measured(value, name: str, columns: int | None, t: np.ndarray | None) -> np.ndarray:
    """value as float64 of shape (N,) or (N, columns), every sample finite (else a ValueError naming the first
    sample that is not). Floating arrays are checked before the conversion, so that the message names the sample;
    anything else goes through the core's conversion (a TypeError for what is not real numbers)."""
    a = np.asarray(value) if isinstance(value, (list, tuple)) else value
    if not (isinstance(a, np.ndarray) and a.dtype.kind == "f"):
        a = _core._real_array(a, name)
    n = len(t) if t is not None else None
    if a.ndim != (1 if columns is None else 2) or (n is not None and a.shape[0] != n) or (
            columns is not None and a.shape[1] != columns):
        want = "(N,)" if columns is None else f"(N, {columns})"
        samples = f" with N = {n} samples" if n else ""
        raise ValueError(f"{name}: expected shape {want}{samples}, got {a.shape}")
    with np.errstate(over="ignore"):
        a = a.astype(np.float64, copy=False)
    bad = ~np.isfinite(a.reshape(len(a), -1)).all(axis=1)
    if bad.any():
        k = int(np.argmax(bad))
        at = f" (t = {t[k]:.6g} s)" if t is not None else ""
        raise ValueError(f"{name}: sample {k}{at} is not finite in float64 ({a[k]}); {int(bad.sum())} such samples")
    return a


def _scalar(value, name: str, declared) -> float:
    """A number of any real type (the core's conversion), 0-d, checked against its declaration (config.Key)."""
    a = _core._real_array(value, name)
    if a.ndim:
        raise ValueError(f"{name}: expected a number, got shape {a.shape}")
    return declared.read(float(a), name)


def _times(t) -> tuple[np.ndarray, float]:
    """t [s], uniformly sampled, strictly increasing; its period."""
    t = _measured(t, "t", None, None)
    if len(t) < 2:
        raise ValueError(f"t: needs at least 2 samples, got {len(t)}")
    d = np.diff(t)
    dt = (t[-1] - t[0]) / (len(t) - 1)
    if not dt > 0 or np.max(np.abs(d - dt)) > 1e-6 * dt:
        raise ValueError("t: must be strictly increasing and uniformly sampled (the zero-phase filter's rate)")
    return t, dt


def signals(t, pose, wheel_angle, yaw_rate, lateral_acceleration, current, vehicle: SkidSteer,
            s: Settings) -> Signals:
    """The signals of the regression from the measurements at the uniformly sampled times t (N,) [s]: pose (N, 3)
    [X, Y, theta] (world frame), wheel_angle (N, 2) [rad] (encoders, [left, right]), the IMU's yaw_rate (N,)
    [rad/s] and lateral_acceleration (N,) [m/s^2] (specific force along body y at the CoM), current (N, 2) [A]
    (armature, per side). Zero-phase low-pass at s.cutoff, central differences (zero phase too); v_y (3.76) from
    a complementary filter: the pose's below s.pose_cutoff, the integrated v_y_dot = a_y - v omega above."""
    t, dt = _times(t)
    columns = [_measured(pose, "pose", 3, t), _measured(wheel_angle, "wheel_angle", 2, t),
               _measured(yaw_rate, "yaw_rate", None, t), _measured(lateral_acceleration, "lateral_acceleration",
                                                                  None, t), _measured(current, "current", 2, t)]
    p = vehicle.params
    f = zero_phase_low_pass(np.column_stack(columns), dt, s.cutoff, s.order, "filter.cutoff")
    d = lambda x: np.gradient(x, dt, axis=0)  # noqa: E731
    q_dot = d(f[:, 0:3])
    v = p["wheel_radius"] * d(f[:, 3:5]).mean(axis=1)      # (3.86): no longitudinal slip (3.77)
    omega = f[:, 5]
    v_y_pose = -np.sin(f[:, 2]) * q_dot[:, 0] + np.cos(f[:, 2]) * q_dot[:, 1]  # (3.76) inverted
    v_y_imu = scipy.integrate.cumulative_trapezoid(f[:, 6] - v * omega, dx=dt, initial=0.0)  # a_y = v_y_dot + v omega
    slow = lambda x: zero_phase_low_pass(x, dt, s.pose_cutoff, s.order, "filter.pose_cutoff")  # noqa: E731
    v_y = slow(v_y_pose) + v_y_imu - slow(v_y_imu)
    tau = 2 * p["gear_ratio"] * p["torque_constant"] * f[:, 7:9]  # (3.70)
    force = np.column_stack([tau.sum(axis=1), p["half_track"] * (tau[:, 1] - tau[:, 0])]) / p["wheel_radius"]
    return Signals(t, dt, v, d(v), v_y, d(v_y), omega, d(omega), force)


def _keep(n: int, dt: float, s: Settings) -> slice:
    """The regression's samples of a run of n: s.edge dropped at each end, decimated to s.rate."""
    keep = slice(int(round(s.edge / dt)), n - int(round(s.edge / dt)), max(1, int(round(1.0 / (s.rate * dt)))))
    if len(range(n)[keep]) < 2 * len(LINEAR):
        raise ValueError(f"t: {n * dt:g} s of samples leave {len(range(n)[keep])} regression samples after "
                         f"filter.edge = {s.edge:g} s at each end; needs at least {2 * len(LINEAR)}")
    return keep


def _regression_samples(x: np.ndarray, dt: float, s: Settings) -> np.ndarray:
    """x (N, ...) through the regression's zero-phase low-pass (s.regression_cutoff), at the samples of _keep.
    Both sides of the regression go through it (the parallel filtering and decimation of Hollerbach, Khalil &
    Gautier, "Model identification", Springer Handbook of Robotics, ch. 6): the equation is linear in theta, so
    it stays exact, while the torque noise and the friction's nonlinearity at noisy velocities are averaged."""
    keep = _keep(len(x), dt, s)
    y = zero_phase_low_pass(x.reshape(len(x), -1), dt, s.regression_cutoff, s.order, "filter.regression_cutoff")
    return y.reshape(x.shape)[keep]


def _unit_resistance(sig: Signals, vehicle: SkidSteer) -> np.ndarray:
    """(K, 4): phi_s, phi_l, psi_s, psi_l, the ground resistance per unit mass and per unit coefficient at the
    signals' body velocity: sum F_s = m mu_s phi_s, sum F_l = m mu_l phi_l, M_r = m (mu_s psi_s + mu_l psi_l)
    ((3.94)-(3.108): Coulomb forces with loads proportional to m g, linear in each coefficient). Evaluated by the
    plant's own resistance: the free-body plant's acceleration at zero current and heading 0 is minus it."""
    zero = np.zeros_like(sig.v)
    state = np.column_stack([zero, zero, zero, sig.v, sig.v_y, sig.omega, zero, zero])

    def resistance(mu_s: float, mu_l: float) -> np.ndarray:
        # I = m: the yaw acceleration is then -M_r / m
        q = vehicle.with_params(mass=1.0, yaw_inertia=1.0, mu_longitudinal=mu_s, mu_lateral=mu_l)
        return -q.free_body_derivative(state, np.zeros(2))[:, 3:6]
    a, b = resistance(0.1, 1.0), resistance(0.2, 1.0)  # mu_s < mu_l (BaseParams' rule)
    psi_s = (b[:, 2] - a[:, 2]) / 0.1
    return np.column_stack([a[:, 0] / 0.1, a[:, 1], psi_s, a[:, 2] - 0.1 * psi_s])


def regressor(sig: Signals, x_icr: float, vehicle: SkidSteer) -> np.ndarray:
    """Y (N, 2, 4) of (3.121) with the measured skid at the signals' samples: Y theta = [F_v, M_omega], theta =
    LINEAR, for the constant ICR abscissa x_icr [m] (body x; any value: the rows are exact for each)."""
    x_icr = _scalar(x_icr, "x_icr", _X_ICR)
    phi_s, phi_l, psi_s, psi_l = _unit_resistance(sig, vehicle).T
    delta_dot = sig.v_y_dot + x_icr * sig.omega_dot
    zero = np.zeros_like(sig.v)
    rows_v = np.column_stack([sig.v_dot - sig.v_y * sig.omega, zero, phi_s, zero])
    rows_w = np.column_stack([-x_icr * (sig.v * sig.omega + delta_dot), sig.omega_dot, psi_s, psi_l - x_icr * phi_l])
    return np.stack([rows_v, rows_w], axis=1)


def _linear_parameters(parameters: Mapping, x_icr: float) -> np.ndarray:
    """theta = [m, J = I + m x_ICR^2, m mu_s, m mu_l] of physical parameters (PARAMETERS)."""
    m = parameters["m"]
    return np.array([m, parameters["I"] + m * x_icr ** 2, m * parameters["mu_longitudinal"],
                     m * parameters["mu_lateral"]])


def _regression(sig: Signals, x_icr: float, vehicle: SkidSteer, s: Settings) -> tuple[np.ndarray, np.ndarray]:
    """The regression's samples: Y (K, 2, 4) and [F_v, M_omega] (K, 2), both through _regression_samples."""
    return (_regression_samples(regressor(sig, x_icr, vehicle), sig.dt, s),
            _regression_samples(sig.force, sig.dt, s))


def _side_torques(force: np.ndarray, vehicle: SkidSteer) -> np.ndarray:
    """(K, 2) side torques [N m] of generalised forces [F_v, M_omega] (K, 2): Bbar^-1 (3.125)."""
    p = vehicle.params
    f_v, m_w = force[:, 0], force[:, 1] / p["half_track"]
    return 0.5 * p["wheel_radius"] * np.column_stack([f_v - m_w, f_v + m_w])


def predict_side_torques(sig: Signals, parameters: Mapping, x_icr: float, vehicle: SkidSteer,
                         s: Settings) -> np.ndarray:
    """(K, 2) side torques [N m] the model with `parameters` (PARAMETERS) and x_icr needs along the signals, at the
    regression's samples (through its filter, as the measured _side_torques(_regression(...)[1]))."""
    parameters = settings(dict(parameters), _PARAMETERS, "parameters")
    x_icr = _scalar(x_icr, "x_icr", _X_ICR)
    Y = _regression_samples(regressor(sig, x_icr, vehicle), sig.dt, s)
    return _side_torques(Y @ _linear_parameters(parameters, x_icr), vehicle)


def _x_icr(sig: Signals, s: Settings) -> tuple[float, float, str]:
    """Least squares of v_y = -x_ICR omega (3.87) at the regression's samples: the estimate, its standard error,
    and why it is not identifiable ('' if it is)."""
    v_y, omega = _regression_samples(np.column_stack([sig.v_y, sig.omega]), sig.dt, s).T
    rms = float(np.sqrt(np.mean(omega ** 2)))
    if rms < s.min_rms_yaw_rate:
        return float("nan"), float("inf"), (f"rms yaw rate {rms:.3g} rad/s < identifiability.min_rms_yaw_rate = "
                                            f"{s.min_rms_yaw_rate:g} rad/s (drive a path that turns, e.g. the slalom)")
    x = scipy.linalg.lstsq(-omega[:, None], v_y)[0][0]
    std = float(np.sqrt(np.sum((v_y + omega * x) ** 2) / max(len(omega) - 1, 1) / np.sum(omega ** 2)))
    if std > s.max_x_icr_std:
        return float(x), std, f"its standard error {std:.3g} m > identifiability.max_x_icr_std = {s.max_x_icr_std:g} m"
    return float(x), std, ""


def _weighted_fit(Y: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Two-step weighted least squares over the two rows (their noise differs: N and N m): ordinary least squares,
    each row's residual rms, then least squares weighted by its inverse. theta, its covariance, the rows' rms, the
    weights. The covariance is heteroscedasticity-robust (White 1980, with the n/(n - p) correction "HC1"; the two
    rows of a sample as one cluster): the residual is largest where omega changes sign and the friction flips,
    which the plain sigma^2 (A^T A)^-1 would average away."""
    K = len(Y)
    theta = scipy.linalg.lstsq(Y.reshape(2 * K, -1), z.reshape(-1))[0]
    rms = np.sqrt(np.mean((z - Y @ theta) ** 2, axis=0))
    w = 1.0 / np.maximum(rms, 1e-12 * np.abs(z).max(axis=0) + np.finfo(float).tiny)  # a noise-free row: no 1/0
    Yw, zw = Y * w[None, :, None], z * w
    A = Yw.reshape(2 * K, -1)
    theta = scipy.linalg.lstsq(A, zw.reshape(-1))[0]
    score = np.einsum("kjp,kj->kp", Yw, zw - Yw @ theta)  # each sample's a_k r_k
    H = scipy.linalg.pinvh(A.T @ A)
    cov = H @ (score.T @ score) @ H * (2 * K / max(2 * K - len(theta), 1))
    return theta, cov, np.sqrt(np.mean((z - Y @ theta) ** 2, axis=0)), w


def _physical(theta: np.ndarray, cov: np.ndarray, x: float) -> tuple[dict, dict]:
    """[m, I, mu_s, mu_l] from theta and their standard errors (delta method). The regressor used this same x, and
    its omega row is exact for any constant x with J = I + m x^2 (docs/mrac.md, "Lateral skid"): x's error does
    not enter I."""
    m, J, a, b = theta
    G = np.array([[1, 0, 0, 0], [-x * x, 1, 0, 0], [-a / m ** 2, 0, 1 / m, 0], [-b / m ** 2, 0, 0, 1 / m]])
    c = G @ cov @ G.T
    values = dict(zip(PARAMETERS, [m, J - m * x * x, a / m, b / m]))
    return values, dict(zip(PARAMETERS, np.sqrt(np.maximum(np.diag(c), 0.0))))


def _unidentifiable_linear(A: np.ndarray, theta: np.ndarray, cov: np.ndarray, nominal: np.ndarray,
                           s: Settings) -> tuple[list[str], str, float]:
    """The linear parameters the run does not excite: a small singular value of the weighted regressor with its
    columns scaled by the nominal parameters (their share of the forces), or a relative standard error above
    the threshold. The names (J is reported as I), why, and the singular value ratio."""
    scaled = A * nominal[None, :]
    _, sv, vt = scipy.linalg.svd(scaled, full_matrices=False)
    ratio = float(sv[-1] / sv[0]) if sv[0] > 0 else 0.0
    if ratio < s.rank_tolerance:
        weak = [PARAMETERS[j] for j in np.nonzero(np.abs(vt[-1]) > 0.3)[0]]
        return weak, (f"the regressor's smallest singular value is {ratio:.3g} of its largest "
                      f"(< identifiability.rank_tolerance = {s.rank_tolerance:g}) along "
                      + ", ".join(f"{v:+.2f} {n}" for v, n in zip(vt[-1], LINEAR))), ratio
    rel = np.sqrt(np.diag(cov)) / np.maximum(np.abs(theta), np.finfo(float).tiny)
    weak = [PARAMETERS[j] for j in np.nonzero(rel > s.max_relative_std)[0]]
    return weak, (", ".join(f"{LINEAR[j]}'s relative standard error {rel[j]:.3g}" for j in np.nonzero(
        rel > s.max_relative_std)[0]) + f" > identifiability.max_relative_std = {s.max_relative_std:g}"), ratio


def identify(t, pose, wheel_angle, yaw_rate, lateral_acceleration, current, vehicle: SkidSteer,
             s: Settings) -> BaseEstimate:
    """The base's m, I, mu_longitudinal, mu_lateral and x_ICR from one run's measurements (see signals() for the
    arrays). `vehicle` gives the known geometry, drive constants and friction structure (k_s); its m, I, mu and
    x_ICR are the nominal values that scale the identifiability test only. Raises Unidentifiable (a ValueError)
    naming the parameters the run does not excite."""
    sig = signals(t, pose, wheel_angle, yaw_rate, lateral_acceleration, current, vehicle, s)
    x, x_std, x_why = _x_icr(sig, s)
    p = vehicle.params
    x_used = x if not x_why else p["x_icr"]
    Y, force = _regression(sig, x_used, vehicle, s)
    theta, cov, rms, w = _weighted_fit(Y, force)
    A = (Y * w[None, :, None]).reshape(2 * len(Y), -1)
    nominal = np.abs(_linear_parameters({"m": p["mass"], "I": p["yaw_inertia"], "mu_longitudinal": p[
        "mu_longitudinal"], "mu_lateral": p["mu_lateral"]}, x_used))
    weak, why, ratio = _unidentifiable_linear(A, theta, cov, nominal, s)
    if x_why or weak:
        raise Unidentifiable(weak + (["x_icr"] if x_why else []), "; ".join(([why] if weak else []) +
                                                                          ([x_why] if x_why else [])))
    values, std = _physical(theta, cov, x)
    values["x_icr"], std["x_icr"] = x, x_std
    z = float(scipy.stats.norm.ppf(0.5 + 0.5 * s.confidence))
    out = BaseEstimate({k: float(v) for k, v in values.items()}, {k: float(v) for k, v in std.items()},
                       {k: float(z * v) for k, v in std.items()}, theta, cov, rms, ratio, sig,
                       sig.t[_keep(len(sig.t), sig.dt, s)], force, Y @ theta)
    if not all(np.isfinite(v) for v in out.parameters.values()) or not np.isfinite(out.theta_covariance).all():
        raise ValueError("measurements: the estimate is not finite (values beyond the model's numeric domain)")
    return out


# ---- the simulated runs and sensors ----------------------------------------------------------------------------
def _mrac_options(mrac: Mapping, where: str):
    """The MRAC's run options of [base.mrac] (as mrac.toml's consistent design with the slalom's gains)."""
    with renamed({f"{where}.estimator.gamma": f"{where}.gamma"}):
        estimator = _core.control.GradientEstimatorOptions.from_dict(dict(mrac["estimator"], gamma=mrac["gamma"]),
                                                                     f"{where}.estimator")
    with renamed({f"{where}.controller.estimator": f"{where}.estimator"}):
        controller = _core.control.VelocityMracOptions.from_dict(dict(mrac["controller"], estimator=estimator),
                                                                 f"{where}.controller")
    table = {k: mrac[k] for k in ("duration", "dt", "initial_pose", "initial_velocity", "kinematic")}
    return _core.experiments.BaseMracOptions.from_dict(dict(table, plant="free_body", controller=controller,
                                                            payload=None), where)


def _simulate(truth: SkidSteer, reference: Mapping, options, where: str) -> dict:
    """A logged run of the free-body plant under the MRAC along `reference`."""
    trajectory = _core.references.BaseTrajectory.from_dict(dict(reference), truth.params["x_icr"], where)
    run = _core.experiments.run_base_mrac(truth, truth, trajectory, options)
    require_ok(run, "identification", "reduce the MRAC's gains or the time step")
    return run.log


def _measure(log: Mapping, vehicle: SkidSteer, sensors: Mapping, seed: int) -> dict:
    """The sensors' readings of a run of the free-body plant of `vehicle`: currents, quantised encoder angles, the
    IMU's yaw rate and lateral acceleration (the plant's own, at the CoM), the pose; with white noise."""
    rng = np.random.default_rng(seed)
    t, pose, body = log["t"], log["pose"], log["body_velocity"]
    n = len(t)
    c, s = np.cos(pose[:, 2]), np.sin(pose[:, 2])
    state = np.column_stack([pose, c * body[:, 0] - s * body[:, 1], s * body[:, 0] + c * body[:, 1], body[:, 2],
                             log["current"]])
    acc = vehicle.free_body_derivative(state, np.zeros(2))[:, 3:5]  # world frame; the voltage acts on di/dt only
    angle = scipy.integrate.cumulative_trapezoid(log["wheel_speed"], t, axis=0, initial=0.0)
    count = 2 * np.pi / sensors["encoder_counts"]
    noise = lambda sigma, *shape: sigma * rng.standard_normal((n, *shape))  # noqa: E731
    return {"t": t,
            "pose": pose + np.asarray(sensors["pose_noise"]) * rng.standard_normal((n, 3)),
            "wheel_angle": np.floor(angle / count) * count,
            "yaw_rate": body[:, 2] + noise(sensors["gyro_noise"]),
            "lateral_acceleration": -s * acc[:, 0] + c * acc[:, 1] + noise(sensors["accelerometer_noise"]),
            "current": log["current"] + noise(sensors["current_noise"], 2)}


def _identify(m: Mapping, vehicle: SkidSteer, s: Settings, upto: int | None = None) -> BaseEstimate:
    k = slice(None, upto)
    t, pose, wheel_angle, yaw_rate, lateral_acceleration, current = (m[key][k] for key in _CHANNELS)
    return identify(t, pose, wheel_angle, yaw_rate, lateral_acceleration, current, vehicle, s)


def _check_tables(base: Mapping, where: str) -> None:
    unknown = sorted(set(base) - _TABLES)
    missing = sorted(_TABLES - set(base))
    if unknown or missing:
        raise ValueError(f"{where}: " + (f"unknown table {unknown[0]!r}" if unknown else f"missing table "
                                         f"{missing[0]!r}") + f"; expected {sorted(_TABLES)}")
    for run in _RUNS:
        if run not in base["runs"]:
            raise ValueError(f"{where}.runs.{run}: missing; expected the runs {list(_RUNS)}")


def _rel_rms(measured: np.ndarray, predicted: np.ndarray) -> list[float]:
    """Relative RMS error per column, rms(predicted - measured) / rms(measured): the arm's formula."""
    return torque_rel_rms(predicted, measured).tolist()


def _truth_x_icr(log: Mapping, keep: np.ndarray) -> float:
    """The plant's x_ICR on the samples used: the least-squares constant of v_y = -x_ICR omega of its exact body
    velocity (in the free-body plant x_ICR is not a parameter: it emerges from the friction)."""
    v = log["body_velocity"][keep]
    return float(-np.sum(v[:, 1] * v[:, 2]) / np.sum(v[:, 2] ** 2))


def identify_base(config: Mapping) -> BaseIdentification:
    """The whole study on the [base] table of data/identification.toml: the identification run and the held-out
    run (free-body plant under the MRAC, sensors with noise), the batch estimate with its confidence intervals
    against the truth, the held-out torque prediction, the MRAC's online estimates and the batch estimate on the
    data up to t. Errors name the key ('base.filter.cutoff: must be ...')."""
    start = time.perf_counter()
    where = "base"
    _check_tables(config, where)
    s = Settings.from_config(config, where)
    sensors = settings(config["sensors"], _SENSORS, f"{where}.sensors")
    every = settings(config["history"], _HISTORY, f"{where}.history")["every"]
    options = _mrac_options(config["mrac"], f"{where}.mrac")
    plant = _core.plants.PlanarPlantOptions.from_dict(config["plant"], f"{where}.plant")
    nominal = SkidSteer.rmp400()
    truth_vehicle = nominal.with_params(mass=plant.mass, yaw_inertia=plant.yaw_inertia)
    logs, measured = {}, {}
    for run in _RUNS:
        table = config["runs"][run]
        seed = settings(table, _RUN, f"{where}.runs.{run}")["seed"]
        logs[run] = _simulate(truth_vehicle, table["reference"], options, f"{where}.runs.{run}.reference")
        measured[run] = _measure(logs[run], truth_vehicle, sensors, seed)
    with renamed({"filter": f"{where}.filter"}):  # a cut-off above the samples' Nyquist frequency
        est = _identify(measured["identification"], nominal, s)
    tp = truth_vehicle.params
    keep = np.searchsorted(logs["identification"]["t"], est.t)
    truth = {"m": tp["mass"], "I": tp["yaw_inertia"], "mu_longitudinal": tp["mu_longitudinal"],
             "mu_lateral": tp["mu_lateral"], "x_icr": _truth_x_icr(logs["identification"], keep)}
    # held out: the same filter on the other run, the torques each model needs against the measured ones
    ho = measured["held_out"]
    t, pose, wheel_angle, yaw_rate, lateral_acceleration, current = (ho[key] for key in _CHANNELS)
    sig = signals(t, pose, wheel_angle, yaw_rate, lateral_acceleration, current, nominal, s)
    mrac_log = logs["identification"]
    m_hat, J_hat = mrac_log["estimates"][-1]
    mrac_parameters = {"m": m_hat, "I": J_hat - m_hat * tp["x_icr"] ** 2, "mu_longitudinal": tp["mu_longitudinal"],
                       "mu_lateral": tp["mu_lateral"]}  # the MRAC knows the friction and x_ICR (docs/mrac.md)
    models = {"identified": (est.parameters, est.parameters["x_icr"]), "mrac": (mrac_parameters, tp["x_icr"]),
              "truth": (truth, truth["x_icr"])}
    predicted = {k: predict_side_torques(sig, p, x, nominal, s) for k, (p, x) in models.items()}
    measured_torque = _side_torques(_regression_samples(sig.force, sig.dt, s), nominal)
    held_out = {"t": sig.t[_keep(len(sig.t), sig.dt, s)], "measured": measured_torque, **predicted}
    history = _history(measured["identification"], nominal, s, every)
    J_true = truth["I"] + truth["m"] * tp["x_icr"] ** 2  # the MRAC's J, at its nominal x_ICR
    err = {k: (est.parameters[k] - truth[k]) / truth[k] * 100 for k in PARAMETERS}
    metrics = {
        "m_error_pct": abs(err["m"]), "I_error_pct": abs(err["I"]),
        "mu_error_pct": max(abs(err["mu_longitudinal"]), abs(err["mu_lateral"])),
        "mu_longitudinal_error_pct": abs(err["mu_longitudinal"]), "mu_lateral_error_pct": abs(err["mu_lateral"]),
        "x_icr_error_m": abs(est.parameters["x_icr"] - truth["x_icr"]),
        "estimates": est.parameters, "ci": est.ci, "confidence": s.confidence, "truth": truth,
        "within_ci": {k: bool(abs(est.parameters[k] - truth[k]) <= est.ci[k]) for k in truth},
        "x_icr_nominal_m": tp["x_icr"],
        "mrac_m_hat": float(m_hat), "mrac_J_hat": float(J_hat), "mrac_J_true": J_true,
        "mrac_m_error_pct": float(abs(m_hat - truth["m"]) / truth["m"] * 100),
        "mrac_I_error_pct": float(abs(J_hat - J_true) / J_true * 100),
        "heldout_torque_rel_rms": _rel_rms(measured_torque, predicted["identified"]),
        "heldout_torque_rel_rms_mrac": _rel_rms(measured_torque, predicted["mrac"]),
        "heldout_torque_rel_rms_truth": _rel_rms(measured_torque, predicted["truth"]),
        "residual_rms": {"F_v_N": float(est.residual_rms[0]), "M_omega_N_m": float(est.residual_rms[1])},
        "singular_value_ratio": est.singular_value_ratio,
        "samples": len(est.t), "filter": {"cutoff_hz": s.cutoff, "pose_cutoff_hz": s.pose_cutoff,
                                          "regression_cutoff_hz": s.regression_cutoff, "order": s.order,
                                          "rate_hz": s.rate},
        "saturation_fraction": {run: float(np.mean(logs[run]["saturated"])) for run in _RUNS},
        "rms_yaw_rate_rad_s": float(np.sqrt(np.mean(est.signals.omega ** 2))),
        "wall_time_s": time.perf_counter() - start,
    }
    est_m, est_J = mrac_log["estimates"].T
    mrac = {"t": mrac_log["t"], "m_hat": est_m, "I_hat": est_J - est_m * tp["x_icr"] ** 2}
    return BaseIdentification(metrics, truth, est, held_out, history, mrac, measured, logs)


def _history(m: Mapping, vehicle: SkidSteer, s: Settings, every: float) -> dict:
    """The batch estimates of m and I (with their interval half-widths) on the data up to t_end, every `every` s
    (NaN while the data up to t_end do not identify them: Unidentifiable)."""
    t = m["t"]
    ends = np.arange(every, t[-1] - t[0] + 0.5 * every, every)
    ends = ends[ends > 2 * s.edge + 2 * len(LINEAR) / s.rate] + t[0]  # windows with enough regression samples
    rows = []
    for end in ends:
        upto = int(np.searchsorted(t, end, side="right"))
        try:
            e = _identify(m, vehicle, s, upto)
            rows.append([t[upto - 1], e.parameters["m"], e.parameters["I"], e.ci["m"], e.ci["I"]])
        except Unidentifiable:
            rows.append([t[upto - 1]] + [np.nan] * 4)
    return dict(zip(("t_end", "m", "I", "m_ci", "I_ci"), np.array(rows, dtype=float).reshape(-1, 5).T))

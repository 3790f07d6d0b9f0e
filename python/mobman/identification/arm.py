"""Identification of the LWA3's dynamic parameters from (simulated) measurements.

The dynamics are linear in the parameters (seed 3.56): tau = Y(q, qd, qdd) pi, pi of length 13 n
(mobman.Arm.regressor / dynamic_parameters: per link m, m c, the inertia about the link-frame origin
in Pinocchio's order; per joint the friction b_v, b_d, b_s of (3.57)). The pipeline is the one of
the identification literature (Gautier & Khalil 1990; Swevers et al. 1997; Gaz et al. 2019):

1. base parameters: the identifiable combinations pi_b = pi_1 + K_d pi_2, by QR with column
   pivoting of Y stacked at random states (Gautier 1991);
2. an exciting trajectory: a finite Fourier series per joint whose coefficients minimise the
   condition number of the base regressor along it, inside the joint, velocity, acceleration and
   workspace limits (Swevers et al. 1997);
3. measurements: the true arm (plant) driven along it by computed torque; quantised encoder
   positions, noisy joint torques, zero-phase low-pass filtering and differentiation;
4. estimates: ordinary and weighted least squares, and a physically consistent one through the
   log-Cholesky parametrisation of each link's pseudo-inertia (Rucker & Wensing 2022);
5. validation on a held-out trajectory, and the identified model written back (TOML, URDF).

Frames: every position is in the arm's base frame; joint quantities per joint, in joint order.
"""
from __future__ import annotations

import functools
import math
import os
import time
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import scipy.linalg
import scipy.optimize
import scipy.stats
import threadpoolctl
import tomli_w

from mobman import _core
from mobman.arm import Arm
from mobman.config import Domain, integer, join, number, settings
from mobman.identification.filtering import zero_phase_low_pass

INERTIAL_NAMES = ("m", "mx", "my", "mz", "Ixx", "Ixy", "Iyy", "Ixz", "Iyz", "Izz")  # regressor.hpp's order
FRICTION_NAMES = ("viscous", "coulomb", "static")  # b_v, b_d, b_s of (3.57)
_I10 = len(INERTIAL_NAMES)


_UNIT_OPEN = Domain(0.0, 1.0, lower_open=True, upper_open=True)
# The [arm] table of data/identification.toml: each key's domain, declared once. read_settings checks a table
# against them, and the options dataclasses below (Workspace, ExcitationOptions, Sensors) their fields.
_SECTIONS = {
    "base_parameters": {"samples": integer(Domain.between(1, 1e6)), "tolerance": number(_UNIT_OPEN)},
    "excitation": {"period": number(Domain.positive()), "harmonics": integer(Domain.between(1, 100)),
                   "samples": integer(Domain.between(2, 1e6)),
                   "limit_fraction": number(Domain(0.0, 1.0, lower_open=True)),
                   "maxiter": integer(Domain.between(1, 1e6))},
    "workspace": {"min_height": number(Domain.finite()), "min_radius": number(Domain.non_negative())},
    "run": {"periods": integer(Domain.between(1, 1e4)), "dt": number(Domain.positive()),
            "friction_smoothing_velocity": number(Domain.positive())},
    "sensors": {"encoder_resolution": number(Domain.positive()),
                "torque_noise_fraction": number(Domain(0.0, 1.0, upper_open=True)),
                "filter_order": integer(Domain.between(1, 10)), "cutoff_hz": number(Domain.positive()),
                "decimation": integer(Domain.between(1, 1e6))},
    "estimation": {"rank_tolerance": number(_UNIT_OPEN), "confidence": number(_UNIT_OPEN),
                   "prior_weight": number(Domain.non_negative()),
                   "max_evaluations": integer(Domain.between(1, 1e7)),
                   "max_relative_std": number(Domain.positive())},
    "validation": {"seed": integer(Domain.non_negative())},
    "write_back": {"tracking_factor": number(Domain.at_least(1.0))},
}
_JOINT_VECTORS = {"excitation": {"home": Domain.finite()},  # one entry per joint
                  "run": {"natural_frequency": Domain.positive(), "damping": Domain.positive()}}
_SEED = integer(Domain.non_negative())


def _check_keys(table, allowed: set, where: str) -> None:
    """table is a table holding exactly the keys `allowed` (ValueError naming the missing or unknown one)."""
    if not isinstance(table, Mapping):
        raise ValueError(f"{where}: expected a table, got {type(table).__name__}")
    missing, unknown = sorted(allowed - set(table)), sorted(set(table) - allowed)
    if missing:
        raise ValueError(f"{join(where, missing[0])}: missing (the table needs {sorted(allowed)})")
    if unknown:
        raise ValueError(f"{join(where, unknown[0])}: unknown key; allowed: {sorted(allowed)}")


def read_settings(table: Mapping, dof: int, where: str = "arm") -> dict:
    """The [arm] table of data/identification.toml (at `where`) checked key by key against its declarations
    (ValueError 'arm.excitation.harmonics: must be ...'), the joint vectors of `dof` entries; its values
    converted (numbers to float, joint vectors to arrays). [arm.truth] is read by mobman.ModelScaling."""
    _check_keys(table, {"seed", "truth", *_SECTIONS}, where)
    out = {"seed": _SEED.read(table["seed"], join(where, "seed")), "truth": table["truth"]}
    out.update({name: read_section(table[name], name, dof, where) for name in _SECTIONS})
    return out


def read_section(table: Mapping, name: str, dof: int, where: str = "arm") -> dict:
    """One table of [arm] (`name`: base_parameters, excitation, ..., write_back) checked as read_settings does."""
    declared, vectors, at = _SECTIONS[name], _JOINT_VECTORS.get(name, {}), join(where, name)
    _check_keys(table, set(declared) | set(vectors), at)
    out = settings(table, declared, at)
    out.update({k: d.vector(table[k], join(at, k), dof) for k, d in vectors.items()})
    return out


def _fields(options, section: str) -> None:
    """The fields of a frozen options dataclass named as in [arm.<section>], checked and converted in place."""
    declared = {k: d for k, d in _SECTIONS[section].items() if hasattr(options, k)}
    for key, value in settings({k: getattr(options, k) for k in declared}, declared).items():
        object.__setattr__(options, key, value)


def parameter_names(arm: Arm) -> list[str]:
    """Names of the 13 n entries of arm.dynamic_parameters(): 'link_3.Izz', 'joint_2.coulomb', ..."""
    inertial = [f"{link}.{p}" for link in arm.link_names for p in INERTIAL_NAMES]
    return inertial + [f"{joint}.{p}" for joint in arm.joint_names for p in FRICTION_NAMES]


def _one_blas_thread(function):
    """function run with BLAS on one thread: its matrices are small (at most 7 x 1000 rows by 91 columns), and a
    second thread spinning for a shared core made the pipeline five times slower on a loaded machine (measured)."""
    @functools.wraps(function)
    def limited(*args, **kwargs):
        with threadpoolctl.threadpool_limits(1, user_api="blas"):
            return function(*args, **kwargs)
    return limited


def _argument(declared, value, name: str):
    """A number argument through the boundary's conversion (TypeError for a wrong type, numpy scalars and 0-d
    arrays accepted), then its declared domain (_SECTIONS)."""
    if declared.kind == "integer":
        return declared.read(value, name)
    x = _core._real_array(value, name)
    if x.ndim != 0:
        raise ValueError(f"{name}: expected one number, got shape {x.shape}")
    return declared.read(float(x), name)


def _finite_result(name: str, *arrays) -> None:
    """Refuses a result that overflowed (inputs finite but too large for the arithmetic)."""
    if not all(np.isfinite(a).all() for a in arrays):
        raise ValueError(f"{name}: the result is not finite (the input's magnitudes overflow)")


def _rows(Y: np.ndarray) -> np.ndarray:
    """A regressor batch (..., n, p) stacked into rows (N n, p)."""
    return Y.reshape(-1, Y.shape[-1])


# ---- 1. base parameters -------------------------------------------------------------------------------------
@dataclass(frozen=True)
class BaseParameters:
    """The identifiable combinations of the parameters: pi_b = pi_1 + K_d pi_2 = K pi.

    independent: the columns of Y kept (pi_1, the first n_b pivots of the QR), dependent: the others
    (pi_2: combinations of the kept ones, or columns that are zero at every state); Y_b = Y[..., independent]
    and Y pi = Y_b pi_b at every state."""
    names: tuple[str, ...]      # of all 13 n parameters
    independent: np.ndarray     # (n_b,) column indices
    dependent: np.ndarray       # (13 n - n_b,) column indices
    K_d: np.ndarray             # (n_b, 13 n - n_b)
    tolerance: float            # |R_ii| <= tolerance |R_00| counts as zero
    diagonal: np.ndarray        # |R_ii| / |R_00| of the pivoted QR, all 13 n (the rank gap)

    @property
    def count(self) -> int:
        return int(self.independent.size)

    @property
    def K(self) -> np.ndarray:
        """(n_b, 13 n) with pi_b = K pi."""
        K = np.zeros((self.count, len(self.names)))
        K[:, self.independent] = np.eye(self.count)
        K[:, self.dependent] = self.K_d
        return K

    @property
    def base_names(self) -> list[str]:
        return [self.names[i] for i in self.independent]

    def of(self, pi: np.ndarray) -> np.ndarray:
        """pi_b of full parameter vectors pi (..., 13 n)."""
        return np.asarray(pi, dtype=float) @ self.K.T

    def regressor(self, Y: np.ndarray) -> np.ndarray:
        """Y_b (..., n, n_b) of a regressor batch (..., n, 13 n)."""
        return Y[..., self.independent]

    def groupings(self, threshold: float = 1e-9) -> list[str]:
        """Readable pi_b entries that combine several parameters ('link_3.Izz + link_4.Iyy - 0.328 link_4.mz'),
        then the parameters that no joint torque depends on. Coefficients below threshold are left out."""
        lines = []
        for row, i in enumerate(self.independent):
            terms = [(c, self.names[j]) for c, j in zip(self.K_d[row], self.dependent) if abs(c) > threshold]
            if terms:
                lines.append(self.names[i] + "".join(
                    f" {'+' if c > 0 else '-'} {'' if math.isclose(abs(c), 1.0) else f'{abs(c):.4g} '}{name}"
                    for c, name in terms))
        unused = [self.names[j] for col, j in enumerate(self.dependent) if np.all(np.abs(self.K_d[:, col]) <= threshold)]
        if unused:
            lines.append("not identifiable (no torque depends on them): " + ", ".join(unused))
        return lines


def random_states(arm: Arm, samples: int, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(q, qd, qdd), each (samples, n): uniform inside the position (at most +-pi), velocity and acceleration
    limits (velocities down to zero, where the Stribeck term acts)."""
    samples = _argument(_SECTIONS["base_parameters"]["samples"], samples, "samples")
    rng = np.random.default_rng(_argument(_SEED, seed, "seed"))
    lower, upper = arm.joint_limits
    shape = (int(samples), arm.dof)
    q = rng.uniform(np.maximum(lower, -np.pi), np.minimum(upper, np.pi), shape)
    return q, rng.uniform(-1, 1, shape) * arm.velocity_limits, rng.uniform(-1, 1, shape) * arm.acceleration_limits


def base_parameters(arm: Arm, samples: int, seed: int, tolerance: float) -> BaseParameters:
    """The base parameters of `arm` (Gautier 1991): QR with column pivoting (scipy.linalg.qr) of the regressor
    (smooth friction, as simulated) stacked at `samples` random states (random_states); a column whose |R_ii|
    is at most tolerance |R_00| is a combination of the pivots before it. tolerance in (0, 1)."""
    tolerance = _argument(_SECTIONS["base_parameters"]["tolerance"], tolerance, "tolerance")
    W = _rows(arm.regressor(*random_states(arm, samples, seed), smooth=True))
    if W.shape[0] < W.shape[1]:
        raise ValueError(f"samples: {samples} states give {W.shape[0]} rows for {W.shape[1]} parameters; "
                         f"need at least {-(-W.shape[1] // arm.dof)}")
    _, R, perm = scipy.linalg.qr(W, mode="economic", pivoting=True)
    diagonal = np.abs(np.diag(R)) / abs(R[0, 0])
    rank = int(np.sum(diagonal > tolerance))
    K_d = scipy.linalg.solve_triangular(R[:rank, :rank], R[:rank, rank:])
    K_d[np.abs(K_d) < 1e-12 * max(1.0, np.abs(K_d).max(initial=0.0))] = 0.0  # rounding of exact zeros
    return BaseParameters(tuple(parameter_names(arm)), perm[:rank].copy(), perm[rank:].copy(), K_d,
                          float(tolerance), diagonal)


# ---- 2. exciting trajectories -------------------------------------------------------------------------------
@dataclass(frozen=True)
class FourierTrajectory:
    """q_j(t) = q_j0 + sum_l a_jl / (w l) sin(w l t) - b_jl / (w l) cos(w l t), w = 2 pi / period
    (Swevers et al. 1997, eq. 3): periodic, with analytic velocity and acceleration."""
    period: float          # [s]
    offset: np.ndarray     # (n,) q_0 [rad]
    a: np.ndarray          # (n, L) [rad/s]
    b: np.ndarray          # (n, L) [rad/s]

    def __post_init__(self):
        if not (isinstance(self.period, (int, float)) and math.isfinite(self.period) and self.period > 0):
            raise ValueError(f"period: expected a finite number > 0 s, got {self.period!r}")
        a, b, offset = (np.asarray(x, dtype=float) for x in (self.a, self.b, self.offset))
        if a.ndim != 2 or b.shape != a.shape or offset.shape != a.shape[:1]:
            raise ValueError(f"a, b: expected (n, L) arrays and offset (n,), got {a.shape}, {b.shape}, {offset.shape}")
        if not (np.isfinite(a).all() and np.isfinite(b).all() and np.isfinite(offset).all()):
            raise ValueError("a, b, offset: must be finite")
        object.__setattr__(self, "a", a), object.__setattr__(self, "b", b), object.__setattr__(self, "offset", offset)

    @property
    def harmonics(self) -> int:
        return self.a.shape[1]

    def vector(self) -> np.ndarray:
        """The coefficients as one vector: per joint [q_0, a_1..a_L, b_1..b_L]."""
        return np.concatenate([self.offset[:, None], self.a, self.b], axis=1).ravel()

    def with_vector(self, x: np.ndarray) -> "FourierTrajectory":
        x = np.asarray(x, dtype=float).reshape(self.offset.size, 1 + 2 * self.harmonics)
        L = self.harmonics
        return FourierTrajectory(self.period, x[:, 0], x[:, 1:1 + L], x[:, 1 + L:])

    def basis(self, t: np.ndarray) -> np.ndarray:
        """(3, T, 1 + 2 L): rows of q, qd, qdd per sample, linear in one joint's [q_0, a, b]."""
        t = np.asarray(t, dtype=float).reshape(-1, 1)
        w = 2 * np.pi / self.period
        wl = w * np.arange(1, self.harmonics + 1)
        s, c = np.sin(wl * t), np.cos(wl * t)
        one, zero = np.ones_like(t), np.zeros_like(t)
        return np.stack([np.hstack([one, s / wl, -c / wl]), np.hstack([zero, c, s]),
                         np.hstack([zero, -s * wl, c * wl])])

    def sample(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(q, qd, qdd), each (T, n), at times t [s]."""
        x = self.vector().reshape(self.offset.size, -1)
        q, qd, qdd = self.basis(t) @ x.T
        return q, qd, qdd


@dataclass(frozen=True)
class Workspace:
    """Where the flange may go (base frame): above the deck the arm is mounted on, away from its first module."""
    min_height: float  # flange z > min_height [m]
    min_radius: float  # flange distance from the base's z axis > min_radius [m]

    def __post_init__(self):
        _fields(self, "workspace")

    def margins(self, arm: Arm, q: np.ndarray) -> np.ndarray:
        """(T, 2): height - min_height and radius - min_radius of the flange at configurations q (T, n)."""
        p = arm.fk(q)[:, :3, 3]
        return np.stack([p[:, 2] - self.min_height, np.hypot(p[:, 0], p[:, 1]) - self.min_radius], axis=1)


def check_trajectory(arm: Arm, trajectory: FourierTrajectory, workspace: Workspace, dt: float) -> None:
    """Refuses (ValueError naming the joint, the limit and the time) a trajectory that leaves the joint position,
    velocity or acceleration limits of the model or the workspace, sampled every dt over one period."""
    if trajectory.offset.size != arm.dof:
        raise ValueError(f"trajectory: {trajectory.offset.size} joints, the arm has {arm.dof}")
    dt = _argument(_SECTIONS["run"]["dt"], dt, "dt")
    if trajectory.period / dt > 1e7:
        raise ValueError(f"dt: {dt:g} s gives more than 1e7 samples of the {trajectory.period:g} s period")
    t = np.arange(0.0, trajectory.period, dt)
    q, qd, qdd = trajectory.sample(t)
    lower, upper = arm.joint_limits
    checks = [("position", q, lower, upper, "rad"), ("velocity", qd, -arm.velocity_limits, arm.velocity_limits, "rad/s"),
              ("acceleration", qdd, -arm.acceleration_limits, arm.acceleration_limits, "rad/s^2")]
    for kind, x, lo, hi, unit in checks:
        bad = (x < lo) | (x > hi)
        if bad.any():
            k, j = np.argwhere(bad)[0]
            limit = lo[j] if x[k, j] < lo[j] else hi[j]
            raise ValueError(f"trajectory: {arm.joint_names[j]} {kind} {x[k, j]:.4g} {unit} exceeds its limit "
                             f"{limit:.4g} {unit} at t = {t[k]:.3f} s")
    margins = workspace.margins(arm, q)
    for col, (what, limit) in enumerate([("height", workspace.min_height), ("distance from the base axis",
                                                                             workspace.min_radius)]):
        if (margins[:, col] <= 0).any():
            k = int(np.argmax(margins[:, col] <= 0))
            raise ValueError(f"trajectory: flange {what} {margins[k, col] + limit:.4g} m is not above the workspace's "
                             f"{limit:.4g} m at t = {t[k]:.3f} s")


def singular_values(arm: Arm, basis: BaseParameters, trajectory: FourierTrajectory, samples: int) -> np.ndarray:
    """Singular values (descending) of the base regressor Y_b stacked at `samples` instants of one period."""
    t = np.linspace(0.0, trajectory.period, samples, endpoint=False)
    Y = _rows(basis.regressor(arm.regressor(*trajectory.sample(t), smooth=True)))
    # The singular values of R (Y = Q R) are Y's: an SVD of n_b x n_b instead of (samples n) x n_b.
    return np.linalg.svd(np.linalg.qr(Y, mode="r"), compute_uv=False)


def condition_number(arm: Arm, basis: BaseParameters, trajectory: FourierTrajectory, samples: int) -> float:
    """cond(Y_b) of the base regressor stacked at `samples` instants of one period (the criterion of
    Swevers et al. 1997, sec. 4)."""
    s = singular_values(arm, basis, trajectory, samples)
    return float(s[0] / s[-1]) if s[-1] > 0 else math.inf


@dataclass(frozen=True)
class ExcitationOptions:
    """[arm.excitation] of data/identification.toml."""
    period: float           # [s] fundamental period
    harmonics: int          # L
    samples: int            # instants per period of the criterion and of the constraints
    limit_fraction: float   # the optimiser keeps |qd|, |qdd| and the position range within this of the limits
    maxiter: int            # SLSQP iterations
    home: tuple             # q_0 of the initial guess [rad]

    def __post_init__(self):
        _fields(self, "excitation")
        home = _core._real_array(self.home, "home")
        object.__setattr__(self, "home", tuple(_JOINT_VECTORS["excitation"]["home"].vector(home, "home", home.size)))


def random_trajectory(arm: Arm, options: ExcitationOptions, workspace: Workspace, seed: int) -> FourierTrajectory:
    """A feasible Fourier trajectory about options.home with random coefficients (decaying as 1/l), scaled to
    options.limit_fraction of the velocity and acceleration limits and shrunk until it stays in the workspace."""
    home = np.asarray(options.home, dtype=float)
    if home.shape != (arm.dof,):
        raise ValueError(f"home: expected {arm.dof} joint angles, got {options.home!r}")
    rng = np.random.default_rng(_argument(_SEED, seed, "seed"))
    L = options.harmonics
    traj = FourierTrajectory(options.period, home, rng.uniform(-1, 1, (arm.dof, L)) / np.arange(1, L + 1),
                             rng.uniform(-1, 1, (arm.dof, L)) / np.arange(1, L + 1))
    t = np.linspace(0.0, options.period, options.samples, endpoint=False)
    _, qd, qdd = traj.sample(t)
    ratio = np.maximum(np.abs(qd).max(0) / arm.velocity_limits, np.abs(qdd).max(0) / arm.acceleration_limits)
    scale = options.limit_fraction / ratio  # per joint
    for _ in range(30):
        candidate = FourierTrajectory(options.period, home, traj.a * scale[:, None], traj.b * scale[:, None])
        try:
            check_trajectory(arm, candidate, workspace, options.period / (10 * options.samples))
            return candidate
        except ValueError:
            scale *= 0.8
    raise ValueError(f"home: no random trajectory about {home.tolist()} stays in the limits and the workspace")


def _joint_constraints(arm: Arm, traj: FourierTrajectory, t: np.ndarray, fraction: float):
    """(A, b) with A x <= b the position, velocity and acceleration limits (x = traj.vector()) at times t."""
    G = traj.basis(t)  # (3, T, 1 + 2L)
    n, width = arm.dof, G.shape[2]
    lower, upper = arm.joint_limits
    centre, half = (upper + lower) / 2, (upper - lower) / 2 * fraction
    bounds = [(centre - half, centre + half), (-fraction * arm.velocity_limits, fraction * arm.velocity_limits),
              (-fraction * arm.acceleration_limits, fraction * arm.acceleration_limits)]
    A, b = [], []
    for k, (lo, hi) in enumerate(bounds):
        for j in range(n):
            if not (np.isfinite(lo[j]) and np.isfinite(hi[j])):
                continue
            block = np.zeros((G.shape[1], n * width))
            block[:, j * width:(j + 1) * width] = G[k]
            A += [block, -block]
            b += [np.full(G.shape[1], hi[j]), np.full(G.shape[1], -lo[j])]
    return np.vstack(A), np.concatenate(b)


@_one_blas_thread
def optimise_excitation(arm: Arm, basis: BaseParameters, options: ExcitationOptions, workspace: Workspace,
                        seed: int) -> tuple[FourierTrajectory, FourierTrajectory, dict]:
    """(initial, optimised, report): the random_trajectory of `seed`, then its coefficients optimised by SLSQP
    (scipy.optimize.minimize) for log cond(Y_b) (condition_number) under the joint limits (linear in the
    coefficients) and the workspace (the flange, at the same instants). report: cond before and after, the
    optimiser's message."""
    initial = random_trajectory(arm, options, workspace, seed)
    t = np.linspace(0.0, options.period, options.samples, endpoint=False)
    A, b = _joint_constraints(arm, initial, t, options.limit_fraction)

    def cost(x):
        c = condition_number(arm, basis, initial.with_vector(x), options.samples)
        return math.log(c) if math.isfinite(c) else 1e3

    def workspace_margin(x):
        return workspace.margins(arm, initial.with_vector(x).sample(t)[0]).ravel()

    result = scipy.optimize.minimize(
        cost, initial.vector(), method="SLSQP",
        constraints=[{"type": "ineq", "fun": lambda x: b - A @ x, "jac": lambda x: -A},
                     {"type": "ineq", "fun": workspace_margin}],
        options={"maxiter": options.maxiter})
    optimised = initial.with_vector(result.x)
    try:  # SLSQP may end slightly outside between its iterates: keep the initial one then
        check_trajectory(arm, optimised, workspace, options.period / (10 * options.samples))
    except ValueError:
        optimised = initial
    report = {"condition_number_initial": condition_number(arm, basis, initial, options.samples),
              "condition_number_optimised": condition_number(arm, basis, optimised, options.samples),
              "optimiser": f"{result.message} ({result.nit} iterations)"}
    return initial, optimised, report


# ---- 3. measurements ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Sensors:
    """The measurement chain of one joint module (values: data/identification.toml, with their sources)."""
    encoder_resolution: float     # [rad] quantisation step of the joint position
    torque_noise_std: tuple       # (n,) [N m] white noise on the joint torque (motor current x torque constant)
    filter_order: int             # Butterworth low-pass order (applied forwards and backwards: zero phase)
    cutoff_hz: float              # [Hz]
    decimation: int               # keep every decimation-th filtered sample
    seed: int                     # of the torque noise

    def __post_init__(self):
        _fields(self, "sensors")
        std = _core._real_array(self.torque_noise_std, "torque_noise_std")
        object.__setattr__(self, "torque_noise_std", tuple(Domain.non_negative().vector(std, "torque_noise_std",
                                                                                        std.size)))
        object.__setattr__(self, "seed", _SEED.read(self.seed, "seed"))


@dataclass(frozen=True)
class Measurement:
    """Filtered samples of one run: the regressor's inputs and the torques, each (N, n) (t: (N,))."""
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    tau: np.ndarray


def simulate(truth: Arm, model: Arm, trajectory: FourierTrajectory, duration: float, dt: float,
             natural_frequency, damping) -> dict:
    """The true arm (the C++ ArmPlant: smooth friction, RK4 at dt) following `trajectory` from its initial state
    under computed torque (3.60)-(3.61) with friction compensation on `model`, K_P = w^2, K_D = 2 zeta w, the torque
    held over each period and the law evaluated at mid-period (control/arm/computed_torque.hpp): the sampled
    reference's experiment of experiments/arm_tracking.hpp (run_arm_joint_tracking). Returns t (T,), q, qd,
    tau (T, n): the true state and the applied torque at each sample. A demanded torque beyond the peak (the
    plant would saturate it) is refused: the trajectory is too fast."""
    steps = int(round(duration / dt))
    t = np.arange(steps) * dt
    controller = _core.experiments.ArmControllerOptions.from_dict(
        {"kind": "computed_torque", "natural_frequency": list(np.broadcast_to(natural_frequency, truth.dof)),
         "damping": list(np.broadcast_to(damping, truth.dof)), "friction_compensation": True,
         "hold_compensation": True}, "run")
    run = _core.experiments.run_arm_joint_tracking(truth, model, *trajectory.sample(t), t0=0.0, dt=dt,
                                                   controller=controller,
                                                   simulation=_core.sim.SimulationOptions.from_dict(
                                                       {"duration": duration, "dt": dt}, "run"))
    if run.status != "ok":
        raise ValueError(f"run: the simulation diverged (non-finite state) by t = {run.t_end:.3f} s")
    log = run.log
    over = np.abs(log["tau_demand"]) > truth.torque_limits
    if over.any():
        k, j = np.argwhere(over)[0]
        raise ValueError(f"trajectory: {truth.joint_names[j]} demands {log['tau_demand'][k, j]:.4g} N m beyond its "
                         f"peak {truth.torque_limits[j]:.4g} N m at t = {log['t'][k]:.3f} s")
    return {key: log[key] for key in ("t", "q", "qd", "tau")}


def sense(log: dict, sensors: Sensors) -> dict:
    """What the sensors record of a simulate() log: t, q quantised to the encoder resolution, tau with noise."""
    rng = np.random.default_rng(sensors.seed)
    q = np.round(log["q"] / sensors.encoder_resolution) * sensors.encoder_resolution
    tau = log["tau"] + rng.standard_normal(log["tau"].shape) * np.asarray(sensors.torque_noise_std)
    return {"t": log["t"], "q": q, "tau": tau}


def process(recorded: dict, sensors: Sensors, period: float) -> Measurement:
    """The regressor's inputs from samples recorded at a constant period along a periodic trajectory (t, q, tau;
    a whole number of periods of `period` s): q and tau averaged over the periods (the noise falls as
    1/sqrt(periods); Swevers et al. 1997, sec. 5), then low-pass filtered forwards and backwards
    (scipy.signal.sosfiltfilt: the Butterworth filter of sensors.filter_order and cutoff_hz applied twice, zero
    phase, so that q, its derivatives and tau stay aligned) over the averaged period repeated three times (the
    middle one kept: no edge transients), qd and qdd by periodic central differences of the filtered q; every
    decimation-th sample of the period kept. A non-finite sample is refused, naming it."""
    t, q, tau = (np.asarray(recorded[k], dtype=float) for k in ("t", "q", "tau"))
    for key, x in (("t", t), ("q", q), ("tau", tau)):
        bad = ~np.isfinite(x.reshape(len(x), -1)).all(axis=1)
        if bad.any():
            k = int(np.argmax(bad))
            raise ValueError(f"measurement: {key} of sample {k} is not finite ({x[k].tolist()})")
    if len(t) < 2 or not np.allclose(np.diff(t), t[1] - t[0], rtol=1e-6, atol=0):
        raise ValueError("measurement: t must have at least 2 samples at a constant period")
    dt = float(t[1] - t[0])
    period = _argument(_SECTIONS["excitation"]["period"], period, "period")
    if period / dt > len(t):
        raise ValueError(f"period: {period:g} s is longer than the {len(t)} samples of {dt:g} s")
    per = int(round(period / dt))
    if per < 2 or len(t) % per:
        raise ValueError(f"period: {len(t)} samples of {dt:g} s are not a whole number of periods of {period} s")
    q_avg, tau_avg = (x.reshape(-1, per, x.shape[1]).mean(axis=0) for x in (q, tau))
    q_f, tau_f = (zero_phase_low_pass(np.tile(x, (3, 1)), dt, sensors.cutoff_hz, sensors.filter_order,
                                      "cutoff_hz")[per:2 * per] for x in (q_avg, tau_avg))
    qd = (np.roll(q_f, -1, axis=0) - np.roll(q_f, 1, axis=0)) / (2 * dt)
    qdd = (np.roll(q_f, -1, axis=0) - 2 * q_f + np.roll(q_f, 1, axis=0)) / dt ** 2
    keep = slice(0, per, sensors.decimation)
    return Measurement(t[:per][keep], q_f[keep], qd[keep], qdd[keep], tau_f[keep])


# ---- 4. estimators ------------------------------------------------------------------------------------------
class RankDeficientError(ValueError):
    """The trajectory does not excite every base parameter: `directions` lists the unidentifiable combinations
    (unit vectors over the base parameters, with their singular values relative to the largest)."""

    def __init__(self, message: str, directions: list[dict]):
        super().__init__(message)
        self.directions = directions


def excitation(basis: BaseParameters, Y_b: np.ndarray, tolerance: float) -> np.ndarray:
    """Singular values of the column-equilibrated base regressor (each column over its norm), relative to the
    largest. Raises RankDeficientError if one is at most `tolerance` (or a column is zero): those directions of
    pi_b do not change the torques along the trajectory, so no estimate of them is returned."""
    tolerance = _argument(_SECTIONS["estimation"]["rank_tolerance"], tolerance, "tolerance")
    Y_b = _core._real_array(Y_b, "Y_b")
    if Y_b.ndim < 2 or Y_b.shape[-1] != basis.count or Y_b.size < basis.count ** 2:
        raise ValueError(f"Y_b: expected (..., n, {basis.count}) with at least {basis.count} rows, got {Y_b.shape}")
    A = _rows(Y_b)
    norms = np.linalg.norm(A, axis=0)
    _finite_result("Y_b", norms)
    scale = np.where(norms > 0, norms, 1.0)
    _, s, Vt = np.linalg.svd(A / scale, full_matrices=False)
    s = s / s[0]
    weak = np.flatnonzero((s <= tolerance) | ~np.isfinite(s))
    zero = np.flatnonzero(norms == 0)
    if weak.size or zero.size:
        names = basis.base_names
        directions = [{"relative_singular_value": float(s[i]),
                       "combination": {names[j]: float(Vt[i, j]) for j in np.argsort(-np.abs(Vt[i]))
                                       if abs(Vt[i, j]) > 0.1}} for i in weak]
        described = "; ".join(" ".join(f"{c:+.2f} {k}" for k, c in d["combination"].items()) for d in directions)
        raise RankDeficientError(
            f"regressor: rank {A.shape[1] - weak.size} of {A.shape[1]} base parameters along this trajectory "
            f"(relative singular value <= {tolerance:g}); unidentifiable: {described}"
            + (f"; zero columns: {[names[j] for j in zero]}" if zero.size else ""), directions)
    return s


@dataclass(frozen=True)
class Estimate:
    """An estimate of the base parameters with its confidence intervals (residual covariance)."""
    method: str
    base: np.ndarray              # pi_b (n_b,)
    half_width: np.ndarray        # (n_b,) of the confidence interval pi_b +- half_width
    std: np.ndarray               # (n_b,) standard deviations
    residual_std: np.ndarray      # (n,) per joint [N m]
    confidence: float
    parameters: np.ndarray | None = None  # all 13 n parameters (the physically consistent estimate only)
    report: dict = field(default_factory=dict)


def _covariance_estimate(method, A, b, x, row_joint, n, confidence, weights_std, **extra) -> Estimate:
    """The estimate x of min |A x - b| with cov = s^2 (A^T A)^-1, s^2 = |A x - b|^2 / (rows - n_b)."""
    r = A @ x - b
    s2 = r @ r / (A.shape[0] - A.shape[1])
    cov = s2 * np.linalg.inv(A.T @ A)
    std = np.sqrt(np.diag(cov))
    z = scipy.stats.norm.ppf(0.5 + confidence / 2)
    raw = r * weights_std[row_joint]
    residual = np.sqrt(np.array([np.mean(raw[row_joint == j] ** 2) for j in range(n)]))
    return Estimate(method, x, z * std, std, residual, confidence, **extra)


def least_squares(Y_b: np.ndarray, tau: np.ndarray, joint_std: np.ndarray | None, confidence: float) -> Estimate:
    """Ordinary (joint_std None) or weighted least squares of tau (N, n) = Y_b (N, n, n_b) pi_b, each joint's rows
    divided by its noise std joint_std (n,) (Gautier 1997)."""
    confidence = _argument(_SECTIONS["estimation"]["confidence"], confidence, "confidence")
    Y_b, tau = _core._real_array(Y_b, "Y_b"), _core._real_array(tau, "tau")
    if Y_b.ndim != 3 or tau.shape != Y_b.shape[:2] or Y_b.shape[0] * Y_b.shape[1] <= Y_b.shape[2]:
        raise ValueError(f"Y_b, tau: expected (N, n, n_b) and (N, n) with N n > n_b, got {Y_b.shape} and {tau.shape}")
    N, n, _ = Y_b.shape
    w = np.ones(n) if joint_std is None else _core._real_array(joint_std, "joint_std")
    if not (w.shape == (n,) and np.all(w > 0)):
        raise ValueError(f"joint_std: expected {n} finite numbers > 0, got {joint_std!r}")
    row_joint = np.tile(np.arange(n), N)
    A = _rows(Y_b) / w[row_joint, None]
    b = tau.ravel() / w[row_joint]
    _finite_result("least squares", A.T @ A, A.T @ b)  # LAPACK is not given what overflows
    x = np.linalg.lstsq(A, b, rcond=None)[0]
    estimate = _covariance_estimate("OLS" if joint_std is None else "WLS", A, b, x, row_joint, n, confidence, w)
    _finite_result("least squares", estimate.base, estimate.half_width, estimate.residual_std)
    if not np.all(estimate.residual_std > 0):
        raise ValueError("least squares: a joint's residual is zero (fewer rows than parameters reach it)")
    return estimate


def weighted_least_squares(Y_b: np.ndarray, tau: np.ndarray, confidence: float) -> tuple[Estimate, Estimate]:
    """(OLS, WLS): the weights of the WLS are the per-joint residual std of the OLS (the noise of each joint)."""
    ols = least_squares(Y_b, tau, None, confidence)
    return ols, least_squares(Y_b, tau, ols.residual_std, confidence)


# The log-Cholesky parametrisation of a link's pseudo-inertia J = [[Sigma, h], [h^T, m]], Sigma = tr(I)/2 1 - I
# (Rucker & Wensing 2022, eq. 9): J = U U^T, U = e^alpha [[e^d1, s12, s13, t1], [0, e^d2, s23, t2],
# [0, 0, e^d3, t3], [0, 0, 0, 1]]; every theta in R^10 is a physically consistent link (J positive definite:
# m > 0, inertia about the CoM positive definite and obeying the triangle inequalities) and back.
def _pseudo_inertia(pi: np.ndarray) -> np.ndarray:
    """J (..., 4, 4) of link parameters pi (..., 10) in regressor order."""
    m, hx, hy, hz, ixx, ixy, iyy, ixz, iyz, izz = np.moveaxis(pi, -1, 0)
    inertia = np.stack([np.stack([ixx, ixy, ixz], -1), np.stack([ixy, iyy, iyz], -1),
                        np.stack([ixz, iyz, izz], -1)], -2)
    sigma = 0.5 * np.trace(inertia, axis1=-2, axis2=-1)[..., None, None] * np.eye(3) - inertia
    h = np.stack([hx, hy, hz], -1)
    top = np.concatenate([sigma, h[..., :, None]], -1)
    bottom = np.concatenate([h, m[..., None]], -1)[..., None, :]
    return np.concatenate([top, bottom], -2)


def _link_parameters(J: np.ndarray) -> np.ndarray:
    """pi (..., 10) of pseudo-inertias J (..., 4, 4)."""
    sigma, h, m = J[..., :3, :3], J[..., :3, 3], J[..., 3, 3]
    inertia = np.trace(sigma, axis1=-2, axis2=-1)[..., None, None] * np.eye(3) - sigma
    return np.stack([m, h[..., 0], h[..., 1], h[..., 2], inertia[..., 0, 0], inertia[..., 0, 1], inertia[..., 1, 1],
                     inertia[..., 0, 2], inertia[..., 1, 2], inertia[..., 2, 2]], -1)


def _theta_to_link(theta: np.ndarray) -> np.ndarray:
    alpha, d1, d2, d3, s12, s23, s13, t1, t2, t3 = np.moveaxis(theta, -1, 0)
    zero, one = np.zeros_like(alpha), np.ones_like(alpha)
    U = np.stack([np.stack([np.exp(d1), s12, s13, t1], -1), np.stack([zero, np.exp(d2), s23, t2], -1),
                  np.stack([zero, zero, np.exp(d3), t3], -1), np.stack([zero, zero, zero, one], -1)], -2)
    U = np.exp(alpha)[..., None, None] * U
    return _link_parameters(U @ np.swapaxes(U, -1, -2))


def _link_to_theta(pi: np.ndarray) -> np.ndarray:
    """theta of physically consistent link parameters: U = P chol(P J P) P (P the exchange matrix) is the
    upper-triangular factor of J = U U^T."""
    P = np.eye(4)[::-1]
    U = P @ np.linalg.cholesky(P @ _pseudo_inertia(pi) @ P) @ P
    ea = U[..., 3, 3]
    V = U / ea[..., None, None]
    return np.stack([np.log(ea), np.log(V[..., 0, 0]), np.log(V[..., 1, 1]), np.log(V[..., 2, 2]), V[..., 0, 1],
                     V[..., 1, 2], V[..., 0, 2], V[..., 0, 3], V[..., 1, 3], V[..., 2, 3]], -1)


def link_inertials(pi: np.ndarray, dof: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(mass (n,), com (n, 3) [m], inertia about the CoM (n, 3, 3)) of a parameter vector pi (13 n or 10 n),
    link-frame axes."""
    links = _links(pi, dof)
    m = links[:, 0]
    if not np.all(m > 0):
        raise ValueError(f"pi: link {int(np.argmax(~(m > 0))) + 1}'s mass must be > 0, got {m.tolist()}")
    J = _pseudo_inertia(links)
    com = links[:, 1:4] / m[:, None]
    origin = np.trace(J[:, :3, :3], axis1=1, axis2=2)[:, None, None] * np.eye(3) - J[:, :3, :3]
    shift = m[:, None, None] * (np.einsum("ni,ni->n", com, com)[:, None, None] * np.eye(3)
                                - com[:, :, None] * com[:, None, :])
    inertia = origin - shift
    _finite_result("pi", com, inertia)
    return m, com, inertia


def _links(pi, dof: int) -> np.ndarray:
    """(dof, 10) link parameters of pi (13 dof or 10 dof entries)."""
    pi = _core._real_array(pi, "pi")
    if isinstance(dof, bool) or not isinstance(dof, (int, np.integer)) or dof < 1 or pi.shape not in (
            (_I10 * dof,), (13 * dof,)):
        raise ValueError(f"pi, dof: expected 10 dof or 13 dof parameters for dof >= 1, got {pi.shape} for {dof!r}")
    return pi[:_I10 * dof].reshape(dof, _I10)


def physically_consistent(pi: np.ndarray, dof: int) -> bool:
    """Every link: m > 0, inertia about its CoM positive definite with principal moments obeying the triangle
    inequalities (each at most the sum of the others)."""
    if not np.all(_links(pi, dof)[:, 0] > 0):
        return False
    _, _, inertia = link_inertials(pi, dof)
    d = np.linalg.eigvalsh(inertia)  # ascending
    return bool(np.all(d[:, 0] > 0) and np.all(d[:, 2] <= d[:, 0] + d[:, 1]))


@_one_blas_thread
def consistent_estimate(prior: Arm, basis: BaseParameters, Y: np.ndarray, tau: np.ndarray, joint_std: np.ndarray,
                        prior_weight: float, confidence: float, max_evaluations: int) -> Estimate:
    """The physically consistent estimate of all 13 n parameters: per link the log-Cholesky theta (always
    consistent), per joint the friction coefficients (>= 0, bounds), minimising the weighted torque residual
    |(Y pi(theta) - tau) / joint_std|^2 + prior_weight |theta - theta_prior|^2 with
    scipy.optimize.least_squares (trust-region reflective), started from and regularised towards the `prior`
    model (the directions the data do not determine stay at the prior). Its base parameters' confidence
    intervals are those of the linearised weighted problem."""
    declared = _SECTIONS["estimation"]
    prior_weight = _argument(declared["prior_weight"], prior_weight, "prior_weight")
    confidence = _argument(declared["confidence"], confidence, "confidence")
    max_evaluations = _argument(declared["max_evaluations"], max_evaluations, "max_evaluations")
    n = prior.dof
    N = Y.shape[0]
    row_joint = np.tile(np.arange(n), N)
    w = np.asarray(joint_std, dtype=float)[row_joint]
    A = _rows(Y) / w[:, None]
    b = tau.ravel() / w
    # |A pi - b| = |R pi - Q^T b| + const (A = Q R): the solver works on 13 n rows instead of N n.
    Q, R = np.linalg.qr(A)
    Qb = Q.T @ b
    pi0 = prior.dynamic_parameters()
    x0 = np.concatenate([_link_to_theta(pi0[:_I10 * n].reshape(n, _I10)).ravel(), pi0[_I10 * n:]])
    m_theta = _I10 * n
    root = math.sqrt(prior_weight)

    def parameters(x):
        return np.concatenate([_theta_to_link(x[:m_theta].reshape(n, _I10)).ravel(), x[m_theta:]])

    def residual(x):
        return np.concatenate([R @ parameters(x) - Qb, root * (x - x0)])

    def jacobian(x):
        theta = x[:m_theta].reshape(n, _I10)
        step = 1e-6
        D = np.zeros((A.shape[1], x.size))
        for k in range(_I10):  # d pi_link / d theta_k, central differences of the closed form, all links at once
            e = np.zeros(_I10)
            e[k] = step
            d = (_theta_to_link(theta + e) - _theta_to_link(theta - e)) / (2 * step)  # (n, 10)
            for link in range(n):
                D[_I10 * link:_I10 * (link + 1), _I10 * link + k] = d[link]
        D[m_theta:, m_theta:] = np.eye(x.size - m_theta)
        return np.vstack([R @ D, root * np.eye(x.size)])

    lower = np.concatenate([np.full(m_theta, -np.inf), np.zeros(x0.size - m_theta)])
    x0 = np.maximum(x0, lower + 1e-9)
    result = scipy.optimize.least_squares(residual, x0, jac=jacobian, bounds=(lower, np.inf), method="trf",
                                          x_scale="jac", max_nfev=max_evaluations)
    pi = parameters(result.x)
    pi_b = basis.of(pi)
    Ab = basis.regressor(A)  # the weighted rows restricted to the base columns
    estimate = _covariance_estimate("physically consistent", Ab, b, pi_b, row_joint, n, confidence,
                                    np.asarray(joint_std, dtype=float), parameters=pi,
                                    report={"optimiser": f"{result.message} ({result.nfev} evaluations)"})
    return estimate


# ---- 5. validation and write-back ---------------------------------------------------------------------------
def torque_rel_rms(predicted: np.ndarray, measured: np.ndarray) -> np.ndarray:
    """Per joint RMS(predicted - measured) / RMS(measured), over the samples (N, n)."""
    p, m = _core._real_array(predicted, "predicted"), _core._real_array(measured, "measured")
    if p.ndim != 2 or p.shape != m.shape or len(p) == 0:
        raise ValueError(f"predicted, measured: expected two (N, n) arrays, N >= 1, got {p.shape} and {m.shape}")
    scale = max(np.abs(p).max(), np.abs(m).max())  # a ratio: computed on scaled values, which cannot overflow
    p, m = p / scale if scale > 0 else p, m / scale if scale > 0 else m
    reference = np.mean(m ** 2, axis=0)
    if not np.all(reference > 0):
        raise ValueError(f"measured: joint {int(np.argmax(~(reference > 0))) + 1}'s torque is zero throughout")
    ratio = np.sqrt(np.mean((p - m) ** 2, axis=0) / reference)
    _finite_result("torque_rel_rms", ratio)
    return ratio


def parameter_errors(basis: BaseParameters, estimate: Estimate, truth: np.ndarray,
                     max_relative_std: float) -> dict:
    """Each base parameter's error against the truth's pi_b (truth: the true 13 n parameters); identifiable:
    those the data determine to a relative standard deviation std / |estimate| <= max_relative_std (the criterion
    of Khalil & Dombre 2002, sec. 12.5; the others are combinations the trajectory barely excites)."""
    true_b = basis.of(truth)
    error = estimate.base - true_b
    identifiable = estimate.std <= max_relative_std * np.abs(estimate.base)
    relative = np.abs(error) / np.where(true_b != 0, np.abs(true_b), np.nan)
    chosen = relative[identifiable & np.isfinite(relative)]
    return {"true": true_b, "error": error, "relative_error": relative, "identifiable": identifiable,
            "max_relative_error_identifiable": float(chosen.max()) if chosen.size else math.nan,
            "within_confidence": np.abs(error) <= estimate.half_width}


def identified_config(nominal: dict, pi: np.ndarray, name: str) -> dict:
    """A data/lwa3.toml-layout configuration (nominal's geometry, limits and known friction velocities) with the
    links' mass, CoM and inertia about the CoM (`inertia`, link axes) and the friction coefficients of pi."""
    config = {k: v for k, v in nominal.items()}
    n = len(nominal["joints"])
    mass, com, inertia = link_inertials(pi, n)
    joints = []
    for j, (m, c, I) in enumerate(zip(mass, com, inertia)):
        joint = {k: v for k, v in nominal["joints"][j].items() if k != "connector_mass"}
        I = (I + I.T) / 2
        joint.update(motor_mass=float(m), com=[float(x) for x in c], inertia=[[float(x) for x in row] for row in I])
        joints.append(joint)
    friction = np.asarray(pi, dtype=float)[_I10 * n:].reshape(n, len(FRICTION_NAMES))
    config["friction"] = dict(nominal.get("friction", {}), viscous=friction[:, 0].tolist(),
                              coulomb=friction[:, 1].tolist(), static=friction[:, 2].tolist())
    config.update(name=name, joints=joints)
    return config


def write_toml(config: dict, path: str | os.PathLike, header: str) -> Path:
    """config as a TOML file (tomli_w) below the comment lines of `header`; Arm.from_toml reads it back."""
    path = Path(path)
    comment = "".join(f"# {line}\n".replace("# \n", "#\n") for line in header.splitlines())
    path.write_text(comment + tomli_w.dumps(config))
    return path


# ---- the pipeline -------------------------------------------------------------------------------------------
@dataclass
class ArmIdentification:
    """Everything one run of identify() found (the scenario's metrics and figures are read from it)."""
    basis: BaseParameters
    initial: FourierTrajectory
    trajectory: FourierTrajectory         # the optimised exciting trajectory
    heldout_trajectory: FourierTrajectory
    excitation_report: dict
    measurement: Measurement
    heldout: Measurement
    singular_values: np.ndarray           # of the equilibrated base regressor along the exciting trajectory
    estimates: dict                       # "OLS", "WLS", "physically consistent" -> Estimate
    heldout_rel_rms: dict                 # method -> (n,) relative RMS torque error on the held-out run
    errors: dict                          # method -> parameter_errors()
    truth: np.ndarray                     # the true 13 n parameters
    prior: np.ndarray                     # the nominal model's (start and regulariser of the consistent estimate)
    timings: dict = field(default_factory=dict)


def sensors_of(arm: Arm, table: dict, seed: int) -> Sensors:
    """Sensors from a [sensors] table: the torque noise as torque_noise_fraction of each joint's nominal torque."""
    table = read_section(table, "sensors", arm.dof, "")
    fraction = table.pop("torque_noise_fraction")
    return Sensors(torque_noise_std=tuple(fraction * arm.nominal_torque_limits), seed=seed, **table)


def measure(truth: Arm, model: Arm, trajectory: FourierTrajectory, workspace: Workspace, run: dict,
            sensors: Sensors) -> Measurement:
    """check_trajectory, then simulate 1 + run["periods"] periods, drop the first (the loop's transient from the
    model error) and process what the sensors record of the others."""
    run = read_section(run, "run", truth.dof, "")
    check_trajectory(truth, trajectory, workspace, run["dt"])
    log = simulate(truth, model, trajectory, (1 + run["periods"]) * trajectory.period, run["dt"],
                   run["natural_frequency"], run["damping"])
    first = int(round(trajectory.period / run["dt"]))
    recorded = sense({k: v[first:] for k, v in log.items()}, sensors)
    return process(recorded, sensors, trajectory.period)


@_one_blas_thread
def identify(truth: Arm, prior: Arm, settings: dict) -> ArmIdentification:
    """The whole arm pipeline of this module on the simulated `truth`, the `prior` (nominal) model being what the
    engineer starts from (its friction velocities, the controller of the runs, the consistent estimate's start).
    settings: the [arm] table of data/identification.toml (read_settings)."""
    settings = read_settings(settings, prior.dof)
    timings, clock = {}, time.perf_counter
    start = clock()
    bp = settings["base_parameters"]
    basis = base_parameters(prior, bp["samples"], settings["seed"], bp["tolerance"])
    timings["base_parameters_s"] = clock() - start
    excitation_options = ExcitationOptions(**{**settings["excitation"], "home": tuple(settings["excitation"]["home"])})
    workspace = Workspace(**settings["workspace"])
    start = clock()
    initial, trajectory, report = optimise_excitation(prior, basis, excitation_options, workspace, settings["seed"])
    timings["excitation_s"] = clock() - start
    start = clock()
    run = settings["run"]
    sensors = sensors_of(prior, settings["sensors"], settings["seed"])
    measurement = measure(truth, prior, trajectory, workspace, run, sensors)
    heldout_trajectory = random_trajectory(prior, excitation_options, workspace, settings["validation"]["seed"])
    heldout = measure(truth, prior, heldout_trajectory, workspace, run, replace(sensors, seed=sensors.seed + 1))
    timings["measurement_s"] = clock() - start
    start = clock()
    est = settings["estimation"]
    Y = prior.regressor(measurement.q, measurement.qd, measurement.qdd, smooth=True)
    Y_b = basis.regressor(Y)
    singular_values = excitation(basis, Y_b, est["rank_tolerance"])
    ols, wls = weighted_least_squares(Y_b, measurement.tau, est["confidence"])
    consistent = consistent_estimate(prior, basis, Y, measurement.tau, wls.residual_std, est["prior_weight"],
                                     est["confidence"], est["max_evaluations"])
    timings["estimation_s"] = clock() - start
    estimates = {e.method: e for e in (ols, wls, consistent)}
    Y_h = basis.regressor(prior.regressor(heldout.q, heldout.qd, heldout.qdd, smooth=True))
    truth_pi = truth.dynamic_parameters()
    return ArmIdentification(
        basis, initial, trajectory, heldout_trajectory, report, measurement, heldout, singular_values, estimates,
        {k: torque_rel_rms(Y_h @ e.base, heldout.tau) for k, e in estimates.items()},
        {k: parameter_errors(basis, e, truth_pi, est["max_relative_std"]) for k, e in estimates.items()},
        truth_pi, prior.dynamic_parameters(), timings)


def tracking_errors(truth: Arm, models: dict, trajectory: FourierTrajectory, run: dict) -> dict:
    """name -> max |q_d - q| per joint [rad] of computed torque on each model driving `truth` along `trajectory`
    for one period (simulate)."""
    run = read_section(run, "run", truth.dof, "")
    out = {}
    for name, model in models.items():
        log = simulate(truth, model, trajectory, trajectory.period, run["dt"], run["natural_frequency"], run["damping"])
        out[name] = np.abs(trajectory.sample(log["t"])[0] - log["q"]).max(axis=0)
    return out

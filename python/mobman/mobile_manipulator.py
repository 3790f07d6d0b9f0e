"""The arm on the skid-steer base as one robot: mobman.MobileManipulator.

Whole-body kinematics of the seed's nonholonomic mobile manipulator (§3.4):
q = [x, y, beta, q_a] (3.128-3.130), eta = [v, omega, qd_a] (3.134-3.137),
the end-effector in the world (3.131-3.133) and xi' = J_n(q) eta (3.138).
Frames and units: docs/mobile-manipulator.md. Arrays in, arrays out;
batches are leading dimensions (``mm.fk(Q)`` with Q (N, 10) gives (N, 4, 4)).
"""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from mobman import _core
from mobman.arm import DATA, Arm
from mobman.base import SkidSteer
from mobman.toml_file import parse_toml, read_toml

_TOP_KEYS = {"name", "arm", "base", "mount", "base_body", "limits"}


class MobileManipulator(_core.MobileManipulator):
    """An arm (mobman.Arm) on a skid-steer base (mobman.SkidSteer) through a fixed mount.

    ``mm.arm`` and ``mm.base`` are the parts, ``mm.mount`` (4, 4) the arm's base
    frame in the base frame B (on the ground below the base's centre of mass,
    x forward, z up). The base moves as the skid-steer constraint allows:
    lateral body velocity -x_ICR omega (x_ICR of the base's parameters).
    """

    @classmethod
    def lwa3_rmp400(cls) -> "MobileManipulator":
        """The seed's robot: the LWA3 on the RMP400 (data/lwa3_rmp400.toml)."""
        data = (DATA / "lwa3_rmp400.toml").read_bytes()
        return cls.from_config(parse_toml(data, "lwa3_rmp400.toml"), Path(str(DATA)), "lwa3_rmp400.toml")

    @classmethod
    def from_toml(cls, path: str | os.PathLike) -> "MobileManipulator":
        """A robot from a TOML file laid out as data/lwa3_rmp400.toml (the arm's and the
        base's files are found next to it, then among mobman's data files)."""
        path = Path(path)
        return cls.from_config(read_toml(path, os.fspath(path)), path.parent, os.fspath(path))

    @classmethod
    def from_config(cls, cfg: dict, folder: Path, where: str = "robot") -> "MobileManipulator":
        """A robot from the parsed tables of such a file; `folder` is where its part files are looked for first."""
        if not isinstance(cfg, dict):
            raise ValueError(f"{where}: expected a table")
        extra = sorted(set(cfg) - _TOP_KEYS)
        if extra:
            raise ValueError(f"{where}: unknown key(s) {extra}; allowed: {sorted(_TOP_KEYS)}")
        for key in ("arm", "base", "mount", "base_body", "limits"):
            if key not in cfg:
                raise ValueError(f"{where}: missing table [{key}]")
            if not isinstance(cfg[key], dict):
                raise ValueError(f"{where}.{key}: expected a table, got {cfg[key]!r}")
        name = cfg.get("name", "mobile_manipulator")
        if not isinstance(name, str):
            raise ValueError(f"{where}.name: expected a string, got {name!r}")
        arm = _arm(cfg["arm"], folder, f"{where}.arm")
        base = _base(cfg["base"], folder, f"{where}.base")
        mount = _mount(cfg["mount"], f"{where}.mount")
        body = _core.BaseBody.from_dict(cfg["base_body"], where=f"{where}.base_body")
        limits = _core.WholeBodyLimits.from_dict(cfg["limits"], where=f"{where}.limits")
        return cls(_core.MobileManipulator(arm, base, mount, body, limits, name))

    @property
    def arm(self) -> Arm:
        """The arm (a copy)."""
        return Arm(super().arm)

    @property
    def base(self) -> SkidSteer:
        """The base (a copy)."""
        return SkidSteer(super().base)

    # ---- coupled dynamics (docs/mobile-manipulator.md, "Coupled dynamics"):
    # nu = [v_x, v_y, omega, qd_a], the base's body-frame velocity of B's origin first.

    def with_payload(self, mass: float, com=(0.0, 0.0, 0.0), inertia=None) -> "MobileManipulator":
        """The robot holding a rigid payload at the flange: mass [kg], com (3,) [m] in the
        flange frame, inertia (3, 3) about its CoM [kg m^2] (None: a point mass).
        ValueError naming payload.<field> for a body that is not physical."""
        inertia = np.zeros((3, 3)) if inertia is None else inertia
        return type(self)(self._with_flange_payload(mass, com, inertia))

    def support(self, q, nu, nud) -> dict:
        """How the ground carries the robot at (q, nu, nud), each (..., 3 + dof):
        ``normal`` (..., 4) wheel loads N_1..N_4 [N] (rear-left, front-left, front-right,
        rear-right), ``lifted`` (..., 4) bool (a wheel that leaves the ground carries 0),
        ``zmp`` (..., 2) the zero-moment point in B [m], ``margin`` (...) its signed
        distance to the support rectangle [m] (negative: the robot tips; -inf: nothing
        presses the wheels on the ground), ``tipping`` (...) bool."""
        s = self._support(q, nu, nud)
        margin = np.where(s[..., 11] > 0.5, -np.inf, s[..., 10])
        return {"normal": s[..., 0:4], "lifted": s[..., 4:8] > 0.5, "zmp": s[..., 8:10],
                "margin": margin, "tipping": ~(margin >= 0.0)}

    def wheel_loads(self, q, nu, nud) -> np.ndarray:
        """Normal loads of the four wheels (..., 4) [N]: a rigid chassis on four equal
        springs, a wheel that would pull leaves the ground (``support`` says which)."""
        return self.support(q, nu, nud)["normal"]

    def tip_over_margin(self, q, nu, nud) -> np.ndarray:
        """Signed distance of the zero-moment point to the wheels' support rectangle (...)
        [m]: negative when the robot tips."""
        return self.support(q, nu, nud)["margin"]

    def effective_base_parameters(self, q_a, qd_a=None, payload: dict | None = None) -> dict:
        """The whole robot as the base carries it (seed 3.15-3.22, §4.1): ``mass`` [kg],
        ``com`` (..., 3) in B [m], ``yaw_inertia`` about B's vertical axis and
        ``yaw_inertia_about_com`` [kg m^2], ``yaw_inertia_rate`` along qd_a [kg m^2/s]
        (0 when qd_a is None). q_a (..., dof); payload: with_payload's keywords."""
        model = self.with_payload(**payload) if payload is not None else self
        q_a = _core._real_array(q_a, "q_a")
        qd_a = np.zeros_like(q_a) if qd_a is None else qd_a
        p = model._effective_base_parameters(q_a, qd_a)
        return {"mass": p[..., 0], "com": p[..., 1:4], "yaw_inertia": p[..., 4],
                "yaw_inertia_about_com": p[..., 5], "yaw_inertia_rate": p[..., 6]}

    def reduced_dynamics(self, q, eta, eta_dot=None):
        """The model under the skid-steer constraint (3.87), Mbar eta' + Cbar eta + Rbar =
        Bbar tau with tau = [tau_L, tau_R, tau_a]: returns (Mbar (..., n, n), Cbar eta
        (..., n), Rbar (..., n), Bbar (..., n, n)), n = 2 + dof. Rbar holds the ground
        resistance with the wheel loads at eta_dot (None: zero), gravity and joint friction."""
        eta = _core._real_array(eta, "eta")
        eta_dot = np.zeros_like(eta) if eta_dot is None else eta_dot
        n = self.input_size
        p = self._reduced_dynamics(q, eta, eta_dot)
        lead = p.shape[:-1]
        return (p[..., :n * n].reshape(lead + (n, n)), p[..., n * n:n * n + n],
                p[..., n * n + n:n * n + 2 * n], p[..., n * n + 2 * n:].reshape(lead + (n, n)))

    def plant(self, payload: dict | None = None) -> "_core.plants.WholeBodyPlant":
        """The coupled free-body plant of this robot (plants/whole_body_plant.hpp); payload: a
        FlangePayload's keys (mass, com, principal_inertia, pick_time, release_time)."""
        held = None if payload is None else _core.plants.FlangePayload.from_dict(payload, where="payload")
        return _core.plants.WholeBodyPlant(self, held)

    def simulate(self, duration: float, dt: float = 1e-3, *, controller=None, q0=None, nu0=None,
                 payload: dict | None = None, substeps: int = 1) -> dict:
        """Simulate the coupled plant for `duration` s: RK4 with `substeps` steps per period `dt`,
        the input held over each period (zero-order hold).

        ``controller(t, y) -> u`` is called once per period with the measurement y = {"q", "nu",
        "current"} and returns u (9,) = [u_L, u_R (side voltages [V]), tau_a (7, [N m])]; None
        leaves the robot to itself (zero inputs: the arm falls, the drive brakes through its
        back-EMF). q0 (10,) = [x, y, beta, q_a] and nu0 (10,) (body-frame base velocity, joint
        rates) default to zero. Returns arrays, one row per period: t, q, nu, current, input,
        wheel_load (4) [N], lifted (4, bool), tip_margin [m], energy [J], mass [kg] (with the
        payload while it is held), plus status ("ok", or "non_finite" when the state left
        double range and the run stopped) and t_end [s]."""
        duration, dt = _core._real_array(duration, "duration"), _core._real_array(dt, "dt")
        if not (duration.ndim == 0 and np.isfinite(duration) and duration > 0):
            raise ValueError(f"duration: must be a finite number > 0 s, got {duration}")
        if not (dt.ndim == 0 and np.isfinite(dt) and 0 < dt <= duration):
            raise ValueError(f"dt: must be a finite number in (0, duration], got {dt}")
        if not (isinstance(substeps, int) and 1 <= substeps <= 1000):
            raise ValueError(f"substeps: must be an integer in [1, 1000], got {substeps!r}")
        plant = self.plant(payload)
        n = self.configuration_size
        x = plant.state(np.zeros(n) if q0 is None else q0, np.zeros(n) if nu0 is None else nu0)
        periods = float(duration) / float(dt)
        if not periods <= _core.sim.MAX_STEPS:
            raise ValueError(f"duration, dt: {periods:.3g} periods, more than the loop's cap {_core.sim.MAX_STEPS}")
        steps = int(round(periods))
        names = ("t", "q", "nu", "current", "input", "wheel_load", "lifted", "tip_margin", "energy", "mass")
        log = {k: [] for k in names}
        status, t = "ok", 0.0
        for k in range(steps):
            t = k * float(dt)
            y = {"q": x[:n], "nu": np.concatenate([_body_velocity(x), x[n + 3:2 * n]]), "current": x[2 * n:]}
            u = np.zeros(self.input_size) if controller is None else _core._real_array(controller(t, y), "controller output")
            if u.shape != (self.input_size,):
                raise ValueError(f"controller output: expected shape ({self.input_size},), got {u.shape}")
            try:
                f = plant.forces(x, u, t)
                for name, value in (("t", t), ("q", y["q"]), ("nu", y["nu"]), ("current", y["current"]),
                                    ("input", u), ("wheel_load", f["wheel_load"]), ("lifted", f["lifted"]),
                                    ("tip_margin", f["tip_margin"]), ("energy", plant.energy(x, t))):
                    log[name].append(value)
                log["mass"].append(plant.mass_at(t))
                x = plant.advance(x, u, t, float(dt), substeps)
            except ValueError:
                status = "non_finite"
                break
        out = {name: np.array(values) for name, values in log.items()}
        out["lifted"] = out["lifted"].astype(bool).reshape(-1, 4)
        out["status"], out["t_end"] = status, len(log["t"]) * float(dt)
        return out

    def __repr__(self) -> str:
        return (f"MobileManipulator({self.name!r}, arm={self.arm.name!r} ({self.arm.dof} joints), "
                f"base mass={self.base.params['mass']:.1f} kg)")


def _part_file(table: dict, key: str, folder: Path, where: str) -> Path:
    value = table.get(key)
    if not isinstance(value, str) or not value:
        raise ValueError(f"{where}.{key}: expected a file name, got {value!r}")
    for candidate in (folder / value, Path(str(DATA)) / value):
        if candidate.is_file():
            return candidate
    raise ValueError(f"{where}.{key}: no file {value!r} in {os.fspath(folder)} or among mobman's data files")


def _only(table: dict, allowed: set, where: str) -> None:
    extra = sorted(set(table) - allowed)
    if extra:
        raise ValueError(f"{where}: unknown key(s) {extra}; allowed: {sorted(allowed)}")


def _arm(table: dict, folder: Path, where: str) -> Arm:
    """[arm]: dh = a DH data file (as data/lwa3.toml), or urdf = a file with base_link and tip_link."""
    if "dh" in table:
        _only(table, {"dh"}, where)
        path = _part_file(table, "dh", folder, where)
        return Arm.from_dh_config(read_toml(path, os.fspath(path)))
    _only(table, {"urdf", "base_link", "tip_link"}, where)
    path = _part_file(table, "urdf", folder, where)
    links = [table.get(k) for k in ("base_link", "tip_link")]
    for k, v in zip(("base_link", "tip_link"), links):
        if not isinstance(v, str):
            raise ValueError(f"{where}.{k}: expected a link name, got {v!r}")
    return Arm.from_urdf(path, *links)


def _base(table: dict, folder: Path, where: str) -> SkidSteer:
    _only(table, {"file"}, where)
    return SkidSteer.from_toml(_part_file(table, "file", folder, where))


def _mount(table: dict, where: str) -> np.ndarray:
    """[mount] xyz [m] and rpy [rad] (R = Rz(yaw) Ry(pitch) Rx(roll), as URDF) as a 4x4 transform."""
    _only(table, {"xyz", "rpy"}, where)
    for k in ("xyz", "rpy"):
        if k not in table:
            raise ValueError(f"{where}: missing key '{k}'")
    try:
        return _core.MobileManipulator.mount_from_xyz_rpy(table["xyz"], table["rpy"])
    except (TypeError, ValueError) as e:
        raise type(e)(f"{where}.{e}") from None


def _body_velocity(x: np.ndarray) -> np.ndarray:
    """[v_x, v_y, omega] of a WholeBodyPlant state (its base rates are world-frame)."""
    c, s = np.cos(x[2]), np.sin(x[2])
    return np.array([c * x[10] + s * x[11], -s * x[10] + c * x[11], x[12]])


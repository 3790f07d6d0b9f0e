"""The arm model seen from Python: mobman.Arm.

The kinematics methods (fk, frames, jacobian, com) are the C++ kernels of
mobman._core, bound directly; this module adds the constructors that read
files.
"""
from __future__ import annotations

import os
import tomllib
from importlib import resources

import numpy as np

from mobman import _core
from mobman.toml_file import read_toml

DATA = resources.files("mobman") / "data"


class Arm(_core.Arm):
    """Serial chain of revolute joints: geometry, inertial parameters, limits.

    Frames: every pose and vector is in the base frame unless a method says
    otherwise. Arrays in, arrays out; batches are leading dimensions
    (``arm.fk(Q)`` with ``Q`` of shape (N, dof) gives (N, 4, 4)).
    """

    @classmethod
    def lwa3(cls) -> "Arm":
        """The Schunk LWA3 of the seed (data/lwa3.toml: Tables 2.2-2.8, 3.1)."""
        with (DATA / "lwa3.toml").open("rb") as f:
            return cls.from_dh_config(tomllib.load(f))

    @classmethod
    def from_toml(cls, path: str | os.PathLike) -> "Arm":
        """Model from a TOML file laid out as data/lwa3.toml (e.g. one written by mobman.identification);
        a file that cannot be read or parsed raises ValueError naming it."""
        return cls.from_dh_config(read_toml(path, "arm"))

    @classmethod
    def from_dh_config(cls, cfg: dict) -> "Arm":
        """Model from a DH configuration laid out as data/lwa3.toml."""
        return cls(_dh_model_from_config(cfg))

    @classmethod
    def from_urdf(cls, path: str | os.PathLike, base_link: str, tip_link: str, *,
                  locked: dict[str, float] | None = None, include_below_tip: bool = True) -> "Arm":
        """Chain between two links of a URDF file (revolute, continuous and fixed joints).

        Each moving body includes what hangs off the chain below it, movable joints there
        locked at ``locked[name]`` (default 0) and merged rigidly; ``include_below_tip``
        (default True, because the hand and fingers are the real robot's mass) keeps what
        hangs below ``tip_link`` in the last body, False leaves it out (a tool modelled as
        a payload). For a base below the URDF's root, the joints above it are locked the
        same way and ``root_gravity`` is the root's gravity in the base frame (pass it as
        ``gravity=``). ``merged_links`` and ``locked_joints`` report what was taken.

        A path that cannot be read raises the OSError of the system (FileNotFoundError,
        IsADirectoryError, PermissionError, naming the path); a file that is not a valid
        model raises ValueError (mobman.ModelError) prefixed with the path, for bytes that
        are not UTF-8 text with their offset.
        """
        with open(path, "rb") as f:
            data = f.read()
        try:
            return cls(_core.Arm.from_urdf_string(data, base_link, tip_link, locked=locked,
                                                  include_below_tip=include_below_tip))
        except ValueError as e:
            raise type(e)(f"{os.fsdecode(path)}: {e}") from None

    @classmethod
    def from_urdf_string(cls, xml: str | bytes, base_link: str, tip_link: str, *,
                         locked: dict[str, float] | None = None, include_below_tip: bool = True) -> "Arm":
        """Chain between two links of a URDF document given as text (or its UTF-8 bytes); as from_urdf."""
        if isinstance(xml, str):
            # Lone surrogates pass into the bytes, for the loader to refuse with their offset.
            xml = xml.encode("utf-8", "surrogatepass")
        return cls(_core.Arm.from_urdf_string(xml, base_link, tip_link, locked=locked,
                                              include_below_tip=include_below_tip))

    def scaled(self, scaling) -> "Arm":
        """A perturbed copy (link masses, inertias, friction x the factors of a
        mobman.ModelScaling): a controller's belief in a model-mismatch study."""
        return type(self)(self._scaled(scaling))

    def with_friction_smoothing(self, smoothing_velocity: float) -> "Arm":
        """A copy whose smooth joint friction tanh(qd/delta) has delta = smoothing_velocity [rad/s]."""
        return type(self)(self._with_friction_smoothing(smoothing_velocity))

    def __repr__(self) -> str:
        return f"Arm({self.name!r}, dof={self.dof}, mass={self.mass:.3f} kg, {self.base_link!r} -> {self.tip_link!r})"


_JOINT_KEYS = {"name", "link", "module", "d", "a", "alpha_deg", "theta_offset_deg", "motor_mass",
               "connector_mass", "com", "inertia", "torque_nominal", "torque_peak", "lower", "upper"}
_MODULE_KEYS = {"diameter", "velocity_deg", "acceleration_deg"}
_TOP_KEYS = {"name", "base_link", "tip_link", "shape", "modules", "joints", "friction"}
# [friction] key -> joint dict key (one list entry per joint)
_FRICTION_KEYS = {"viscous": "viscous", "coulomb": "coulomb", "static": "static_friction",
                  "stribeck_velocity": "stribeck_velocity", "smoothing_velocity": "smoothing_velocity"}


def _require(table: dict, key: str, where: str):
    if key not in table:
        raise ValueError(f"{where}: missing key '{key}'")
    return table[key]


def _number(table: dict, key: str, where: str, default=None) -> float:
    value = table.get(key, default)
    if value is None:
        raise ValueError(f"{where}: missing key '{key}'")
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value):
        raise ValueError(f"{where}.{key}: expected a finite number, got {value!r}")
    return float(value)


def _unknown(table: dict, allowed: set, where: str) -> None:
    extra = sorted(set(table) - allowed)
    if extra:
        raise ValueError(f"{where}: unknown key(s) {extra}; allowed: {sorted(allowed)}")


def _friction_columns(table: dict, n: int) -> dict:
    """[friction]: each key a list of one finite number per joint (validated >= 0 in C++)."""
    _unknown(table, set(_FRICTION_KEYS), "friction")
    out = {}
    for key, values in table.items():
        if not isinstance(values, list) or len(values) != n:
            raise ValueError(f"friction.{key}: expected a list of {n} numbers (one per joint), got {values!r}")
        out[key] = [_number({key: v}, key, f"friction[{i}]") for i, v in enumerate(values)]
    return out


def _inertia(joint: dict, where: str, mass: float, diameter: float) -> np.ndarray:
    """The link's inertia about its CoM, link axes [kg m^2]: the joint's `inertia` (3 x 3, e.g. identified) if
    given (checked in C++: symmetric, positive definite, triangle inequalities), else the shape's: a solid
    cylinder, length = diameter, axis along the joint axis (z)."""
    if "inertia" not in joint:
        return _core.solid_cylinder_inertia(mass, diameter, diameter)
    try:
        inertia = np.array(joint["inertia"], dtype=float)
    except (TypeError, ValueError):
        inertia = None
    if inertia is None or inertia.shape != (3, 3) or not np.isfinite(inertia).all():
        raise ValueError(f"{where}.inertia: expected 3 rows of 3 finite numbers [kg m^2], got {joint['inertia']!r}")
    return inertia


def _dh_model_from_config(cfg: dict) -> _core.Arm:
    _unknown(cfg, _TOP_KEYS, "arm")
    shape = cfg.get("shape", "solid_cylinder_length_equals_diameter")
    if shape != "solid_cylinder_length_equals_diameter":
        raise ValueError(f"arm.shape: only 'solid_cylinder_length_equals_diameter' is supported, got {shape!r}")
    modules = _require(cfg, "modules", "arm")
    for mname, mod in modules.items():
        _unknown(mod, _MODULE_KEYS, f"modules.{mname}")
    dh, joints = [], []
    for i, j in enumerate(_require(cfg, "joints", "arm")):
        where = f"joints[{i}]"
        _unknown(j, _JOINT_KEYS, where)
        mod_name = _require(j, "module", where)
        if mod_name not in modules:
            raise ValueError(f"{where}.module: unknown module {mod_name!r}; known: {sorted(modules)}")
        mod = modules[mod_name]
        diameter = _number(mod, "diameter", f"modules.{mod_name}")
        if diameter <= 0:
            raise ValueError(f"modules.{mod_name}.diameter: must be > 0 m, got {diameter}")
        mass = _number(j, "motor_mass", where) + _number(j, "connector_mass", where, 0.0)
        com = np.asarray(_require(j, "com", where), dtype=float)
        if com.shape != (3,):
            raise ValueError(f"{where}.com: expected 3 numbers, got {j['com']!r}")
        inertia = _inertia(j, where, mass, diameter)
        dh.append([_number(j, "d", where), _number(j, "a", where, 0.0),
                   np.radians(_number(j, "alpha_deg", where)), np.radians(_number(j, "theta_offset_deg", where, 0.0))])
        joints.append(dict(
            name=str(_require(j, "name", where)), link=str(_require(j, "link", where)),
            mass=mass, com=com, inertia=inertia,
            lower=_number(j, "lower", where, -np.inf), upper=_number(j, "upper", where, np.inf),
            velocity=np.radians(_number(mod, "velocity_deg", f"modules.{mod_name}", np.inf)),
            acceleration=np.radians(_number(mod, "acceleration_deg", f"modules.{mod_name}", np.inf)),
            torque_nominal=_number(j, "torque_nominal", where, np.inf),
            torque_peak=_number(j, "torque_peak", where, np.inf),
        ))
    for key, values in _friction_columns(cfg.get("friction", {}), len(joints)).items():
        for j, v in zip(joints, values):
            j[_FRICTION_KEYS[key]] = v
    return _core.Arm.from_dh_table(str(cfg.get("name", "arm")), np.asarray(dh), joints,
                                   str(cfg.get("base_link", "base_link")), str(cfg.get("tip_link", "flange")))

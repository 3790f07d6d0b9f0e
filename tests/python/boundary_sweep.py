"""The sweep of test_array_boundary.py, run in a subprocess (a crash fails the test instead of killing pytest):
every bound function and method of mobman._core and its submodules, and the public methods of mobman.Arm and
mobman.SkidSteer, is found by enumeration and called from an example call (EXAMPLES) with each of its numeric
arguments replaced by every variant of _variants: every NumPy dtype, layout, shape, list and scalar form, non-finite
and huge values. Allowed outcomes: TypeError, ValueError or MemoryError, or a finite result; a dtype that converts
to float64 must give what the float64 array gives, a refused dtype a TypeError. Prints a JSON summary (the problems,
the functions found without an example, the count of inputs tried)."""
from __future__ import annotations

import inspect
import json
import math
import resource
import sys
import warnings
from types import SimpleNamespace

import numpy as np

import mobman
from mobman import _core, config
from mobman.identification import arm as ida
from mobman.identification import base as identification_base
from mobman.scenarios import mobile_manipulation, mrac, whole_body

SUBMODULES = ["control", "plants", "references", "sim", "experiments"]
OK_ERRORS = (TypeError, ValueError, MemoryError)
HUGE_BYTES = 2**34  # a broadcast view whose float64 copy (16 GiB) is beyond the address-space limit set below
# Outputs that are documented to be non-finite for some finite inputs.
NON_FINITE_OK = {"SkidSteer._icr", "mobman.SkidSteer.icr", "turning_radius", "mobman.SkidSteer.simulate",
                 # the tip-over margin is -inf when nothing presses the wheels on the ground
                 "mobman.MobileManipulator.support", "mobman.MobileManipulator.tip_over_margin",
                 "plants.WholeBodyPlant.forces"}


# The functions of mobman.identification that take numbers (floats, float arrays) directly; the others take
# its objects, configuration tables or run simulations of many seconds (tests/python/test_identification.py).
IDENTIFICATION = ["base_parameters", "check_trajectory", "process", "least_squares", "weighted_least_squares",
                  "excitation", "torque_rel_rms", "link_inertials", "physically_consistent"]


# Wrappers whose numbers go into an options table: the options' conversion (python/bindings/options.hpp) refuses
# a wrong type with a ValueError naming the key.
OPTION_VALUES = {"mobman.SkidSteer.simulate"}


class _Object(dict):
    """The summary of an object: its properties (model data, which may be inf: not checked for finiteness)."""


# ---- what there is to call ---------------------------------------------------------------------------------
def _is_options(cls) -> bool:
    return hasattr(cls, "from_dict") and hasattr(cls, "keys") and hasattr(cls, "replace")


def callables() -> list[str]:
    """Qualified names of every function, method, static method and constructor found (options classes, whose
    values python/bindings/options.hpp converts, are the classes of their own sweep: "Options:<name>")."""
    found = []
    modules = [("", _core)] + [(f"{m}.", getattr(_core, m)) for m in SUBMODULES]
    for prefix, mod in modules:
        for name, obj in vars(mod).items():
            if name.startswith("__") or name == "ModelError":
                continue
            if isinstance(obj, type):
                if _is_options(obj):
                    found.append(f"Options:{prefix}{name}")
                    continue
                found += [f"{prefix}{name}.{m}" for m in _class_callables(obj)]
            elif callable(obj):
                found.append(f"{prefix}{name}")
    found += [f"mobman.identification.{name}" for name in IDENTIFICATION]
    for cls in (mobman.Arm, mobman.SkidSteer, mobman.MobileManipulator):
        found += [f"mobman.{cls.__name__}.{m}" for m in _class_callables(cls) if not m.startswith("_") and m != "__init__"]
    for module in (identification_base,):  # the Python pipelines: their public functions and constructors
        for name, obj in vars(module).items():
            if name.startswith("_") or getattr(obj, "__module__", "") != module.__name__:
                continue
            if inspect.isfunction(obj):
                found.append(f"{module.__name__}.{name}")
            elif isinstance(obj, type):
                found += [f"{module.__name__}.{name}.{m}" for m, f in vars(obj).items()
                          if isinstance(f, classmethod) and not m.startswith("_")]
    return sorted(set(found))


def _class_callables(cls) -> list[str]:
    out = []
    for name, obj in vars(cls).items():
        if name.startswith("__") and name != "__init__":
            continue
        if name == "_pybind11_conduit_v1_" or isinstance(obj, property) and obj.fset is None:
            continue
        out.append(name)
    return out


# ---- example calls: (callable, args, kwargs) whose numeric arguments the sweep varies --------------------------
def _identification_context(c) -> None:
    """Small inputs of mobman.identification's functions (fast: 20 states, 50 samples)."""
    c.basis = ida.base_parameters(c.arm, 40, 0, 1e-8)
    q, qd, qdd = ida.random_states(c.arm, 40, 1)
    c.Y_b = c.basis.regressor(c.arm.regressor(q, qd, qdd, smooth=True))
    c.tau_b = c.Y_b @ c.basis.of(c.arm.dynamic_parameters()) + np.sin(np.arange(280.0)).reshape(40, 7) * 1e-3
    c.fourier = ida.FourierTrajectory(2.0, np.array([0.0, 0.6, 0.0, 1.2, 0.0, 0.8, 0.0]), np.full((7, 1), 0.05),
                                      np.zeros((7, 1)))
    c.workspace = ida.Workspace(0.1, 0.2)
    t = np.arange(200) * 0.01
    c.recorded = {"t": t, "q": np.sin(t)[:, None] * np.ones(7), "tau": np.cos(t)[:, None] * np.ones(7)}
    c.sensors = ida.Sensors(encoder_resolution=1e-5, torque_noise_std=(0.0,) * 7, filter_order=2, cutoff_hz=5.0,
                            decimation=2, seed=0)


def context() -> SimpleNamespace:
    c = SimpleNamespace()
    c.arm = mobman.Arm.lwa3()
    _identification_context(c)
    c.mm = mobman.MobileManipulator.lwa3_rmp400()
    c.q_mm = np.concatenate([[0.5, -0.2, 0.3], np.linspace(-0.5, 0.5, 7)])
    c.eta = np.linspace(-0.4, 0.4, 9)
    c.base_body, c.whole_body_limits = c.mm.base_body, c.mm.limits
    wb = config.load(whole_body.DEFAULTS)
    c.wb_options = whole_body.options_of(dict(wb, duration=0.01))
    mmc = config.load(mobile_manipulation.DEFAULTS)
    mmc["payload"] = dict(mmc["payload"], pick_time=0.002, release_time=0.004)
    c.mm_options = mobile_manipulation.options_of(dict(mmc, duration=0.01))
    c.resolver_options = c.wb_options.resolver
    c.resolver = _core.control.WholeBodyResolver(c.mm, "qp", c.resolver_options)
    c.wb_plant = _core.plants.WholeBodyKinematicPlant(c.mm)
    c.nu = np.linspace(-0.3, 0.3, 10)
    c.nud = np.linspace(0.5, -0.5, 10)
    c.held = dict(mass=2.0, com=[0.0, 0.0, 0.05], principal_inertia=[0.01, 0.01, 0.01], pick_time=0.002,
                     release_time=0.005)
    c.flange_payload = _core.plants.FlangePayload.from_dict(c.held, where="payload")
    c.coupled_plant = _core.plants.WholeBodyPlant(c.mm, c.flange_payload)
    c.coupled_state = c.coupled_plant.state(c.q_mm, c.nu)
    c.coupled_input = np.concatenate([[5.0, -3.0], np.linspace(-2, 2, 7)])
    c.wb_task = _core.references.WholeBodyTask(c.wb_options.task)
    c.q = np.array([0.1, 0.5, -0.2, 1.2, 0.3, 0.8, -0.4])
    c.qd = np.array([0.2, -0.1, 0.3, 0.1, -0.2, 0.4, 0.1])
    c.T = c.arm.fk(c.q)
    c.base = mobman.SkidSteer.rmp400()
    c.line = {"type": "line", "start": [0.0, 0.0], "heading": 0.0, "speed": 0.5}
    c.trajectory = c.base.trajectory(c.line)
    btc = config.defaults("base_tracking.toml")
    c.gains = _core.control.BaseTrackingGains.from_dict(btc["controller"], "controller")
    c.base_options = _core.experiments.BaseTrackingOptions.from_dict(
        dict({k: btc[k] for k in _core.experiments.BaseTrackingOptions.keys()}, duration=0.01), "")
    m = config.load(mrac.DEFAULTS)
    c.mrac = m
    c.planar_plant = mrac.planar_plant(m, False)
    c.planar_controller = mrac.planar_controller(m, m["controller"])
    c.direct_controller = mrac.direct_controller(m, {k: v for k, v in m["direct"].items() if k != "structured"})
    c.planar_run = mrac.planar_run(dict(m, simulation=dict(m["simulation"], duration=0.01)))
    c.velocity_mrac = mrac.velocity_mrac(m, m["consistent"]["estimator"])
    cs = m["consistent"]
    c.base_mrac = _core.experiments.BaseMracOptions.from_dict(
        {"duration": 0.01, "dt": cs["dt"], "plant": "free_body", "initial_pose": cs["initial_pose"],
         "initial_velocity": cs["initial_velocity"], "kinematic": cs["kinematic"], "controller": c.velocity_mrac,
         "payload": None}, "consistent")
    c.step = _core.experiments.StepOptions(size=0.5, duration=0.01)
    c.path = _core.references.ArmPathOptions(
        centre=[0.42, -0.1, 0.25], velocity=[0, 0, 0], amplitude=[0.0, 0.05, 0.0], phase=[0, 0, 0],
        angular_frequency=1.0, orientation_rpy=[0.0, np.pi, 0.0], initial_guess=[0.0, 0.5, 0.0, 1.2, 0.0, 1.2, 0.0],
        ik_weights=[1.0] * 7)
    c.joint_reference = _core.references.JointReference(c.arm, c.path, 0.0, 0.01, 5)
    at = config.load("arm_tracking.toml")
    from mobman.scenarios import arm_tracking
    c.arm_tracking = arm_tracking.options_of(at).replace(duration=0.01)
    c.loop = _core.sim.LoopSettings.for_duration(0.01, 1e-3)
    c.estimator = _core.control.GradientEstimator(np.array([1.0, 2.0]), np.array([1.0, 1.0]))
    c.reference_model = _core.control.ReferenceModel(10.0, 0.7)
    c.mrac_tracking = _core.control.BaseMracController(c.base, c.gains.kinematic, c.velocity_mrac, 1e-3)
    c.mrac_step = _core.control.MracVelocityStep(c.base, c.velocity_mrac, 1e-3, np.array([0.5, 0.0]))
    c.scaling = _core.ModelScaling(mass_scale=1.1, inertia_scale=0.9, friction_scale=1.0)
    c.payload = mrac.planar_plant(m, True).payload
    from mobman.scenarios import traction
    tr = config.load(traction.DEFAULTS)
    short = {"duration": 0.01, "dt": 1e-3, "substeps": 2, "integrator": "rk4"}
    single = dict(traction._with_tyre(tr["single_wheel"], "single_wheel"), simulation=short)
    c.single_wheel = _core.experiments.SingleWheelOptions.from_dict(single, "single_wheel")
    split = dict(traction._with_tyre(tr["split_mu"], "split_mu"), simulation=short)
    c.split_mu = _core.experiments.SplitMuOptions.from_dict(split, "split_mu")
    c.mu_slip_options = c.split_mu.controller.peak_seeking
    c.mu_slip = _core.control.MuSlipEstimator(c.mu_slip_options, 0.3, 0.05, 0.265, 1e-3)
    step = traction._with_tyre(tr["mu_step"], "mu_step")
    c.mu_step_tyre = _core.plants.TyreOptions.from_dict(step["plant"]["wheel"]["tyre"], "tyre")
    c.unitire = _core.plants.TyreOptions.from_dict({"kind": "unitire", "unitire": tr["tyre_curves"]["unitire"]}, "")
    c.tyre = _core.TyreModel.burckhardt("dry_asphalt")
    c.magic_formula_params, c.unitire_params = c.mu_step_tyre.magic_formula, c.unitire.unitire
    base = config.defaults("identification.toml")["base"]
    c.identification_config = base
    exact = dict(base, sensors=dict(base["sensors"], current_noise=0.0, gyro_noise=0.0, accelerometer_noise=0.0,
                                    pose_noise=[0.0, 0.0, 0.0]))
    run = identification_base.identify_base(exact).measured["identification"]
    c.identification_settings = identification_base.Settings.from_config(base)
    # the noise-free run at 100 Hz (the pipeline's filters fit below its Nyquist frequency): 6000 samples
    c.measured = [np.ascontiguousarray(run[k][::10]) for k in identification_base._CHANNELS]
    c.signals = identification_base.signals(*c.measured, c.base, c.identification_settings)
    c.dh = c.arm.dh
    c.joints = [dict(name=n, link=l, mass=li["mass"], com=li["com"], inertia=li["inertia"])
                for n, l, li in zip(c.arm.joint_names, c.arm.link_names, c.arm.link_inertials)]
    return c


_ARM = ["fk", "frames", "com", "mass_matrix", "arm_angle", "manipulability", "manipulability_gradient"]
E = {f"Arm.{m}": (lambda m: lambda c: (getattr(c.arm, m), [c.q], {}))(m) for m in _ARM}
E.update({
    "Arm.__init__": lambda c: (_core.Arm, [c.arm], {}),
    "Arm.jacobian": lambda c: (c.arm.jacobian, [c.q], {"frame": "ee"}),
    "Arm.ik": lambda c: (c.arm.ik, [c.T, 0.3], {}),
    "Arm.ik_nearest": lambda c: (c.arm.ik_nearest, [c.T, c.q], {"weights": np.ones(7)}),
    "Arm.arm_angle_intervals": lambda c: (c.arm.arm_angle_intervals, [c.T], {}),
    "Arm.rnea": lambda c: (c.arm.rnea, [c.q, c.qd, c.qd], {"gravity": np.array([0.0, 0.0, -9.81]),
                                                          "base_velocity": np.zeros(6),
                                                          "base_acceleration": np.full(6, 0.1)}),
    "Arm.coriolis_matrix": lambda c: (c.arm.coriolis_matrix, [c.q, c.qd], {}),
    "Arm.gravity": lambda c: (c.arm.gravity, [c.q], {"gravity": np.array([0.0, 0.0, -9.81])}),
    "Arm.nonlinear_effects": lambda c: (c.arm.nonlinear_effects, [c.q, c.qd], {"base_velocity": np.full(6, 0.1)}),
    "Arm.friction": lambda c: (c.arm.friction, [c.qd], {"smooth": True}),
    "Arm.forward_dynamics": lambda c: (c.arm.forward_dynamics, [c.q, c.qd, c.qd], {"method": "aba"}),
    "Arm.energy": lambda c: (c.arm.energy, [c.q, c.qd], {"gravity": np.array([0.0, 0.0, -9.81])}),
    "Arm.rnea_derivatives": lambda c: (c.arm.rnea_derivatives, [c.q, c.qd, c.qd], {}),
    "Arm.linearize": lambda c: (c.arm.linearize, [c.q, c.qd, c.qd], {"friction": "smooth"}),
    "Arm.regressor": lambda c: (c.arm.regressor, [c.q, c.qd, c.qd], {}),
    "Arm.dynamic_parameters": lambda c: (c.arm.dynamic_parameters, [], {}),
    "Arm.inertial_parameters": lambda c: (c.arm.inertial_parameters, [], {}),
    "Arm.from_dh_table": lambda c: (_core.Arm.from_dh_table, ["x", c.dh, c.joints], {}),
    "Arm.from_urdf_file": lambda c: (_core.Arm.from_urdf_file, [str(mobman.arm.DATA / "lwa3.urdf"), "base_link",
                                                                 "flange"], {}),
    "Arm.from_urdf_string": lambda c: (_core.Arm.from_urdf_string, [c.arm.to_urdf(), c.arm.base_link,
                                                                     c.arm.tip_link], {}),
    "Arm.to_urdf": lambda c: (c.arm.to_urdf, [], {}),
    "Arm.to_mjcf": lambda c: (c.arm.to_mjcf, [], {}),
    "Arm._scaled": lambda c: (c.arm._scaled, [_core.ModelScaling(mass_scale=1.1, inertia_scale=0.9, friction_scale=1.0)], {}),
    "Arm._with_friction_smoothing": lambda c: (c.arm._with_friction_smoothing, [0.05], {}),
    "Arm.require_within_limits": lambda c: (c.arm.require_within_limits, [c.q], {"name": "q"}),
    "SkidSteer.__init__": lambda c: (_core.SkidSteer, [c.base], {}),
    "SkidSteer.keys": lambda c: (_core.SkidSteer.keys, [], {}),
    "SkidSteer.from_dict": lambda c: (_core.SkidSteer.from_dict, [c.base.to_dict()], {}),
    "SkidSteer.to_dict": lambda c: (c.base.to_dict, [], {}),
    "SkidSteer._wheel_speeds": lambda c: (c.base._wheel_speeds, [np.array([0.5, 0.2])], {}),
    "SkidSteer._body_velocity": lambda c: (c.base._body_velocity, [np.array([3.0, 2.0])], {}),
    "SkidSteer._icr": lambda c: (_core.SkidSteer._icr, [np.array([0.5, 0.01, 0.2])], {}),
    "SkidSteer._lateral_slip": lambda c: (c.base._lateral_slip, [np.array([0.5, 0.01, 0.2])], {}),
    "SkidSteer.free_body_derivative": lambda c: (c.base.free_body_derivative,
                                                 [np.array([0, 0, 0.1, 0.5, 0, 0.2, 1.0, 1.0]), np.array([5.0, 6.0])],
                                                 {}),
    "SkidSteer.free_body_energy": lambda c: (c.base.free_body_energy, [np.array([0, 0, 0.1, 0.5, 0, 0.2, 1.0, 1.0])],
                                             {}),
    "_real_array": lambda c: (_core._real_array, [np.array([1.0, 2.0]), "x"], {}),
    "solid_cylinder_inertia": lambda c: (_core.solid_cylinder_inertia, [2.0, 0.1, 0.1], {}),
    "turning_radius": lambda c: (_core.turning_radius, [1.0, 0.5, 0.6], {}),
    "validate_inertia": lambda c: (_core.validate_inertia, [2.0, np.array([0.0, 0.0, 0.1]), np.eye(3) * 0.01], {}),
    # control
    "control.ReferenceModel.__init__": lambda c: (_core.control.ReferenceModel, [10.0, 0.7], {}),
    "control.ReferenceModel.from_specs": lambda c: (_core.control.ReferenceModel.from_specs, [2.0, 5.0],
                                                    {"band": 0.02}),
    "control.ReferenceModel.step_response": lambda c: (c.reference_model.step_response, [np.array([0.0, 0.1, 1.0])],
                                                       {}),
    "control.ReferenceModel.settling_time": lambda c: (c.reference_model.settling_time, [0.05], {}),
    "control.ReferenceModel.inverse": lambda c: (c.reference_model.inverse, [1.0, 0.5, 0.2], {}),
    "control.MrcGains.matching": lambda c: (_core.control.MrcGains.matching, [c.reference_model, 1.0, 150.0], {}),
    "control.MrcGains.__init__": lambda c: (_core.control.MrcGains.matching, [c.reference_model, 1.0, 150.0], {}),
    "control.GradientEstimator.__init__": lambda c: (
        _core.control.GradientEstimator, [np.array([1.0, 2.0]), np.array([1.0, 1.0])],
        {"lower": np.array([0.0, 0.0]), "upper": np.array([5.0, 5.0]), "ball_center": np.array([1.0, 1.0]),
         "ball_radius": 3.0, "alpha": 1.0, "sigma": 0.01, "dead_zone": 0.001}),
    "control.GradientEstimator.update": lambda c: (
        _core.control.GradientEstimator(np.array([1.0, 2.0]), np.array([1.0, 1.0])).update,
        [0.5, np.array([0.3, 0.2]), 1e-3], {}),
    "control.GradientEstimator.contains": lambda c: (c.estimator.contains, [np.array([0.5, 0.5])], {}),
    "control.GradientEstimator.frozen": lambda c: (lambda v: setattr(c.estimator, "frozen", v), [True], {}),
    "control.ComputedTorque.__init__": lambda c: (_core.control.ComputedTorque,
                                                  [c.arm, np.full(7, 20.0), np.ones(7)], {"hold_interval": 1e-3}),
    "control.PdGravity.__init__": lambda c: (_core.control.PdGravity, [c.arm, np.full(7, 20.0), np.ones(7), c.q], {}),
    "control.BaseTrackingController.__init__": lambda c: (
        _core.control.BaseTrackingController, [c.base, c.gains.kinematic, c.gains.velocity, 1e-3], {}),
    "control.BaseMracController.__init__": lambda c: (
        _core.control.BaseMracController, [c.base, c.gains.kinematic, c.velocity_mrac, 1e-3], {}),
    "control.MracVelocityStep.__init__": lambda c: (
        _core.control.MracVelocityStep, [c.base, c.velocity_mrac, 1e-3, np.array([0.5, 0.0])], {}),
    "control.PlanarMrac.__init__": lambda c: (_core.control.PlanarMrac, [c.planar_controller], {}),
    "control.PlanarMrac.set_frozen": lambda c: (_core.control.PlanarMrac(c.planar_controller).set_frozen, [True], {}),
    "control.PlanarDirectMrac.__init__": lambda c: (_core.control.PlanarDirectMrac, [c.direct_controller], {}),
    "control.PlanarDirectMrac.set_frozen": lambda c: (_core.control.PlanarDirectMrac(c.direct_controller).set_frozen,
                                                      [True], {}),
    **{f"control.{cls}.{m}": (lambda cls, m, arg: lambda c: (getattr(getattr(c, cls), m), [arg], {}))(
        {"BaseMracController": "mrac_tracking", "MracVelocityStep": "mrac_step"}[cls], m, arg)
       for cls in ("BaseMracController", "MracVelocityStep")
       for m, arg in (("reset_model", np.array([0.3, 0.1])), ("set_estimates", np.array([150.0, 4.25])),
                      ("set_frozen", True))},
    # plants
    "plants.ArmPlant.__init__": lambda c: (_core.plants.ArmPlant, [c.arm], {}),
    "plants.ArmPlant.state": lambda c: (_core.plants.ArmPlant.state, [c.q, c.qd], {}),
    "plants.ArmPlant.derivative": lambda c: (_core.plants.ArmPlant(c.arm).derivative,
                                             [np.concatenate([c.q, c.qd]), np.ones(7)], {"t": 0.5}),
    "plants.FreeBodyPlant.__init__": lambda c: (_core.plants.FreeBodyPlant, [c.base], {}),
    "plants.FreeBodyPlant.state": lambda c: (_core.plants.FreeBodyPlant.state, [np.array([1.0, 2.0, 0.3]),
                                                                                np.array([0.5, 0.0, 0.1])], {}),
    "plants.FreeBodyPlant.derivative": lambda c: (_core.plants.FreeBodyPlant(c.base).derivative,
                                                  [np.array([0, 0, 0.1, 0.5, 0, 0.2, 1.0, 1.0]), np.array([5.0, 6.0])],
                                                  {"t": 0.5}),
    "plants.ConstrainedPlant.__init__": lambda c: (_core.plants.ConstrainedPlant, [c.base], {}),
    "plants.ConstrainedPlant.state": lambda c: (_core.plants.ConstrainedPlant.state,
                                                [np.array([1.0, 2.0, 0.3]), np.array([0.5, 0.1])], {}),
    "plants.ConstrainedPlant.derivative": lambda c: (_core.plants.ConstrainedPlant(c.base).derivative,
                                                     [np.array([0, 0, 0.1, 0.5, 0.2, 1.0, 1.0]), np.array([5.0, 6.0])],
                                                     {"t": 0.5}),
    "plants.DecoupledPlanarPlant.__init__": lambda c: (_core.plants.DecoupledPlanarPlant, [c.planar_plant], {}),
    "plants.DecoupledPlanarPlant.derivative": lambda c: (_core.plants.DecoupledPlanarPlant(c.planar_plant).derivative,
                                                         [np.array([0, 0, 0.1, 0.5, 0.2, 0.1]), np.ones(3)],
                                                         {"t": 0.5}),
    # references
    "references.BaseTrajectory.from_dict": lambda c: (_core.references.BaseTrajectory.from_dict,
                                                      [{"type": "sine", "start": [0.0, 0.0], "speed": 0.1,
                                                        "amplitude": 1.0, "wavenumber": 1.0}], {"x_icr": 0.1}),
    "references.BaseTrajectory.sample": lambda c: (c.trajectory.sample, [np.array([0.0, 0.5, 2.0])], {}),
    "references.BaseTrajectory.__init__": lambda c: (_core.references.BaseTrajectory.from_dict, [c.line], {}),
    "references.JointReference.__init__": lambda c: (_core.references.JointReference, [c.arm, c.path, 0.0, 0.01, 5],
                                                     {}),
    "references.JointReference.sample": lambda c: (c.joint_reference.sample, [np.array([0.0, 0.02])], {}),
    "references.PoseStep.__init__": lambda c: (_core.references.PoseStep, [0.5], {}),
    "references.NoBaseMotion.__init__": lambda c: (_core.references.NoBaseMotion, [], {}),
    # sim
    # a new controller per call: a controller keeps its state after a run
    "sim.run": lambda c: (lambda x0: _core.sim.run(
        _core.plants.FreeBodyPlant(c.base),
        _core.control.BaseTrackingController(c.base, c.gains.kinematic, c.gains.velocity, 1e-3), c.trajectory, x0,
        c.loop), [np.zeros(8)], {}),
    "sim.RunResult.__init__": lambda c: (lambda x0: _core.sim.run(
        _core.plants.DecoupledPlanarPlant(c.planar_plant), _core.control.PlanarMrac(c.planar_controller),
        c.trajectory, x0, c.loop), [np.zeros(6)], {}),
    # experiments
    "experiments.run_arm_tracking": lambda c: (_core.experiments.run_arm_tracking, [c.arm, c.arm_tracking], {}),
    "experiments.run_arm_joint_tracking": lambda c: (
        _core.experiments.run_arm_joint_tracking,
        [c.arm, c.arm, np.zeros((50, 7)), np.zeros((50, 7)), np.zeros((50, 7))],
        {"t0": 0.0, "dt": 0.001, "controller": c.arm_tracking.controller,
         "simulation": _core.sim.SimulationOptions.from_dict({"duration": 0.05, "dt": 0.001}, "")}),
    "experiments.arm_path_feasibility": lambda c: (_core.experiments.arm_path_feasibility, [c.arm, c.path, 0.05, 0.01],
                                                   {}),
    "experiments.run_base_tracking": lambda c: (_core.experiments.run_base_tracking,
                                                [c.base, c.base, c.trajectory, c.base_options], {}),
    "experiments.run_base_mrac": lambda c: (_core.experiments.run_base_mrac, [c.base, c.base, c.trajectory, c.base_mrac],
                                            {}),
    "experiments.base_mrac_step_response": lambda c: (_core.experiments.base_mrac_step_response,
                                                      [c.base, c.base, c.velocity_mrac, np.array([150.0, 4.25]), c.step,
                                                       1e-3], {}),
    "experiments.run_planar_mrac": lambda c: (_core.experiments.run_planar_mrac,
                                              [c.planar_plant, c.planar_controller, c.trajectory, c.planar_run], {}),
    "experiments.run_planar_direct_mrac": lambda c: (_core.experiments.run_planar_direct_mrac,
                                                     [c.planar_plant, c.direct_controller, c.trajectory, c.planar_run],
                                                     {}),
    "experiments.planar_step_response": lambda c: (_core.experiments.planar_step_response,
                                                   [c.planar_plant, c.planar_controller, 150.0, 4.25, c.step, 1e-3],
                                                   {}),
    "experiments.planar_direct_step_response": lambda c: (_core.experiments.planar_direct_step_response,
                                                          [c.planar_plant, c.direct_controller, np.array([1.0, 2, 3, 4]),
                                                           c.step, 1e-3], {}),
    # the mobile manipulator
    "MobileManipulator.__init__": lambda c: (_core.MobileManipulator,
                                             [c.mm.arm, c.mm.base, c.mm.mount, c.mm.base_body, c.mm.limits], {}),
    **{f"MobileManipulator.{m}": (lambda m: lambda c: (getattr(c.mm, m), [c.q_mm], {}))(m)
       for m in ("fk", "task_vector", "jacobian", "holonomic_jacobian")},
    **{f"MobileManipulator.{m}": (lambda m: lambda c: (getattr(c.mm, m), [c.q_mm, c.eta], {}))(m)
       for m in ("configuration_rate", "jacobian_derivative_times_eta")},
    "MobileManipulator.mount_from_xyz_rpy": lambda c: (_core.MobileManipulator.mount_from_xyz_rpy,
                                                       [np.array([0.3, 0.0, 0.53]), np.array([0.1, 0.2, 0.3])], {}),
    "MobileManipulator.to_urdf": lambda c: (c.mm.to_urdf, [], {}),
    "MobileManipulator.to_mjcf": lambda c: (c.mm.to_mjcf, [], {}),
    "MobileManipulator.null_space": lambda c: (c.mm.null_space, [c.q_mm], {}),
    # the coupled dynamics
    "MobileManipulator.mass_matrix": lambda c: (c.mm.mass_matrix, [c.q_mm], {}),
    "MobileManipulator.nonlinear_effects": lambda c: (c.mm.nonlinear_effects, [c.q_mm, c.nu], {}),
    **{f"MobileManipulator.{m}": (lambda m: lambda c: (getattr(c.mm, m), [c.q_mm, c.nu, c.nud], {}))(m)
       for m in ("inverse_dynamics", "forward_dynamics", "reaction_wrench", "_support")},
    "MobileManipulator._effective_base_parameters": lambda c: (c.mm._effective_base_parameters,
                                                               [c.q_mm[3:], c.nu[3:]], {}),
    "MobileManipulator._reduced_dynamics": lambda c: (c.mm._reduced_dynamics, [c.q_mm, c.eta, c.eta / 2], {}),
    "MobileManipulator.constrained_velocity": lambda c: (c.mm.constrained_velocity, [c.eta], {}),
    "MobileManipulator._with_flange_payload": lambda c: (c.mm._with_flange_payload,
                                                         [2.0, np.array([0.0, 0.0, 0.05]), np.diag([0.01, 0.01, 0.01])],
                                                         {}),
    "plants.WholeBodyPlant.__init__": lambda c: (_core.plants.WholeBodyPlant, [c.mm, c.flange_payload], {}),
    "plants.WholeBodyPlant.state": lambda c: (_core.plants.WholeBodyPlant.state, [c.q_mm, c.nu, np.array([1.0, 2.0])],
                                              {}),
    **{f"plants.WholeBodyPlant.{m}": (lambda m: lambda c: (getattr(c.coupled_plant, m),
                                                           [c.coupled_state, c.coupled_input, 0.003], {}))(m)
       for m in ("derivative", "forces")},
    "plants.WholeBodyPlant.energy": lambda c: (c.coupled_plant.energy, [c.coupled_state, 0.003], {}),
    "plants.WholeBodyPlant.mass_at": lambda c: (c.coupled_plant.mass_at, [0.003], {}),
    "plants.WholeBodyPlant.advance": lambda c: (c.coupled_plant.advance,
                                                [c.coupled_state, c.coupled_input, 0.0, 1e-3, 2], {}),
    **{f"mobman.MobileManipulator.{m}": (lambda m: lambda c: (getattr(c.mm, m), [c.q_mm, c.nu, c.nud], {}))(m)
       for m in ("support", "wheel_loads", "tip_over_margin")},
    "mobman.MobileManipulator.with_payload": lambda c: (c.mm.with_payload, [2.0, np.array([0.0, 0.0, 0.05])], {}),
    "mobman.MobileManipulator.effective_base_parameters": lambda c: (c.mm.effective_base_parameters,
                                                                     [c.q_mm[3:], c.nu[3:]], {}),
    "mobman.MobileManipulator.reduced_dynamics": lambda c: (c.mm.reduced_dynamics, [c.q_mm, c.eta, c.eta / 2], {}),
    "mobman.MobileManipulator.plant": lambda c: (c.mm.plant, [], {"payload": c.held}),
    "mobman.MobileManipulator.simulate": lambda c: (c.mm.simulate, [0.01, 1e-3], {"q0": c.q_mm, "nu0": c.nu}),
    # whole-body control
    "control.WholeBodyController.__init__": lambda c: (_core.control.WholeBodyController,
                                                       [c.mm, "pinv", c.resolver_options], {}),
    "control.WholeBodyResolver.__init__": lambda c: (_core.control.WholeBodyResolver, [c.mm, "dls", c.resolver_options],
                                                     {}),
    "control.WholeBodyResolver.step": lambda c: (c.resolver.step, [c.q_mm, c.mm.fk(c.q_mm), np.full(6, 0.01)], {}),
    "control.WholeBodyResolver.task_command": lambda c: (c.resolver.task_command,
                                                         [c.q_mm, c.mm.task_vector(c.q_mm), np.full(6, 0.01)], {}),
    "experiments.run_whole_body": lambda c: (_core.experiments.run_whole_body, [c.mm, c.wb_options], {}),
    "experiments.run_mobile_manipulation": lambda c: (_core.experiments.run_mobile_manipulation,
                                                      [c.mm, c.mm_options], {}),
    "plants.WholeBodyKinematicPlant.__init__": lambda c: (_core.plants.WholeBodyKinematicPlant, [c.mm], {}),
    "plants.WholeBodyKinematicPlant.applied": lambda c: (c.wb_plant.applied, [c.q_mm, c.eta], {}),
    "references.WholeBodyTask.__init__": lambda c: (_core.references.WholeBodyTask, [c.wb_options.task], {}),
    "references.WholeBodyTask.sample": lambda c: (c.wb_task.sample, [1.5], {}),
    "mobman.MobileManipulator.lwa3_rmp400": lambda c: (mobman.MobileManipulator.lwa3_rmp400, [], {}),
    "mobman.MobileManipulator.from_toml": lambda c: (mobman.MobileManipulator.from_toml,
                                                     [mobman.arm.DATA / "lwa3_rmp400.toml"], {}),
    "mobman.MobileManipulator.from_config": lambda c: (mobman.MobileManipulator.from_config,
                                                       [config.defaults("lwa3_rmp400.toml"), mobman.arm.DATA], {}),
    # traction (docs/traction.md)
    "TyreModel.__init__": lambda c: (_core.TyreModel, [c.unitire], {}),
    "TyreModel.burckhardt": lambda c: (_core.TyreModel.burckhardt, ["snow"], {}),
    "TyreModel.magic_formula": lambda c: (_core.TyreModel.magic_formula, [17.16, 1.401, 1.2005, 0.1], {}),
    "TyreModel.unitire": lambda c: (_core.TyreModel.unitire, [0.9, 30.0, 18.0, 12.0, 0.3], {}),
    "TyreModel.road_names": lambda c: (_core.TyreModel.road_names, [], {}),
    "TyreModel.mu": lambda c: (c.tyre.mu, [np.array([0.0, 0.05, -0.3])], {}),
    "TyreModel.forces": lambda c: (c.tyre.forces, [np.array([0.1, -0.2]), 0.05, np.array([1000.0, 2000.0])],
                                   {"sliding_speed": 0.5}),
    "TyreModel.peak": lambda c: (c.tyre.peak, [], {}),
    "TyreModel.stiffness": lambda c: (c.tyre.stiffness, [], {}),
    "TyreModel.friction_bound": lambda c: (c.tyre.friction_bound, [2.0], {}),
    "control.MuSlipEstimator.__init__": lambda c: (_core.control.MuSlipEstimator,
                                                   [c.mu_slip_options, 0.3, 0.05, 0.265, 1e-3], {}),
    "control.MuSlipEstimator.run": lambda c: (c.mu_slip.run, [np.array([[10.0, 10.5, 11.0], [5.0, 5.2, 5.4]]),
                                                              np.array([[30.0, 40.0, 50.0], [20.0, 20.0, 20.0]]), 245.0,
                                                              np.array([[0.0, 0.03, 0.06], [0.0, 0.02, 0.04]])], {}),
    "experiments.run_single_wheel": lambda c: (_core.experiments.run_single_wheel, [c.single_wheel], {}),
    "experiments.run_split_mu": lambda c: (_core.experiments.run_split_mu, [c.base, c.split_mu], {}),
    # mobman.identification (docs/identification.md)
    "mobman.identification.base_parameters": lambda c: (ida.base_parameters, [c.arm, 20, 0, 1e-8], {}),
    "mobman.identification.check_trajectory": lambda c: (ida.check_trajectory, [c.arm, c.fourier, c.workspace, 0.05],
                                                         {}),
    "mobman.identification.process": lambda c: (ida.process, [c.recorded, c.sensors, 1.0], {}),
    "mobman.identification.least_squares": lambda c: (ida.least_squares, [c.Y_b, c.tau_b],
                                                      {"joint_std": np.linspace(0.5, 1.0, 7), "confidence": 0.9}),
    "mobman.identification.weighted_least_squares": lambda c: (ida.weighted_least_squares, [c.Y_b, c.tau_b],
                                                               {"confidence": 0.9}),
    "mobman.identification.excitation": lambda c: (ida.excitation, [c.basis, c.Y_b, 1e-7], {}),
    "mobman.identification.torque_rel_rms": lambda c: (ida.torque_rel_rms, [c.tau_b * 1.01 + 0.1, c.tau_b], {}),
    "mobman.identification.link_inertials": lambda c: (ida.link_inertials, [c.arm.dynamic_parameters(), 7], {}),
    "mobman.identification.physically_consistent": lambda c: (ida.physically_consistent,
                                                              [c.arm.dynamic_parameters(), 7], {}),
    # the Python classes
    "mobman.Arm.lwa3": lambda c: (mobman.Arm.lwa3, [], {}),
    "mobman.Arm.from_dh_config": lambda c: (mobman.Arm.from_dh_config, [config.defaults("lwa3.toml")], {}),
    "mobman.Arm.from_toml": lambda c: (mobman.Arm.from_toml, [mobman.arm.DATA / "lwa3.toml"], {}),
    "mobman.Arm.from_urdf": lambda c: (mobman.Arm.from_urdf, [mobman.arm.DATA / "lwa3.urdf", "base_link",
                                                              "flange"], {}),
    "mobman.Arm.from_urdf_string": lambda c: (mobman.Arm.from_urdf_string, [c.arm.to_urdf(), c.arm.base_link,
                                                                            c.arm.tip_link], {}),
    "mobman.Arm.scaled": lambda c: (c.arm.scaled, [_core.ModelScaling(mass_scale=1.1, inertia_scale=0.9, friction_scale=1.0)], {}),
    "mobman.Arm.with_friction_smoothing": lambda c: (c.arm.with_friction_smoothing, [0.05], {}),
    "mobman.SkidSteer.rmp400": lambda c: (mobman.SkidSteer.rmp400, [], {}),
    "mobman.SkidSteer.from_toml": lambda c: (mobman.SkidSteer.from_toml, [mobman.arm.DATA / "rmp400.toml"], {}),
    "mobman.SkidSteer.from_config": lambda c: (mobman.SkidSteer.from_config, [config.defaults("rmp400.toml")], {}),
    "mobman.SkidSteer.with_params": lambda c: (c.base.with_params, [], {"mass": 120.0}),
    "mobman.SkidSteer.wheel_speeds": lambda c: (c.base.wheel_speeds, [np.array([0.5, 0.1]), 0.2], {}),
    "mobman.SkidSteer.body_velocity": lambda c: (c.base.body_velocity, [3.0, np.array([2.0, 2.5])], {}),
    "mobman.SkidSteer.icr": lambda c: (mobman.SkidSteer.icr, [0.5, 0.01, np.array([0.2, 0.3])], {}),
    "mobman.SkidSteer.lateral_slip": lambda c: (c.base.lateral_slip, [np.array([0.5, 0.01, 0.2])], {}),
    "mobman.SkidSteer.reference": lambda c: (c.base.reference, [c.line, np.array([0.0, 1.0])], {}),
    "mobman.SkidSteer.trajectory": lambda c: (c.base.trajectory, [c.line], {}),
    "mobman.SkidSteer.simulate": lambda c: (c.base.simulate, [c.line, 0.01, 1e-3], {}),
    # identification of the base (mobman.identification.base)
    **{f"mobman.identification.base.{f}": (lambda f: lambda c: (
        getattr(identification_base, f), [*c.measured, c.base, c.identification_settings], {}))(f)
       for f in ("identify", "signals")},
    "mobman.identification.base.regressor": lambda c: (identification_base.regressor, [c.signals, 0.1, c.base], {}),
    "mobman.identification.base.predict_side_torques": lambda c: (
        identification_base.predict_side_torques,
        [c.signals, {"m": 150.0, "I": 4.25, "mu_longitudinal": 0.05, "mu_lateral": 0.5}, 0.1, c.base,
         c.identification_settings], {}),
    "mobman.identification.base.identify_base": lambda c: (identification_base.identify_base,
                                                           [c.identification_config], {}),
    "mobman.identification.base.Settings.from_config": lambda c: (identification_base.Settings.from_config,
                                                                  [c.identification_config], {}),
})
EXAMPLES = E


# ---- the inputs ---------------------------------------------------------------------------------------------
def _is_numeric(v) -> bool:
    return (isinstance(v, (float, np.floating)) or
            isinstance(v, np.ndarray) and v.dtype == np.float64)


def _unaligned(a: np.ndarray) -> np.ndarray:
    raw = np.zeros(a.nbytes + 1, dtype=np.uint8)
    u = raw[1:].view(np.float64).reshape(a.shape) if a.ndim else raw[1:].view(np.float64)[:1].reshape(())
    u[...] = a
    return u


def _variants(v):
    """(label, value, kind): kind "same" (must give what np.array(value, float64) gives), "type" (TypeError),
    "value" (ValueError) or "any" (an allowed error or a finite result)."""
    a = np.array(v, dtype=np.float64)
    out = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for dt in (np.float16, np.float32, np.longdouble, np.int8, np.int16, np.int32, np.int64, np.uint8, np.uint16,
                   np.uint32, np.uint64):
            out.append((f"dtype {np.dtype(dt).name}", a.astype(dt), "same"))
            if a.ndim == 0:
                out.append((f"scalar {np.dtype(dt).name}", dt(a), "same"))
        out.append(("object of floats", a.astype(object), "same"))
        out.append(("object of Python ints", np.vectorize(int, otypes=[object])(a) if a.size else a.astype(object),
                    "same"))
    for dt in ("bool", "complex64", "complex128", "clongdouble", "datetime64[s]", "timedelta64[s]", "U8", "S8", "V8"):
        out.append((f"dtype {dt}", np.zeros(a.shape, dtype=dt), "type"))
    out.append(("structured", np.zeros(a.shape, dtype=[("x", "f8"), ("y", "i4")]), "type"))
    bad_objects = "type" if a.size else "same"  # an empty object array holds nothing that is not a number
    out.append(("object of None", np.full(a.shape, None, dtype=object), bad_objects))
    out.append(("object of str", np.full(a.shape, "1.0", dtype=object), bad_objects))
    out.append(("object of bool", np.full(a.shape, True, dtype=object), bad_objects))
    out.append(("object of complex", np.full(a.shape, 1 + 1j, dtype=object), bad_objects))
    out.append(("object of int 2**2000", np.full(a.shape, 2**2000, dtype=object), "value" if a.size else "any"))
    ro = a.copy()
    ro.flags.writeable = False
    out += [("read-only", ro, "same"), ("big-endian", a.astype(">f8"), "same"), ("unaligned", _unaligned(a), "same"),
            ("empty batch", np.empty((0,) + a.shape), "same"), ("batch of 2", np.stack([a, a]), "same"),
            ("broadcast view", np.broadcast_to(a, (3,) + a.shape), "same"),
            ("0-d", np.array(a.flat[0] if a.size else 0.0), "same"),
            ("list", a.tolist(), "same"), ("nested list of 1", [a.tolist()], "same"),
            ("huge broadcast float64", np.broadcast_to(a, (HUGE_BYTES // (8 * max(a.size, 1)),) + a.shape), "any"),
            ("huge broadcast longdouble", np.broadcast_to(a.astype(np.longdouble),
                                                          (HUGE_BYTES // (8 * max(a.size, 1)),) + a.shape), "any")]
    if a.ndim:
        out += [("Fortran order", np.asfortranarray(np.stack([a, a])), "same"),
                ("non-contiguous", np.repeat(a, 2, axis=-1)[..., ::2], "same"),
                ("negative stride", np.ascontiguousarray(a[..., ::-1])[..., ::-1], "same")]
    else:
        out += [("Python float", float(a), "same"), ("Python int", int(a), "same"), ("Python bool", True, "type"),
                ("Python int 2**2000", 2**2000, "value"), ("Python int -2**1100", -2**1100, "value"),
                ("Python complex", complex(a), "type"), ("str", "1.0", "type"), ("bytes", b"1", "type"),
                ("None", None, "type"), ("dict", {}, "type")]
    if a.size:
        for label, x in (("NaN", np.nan), ("inf", np.inf), ("-inf", -np.inf)):
            b = a.copy()
            b.flat[-1] = x
            out.append((label, b, "value"))
    out += [("x 1e154", a * 1e154 + 1e154, "any"), ("1e300", np.full(a.shape, 1e300), "any"),
            ("-1e300", np.full(a.shape, -1e300), "any"), ("1e-300", np.full(a.shape, 1e-300), "any"),
            ("max float", np.full(a.shape, np.finfo(float).max), "any")]
    return out


# ---- outcomes -----------------------------------------------------------------------------------------------
def _summary(x, depth=0):
    """A comparable, finiteness-checkable picture of a result."""
    if isinstance(x, np.ndarray):
        return x
    if isinstance(x, (bool, int, float, str, type(None), np.generic)):
        return x
    if isinstance(x, dict):
        return {k: _summary(v, depth + 1) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_summary(v, depth + 1) for v in x]
    if depth > 2:
        return type(x).__name__
    if hasattr(x, "to_dict"):
        return _summary(x.to_dict(), depth + 1)
    props = {}
    for cls in type(x).__mro__:
        for name, p in vars(cls).items():
            if isinstance(p, property) and name not in props:
                try:
                    props[name] = _summary(getattr(x, name), depth + 1)
                except Exception as e:  # noqa: BLE001 - a property that refuses is part of the picture
                    props[name] = f"raises {type(e).__name__}"
    return _Object(type=type(x).__name__, **props)


def _equal(a, b) -> bool:
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_equal(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_equal(x, y) for x, y in zip(a, b))
    if isinstance(a, (np.ndarray, float, np.floating)) or isinstance(b, (np.ndarray, float, np.floating)):
        try:
            return bool(np.array_equal(a, b, equal_nan=True))
        except TypeError:
            return False
    return a == b


def _finite(x) -> bool:
    """Every float directly returned is finite (objects' properties are model data, which may be inf)."""
    if isinstance(x, np.ndarray):
        return x.dtype.kind != "f" or bool(np.isfinite(x).all())
    if isinstance(x, (float, np.floating)):
        return math.isfinite(x)
    if isinstance(x, _Object):
        return True
    if isinstance(x, dict):
        return all(_finite(v) for v in x.values())
    if isinstance(x, (list, tuple)):
        return all(_finite(v) for v in x)
    return True


def _outcome(fn, args, kwargs):
    try:
        return "ok", fn(*args, **kwargs)
    except OK_ERRORS as e:  # by the allowed class (mobman.ModelError is a ValueError)
        return next(k.__name__ for k in OK_ERRORS if isinstance(e, k)), str(e)
    except Exception as e:  # noqa: BLE001 - any other exception is a finding
        return "other", f"{type(e).__name__}: {e}"


def _float64_like(value, original):
    """The oracle's input: value as float64, a scalar where the example's argument is one."""
    a = np.array(value, dtype=np.float64)
    return np.float64(a) if a.ndim == 0 and np.ndim(original) == 0 and not isinstance(original, np.ndarray) else a


def _strict_options_case(value) -> bool:
    """A value an options table refuses by its own convention (a number is int or float, not a 0-d array; None
    is "not given" for the wrappers): any allowed outcome."""
    return value is None or isinstance(value, np.ndarray) and value.ndim == 0


def sweep_one(name, example, c, problems) -> int:
    fn, args, kwargs = example(c)
    slots = [("arg", i) for i, v in enumerate(args) if _is_numeric(v)] + \
            [("kw", k) for k, v in kwargs.items() if _is_numeric(v)]
    kind, base = _outcome(fn, args, kwargs)
    tried = 1
    if kind != "ok":
        problems.append(f"{name}: the example call fails: {base}")
        return tried

    def with_value(slot, value):
        a, k = list(args), dict(kwargs)
        if slot[0] == "arg":
            a[slot[1]] = value
        else:
            k[slot[1]] = value
        return a, k

    for slot in slots:
        original = args[slot[1]] if slot[0] == "arg" else kwargs[slot[1]]
        for label, value, expect in _variants(original):
            tried += 1
            where = f"{name} ({slot[1]} = {label})"
            if name in OPTION_VALUES and _strict_options_case(value):
                expect = "any"
            kind, result = _outcome(fn, *with_value(slot, value))
            if kind == "other":
                problems.append(f"{where}: {result}")
                continue
            if expect == "type" and kind != "TypeError" and not (name in OPTION_VALUES and kind == "ValueError"):
                problems.append(f"{where}: expected TypeError, got {kind} {str(result)[:100]}")
            elif expect == "value" and kind != "ValueError":
                problems.append(f"{where}: expected ValueError, got {kind} {str(result)[:100]}")
            elif kind == "ok" and name not in NON_FINITE_OK and not _finite(_summary(result)):
                problems.append(f"{where}: non-finite result for finite input")
            elif expect == "same":
                ref_kind, ref = _outcome(fn, *with_value(slot, _float64_like(value, original)))
                if ref_kind != kind:
                    problems.append(f"{where}: {kind} but float64 gives {ref_kind} ({str(result)[:80]})")
                elif kind == "ok" and not _equal(_summary(result), _summary(ref)):
                    problems.append(f"{where}: differs from the float64 call")
    return tried


# ---- options classes: every numeric key of an instance, through from_dict and the property setter ----------
def _options_instances(c) -> dict:
    """Options instances reachable from the context (and their nested tables), by qualified class name."""
    names = {cls: f"{prefix}{cls.__name__}" for prefix, mod in
             [("", _core)] + [(f"{m}.", getattr(_core, m)) for m in SUBMODULES]
             for cls in vars(mod).values() if isinstance(cls, type) and _is_options(cls)}
    found: dict = {}

    def visit(x):
        if type(x) in names and names[type(x)] not in found:
            found[names[type(x)]] = x
            for attribute, p in vars(type(x)).items():
                if isinstance(p, property):
                    visit(getattr(x, attribute))
    for v in vars(c).values():
        visit(v)
    return found


def _names_key_and_domain(message: str, key: str, keys) -> bool:
    """A refused value's message: 'key: must be <domain>, got ...' or 'key: entry i must be <domain>, ...'
    (validate_value in mobman/options.hpp, from the field's declaration), 'key: cannot convert to float64 ...'
    or '... does not fit in a float64 number' for a number beyond float64, or a rule between keys ('lower: entry
    0 must be < upper') under another key of the table."""
    head, sep, rest = message.partition(": ")
    if not sep or head not in set(keys) | {key}:
        return False
    return any(s in f" {rest}" for s in (" must be ", "cannot convert to float64", "does not fit in a float64"))


# Values of an integer key: each refused with a ValueError (or TypeError) naming the key, or accepted.
_INTEGER_VARIANTS = [("2**2000", 2**2000), ("-2**70", -2**70), ("2**31", 2**31), ("-1", -1), ("0", 0), ("1.5", 1.5),
                     ("1.0", 1.0), ("True", True), ("'1'", "1"), ("nan", float("nan")), ("inf", float("inf")),
                     ("None", None), ("numpy int64 2**40", np.int64(2**40)), ("list", [1])]


def sweep_integer_key(name, cls, d, key, problems) -> int:
    for label, value in _INTEGER_VARIANTS:
        kind, result = _outcome(lambda x: cls.from_dict(dict(d, **{key: x})), [value], {})
        where = f"{name}.from_dict ({key} = {label})"
        if kind == "other":
            problems.append(f"{where}: {result}")
        elif kind in ("ValueError", "TypeError") and not str(result).startswith(key + ":"):
            problems.append(f"{where}: the error does not name the key: {str(result)[:100]}")
    return len(_INTEGER_VARIANTS)


def sweep_options(name, o, problems) -> int:
    cls, d, tried = type(o), o.to_dict(), 0
    for key, v in d.items():
        if isinstance(v, int) and not isinstance(v, bool):
            tried += sweep_integer_key(name, cls, d, key, problems)
            continue
        if isinstance(v, bool) or not (isinstance(v, float) or isinstance(v, np.ndarray) and v.dtype == np.float64):
            continue
        if isinstance(v, float) and not np.isfinite(v):
            v = 1.0  # a key that may be +-inf (an unbounded road region): its variants around a finite value
        attribute = key if hasattr(o, key) else key + "_"
        ways = [("from_dict", lambda x: cls.from_dict(dict(d, **{key: x})))]
        if hasattr(o, attribute):  # (a key of an inline table is the nested object's property)
            ways.append(("setter", lambda x: setattr(cls.from_dict(d), attribute, x)))
        for label, value, expect in _variants(v):
            expect = "any" if _strict_options_case(value) else expect
            for how, call in ways:
                tried += 1
                where = f"{name}.{how} ({key} = {label})"
                kind, result = _outcome(call, [value], {})
                if kind == "other":
                    problems.append(f"{where}: {result}")
                elif expect == "value" and kind == "ValueError" and not _names_key_and_domain(str(result), key,
                                                                                              cls.keys()):
                    problems.append(f"{where}: the error does not name the key and its domain: {str(result)[:100]}")
                elif expect == "type" and kind not in ("TypeError", "ValueError"):
                    problems.append(f"{where}: expected TypeError or ValueError, got {kind}")
                elif expect == "same":
                    ref_kind, ref = _outcome(call, [_float64_like(value, v)], {})
                    if ref_kind != kind:
                        problems.append(f"{where}: {kind} but float64 gives {ref_kind} ({str(result)[:80]})")
                    elif kind == "ok" and how == "from_dict" and not _equal(_summary(result), _summary(ref)):
                        problems.append(f"{where}: differs from the float64 call")
    return tried


def _limit_memory(extra_bytes=2**31):
    """Address space: what is mapped now plus 2 GiB, so that a huge conversion fails at once (MemoryError)."""
    with open("/proc/self/statm") as f:
        pages = int(f.read().split()[0])
    limit = pages * resource.getpagesize() + extra_bytes
    resource.setrlimit(resource.RLIMIT_AS, (limit, resource.getrlimit(resource.RLIMIT_AS)[1]))


def main() -> None:
    c = context()
    _limit_memory()
    found = callables()
    covered = set(EXAMPLES)
    missing = [n for n in found if n not in covered and not n.startswith("Options:")]
    problems: list[str] = []
    tried = 0
    for name in found:
        if name in EXAMPLES:
            print(name, file=sys.stderr, flush=True)  # the last name printed is the culprit of a crash
            tried += sweep_one(name, EXAMPLES[name], c, problems)
    instances = _options_instances(c)
    for name in found:
        if name.startswith("Options:"):
            if name[len("Options:"):] not in instances:
                missing.append(name)
                continue
            print(name, file=sys.stderr, flush=True)
            tried += sweep_options(name, instances[name[len("Options:"):]], problems)
    print(json.dumps({"functions": len(found) - len(missing), "inputs": tried, "missing": missing,
                      "problems": problems}))


if __name__ == "__main__":
    main()

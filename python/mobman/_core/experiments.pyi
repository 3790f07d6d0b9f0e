"""
The experiments of the scenarios (cpp/include/mobman/experiments).
"""
from __future__ import annotations
import mobman._core
import mobman._core.control
import mobman._core.plants
import mobman._core.references
import mobman._core.sim
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ArmControllerOptions', 'ArmTrackingOptions', 'ArmTrackingPlantOptions', 'BaseMracOptions', 'BaseTrackingOptions', 'PlanarRunOptions', 'StepOptions', 'arm_path_feasibility', 'base_mrac_step_response', 'planar_direct_step_response', 'planar_step_response', 'run_arm_tracking', 'run_base_mrac', 'run_base_tracking', 'run_planar_direct_mrac', 'run_planar_mrac']
class ArmControllerOptions:
    """
    The arm's joint-torque controller.
    
    Keys:
      kind: the control law (one of 'computed_torque', 'pd_gravity')
      natural_frequency: w per joint, K_P = w^2 [rad/s] (> 0)
      damping: zeta per joint, K_D = 2 zeta w (> 0)
      friction_compensation: F_hat(qd) of the controller's model in the law
      hold_compensation: computed torque evaluated at the middle of the hold interval (removes the O(dt) lag)
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> ArmControllerOptions:
        """
        From a dict (a TOML table); `where` is the table's key path, which prefixes the keys in errors.
        """
    @staticmethod
    def keys() -> list[str]:
        """
        The keys of a table of this type.
        """
    def __init__(self, **kwargs) -> None:
        """
        Every key given as a keyword (see the class documentation).
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> ArmControllerOptions:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def damping(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        """
        zeta per joint, K_D = 2 zeta w (> 0)
        """
    @damping.setter
    def damping(self, arg1: typing.Any) -> None:
        ...
    @property
    def friction_compensation(self) -> bool:
        """
        F_hat(qd) of the controller's model in the law
        """
    @friction_compensation.setter
    def friction_compensation(self, arg1: typing.Any) -> None:
        ...
    @property
    def hold_compensation(self) -> bool:
        """
        computed torque evaluated at the middle of the hold interval (removes the O(dt) lag)
        """
    @hold_compensation.setter
    def hold_compensation(self, arg1: typing.Any) -> None:
        ...
    @property
    def kind(self) -> str:
        """
        the control law (one of 'computed_torque', 'pd_gravity')
        """
    @kind.setter
    def kind(self, arg1: typing.Any) -> None:
        ...
    @property
    def natural_frequency(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        """
        w per joint, K_P = w^2 [rad/s] (> 0)
        """
    @natural_frequency.setter
    def natural_frequency(self, arg1: typing.Any) -> None:
        ...
class ArmTrackingPlantOptions:
    """
    The true arm of the tracking experiment.
    
    Keys:
      friction_smoothing_velocity: delta of the smooth friction tanh(qd/delta) [rad/s] (> 0)
      friction_scale: the true friction coefficients x this (>= 0)
      disturbance: joint torque disturbance
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> ArmTrackingPlantOptions:
        """
        From a dict (a TOML table); `where` is the table's key path, which prefixes the keys in errors.
        """
    @staticmethod
    def keys() -> list[str]:
        """
        The keys of a table of this type.
        """
    def __init__(self, **kwargs) -> None:
        """
        Every key given as a keyword (see the class documentation).
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> ArmTrackingPlantOptions:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def disturbance(self) -> mobman._core.plants.ArmDisturbance:
        """
        joint torque disturbance
        """
    @disturbance.setter
    def disturbance(self, arg1: typing.Any) -> None:
        ...
    @property
    def friction_scale(self) -> float:
        """
        the true friction coefficients x this (>= 0)
        """
    @friction_scale.setter
    def friction_scale(self, arg1: typing.Any) -> None:
        ...
    @property
    def friction_smoothing_velocity(self) -> float:
        """
        delta of the smooth friction tanh(qd/delta) [rad/s] (> 0)
        """
    @friction_smoothing_velocity.setter
    def friction_smoothing_velocity(self, arg1: typing.Any) -> None:
        ...
class ArmTrackingOptions:
    """
    The arm's computed-torque tracking (experiments/arm_tracking.hpp).
    
    Keys:
      simulation: duration, dt, substeps, integrator
      initial_error: q(0) = q_d(0) - initial_error [rad] (finite)
      trajectory: the flange path
      controller: the joint-torque controller
      model: the controller's model relative to the true arm
      plant: the true arm
      noise: measurement noise
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> ArmTrackingOptions:
        """
        From a dict (a TOML table); `where` is the table's key path, which prefixes the keys in errors.
        """
    @staticmethod
    def keys() -> list[str]:
        """
        The keys of a table of this type.
        """
    def __init__(self, **kwargs) -> None:
        """
        Every key given as a keyword (see the class documentation).
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> ArmTrackingOptions:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def controller(self) -> ArmControllerOptions:
        """
        the joint-torque controller
        """
    @controller.setter
    def controller(self, arg1: typing.Any) -> None:
        ...
    @property
    def initial_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        """
        q(0) = q_d(0) - initial_error [rad] (finite)
        """
    @initial_error.setter
    def initial_error(self, arg1: typing.Any) -> None:
        ...
    @property
    def model(self) -> mobman._core.ModelScaling:
        """
        the controller's model relative to the true arm
        """
    @model.setter
    def model(self, arg1: typing.Any) -> None:
        ...
    @property
    def noise(self) -> mobman._core.plants.ArmNoise:
        """
        measurement noise
        """
    @noise.setter
    def noise(self, arg1: typing.Any) -> None:
        ...
    @property
    def plant(self) -> ArmTrackingPlantOptions:
        """
        the true arm
        """
    @plant.setter
    def plant(self, arg1: typing.Any) -> None:
        ...
    @property
    def simulation(self) -> mobman._core.sim.SimulationOptions:
        """
        duration, dt, substeps, integrator
        """
    @simulation.setter
    def simulation(self, arg1: typing.Any) -> None:
        ...
    @property
    def trajectory(self) -> mobman._core.references.ArmPathOptions:
        """
        the flange path
        """
    @trajectory.setter
    def trajectory(self, arg1: typing.Any) -> None:
        ...
class BaseTrackingOptions:
    """
    The base's tracking (experiments/base_tracking.hpp).
    
    Keys:
      simulation: duration, dt, substeps, integrator
      plant: the simulated base (one of 'free_body', 'constrained')
      initial_pose: world [X, Y, theta] at t = 0 [m, m, rad] (finite)
      initial_velocity: body [v_x, v_y, omega] at t = 0 [m/s, m/s, rad/s] (finite)
      controller: the motion controller's gains
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> BaseTrackingOptions:
        """
        From a dict (a TOML table); `where` is the table's key path, which prefixes the keys in errors.
        """
    @staticmethod
    def keys() -> list[str]:
        """
        The keys of a table of this type.
        """
    def __init__(self, **kwargs) -> None:
        """
        Every key given as a keyword (see the class documentation).
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> BaseTrackingOptions:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def controller(self) -> mobman._core.control.BaseTrackingGains:
        """
        the motion controller's gains
        """
    @controller.setter
    def controller(self, arg1: typing.Any) -> None:
        ...
    @property
    def initial_pose(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        world [X, Y, theta] at t = 0 [m, m, rad] (finite)
        """
    @initial_pose.setter
    def initial_pose(self, arg1: typing.Any) -> None:
        ...
    @property
    def initial_velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        body [v_x, v_y, omega] at t = 0 [m/s, m/s, rad/s] (finite)
        """
    @initial_velocity.setter
    def initial_velocity(self, arg1: typing.Any) -> None:
        ...
    @property
    def plant(self) -> str:
        """
        the simulated base (one of 'free_body', 'constrained')
        """
    @plant.setter
    def plant(self, arg1: typing.Any) -> None:
        ...
    @property
    def simulation(self) -> mobman._core.sim.SimulationOptions:
        """
        duration, dt, substeps, integrator
        """
    @simulation.setter
    def simulation(self, arg1: typing.Any) -> None:
        ...
class BaseMracOptions:
    """
    MRAC of the real base (experiments/base_mrac.hpp).
    
    Keys:
      duration: simulated time [s] (> 0)
      dt: control period [s] (> 0)
      plant: the simulated base (one of 'free_body', 'constrained')
      initial_pose: world [X, Y, theta] at t = 0 [m, m, rad] (finite)
      initial_velocity: body [v_x, v_y, omega] at t = 0 [m/s, m/s, rad/s] (finite)
      kinematic: Kanayama's law (3.127)
      controller: the adaptive velocity loop
      payload: a payload put on board (absent: none)
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> BaseMracOptions:
        """
        From a dict (a TOML table); `where` is the table's key path, which prefixes the keys in errors.
        """
    @staticmethod
    def keys() -> list[str]:
        """
        The keys of a table of this type.
        """
    def __init__(self, **kwargs) -> None:
        """
        Every key given as a keyword (see the class documentation).
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> BaseMracOptions:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def controller(self) -> mobman._core.control.VelocityMracOptions:
        """
        the adaptive velocity loop
        """
    @controller.setter
    def controller(self, arg1: typing.Any) -> None:
        ...
    @property
    def dt(self) -> float:
        """
        control period [s] (> 0)
        """
    @dt.setter
    def dt(self, arg1: typing.Any) -> None:
        ...
    @property
    def duration(self) -> float:
        """
        simulated time [s] (> 0)
        """
    @duration.setter
    def duration(self, arg1: typing.Any) -> None:
        ...
    @property
    def initial_pose(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        world [X, Y, theta] at t = 0 [m, m, rad] (finite)
        """
    @initial_pose.setter
    def initial_pose(self, arg1: typing.Any) -> None:
        ...
    @property
    def initial_velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        body [v_x, v_y, omega] at t = 0 [m/s, m/s, rad/s] (finite)
        """
    @initial_velocity.setter
    def initial_velocity(self, arg1: typing.Any) -> None:
        ...
    @property
    def kinematic(self) -> mobman._core.control.KinematicTrackingGains:
        """
        Kanayama's law (3.127)
        """
    @kinematic.setter
    def kinematic(self, arg1: typing.Any) -> None:
        ...
    @property
    def payload(self) -> typing.Any:
        """
        a payload put on board (absent: none)
        """
    @payload.setter
    def payload(self, arg1: typing.Any) -> None:
        ...
    @property
    def plant(self) -> str:
        """
        the simulated base (one of 'free_body', 'constrained')
        """
    @plant.setter
    def plant(self, arg1: typing.Any) -> None:
        ...
class StepOptions:
    """
    A step response of a frozen adaptive loop.
    
    Keys:
      size: the step (finite)
      duration: how long the response is simulated [s] (> 0)
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> StepOptions:
        """
        From a dict (a TOML table); `where` is the table's key path, which prefixes the keys in errors.
        """
    @staticmethod
    def keys() -> list[str]:
        """
        The keys of a table of this type.
        """
    def __init__(self, **kwargs) -> None:
        """
        Every key given as a keyword (see the class documentation).
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> StepOptions:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def duration(self) -> float:
        """
        how long the response is simulated [s] (> 0)
        """
    @duration.setter
    def duration(self, arg1: typing.Any) -> None:
        ...
    @property
    def size(self) -> float:
        """
        the step (finite)
        """
    @size.setter
    def size(self, arg1: typing.Any) -> None:
        ...
class PlanarRunOptions:
    """
    A run of the seed's decoupled model.
    
    Keys:
      simulation: duration, dt, substeps, integrator
      initial_pose: [X, Y, theta] at t = 0 [m, m, rad] (finite)
      initial_velocity: [X', Y', theta'] at t = 0 [m/s, m/s, rad/s] (finite)
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> PlanarRunOptions:
        """
        From a dict (a TOML table); `where` is the table's key path, which prefixes the keys in errors.
        """
    @staticmethod
    def keys() -> list[str]:
        """
        The keys of a table of this type.
        """
    def __init__(self, **kwargs) -> None:
        """
        Every key given as a keyword (see the class documentation).
        """
    def __repr__(self) -> str:
        ...
    def replace(self, **kwargs) -> PlanarRunOptions:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def initial_pose(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [X, Y, theta] at t = 0 [m, m, rad] (finite)
        """
    @initial_pose.setter
    def initial_pose(self, arg1: typing.Any) -> None:
        ...
    @property
    def initial_velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        [X', Y', theta'] at t = 0 [m/s, m/s, rad/s] (finite)
        """
    @initial_velocity.setter
    def initial_velocity(self, arg1: typing.Any) -> None:
        ...
    @property
    def simulation(self) -> mobman._core.sim.SimulationOptions:
        """
        duration, dt, substeps, integrator
        """
    @simulation.setter
    def simulation(self, arg1: typing.Any) -> None:
        ...
def arm_path_feasibility(arm: mobman._core.Arm, trajectory: mobman._core.references.ArmPathOptions, duration: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex) -> dict:
    """
    Reach, joint position, velocity, acceleration and torque limits of a flange path sampled every dt.
    """
def base_mrac_step_response(plant: mobman._core.SkidSteer, model: mobman._core.SkidSteer, controller: mobman._core.control.VelocityMracOptions, theta: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], step: StepOptions, dt: typing.SupportsFloat | typing.SupportsIndex) -> mobman._core.sim.RunResult:
    """
    Step of v from rest with the estimates frozen at theta = [m_hat, J_hat].
    """
def planar_direct_step_response(plant: mobman._core.plants.PlanarPlantOptions, controller: mobman._core.control.PlanarDirectMracOptions, theta_x: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], step: StepOptions, dt: typing.SupportsFloat | typing.SupportsIndex) -> mobman._core.sim.RunResult:
    """
    Step of x_d with the x law's parameters frozen at theta_x.
    """
def planar_step_response(plant: mobman._core.plants.PlanarPlantOptions, controller: mobman._core.control.PlanarMracOptions, m_hat: typing.SupportsFloat | typing.SupportsIndex, I_hat: typing.SupportsFloat | typing.SupportsIndex, step: StepOptions, dt: typing.SupportsFloat | typing.SupportsIndex) -> mobman._core.sim.RunResult:
    """
    Step of x_d with the estimators frozen at (m_hat, I_hat) (Fig 5.5).
    """
def run_arm_tracking(arm: mobman._core.Arm, options: ArmTrackingOptions) -> tuple[dict, typing.Any]:
    """
    (report, run): the path's feasibility on the true arm and the run, None when the path has no joint reference (out of reach).
    """
def run_base_mrac(plant: mobman._core.SkidSteer, model: mobman._core.SkidSteer, reference: mobman._core.references.BaseTrajectory, options: BaseMracOptions) -> mobman._core.sim.RunResult:
    ...
def run_base_tracking(plant: mobman._core.SkidSteer, model: mobman._core.SkidSteer, reference: mobman._core.references.BaseTrajectory, options: BaseTrackingOptions) -> mobman._core.sim.RunResult:
    """
    `plant`: the true vehicle, `model`: the controller's.
    """
def run_planar_direct_mrac(plant: mobman._core.plants.PlanarPlantOptions, controller: mobman._core.control.PlanarDirectMracOptions, reference: mobman._core.references.BaseTrajectory, run: PlanarRunOptions) -> mobman._core.sim.RunResult:
    ...
def run_planar_mrac(plant: mobman._core.plants.PlanarPlantOptions, controller: mobman._core.control.PlanarMracOptions, reference: mobman._core.references.BaseTrajectory, run: PlanarRunOptions) -> mobman._core.sim.RunResult:
    ...

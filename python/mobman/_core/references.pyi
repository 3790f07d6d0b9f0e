"""
References (cpp/include/mobman/references).
"""
from __future__ import annotations
import mobman._core
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ArmPathOptions', 'BaseTrajectory', 'CartesianPathOptions', 'JointReference', 'NoBaseMotion', 'PoseStep']
class CartesianPathOptions:
    """
    A flange path p_i(t) = centre_i + velocity_i t + amplitude_i sin(w t + phase_i) at a constant orientation, base frame (references/cartesian_path.hpp).
    
    Keys:
      centre: c [m], base frame (finite)
      velocity: drift v [m/s] (finite)
      amplitude: amplitude per axis [m] (finite)
      phase: phase per axis [rad] (finite)
      angular_frequency: w [rad/s] (>= 0)
      orientation_rpy: flange orientation Rz(yaw) Ry(pitch) Rx(roll) [rad] (finite)
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> CartesianPathOptions:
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
    def replace(self, **kwargs) -> CartesianPathOptions:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def amplitude(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        amplitude per axis [m] (finite)
        """
    @amplitude.setter
    def amplitude(self, arg1: typing.Any) -> None:
        ...
    @property
    def angular_frequency(self) -> float:
        """
        w [rad/s] (>= 0)
        """
    @angular_frequency.setter
    def angular_frequency(self, arg1: typing.Any) -> None:
        ...
    @property
    def centre(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        c [m], base frame (finite)
        """
    @centre.setter
    def centre(self, arg1: typing.Any) -> None:
        ...
    @property
    def orientation_rpy(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        flange orientation Rz(yaw) Ry(pitch) Rx(roll) [rad] (finite)
        """
    @orientation_rpy.setter
    def orientation_rpy(self, arg1: typing.Any) -> None:
        ...
    @property
    def phase(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        phase per axis [rad] (finite)
        """
    @phase.setter
    def phase(self, arg1: typing.Any) -> None:
        ...
    @property
    def velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        drift v [m/s] (finite)
        """
    @velocity.setter
    def velocity(self, arg1: typing.Any) -> None:
        ...
class ArmPathOptions:
    """
    The [trajectory] table of an arm experiment: the flange path (its keys inline) and the IK start of its joint reference.
    
    Keys:
      path: the flange path
      initial_guess: ik_nearest's start at t0 [rad] (finite)
      ik_weights: ik_nearest's joint weights (>= 0)
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> ArmPathOptions:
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
    def replace(self, **kwargs) -> ArmPathOptions:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def ik_weights(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        """
        ik_nearest's joint weights (>= 0)
        """
    @ik_weights.setter
    def ik_weights(self, arg1: typing.Any) -> None:
        ...
    @property
    def initial_guess(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        """
        ik_nearest's start at t0 [rad] (finite)
        """
    @initial_guess.setter
    def initial_guess(self, arg1: typing.Any) -> None:
        ...
    @property
    def path(self) -> CartesianPathOptions:
        """
        the flange path
        """
    @path.setter
    def path(self, arg1: typing.Any) -> None:
        ...
class BaseTrajectory:
    """
    A base reference with analytic derivatives (references/base_trajectory.hpp): the guide point's path, its heading and eta_d = [v_d, omega_d]; world frame, SI units.
    """
    @staticmethod
    def from_dict(table: dict, x_icr: typing.SupportsFloat | typing.SupportsIndex = 0.0, where: str = 'reference') -> BaseTrajectory:
        """
        From a table: type = 'line' (start, heading, speed), 'circle' (centre, radius, speed, phase, ccw), 'figure_eight' (centre, amplitude, period), 'sine' (start, speed, amplitude, wavenumber) or 'waypoints' (t, points, start_velocity, end_velocity, min_speed); x_icr: the base's guide point.
        """
    def sample(self, t: typing.Any) -> dict:
        """
        Samples at times t (any shape): dict q, q_dot, q_ddot (CoM pose, world), eta, eta_dot.
        """
    @property
    def end_time(self) -> float:
        """
        End of the definition [s] (inf: unbounded).
        """
class PoseStep:
    """
    q_d = (size, 0, 0) at rest: a step of X_d [m] (references/base_steps.hpp).
    """
    def __init__(self, size: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def size(self) -> float:
        ...
class NoBaseMotion:
    """
    Every sample zero: a velocity loop commanded directly.
    """
    def __init__(self) -> None:
        ...
class JointReference:
    """
    The arm's joint reference of a flange path on the loop's time grid, at a constant arm angle and IK branch (references/joint_reference.hpp). Check `report` before running: an incomplete reference (out of reach) cannot be run.
    """
    def __init__(self, arm: mobman._core.Arm, trajectory: ArmPathOptions, t0: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex, steps: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def sample(self, t: typing.Any) -> dict:
        """
        The grid samples nearest to t (any shape): dict q, qd, qdd [rad, rad/s, rad/s^2], position (the flange's, base frame) [m].
        """
    @property
    def report(self) -> dict:
        """
        Feasibility: reach, joint limits, torques, singularity (first violation per kind).
        """
    @property
    def steps(self) -> int:
        """
        Samples on the grid (fewer when incomplete).
        """

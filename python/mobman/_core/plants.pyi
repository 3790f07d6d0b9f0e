"""
Plants and their options (cpp/include/mobman/plants).
"""
from __future__ import annotations
import mobman._core
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ArmDisturbance', 'ArmNoise', 'ArmPlant', 'ConstrainedPlant', 'DecoupledPlanarPlant', 'FreeBodyPlant', 'Payload', 'PlanarPlantOptions']
class ArmDisturbance:
    """
    Joint torque disturbance bias + amplitude sin(2 pi f t).
    
    Keys:
      disturbance_bias: constant joint torque disturbance [N m] (finite)
      disturbance_amplitude: amplitude of the sinusoidal disturbance [N m] (finite)
      disturbance_frequency: frequency of the sinusoidal disturbance [Hz] (>= 0)
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> ArmDisturbance:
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
    def replace(self, **kwargs) -> ArmDisturbance:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def disturbance_amplitude(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        """
        amplitude of the sinusoidal disturbance [N m] (finite)
        """
    @disturbance_amplitude.setter
    def disturbance_amplitude(self, arg1: typing.Any) -> None:
        ...
    @property
    def disturbance_bias(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        """
        constant joint torque disturbance [N m] (finite)
        """
    @disturbance_bias.setter
    def disturbance_bias(self, arg1: typing.Any) -> None:
        ...
    @property
    def disturbance_frequency(self) -> float:
        """
        frequency of the sinusoidal disturbance [Hz] (>= 0)
        """
    @disturbance_frequency.setter
    def disturbance_frequency(self, arg1: typing.Any) -> None:
        ...
class ArmNoise:
    """
    Gaussian joint position and rate noise from a seeded generator.
    
    Keys:
      position_std: joint position noise [rad] (>= 0)
      velocity_std: joint rate noise [rad/s] (>= 0)
      seed: seed of the noise generator (in [0, 2147483647])
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> ArmNoise:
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
    def replace(self, **kwargs) -> ArmNoise:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def position_std(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        """
        joint position noise [rad] (>= 0)
        """
    @position_std.setter
    def position_std(self, arg1: typing.Any) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        seed of the noise generator (in [0, 2147483647])
        """
    @seed.setter
    def seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def velocity_std(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        """
        joint rate noise [rad/s] (>= 0)
        """
    @velocity_std.setter
    def velocity_std(self, arg1: typing.Any) -> None:
        ...
class Payload:
    """
    A payload put on board at once: mass and yaw inertia from `time` on.
    
    Keys:
      time: when it is put on board [s] (finite)
      mass: the vehicle's mass from then on [kg] (> 0)
      yaw_inertia: the vehicle's yaw inertia from then on [kg m^2] (> 0)
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> Payload:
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
    def replace(self, **kwargs) -> Payload:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def mass(self) -> float:
        """
        the vehicle's mass from then on [kg] (> 0)
        """
    @mass.setter
    def mass(self, arg1: typing.Any) -> None:
        ...
    @property
    def time(self) -> float:
        """
        when it is put on board [s] (finite)
        """
    @time.setter
    def time(self, arg1: typing.Any) -> None:
        ...
    @property
    def yaw_inertia(self) -> float:
        """
        the vehicle's yaw inertia from then on [kg m^2] (> 0)
        """
    @yaw_inertia.setter
    def yaw_inertia(self, arg1: typing.Any) -> None:
        ...
class PlanarPlantOptions:
    """
    The seed's decoupled planar plant (4.11)-(4.13).
    
    Keys:
      mass: m [kg] (> 0)
      yaw_inertia: I [kg m^2] (> 0)
      payload: a payload put on board (absent: none)
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> PlanarPlantOptions:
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
    def replace(self, **kwargs) -> PlanarPlantOptions:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def mass(self) -> float:
        """
        m [kg] (> 0)
        """
    @mass.setter
    def mass(self, arg1: typing.Any) -> None:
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
    def yaw_inertia(self) -> float:
        """
        I [kg m^2] (> 0)
        """
    @yaw_inertia.setter
    def yaw_inertia(self, arg1: typing.Any) -> None:
        ...
class ArmPlant:
    """
    The 7-joint arm integrated with its true model: friction, saturation at the peak torques, disturbance, measurement noise (plants/arm_plant.hpp). State [q; qd], input: demanded joint torques [N m].
    """
    input_size: typing.ClassVar[int] = 7
    state_size: typing.ClassVar[int] = 14
    @staticmethod
    def state(q: typing.Any, qd: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    def __init__(self, model: mobman._core.Arm, disturbance: ArmDisturbance | None = None, noise: ArmNoise | None = None) -> None:
        """
        None: no disturbance, no noise.
        """
    def derivative(self, state: typing.Any, input: typing.Any, t: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        dx/dt of the state for the input at time t.
        """
class FreeBodyPlant:
    """
    The skid-steer base as a free planar body with wheel friction, driven by its electrical drive (plants/free_body_plant.hpp). State [X, Y, theta, X', Y', theta', i_L, i_R] (world), input: side voltages [V].
    """
    input_size: typing.ClassVar[int] = 2
    state_size: typing.ClassVar[int] = 8
    @staticmethod
    def state(pose: typing.Any, body_velocity: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The state at a world pose and a body velocity [v_x, v_y, omega].
        """
    def __init__(self, base: mobman._core.SkidSteer, payload: Payload | None = None) -> None:
        ...
    def derivative(self, state: typing.Any, input: typing.Any, t: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        dx/dt of the state for the input at time t.
        """
class ConstrainedPlant:
    """
    The skid-steer base on its constrained model (3.121) with the drive (plants/constrained_plant.hpp). State [X, Y, theta, v, omega, i_L, i_R].
    """
    input_size: typing.ClassVar[int] = 2
    state_size: typing.ClassVar[int] = 7
    @staticmethod
    def state(pose: typing.Any, eta: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The state at a world pose and eta = [v, omega].
        """
    def __init__(self, base: mobman._core.SkidSteer) -> None:
        ...
    def derivative(self, state: typing.Any, input: typing.Any, t: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        dx/dt of the state for the input at time t.
        """
class DecoupledPlanarPlant:
    """
    The seed's decoupled double integrators (4.11)-(4.13) (plants/decoupled_planar_plant.hpp). State [X, Y, theta, X', Y', theta'].
    """
    input_size: typing.ClassVar[int] = 3
    state_size: typing.ClassVar[int] = 6
    def __init__(self, options: PlanarPlantOptions) -> None:
        ...
    def derivative(self, state: typing.Any, input: typing.Any, t: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        dx/dt of the state for the input at time t.
        """

"""
The loop: settings, run() and its result (cpp/include/mobman/sim).
"""
from __future__ import annotations
import numpy
import numpy.typing
import typing
__all__: list[str] = ['LoopSettings', 'RunResult', 'SimulationOptions', 'run']
class LoopSettings:
    """
    The loop's time grid and integration (sim/loop.hpp).
    
    Keys:
      dt: control period [s] (> 0)
      steps: number of control periods (>= 1)
      substeps: integration steps per control period (in [1, 1000])
      integrator: integration method (one of 'rk4', 'semi_implicit_euler')
      t0: time of the first sample [s] (finite)
    """
    @staticmethod
    def for_duration(duration: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex, substeps: typing.SupportsInt | typing.SupportsIndex = 1, integrator: str = 'rk4') -> LoopSettings:
        """
        round(duration / dt) periods of dt from t = 0.
        """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> LoopSettings:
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
    def replace(self, **kwargs) -> LoopSettings:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def dt(self) -> float:
        """
        control period [s] (> 0)
        """
    @dt.setter
    def dt(self, arg1: typing.Any) -> None:
        ...
    @property
    def integrator(self) -> str:
        """
        integration method (one of 'rk4', 'semi_implicit_euler')
        """
    @integrator.setter
    def integrator(self, arg1: typing.Any) -> None:
        ...
    @property
    def steps(self) -> int:
        """
        number of control periods (>= 1)
        """
    @steps.setter
    def steps(self, arg1: typing.Any) -> None:
        ...
    @property
    def substeps(self) -> int:
        """
        integration steps per control period (in [1, 1000])
        """
    @substeps.setter
    def substeps(self, arg1: typing.Any) -> None:
        ...
    @property
    def t0(self) -> float:
        """
        time of the first sample [s] (finite)
        """
    @t0.setter
    def t0(self, arg1: typing.Any) -> None:
        ...
class SimulationOptions:
    """
    A run of `duration` seconds at period dt.
    
    Keys:
      duration: simulated time [s] (> 0)
      dt: control period [s] (> 0)
      substeps: integration steps per control period (in [1, 1000])
      integrator: integration method (one of 'rk4', 'semi_implicit_euler')
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> SimulationOptions:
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
    def loop(self) -> LoopSettings:
        """
        The loop settings: round(duration / dt) periods from t = 0.
        """
    def replace(self, **kwargs) -> SimulationOptions:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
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
    def integrator(self) -> str:
        """
        integration method (one of 'rk4', 'semi_implicit_euler')
        """
    @integrator.setter
    def integrator(self, arg1: typing.Any) -> None:
        ...
    @property
    def substeps(self) -> int:
        """
        integration steps per control period (in [1, 1000])
        """
    @substeps.setter
    def substeps(self, arg1: typing.Any) -> None:
        ...
class RunResult:
    """
    The result of a run: its log (one row per control period), its status ('ok', or 'non_finite' when the state diverged and the run stopped), the samples recorded, the time reached and the final state.
    """
    @property
    def channels(self) -> list[str]:
        ...
    @property
    def final_state(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def log(self) -> dict:
        """
        dict: channel name -> array (steps_done,) or (steps_done, width); 't' is the sample time [s].
        """
    @property
    def ok(self) -> bool:
        ...
    @property
    def status(self) -> str:
        ...
    @property
    def steps_done(self) -> int:
        ...
    @property
    def t_end(self) -> float:
        """
        Time reached [s].
        """
def run(plant: typing.Any, controller: typing.Any, reference: typing.Any, initial_state: typing.Any, loop: LoopSettings) -> RunResult:
    """
    Runs `controller` on `plant` along `reference` from `initial_state` (the plant's state vector) over the loop's grid, recording every channel the three declare. A continuous-time controller is integrated with the plant from its initial_state(). The controller keeps its state afterwards. TypeError when the three do not fit together.
    """

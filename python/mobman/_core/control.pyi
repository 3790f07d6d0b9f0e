"""
Controllers and their options (cpp/include/mobman/control).
"""
from __future__ import annotations
import mobman._core
import numpy
import numpy.typing
import typing
__all__: list[str] = ['BaseMracController', 'BaseTrackingController', 'BaseTrackingGains', 'ComputedTorque', 'DirectMracOptions', 'GradientEstimator', 'GradientEstimatorOptions', 'KinematicTrackingGains', 'MracVelocityStep', 'MrcGains', 'PdGravity', 'PlanarDirectMrac', 'PlanarDirectMracOptions', 'PlanarMrac', 'PlanarMracOptions', 'ReferenceModel', 'ReferenceModelOptions', 'VelocityControllerGains', 'VelocityMracOptions']
class ReferenceModel:
    """
    Second-order reference model W_m = wn^2/(s^2 + 2 zeta wn s + wn^2) (seed 4.1).
    """
    @staticmethod
    def from_specs(settling_time: typing.SupportsFloat | typing.SupportsIndex, overshoot_pct: typing.SupportsFloat | typing.SupportsIndex, band: typing.SupportsFloat | typing.SupportsIndex = 0.02) -> ReferenceModel:
        """
        Exact wn, zeta for a settling time [s] (2 % band) and percent overshoot.
        """
    def __init__(self, wn: typing.SupportsFloat | typing.SupportsIndex, zeta: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def inverse(self, yd: typing.SupportsFloat | typing.SupportsIndex, yd_dot: typing.SupportsFloat | typing.SupportsIndex, yd_ddot: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        r = W_m^-1 y_d: the input that makes the model output follow y_d.
        """
    def settling_time(self, band: typing.SupportsFloat | typing.SupportsIndex = 0.02) -> float:
        ...
    def step_response(self, t: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Unit step response at times t [s] (exact).
        """
    @property
    def overshoot_pct(self) -> float:
        ...
    @property
    def wn(self) -> float:
        ...
    @property
    def zeta(self) -> float:
        ...
class MrcGains:
    """
    Model-reference gains for the plant 1/(m s^2) (seed 4.2-4.5, docs/seed-errata.md).
    """
    @staticmethod
    def matching(model: ReferenceModel, lambda_: typing.SupportsFloat | typing.SupportsIndex, m: typing.SupportsFloat | typing.SupportsIndex) -> MrcGains:
        ...
    @property
    def c0(self) -> float:
        ...
    @property
    def theta1(self) -> float:
        ...
    @property
    def theta2(self) -> float:
        ...
    @property
    def theta3(self) -> float:
        ...
class GradientEstimator:
    """
    Normalised gradient estimator with projection for z = theta^T phi (seed 4.27-4.29 corrected).
    """
    frozen: bool
    def __init__(self, gamma: typing.Any, initial: typing.Any, lower: typing.Any = None, upper: typing.Any = None, ball_center: typing.Any = None, ball_radius: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha: typing.SupportsFloat | typing.SupportsIndex = 1.0, sigma: typing.SupportsFloat | typing.SupportsIndex = 0.0, dead_zone: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def contains(self, arg0: typing.Any) -> bool:
        ...
    def update(self, z: typing.SupportsFloat | typing.SupportsIndex, phi: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def estimate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class KinematicTrackingGains:
    """
    Kanayama's tracking law (3.127).
    
    Keys:
      k_x: along-track gain [1/s] (> 0)
      k_y: cross-track gain [1/m^2] (> 0)
      k_theta: heading gain [1/m] (> 0)
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> KinematicTrackingGains:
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
    def replace(self, **kwargs) -> KinematicTrackingGains:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def k_theta(self) -> float:
        """
        heading gain [1/m] (> 0)
        """
    @k_theta.setter
    def k_theta(self, arg1: typing.Any) -> None:
        ...
    @property
    def k_x(self) -> float:
        """
        along-track gain [1/s] (> 0)
        """
    @k_x.setter
    def k_x(self, arg1: typing.Any) -> None:
        ...
    @property
    def k_y(self) -> float:
        """
        cross-track gain [1/m^2] (> 0)
        """
    @k_y.setter
    def k_y(self, arg1: typing.Any) -> None:
        ...
class VelocityControllerGains:
    """
    The PI velocity loop on (3.121).
    
    Keys:
      velocity_bandwidth: K_p of the velocity loop [1/s] (> 0)
      velocity_integral: K_i of the velocity loop [1/s^2] (>= 0)
      current_bandwidth: bandwidth of the drive's current loop [rad/s] (> 0)
      model_feedforward: Cbar eta + Rbar of (3.121) fed forward
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> VelocityControllerGains:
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
    def replace(self, **kwargs) -> VelocityControllerGains:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def current_bandwidth(self) -> float:
        """
        bandwidth of the drive's current loop [rad/s] (> 0)
        """
    @current_bandwidth.setter
    def current_bandwidth(self, arg1: typing.Any) -> None:
        ...
    @property
    def model_feedforward(self) -> bool:
        """
        Cbar eta + Rbar of (3.121) fed forward
        """
    @model_feedforward.setter
    def model_feedforward(self, arg1: typing.Any) -> None:
        ...
    @property
    def velocity_bandwidth(self) -> float:
        """
        K_p of the velocity loop [1/s] (> 0)
        """
    @velocity_bandwidth.setter
    def velocity_bandwidth(self, arg1: typing.Any) -> None:
        ...
    @property
    def velocity_integral(self) -> float:
        """
        K_i of the velocity loop [1/s^2] (>= 0)
        """
    @velocity_integral.setter
    def velocity_integral(self, arg1: typing.Any) -> None:
        ...
class BaseTrackingGains:
    """
    Fig 3.23: both laws' gains in one table.
    
    Keys:
      kinematic: Kanayama's law (3.127)
      velocity: the velocity loop on (3.121)
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> BaseTrackingGains:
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
    def replace(self, **kwargs) -> BaseTrackingGains:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def kinematic(self) -> KinematicTrackingGains:
        """
        Kanayama's law (3.127)
        """
    @kinematic.setter
    def kinematic(self, arg1: typing.Any) -> None:
        ...
    @property
    def velocity(self) -> VelocityControllerGains:
        """
        the velocity loop on (3.121)
        """
    @velocity.setter
    def velocity(self, arg1: typing.Any) -> None:
        ...
class GradientEstimatorOptions:
    """
    Normalised gradient with projection (4.27-4.29 corrected).
    
    Keys:
      gamma: diagonal adaptation gains (> 0)
      initial: theta(0), inside the set (finite)
      lower: box: lower bounds (empty: none) (finite (or +-inf))
      upper: box: upper bounds (empty: none) (finite (or +-inf))
      ball_center: ball constraint: centre (with ball_radius > 0) (finite)
      ball_radius: ball constraint: radius (0: none) (>= 0)
      alpha: normalisation weight: m_s^2 = 1 + alpha |phi|^2 (>= 0)
      sigma: leakage towards theta(0) (sigma-modification) (>= 0)
      dead_zone: no adaptation while |eps m_s| <= dead_zone (>= 0)
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> GradientEstimatorOptions:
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
    def replace(self, **kwargs) -> GradientEstimatorOptions:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def alpha(self) -> float:
        """
        normalisation weight: m_s^2 = 1 + alpha |phi|^2 (>= 0)
        """
    @alpha.setter
    def alpha(self, arg1: typing.Any) -> None:
        ...
    @property
    def ball_center(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        ball constraint: centre (with ball_radius > 0) (finite)
        """
    @ball_center.setter
    def ball_center(self, arg1: typing.Any) -> None:
        ...
    @property
    def ball_radius(self) -> float:
        """
        ball constraint: radius (0: none) (>= 0)
        """
    @ball_radius.setter
    def ball_radius(self, arg1: typing.Any) -> None:
        ...
    @property
    def dead_zone(self) -> float:
        """
        no adaptation while |eps m_s| <= dead_zone (>= 0)
        """
    @dead_zone.setter
    def dead_zone(self, arg1: typing.Any) -> None:
        ...
    @property
    def gamma(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        diagonal adaptation gains (> 0)
        """
    @gamma.setter
    def gamma(self, arg1: typing.Any) -> None:
        ...
    @property
    def initial(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        theta(0), inside the set (finite)
        """
    @initial.setter
    def initial(self, arg1: typing.Any) -> None:
        ...
    @property
    def lower(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        box: lower bounds (empty: none) (finite (or +-inf))
        """
    @lower.setter
    def lower(self, arg1: typing.Any) -> None:
        ...
    @property
    def sigma(self) -> float:
        """
        leakage towards theta(0) (sigma-modification) (>= 0)
        """
    @sigma.setter
    def sigma(self, arg1: typing.Any) -> None:
        ...
    @property
    def upper(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        box: upper bounds (empty: none) (finite (or +-inf))
        """
    @upper.setter
    def upper(self, arg1: typing.Any) -> None:
        ...
class VelocityMracOptions:
    """
    MRAC of the base's eta = [v, omega] (docs/mrac.md).
    
    Keys:
      settling_time_v: 2 % settling time of v's reference model [s] (> 0)
      settling_time_w: 2 % settling time of omega's reference model [s] (> 0)
      filter_pole: lambda of the parametric model's 1/(s + lambda) [1/s] (> 0)
      current_bandwidth: bandwidth of the drive's current loop [rad/s] (> 0)
      prefilter: r = eta_c + eta_d_dot / a (the reference's acceleration fed forward)
      freeze_when_saturated: estimator frozen while the drive limits the current
      measured_lateral_velocity: resistance at the measured v_y (else at v_y = -x_ICR omega of 3.87)
      estimator: normalised gradient estimator of theta = [m, J]
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> VelocityMracOptions:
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
    def replace(self, **kwargs) -> VelocityMracOptions:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def current_bandwidth(self) -> float:
        """
        bandwidth of the drive's current loop [rad/s] (> 0)
        """
    @current_bandwidth.setter
    def current_bandwidth(self, arg1: typing.Any) -> None:
        ...
    @property
    def estimator(self) -> GradientEstimatorOptions:
        """
        normalised gradient estimator of theta = [m, J]
        """
    @estimator.setter
    def estimator(self, arg1: typing.Any) -> None:
        ...
    @property
    def filter_pole(self) -> float:
        """
        lambda of the parametric model's 1/(s + lambda) [1/s] (> 0)
        """
    @filter_pole.setter
    def filter_pole(self, arg1: typing.Any) -> None:
        ...
    @property
    def freeze_when_saturated(self) -> bool:
        """
        estimator frozen while the drive limits the current
        """
    @freeze_when_saturated.setter
    def freeze_when_saturated(self, arg1: typing.Any) -> None:
        ...
    @property
    def measured_lateral_velocity(self) -> bool:
        """
        resistance at the measured v_y (else at v_y = -x_ICR omega of 3.87)
        """
    @measured_lateral_velocity.setter
    def measured_lateral_velocity(self, arg1: typing.Any) -> None:
        ...
    @property
    def prefilter(self) -> bool:
        """
        r = eta_c + eta_d_dot / a (the reference's acceleration fed forward)
        """
    @prefilter.setter
    def prefilter(self, arg1: typing.Any) -> None:
        ...
    @property
    def settling_time_v(self) -> float:
        """
        2 % settling time of v's reference model [s] (> 0)
        """
    @settling_time_v.setter
    def settling_time_v(self, arg1: typing.Any) -> None:
        ...
    @property
    def settling_time_w(self) -> float:
        """
        2 % settling time of omega's reference model [s] (> 0)
        """
    @settling_time_w.setter
    def settling_time_w(self, arg1: typing.Any) -> None:
        ...
class ReferenceModelOptions:
    """
    W_m from wn, zeta or from specifications.
    
    Keys:
      wn: natural frequency [rad/s] (with zeta)
      zeta: damping ratio (with wn)
      settling_time: 2 % settling time [s] (with overshoot_pct, instead of wn and zeta)
      overshoot_pct: percent overshoot (with settling_time)
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> ReferenceModelOptions:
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
    def model(self) -> ReferenceModel:
        ...
    def replace(self, **kwargs) -> ReferenceModelOptions:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def overshoot_pct(self) -> typing.Any:
        """
        percent overshoot (with settling_time)
        """
    @overshoot_pct.setter
    def overshoot_pct(self, arg1: typing.Any) -> None:
        ...
    @property
    def settling_time(self) -> typing.Any:
        """
        2 % settling time [s] (with overshoot_pct, instead of wn and zeta)
        """
    @settling_time.setter
    def settling_time(self, arg1: typing.Any) -> None:
        ...
    @property
    def wn(self) -> typing.Any:
        """
        natural frequency [rad/s] (with zeta)
        """
    @wn.setter
    def wn(self, arg1: typing.Any) -> None:
        ...
    @property
    def zeta(self) -> typing.Any:
        """
        damping ratio (with wn)
        """
    @zeta.setter
    def zeta(self, arg1: typing.Any) -> None:
        ...
class PlanarMracOptions:
    """
    The seed's indirect MRAC on the decoupled model.
    
    Keys:
      model: reference model W_m (4.1)
      lambda: Lambda(s) = s + lambda of the control law (4.2) [1/s] (> 0)
      filter_pole: (s + lf)^2 of the parametric model (4.20) [1/s] (> 0)
      mass_estimation: how the x and y axes estimate the mass (one of 'average', 'separate', 'joint')
      prefilter: r = W_m^-1 q_d (exact tracking) instead of r = q_d
      mass: estimator of m (one parameter, 4.27-4.28)
      inertia: estimator of I (one parameter, 4.29)
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> PlanarMracOptions:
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
    def replace(self, **kwargs) -> PlanarMracOptions:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def filter_pole(self) -> float:
        """
        (s + lf)^2 of the parametric model (4.20) [1/s] (> 0)
        """
    @filter_pole.setter
    def filter_pole(self, arg1: typing.Any) -> None:
        ...
    @property
    def inertia(self) -> GradientEstimatorOptions:
        """
        estimator of I (one parameter, 4.29)
        """
    @inertia.setter
    def inertia(self, arg1: typing.Any) -> None:
        ...
    @property
    def lambda_(self) -> float:
        """
        Lambda(s) = s + lambda of the control law (4.2) [1/s] (> 0)
        """
    @lambda_.setter
    def lambda_(self, arg1: typing.Any) -> None:
        ...
    @property
    def mass(self) -> GradientEstimatorOptions:
        """
        estimator of m (one parameter, 4.27-4.28)
        """
    @mass.setter
    def mass(self, arg1: typing.Any) -> None:
        ...
    @property
    def mass_estimation(self) -> str:
        """
        how the x and y axes estimate the mass (one of 'average', 'separate', 'joint')
        """
    @mass_estimation.setter
    def mass_estimation(self, arg1: typing.Any) -> None:
        ...
    @property
    def model(self) -> ReferenceModelOptions:
        """
        reference model W_m (4.1)
        """
    @model.setter
    def model(self, arg1: typing.Any) -> None:
        ...
    @property
    def prefilter(self) -> bool:
        """
        r = W_m^-1 q_d (exact tracking) instead of r = q_d
        """
    @prefilter.setter
    def prefilter(self, arg1: typing.Any) -> None:
        ...
class DirectMracOptions:
    """
    The direct MRAC of one axis (control/adaptive/direct_mrac.hpp).
    
    Keys:
      model: reference model W_m (4.1)
      lambda: Lambda(s) = s + lambda of the control law (4.2) [1/s] (> 0)
      spr_pole: p0 of L(s) = s + p0, in (0, 2 zeta wn) [1/s] (> 0)
      parametrization: which parameters are adapted (one of 'full', 'structured')
      mass_initial: prior: initial mass (or inertia) (> 0)
      mass_lower: prior: lower bound (> 0)
      mass_upper: prior: upper bound (> 0)
      box_margin: widening of the full parametrisation's box (>= 0)
      gamma: adaptation gains of the relative parameters (> 0)
      sigma: sigma-modification towards theta(0) (>= 0)
      dead_zone: no adaptation while |e1| <= dead_zone [m] (>= 0)
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> DirectMracOptions:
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
    def replace(self, **kwargs) -> DirectMracOptions:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def box_margin(self) -> float:
        """
        widening of the full parametrisation's box (>= 0)
        """
    @box_margin.setter
    def box_margin(self, arg1: typing.Any) -> None:
        ...
    @property
    def dead_zone(self) -> float:
        """
        no adaptation while |e1| <= dead_zone [m] (>= 0)
        """
    @dead_zone.setter
    def dead_zone(self, arg1: typing.Any) -> None:
        ...
    @property
    def gamma(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        adaptation gains of the relative parameters (> 0)
        """
    @gamma.setter
    def gamma(self, arg1: typing.Any) -> None:
        ...
    @property
    def lambda_(self) -> float:
        """
        Lambda(s) = s + lambda of the control law (4.2) [1/s] (> 0)
        """
    @lambda_.setter
    def lambda_(self, arg1: typing.Any) -> None:
        ...
    @property
    def mass_initial(self) -> float:
        """
        prior: initial mass (or inertia) (> 0)
        """
    @mass_initial.setter
    def mass_initial(self, arg1: typing.Any) -> None:
        ...
    @property
    def mass_lower(self) -> float:
        """
        prior: lower bound (> 0)
        """
    @mass_lower.setter
    def mass_lower(self, arg1: typing.Any) -> None:
        ...
    @property
    def mass_upper(self) -> float:
        """
        prior: upper bound (> 0)
        """
    @mass_upper.setter
    def mass_upper(self, arg1: typing.Any) -> None:
        ...
    @property
    def model(self) -> ReferenceModelOptions:
        """
        reference model W_m (4.1)
        """
    @model.setter
    def model(self, arg1: typing.Any) -> None:
        ...
    @property
    def parametrization(self) -> str:
        """
        which parameters are adapted (one of 'full', 'structured')
        """
    @parametrization.setter
    def parametrization(self, arg1: typing.Any) -> None:
        ...
    @property
    def sigma(self) -> float:
        """
        sigma-modification towards theta(0) (>= 0)
        """
    @sigma.setter
    def sigma(self, arg1: typing.Any) -> None:
        ...
    @property
    def spr_pole(self) -> float:
        """
        p0 of L(s) = s + p0, in (0, 2 zeta wn) [1/s] (> 0)
        """
    @spr_pole.setter
    def spr_pole(self, arg1: typing.Any) -> None:
        ...
class PlanarDirectMracOptions:
    """
    The direct MRAC on the decoupled model.
    
    Keys:
      mass: the x and y axes' law (priors of the mass)
      inertia: the theta axis' law (priors of the yaw inertia)
      prefilter: r = W_m^-1 q_d (exact tracking) instead of r = q_d
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> PlanarDirectMracOptions:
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
    def replace(self, **kwargs) -> PlanarDirectMracOptions:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def inertia(self) -> DirectMracOptions:
        """
        the theta axis' law (priors of the yaw inertia)
        """
    @inertia.setter
    def inertia(self, arg1: typing.Any) -> None:
        ...
    @property
    def mass(self) -> DirectMracOptions:
        """
        the x and y axes' law (priors of the mass)
        """
    @mass.setter
    def mass(self, arg1: typing.Any) -> None:
        ...
    @property
    def prefilter(self) -> bool:
        """
        r = W_m^-1 q_d (exact tracking) instead of r = q_d
        """
    @prefilter.setter
    def prefilter(self, arg1: typing.Any) -> None:
        ...
class ComputedTorque:
    """
    Computed torque (3.60)-(3.61) corrected on the controller's model (control/arm/computed_torque.hpp).
    """
    def __init__(self, model: mobman._core.Arm, natural_frequency: typing.Any, damping: typing.Any, friction_compensation: bool = True, hold_interval: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        K_P = w^2, K_D = 2 zeta w per joint; hold_interval: the control period of a zero-order-hold loop (0: the continuous law).
        """
class PdGravity:
    """
    PD + gravity compensation (control/arm/pd_gravity.hpp).
    """
    def __init__(self, model: mobman._core.Arm, natural_frequency: typing.Any, damping: typing.Any, q0: typing.Any, friction_compensation: bool = True) -> None:
        """
        Gains scaled by diag M(q0) (the computed-torque ones per joint).
        """
class BaseTrackingController:
    """
    Fig 3.23: Kanayama's law and the PI velocity loop through the drive stage (control/base/base_tracking_controller.hpp).
    """
    def __init__(self, model: mobman._core.SkidSteer, kinematic: KinematicTrackingGains, velocity: VelocityControllerGains, dt: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class BaseMracController:
    """
    Fig 3.23 with the adaptive velocity loop (control/base/velocity_mrac.hpp).
    """
    def __init__(self, model: mobman._core.SkidSteer, kinematic: KinematicTrackingGains, mrac: VelocityMracOptions, dt: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def reset_model(self, eta: typing.Any) -> None:
        """
        Starts the reference model at eta = [v, omega] (e.g. the plant's initial velocity).
        """
    def set_estimates(self, theta: typing.Any) -> None:
        """
        Sets [m_hat, J_hat] (projected onto the estimator's set).
        """
    def set_frozen(self, frozen: bool) -> None:
        """
        While frozen the estimates do not move.
        """
    @property
    def estimates(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        [m_hat, J_hat].
        """
class MracVelocityStep:
    """
    The adaptive velocity loop commanded with a constant eta_c (step responses).
    """
    def __init__(self, model: mobman._core.SkidSteer, mrac: VelocityMracOptions, dt: typing.SupportsFloat | typing.SupportsIndex, eta_c: typing.Any) -> None:
        ...
    def reset_model(self, eta: typing.Any) -> None:
        """
        Starts the reference model at eta = [v, omega] (e.g. the plant's initial velocity).
        """
    def set_estimates(self, theta: typing.Any) -> None:
        """
        Sets [m_hat, J_hat] (projected onto the estimator's set).
        """
    def set_frozen(self, frozen: bool) -> None:
        """
        While frozen the estimates do not move.
        """
    @property
    def estimates(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        [m_hat, J_hat].
        """
class PlanarMrac:
    """
    The seed's indirect MRAC (4.2)-(4.32) on the decoupled model.
    """
    def __init__(self, options: PlanarMracOptions) -> None:
        ...
    def set_frozen(self, frozen: bool) -> None:
        ...
class PlanarDirectMrac:
    """
    The direct form of the seed's MRAC on the decoupled model.
    """
    def __init__(self, options: PlanarDirectMracOptions) -> None:
        ...
    def set_frozen(self, frozen: bool) -> None:
        ...

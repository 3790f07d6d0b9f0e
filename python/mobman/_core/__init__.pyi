"""
mobman C++ core: models, kinematics and dynamics kernels, plants, controllers, references, the loop
"""
from __future__ import annotations
import numpy
import numpy.typing
import typing
from . import control
from . import plants
from . import references
from . import sim
from . import experiments
__all__: list[str] = ['Arm', 'MAX_DOF', 'ModelError', 'ModelScaling', 'SkidSteer', 'control', 'experiments', 'plants', 'references', 'sim', 'solid_cylinder_inertia', 'turning_radius', 'validate_inertia']
class ModelError(ValueError):
    pass
class Arm:
    """
    Serial chain of revolute joints (constant model).
    """
    @staticmethod
    def from_dh_table(name: str, dh: typing.Any, joints: list, base_link: str = 'base_link', tip_link: str = 'flange') -> Arm:
        """
        Model from a standard DH table (rows d [m], a [m], alpha [rad], theta_offset [rad]) and one dict per joint: name, link, mass [kg], com (3,) [m] and inertia (3,3) [kg m^2] about the CoM in the link frame, optional lower, upper [rad], velocity [rad/s], acceleration [rad/s^2], torque_nominal, torque_peak [N m], friction (seed 3.57) viscous [N m s/rad], coulomb, static_friction [N m], stribeck_velocity, smoothing_velocity [rad/s].
        """
    @staticmethod
    def from_urdf_file(path: str, base_link: str, tip_link: str) -> Arm:
        ...
    @staticmethod
    def from_urdf_string(xml: str, base_link: str, tip_link: str) -> Arm:
        ...
    def __init__(self, model: Arm) -> None:
        """
        Copy of another model (used by subclasses' factories).
        """
    def _scaled(self, scaling: ModelScaling) -> Arm:
        ...
    def _with_friction_smoothing(self, smoothing_velocity: typing.SupportsFloat | typing.SupportsIndex) -> Arm:
        ...
    def arm_angle(self, q: typing.Any) -> typing.Any:
        """
        Arm angle psi [rad] in (-pi, pi] of configurations q (..., 7) -> (...) (a float for one q): the inverse of ik, ik(fk(q), arm_angle(q)) contains q (up to 2 pi).
        """
    def arm_angle_intervals(self, T: typing.Any) -> list:
        """
        Feasible arm angles per branch for the flange pose T: a list of 8 arrays (m_b, 2), entry b for row b of ik's Q, each row [psi_lo, psi_hi] with -pi <= psi_lo <= psi_hi <= pi, sorted; every psi inside gives a solution of that branch within all joint limits, every psi outside does not (an interval through +-pi appears as [.., pi] and [-pi, ..]; the full circle as [[-pi, pi]]). Exact: breakpoints are the closed-form roots of the joint-limit crossing equations.
        """
    def com(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Whole-arm centre of mass in the base frame (seed 3.15-3.22): (..., dof) -> (..., 3) [m].
        """
    def coriolis_matrix(self, q: typing.Any, qd: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Coriolis matrix C(q, qd) of the Christoffel form (seed 3.48, 3.53; Mdot - 2C skew-symmetric), fixed base: (..., dof) x2 -> (..., dof, dof).
        """
    def dynamic_parameters(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Parameter vector pi (13 dof,) of the regressor: per link m, m c_x, m c_y, m c_z, I_xx, I_xy, I_yy, I_xz, I_yz, I_zz (inertia about the link-frame origin, link axes; Pinocchio's dynamic parameters), then per joint viscous, coulomb, static friction.
        """
    def energy(self, q: typing.Any, qd: typing.Any, *, gravity: typing.Any = None, base_velocity: typing.Any = None) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (kinetic, potential) energy [J] of the links (seed 3.35, 3.38), each of the batch shape: kinetic 1/2 qd^T M qd (plus the base's velocity, base_velocity (6,) = (linear, angular)), potential -sum m_i g . c_i with the CoMs c_i in the base frame (zero at the base origin).
        """
    def fk(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Tip (flange) pose in the base frame: q (..., dof) [rad] -> (..., 4, 4) homogeneous transforms [m].
        """
    def forward_dynamics(self, q: typing.Any, qd: typing.Any, tau: typing.Any, *, method: str = 'default', gravity: typing.Any = None, base_velocity: typing.Any = None, base_acceleration: typing.Any = None) -> numpy.typing.NDArray[numpy.float64]:
        """
        Forward dynamics: joint accelerations qdd = M^-1 (tau - C qd - g) [rad/s^2] of the rigid arm (friction not included: pass tau - arm.friction(qd)): (..., dof) x3 -> (..., dof). method: 'default' (= 'cholesky' up to 7 joints, the faster there, bench/RESULTS.md; 'aba' for longer chains), 'aba' or 'cholesky'. gravity: (3,) [m/s^2] in the base frame (default (0, 0, -9.81)); base_velocity, base_acceleration: (6,) (linear, angular) twist of the base and its time derivative in base-frame coordinates (the spatial acceleration: linear part = a_origin - omega x v_origin), default 0 (fixed base).
        """
    def frames(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Every joint frame and the tip in the base frame: q (..., dof) -> (..., dof+1, 4, 4). Frame i < dof is joint i+1's frame (z along its axis; DH frame i for a DH model), frame dof the flange.
        """
    def friction(self, qd: typing.Any, *, smooth: bool = False) -> numpy.typing.NDArray[numpy.float64]:
        """
        Joint friction torques F(qd) (seed 3.57) [N m] opposing the motion: (..., dof) -> (..., dof). smooth=True replaces sgn(qd) by tanh(qd / smoothing_velocity) (for simulation).
        """
    def gravity(self, q: typing.Any, *, gravity: typing.Any = None) -> numpy.typing.NDArray[numpy.float64]:
        """
        Generalised gravity g(q) = dP/dq (seed 3.49) [N m]: (..., dof) -> (..., dof); gravity (3,) [m/s^2] in the base frame, default (0, 0, -9.81).
        """
    def ik(self, T: typing.Any, psi: typing.Any) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.bool]]:
        """
        Closed-form inverse kinematics of an SRS arm (seed 3.3-3.14, corrected) for the flange pose T (4,4) in the base frame and the arm angle psi [rad]: returns (Q, ok), Q (8,7) every solution [rad], ok (8,) True where all joints are within their limits. Row b = 4*elbow + 2*shoulder + wrist (each bit 0 for the positive branch: q4 - q4_stretched in [0, pi], sin(q2) >= 0, sin(q6) >= 0 for the LWA3). psi is the seed's elbow angle alpha_E (3.6-3.8): the elbow direction from the shoulder-wrist line is cos(psi) x_E + sin(psi) y_E, x_E = z_1 x z_E / |z_1 x z_E| (z_1: joint 1's axis), y_E = z_E x x_E; psi = pi/2 puts the elbow above the shoulder-wrist line. Raises ValueError if the arm is not SRS or T is out of reach (the message says by how many metres).
        """
    def ik_nearest(self, T: typing.Any, q_ref: typing.Any, weights: typing.Any = None) -> numpy.typing.NDArray[numpy.float64]:
        """
        The IK solution (7,) within the joint limits closest to q_ref in sum_i weights_i (q_i - q_ref_i)^2 over every branch and arm angle (joint angles shifted by 2 pi towards q_ref where the limits allow). weights (7,) >= 0, default ones. Raises ValueError if T is out of reach or no solution is within the limits.
        """
    def inertial_parameters(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The first 10 dof entries of dynamic_parameters(): the links' standard inertial parameters.
        """
    def jacobian(self, q: typing.Any, frame: str = 'base') -> numpy.typing.NDArray[numpy.float64]:
        """
        Geometric Jacobian (..., 6, dof) of the flange: rows v_x, v_y, v_z [m/s per rad/s] of the flange origin and w_x, w_y, w_z, in base-frame coordinates (frame='base') or flange-frame coordinates (frame='ee').
        """
    def linearize(self, q: typing.Any, qd: typing.Any, qdd: typing.Any, *, friction: typing.Any = None, gravity: typing.Any = None, base_velocity: typing.Any = None, base_acceleration: typing.Any = None) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        State-space linearisation (seed 3.145) about (q, qd, qdd), x = [q; qd], u = tau: returns (A, B), A (..., 2 dof, 2 dof) = [[0, I], [-M^-1 dtau/dq, -M^-1 dtau/dqd]], B (..., 2 dof, dof) = [[0], [M^-1]]. friction: None (rigid body), 'smooth' or 'exact' adds dF/dqd to dtau/dqd. gravity: (3,) [m/s^2] in the base frame (default (0, 0, -9.81)); base_velocity, base_acceleration: (6,) (linear, angular) twist of the base and its time derivative in base-frame coordinates (the spatial acceleration: linear part = a_origin - omega x v_origin), default 0 (fixed base).
        """
    def mass_matrix(self, q: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Joint-space mass matrix M(q) (seed 3.36), CRBA, full symmetric: (..., dof) -> (..., dof, dof) [kg m^2].
        """
    def nonlinear_effects(self, q: typing.Any, qd: typing.Any, *, gravity: typing.Any = None, base_velocity: typing.Any = None, base_acceleration: typing.Any = None) -> numpy.typing.NDArray[numpy.float64]:
        """
        C(q, qd) qd + g(q) (and the base-motion terms) [N m]: (..., dof) x2 -> (..., dof). gravity: (3,) [m/s^2] in the base frame (default (0, 0, -9.81)); base_velocity, base_acceleration: (6,) (linear, angular) twist of the base and its time derivative in base-frame coordinates (the spatial acceleration: linear part = a_origin - omega x v_origin), default 0 (fixed base).
        """
    def regressor(self, q: typing.Any, qd: typing.Any, qdd: typing.Any, *, smooth: bool = False, gravity: typing.Any = None, base_velocity: typing.Any = None, base_acceleration: typing.Any = None) -> numpy.typing.NDArray[numpy.float64]:
        """
        Regressor Y (..., dof, 13 dof) with Y @ arm.dynamic_parameters() = rnea + friction (seed 3.56): columns 10 i .. 10 i + 9 link i's inertial parameters (Pinocchio's order, first 10 dof columns = Pinocchio's joint torque regressor), then 3 friction columns per joint (b_v, b_d, b_s). gravity: (3,) [m/s^2] in the base frame (default (0, 0, -9.81)); base_velocity, base_acceleration: (6,) (linear, angular) twist of the base and its time derivative in base-frame coordinates (the spatial acceleration: linear part = a_origin - omega x v_origin), default 0 (fixed base).
        """
    def rnea(self, q: typing.Any, qd: typing.Any, qdd: typing.Any, *, gravity: typing.Any = None, base_velocity: typing.Any = None, base_acceleration: typing.Any = None) -> numpy.typing.NDArray[numpy.float64]:
        """
        Inverse dynamics (RNEA): joint torques tau = M qdd + C qd + g [N m] (seed 3.51, no friction), q, qd, qdd (..., dof) [rad, rad/s, rad/s^2] -> (..., dof). gravity: (3,) [m/s^2] in the base frame (default (0, 0, -9.81)); base_velocity, base_acceleration: (6,) (linear, angular) twist of the base and its time derivative in base-frame coordinates (the spatial acceleration: linear part = a_origin - omega x v_origin), default 0 (fixed base).
        """
    def rnea_derivatives(self, q: typing.Any, qd: typing.Any, qdd: typing.Any, *, gravity: typing.Any = None, base_velocity: typing.Any = None, base_acceleration: typing.Any = None) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        Analytical (dtau/dq, dtau/dqd) of the RNEA (seed 3.142), each (..., dof, dof); dtau/dqdd is mass_matrix(q). gravity: (3,) [m/s^2] in the base frame (default (0, 0, -9.81)); base_velocity, base_acceleration: (6,) (linear, angular) twist of the base and its time derivative in base-frame coordinates (the spatial acceleration: linear part = a_origin - omega x v_origin), default 0 (fixed base).
        """
    def to_urdf(self) -> str:
        """
        URDF text of this model (17 significant digits: loading it gives the model back).
        """
    @property
    def acceleration_limits(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Joint acceleration limits [rad/s^2] (inf: unknown).
        """
    @property
    def base_link(self) -> str:
        ...
    @property
    def dh(self) -> typing.Any:
        """
        DH table (n,4): d [m], a [m], alpha [rad], theta_offset [rad]; None if not built from DH.
        """
    @property
    def dof(self) -> int:
        """
        Number of joints.
        """
    @property
    def joint_friction(self) -> list:
        """
        Per joint friction parameters of (3.57): viscous [N m s/rad], coulomb, static_friction [N m], stribeck_velocity, smoothing_velocity [rad/s].
        """
    @property
    def joint_limits(self) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (lower, upper) joint position limits [rad].
        """
    @property
    def joint_names(self) -> list[str]:
        ...
    @property
    def link_inertials(self) -> list:
        """
        Per link: mass [kg], com (3,) [m] in the link frame, inertia (3,3) about the CoM [kg m^2].
        """
    @property
    def link_names(self) -> list[str]:
        ...
    @property
    def mass(self) -> float:
        """
        Total mass of the moving links [kg].
        """
    @property
    def name(self) -> str:
        ...
    @property
    def nominal_torque_limits(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Continuous (nominal) joint torques [N m].
        """
    @property
    def placements(self) -> list:
        """
        Constant placements P_0..P_n (4x4): joint i+1's frame in link i's frame, the last one the tip's.
        """
    @property
    def stretched_reach(self) -> float:
        """
        Base-to-tip distance with the chain stretched along a line [m].
        """
    @property
    def tip_link(self) -> str:
        ...
    @property
    def torque_limits(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Peak joint torques [N m].
        """
    @property
    def velocity_limits(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Joint speed limits [rad/s] (inf: unknown).
        """
class ModelScaling:
    """
    A perturbed copy of an arm model (model/model_scaling.hpp).
    
    Keys:
      mass_scale: link masses (and inertias with them) x this (> 0)
      inertia_scale: inertia tensors about the CoM x this (> 0)
      friction_scale: joint friction coefficients x this (>= 0)
    """
    @staticmethod
    def from_dict(table: dict, where: str = '') -> ModelScaling:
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
    def replace(self, **kwargs) -> ModelScaling:
        """
        A copy with some keys changed (checked as in the constructor).
        """
    def to_dict(self) -> dict:
        """
        The values as a dict (from_dict(o.to_dict()) == o).
        """
    @property
    def friction_scale(self) -> float:
        """
        joint friction coefficients x this (>= 0)
        """
    @friction_scale.setter
    def friction_scale(self, arg1: typing.Any) -> None:
        ...
    @property
    def inertia_scale(self) -> float:
        """
        inertia tensors about the CoM x this (> 0)
        """
    @inertia_scale.setter
    def inertia_scale(self, arg1: typing.Any) -> None:
        ...
    @property
    def mass_scale(self) -> float:
        """
        link masses (and inertias with them) x this (> 0)
        """
    @mass_scale.setter
    def mass_scale(self, arg1: typing.Any) -> None:
        ...
class SkidSteer:
    """
    Skid-steering base (seed §3.3): constant parameters and the C++ kernels. Body frame: origin at the CoM, x forward, y left; world frame: X, Y, heading theta.
    """
    @staticmethod
    def _icr(arg0: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @staticmethod
    def keys() -> list[str]:
        """
        The parameter names.
        """
    @typing.overload
    def __init__(self, params: dict) -> None:
        """
        From a dict of parameters (keys: see `keys`); unknown, missing or invalid keys raise ValueError.
        """
    @typing.overload
    def __init__(self, model: SkidSteer) -> None:
        """
        Copy of another model.
        """
    def _body_velocity(self, arg0: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def _lateral_slip(self, arg0: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def _wheel_speeds(self, arg0: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def free_body_derivative(self, state: typing.Any, voltage: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Time derivative of the free-body plant's state [X, Y, theta, X_dot, Y_dot, theta_dot, i_L, i_R] (batch (..., 8)) for side voltages [u_L, u_R] [V].
        """
    def free_body_energy(self, state: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        Kinetic + magnetic energy of free-body plant states (..., 8) -> (..., 1) [J].
        """
    @property
    def continuous_wheel_torque(self) -> float:
        """
        n k_t i_cont: continuous torque of one wheel [N m] (Table 2.10).
        """
    @property
    def normal_loads(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Static normal loads of wheels 1-4 (3.94) [N].
        """
    @property
    def params(self) -> dict:
        """
        The parameters as a dict (SI units).
        """
    @property
    def peak_wheel_torque(self) -> float:
        """
        n k_t i_peak: peak torque of one wheel [N m] (Table 2.10).
        """
def solid_cylinder_inertia(mass: typing.SupportsFloat | typing.SupportsIndex, diameter: typing.SupportsFloat | typing.SupportsIndex, length: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    Inertia (3,3) [kg m^2] about the centre of a solid cylinder whose axis is z.
    """
def turning_radius(v_outer: typing.SupportsFloat | typing.SupportsIndex, v_inner: typing.SupportsFloat | typing.SupportsIndex, track: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Turning radius (3.62, corrected: (V_o+V_i)/(V_o-V_i) d/2) [m]; inf for a straight line.
    """
def validate_inertia(mass: typing.SupportsFloat | typing.SupportsIndex, com: typing.Any, inertia: typing.Any) -> None:
    """
    Raise ValueError unless (mass, com, inertia) is a physically valid rigid body.
    """
MAX_DOF: int = 12

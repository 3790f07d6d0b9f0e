"""mobman: models, simulation, identification and adaptive control of a
nonholonomic mobile manipulator (Schunk LWA3 arm on a Segway RMP400 base).

Units are SI and angles radians at every interface.
"""
from mobman._core import GradientEstimator, ModelError, MrcGains, ReferenceModel
from mobman.arm import Arm
from mobman.base import SkidSteer

__all__ = ["Arm", "GradientEstimator", "ModelError", "MrcGains", "ReferenceModel", "SkidSteer"]
__version__ = "0.1.0"

"""mobman: models, simulation, identification and adaptive control of a
nonholonomic mobile manipulator (Schunk LWA3 arm on a Segway RMP400 base).

Units are SI and angles radians at every interface. The models are
mobman.Arm, mobman.SkidSteer and mobman.MobileManipulator (the arm on the
base), whose redundancy mobman.WholeBodyResolver resolves; the simulation's
components are in mobman.plants, mobman.control and mobman.references, the
loop in mobman.sim (sim.run puts a plant, a controller and a reference
together) and the experiments of the scenarios in mobman.experiments.
"""
import sys

from mobman._core import ModelError, ModelScaling, TyreModel, control, experiments, plants, references, sim
from mobman._core.control import GradientEstimator, MrcGains, ReferenceModel
from mobman.arm import Arm
from mobman.base import SkidSteer
from mobman.mobile_manipulator import MobileManipulator
from mobman.whole_body import WholeBodyResolver

__all__ = ["Arm", "GradientEstimator", "MobileManipulator", "ModelError", "ModelScaling", "MrcGains", "ReferenceModel",
           "SkidSteer", "TyreModel", "WholeBodyResolver", "control", "experiments", "plants", "references", "sim"]
__version__ = "0.1.0"

# `import mobman.sim` and `from mobman.plants import FreeBodyPlant` work like the attributes.
for _name in ("control", "experiments", "plants", "references", "sim"):
    sys.modules[f"{__name__}.{_name}"] = globals()[_name]

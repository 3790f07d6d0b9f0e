import importlib
import os

import numpy as np
import pytest
from hypothesis import settings

import mobman

# A fixed profile for CI (make test sets HYPOTHESIS_PROFILE=ci): the same
# examples on every run, no example database, so a result does not depend on
# the machine's history; "dev" (the default) keeps hypothesis's randomness.
settings.register_profile("ci", derandomize=True, database=None, print_blob=True)
settings.register_profile("dev")
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "dev"))


def oracle(name):
    """The oracle module `name` (Pinocchio, PyKDL): its tests skip without it,
    except under make test (MOBMAN_REQUIRE_ORACLES=1), which installs the
    oracles and so fails when one is missing rather than passing untested."""
    if os.environ.get("MOBMAN_REQUIRE_ORACLES") == "1":
        return importlib.import_module(name)
    return pytest.importorskip(name)


@pytest.fixture(scope="session")
def lwa3():
    return mobman.Arm.lwa3()


def random_q(arm, n, seed=0):
    lo, hi = arm.joint_limits
    rng = np.random.default_rng(seed)
    return rng.uniform(np.maximum(lo, -np.pi), np.minimum(hi, np.pi), size=(n, arm.dof))


def pinocchio_whole_robot(mm):
    """Pinocchio's model of a mobile manipulator: its whole-robot URDF under a planar root joint
    (JointModelPlanar: q = [x, y, cos beta, sin beta, ...], v = [v_x, v_y, omega, ...] in the base frame)."""
    pin = oracle("pinocchio")
    return pin.buildModelFromXML(mm.to_urdf(), pin.JointModelPlanar())


def pinocchio_configuration(model, q):
    """mobman's q = [x, y, beta, q_a] as Pinocchio's (planar: x, y, cos, sin; continuous joints as cos, sin)."""
    out, k = [q[0], q[1], np.cos(q[2]), np.sin(q[2])], 3
    for joint in model.joints[2:]:
        out += [np.cos(q[k]), np.sin(q[k])] if joint.nq == 2 else [q[k]]
        k += 1
    return np.array(out)

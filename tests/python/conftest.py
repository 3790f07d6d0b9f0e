import numpy as np
import pytest

import mobman


@pytest.fixture(scope="session")
def lwa3():
    return mobman.Arm.lwa3()


def random_q(arm, n, seed=0):
    lo, hi = arm.joint_limits
    rng = np.random.default_rng(seed)
    return rng.uniform(np.maximum(lo, -np.pi), np.minimum(hi, np.pi), size=(n, arm.dof))

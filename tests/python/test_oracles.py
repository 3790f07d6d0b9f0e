"""FK, Jacobian and centre of mass against Pinocchio (built from the exported
URDF) and PyKDL (built from the model's placements) at 1000 random states."""
import numpy as np
import pytest

from conftest import oracle, random_q

pin = oracle("pinocchio")


@pytest.fixture(scope="module")
def pin_model(lwa3):
    model = pin.buildModelFromXML(lwa3.to_urdf())
    return model, model.createData(), model.getFrameId("flange")


def test_fk_and_jacobian_match_pinocchio(lwa3, pin_model):
    model, data, fid = pin_model
    Q = random_q(lwa3, 1000, seed=3)
    T, J, Je, C = lwa3.fk(Q), lwa3.jacobian(Q), lwa3.jacobian(Q, frame="ee"), lwa3.com(Q)
    for k, q in enumerate(Q):
        pin.framesForwardKinematics(model, data, q)
        np.testing.assert_allclose(T[k], data.oMf[fid].homogeneous, rtol=0, atol=1e-12)
        Jp = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)
        np.testing.assert_allclose(J[k], Jp, rtol=0, atol=1e-12)
        Jl = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL)
        np.testing.assert_allclose(Je[k], Jl, rtol=0, atol=1e-12)
        np.testing.assert_allclose(C[k], pin.centerOfMass(model, data, q), rtol=0, atol=1e-12)
    assert sum(i.mass for i in model.inertias) == pytest.approx(lwa3.mass, abs=1e-12)


def _pykdl_chain(arm, kdl):
    def frame(P):
        R = kdl.Rotation(*P[:3, :3].ravel())
        return kdl.Frame(R, kdl.Vector(*P[:3, 3]))
    chain = kdl.Chain()
    P = arm.placements
    for i in range(arm.dof):
        f = frame(P[i])
        joint = kdl.Joint(arm.joint_names[i], f.p, f.M.UnitZ(), kdl.Joint.RotAxis)
        chain.addSegment(kdl.Segment(arm.link_names[i], joint, f))
    chain.addSegment(kdl.Segment("flange", kdl.Joint(kdl.Joint.Fixed), frame(P[-1])))
    return chain


def test_fk_and_jacobian_match_pykdl(lwa3):
    kdl = oracle("PyKDL")
    chain = _pykdl_chain(lwa3, kdl)
    fk, jac = kdl.ChainFkSolverPos_recursive(chain), kdl.ChainJntToJacSolver(chain)
    Q = random_q(lwa3, 1000, seed=4)
    T, J = lwa3.fk(Q), lwa3.jacobian(Q)
    for k, q in enumerate(Q):
        qk = kdl.JntArray(7)
        for i in range(7):
            qk[i] = q[i]
        F, Jk = kdl.Frame(), kdl.Jacobian(7)
        fk.JntToCart(qk, F)
        jac.JntToJac(qk, Jk)
        np.testing.assert_allclose(T[k, :3, 3], list(F.p), atol=1e-12)
        np.testing.assert_allclose(T[k, :3, :3], [[F.M[r, c] for c in range(3)] for r in range(3)], atol=1e-12)
        np.testing.assert_allclose(J[k], [[Jk[r, c] for c in range(7)] for r in range(6)], atol=1e-12)

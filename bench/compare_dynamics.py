"""Python-side timing of the dynamics kernels: mobman single calls and batched
calls (per state) beside Pinocchio's Python bindings and PyKDL on the LWA3.

    python bench/compare_dynamics.py [--repeat 15]

Prints ns per call (median of `repeat` batches) and the ratios
(peer / mobman: > 1 means mobman is faster)."""
from __future__ import annotations

import argparse
import timeit

import numpy as np

import mobman


def median_ns(fn, number: int, repeat: int) -> float:
    return 1e9 * float(np.median(timeit.repeat(fn, number=number, repeat=repeat))) / number


def pykdl_solvers(arm):
    import PyKDL as kdl

    def frame(P):
        return kdl.Frame(kdl.Rotation(*P[:3, :3].ravel()), kdl.Vector(*P[:3, 3]))

    chain = kdl.Chain()
    P = arm.placements
    for i, link in enumerate(arm.link_inertials):
        f = frame(P[i])
        I = link["inertia"]
        rbi = kdl.RigidBodyInertia(link["mass"], kdl.Vector(*link["com"]),
                                   kdl.RotationalInertia(I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2]))
        chain.addSegment(kdl.Segment(arm.link_names[i], kdl.Joint(arm.joint_names[i], f.p, f.M.UnitZ(),
                                                                  kdl.Joint.RotAxis), f, rbi))
    chain.addSegment(kdl.Segment("flange", kdl.Joint(kdl.Joint.Fixed), frame(P[-1])))
    g = kdl.Vector(0, 0, -9.81)
    return kdl, chain, kdl.ChainIdSolver_RNE(chain, g), kdl.ChainDynParam(chain, g)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repeat", type=int, default=15)
    ap.add_argument("--number", type=int, default=2000)
    ap.add_argument("--batch", type=int, default=1000)
    args = ap.parse_args()

    arm = mobman.Arm.lwa3()
    rng = np.random.default_rng(0)
    q, qd, qdd, tau = rng.uniform(-1, 1, (4, 7))
    Q, V, A, T = rng.uniform(-1, 1, (4, args.batch, 7))
    ours = {
        "rnea": (lambda: arm.rnea(q, qd, qdd), lambda: arm.rnea(Q, V, A)),
        "mass_matrix": (lambda: arm.mass_matrix(q), lambda: arm.mass_matrix(Q)),
        "coriolis_matrix": (lambda: arm.coriolis_matrix(q, qd), lambda: arm.coriolis_matrix(Q, V)),
        "gravity": (lambda: arm.gravity(q), lambda: arm.gravity(Q)),
        "nonlinear_effects": (lambda: arm.nonlinear_effects(q, qd), lambda: arm.nonlinear_effects(Q, V)),
        "forward_dynamics": (lambda: arm.forward_dynamics(q, qd, tau), lambda: arm.forward_dynamics(Q, V, T)),
        "energy": (lambda: arm.energy(q, qd), lambda: arm.energy(Q, V)),
        "friction": (lambda: arm.friction(qd), lambda: arm.friction(V)),
        "rnea_derivatives": (lambda: arm.rnea_derivatives(q, qd, qdd), lambda: arm.rnea_derivatives(Q, V, A)),
        "linearize": (lambda: arm.linearize(q, qd, qdd), lambda: arm.linearize(Q, V, A)),
        "regressor": (lambda: arm.regressor(q, qd, qdd), lambda: arm.regressor(Q, V, A)),
    }
    peers: dict[str, dict[str, object]] = {k: {} for k in ours}
    try:
        import pinocchio as pin
        model = pin.buildModelFromXML(arm.to_urdf())
        data = model.createData()
        peers["rnea"]["pinocchio"] = lambda: pin.rnea(model, data, q, qd, qdd)
        peers["mass_matrix"]["pinocchio"] = lambda: pin.crba(model, data, q)
        peers["coriolis_matrix"]["pinocchio"] = lambda: pin.computeCoriolisMatrix(model, data, q, qd)
        peers["gravity"]["pinocchio"] = lambda: pin.computeGeneralizedGravity(model, data, q)
        peers["nonlinear_effects"]["pinocchio"] = lambda: pin.nonLinearEffects(model, data, q, qd)
        peers["forward_dynamics"]["pinocchio"] = lambda: pin.aba(model, data, q, qd, tau)
        peers["energy"]["pinocchio"] = lambda: (pin.computeKineticEnergy(model, data, q, qd),
                                                pin.computePotentialEnergy(model, data, q))
        peers["rnea_derivatives"]["pinocchio"] = lambda: pin.computeRNEADerivatives(model, data, q, qd, qdd)
        peers["regressor"]["pinocchio"] = lambda: pin.computeJointTorqueRegressor(model, data, q, qd, qdd)
    except ImportError:
        print("pinocchio not installed: skipped")
    try:
        kdl, chain, id_solver, dyn = pykdl_solvers(arm)

        def arr(x):
            a = kdl.JntArray(7)
            for i, v in enumerate(x):
                a[i] = v
            return a
        kq, kqd, kqdd, out = arr(q), arr(qd), arr(qdd), kdl.JntArray(7)
        wrenches = [kdl.Wrench() for _ in range(chain.getNrOfSegments())]
        Mk = kdl.JntSpaceInertiaMatrix(7)
        peers["rnea"]["pykdl"] = lambda: id_solver.CartToJnt(kq, kqd, kqdd, wrenches, out)
        peers["mass_matrix"]["pykdl"] = lambda: dyn.JntToMass(kq, Mk)
        peers["gravity"]["pykdl"] = lambda: dyn.JntToGravity(kq, out)
        peers["coriolis_matrix"]["pykdl (C qd vector)"] = lambda: dyn.JntToCoriolis(kq, kqd, out)
    except ImportError:
        print("PyKDL not installed: skipped")

    print(f"{'kernel':18s} {'mobman':>9s} {'batched/state':>14s} {'single/batched':>15s}   peers (ns, ratio peer/mobman)")
    for name, (single, batched) in ours.items():
        t1 = median_ns(single, args.number, args.repeat)
        tb = median_ns(batched, max(1, args.number // args.batch), args.repeat) / args.batch
        cols = []
        for peer, fn in peers[name].items():
            tp = median_ns(fn, args.number, args.repeat)
            cols.append(f"{peer} {tp:7.0f} ({tp / t1:4.2f})")
        print(f"{name:18s} {t1:9.0f} {tb:14.0f} {t1 / tb:15.1f}   " + "   ".join(cols))


if __name__ == "__main__":
    main()

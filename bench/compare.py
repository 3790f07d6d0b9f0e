#!/usr/bin/env python3
"""mobman against Pinocchio and KDL on the LWA3: one ratio table.

Python side (this process): mobman's Python API (single calls, and batches of
--batch states reported per state), Pinocchio's Python bindings (the `pin`
wheel) and PyKDL, on the same model (Pinocchio from arm.to_urdf(), PyKDL
chain from the same URDF) and the same joint vectors, cycled through. The
three are first checked to agree to 1e-12, so that equal work is timed.

C++ side: runs the Google Benchmark program bench/bench_kinematics.cpp
(mobman, Pinocchio header-only with mobman's flags, KDL's Debian library)
with --benchmark_format=json, once per build given (portable, native), and
takes the median of its repetitions; the same for bench/bench_whole_body.cpp
(the whole robot's FK and J_n against Pinocchio) and
bench/bench_whole_body_dynamics.cpp (its mass matrix and RNEA), rows
whole_body_*.

Figures are ns per call (per state for batches): the median of --repeats
timings. Run pinned to one CPU for stable numbers:
    taskset -c 1 .venv/bin/python bench/compare.py
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

import mobman

ROOT = Path(__file__).resolve().parents[1]
OPS = ("fk", "jacobian", "frames", "com")
# bench/bench_whole_body.cpp and bench_whole_body_dynamics.cpp (C++ only): the LWA3 on the RMP400,
# Pinocchio on its URDF with a planar root.
WHOLE_BODY_PROGRAMS = ("bench_whole_body", "bench_whole_body_dynamics")
WHOLE_BODY_OPS = ("whole_body_fk", "whole_body_jacobian", "whole_body_fk_jacobian", "whole_body_fk_jacobian_one_pass",
                  "whole_body_mass_matrix", "whole_body_mass_matrix_arm_block", "whole_body_rnea")
PEERS = ("mobman", "pinocchio", "kdl")


# ----------------------------------------------------------------- the peers
def pinocchio_peer(arm):
    try:
        import pinocchio as pin
    except ImportError:
        return None
    model = pin.buildModelFromXML(arm.to_urdf())
    data = model.createData()
    fid = model.getFrameId(arm.tip_link)
    lwa = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED

    def fk(q):
        pin.forwardKinematics(model, data, q)
        return pin.updateFramePlacement(model, data, fid)

    def jacobian(q):
        return pin.computeFrameJacobian(model, data, q, fid, lwa)

    def frames(q):  # every joint placement (data.oMi) and the flange
        pin.forwardKinematics(model, data, q)
        return pin.updateFramePlacement(model, data, fid)

    def com(q):
        return pin.centerOfMass(model, data, q)

    def check(q):
        fk(q)
        T = data.oMf[fid].homogeneous
        F = np.array([data.oMi[i].homogeneous for i in range(1, model.njoints)])
        return dict(fk=T, jacobian=jacobian(q).copy(), frames_after_joint=F, com=com(q).copy())

    return dict(fk=fk, jacobian=jacobian, frames=frames, com=com), check, (lambda q: q), pin.__version__


def kdl_chain_from_urdf(xml: str, base: str, tip: str):
    """PyKDL chain base -> tip from URDF origins (revolute joints about z, as mobman writes them)."""
    import PyKDL as kdl

    joints = {j.find("child").get("link"): j for j in ET.fromstring(xml).iter("joint")}
    path, link = [], tip
    while link != base:
        j = joints[link]
        path.append(j)
        link = j.find("parent").get("link")
    chain = kdl.Chain()
    for j in reversed(path):
        o = j.find("origin")
        xyz = [float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
        rpy = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
        axis = [float(v) for v in j.find("axis").get("xyz").split()] if j.find("axis") is not None else [0, 0, 1]
        if j.get("type") in ("revolute", "continuous") and axis != [0.0, 0.0, 1.0]:
            raise ValueError(f"joint {j.get('name')}: axis {axis}, expected z")
        # KDL segment = joint at the segment root, then f_tip: the URDF origin
        # (placement) goes in a fixed segment before each moving joint.
        chain.addSegment(kdl.Segment(kdl.Joint(kdl.Joint.Fixed),
                                     kdl.Frame(kdl.Rotation.RPY(*rpy), kdl.Vector(*xyz))))
        kind = kdl.Joint.RotZ if j.get("type") in ("revolute", "continuous") else kdl.Joint.Fixed
        chain.addSegment(kdl.Segment(kdl.Joint(kind), kdl.Frame.Identity()))
    return chain


def kdl_peer(arm):
    try:
        import PyKDL as kdl
    except ImportError:
        return None
    chain = kdl_chain_from_urdf(arm.to_urdf(), arm.base_link, arm.tip_link)
    fk_solver = kdl.ChainFkSolverPos_recursive(chain)
    jac_solver = kdl.ChainJntToJacSolver(chain)
    n = chain.getNrOfJoints()
    T, J = kdl.Frame(), kdl.Jacobian(n)

    def fk(q, _keep=chain):  # the solvers hold a reference to the chain: keep it alive
        return fk_solver.JntToCart(q, T)

    def jacobian(q):
        return jac_solver.JntToJac(q, J)

    def to_jnt(q):
        a = kdl.JntArray(n)
        for i, v in enumerate(q):
            a[i] = float(v)
        return a

    def check(q):
        jq = to_jnt(q)
        fk(jq)
        Tm = np.eye(4)
        Tm[:3, :3] = [[T.M[r, c] for c in range(3)] for r in range(3)]
        Tm[:3, 3] = [T.p[r] for r in range(3)]
        jacobian(jq)
        Jm = np.array([[J[r, c] for c in range(n)] for r in range(6)])
        return dict(fk=Tm, jacobian=Jm)

    peer = dict(fk=fk, jacobian=jacobian)
    return peer, check, to_jnt, kdl.__name__


def mobman_peer(arm):
    def check(q):
        F = arm.frames(q)
        # frame i (< dof) is joint i+1's frame before its rotation: rotate to compare with oMi
        after = []
        for i in range(arm.dof):
            c, s = np.cos(q[i]), np.sin(q[i])
            Rz = np.eye(4)
            Rz[:2, :2] = [[c, -s], [s, c]]
            after.append(F[i] @ Rz)
        return dict(fk=arm.fk(q), jacobian=arm.jacobian(q), frames_after_joint=np.array(after), com=arm.com(q))

    return dict(fk=arm.fk, jacobian=arm.jacobian, frames=arm.frames, com=arm.com), check, (lambda q: q), mobman.__version__


def check_agreement(checks, qs, tol=1e-12):
    worst = 0.0
    for q in qs:
        ref = checks["mobman"](q)
        for name, check in checks.items():
            if name == "mobman":
                continue
            got = check(q)
            for key, val in got.items():
                worst = max(worst, float(np.max(np.abs(val - ref[key]))))
    if worst > tol:
        sys.exit(f"compare.py: the peers disagree by {worst:.3g} > {tol}: the timings would compare different work")
    return worst


# ------------------------------------------------------------------ timing
def time_single(f, inputs, repeats, min_seconds=0.02):
    """Median over `repeats` of the time per call of f over the cycled inputs [ns]."""
    def loop(k):
        for _ in range(k):
            for x in inputs:
                f(x)

    k, t0 = 1, time.perf_counter()
    loop(1)
    while (dt := time.perf_counter() - t0) < min_seconds:  # calibrate
        k *= 2
        t0 = time.perf_counter()
        loop(k)
    per = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        loop(k)
        per.append((time.perf_counter() - t0) / (k * len(inputs)) * 1e9)
    return statistics.median(per)


def time_batch(f, Q, repeats):
    """Median per-state time of one batched call [ns]."""
    f(Q)
    per = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        f(Q)
        per.append((time.perf_counter() - t0) / len(Q) * 1e9)
    return statistics.median(per)


def run_cpp(exe: Path, repeats: int):
    out = subprocess.run([str(exe), "--benchmark_format=json", f"--benchmark_repetitions={repeats}",
                          "--benchmark_report_aggregates_only=true", "--benchmark_min_time=0.05"],
                         check=True, capture_output=True, text=True)
    doc = json.loads(out.stdout)
    res = {}
    for b in doc["benchmarks"]:
        if b.get("aggregate_name") == "median":
            op, peer = b["run_name"].split("/")
            scale = {"ns": 1.0, "us": 1e3, "ms": 1e6}[b["time_unit"]]
            res[(op, peer)] = b["cpu_time"] * scale
    return res, doc["context"].get("mobman_flags", "?")


def add_cpp_rows(rows, figures, ops, res, label):
    for op in ops:
        vals = {peer: res.get((op, peer)) for peer in PEERS}
        if all(v is None for v in vals.values()):
            continue  # not this program's
        rows.append((op, label, vals))
        figures[f"{op} | {label}"] = vals


# ------------------------------------------------------------------- table
def fmt(x):
    return "—" if x is None else (f"{x:.0f}" if x >= 100 else f"{x:.1f}")


def ratio(a, b):
    return "—" if a is None or b is None else f"{a / b:.2f}×"


def print_table(rows):
    head = ["operation", "setting", "mobman", "Pinocchio", "KDL", "Pinocchio/mobman", "KDL/mobman"]
    lines = [head, ["---"] * len(head)]
    for op, setting, vals in rows:
        m, p, k = (vals.get(x) for x in PEERS)
        lines.append([op, setting, fmt(m), fmt(p), fmt(k), ratio(p, m), ratio(k, m)])
    for line in lines:
        print("| " + " | ".join(line) + " |")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bench-exe", type=Path, action="append",
                    help="bench_kinematics program(s) to run (default: build/bench/bench/bench_kinematics "
                         "and build/bench-native/bench/bench_kinematics when present)")
    ap.add_argument("--whole-body-exe", type=Path, action="append",
                    help="bench_whole_body and bench_whole_body_dynamics program(s) to run (default: both "
                         "in build/bench/bench and build/bench-native/bench when present)")
    ap.add_argument("--no-cpp", action="store_true", help="Python timings only")
    ap.add_argument("--repeats", type=int, default=15, help="timings per figure (median taken)")
    ap.add_argument("--batch", type=int, default=1000, help="states per batched call")
    ap.add_argument("--samples", type=int, default=64, help="joint vectors cycled through")
    ap.add_argument("--json", type=Path, help="also write the figures here")
    args = ap.parse_args(argv)

    arm = mobman.Arm.lwa3()
    lo, hi = arm.joint_limits
    rng = np.random.default_rng(2024)
    qs = [rng.uniform(np.maximum(lo, -np.pi), np.minimum(hi, np.pi)) for _ in range(args.samples)]
    Q = rng.uniform(np.maximum(lo, -np.pi), np.minimum(hi, np.pi), size=(args.batch, arm.dof))

    peers, checks, convert, versions = {}, {}, {}, {}
    for name, make in (("mobman", mobman_peer), ("pinocchio", pinocchio_peer), ("kdl", kdl_peer)):
        made = make(arm)
        if made is None:
            print(f"({name} not installed: skipped)")
            continue
        peers[name], checks[name], convert[name], versions[name] = made
    worst = check_agreement(checks, qs)

    try:
        affinity = sorted(os.sched_getaffinity(0))
    except AttributeError:
        affinity = []
    print(f"python {platform.python_version()}, numpy {np.__version__}, " +
          ", ".join(f"{k} {v}" for k, v in versions.items()) + f"; CPUs allowed: {affinity}")
    print(f"peers agree to {worst:.2g} (limit 1e-12) on {len(qs)} joint vectors")

    rows, figures = [], {}
    exes = args.bench_exe or [p for p in (ROOT / "build/bench/bench/bench_kinematics",
                                          ROOT / "build/bench-native/bench/bench_kinematics") if p.exists()]
    if not args.no_cpp:
        if not exes:
            sys.exit("compare.py: no bench_kinematics program found (make bench builds it); use --no-cpp to skip")
        for exe in exes:
            res, flags = run_cpp(exe, args.repeats)
            label = "C++ native" if "-march=native" in flags else "C++ portable"
            print(f"{label}: {exe}, {flags}")
            add_cpp_rows(rows, figures, OPS, res, label)
        wb_exes = args.whole_body_exe or [p for build in ("build/bench", "build/bench-native")
                                          for name in WHOLE_BODY_PROGRAMS
                                          if (p := ROOT / build / "bench" / name).exists()]
        for exe in wb_exes:
            res, flags = run_cpp(exe, args.repeats)
            label = "C++ native" if "-march=native" in flags else "C++ portable"
            print(f"{label}: {exe}, {flags}")
            add_cpp_rows(rows, figures, WHOLE_BODY_OPS, res, label)

    for op in OPS:
        vals = {}
        for name, peer in peers.items():
            if op in peer:
                inputs = [convert[name](q) for q in qs]
                vals[name] = time_single(peer[op], inputs, args.repeats)
        rows.append((op, "Python, single call", vals))
        figures[f"{op} | Python single"] = vals
        batched = {"mobman": time_batch(peers["mobman"][op], Q, args.repeats)}
        rows.append((op, f"Python, batch of {args.batch} (per state)", batched))
        figures[f"{op} | Python batch"] = batched

    rows.sort(key=lambda r: (OPS + WHOLE_BODY_OPS).index(r[0]))
    print()
    print_table(rows)
    print("\nns per call (per state for batches), median of", args.repeats, "timings. Pinocchio fk/frames:",
          "forwardKinematics + updateFramePlacement(flange); jacobian: computeFrameJacobian LOCAL_WORLD_ALIGNED;",
          "KDL inputs are prebuilt JntArrays; Pinocchio and KDL write into their own data, mobman returns new arrays.",
          "whole_body_*: bench/bench_whole_body.cpp (Pinocchio fk_jacobian: computeFrameJacobian alone, which leaves the pose)",
          "and bench/bench_whole_body_dynamics.cpp (Pinocchio crba, upper triangle only, and rnea).")
    if args.json:
        args.json.write_text(json.dumps(figures, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())

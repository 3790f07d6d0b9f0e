"""Whole-body redundancy resolution of the mobile manipulator (seed
(3.139)-(3.140)): ``mobman.WholeBodyResolver(kind, mm, **options)``.

The resolvers are the C++ ones of control/whole_body/whole_body_resolver.hpp
(pinv, wpinv, dls, priority, rg, pg, qp; docs/mobile-manipulator.md). Their
gains and objective default to data/whole_body.toml's ``[resolver]`` table;
keyword options override it, nested tables as dicts::

    r = mobman.WholeBodyResolver("qp", mm, position_gain=3.0, qp={"arm_weight": 0.2})
    eta_d = r.step(q, xi_d, xi_d_dot)
"""
from __future__ import annotations

from mobman import _core
from mobman.config import defaults, merge
from mobman.mobile_manipulator import MobileManipulator

KINDS = ("pinv", "wpinv", "dls", "priority", "rg", "pg", "qp")


def resolver_options(**overrides) -> _core.control.WholeBodyResolverOptions:
    """data/whole_body.toml's [resolver] with `overrides` applied (unknown keys, wrong types and
    out-of-range values raise ValueError naming the key)."""
    table = defaults("whole_body.toml")["resolver"]
    merge(table, overrides, "")
    return _core.control.WholeBodyResolverOptions.from_dict(table, "")


class WholeBodyResolver(_core.control.WholeBodyResolver):
    """Maps (q, xi_d, xi_d_dot) to eta_d = [v, omega, qd_a] once per control period.

    q (3 + dof) = [x, y, beta, q_a]; xi_d the desired end-effector pose in the world, a (4, 4)
    transform or the task vector (6,) [x, y, z, roll, pitch, yaw] of (3.131); xi_d_dot its twist
    (6,) [v; w] in the world (not Euler-angle rates). ``r.report`` says what the last step found
    (smallest singular value of J_n, damping, the rate-limit scale, the objective H, singular,
    solved). Stateful: the qp warm-starts, rg keeps its partition -- one resolver per loop.
    """

    def __init__(self, kind: str, mm: MobileManipulator, **options):
        if kind not in KINDS:
            raise ValueError(f"kind: must be one of {list(KINDS)}, got {kind!r}")
        super().__init__(mm, kind, resolver_options(**options))

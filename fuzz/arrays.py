"""Fuzz harness: the array boundary. Arbitrary numpy arrays built from the
input -- dtype, shape, strides (negative, non-contiguous, broadcast, 0-d),
read-only, values -- into every public method of Arm and SkidSteer that
takes arrays (found by introspection, so that a kernel added later is
fuzzed too), one to four arguments.

Seeds: the joint values of the shipped configurations (data/lwa3.toml's
limits give a few in-range float64 inputs of each method's usual shapes).
"""
from __future__ import annotations

import struct

import numpy as np

import mobman
from oracle import KNOWN, call, expect_finite

ARM = mobman.Arm.lwa3()
BASE = mobman.SkidSteer.rmp400()
# Methods that take models, tables, files or names, not arrays; and icr,
# whose NaN where omega == 0 is documented.
_NOT_KERNELS = {"from_config", "from_toml", "from_dh_config", "from_dh_table", "from_urdf", "from_urdf_file",
                "from_urdf_string", "lwa3", "rmp400", "scaled", "with_friction_smoothing", "with_params",
                "to_urdf", "simulate", "reference", "trajectory", "keys", "icr"}
TARGETS = [getattr(obj, n) for obj in (ARM, BASE) for n in sorted(dir(obj))
           if not n.startswith("_") and n not in _NOT_KERNELS and callable(getattr(obj, n))]

DTYPES = [np.float64, np.float32, np.float16, np.longdouble, np.int8, np.int64, np.uint64, np.bool_,
          np.complex128, np.clongdouble, object, "M8[s]", "m8[ns]", "U3", "S2", [("a", "f8"), ("b", "i4")]]
if "longdouble" in KNOWN:
    DTYPES = [d for d in DTYPES if d not in (np.longdouble, np.clongdouble)]
HUGE = 1 << 40


class _Bytes:
    """Reads small integers and raw bytes from the input, zeros past its end."""

    def __init__(self, data: bytes):
        self.data, self.i = data, 0

    def take(self, n: int) -> bytes:
        out = self.data[self.i:self.i + n]
        self.i += n
        return out.ljust(n, b"\0")

    def small(self, n: int) -> int:
        return self.take(1)[0] % n


def _array(b: _Bytes):
    kind = b.small(8)
    if kind == 0:  # a Python scalar or list
        return struct.unpack("<d", b.take(8))[0] if b.small(2) else [float(b.small(7)) for _ in range(b.small(8))]
    dtype = np.dtype(DTYPES[b.small(len(DTYPES))])
    shape = tuple(b.small(9) for _ in range(b.small(4)))
    n = int(np.prod(shape))
    raw = b.take(n * dtype.itemsize) if dtype != object else None
    a = (np.frombuffer(raw, dtype=dtype).reshape(shape).copy() if raw is not None
         else np.array([float(i) for i in range(n)], dtype=object).reshape(shape))
    if kind == 1 and a.ndim:
        a = a[::-1]  # negative stride
    elif kind == 2 and a.ndim:
        a = np.repeat(a, 2, axis=-1)[..., ::2]  # non-contiguous
    elif kind == 3:
        a = np.broadcast_to(a, (HUGE if b.small(2) and "huge" not in KNOWN else 3,) + a.shape)
    elif kind == 4:
        a.flags.writeable = False
    return a


def _finite(args) -> bool:
    for a in args:
        a = np.asarray(a)
        if a.dtype.kind not in "biuf" or (a.dtype.kind == "f" and not np.all(np.isfinite(a))):
            return False
    return True


def seeds() -> list[bytes]:
    """Each target with one to three contiguous float64 zero arrays of its usual shapes."""
    out = []
    for t in range(len(TARGETS)):
        for shape in ((7,), (2,), (3,), (4, 4)):
            arr = bytes([7, DTYPES.index(np.float64), len(shape)]) + bytes(shape) + bytes(8 * int(np.prod(shape)))
            out += [bytes([t, k]) + arr * (k + 1) for k in range(3)]
    return out


def TestOneInput(data: bytes) -> None:
    b = _Bytes(data)
    fn = TARGETS[b.small(len(TARGETS))]
    args = [_array(b) for _ in range(1 + b.small(4))]
    out = call(fn, *args)
    if out is not None and _finite(args):
        expect_finite(out, fn.__name__)

"""The Python boundary (python/bindings/arrays.cpp): ready float64 arrays are
used as they are, every other real array is converted, everything else is a
TypeError naming the argument; outputs are fresh C-ordered float64 arrays,
finite for finite input. The generic sweep (boundary_sweep.py) calls every
bound function with every kind of input."""
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import mobman
from conftest import random_q


@pytest.mark.parametrize("method", ["fk", "frames", "jacobian", "com"])
def test_outputs_are_c_ordered_float64(lwa3, method):
    out = getattr(lwa3, method)(random_q(lwa3, 3))
    assert out.dtype == np.float64 and out.flags.c_contiguous and out.flags.writeable and out.flags.owndata


@pytest.mark.parametrize("convert", [
    lambda Q: Q.astype(">f8"),                  # non-native byte order
    lambda Q: np.asfortranarray(Q),             # Fortran order
    lambda Q: np.repeat(Q, 2, axis=1)[:, ::2],  # strided view
    lambda Q: Q.tolist(),                       # nested lists
])
def test_any_layout_gives_the_same_result(lwa3, convert):
    Q = random_q(lwa3, 4)
    for method in ("fk", "jacobian"):
        np.testing.assert_array_equal(getattr(lwa3, method)(convert(Q)), getattr(lwa3, method)(Q))


def test_unaligned_input_is_converted(lwa3):
    q = random_q(lwa3, 1)[0]
    raw = np.zeros(8 * 7 + 1, dtype=np.uint8)
    un = raw[1:].view(np.float64)
    un[:] = q
    assert not un.flags.aligned
    np.testing.assert_array_equal(lwa3.fk(un), lwa3.fk(q))


def test_input_is_not_modified(lwa3):
    q = random_q(lwa3, 2)
    before = q.copy()
    lwa3.fk(q), lwa3.jacobian(q), lwa3.frames(q), lwa3.com(q)
    np.testing.assert_array_equal(q, before)


SWEEP = Path(__file__).with_name("boundary_sweep.py")


@pytest.fixture(scope="module")
def sweep():
    """The sweep of boundary_sweep.py in a subprocess: a crash fails the test, not pytest."""
    run = subprocess.run([sys.executable, str(SWEEP)], capture_output=True, text=True, timeout=300)
    last = run.stderr.strip().splitlines()[-1:] if run.stderr.strip() else ["(nothing)"]
    assert run.returncode == 0, f"the sweep died (status {run.returncode}) in {last[0]}:\n{run.stderr[-3000:]}"
    return json.loads(run.stdout)


def test_every_function_found_has_an_example_call(sweep):
    # A function added later without an example in boundary_sweep.EXAMPLES fails here.
    assert sweep["missing"] == []
    assert sweep["functions"] >= 130


def test_no_input_crashes_or_gives_a_wrong_or_non_finite_result(sweep):
    print(f"{sweep['inputs']} inputs to {sweep['functions']} functions")
    assert sweep["problems"] == []
    assert sweep["inputs"] > 10_000


@pytest.mark.parametrize("dtype", [np.longdouble, np.float16, np.float32, np.int64, np.uint8])
def test_any_real_dtype_gives_the_float64_result(lwa3, dtype):
    q = random_q(lwa3, 3).astype(dtype)
    np.testing.assert_array_equal(lwa3.fk(q), lwa3.fk(q.astype(np.float64)))


@pytest.mark.parametrize("value, dtype", [
    (np.zeros(7, dtype=bool), "bool"), (np.zeros(7, dtype=complex), "complex128"),
    (np.zeros(7, dtype="M8[s]"), "datetime64"), (np.zeros(7, dtype=[("x", "f8")]), r"\[\('x'"),
    (np.array(["a"] * 7), "<U1"), (np.full(7, None), "object array holding None"),
])
def test_other_dtypes_are_a_type_error_naming_the_argument(lwa3, value, dtype):
    with pytest.raises(TypeError, match=rf"^qd: expected real numbers.*{dtype}"):
        lwa3.rnea(np.zeros(7), value, np.zeros(7))


def test_scalar_arguments_go_through_the_boundary(lwa3):
    T = lwa3.fk(random_q(lwa3, 1)[0])
    np.testing.assert_array_equal(lwa3.ik(T, np.longdouble(0.3))[0], lwa3.ik(T, 0.3)[0])
    with pytest.raises(TypeError, match="^psi: expected real numbers.*bool"):
        lwa3.ik(T, True)
    with pytest.raises(ValueError, match="^dt: values must be finite"):
        mobman.control.GradientEstimator([1.0], [1.0]).update(0.0, [1.0], float("nan"))


def test_huge_finite_input_is_a_value_error_not_inf(lwa3):
    q = np.zeros(7)
    with pytest.raises(ValueError, match="^q, qd, qdd: outside the numeric domain"):
        lwa3.rnea(q, np.full(7, 1e154), q)


def test_a_failed_allocation_is_a_memory_error():
    code = ("import resource, numpy as np, mobman\n"
            "arm = mobman.Arm.lwa3()\n"
            "mapped = int(open('/proc/self/statm').read().split()[0]) * resource.getpagesize()\n"
            "resource.setrlimit(resource.RLIMIT_AS, (mapped + 2**31, resource.RLIM_INFINITY))\n"
            "try:\n    arm.fk(np.broadcast_to(0.0, (10**8, 7)))\nexcept MemoryError:\n    print('MemoryError')\n")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0 and run.stdout.strip() == "MemoryError", run.stderr

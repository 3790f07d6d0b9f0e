"""The array fast path at the Python boundary (python/bindings/arrays.cpp):
ready float64 arrays are used as they are, everything else is converted, and
outputs are fresh C-ordered float64 arrays."""
import numpy as np
import pytest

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

"""The identification pipelines' zero-phase low-pass (mobman.identification.filtering): a slow signal passes
unchanged and unshifted, a fast one is stopped, and a cut-off at the Nyquist frequency or too few samples for
the filter's edge padding are refused with the limit named."""
import numpy as np
import pytest

from mobman.identification.filtering import zero_phase_low_pass

DT = 1e-3


def test_a_slow_sine_passes_unshifted_and_a_fast_one_is_stopped():
    t = np.arange(4000) * DT
    slow, fast = np.sin(2 * np.pi * 0.5 * t), np.sin(2 * np.pi * 50.0 * t)
    y = zero_phase_low_pass(np.column_stack([slow, fast]), DT, 5.0, 4, "k")
    inner = slice(1500, -1500)  # 1.5 s from the edges, whose transients have decayed
    assert np.abs(y[inner, 0] - slow[inner]).max() < 1e-6  # gain 1 and no delay: zero phase
    assert np.abs(y[inner, 1]).max() < 1e-6  # 50 Hz, a decade above the cut-off: |H|^2 = 1 / (1 + 10^8)


def test_the_cutoff_must_be_below_the_nyquist_frequency():
    x = np.zeros(1000)
    with pytest.raises(ValueError, match=r"^k: must be < the Nyquist frequency 500 Hz of the samples, got 500$"):
        zero_phase_low_pass(x, DT, 500.0, 4, "k")
    zero_phase_low_pass(x, DT, 499.0, 4, "k")


@pytest.mark.parametrize("order, pad", [(1, 9), (4, 15), (5, 21)])  # 3 (2 sections + 1): scipy's padlen
def test_too_few_samples_for_the_edge_padding_are_refused(order, pad):
    with pytest.raises(ValueError, match=rf"^t: needs more than {pad} samples for the filter of order {order}, "
                                         rf"got {pad}$"):
        zero_phase_low_pass(np.zeros(pad), DT, 5.0, order, "k")
    assert zero_phase_low_pass(np.ones(pad + 1), DT, 5.0, order, "k") == pytest.approx(np.ones(pad + 1))

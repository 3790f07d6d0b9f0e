"""The zero-phase low-pass with which both identification pipelines filter their samples
(docs/identification.md): a Butterworth filter applied forwards and backwards (scipy.signal.sosfiltfilt), so
that a signal, the derivatives taken of it and the torques stay aligned in time."""
from __future__ import annotations

import numpy as np
import scipy.signal


def zero_phase_low_pass(x: np.ndarray, dt: float, cutoff: float, order: int, key: str) -> np.ndarray:
    """x (samples along axis 0, period dt [s]) through the Butterworth low-pass of `order` and cut-off `cutoff`
    [Hz], forwards and backwards. `key` names the cut-off in the error for one at or above the Nyquist
    frequency; too few samples for the filter's edge padding are refused too."""
    if not cutoff < 0.5 / dt:
        raise ValueError(f"{key}: must be < the Nyquist frequency {0.5 / dt:g} Hz of the samples, got {cutoff:g}")
    sos = scipy.signal.butter(order, cutoff, fs=1.0 / dt, output="sos")
    pad = 3 * (2 * len(sos) + 1)  # sosfiltfilt's default padlen
    if len(x) <= pad:
        raise ValueError(f"t: needs more than {pad} samples for the filter of order {order}, got {len(x)}")
    return scipy.signal.sosfiltfilt(sos, x, axis=0)

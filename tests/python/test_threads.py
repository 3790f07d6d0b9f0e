"""Python threads: the batched kernels and the simulations release the GIL
(python/bindings/arrays.hpp, ReleaseGilFor), so that another Python thread
makes progress while a long call runs in this one."""
import threading
import time

import numpy as np
import pytest

import mobman
from conftest import random_q


def _largest_pause_of_another_thread(call):
    """(duration of call(), the longest time another Python thread went without a step during it)."""
    stamps = []
    running = threading.Event()
    stop = threading.Event()

    def tick():
        running.set()
        while not stop.is_set():
            stamps.append(time.perf_counter())

    thread = threading.Thread(target=tick)
    thread.start()
    running.wait()
    start = time.perf_counter()
    call()
    end = time.perf_counter()
    stop.set()
    thread.join()
    during = [start] + [t for t in stamps if start <= t <= end] + [end]
    return end - start, max(np.diff(during))


def _long_enough(make_call, seconds=0.2):
    """A call of make_call(n) that takes at least `seconds` (n doubled until it does)."""
    n = 16000
    while True:
        call = make_call(n)
        t0 = time.perf_counter()
        call()
        if time.perf_counter() - t0 >= seconds or n > 10**7:
            return call
        n *= 2


def _batched(arm, method):
    def make(n):
        Q = random_q(arm, n)
        args = {"fk": (Q,), "jacobian": (Q,), "mass_matrix": (Q,), "rnea": (Q, Q, Q), "forward_dynamics": (Q, Q, Q)}
        return lambda: getattr(arm, method)(*args[method])
    return make


def _simulation(n):
    base = mobman.SkidSteer.rmp400()
    reference = {"type": "line", "start": [0.0, 0.0], "heading": 0.0, "speed": 0.5}
    return lambda: base.simulate(reference, n * 1e-3, 1e-3)


@pytest.mark.parametrize("make_call", [
    *(pytest.param(m, id=m) for m in ["fk", "jacobian", "mass_matrix", "rnea", "forward_dynamics"]),
    pytest.param("simulate", id="simulate"),
])
def test_another_thread_runs_during_a_long_call(lwa3, make_call):
    make = _simulation if make_call == "simulate" else _batched(lwa3, make_call)
    duration, pause = _largest_pause_of_another_thread(_long_enough(make))
    # Holding the GIL, the other thread would stop for the whole call; released,
    # it pauses only as long as the OS schedules something else.
    assert pause < duration / 2, f"the other thread stopped for {pause:.3f} s of a {duration:.3f} s call"


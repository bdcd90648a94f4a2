"""The GIL is released during the C++ work; callbacks, Ctrl-C and time limits."""
import os
import signal
import threading
import time

import numpy as np
import pytest

import jetridge
from jetridge import polysurf
from conftest import ROOT


def grid(n):
    x, y = np.meshgrid(np.linspace(-1, 1, n), np.linspace(-1, 1, n))
    V = np.column_stack([x.ravel(), y.ravel(), np.sin(2 * x.ravel()) * np.cos(3 * y.ravel())])
    i, j = np.meshgrid(np.arange(n - 1), np.arange(n - 1))
    a = (j * n + i).ravel()
    F = np.concatenate([np.column_stack([a, a + 1, a + n + 1]), np.column_stack([a, a + n + 1, a + n])])
    return V, F


def test_progress_is_called_and_reaches_the_total():
    V, F = grid(80)
    calls = []
    jetridge.curvature(V, F, progress=lambda done, total: calls.append((done, total)))
    assert calls and calls[-1] == (len(V), len(V))
    assert all(d <= t for d, t in calls)


def test_an_error_in_the_callback_is_raised():
    V, F = grid(40)

    def fail(done, total):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        jetridge.curvature(V, F, progress=fail)
    with pytest.raises(RuntimeError, match="stop here"):
        jetridge.ridges(V, F, progress=fail)


def test_other_threads_run_while_jets_are_fitted():
    V, F = grid(300)  # 90 000 vertices
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    start = time.perf_counter()
    jetridge.curvature(V, F, threads=1)
    end = time.perf_counter()
    stop.set()
    t.join()
    during = [x for x in ticks if start < x < end]
    # With the GIL held the counter could not have ticked during the call.
    assert end - start > 0.05 and len(during) > 10


def test_ctrl_c_raises_keyboard_interrupt():
    V, F = grid(300)  # about half a second on one thread: the signal comes during the call
    returned = []
    timer = threading.Timer(0.05, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            jetridge.curvature(V, F, threads=1)
            returned.append(time.perf_counter() - start)
    finally:
        timer.cancel()
    assert returned == []  # raised by the call itself, not after it


def test_polysurf_time_limit_and_callback():
    s = polysurf.read_surface(ROOT / "examples" / "bezier44_height.surf")
    steps = []
    c = polysurf.ridge_curve(s, progress=steps.append)
    assert len(steps) >= 3 and all(isinstance(x, str) for x in steps)

    def stop(step):
        if len(seen) == 2:
            raise RuntimeError("enough")
        seen.append(step)

    seen = []
    with pytest.raises(RuntimeError, match="enough"):
        polysurf.ridge_curve(s, progress=stop)
    assert seen == steps[:2]
    with pytest.raises(TimeoutError, match="time limit"):
        polysurf.umbilics(s, time_limit=1e-6)
    assert c.P.terms == 1907

"""exo_runtime.latency: the window and the session statistics of the latencies a node logs."""
import math

import numpy as np
import pytest

from exo_runtime.latency import LatencyLog


def test_window_and_session_statistics():
    log = LatencyLog(window=100)
    assert all(math.isnan(x) for x in log.window_ms() + log.session_ms()) and len(log) == 0
    rng = np.random.default_rng(3)
    values = rng.exponential(0.004, 1000)
    values[10] = 0.5  # a spike long ago: in the session, no longer in the window
    for v in values:
        log.add(float(v))
    assert len(log) == 1000
    med, p99, mx = log.session_ms()
    assert (med, p99, mx) == pytest.approx((np.median(values) * 1e3, np.percentile(values * 1e3, 99), 500.0), rel=1e-12)
    w = values[-100:] * 1e3
    assert log.window_ms() == pytest.approx((np.median(w), np.percentile(w, 99), w.max()), rel=1e-12)
    assert LatencyLog.text((1.0, 2.345, 10.0)) == "median 1.00 p99 2.35 max 10.00 ms"

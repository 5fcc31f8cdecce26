"""Sensor-to-output latency as a node sees it: the time of publication minus the sample's stamp.

The stamp of a suit frame is its send time on this machine's clock (xsens_ingest's
`StampMapper`: the sender's time plus the smallest receive delay; sim_human: its own clock), so
`now - stamp` at the moment the torques are handed to the publisher is the sensor-to-torque
latency inside the graph, without the hop to a subscriber. It is measured by the node itself: a
recorder's arrival times, which bench_latency also uses, include the recorder's own scheduling
(on a 2-core machine with a browser open, that is most of the spread). The torque estimator
reports it in /diagnostics (`sensor_to_torques_ms`: median, p99 and max of the last `window`
frames) and in its closing line (the whole session).
"""
from __future__ import annotations

from array import array

import numpy as np

from exo_runtime.ring_buffer import RingBuffer


class LatencyLog:
    """Latencies in seconds: the last `window` for the diagnostics, every one for the session."""

    def __init__(self, window: int = 600):
        self.recent = RingBuffer(int(window))
        self.all = array("d")

    def add(self, seconds: float) -> None:
        self.recent.append(seconds)
        self.all.append(seconds)

    def __len__(self) -> int:
        return len(self.all)

    @staticmethod
    def _stats_ms(values) -> tuple[float, float, float]:
        if len(values) == 0:
            return (float("nan"),) * 3
        a = np.asarray(values, dtype=float) * 1e3
        return float(np.median(a)), float(np.percentile(a, 99)), float(a.max())

    def window_ms(self) -> tuple[float, float, float]:
        """(median, p99, max) in ms of the last `window` latencies (NaN when none)."""
        return self._stats_ms(self.recent.view())

    def session_ms(self) -> tuple[float, float, float]:
        """(median, p99, max) in ms of every latency so far (NaN when none)."""
        return self._stats_ms(np.frombuffer(self.all, dtype=float) if len(self.all) else [])

    @staticmethod
    def text(stats: tuple[float, float, float]) -> str:
        return "median {:.2f} p99 {:.2f} max {:.2f} ms".format(*stats)

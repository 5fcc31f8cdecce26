"""The last N values a node keeps for its /diagnostics, in one preallocated numpy array.

The nodes summarize their last frames once a second (solve times, IK residuals per segment,
latencies). Kept in a `deque` of Python floats or of small arrays, every summary first converted
the whole deque into an array. In the one-process deployment those timer callbacks hold the
process's bus lock, so a suit frame arriving meanwhile waits for them (py-spy of the composed
process at 60 Hz, 2026-12-17: human_state's and the estimator's diagnostics callbacks took ~6 ms
of wall time each, once a second, under contention). Here `append` writes into the array and the
summary reads it as it is. Measured (each call on a filled window, this machine, before ->
after): IK residual summary 0.382 -> 0.037 ms, mean and max of the 2000 solve times 0.183 ->
0.010 ms, latency window statistics 0.263 -> 0.110 ms, IK iterations mean 0.039 -> 0.005 ms.

No ROS import: used by the nodes' cores (`exo_estimation`) and by `exo_runtime.latency`.
"""
from __future__ import annotations

import numpy as np


class RingBuffer:
    """The last `capacity` values (floats, or rows of `width` floats), oldest dropped first.

    `values()` (also ``np.asarray(ring)``): the kept values in the order they came, a new array;
    `view()`: the filled part of the storage without a copy, in storage order (for order-free
    statistics: mean, max, median, percentiles)."""

    def __init__(self, capacity: int, width: int | None = None):
        if int(capacity) < 1:
            raise ValueError(f"RingBuffer capacity must be >= 1, got {capacity}")
        self.capacity = int(capacity)
        self.width = width
        self._a = np.empty((self.capacity,) if width is None else (self.capacity, int(width)))
        self._n = 0      # values appended so far
        self._next = 0   # slot of the next value

    def append(self, value) -> None:
        self._a[self._next] = value
        self._next = (self._next + 1) % self.capacity
        self._n += 1

    def __len__(self) -> int:
        return min(self._n, self.capacity)

    def __bool__(self) -> bool:
        return self._n > 0

    def view(self) -> np.ndarray:
        return self._a[:len(self)]

    def values(self) -> np.ndarray:
        if self._n <= self.capacity:
            return self._a[:self._n].copy()
        return np.concatenate([self._a[self._next:], self._a[:self._next]])

    def __array__(self, dtype=None, copy=None):
        v = self.values()
        return v if dtype is None else v.astype(dtype)

    def clear(self) -> None:
        self._n = self._next = 0

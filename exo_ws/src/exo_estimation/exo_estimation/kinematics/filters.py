"""Accelerations from velocities: a causal differentiator (live) and a zero-phase one (offline).

Live (`CausalDifferentiator`): the least-squares slope of the last N samples,

    x_dot(t_bar) = sum_k (t_k - t_bar)(x_k - x_bar) / sum_k (t_k - t_bar)^2 ,

exact for signals quadratic in t at the window's mean time `t_bar`; for equally spaced samples
the estimate is **delayed by (N - 1)/2 sample periods** (`delay` attribute, s; N = 5 at 240 Hz:
8.33 ms). Timestamps are used as given, so a gap widens the window rather than being hidden.
Until N samples are in, the window is shorter (N = 1 gives 0).

Offline (`zero_phase_derivative`): Butterworth low-pass (order, cut-off Hz) applied forward
and backward (scipy `filtfilt`, no phase lag) and then the central difference `np.gradient`;
delay 0.
"""
from __future__ import annotations

from collections import deque

import numpy as np
from scipy.signal import butter, filtfilt

from exo_estimation.errors import MeasurementError


class CausalDifferentiator:
    """Vector time derivative over a sliding window of `window` samples (see module docstring)."""

    def __init__(self, window: int = 5, rate_hz: float = 240.0):
        if window < 2:
            raise MeasurementError("window", f"the differentiator window must be >= 2 samples, got {window}")
        self.window = int(window)
        self.delay = (self.window - 1) / 2.0 / float(rate_hz)
        self._t: deque = deque(maxlen=self.window)
        self._x: deque = deque(maxlen=self.window)

    def reset(self) -> None:
        self._t.clear()
        self._x.clear()

    def update(self, t: float, x: np.ndarray) -> np.ndarray:
        """Take the sample (`push`) and return the derivative (`value`)."""
        self.push(t, x)
        return self.value()

    def push(self, t: float, x: np.ndarray) -> None:
        """Take the sample x at time t into the window, without computing the derivative (the
        tracker keeps the window filled while the state's accelerations come from the segments,
        so that a fall-back to the filter has its history: the slope costs ~40 us, the push ~3)."""
        if self._t and t <= self._t[-1]:
            raise MeasurementError("stamp", f"time {t} does not increase (last {self._t[-1]})")
        self._t.append(float(t))
        self._x.append(np.array(x, dtype=float))

    def value(self) -> np.ndarray:
        """The derivative at the window's mean time, from the samples pushed so far (zeros with
        one sample)."""
        if len(self._t) < 2:
            return np.zeros_like(self._x[-1])
        T = np.array(self._t)
        dt = T - T.sum() / len(T)
        return (dt @ np.array(self._x)) / (dt @ dt)  # sum(dt) = 0: x_bar drops out (np.mean: 2 x 8 us)


def zero_phase_derivative(t: np.ndarray, x: np.ndarray, cutoff_hz: float = 10.0, order: int = 4) -> np.ndarray:
    """d x / d t of an offline signal x (T, ...) sampled at times t (s), zero-phase low-passed."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float)
    if t.ndim != 1 or len(t) != len(x) or len(t) < 3:
        raise MeasurementError("t", f"need >= 3 samples and len(t) == len(x), got {len(t)} and {len(x)}")
    if np.any(np.diff(t) <= 0):
        raise MeasurementError("t", "time stamps must increase")
    fs = 1.0 / np.median(np.diff(t))
    if cutoff_hz is not None and 0 < cutoff_hz < fs / 2:
        b, a = butter(order, cutoff_hz / (fs / 2))
        padlen = min(3 * max(len(a), len(b)), len(t) - 1)
        x = filtfilt(b, a, x, axis=0, padlen=padlen)
    return np.gradient(x, t, axis=0)

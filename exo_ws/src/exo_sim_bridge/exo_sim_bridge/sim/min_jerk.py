"""Minimum-jerk point-to-point trajectories (Flash & Hogan 1985), used for the reaching of seed 003 §III.

Between rest states the minimum-jerk path is ``x(t) = x0 + (x1 - x0) (10 u^3 - 15 u^4 + 6 u^5)``,
``u = (t - t0) / T``. ``QuinticSegment`` is the general quintic with given initial position,
velocity and acceleration and a rest end state (the minimum-jerk solution for those boundary
conditions), so a reach can be re-targeted mid-motion without a jump in acceleration.
Units: positions m, time s.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from exo_sim_bridge.errors import SimParameterError


@dataclass(frozen=True)
class QuinticSegment:
    """x(t) on [t0, t0 + T], from (x0, v0, a0) to (x1, 0, 0); constant x1 after, x0-state before."""

    t0: float
    duration: float
    coeffs: np.ndarray  # (6, dim), x(tau) = sum c_k tau^k, tau = t - t0

    @classmethod
    def between(cls, t0: float, duration: float, x0, x1, v0=None, a0=None) -> "QuinticSegment":
        if not np.isfinite(duration) or duration <= 0.0:
            raise SimParameterError("duration", f"must be > 0 s, got {duration}")
        x0 = np.asarray(x0, dtype=float)
        x1 = np.asarray(x1, dtype=float)
        v0 = np.zeros_like(x0) if v0 is None else np.asarray(v0, dtype=float)
        a0 = np.zeros_like(x0) if a0 is None else np.asarray(a0, dtype=float)
        T = float(duration)
        c0, c1, c2 = x0, v0, a0 / 2.0
        d = x1 - (c0 + c1 * T + c2 * T**2)  # remaining displacement
        dv = -(c1 + 2 * c2 * T)
        da = -(2 * c2)
        A = np.array([[T**3, T**4, T**5], [3 * T**2, 4 * T**3, 5 * T**4], [6 * T, 12 * T**2, 20 * T**3]])
        c345 = np.linalg.solve(A, np.vstack([d, dv, da]))
        return cls(float(t0), T, np.vstack([c0, c1, c2, c345]))

    def __call__(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(x, xdot, xddot) at time t (s)."""
        tau = min(max(t - self.t0, 0.0), self.duration)
        c = self.coeffs
        p = sum(c[k] * tau**k for k in range(6))
        if t - self.t0 >= self.duration or t < self.t0:
            zero = np.zeros_like(p)
            if t < self.t0:
                return c[0].copy(), c[1].copy(), 2 * c[2]
            return p, zero, zero.copy()
        v = sum(k * c[k] * tau ** (k - 1) for k in range(1, 6))
        a = sum(k * (k - 1) * c[k] * tau ** (k - 2) for k in range(2, 6))
        return p, v, a

    @property
    def end_time(self) -> float:
        return self.t0 + self.duration

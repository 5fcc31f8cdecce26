"""Simulated subject piloting the Flight Simulator through the W-EXOS (seed 001 §4.5.2.3).

Model (all constants parameters; per-subject values drawn by `SubjectParams.sample`):
* perception: the game errors (e_J1 deg, e_J2 units) are seen `delay_s` late with Gaussian
  noise (`noise_deg`, `noise_units`).
* intent: desired J1 (roll) = clip(`heading_gain` * e_J1, +-`max_roll_deg`); desired J2
  (pitch) = clip(`vertical_gain` * e_J2, device J2 range); desired J3 = 0 (FE not mapped).
* muscles: tau_active = clip(kp (q_des - q) - kd qdot, +-max_torque) + tremor noise;
  passive wrist tissue pulls to neutral: tau_passive = -k_passive q - d_passive qdot.
  The passive pull is why an unassisted subject under-steers: the assistive torque of
  eq. 4.10 adds to the active one.
* grip (handle sensor, N): F = grip_base + grip_gain * (|tau_active,J1| + |tau_active,J2|)
  + noise, never negative (effort -> grip, §4.5.2.5).
Units: rad, N m, N, s.
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass, replace

import numpy as np


@dataclass(frozen=True)
class SubjectParams:
    delay_s: float = 0.25
    noise_deg: float = 2.0
    noise_units: float = 1.0
    heading_gain: float = 1.0          # rad of roll per rad of heading error
    max_roll_deg: float = 45.0
    vertical_gain: float = 0.02        # rad of J2 per unit of altitude error
    kp: tuple = (0.8, 0.5, 0.5)        # N m/rad
    kd: tuple = (0.05, 0.02, 0.02)     # N m s/rad
    max_torque: tuple = (1.5, 0.8, 0.8)
    k_passive: tuple = (0.5, 0.3, 0.3)  # N m/rad
    d_passive: tuple = (0.05, 0.02, 0.02)
    tremor_nm: float = 0.02
    grip_base: float = 2.0
    grip_gain: float = 0.6             # N per N m of active torque
    grip_noise: float = 0.05

    @staticmethod
    def sample(rng: np.random.Generator, base: "SubjectParams | None" = None) -> "SubjectParams":
        """One subject: +-25 % spread on gains/stiffness, delay U(0.18, 0.35) s, grip base U(1.6, 2.4) N."""
        b = base or SubjectParams()

        def spread(t):
            return tuple(float(v) * float(rng.uniform(0.75, 1.25)) for v in t)
        return replace(b, delay_s=float(rng.uniform(0.18, 0.35)), kp=spread(b.kp),
                       k_passive=spread(b.k_passive), heading_gain=b.heading_gain * float(rng.uniform(0.8, 1.2)),
                       grip_base=float(rng.uniform(1.6, 2.4)))


class SimulatedSubject:
    def __init__(self, params: SubjectParams, dt: float, rng: np.random.Generator,
                 j2_range_rad=(-0.80, 0.28)):
        self.p = params
        self.rng = rng
        n = max(1, int(round(params.delay_s / dt)))
        self._buf = deque([(0.0, 0.0)] * n, maxlen=n)
        self._j2 = j2_range_rad
        self.active = np.zeros(3)

    def observe(self, e_j1_deg: float, e_j2: float):
        self._buf.append((e_j1_deg + self.rng.normal(0, self.p.noise_deg),
                          e_j2 + self.rng.normal(0, self.p.noise_units)))

    def desired(self) -> np.ndarray:
        e1, e2 = self._buf[0]
        r = np.radians(self.p.max_roll_deg)
        return np.array([np.clip(self.p.heading_gain * np.radians(e1), -r, r),
                         np.clip(self.p.vertical_gain * e2, *self._j2), 0.0])

    def torque(self, q, qd) -> np.ndarray:
        """Total human torque on J1..J3 (N m); stores the active part in `self.active`."""
        p = self.p
        act = np.asarray(p.kp) * (self.desired() - q) - np.asarray(p.kd) * qd
        act = np.clip(act, -np.asarray(p.max_torque), np.asarray(p.max_torque))
        act = act + self.rng.normal(0, p.tremor_nm, 3)
        self.active = act
        return act - np.asarray(p.k_passive) * q - np.asarray(p.d_passive) * qd

    def grasp_force(self) -> float:
        f = self.p.grip_base + self.p.grip_gain * (abs(self.active[0]) + abs(self.active[1]))
        return max(0.0, f + float(self.rng.normal(0, self.p.grip_noise)))

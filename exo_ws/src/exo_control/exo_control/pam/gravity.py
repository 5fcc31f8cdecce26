"""Shoulder gravity torque of the arm (seed 000 §1.1.2, eq. 1.4-1.8) from Winter's tables.

    l_f = sqrt(L1^2 + b2^2 - 2 L1 b2 cos(pi - theta2))                         (eq. 1.4)
    alpha_f = acos((L1^2 + l_f^2 - b2^2) / (2 L1 l_f))                          (eq. 1.5)
    l_h = sqrt(L1^2 + (L2 + b3)^2 - 2 L1 (L2 + b3) cos(pi - theta2))            (eq. 1.6)
    alpha_h = acos((L1^2 + l_h^2 - (L2 + b3)^2) / (2 L1 l_h))                   (eq. 1.7)
    M_g = m1 g b1 sin(theta1) + m2 g l_f sin(theta1 + alpha_f) + m3 g l_h sin(theta1 + alpha_h)   (eq. 1.8)

``theta1`` shoulder flexion (elevation, rad; 0 = arm down), ``theta2`` elbow flexion (rad);
``L1``, ``L2`` upper-arm and forearm lengths, ``b2`` elbow to forearm CoM, ``b3`` wrist to hand
CoM, ``b1`` shoulder to upper-arm CoM, ``m1..m3`` upper arm, forearm, hand (+ the load held in
the hand, at the hand CoM) masses; N m.

The anthropometry is Winter's (Table 4.1, Fig. 4.1), the tables ``exo_estimation`` builds its
human models from (``model/winter_tables.py``, reused here). Decision (docs/models/human-model.md):
``b1 = 0.436 L1`` (the seed uses b1 without defining it) and the load sits at the hand CoM; then
1.70 m / 70 kg, elbow extended, 90 deg gives 10.01 / 16.45 / 22.90 N m with 0 / 1 / 2 kg, the
seed's figures.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from exo_estimation.model.winter_tables import LENGTHS, SEGMENTS

from ..exo_model.params import finite

G = 9.81


@dataclass(frozen=True)
class ArmSegments:
    """Lengths (m), masses (kg) and CoM distances (m) of eq. 1.4-1.8."""

    L1: float
    L2: float
    b1: float
    b2: float
    b3: float
    m1: float
    m2: float
    m3: float

    @classmethod
    def winter(cls, height_m: float = 1.70, mass_kg: float = 70.0) -> "ArmSegments":
        """Winter's segments of a subject (the seed's example: 1.70 m, 70 kg)."""
        H = finite("height_m", height_m, 0.0, lo_open=True)
        M = finite("mass_kg", mass_kg, 0.0, lo_open=True)
        L1, L2, Lh = LENGTHS["upper_arm"] * H, LENGTHS["forearm"] * H, LENGTHS["hand"] * H
        ua, fa, ha = SEGMENTS["upper_arm"], SEGMENTS["forearm"], SEGMENTS["hand"]
        return cls(L1, L2, ua.com_proximal * L1, fa.com_proximal * L2, ha.com_proximal * Lh,
                   ua.mass_fraction * M, fa.mass_fraction * M, ha.mass_fraction * M)


def shoulder_gravity_torque(theta1, theta2=0.0, arm: ArmSegments | None = None, hand_load_kg: float = 0.0):
    """M_g (N m) of eq. 1.8 at flexion ``theta1`` and elbow flexion ``theta2`` (rad, array-friendly)."""
    s = arm if arm is not None else ArmSegments.winter()
    t1 = np.asarray(theta1, dtype=float)
    t2 = np.asarray(theta2, dtype=float)
    lf = np.sqrt(s.L1**2 + s.b2**2 - 2 * s.L1 * s.b2 * np.cos(np.pi - t2))
    af = np.arccos(np.clip((s.L1**2 + lf**2 - s.b2**2) / (2 * s.L1 * lf), -1.0, 1.0))
    Lh = s.L2 + s.b3
    lh = np.sqrt(s.L1**2 + Lh**2 - 2 * s.L1 * Lh * np.cos(np.pi - t2))
    ah = np.arccos(np.clip((s.L1**2 + lh**2 - Lh**2) / (2 * s.L1 * lh), -1.0, 1.0))
    return (s.m1 * G * s.b1 * np.sin(t1) + s.m2 * G * lf * np.sin(t1 + af)
            + (s.m3 + hand_load_kg) * G * lh * np.sin(t1 + ah))

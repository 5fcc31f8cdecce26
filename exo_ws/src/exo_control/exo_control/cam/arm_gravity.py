"""The arm gravity torque of seed 002's code (Appendix D.1 ``muscleFM_v2``), the load the
thesis's cam and pulley designs are compared with.

    M_dtg(theta1) = b m g sin(theta1) + I_yy theta1_ddot                          (N m)
    m = m_up + m_fa + m_ha,   b = (m_up l_up + m_fa l_fa + m_ha l_ha) / m

with Winter's fractions (Table 2.2): m_up = 0.028 M, m_fa = 0.016 M, m_ha = 0.006 M + 0.5 kg,
l_up = 0.186 H, l_fa = 0.146 H, l_ha = 0.108 H; ``I_yy`` the sum of the upper-arm, forearm and
hand rows (kg m^2, body mass M kg, height H m)

    I_up = (-232 + 1.525 M + 1.343 H 100) 1e-4,  I_fa = (-67.9 + 0.855 M + 0.376 H 100) 1e-4,
    I_ha = (-13.68 + 0.088 M + 0.092 H 100) 1e-4                                  (eq. 2.8, code)

and the acceleration of the thesis's "high working frequency" 200 deg/s reached in 0.2 s.
Decisions: as the code does, 0.5 kg is added to the hand and ``b`` averages the segment lengths
(not the CoM distances: an upper bound of the lever); eq. 2.7-2.9 print only the upper-arm row,
with misprints, the code's sum is used. The cam script adds a constant 3 N m (``Mdtg + 3``):
``margin_nm``.
"""
from __future__ import annotations

import numpy as np

G = 9.81
THETA_DOT = np.deg2rad(200.0)
THETA_DDOT = THETA_DOT / 0.2


def arm_inertia_yy(body_mass: float, body_size: float) -> float:
    """I_yy (kg m^2) of the code (upper arm + forearm + hand)."""
    M, H = body_mass, body_size * 100.0
    return ((-232.0 + 1.525 * M + 1.343 * H) + (-67.9 + 0.855 * M + 0.376 * H) + (-13.68 + 0.088 * M + 0.092 * H)) / 1e4


def arm_lever_and_mass(body_mass: float, body_size: float) -> tuple[float, float]:
    """(b in m, m in kg) of the code."""
    m = np.array([0.028 * body_mass, 0.016 * body_mass, 0.006 * body_mass + 0.5])
    l = np.array([0.186, 0.146, 0.108]) * body_size
    return float(m @ l / m.sum()), float(m.sum())


def gravity_torque(theta1_deg, body_mass: float = 70.0, body_size: float = 1.72, theta_ddot: float = THETA_DDOT,
                   margin_nm: float = 0.0):
    """M_dtg (N m) at ``theta1_deg`` (array-friendly), plus ``margin_nm``."""
    b, m = arm_lever_and_mass(body_mass, body_size)
    return (b * m * G * np.sin(np.deg2rad(np.asarray(theta1_deg, dtype=float)))
            + arm_inertia_yy(body_mass, body_size) * theta_ddot + margin_nm)

"""Springs of the passive balancers (seed 001 §3.4; seed 002 §4.2).

**Linear spring between two points** (seed 001 eq. 3.26, Appendix eq. 3.42): a tension spring of
stiffness ``k`` (N/mm in seed 001's code, any consistent units here) and free length ``d0``
(``d0 = 0``: zero-free-length, ZFL; else NZFL) between the point ``P`` of a link and the
parametric point ``H``. With ``D0 = d0 (P - H)/|P - H|`` the seed writes

    F_k = k (P - H - D0)                                                    (eq. 3.26)

which is the force the spring applies on ``H`` (towards ``P``); on ``P`` it applies ``-F_k``.
``seed_spring_force`` returns ``F_k`` (the seed's sign, used in its torque formulas);
``pull_on_point`` the physical force on ``P``.

**Torsional spring** (eq. 3.3, 3.35, 3.36): ``M_t = k_t (dtheta - theta_load)``, ``k_t`` in
N mm/rad, angles rad; preload as a torque ``L_load = k_t theta_load``. Spiral spring stiffness
(eq. 3.4) ``k_t = E b t^3 / (12 L_e)`` and bending stress (eq. 3.5) ``sigma = 6 M_t / (b t^2)``.
Decision: the seed prints ``6 M_t / (b t^3)``, which is not a stress (N mm / mm^4); the
rectangular-section bending formula ``6 M / (b t^2)`` is used.

**Springs in parallel** (seed 002 eq. 4.24-4.26): ``k_e = sum_i k_i``, same deflection ``y``;
force ``F = k_e y``.
"""
from __future__ import annotations

import numpy as np


def seed_spring_force(P, H, k: float, d0: float = 0.0) -> np.ndarray:
    """``k (P - H - d0 (P - H)/|P - H|)`` (seed 001 eq. 3.26): the force on ``H``."""
    v = np.asarray(P, dtype=float) - np.asarray(H, dtype=float)
    n = float(np.linalg.norm(v))
    if d0 == 0.0 or n == 0.0:
        return k * v
    return k * (v - d0 * v / n)


def pull_on_point(P, H, k: float, d0: float = 0.0) -> np.ndarray:
    """The force the spring applies on its attachment ``P`` (towards ``H`` when stretched)."""
    return -seed_spring_force(P, H, k, d0)


def torsional_torque(k_t, dtheta, theta_load):
    """``M_t = k_t (dtheta - theta_load)`` (seed 001 eq. 3.35), array-friendly."""
    return np.asarray(k_t, float) * (np.asarray(dtheta, float) - np.asarray(theta_load, float))


def spiral_stiffness(E: float, b: float, t: float, L_e: float) -> float:
    """``k_t = E b t^3 / (12 L_e)`` (seed 001 eq. 3.4): N mm/rad with E in MPa, lengths in mm."""
    return E * b * t**3 / (12.0 * L_e)


def spiral_stress(M_t: float, b: float, t: float) -> float:
    """Bending stress ``6 M_t / (b t^2)`` (seed 001 eq. 3.5, corrected): MPa with N mm and mm."""
    return 6.0 * M_t / (b * t**2)


def parallel_stiffness(stiffnesses) -> float:
    """``k_e = sum k_i`` of springs in parallel (seed 002 eq. 4.26)."""
    return float(np.sum(np.asarray(stiffnesses, dtype=float)))

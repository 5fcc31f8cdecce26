"""Supply-pressure optimisation of the PAM exoskeleton (seed 000 §2.5, eq. 2.5).

The support torque of one arm, ``M_MKM(theta1) = F(p, k(theta1)) r(theta1)`` (eq. 1.9, 2.1-2.4),
is matched to the shoulder gravity torque ``M_g(theta1)`` (eq. 1.8, elbow extended, a load of
0, 1 or 2 kg in the hand) over the working range by the RMS error

    E(p) = sqrt( 1/N sum_i (M_MKM(theta_i) - M_g(theta_i))^2 )              (eq. 2.5, N m)

Decisions (the seed gives neither): samples every 1 deg over 90-135 deg (N = 46, the seed's
working range of Config. A), and the pressure searched over the muscle's whole range
0-800 kPa (DMSP-10) by a bounded scalar minimisation (scipy ``minimize_scalar``).

With the seed's Config. A optimum (DMSP-10, k_i = 0 %, alpha = 85 deg, a = 0.11 m,
L0 = 0.35 m, l = 0.25 m, r_b = 0.06 m; 1.70 m / 70 kg) this gives p = 421.6 / 586.1 / 750.6 kPa
and E = 0.527 / 1.740 / 3.216 N m for 0 / 1 / 2 kg: the seed's "4.2 bar" and 0.53 / 1.74 /
3.22 N m (§2.5.1).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import minimize_scalar

from ..actuators.mckibben import DMSP_10, McKibbenLaw
from .gravity import ArmSegments, shoulder_gravity_torque
from .pulley import PulleyGeometry

WORKING_RANGE = np.deg2rad(np.arange(90.0, 135.0 + 0.5, 1.0))   # 46 samples, seed 000 §2.5


@dataclass(frozen=True)
class PamDesign:
    """A Config. A design: geometry, muscle, nominal length ``L0`` (m), contraction ``k_i`` (%)
    at ``theta_ref`` (rad). Defaults: the seed's best configuration (§2.5.1)."""

    geometry: PulleyGeometry = field(default_factory=PulleyGeometry)
    muscle: McKibbenLaw = DMSP_10
    L0: float = 0.35
    k_i: float = 0.0
    theta_ref: float = np.pi / 2

    def contraction(self, theta1):
        return self.geometry.contraction(theta1, self.L0, self.k_i, self.theta_ref)

    def support_torque(self, theta1, p_kpa: float):
        """M_MKM = F(p, k(theta1)) r(theta1) (N m), the raw law (eq. 1.9 x eq. 2.3)."""
        return self.muscle.force(p_kpa, self.contraction(theta1)) * self.geometry.lever(theta1)


def rms_mismatch(design: PamDesign, p_kpa: float, hand_load_kg: float = 0.0, arm: ArmSegments | None = None,
                 theta=WORKING_RANGE) -> float:
    """E of eq. 2.5 (N m) at pressure ``p_kpa``."""
    Mg = shoulder_gravity_torque(theta, 0.0, arm, hand_load_kg)
    return float(np.sqrt(np.mean((design.support_torque(theta, p_kpa) - Mg) ** 2)))


def optimal_pressure(design: PamDesign = PamDesign(), hand_load_kg: float = 0.0, arm: ArmSegments | None = None,
                     theta=WORKING_RANGE, p_bounds=None) -> tuple[float, float]:
    """(p* in kPa, E(p*) in N m): the pressure minimising eq. 2.5 within ``p_bounds``
    (default: 0 to the muscle's maximum pressure)."""
    lo, hi = p_bounds if p_bounds is not None else (0.0, design.muscle.p_max_kpa)
    res = minimize_scalar(lambda p: rms_mismatch(design, p, hand_load_kg, arm, theta), bounds=(lo, hi),
                          method="bounded", options={"xatol": 1e-6})
    return float(res.x), float(res.fun)

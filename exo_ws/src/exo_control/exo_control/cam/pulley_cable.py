"""The pulley-cable variant of seed 002 (§6.3, Appendix D.2 ``d_arm_v5``, D.7): a muscle on the
back pulls, over a support pulley fixed to the frame, a cable tied to the arm support.

Geometry (m, deg): pulley at ``a`` from the shoulder, at ``alpha`` (80 deg); pulley radius
``r_sp`` (0.7 cm); arm-support radius ``r_as`` (5 cm); cable tied at ``c`` along the humerus
(20, 25, 30 cm), so ``c_I = sqrt(c^2 + r_as^2)``, ``beta = asin(r_as / c_I)``; the cable's
winding on the pulley over ``gamma`` (0 -> 90 deg across the range) gives
``a_I = sqrt(a^2 + r_sp^2 - 2 a r_sp cos(90 + gamma))``,
``beta_I = asin(r_sp sin(90 + gamma) / a_I)`` and (eq. 6.17-6.19)

    b^2 = c_I^2 + a_I^2 + 2 c_I a_I cos(theta1 - alpha + beta_I + beta)
    r = 2 sqrt(S (S - a_I)(S - c_I)(S - b)) / b,   S = (a_I + c_I + b)/2

over theta1 = 90 -> 125 deg (200 samples, the code). The cable-length variation (Table 6.9) is
``db = r_sp gamma_max + max b - min b``. Decision: the code's ``gamma`` and ``theta1`` are both
linear over the samples (gamma tied to theta1), kept as is.

Muscle: the Shadow Robot 20 mm air muscle (Table 5.1: contraction % of the 210 mm active length
at 5-25 kgf, 2/4/6 bar), a cubic ``F(k)`` fitted per pressure (code D.7) and, as the code does,
evaluated with the contraction linear across the range from the table's smallest to largest.
Support torque ``C_m = F r`` (eq. 6.23); recovery ``100 C_m / M_dtg`` against ``arm_gravity``
(no margin): with 2 bar and c = 20 cm, 89 % at 90 deg, 74 % at 115 deg, 47 % at 125 deg (the
thesis: "from 90 % to 75 % between about 90 and 115 degrees, a reduction up to 50 %").
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .arm_gravity import gravity_torque

G = 9.81
SHADOW_LOADS_KGF = (25.0, 20.0, 15.0, 10.0, 5.0)                  # flipped as the code does
SHADOW_CONTRACTION = {2: (10.0, 12.0, 17.0, 23.0, 29.0), 4: (22.0, 23.0, 25.0, 29.0, 33.0),
                      6: (24.0, 26.0, 29.0, 31.0, 34.0)}            # %, Table 5.1 (code D.7)


@dataclass(frozen=True)
class PulleyCable:
    a: float = 0.15
    alpha_deg: float = 80.0
    r_sp: float = 0.007
    r_as: float = 0.05
    c: float = 0.20
    theta_min_deg: float = 90.0
    theta_max_deg: float = 125.0
    gamma_max_deg: float = 90.0
    samples: int = 200

    def theta(self) -> np.ndarray:
        return np.linspace(self.theta_min_deg, self.theta_max_deg, self.samples)

    def cable_and_lever(self) -> tuple[np.ndarray, np.ndarray]:
        """(b, r) in m over ``theta()`` (eq. 6.17-6.19)."""
        gamma = np.deg2rad(np.linspace(0.0, self.gamma_max_deg, self.samples))
        c_I = np.hypot(self.c, self.r_as)
        beta = np.arcsin(self.r_as / c_I)
        a_I = np.sqrt(self.a**2 + self.r_sp**2 - 2 * self.a * self.r_sp * np.cos(np.pi / 2 + gamma))
        beta_I = np.arcsin(self.r_sp / a_I * np.sin(np.pi / 2 + gamma))
        b = np.sqrt(a_I**2 + c_I**2 + 2 * a_I * c_I * np.cos(np.deg2rad(self.theta()) + beta + beta_I
                                                            - np.deg2rad(self.alpha_deg)))
        S = (a_I + c_I + b) / 2
        r = 2 * np.sqrt(S * (S - a_I) * (S - c_I) * (S - b)) / b
        return b, r

    def cable_variation(self) -> float:
        """Table 6.9's cable length variation (m)."""
        b, _ = self.cable_and_lever()
        return float(self.r_sp * np.deg2rad(self.gamma_max_deg) + b.max() - b.min())


def shadow_force(pressure_bar: int, samples: int) -> np.ndarray:
    """Shadow Robot muscle force (N) over the samples, contraction linear from the table's
    smallest to largest value (code D.7)."""
    k0 = np.array(SHADOW_CONTRACTION[pressure_bar])
    F0 = np.array(SHADOW_LOADS_KGF) * G
    return np.polyval(np.polyfit(k0, F0, 3), np.linspace(k0[0], k0[-1], samples))


def recovery(design: PulleyCable = PulleyCable(), pressure_bar: int = 2, body_mass: float = 70.0,
             body_size: float = 1.72) -> tuple[np.ndarray, np.ndarray]:
    """(theta1 deg, 100 C_m / M_dtg %) of the pulley-cable design with the Shadow muscle."""
    _, r = design.cable_and_lever()
    Cm = shadow_force(pressure_bar, design.samples) * r
    th = design.theta()
    return th, 100.0 * Cm / gravity_torque(th, body_mass, body_size)

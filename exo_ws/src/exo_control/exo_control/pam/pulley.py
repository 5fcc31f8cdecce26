"""Config. A: the pulley transmission of the PAM exoskeleton (seed 000 §2.2, eq. 2.1-2.4).

In the arm's elevation plane, with the shoulder joint centre SJC at the origin: the pulley P at
distance ``a`` from SJC, at angle ``alpha`` from the upward vertical towards the back; the
bracelet at ``l`` along the upper arm, the cable fixed at B on its upper surface (bracelet radius
``r_b``); the arm at flexion ``theta1`` from the downward vertical. Neglecting the pulley radius:

    beta = atan(r_b / l),   c = l / cos(beta)                                 (eq. 2.2)
    b = sqrt(a^2 + c^2 + 2 a c cos(theta1 + beta - alpha))                   (eq. 2.1)
    S = (a + b + c) / 2,    A = sqrt(S (S - a) (S - b) (S - c))               (eq. 2.4)
    r = 2 A / b                                                               (eq. 2.3)

``c`` = |SJC B|, ``b`` = |P B| the free cable, ``r`` the lever of the cable force about SJC (m).
The cable is inextensible, so the muscle shortens by the decrease of ``b``; with the contraction
``k_i`` (%) at the reference flexion ``theta_ref`` and nominal length ``L0`` (m):

    k(theta1) = k_i + 100 (b(theta_ref) - b(theta1)) / L0                    (%)

Decision: the seed calls ``k_i`` the "initial" contraction without saying where; it is taken at
the start of the working range, ``theta_ref = 90 deg`` (the reference of Config. B's initial
radius and Config. C's k_90), which reproduces the seed's optimum (``pressure``).

The support torque is ``M = F(p, k) r``. Eq. 2.3 is unsigned; ``signed_lever`` is the moment of a
unit cable force about SJC in the direction of increasing flexion (``= r`` while P is behind the
arm, ``theta1 + beta < pi + alpha``, and the cable lifts the arm only for ``theta1 > alpha - beta``;
below, e.g. 71.5 deg with the seed's optimum, it pushes the arm down).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..exo_model.params import finite


@dataclass(frozen=True)
class PulleyGeometry:
    """Config. A geometry: ``a`` (m), ``alpha`` (rad), ``l`` (m), ``r_b`` (m); seed 000 optimum
    a = 0.11 m, alpha = 85 deg; l = 0.25 m, r_b = 0.06 m for a 1.70 m subject (§2.2, §2.5.1)."""

    a: float = 0.11
    alpha: float = np.deg2rad(85.0)
    l: float = 0.25
    r_b: float = 0.06

    def __post_init__(self) -> None:
        finite("pulley_distance", self.a, 0.0, lo_open=True)
        finite("pulley_angle", self.alpha, -np.pi, np.pi)
        finite("bracelet_distance", self.l, 0.0, lo_open=True)
        finite("bracelet_radius", self.r_b, 0.0)

    @property
    def beta(self) -> float:
        """Angle between SJC-B and the arm axis, eq. 2.2 (rad)."""
        return float(np.arctan(self.r_b / self.l))

    @property
    def c(self) -> float:
        """|SJC B|, eq. 2.2 (m)."""
        return self.l / np.cos(self.beta)

    def cable_length(self, theta1):
        """b(theta1), eq. 2.1 (m)."""
        t = np.asarray(theta1, dtype=float)
        return np.sqrt(self.a**2 + self.c**2 + 2 * self.a * self.c * np.cos(t + self.beta - self.alpha))

    def lever(self, theta1):
        """r(theta1) = 2A/b, eq. 2.3-2.4 (m, >= 0)."""
        a, c = self.a, self.c
        b = self.cable_length(theta1)
        S = (a + b + c) / 2
        A = np.sqrt(np.clip(S * (S - a) * (S - b) * (S - c), 0.0, None))
        return 2 * A / b

    def points(self, theta1):
        """(P, B) in the plane: x = towards the elevation side, z = up, SJC at the origin (m)."""
        t = float(theta1)
        P = self.a * np.array([-np.sin(self.alpha), np.cos(self.alpha)])
        phi = t + self.beta                      # polar angle of B from the downward vertical
        B = self.c * np.array([np.sin(phi), -np.cos(phi)])
        return P, B

    def signed_lever(self, theta1) -> float:
        """Moment arm (m) of a unit cable force B -> P about SJC, positive = lifting."""
        P, B = self.points(theta1)
        u = (P - B) / np.linalg.norm(P - B)
        # (B x u) about the plane normal, counter-clockwise from x to z = increasing theta1
        return float(B[0] * u[1] - B[1] * u[0])

    def contraction(self, theta1, L0: float, k_i: float = 0.0, theta_ref: float = np.pi / 2):
        """k(theta1) in % (see module docstring)."""
        return k_i + 100.0 * (self.cable_length(theta_ref) - self.cable_length(theta1)) / L0

"""SEES data: Table 3.1 (geometry, masses), Table 3.2 (movements), the case studies.

Units as in seed 001 Ch. 3 and its code (Appendix A): **mm, kg, N, N mm, deg**.

* Geometry (Table 3.1, code ``PLOT_LS.m``): ``l1 = sqrt(75^2 + 95^2)`` (the code's dim1, dim2;
  Table 3.1 rounds it to 121 mm), r1 = 125, r2 = 75, r3 = 95, l4 = 307, l5 = 225, x1 = l1/2,
  x4 = l4/2, x5 = l5/2, a4 = 0.44 l4, a5 = 0.425 l5, l_h2 = 52, l_v2 = 61, l_h3 = 57, l_v3 = 54;
  link 4a / 5a offsets l_5a = 50, l_v5a = 10 (code only).
* Masses: human arm m1 = 2.1 kg, forearm m2 = 1.2 kg; links (code, 2700 kg/m^3 aluminium, Table
  3.1 rounds them): l1 = l1a = 0.0348, l2 = 0.0511, l2a = 0.0156, l3 = 0.0617, l4 = l4a = 0.0849,
  l5 = 0.0628, l5a = 0.0237; carbon fibre (1600 kg/m^3, code ``PLOT_TS.m``): 0.0206, 0.0304,
  0.00925, 0.0366, 0.0503, 0.0372, 0.0140.
* Movements (Table 3.2): initial positions theta_0 = (0, -38, 0, 0, 106, 90) deg (R1: the code's
  ``-atan(75/95)`` = -38.29 deg) and the ranges Delta theta of MOV 1-3, run linearly in 101
  samples (the code's ``0:Delta/100:Delta``).
* Case studies: 1 (Table 3.5, ZFL, SOLUTION 1, OPT. MOV 3), 2 (Table 3.8 = the code's
  ``xyopt``, NZFL d0 = 30 mm), 3 (Table 3.10 = the code's torsional ``xyopt``), and Table 3.3
  (ZFL, spring 4 at the combined CoM, SOLUTION 0).

**SPRING 4 attachment** (Appendix eq. 3.39, 3.49): SOLUTION 0 = the combined CoM ``n = (231.4,
69.6, 8.2)`` mm (code), SOLUTION 2 = the link-4 CoM ``(x4, 0, 0)``. SOLUTION 1 (a point on the
arm holder, the case studies) is "measured from RecurDyn" and its numbers are lost from the
code listing. Decision: ``ARM_HOLDER_POINT = (214.6, 69.6, 66.3)`` mm, the point that reproduces
Table 3.9's optimised movement (MOV 3: 99.33 / 97.53 / 99.77 %) with case study 2's springs;
the same point then reproduces the six other entries of Table 3.9 and Tables 3.4 and 3.7 (tests).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class SeesGeometry:
    """Table 3.1 geometry (mm) and the code's extra offsets."""

    dim1: float = 75.0
    dim2: float = 95.0
    r1: float = 125.0
    r2: float = 75.0
    r3: float = 95.0
    l4: float = 307.0
    l5: float = 225.0
    l5a: float = 50.0
    lv5a: float = 10.0
    lh2: float = 52.0
    lv2: float = 61.0
    lh3: float = 57.0
    lv3: float = 54.0
    a4_fraction: float = 0.44
    a5_fraction: float = 0.425

    @property
    def l1(self) -> float:
        return math.hypot(self.dim1, self.dim2)

    @property
    def x1(self) -> float:
        return self.l1 / 2

    @property
    def x4(self) -> float:
        return self.l4 / 2

    @property
    def x5(self) -> float:
        return self.l5 / 2

    @property
    def a4(self) -> float:
        return self.a4_fraction * self.l4

    @property
    def a5(self) -> float:
        return self.a5_fraction * self.l5

    @property
    def theta1_0(self) -> float:
        """Initial R1 position (rad): -atan(dim1/dim2) (code; Table 3.2: -38 deg)."""
        return -math.atan(self.dim1 / self.dim2)


@dataclass(frozen=True)
class SeesMasses:
    """Masses (kg): human upper arm ``m1``, forearm ``m2``; device links ``l1 .. l5a``."""

    m1: float = 2.1
    m2: float = 1.2
    l1: float = 3.48e-2
    l1a: float = 3.48e-2
    l2: float = 5.11e-2
    l2a: float = 1.56e-2
    l3: float = 6.17e-2
    l4: float = 8.49e-2
    l4a: float = 8.49e-2
    l5: float = 6.28e-2
    l5a: float = 2.37e-2

    def without_human(self) -> "SeesMasses":
        return SeesMasses(0.0, 0.0, self.l1, self.l1a, self.l2, self.l2a, self.l3, self.l4, self.l4a, self.l5, self.l5a)

    @property
    def device(self) -> float:
        """Total mass of the device links of one arm (kg)."""
        return self.l1 + self.l1a + self.l2 + self.l2a + self.l3 + self.l4 + self.l4a + self.l5 + self.l5a


ALUMINIUM = SeesMasses()
CARBON = SeesMasses(2.1, 1.2, 2.06e-2, 2.06e-2, 3.04e-2, 9.25e-3, 3.66e-2, 5.03e-2, 5.03e-2, 3.72e-2, 1.40e-2)

#: Table 3.2: Delta theta (deg) of R0..R5 for MOV 1-3 (initial positions in ``INITIAL_DEG``).
MOVEMENTS = {1: (-5.0, -10.0, -20.0, -40.0, -20.0, -10.0),
             2: (10.0, -10.0, -15.0, 35.0, -30.0, -25.0),
             3: (0.0, -15.0, -5.0, 15.0, -45.0, -100.0)}
INITIAL_DEG = (0.0, None, 0.0, 0.0, 106.0, 90.0)   # R1: SeesGeometry.theta1_0
STEPS = 100

COMBINED_COM_POINT = (231.4, 69.6, 8.2)   # SOLUTION 0 (code)
ARM_HOLDER_POINT = (214.6, 69.6, 66.3)    # SOLUTION 1: decision (module docstring)


def link4_com_point(geometry: SeesGeometry = SeesGeometry()) -> tuple:
    """SOLUTION 2: the link-4 CoM (x4, 0, 0) mm."""
    return (geometry.x4, 0.0, 0.0)


@dataclass(frozen=True)
class LinearSprings:
    """The 3-DoF balancer's springs: parametric points H2, H3, H4 (mm, GCS2 for MODEL 1) and
    stiffnesses k2, k3, k4 (N/mm): the 12 optimisation parameters, in the code's order."""

    H2: tuple
    k2: float
    H3: tuple
    k3: float
    H4: tuple
    k4: float

    @classmethod
    def from_vector(cls, x) -> "LinearSprings":
        x = [float(v) for v in x]
        return cls(tuple(x[0:3]), x[3], tuple(x[4:7]), x[7], tuple(x[8:11]), x[11])

    def vector(self) -> np.ndarray:
        return np.array([*self.H2, self.k2, *self.H3, self.k3, *self.H4, self.k4])


@dataclass(frozen=True)
class TorsionalSprings:
    """One torsional spring per joint R1..R5: k_t (N mm/rad) and preload theta_load (deg)."""

    k: tuple
    theta_load_deg: tuple


#: Table 3.5 (case study 1: ZFL, SOLUTION 1, optimised for MOV 3, aluminium).
CASE_STUDY_1 = LinearSprings((-63.710, 54.830, -7.400), 1.231, (141.700, -79.400, -68.000), 0.569,
                             (77.600, -12.500, 165.700), 0.178)
#: Table 3.8 at the precision of the code's ``xyopt`` (case study 2: NZFL d0 = 30 mm).
CASE_STUDY_2 = LinearSprings.from_vector([-19.3373, 65.3982, -158.8283, 0.8570, 145.4564, -69.0450, -10.2691,
                                          1.80519, 58.4413, -27.7204, 197.4187, 0.1630])
#: Table 3.3 (ZFL, SOLUTION 0) for MOV 1, 2, 3.
TABLE_3_3 = {1: LinearSprings((52.2, -35.3, -95.9), 0.347, (107.7, 43.8, 39.9), 0.220, (124.0, 1.8, 52.5), 0.566),
             2: LinearSprings((-152.9, 7.8, 68.7), 0.481, (114.5, -71.5, 31.7), 0.141, (120.8, 1.9, 170.0), 0.175),
             3: LinearSprings((18.7, 37.2, 38.9), 4.249, (124.9, -12.7, -115.2), 1.363, (118.0, 0.7, 198.6), 0.150)}
#: Table 3.10 at the code's precision (case study 3: torsional, carbon fibre, MOV 3). Decision:
#: Table 3.10 prints theta_5,load = 97 deg, the code's optimum is -96.935 deg (sign lost in print).
CASE_STUDY_3 = TorsionalSprings((3014.9761, 19999.9999, 1918.6339, 2350.8892, 811.0103),
                                (-63.1718, -0.0155, -1.2385, -179.9999, -96.9350))

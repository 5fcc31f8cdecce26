"""The spatial (drum) cam with compression springs (seed 002 Ch. 4, Appendix D.5).

The drum is keyed on the shoulder joint; a pin, pushed by four springs in parallel, runs in the
groove. With the groove inclined by the pressure angle ``theta`` (called alpha in the code) and
the friction angle ``phi = atan(f)``, the wedge gives the torques (eq. 4.27-4.30)

    M_release = d_m/2 F tan(theta - phi)     (springs releasing: the arm rising, eq. 4.28)
    M_storage = d_m/2 F tan(theta + phi)     (springs loaded: the arm lowering; the thesis's
                                              "static torque compensation", eq. 4.30)

each reduced by the linear-guide friction ``F tan(.) f_guide`` (code). Laws of the thesis's
design over the arm elevation ``theta1`` in [0, 120] deg (code, Table 4.2):

* pressure angle linear from ``phi`` to 35 deg (Fig. 4.2, "constant ratio between pressure angle
  and advance angle"); ``d_m = 0.10 m``; ``f = 0.05`` (lubricated steel); ``f_guide = 0.005``;
* springs: k_e = 4 x 18.01 N/mm (eq. 4.26), deflection linear from 19.05 - 10.01 = 9.04 mm to
  3.2 mm (Lee LC 059F 03), ``F = k_e y``;
* riser law (eq. 4.22 as coded): ``y_i = d_m/2 dtheta1 / cos(theta_i) x 1000 x 32`` mm minus its
  minimum, fitted by a 7th-degree polynomial in theta1 (rad) (eq. 4.23): Table 4.1.

Decision (docs/models/cam.md): the thesis's wedge torques are kept as its design law although
they do not balance energetically with the springs: over 0-120 deg they deliver about 11 J of
work against 2.6 J released by the springs (a follower advance of d_m/2 tan(theta) per radian,
25 mm/rad at theta = 27 deg, against the 5.8 mm of spring travel); ``energy_balance`` reports
both. Outside [0, 120] deg the end values are held (``clamped``).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .arm_gravity import gravity_torque


@dataclass(frozen=True)
class CamDesign:
    """The thesis's cam (module docstring); angles deg, lengths m / mm as noted."""

    theta1_max_deg: float = 120.0
    pressure_angle_max_deg: float = 35.0
    friction: float = 0.05
    guide_friction: float = 0.005
    mean_diameter: float = 0.10          # m
    spring_rate: float = 18.01           # N/mm, one spring
    springs_parallel: int = 4
    deflection_start_mm: float = 19.05 - 10.01
    deflection_end_mm: float = 3.2
    samples: int = 120

    @property
    def phi_deg(self) -> float:
        return float(np.rad2deg(np.arctan(self.friction)))

    @property
    def k_e(self) -> float:
        """Equivalent stiffness (N/mm), eq. 4.26."""
        return self.springs_parallel * self.spring_rate

    def clamp(self, theta1_deg):
        t = np.asarray(theta1_deg, dtype=float)
        return np.clip(t, 0.0, self.theta1_max_deg), bool(np.any((t < 0.0) | (t > self.theta1_max_deg)))

    def pressure_angle_deg(self, theta1_deg):
        t, _ = self.clamp(theta1_deg)
        return self.phi_deg + (self.pressure_angle_max_deg - self.phi_deg) * t / self.theta1_max_deg

    def spring_force(self, theta1_deg):
        """F = k_e y (N), deflection linear over the range."""
        t, _ = self.clamp(theta1_deg)
        y = self.deflection_start_mm + (self.deflection_end_mm - self.deflection_start_mm) * t / self.theta1_max_deg
        return self.k_e * y

    def torque(self, theta1_deg, phase: str = "storage"):
        """Cam torque (N m) lifting the arm: ``storage`` (eq. 4.30, default), ``release``
        (eq. 4.28) or ``frictionless`` (d_m/2 F tan(theta))."""
        a = np.deg2rad(self.pressure_angle_deg(theta1_deg))
        phi = np.deg2rad(self.phi_deg)
        shift = {"storage": phi, "release": -phi, "frictionless": 0.0}[phase]
        guide = 0.0 if phase == "frictionless" else self.guide_friction
        return self.spring_force(theta1_deg) * np.tan(a + shift) * (1.0 - guide) * self.mean_diameter / 2

    def grid(self) -> np.ndarray:
        """The code's elevation samples: linspace(0, 120, 120) deg."""
        return np.linspace(0.0, self.theta1_max_deg, self.samples)

    def riser(self) -> np.ndarray:
        """Follower rise y(theta1) (mm) of the code (module docstring), at ``grid()``."""
        a = np.deg2rad(np.linspace(self.phi_deg, self.pressure_angle_max_deg, self.samples))
        step = np.deg2rad(self.theta1_max_deg / self.samples)
        y = (self.mean_diameter * step / 2) / np.cos(a) * 1000.0 * 32.0
        return y - y.min()

    def riser_polynomial(self) -> np.ndarray:
        """Coefficients C7..C0 of eq. 4.23 (theta1 in rad, y in mm): Table 4.1."""
        return np.polyfit(np.deg2rad(self.grid()), self.riser(), 7)

    def energy_balance(self) -> tuple[float, float]:
        """(work of M_release over the range, energy released by the springs), J."""
        t = self.grid()
        work = float(np.trapezoid(self.torque(t, "release"), np.deg2rad(t)))
        y0, y1 = self.deflection_start_mm * 1e-3, self.deflection_end_mm * 1e-3
        return work, 0.5 * self.k_e * 1e3 * (y0**2 - y1**2)

    def recovery(self, theta1_deg, body_mass: float = 70.0, body_size: float = 1.72, margin_nm: float = 3.0):
        """M_storage / M_dtg (%) against the thesis's load (``arm_gravity``, with the cam
        script's +3 N m)."""
        return 100.0 * self.torque(theta1_deg) / gravity_torque(theta1_deg, body_mass, body_size, margin_nm=margin_nm)

"""Simulated 3-DoF W-EXOS joint dynamics (seed 001 §4.4.2: coupled joints with inertia, friction).

Joint-space model (decoupled diagonal inertia; the seed gives no inertia values, so they are
parameters with documented defaults):
    I qddot = tau_cmd + tau_human - tau_fric(qdot) + tau_stop(q, qdot)
tau_fric has the form of seed 001 eq. 4.8 (slope per deg/s below / above a speed threshold);
the defaults are the simulated device's own "identified" friction, much lower than the
seed's values for the real device (0.7 N m/(deg/s) on J1 would need ~77 N m at 110 deg/s,
more than the 6.38 N m the motors deliver). Mechanical stoppers beyond the device ranges:
spring-damper `stop_stiffness` (N m/rad), `stop_damping` (N m s/rad).
Integration: semi-implicit Euler, the viscous terms implicit (stable for any dt).
Motor angles q_m = inv(k_m) q (transmission, eq. 4.1 corrected). Units SI (rad, N m, kg m^2).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from exo_control.errors import WexosParameterError
from exo_control.wexos.control import FrictionCompensation
from exo_control.wexos.kinematics import DeviceRanges
from exo_control.wexos.transmission import Transmission

SIM_FRICTION = FrictionCompensation(k_f1=(0.004, 0.001, 0.001), k_f2=(0.004, 0.001, 0.001),
                                    v_ft_deg_s=(0.7, 11.0, 11.0))


@dataclass(frozen=True)
class DeviceParams:
    inertia: tuple = (0.012, 0.004, 0.002)   # kg m^2 about J1..J3 (incl. the handle and hand)
    friction: FrictionCompensation = SIM_FRICTION
    ranges: DeviceRanges = field(default_factory=DeviceRanges)
    stop_stiffness: float = 30.0
    stop_damping: float = 0.5
    substeps: int = 4


class WexosDevice:
    """State q, qdot (rad, rad/s) of the three joints; `step` integrates dt seconds."""

    def __init__(self, params: DeviceParams | None = None, transmission: Transmission | None = None,
                 q0=(0.0, 0.0, 0.0)):
        self.p = params or DeviceParams()
        self.tr = transmission or Transmission()
        self.q = np.asarray(q0, float).copy()
        self.qd = np.zeros(3)
        self._inertia = np.asarray(self.p.inertia, float)
        if np.any(self._inertia <= 0) or self.p.substeps < 1:
            raise WexosParameterError("device.inertia/substeps", "inertia must be > 0 and substeps >= 1")

    @property
    def motor_position(self) -> np.ndarray:
        return self.tr.motor_from_joint_angles(self.q)

    def _viscous(self) -> np.ndarray:
        """Equivalent viscous coefficient (N m s/rad) of the eq.-4.8-shaped friction law."""
        v = np.abs(np.degrees(self.qd))
        f = self.p.friction
        k = np.where(v <= np.asarray(f.v_ft_deg_s), f.k_f1, f.k_f2)
        return np.degrees(np.asarray(k, float))

    def step(self, tau_cmd, tau_human, dt: float):
        tau = np.asarray(tau_cmd, float) + np.asarray(tau_human, float)
        h = dt / self.p.substeps
        lo, hi = self.p.ranges.lower, self.p.ranges.upper
        for _ in range(self.p.substeps):
            c = self._viscous()
            over = np.where(self.q > hi, self.q - hi, np.where(self.q < lo, self.q - lo, 0.0))
            stop = -self.p.stop_stiffness * over
            c = c + np.where(over != 0.0, self.p.stop_damping, 0.0)
            self.qd = (self.qd + h * (tau + stop) / self._inertia) / (1.0 + h * c / self._inertia)
            self.q = self.q + h * self.qd

"""W-EXOS gearboxes and differential cable transmission (seed 001 §4.4.2.1, eq. 4.1-4.5).

k_g = diag(k1, k2, k3) (eq. 4.2), k_r = diag(tau1, tau2, tau2) (eq. 4.3),
k_t = [[1, 0, 0], [0, 1, 1], [0, tau3, -tau3]] (eq. 4.4), k_m = inv(k_g k_r k_t) (eq. 4.1).

Direction (a seed misprint, docs/models/wexos.md): eq. 4.5 prints q_m = k_m q, but k_m has entries
1 / (k1 tau1), so it maps MOTOR angles to JOINT angles: q = k_m q_m, q_m = inv(k_m) q.
Torques follow from power balance tau_j . qdot = tau_m . qdot_m (lossless):
tau_m = k_m^T tau_j, tau_j = inv(k_m)^T tau_m. Currents i = tau_m / K_I (K_I torque
constants, N m/A, parameters: the seed does not print them; defaults are placeholders).

Continuous torque capacity (seed 001 §4.4.2.2): motor 1 53 mN m, motors 2-3 32 mN m each,
giving 0.053*14*8.6 = 6.38 N m on J1 and 2*0.032*6.6*5.3 = 2.24 N m on J2 and J3.
Angles in rad, torques in N m.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from exo_control.errors import WexosParameterError


@dataclass(frozen=True)
class Transmission:
    k1: float = 14.0      # motor-1 gearbox 32/3R 14:1
    k2: float = 6.6       # motor-2 gearbox 22GPT 6.6:1
    k3: float = 6.6       # motor-3 gearbox 22GPT 6.6:1
    tau1: float = 8.6     # motor 1 -> J1 outer ring
    tau2: float = 5.3     # first stage of the differential (motors -> capstans r_c1)
    tau3: float = 1.0     # second stage (capstans r_c2 -> J3 pulley)
    motor_max_torque: tuple = (0.053, 0.032, 0.032)  # N m continuous (§4.4.2.2)
    torque_constant: tuple = (0.0335, 0.0206, 0.0206)  # N m/A, PLACEHOLDER (not in the seed)

    def __post_init__(self):
        for name in ("k1", "k2", "k3", "tau1", "tau2", "tau3"):
            v = getattr(self, name)
            if not np.isfinite(v) or v <= 0:
                raise WexosParameterError(name, f"must be a positive ratio, got {v}")
        for name in ("motor_max_torque", "torque_constant"):
            v = np.asarray(getattr(self, name), float)
            if v.shape != (3,) or np.any(~np.isfinite(v)) or np.any(v <= 0):
                raise WexosParameterError(name, f"need 3 positive values, got {v.tolist()}")

    # matrices of eq. 4.2-4.4 and 4.1
    @property
    def k_g(self) -> np.ndarray:
        return np.diag([self.k1, self.k2, self.k3])

    @property
    def k_r(self) -> np.ndarray:
        return np.diag([self.tau1, self.tau2, self.tau2])

    @property
    def k_t(self) -> np.ndarray:
        return np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 1.0], [0.0, self.tau3, -self.tau3]])

    @property
    def k_m(self) -> np.ndarray:
        """inv(k_g k_r k_t): motor angles -> joint angles (eq. 4.1, corrected direction)."""
        return np.linalg.inv(self.k_g @ self.k_r @ self.k_t)

    @property
    def k_m_inv(self) -> np.ndarray:
        """k_g k_r k_t: joint angles -> motor angles."""
        return self.k_g @ self.k_r @ self.k_t

    # maps
    def joint_from_motor_angles(self, q_m) -> np.ndarray:
        return self.k_m @ np.asarray(q_m, float)

    def motor_from_joint_angles(self, q) -> np.ndarray:
        return self.k_m_inv @ np.asarray(q, float)

    def motor_from_joint_torques(self, tau_j) -> np.ndarray:
        """tau_m = k_m^T tau_j (N m at the motor shafts)."""
        return self.k_m.T @ np.asarray(tau_j, float)

    def joint_from_motor_torques(self, tau_m) -> np.ndarray:
        """tau_j = inv(k_m)^T tau_m."""
        return self.k_m_inv.T @ np.asarray(tau_m, float)

    def currents_from_motor_torques(self, tau_m) -> np.ndarray:
        """i = tau_m / K_I (A)."""
        return np.asarray(tau_m, float) / np.asarray(self.torque_constant, float)

    def motor_torques_from_currents(self, current) -> np.ndarray:
        return np.asarray(current, float) * np.asarray(self.torque_constant, float)

    def joint_torque_capacity(self) -> np.ndarray:
        """Max |tau_j,i| per joint with every motor within its continuous torque (N m).

        max over |tau_m,k| <= T_k of e_i . inv(k_m)^T tau_m = sum_k |inv(k_m)^T[i, k]| T_k.
        """
        a = np.abs(self.k_m_inv.T)
        return a @ np.asarray(self.motor_max_torque, float)

    def motor_utilisation(self, tau_j) -> float:
        """max_k |tau_m,k| / T_k for joint torques tau_j (1.0 = at the continuous limit)."""
        tm = self.motor_from_joint_torques(tau_j)
        return float(np.max(np.abs(tm) / np.asarray(self.motor_max_torque, float)))

"""W-EXOS three-layer assistive control and position control (seed 001 §4.5.2.4, §4.5.1).

Low layer: ripple look-up table tau_r(q) and friction compensation (eq. 4.8)
    tau_f,i = K_f1,i qdot_i if |qdot_i| <= V_ft,i else K_f2,i qdot_i,
    K_f1 = [0.3, 0.01, 0.01], K_f2 = [0.7, 0.01, 0.01] N m/(deg/s), V_ft = [0.7, 11, 11] deg/s
    (units missing in the seed: deg/s and N m per deg/s, a decision: docs/models/wexos.md).
Middle layer (eq. 4.9): tau_ML = g(q) + tau_f(qdot) + tau_r(q). The seed gives no values for
    g or the ripple table: both default to zero (parameters).
High layer (eq. 4.10): tau_A,J1 = 0.016 N m/deg * e_J1, tau_A,J2 = 0.010 N m/unit * e_J2,
    each saturated at +-2 N m; J3 gets none. Total (eq. 4.11): tau = tau_ML + tau_A.
Position mode (eq. 4.6): u = Kp e + Kv edot per motor, Kp = [100, 50, 50], Kv = [1, 0.5, 0.5].
    The seed gives no units; decision: e in motor-shaft rad and u in mN m at the motor shaft
    (`position_gain_scale` = 1e-3 converts to N m), mapped to joints by the transmission.
Every command then passes `safety.apply_safety`.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from exo_control.errors import WexosParameterError
from exo_control.wexos.safety import FAULT_BAD_INPUT, FAULT_STALE, SafetyLimits, apply_safety, is_stale
from exo_control.wexos.transmission import Transmission

MODE_OFF, MODE_TRANSPARENT, MODE_ASSIST, MODE_POSITION = 0, 1, 2, 3  # = exo_msgs/WexosCommand
MODE_NAMES = {"off": MODE_OFF, "transparent": MODE_TRANSPARENT, "assist": MODE_ASSIST,
              "position": MODE_POSITION}


def _three(x, name):
    a = np.asarray(x, float).reshape(-1)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise WexosParameterError(name, f"need 3 finite values, got {np.asarray(x).tolist()}")
    return a


@dataclass(frozen=True)
class FrictionCompensation:
    """Eq. 4.8; qdot in rad/s in, N m out (gains per deg/s)."""

    k_f1: tuple = (0.3, 0.01, 0.01)
    k_f2: tuple = (0.7, 0.01, 0.01)
    v_ft_deg_s: tuple = (0.7, 11.0, 11.0)

    def __post_init__(self):
        for n in ("k_f1", "k_f2", "v_ft_deg_s"):
            _three(getattr(self, n), n)

    def torque(self, qd) -> np.ndarray:
        v = np.degrees(_three(qd, "joint_velocity"))
        k = np.where(np.abs(v) <= np.asarray(self.v_ft_deg_s), self.k_f1, self.k_f2)
        return np.asarray(k, float) * v


@dataclass(frozen=True)
class RippleTable:
    """tau_r,i(q_i): linear interpolation in a per-joint table (deg -> N m); empty = zero."""

    positions_deg: tuple = ((), (), ())
    torques: tuple = ((), (), ())

    def __post_init__(self):
        if len(self.positions_deg) != 3 or len(self.torques) != 3:
            raise WexosParameterError("ripple_table", "need one (positions, torques) pair per joint")
        for i, (p, t) in enumerate(zip(self.positions_deg, self.torques)):
            p, t = np.asarray(p, float), np.asarray(t, float)
            if p.shape != t.shape:
                raise WexosParameterError(f"ripple_table.J{i + 1}", "positions and torques differ in length")
            if p.size > 1 and np.any(np.diff(p) <= 0):
                raise WexosParameterError(f"ripple_table.J{i + 1}", "positions must increase")

    def torque(self, q) -> np.ndarray:
        qd = np.degrees(_three(q, "joint_position"))
        out = np.zeros(3)
        for i in range(3):
            p = np.asarray(self.positions_deg[i], float)
            if p.size:
                out[i] = np.interp(qd[i], p, np.asarray(self.torques[i], float))
        return out


@dataclass(frozen=True)
class GravityModel:
    """g_i(q) = a_i sin(q_i) + b_i cos(q_i) (N m). Seed values absent: zero by default."""

    sin_coeff: tuple = (0.0, 0.0, 0.0)
    cos_coeff: tuple = (0.0, 0.0, 0.0)

    def torque(self, q) -> np.ndarray:
        q = _three(q, "joint_position")
        return np.asarray(self.sin_coeff) * np.sin(q) + np.asarray(self.cos_coeff) * np.cos(q)


@dataclass(frozen=True)
class AssistanceGains:
    """Eq. 4.10 gains and output saturation."""

    kp_j1_nm_per_deg: float = 0.016
    kp_j2_nm_per_unit: float = 0.010
    saturation_nm: float = 2.0

    def __post_init__(self):
        if not (np.isfinite(self.saturation_nm) and self.saturation_nm >= 0):
            raise WexosParameterError("saturation_nm", f"must be >= 0, got {self.saturation_nm}")


def assistive_torque(e_j1_deg: float, e_j2: float, gains: AssistanceGains) -> np.ndarray:
    """[tau_A,J1, tau_A,J2, 0] (N m), eq. 4.10 saturated at +-gains.saturation_nm."""
    if not (np.isfinite(e_j1_deg) and np.isfinite(e_j2)):
        raise WexosParameterError("e_j1/e_j2", f"non-finite game error ({e_j1_deg}, {e_j2})")
    s = gains.saturation_nm
    return np.array([np.clip(gains.kp_j1_nm_per_deg * e_j1_deg, -s, s),
                     np.clip(gains.kp_j2_nm_per_unit * e_j2, -s, s), 0.0])


@dataclass(frozen=True)
class PositionGains:
    """Eq. 4.6 per motor; u in mN m per motor rad (see module docstring)."""

    kp: tuple = (100.0, 50.0, 50.0)
    kv: tuple = (1.0, 0.5, 0.5)
    position_gain_scale: float = 1e-3  # mN m -> N m


@dataclass
class ControlOutput:
    joint_torque: np.ndarray
    assistive_torque: np.ndarray
    motor_torque: np.ndarray
    motor_current: np.ndarray
    faults: list


@dataclass
class WexosController:
    """Composes the layers, the position loop and the safety layer. No ROS."""

    transmission: Transmission = field(default_factory=Transmission)
    friction: FrictionCompensation = field(default_factory=FrictionCompensation)
    ripple: RippleTable = field(default_factory=RippleTable)
    gravity: GravityModel = field(default_factory=GravityModel)
    gains: AssistanceGains = field(default_factory=AssistanceGains)
    position_gains: PositionGains = field(default_factory=PositionGains)
    limits: SafetyLimits = field(default_factory=SafetyLimits)

    def middle_layer(self, q, qd) -> np.ndarray:
        """tau_ML = g(q) + tau_f(qdot) + tau_r(q) (eq. 4.9), N m."""
        return self.gravity.torque(q) + self.friction.torque(qd) + self.ripple.torque(q)

    def position_torque(self, q, qd, q_des, qd_des=None) -> np.ndarray:
        """Joint torque of the motor-space PD of eq. 4.6 (N m)."""
        tr = self.transmission
        qd_des = np.zeros(3) if qd_des is None else _three(qd_des, "velocity_reference")
        e_m = tr.motor_from_joint_angles(_three(q_des, "position_reference") - _three(q, "joint_position"))
        ed_m = tr.motor_from_joint_angles(qd_des - _three(qd, "joint_velocity"))
        pg = self.position_gains
        u_m = pg.position_gain_scale * (np.asarray(pg.kp) * e_m + np.asarray(pg.kv) * ed_m)
        return tr.joint_from_motor_torques(u_m)

    def command(self, mode: int, q, qd, e_j1_deg: float = 0.0, e_j2: float = 0.0,
                state_age_s: float | None = 0.0, q_des=None, qd_des=None) -> ControlOutput:
        """One control step: requested torque of `mode`, then the safety layer."""
        zeros = np.zeros(3)
        if is_stale(state_age_s, self.limits):
            return self._output(zeros, zeros, [FAULT_STALE])
        try:
            q = _three(q, "joint_position")
            qd = _three(qd, "joint_velocity")
            tau_a = zeros
            if mode == MODE_OFF:
                tau = zeros
            elif mode == MODE_TRANSPARENT:
                tau = self.middle_layer(q, qd)
            elif mode == MODE_ASSIST:
                tau_a = assistive_torque(e_j1_deg, e_j2, self.gains)
                tau = self.middle_layer(q, qd) + tau_a
            elif mode == MODE_POSITION:
                if q_des is None:
                    raise WexosParameterError("position_reference", "position mode needs a reference")
                tau = self.position_torque(q, qd, q_des, qd_des)
            else:
                raise WexosParameterError("mode", f"unknown mode {mode}")
        except WexosParameterError as exc:
            return self._output(zeros, zeros, [f"{FAULT_BAD_INPUT}: {exc}"])
        safe, faults = apply_safety(tau, q, self.limits, self.transmission)
        return self._output(safe, tau_a, faults)

    def _output(self, tau, tau_a, faults) -> ControlOutput:
        tm = self.transmission.motor_from_joint_torques(tau)
        return ControlOutput(np.asarray(tau, float), np.asarray(tau_a, float), tm,
                             self.transmission.currents_from_motor_torques(tm), list(faults))

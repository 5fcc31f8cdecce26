"""Safety layer applied to every W-EXOS torque command (seed 001 §4.4.2.2, §4.4.1).

In order: non-finite input -> zero torque; joint at (or within `range_margin_deg` of) a
range limit -> the torque component pushing further out is removed; per-joint clip to the
continuous joint torque limits 6.38 / 2.24 / 2.24 N m; the J2/J3 pair is scaled down
together (direction kept) if motor 2 or 3 would exceed its continuous torque, since the
differential shares them. Each action is reported as a fault string.
Angles in rad, torques in N m, times in s.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from exo_control.errors import WexosParameterError
from exo_control.wexos.kinematics import DeviceRanges
from exo_control.wexos.transmission import Transmission

JOINT_TORQUE_LIMIT = (6.38, 2.24, 2.24)  # N m, seed 001 §4.4.2.2

FAULT_STALE = "stale_joint_state"
FAULT_BAD_INPUT = "bad_input"


@dataclass(frozen=True)
class SafetyLimits:
    joint_torque_limit: tuple = JOINT_TORQUE_LIMIT
    ranges: DeviceRanges = field(default_factory=DeviceRanges)
    range_margin_deg: float = 1.0
    stale_timeout_s: float = 0.1

    def __post_init__(self):
        lim = np.asarray(self.joint_torque_limit, float)
        if lim.shape != (3,) or np.any(~np.isfinite(lim)) or np.any(lim <= 0):
            raise WexosParameterError("joint_torque_limit", f"need 3 positive values, got {lim.tolist()}")
        if not (np.isfinite(self.range_margin_deg) and self.range_margin_deg >= 0):
            raise WexosParameterError("range_margin_deg", f"must be >= 0, got {self.range_margin_deg}")
        if not (np.isfinite(self.stale_timeout_s) and self.stale_timeout_s > 0):
            raise WexosParameterError("stale_timeout_s", f"must be > 0, got {self.stale_timeout_s}")


def apply_safety(tau, q, limits: SafetyLimits, transmission: Transmission | None = None):
    """Return (safe joint torque (3,), faults list[str]) for the request `tau` at joints `q`."""
    tau = np.asarray(tau, float).reshape(-1).copy()
    q = np.asarray(q, float).reshape(-1)
    if tau.shape != (3,) or q.shape != (3,) or not (np.all(np.isfinite(tau)) and np.all(np.isfinite(q))):
        return np.zeros(3), [FAULT_BAD_INPUT]
    faults = []
    margin = np.radians(limits.range_margin_deg)
    lo = limits.ranges.lower + margin
    hi = limits.ranges.upper - margin
    for i in range(3):
        if q[i] >= hi[i]:
            faults.append(f"J{i + 1}_upper_limit")
            if tau[i] > 0:
                tau[i] = 0.0
        elif q[i] <= lo[i]:
            faults.append(f"J{i + 1}_lower_limit")
            if tau[i] < 0:
                tau[i] = 0.0
    lim = np.asarray(limits.joint_torque_limit, float)
    for i in range(3):
        if abs(tau[i]) > lim[i]:
            tau[i] = np.sign(tau[i]) * lim[i]
            faults.append(f"J{i + 1}_torque_limited")
    if transmission is not None:
        tm = transmission.motor_from_joint_torques(tau)
        util = np.max(np.abs(tm[1:]) / np.asarray(transmission.motor_max_torque[1:], float))
        if util > 1.0 + 1e-9:
            tau[1:] /= util
            faults.append("motor23_torque_limited")
    return tau, faults


def is_stale(age_s: float | None, limits: SafetyLimits) -> bool:
    """True when no joint state has been received (None) or it is older than the timeout."""
    return age_s is None or not np.isfinite(age_s) or age_s > limits.stale_timeout_s

"""Default PAEXO support model, used when no per-subject force table is given (seed 003 §II-E).

Seed 003 §II-E only states the shape: the support "compensates the arm weight", varies with the
arm elevation beta, is maximum at beta ~ 90 deg (upper arm horizontal) and zero with the arm
lowered, and its level is tuned step-less by the lever arm of the passive actuator. The model
chosen here is the static gravity torque of the arm about the shoulder, scaled by the level:

    tau_s(beta) = k * m_arm * g * d_arm * sin(beta)                 (N m, beta in rad)
    F_arm(beta) = tau_s(beta) / r_b                                  (N, at the bracelet)
    F_hip(beta) = F_arm(beta)                                        (N, this arm's hip share)

* ``k`` support level (dimensionless, 1 = nominal: full static compensation of the default arm);
* ``m_arm = 3.64 kg``: whole arm (upper arm + forearm + hand), Winter's 0.050 x body mass with
  the seed-003 subjects' mean mass 72.7 kg;
* ``d_arm = 0.27 m``: shoulder to whole-arm CoM, Winter's 0.530 x shoulder-wrist length
  (0.274 + 0.227 m in humanSubject02);
* ``g = 9.81 m/s^2``; ``r_b``: distance of the bracelet from the shoulder joint along the upper
  arm (m, from the bracelet point, see ``forces``).

So tau_s(0) = 0, the maximum k * 9.64 N m is at exactly 90 deg and tau_s(pi) = 0; with r_b =
0.18 m the nominal bracelet force peaks at 53.6 N. The hip share equal to the arm force is what
a weightless device in force balance transfers (see ``forces``). Never clamped (defined on the
whole [0, pi] range).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import ControlModelError
from .support_table import SupportLookup

GRAVITY = 9.81
DEFAULT_ARM_MASS = 0.050 * 72.7
DEFAULT_ARM_COM_DISTANCE = 0.27


@dataclass(frozen=True)
class DefaultSupportModel:
    """tau_s = k m_arm g d_arm sin(beta); force at a bracelet ``lever`` m from the shoulder."""

    lever: float
    arm_mass: float = DEFAULT_ARM_MASS
    arm_com_distance: float = DEFAULT_ARM_COM_DISTANCE

    def __post_init__(self) -> None:
        for name in ("lever", "arm_mass", "arm_com_distance"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0.0):
                raise ControlModelError(f"DefaultSupportModel.{name} must be finite and > 0, got {v}")

    def torque(self, beta: float) -> float:
        """Nominal (k = 1) support torque about the shoulder, N m, at elevation ``beta`` rad."""
        return self.arm_mass * GRAVITY * self.arm_com_distance * math.sin(beta)

    def lookup(self, beta: float) -> SupportLookup:
        """Nominal bracelet force and hip share (N) at ``beta`` rad (same interface as ForceTable)."""
        if not math.isfinite(beta):
            raise ControlModelError(f"support look-up at non-finite beta {beta}")
        f = max(self.torque(beta), 0.0) / self.lever
        return SupportLookup(f, f, False)

"""The cam exoskeleton as an ``ExoModel`` (registry name ``cam``; seed 002 Ch. 4).

Per arm, in the arm's elevation plane (``exo_model.arm``, ``theta1`` = the elevation beta): the
cam on the shoulder joint lifts the arm with the torque ``M(theta1)`` (``cam_law``: the thesis's
"static torque compensation" by default); its prismatic joint follows the shoulder rhythm, so the
torque acts about the glenohumeral centre. On the human it is a force ``M / l_cuff`` along the
lifting direction ``n`` at the arm support, ``l_cuff`` along the upper arm. The frame ("belt and
shoulder support", Table 4.5) is strapped to the anchors (pelvic belt and T8 by default, half
each: the thesis places the weight "between the waist and shoulders"); they take the reactions
that balance the device and its weight (9 kg, Table 4.5, for both arms).

Decisions (docs/models/cam.md): the thesis's cam covers 0-120 deg; beyond, the end torque is
held (``clamped``); the cuff distance is seed 002's cable-connection distance c = 20 cm.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..exo_model.arm import UPPER_ARM, arm_frame
from ..exo_model.strapped import StrappedArmModel, check_strapped_frame
from ..exo_model.params import choice, finite
from .cam_law import CamDesign
from .rhythm import cgh_position


@dataclass(frozen=True)
class CamParams:
    """Cam settings (m, deg, N/mm, kg, N^2, (N m)^2); defaults: the thesis's design (Table 4.2)."""

    phase: str = "storage"
    pressure_angle_max_deg: float = 35.0
    friction: float = 0.05
    mean_diameter: float = 0.10
    spring_rate: float = 18.01
    springs_parallel: int = 4
    deflection_start_mm: float = 19.05 - 10.01
    deflection_end_mm: float = 3.2
    range_max_deg: float = 120.0
    cuff_distance: float = 0.20
    sides: tuple = ("right", "left")
    anchor_links: tuple = ("Pelvis", "T8")
    anchor_points: tuple = ((-0.09, 0.0, 0.06), (-0.09, 0.0, 0.06))
    anchor_shares: tuple = (0.5, 0.5)
    device_mass: float = 9.0
    com_link: str = "T8"
    com_point: tuple = (-0.12, 0.0, 0.06)
    force_variance: float = 4.0
    moment_variance: float = 1.0

    def __post_init__(self) -> None:
        choice("phase", self.phase, ("storage", "release", "frictionless"))
        finite("pressure_angle_max_deg", self.pressure_angle_max_deg, 0.0, 80.0)
        finite("friction", self.friction, 0.0, 1.0)
        finite("mean_diameter", self.mean_diameter, 0.0, lo_open=True)
        finite("spring_rate", self.spring_rate, 0.0)
        finite("springs_parallel", self.springs_parallel, 0.0)
        finite("deflection_start_mm", self.deflection_start_mm, 0.0)
        finite("deflection_end_mm", self.deflection_end_mm, 0.0)
        finite("range_max_deg", self.range_max_deg, 0.0, 180.0, lo_open=True)
        finite("cuff_distance", self.cuff_distance, 0.0, lo_open=True)
        finite("device_mass", self.device_mass, 0.0)
        finite("force_variance", self.force_variance, 0.0)
        finite("moment_variance", self.moment_variance, 0.0)
        check_strapped_frame(self)

    def design(self) -> CamDesign:
        return CamDesign(self.range_max_deg, self.pressure_angle_max_deg, self.friction, mean_diameter=self.mean_diameter,
                         spring_rate=self.spring_rate, springs_parallel=int(self.springs_parallel),
                         deflection_start_mm=self.deflection_start_mm, deflection_end_mm=self.deflection_end_mm)


class CamModel(StrappedArmModel):
    """Cam support on the upper arms, reactions on the anchors (module docstring)."""

    name = "cam"
    Params = CamParams

    def _loads(self, kin):
        P = self.params
        limb, channels, clamped = [], {}, False
        for side in P.sides:
            arm = arm_frame(kin, side)
            deg = float(np.rad2deg(arm.beta))
            _, c = self.design.clamp(deg)
            clamped |= c
            M = float(self.design.torque(deg, P.phase))
            point = arm.gh + P.cuff_distance * arm.d
            limb.append((UPPER_ARM[side], arm.to_link(point), (M / P.cuff_distance) * arm.n, np.zeros(3)))
            x, y = cgh_position(deg)
            channels.update({f"theta1_{side}": arm.beta, f"torque_{side}": M,
                             f"spring_force_{side}": float(self.design.spring_force(deg)),
                             f"cgh_rise_{side}": float(y - cgh_position(0.0)[1])})
        com = kin.point_world(P.com_link, P.com_point)
        return self._balanced(kin, limb, self.anchors, P.device_mass, com, P.force_variance, P.moment_variance,
                              channels, clamped)

"""The PAM exoskeleton as an ``ExoModel`` (registry name ``pam``; seed 000 Config. A).

Per arm, in the arm's elevation plane (``exo_model.arm``; ``theta1`` = the elevation ``beta``):
the cable from the pulley P pulls the bracelet at B with the muscle tension
``T = F(p, k(theta1))`` (eq. 1.9 with ``k`` from eq. 2.1-2.2, ``pam.pulley``), so the upper arm
receives the force ``T (P - B)/|P - B|`` at B (its moment about the shoulder is ``T r``, eq. 2.3;
its component along the arm is carried by the shoulder joint). The back frame (muscles, pulleys)
is strapped to the anchors (seed 000 §4.1: pelvic belt and thoracic ring of a harness), which
receive the reactions that keep the device, with its weight, in equilibrium (``exo_model.balance``).

Decisions (docs/models/pam.md): the planar Config. A law is applied in the arm's current
elevation plane (the pulley turns with the arm's azimuth); the tension is floored at 0 and the
contraction held in the muscle's range (``clamped``); the split between pelvic belt and thoracic
ring is a parameter (half each by default: the seed's back-frame supports are statically
indeterminate in 3-D); the device weight (5.5 kg, the seed's prototype) acts at ``com_link`` /
``com_point``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..actuators.mckibben import law
from ..exo_model.arm import UPPER_ARM, arm_frame
from ..exo_model.strapped import StrappedArmModel, check_strapped_frame
from ..exo_model.params import finite
from .pressure import PamDesign
from .pulley import PulleyGeometry

@dataclass(frozen=True)
class PamParams:
    """PAM settings: pressure kPa, lengths m, angles deg, contraction %, mass kg, variances N^2 /
    (N m)^2. Defaults: seed 000's Config. A optimum for the unloaded arm (§2.5.1: 4.2 bar)."""

    pressure_kpa: float = 420.0
    muscle: str = "DMSP-10"
    nominal_length: float = 0.35
    initial_contraction: float = 0.0
    reference_flexion_deg: float = 90.0
    pulley_distance: float = 0.11
    pulley_angle_deg: float = 85.0
    bracelet_distance: float = 0.25
    bracelet_radius: float = 0.06
    sides: tuple = ("right", "left")
    anchor_links: tuple = ("Pelvis", "T8")
    anchor_points: tuple = ((-0.09, 0.0, 0.06), (-0.09, 0.0, 0.06))
    anchor_shares: tuple = (0.5, 0.5)
    device_mass: float = 5.5
    com_link: str = "T8"
    com_point: tuple = (-0.12, 0.0, 0.06)
    force_variance: float = 4.0
    moment_variance: float = 1.0

    def __post_init__(self) -> None:
        m = law(self.muscle)
        finite("pressure_kpa", self.pressure_kpa, 0.0, m.p_max_kpa)
        finite("nominal_length", self.nominal_length, 0.0, lo_open=True)
        finite("initial_contraction", self.initial_contraction, m.k_min, m.k_max)
        finite("reference_flexion_deg", self.reference_flexion_deg, 0.0, 180.0)
        finite("device_mass", self.device_mass, 0.0)
        finite("force_variance", self.force_variance, 0.0)
        finite("moment_variance", self.moment_variance, 0.0)
        check_strapped_frame(self)
        self.design()

    def design(self) -> PamDesign:
        geometry = PulleyGeometry(self.pulley_distance, np.deg2rad(self.pulley_angle_deg), self.bracelet_distance,
                                  self.bracelet_radius)
        return PamDesign(geometry, law(self.muscle), self.nominal_length, self.initial_contraction,
                         np.deg2rad(self.reference_flexion_deg))


class PamModel(StrappedArmModel):
    """PAM Config. A support on the upper arms, reactions on the anchors (module docstring)."""

    name = "pam"
    Params = PamParams

    def _loads(self, kin):
        P_ = self.params
        g = self.design.geometry
        limb, channels, clamped = [], {"pressure_kpa": P_.pressure_kpa}, False
        for side in P_.sides:
            arm = arm_frame(kin, side)
            theta1 = arm.beta
            k = float(self.design.contraction(theta1))
            tension, c = self.design.muscle.tension(P_.pressure_kpa, k)
            clamped |= c
            P2, B2 = g.points(theta1)
            P, B = arm.in_plane(*P2), arm.in_plane(*B2)
            u = (P - B) / np.linalg.norm(P - B)
            limb.append((UPPER_ARM[side], arm.to_link(B), tension * u, np.zeros(3)))
            channels.update({f"theta1_{side}": theta1, f"contraction_{side}": k, f"tension_{side}": tension,
                             f"lever_{side}": g.signed_lever(theta1), f"torque_{side}": tension * g.signed_lever(theta1)})
        com = kin.point_world(P_.com_link, P_.com_point)
        return self._balanced(kin, limb, self.anchors, P_.device_mass, com, P_.force_variance, P_.moment_variance,
                              channels, clamped)

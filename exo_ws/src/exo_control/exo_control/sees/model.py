"""SEES as an ``ExoModel`` (registry name ``sees``; seed 001 Ch. 3), one device per arm.

**Human -> device angles.** The chassis (link 2a's frame GCS2: x forward, y left, z up) is
fixed to ``T8`` with T8's axes; the right arm is the thesis's, the left one its mirror image
(y -> -y). From the human upper arm (``<Side>UpperArm`` origin -> ``<Side>ForeArm`` origin), forearm
(the ``<Side>ForeArm`` long axis, -+y as in the T-pose) and elbow flexion axis (``j<Side>Elbow_rotz``),
``kinematics.angles_from_arm`` gives theta2..theta5; theta0 plays no role (vertical axis) and
theta1 is the parameter ``theta1_deg`` (the thesis's initial -38.29 deg). Decision: R1's
parallelogram, which follows the shoulder girdle's translation in the thesis, is held at that
position.

**Generalized forces.** With the springs (linear: the 1-DoF balancers at R1, R5 and the 3-DoF
balancer; or torsional, ``balancers``) and the device's own link weights (``statics.
exact_gravity_moments``, the arm masses removed), the device applies to the arm, along each of
its joints, ``tau_i = G_dev,i - M_i,s`` (N m; the thesis's sign convention: ``M_s`` is minus the
springs' moment): at R1 a force along link 2a's translation ``t = l1 (0, sin theta1, -cos theta1)``,
``F1 = tau_1 t / |t|^2``; about R2..R4 the moment ``sum tau_i a_i``; about R5 ``tau_5 a_5``.

**On the human links.** Decision (the thesis does not model the human-device interface): the
device's joints are taken as aligned with the human's, R4 at the shoulder centre (``o4`` on the
``<Side>UpperArm`` origin) and R5 at the elbow, and the arm holders at the thesis's ``a4 = 0.44 l4``
along the upper arm and ``a5 = 0.425 l5`` along the forearm. The forearm gets a force at its
holder with moment ``tau_5`` about the elbow axis; the upper arm gets a force at its holder (plus
F1 moved there and a couple for the part of the shoulder moment along the arm) so that the two
holders together apply ``sum tau_i a_i`` about the shoulder. The chassis on ``T8`` (``anchor_*``)
takes the reactions that balance the device and its weight (links of both arms + ``chassis_mass``).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ExoParameterError, StateError
from ..exo_model.balance import Anchor, check_anchors
from ..exo_model.base import ExoModel
from ..exo_model.loads import cross3
from ..exo_model.params import choice, finite, sides, vec3
from .balancers import linear_r1, linear_r5, three_dof, torsional
from .kinematics import angles_from_arm, joint_frames
from .parameters import (ALUMINIUM, ARM_HOLDER_POINT, CARBON, CASE_STUDY_2, CASE_STUDY_3, LinearSprings,
                         SeesGeometry, TorsionalSprings)
from .statics import exact_gravity_moments, mass_points

ARM_LINKS = {s: (f"{s.capitalize()}UpperArm", f"{s.capitalize()}ForeArm") for s in ("right", "left")}
LONG_AXIS = {"right": np.array([0.0, -1.0, 0.0]), "left": np.array([0.0, 1.0, 0.0])}   # T-pose: arms along -+y
MIRROR = {"right": np.eye(3), "left": np.diag([1.0, -1.0, 1.0])}


@dataclass(frozen=True)
class SeesParams:
    """SEES settings (lengths mm in the thesis's tables, m for the human interface; k N/mm or
    N mm/rad; angles deg). Defaults: case study 2 (linear NZFL springs, aluminium links)."""

    springs: str = "linear"
    linear_springs: tuple = tuple(CASE_STUDY_2.vector())
    free_length_mm: float = 30.0
    spring4_point_mm: tuple = ARM_HOLDER_POINT
    torsional_k: tuple = CASE_STUDY_3.k
    torsional_theta_load_deg: tuple = CASE_STUDY_3.theta_load_deg
    material: str = "aluminium"
    theta1_deg: float = float(np.rad2deg(SeesGeometry().theta1_0))
    sides: tuple = ("right", "left")
    anchor_link: str = "T8"
    anchor_point: tuple = (-0.09, 0.0, 0.06)
    chassis_mass: float = 0.0
    force_variance: float = 4.0
    moment_variance: float = 0.25

    def __post_init__(self) -> None:
        choice("springs", self.springs, ("linear", "torsional"))
        choice("material", self.material, ("aluminium", "carbon"))
        if len(self.linear_springs) != 12:
            raise ExoParameterError("linear_springs", f"12 values (H2, k2, H3, k3, H4, k4) needed, got {len(self.linear_springs)}")
        object.__setattr__(self, "linear_springs", tuple(finite("linear_springs", v) for v in self.linear_springs))
        for i in (3, 7, 11):
            finite("linear_springs", self.linear_springs[i], 0.0)
        for name in ("torsional_k", "torsional_theta_load_deg"):
            vals = getattr(self, name)
            if len(vals) != 5:
                raise ExoParameterError(name, f"5 values (R1..R5) needed, got {len(vals)}")
            object.__setattr__(self, name, tuple(finite(name, v) for v in vals))
        finite("free_length_mm", self.free_length_mm, 0.0)
        finite("theta1_deg", self.theta1_deg, -90.0, 90.0)
        finite("chassis_mass", self.chassis_mass, 0.0)
        finite("force_variance", self.force_variance, 0.0)
        finite("moment_variance", self.moment_variance, 0.0)
        object.__setattr__(self, "sides", sides("sides", self.sides))
        object.__setattr__(self, "spring4_point_mm", vec3("spring4_point_mm", self.spring4_point_mm))
        object.__setattr__(self, "anchor_point", vec3("anchor_point", self.anchor_point))

    @property
    def masses(self):
        return ALUMINIUM if self.material == "aluminium" else CARBON


class SeesModel(ExoModel):
    """SEES support on the upper arms and forearms, reactions on T8 (module docstring)."""

    name = "sees"
    Params = SeesParams

    def _setup(self) -> None:
        self.geometry = SeesGeometry()
        self.anchors = check_anchors((Anchor(self.params.anchor_link, self.params.anchor_point, 1.0),), "anchor_link")
        self.lin = LinearSprings.from_vector(self.params.linear_springs)
        self.tor = TorsionalSprings(self.params.torsional_k, self.params.torsional_theta_load_deg)
        self._device_masses = self.params.masses.without_human()

    @property
    def links(self) -> tuple:
        out = []
        for s in self.params.sides:
            out += [ARM_LINKS[s][0], ARM_LINKS[s][1]]
        return tuple(out) + (self.params.anchor_link,)

    def kinematic_links(self) -> tuple:
        return tuple(dict.fromkeys(self.links + ("T8",)))

    def device_torques(self, theta, gravity_dev, frames=None) -> dict:
        """{1..5: tau_i = G_dev,i - M_i,s} in N m (generalized forces per rad of each joint) at the
        device angles ``theta`` (rad), gravity ``gravity_dev`` (m/s^2) in device coordinates."""
        g, m, P = self.geometry, self.params.masses, self.params
        th = np.asarray(theta, dtype=float)[None, :]
        if P.springs == "linear":
            S = three_dof(th, self.lin, P.spring4_point_mm, P.free_length_mm, 1, g)
            S[1], S[5] = linear_r1(th, P.free_length_mm, g, m), linear_r5(th, P.free_length_mm, g, m)
        else:
            S = torsional(th, self.tor, g)
        G = exact_gravity_moments(theta, g, self._device_masses, gravity_dev, frames)
        # R1: generalized gravity force of everything beyond R1 along link 2a's translation
        t1 = theta[1]
        t = g.l1 * np.array([0.0, np.sin(t1), -np.cos(t1)])
        masses_beyond = m.device - m.l1 - m.l1a
        G[1] = float(np.asarray(gravity_dev) @ (masses_beyond * t + (m.l1 + m.l1a) * (g.x1 / g.l1) * t))
        return {i: (G[i] - float(S[i][0])) * 1e-3 for i in range(1, 6)}

    def _loads(self, kin):
        P, g = self.params, self.geometry
        R_T = kin.placement("T8").rotation
        limb, channels, com_acc, mass_acc = [], {}, np.zeros(3), 0.0
        for side in P.sides:
            ua, fa = ARM_LINKS[side]
            S = MIRROR[side]
            det = np.linalg.det(S)
            to_dev = S @ R_T.T                      # world vector -> device coordinates
            gh, elbow = kin.placement(ua).translation, kin.placement(fa).translation
            d_w, f_w = _unit(elbow - gh), kin.placement(fa).rotation @ LONG_AXIS[side]
            z_ua = kin.joint_axis_world(f"j{side.capitalize()}Elbow_rotz")
            flex_dev = R_T.T @ z_ua if side == "right" else S @ R_T.T @ z_ua
            t2, t3, t4, t5 = angles_from_arm(to_dev @ d_w, to_dev @ f_w, flex_dev)
            theta = np.array([0.0, np.deg2rad(P.theta1_deg), t2, t3, t4, t5])
            F = joint_frames(theta, g)
            pts = mass_points(theta, g, self._device_masses, F)
            tau = self.device_torques(theta, to_dev @ np.array([0.0, 0.0, -9.81]), (F, pts))
            to_world_f = R_T @ S                    # device force/position -> world
            to_world_m = det * R_T @ S              # device moment (pseudovector) -> world
            t = g.l1 * 1e-3 * np.array([0.0, np.sin(theta[1]), -np.cos(theta[1])])
            F1 = to_world_f @ (tau[1] * t / (t @ t))
            M_sh = to_world_m @ sum(tau[i] * F[f"x{i}"] for i in (2, 3, 4))
            M_el = to_world_m @ (tau[5] * F["x5"])
            L4, L5 = g.a4 * 1e-3, g.a5 * 1e-3
            p5 = elbow + L5 * f_w
            f5 = cross3(M_el, f_w) / L5
            tau_ua = M_sh - cross3(p5 - gh, f5)
            axial = (tau_ua @ d_w) * d_w
            p4 = gh + L4 * d_w
            f4 = cross3(tau_ua - axial, d_w) / L4
            couple = axial + cross3(gh - p4, F1)
            X4, X5 = kin.placement(ua), kin.placement(fa)
            limb.append((ua, X4.rotation.T @ (p4 - X4.translation), f4 + F1, couple))
            limb.append((fa, X5.rotation.T @ (p5 - X5.translation), f5, np.zeros(3)))
            for mass, p_dev, _ in pts:
                com_acc += mass * (gh + to_world_f @ (p_dev - F["o4"]) * 1e-3)
                mass_acc += mass
            base = gh + to_world_f @ (-F["o4"] * 1e-3)          # link 2a (GCS2 origin)
            bars = P.masses.l1 + P.masses.l1a + P.masses.l2a
            com_acc += bars * base
            mass_acc += bars
            channels.update({f"theta{i}_{side}": float(theta[i]) for i in range(1, 6)})
            channels.update({f"tau{i}_{side}": float(tau[i]) for i in range(1, 6)})
        a_world = kin.point_world(P.anchor_link, P.anchor_point)
        com_acc += P.chassis_mass * a_world
        mass_acc += P.chassis_mass
        com = com_acc / mass_acc if mass_acc > 0 else a_world
        return self._balanced(kin, limb, self.anchors, mass_acc, com, P.force_variance, P.moment_variance, channels)


def _unit(v) -> np.ndarray:
    n = float(np.linalg.norm(v))
    if n == 0.0:
        raise StateError("position", "an arm segment of zero length (coincident link origins)")
    return np.asarray(v, float) / n

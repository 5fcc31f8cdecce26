"""PAEXO forces on the human model as pure forces (seed 003 §IV-B, Fig. 6a; PRODUCT.md §4).

For each arm (side s in right/left), with the URDF shoulder angles u_s (eq. 13) converted to
ZXY u'_s (eq. 16) and the elevation beta_s (see ``angles``):

* magnitude ``F_s = k * source_s(beta_s).arm_force`` (N): ``F_RSRF``, ``F_RSLF``; ``k`` is the
  support level; the source is a per-subject ``ForceTable`` or the ``DefaultSupportModel``;
* direction ``e_s = elevation_direction(u'_s)`` (shoulder frame): perpendicular to the upper arm
  in its elevation plane, pushing it up (increasing beta); in the upper-arm link frame
  ``R_s^T e_s`` (R_s = eq. 13), so it has no component along the arm's long axis (y);
* point: the bracelet, a point of ``RightUpperArm`` / ``LeftUpperArm`` given in link frame
  (default ``(0, -+0.18, 0)`` m: 0.18 m from the shoulder joint along the upper arm, about 2/3 of
  the humerus of the reference subjects).

Hip belt (``F_RHF``), applied at a point of ``Pelvis`` (default ``(-0.09, 0, 0.06)`` m: the back
face of the pelvis box of the reference models, at the pelvis CoM height):

    F_hip_world = -(k h_R e_R_world + k h_L e_L_world) + m_dev * g_world,   F_RHF = |F_hip_world|

with h_s the hip share of side s (table column ``F_RHF_N``; equal to F_s in the default model)
and ``m_dev`` the device mass carried by the belt (default 0; the real PAEXO weighs 1.8 kg,
seed 003 §II-E).

**Balance decision.** The device is modelled as *internally balanced in force*: with the
default model and ``m_dev = 0`` the three forces on the human sum to zero (a massless device
in static equilibrium pushes the arms up exactly as hard as it pushes the pelvis down); with
``m_dev > 0`` they sum to ``m_dev * g`` (the device's weight goes to the hips). With a table the
sum is ``k sum_s (F_s - h_s) e_s + m_dev g``, zero when the table's hip share equals the arm
force. The three forces are *pure* (seed 003 §IV-B): they do not balance in moment, the device's
internal couple is neglected as in the paper (``resultant`` reports it).

Link wrenches are ``[f; p x f]``: force in link axes, torque about the link origin of the pure
force at the application point ``p`` (link frame), as ``exo_msgs/LinkWrench`` frame "link".
Their covariance is propagated from an isotropic force variance: ``J Sigma_f J^T`` with
``J = [I; [p]x]``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from ..errors import ControlModelError
from .angles import elevation_angle, elevation_direction, urdf_shoulder_rotation, zxy_angles
from .support_model import DefaultSupportModel
from .support_table import SupportLookup

GRAVITY_WORLD = np.array([0.0, 0.0, -9.81])
LINKS = {"right": "RightUpperArm", "left": "LeftUpperArm", "hip": "Pelvis"}
DEFAULT_BRACELET = {"right": (0.0, -0.18, 0.0), "left": (0.0, 0.18, 0.0)}
DEFAULT_BELT_POINT = (-0.09, 0.0, 0.06)
ARM_AXIS = {"right": np.array([0.0, -1.0, 0.0]), "left": np.array([0.0, 1.0, 0.0])}


class SupportSource(Protocol):
    def lookup(self, beta: float) -> SupportLookup: ...


def _vec3(v, name: str) -> np.ndarray:
    a = np.asarray(v, dtype=float)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise ControlModelError(f"{name} must be 3 finite numbers (m), got {v!r}")
    return a


def bracelet_lever(point, side: str) -> float:
    """Distance (m) of the bracelet from the shoulder joint along the upper arm's long axis."""
    return float(ARM_AXIS[side] @ _vec3(point, f"bracelet_{side}"))


@dataclass(frozen=True)
class PaexoConfig:
    """Device settings. Points in m (link frames), level dimensionless, mass kg, variance N^2."""

    support_level: float = 1.0
    bracelet_right: tuple = DEFAULT_BRACELET["right"]
    bracelet_left: tuple = DEFAULT_BRACELET["left"]
    belt_point: tuple = DEFAULT_BELT_POINT
    device_mass: float = 0.0
    force_variance: float = 4.0
    source_right: SupportSource | None = None
    source_left: SupportSource | None = None

    def __post_init__(self) -> None:
        if not (math.isfinite(self.support_level) and self.support_level >= 0.0):
            raise ControlModelError(f"support_level must be finite and >= 0, got {self.support_level}")
        if not (math.isfinite(self.device_mass) and self.device_mass >= 0.0):
            raise ControlModelError(f"device_mass must be finite and >= 0, got {self.device_mass}")
        if not (math.isfinite(self.force_variance) and self.force_variance >= 0.0):
            raise ControlModelError(f"force_variance must be finite and >= 0, got {self.force_variance}")
        _vec3(self.belt_point, "belt_point")
        for side in ("right", "left"):
            if bracelet_lever(getattr(self, f"bracelet_{side}"), side) <= 0.0:
                raise ControlModelError(f"bracelet_{side} must lie along the upper arm "
                                        f"({'-y' if side == 'right' else '+y'} of {LINKS[side]})")

    def source(self, side: str) -> SupportSource:
        """The table of that side, or the default model with that side's bracelet lever."""
        src = getattr(self, f"source_{side}")
        if src is None:
            src = DefaultSupportModel(lever=bracelet_lever(getattr(self, f"bracelet_{side}"), side))
        return src


@dataclass(frozen=True)
class LinkForce:
    """A pure force on a link: force (N) in link axes at ``point`` (m, link frame)."""

    link: str
    point: np.ndarray
    force: np.ndarray
    force_world: np.ndarray

    @property
    def wrench(self) -> np.ndarray:
        """[force; torque about the link origin] (N, N m), link axes."""
        return np.concatenate([self.force, np.cross(self.point, self.force)])

    def covariance(self, force_variance: float) -> np.ndarray:
        """6x6 covariance of ``wrench`` from an isotropic force variance (N^2)."""
        J = np.vstack([np.eye(3), _skew(self.point)])
        return force_variance * J @ J.T


@dataclass(frozen=True)
class PaexoForces:
    """One frame of PAEXO support (fields as exo_msgs/PaexoForces)."""

    f_rsrf: float
    f_rslf: float
    f_rhf: float
    beta_right: float
    beta_left: float
    u_prime_right: np.ndarray
    u_prime_left: np.ndarray
    clamped: bool
    support_level: float
    links: tuple = field(default_factory=tuple)  # (right arm, left arm, pelvis) LinkForce

    def resultant(self, positions: dict | None = None) -> tuple[np.ndarray, np.ndarray | None]:
        """Sum of the three world forces (N) and, given world link origins, their moment about
        the world origin (N m; nonzero: the neglected internal couple)."""
        total = sum(lf.force_world for lf in self.links)
        if positions is None:
            return total, None
        moment = np.zeros(3)
        for lf in self.links:
            R, p = positions[lf.link]
            moment += np.cross(p + R @ lf.point, lf.force_world)
        return total, moment


def _skew(p: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -p[2], p[1]], [p[2], 0.0, -p[0]], [-p[1], p[0], 0.0]])


def _rotation(X, name: str) -> np.ndarray:
    """World rotation of a placement: pin.SE3, (R, p) pair, or 4x4 homogeneous matrix."""
    if hasattr(X, "rotation"):
        R = np.asarray(X.rotation, dtype=float)
    elif isinstance(X, tuple):
        R = np.asarray(X[0], dtype=float)
    else:
        R = np.asarray(X, dtype=float)[:3, :3]
    if R.shape != (3, 3) or not np.all(np.isfinite(R)):
        raise ControlModelError(f"placement of {name}: rotation must be a finite 3x3 matrix")
    return R


def paexo_forces(u_right, u_left, placements: dict, config: PaexoConfig = PaexoConfig()) -> PaexoForces:
    """PAEXO forces of one frame.

    ``u_right``, ``u_left``: URDF shoulder joint angles ``[rotx, roty, rotz]`` (rad) of each side;
    ``placements``: world placements of ``RightUpperArm``, ``LeftUpperArm``, ``Pelvis`` (pin.SE3,
    (R, p) or 4x4; see ``kinematics.paexo_link_placements``). Pure function.
    """
    k = config.support_level
    out: dict[str, object] = {}
    links = []
    hip_world = config.device_mass * GRAVITY_WORLD
    clamped = False
    for side, u in (("right", u_right), ("left", u_left)):
        R_s = urdf_shoulder_rotation(u)
        up = zxy_angles(R_s)
        beta = elevation_angle(up, side)
        look = config.source(side).lookup(beta)
        clamped |= look.clamped
        e_link = R_s.T @ elevation_direction(up)          # unit, upper-arm link axes
        R_w = _rotation(placements[LINKS[side]], LINKS[side])
        e_world = R_w @ e_link
        f = k * look.arm_force
        links.append(LinkForce(LINKS[side], _vec3(getattr(config, f"bracelet_{side}"), "bracelet"),
                               f * e_link, f * e_world))
        hip_world = hip_world - k * look.hip_force * e_world
        out[f"beta_{side}"], out[f"u_prime_{side}"], out[side] = beta, up, f
    R_p = _rotation(placements[LINKS["hip"]], LINKS["hip"])
    links.append(LinkForce(LINKS["hip"], _vec3(config.belt_point, "belt_point"), R_p.T @ hip_world, hip_world))
    return PaexoForces(
        f_rsrf=float(out["right"]), f_rslf=float(out["left"]), f_rhf=float(np.linalg.norm(hip_world)),
        beta_right=float(out["beta_right"]), beta_left=float(out["beta_left"]),
        u_prime_right=out["u_prime_right"], u_prime_left=out["u_prime_left"],
        clamped=bool(clamped), support_level=float(k), links=tuple(links))

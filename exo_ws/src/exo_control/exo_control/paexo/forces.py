"""PAEXO forces on the human model as pure forces (seed 003 §IV-B, Fig. 6a).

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
face of the pelvis box of the reference models, at the pelvis CoM height), ``p_h`` (world).

**Balance decision (belt couple, default ``PaexoConfig.belt_couple=True``).** A weightless rigid
device in static equilibrium cannot push the arms with pure forces and the pelvis with a pure
force only: the three pure forces balance in force but not in moment, and the unbalanced couple
would be a spurious external moment on the human (the simulated truth carried it through the
legs: whole-body effort *rose* with the exo, contrary to seed 003 Fig. 9-11). So by default the
hip belt carries the force *and the couple* that keep the device in equilibrium (world, about
the belt point):

    F_h = -(F_R + F_L) + m_dev g,        M_h = -sum_s (p_s - p_h) x F_s,      F_RHF = |F_h|

with ``F_s = k F_s(beta_s) e_s`` the bracelet forces (world) at the bracelet points ``p_s``
(world) and ``m_dev`` the device mass carried by the belt (default 0; the real PAEXO weighs
1.8 kg, seed 003 §II-E), its weight acting at the belt point. The device's net wrench on the
human is then zero about any point for ``m_dev = 0`` (plus its weight ``m_dev g`` at the belt
otherwise). The arm forces stay pure as in seed 003 §IV-B. With ``belt_couple=True`` a table's
hip column (``F_RHF_N``) is not used: the belt force is the equilibrium force.
``belt_couple=False`` keeps the seed's pure-force assumption for comparison: the belt force is
``-k sum_s h_s e_s + m_dev g`` (``h_s`` the table's hip share, equal to ``F_s`` in the default
model), no belt moment, the internal couple neglected (``resultant`` reports it).

Link wrenches are ``[f; p x f + m]``: force in link axes, torque about the link origin of the
force at the application point ``p`` (link frame) plus the link's moment ``m`` (link axes; the
belt couple ``R_pelvis^T M_h``, zero on the arms), as ``exo_msgs/LinkWrench`` frame "link".
Their covariance is propagated from an isotropic force variance: ``J Sigma_f J^T`` with
``J = [I; [p]x]``, plus, on the belt, an isotropic torque-block term ``belt_torque_variance``
(``(N m)^2``; default ``force_variance * BELT_COUPLE_LEVER^2`` with ``BELT_COUPLE_LEVER = 0.5 m``,
the order of the belt-to-bracelet distance: the couple is a bracelet force times that lever, so
a force error of std sigma gives a couple error of about sigma * 0.5 m).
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
BELT_COUPLE_LEVER = 0.5  # m, belt point to bracelets (order of magnitude): belt torque variance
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
    belt_couple: bool = True
    belt_torque_variance: float | None = None  # (N m)^2; None = force_variance * BELT_COUPLE_LEVER^2
    source_right: SupportSource | None = None
    source_left: SupportSource | None = None

    def __post_init__(self) -> None:
        if not (math.isfinite(self.support_level) and self.support_level >= 0.0):
            raise ControlModelError(f"support_level must be finite and >= 0, got {self.support_level}")
        if not (math.isfinite(self.device_mass) and self.device_mass >= 0.0):
            raise ControlModelError(f"device_mass must be finite and >= 0, got {self.device_mass}")
        if not (math.isfinite(self.force_variance) and self.force_variance >= 0.0):
            raise ControlModelError(f"force_variance must be finite and >= 0, got {self.force_variance}")
        if self.belt_torque_variance is not None and not (
                math.isfinite(self.belt_torque_variance) and self.belt_torque_variance >= 0.0):
            raise ControlModelError(f"belt_torque_variance must be finite and >= 0, got {self.belt_torque_variance}")
        _vec3(self.belt_point, "belt_point")
        for side in ("right", "left"):
            if bracelet_lever(getattr(self, f"bracelet_{side}"), side) <= 0.0:
                raise ControlModelError(f"bracelet_{side} must lie along the upper arm "
                                        f"({'-y' if side == 'right' else '+y'} of {LINKS[side]})")

    @property
    def belt_moment_variance(self) -> float:
        """Variance (N m)^2 of each belt torque component added to the belt wrench covariance
        (0 without the belt couple)."""
        if not self.belt_couple:
            return 0.0
        if self.belt_torque_variance is not None:
            return float(self.belt_torque_variance)
        return self.force_variance * BELT_COUPLE_LEVER**2

    def source(self, side: str) -> SupportSource:
        """The table of that side, or the default model with that side's bracelet lever."""
        src = getattr(self, f"source_{side}")
        if src is None:
            src = DefaultSupportModel(lever=bracelet_lever(getattr(self, f"bracelet_{side}"), side))
        return src


@dataclass(frozen=True)
class LinkForce:
    """A force (N, link axes) at ``point`` (m, link frame) plus a moment (N m, link axes; zero
    for a pure force), and the same in world axes."""

    link: str
    point: np.ndarray
    force: np.ndarray
    force_world: np.ndarray
    moment: np.ndarray = field(default_factory=lambda: np.zeros(3))
    moment_world: np.ndarray = field(default_factory=lambda: np.zeros(3))
    moment_variance: float = 0.0  # (N m)^2, isotropic, added to the torque block of ``covariance``

    @property
    def wrench(self) -> np.ndarray:
        """[force; torque about the link origin] = [f; p x f + m] (N, N m), link axes."""
        return np.concatenate([self.force, np.cross(self.point, self.force) + self.moment])

    def covariance(self, force_variance: float) -> np.ndarray:
        """6x6 covariance of ``wrench``: ``force_variance J J^T`` (J = [I; [p]x]) from an
        isotropic force variance (N^2), plus ``moment_variance`` on the torque diagonal."""
        J = np.vstack([np.eye(3), _skew(self.point)])
        C = force_variance * J @ J.T
        C[3:, 3:] += self.moment_variance * np.eye(3)
        return C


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
        """Sum of the three world forces (N) and, given world link placements ``{link: (R, p)}``,
        their moment about the world origin, link moments included (N m; zero with the belt
        couple and no device mass, nonzero with ``belt_couple=False``: the neglected couple)."""
        total = sum(lf.force_world for lf in self.links)
        if positions is None:
            return total, None
        moment = np.zeros(3)
        for lf in self.links:
            R, p = positions[lf.link]
            moment += np.cross(p + R @ lf.point, lf.force_world) + lf.moment_world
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


def _translation(X, name: str) -> np.ndarray:
    """World position (m) of a placement's origin: pin.SE3, (R, p) pair, or 4x4 matrix."""
    if hasattr(X, "translation"):
        p = np.asarray(X.translation, dtype=float)
    elif isinstance(X, tuple):
        p = np.asarray(X[1], dtype=float)
    else:
        p = np.asarray(X, dtype=float)[:3, 3]
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise ControlModelError(f"placement of {name}: translation must be 3 finite numbers")
    return p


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
    arm_world = []  # (bracelet point world, force world) per side
    clamped = False
    for side, u in (("right", u_right), ("left", u_left)):
        R_s = urdf_shoulder_rotation(u)
        up = zxy_angles(R_s)
        beta = elevation_angle(up, side)
        look = config.source(side).lookup(beta)
        clamped |= look.clamped
        e_link = R_s.T @ elevation_direction(up)          # unit, upper-arm link axes
        X = placements[LINKS[side]]
        R_w = _rotation(X, LINKS[side])
        e_world = R_w @ e_link
        f = k * look.arm_force
        point = _vec3(getattr(config, f"bracelet_{side}"), "bracelet")
        links.append(LinkForce(LINKS[side], point, f * e_link, f * e_world))
        if config.belt_couple:
            hip_world = hip_world - f * e_world
            arm_world.append((_translation(X, LINKS[side]) + R_w @ point, f * e_world))
        else:
            hip_world = hip_world - k * look.hip_force * e_world
        out[f"beta_{side}"], out[f"u_prime_{side}"], out[side] = beta, up, f
    Xp = placements[LINKS["hip"]]
    R_p = _rotation(Xp, LINKS["hip"])
    belt = _vec3(config.belt_point, "belt_point")
    m_world = np.zeros(3)
    if config.belt_couple:
        p_h = _translation(Xp, LINKS["hip"]) + R_p @ belt
        for p_s, F_s in arm_world:
            m_world -= np.cross(p_s - p_h, F_s)
    links.append(LinkForce(LINKS["hip"], belt, R_p.T @ hip_world, hip_world, R_p.T @ m_world, m_world,
                           config.belt_moment_variance))
    return PaexoForces(
        f_rsrf=float(out["right"]), f_rslf=float(out["left"]), f_rhf=float(np.linalg.norm(hip_world)),
        beta_right=float(out["beta_right"]), beta_left=float(out["beta_left"]),
        u_prime_right=out["u_prime_right"], u_prime_left=out["u_prime_left"],
        clamped=bool(clamped), support_level=float(k), links=tuple(links))

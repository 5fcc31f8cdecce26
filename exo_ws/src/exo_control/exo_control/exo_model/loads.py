"""What an exoskeleton model returns for one human state: support wrenches on named human links
with their covariance, the device's own weight, and the reactions that keep it in equilibrium.

**Support wrench** on human link ``L`` (``SupportWrench``): a force ``f`` (N) applied at the point
``p`` (m, frame of ``L``) plus a free couple ``m`` (N m), given in world axes (``force_world``,
``moment_world``) and in link axes (``force``, ``moment``). As a 6-D wrench in link axes about
the link origin (``exo_msgs/LinkWrench`` frame "link", the estimator's ``exo_wrenches``):

    w = [f; p x f + m]                                               (N; N m)

Covariance of ``w`` (6x6, link axes): ``force_variance J J^T`` with ``J = [I; [p]x]`` from an
isotropic force variance (N^2) at the point, plus ``moment_variance I`` (N m)^2 on the torque
block when the wrench carries a couple (as PAEXO's, docs/models/paexo.md).

**Equilibrium.** The human applies the reactions ``-f_i`` (at ``p_i``) and ``-m_i`` on the device;
gravity applies the device weight ``m_dev g`` at its centre of mass ``c``. The device (massless
straps, static) is in equilibrium when the net wrench on it vanishes about any point ``o``:

    sum_i (-f_i) + m_dev g = 0,     sum_i [(p_i - o) x (-f_i) - m_i] + (c - o) x m_dev g = 0

``ExoLoads.imbalance(o)`` returns that net wrench (zero for a balanced model; for PAEXO with
``belt_couple=False`` it is the couple seed 003's pure forces neglect). Equivalently the net
wrench of the support wrenches on the human equals the device weight acting at ``c``.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

GRAVITY_WORLD = np.array([0.0, 0.0, -9.81])


def cross3(a, b) -> np.ndarray:
    """a x b of two 3-vectors (numpy's cross costs ~10x more on single vectors)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def skew(p) -> np.ndarray:
    """[p]x, the matrix of ``p x (.)``."""
    p = np.asarray(p, dtype=float)
    return np.array([[0.0, -p[2], p[1]], [p[2], 0.0, -p[0]], [-p[1], p[0], 0.0]])


def wrench_covariance(point, force_variance: float, moment_variance: float = 0.0) -> np.ndarray:
    """6x6 covariance of ``[f; p x f + m]``: ``force_variance J J^T`` (J = [I; [p]x]) + moment term."""
    J = np.vstack([np.eye(3), skew(point)])
    C = float(force_variance) * J @ J.T
    C[3:, 3:] += float(moment_variance) * np.eye(3)
    return C


@dataclass(frozen=True)
class SupportWrench:
    """A wrench the device applies to human link ``link`` (see module docstring for symbols)."""

    link: str
    point: np.ndarray            # m, link frame
    force: np.ndarray            # N, link axes
    moment: np.ndarray           # N m, link axes (free couple)
    force_world: np.ndarray      # N, world axes
    moment_world: np.ndarray     # N m, world axes
    point_world: np.ndarray      # m, world
    covariance: np.ndarray       # 6x6 of ``wrench`` (link axes, about the link origin)

    @property
    def wrench(self) -> np.ndarray:
        """[f; p x f + m] in link axes about the link origin (N, N m)."""
        return np.concatenate([self.force, cross3(self.point, self.force) + self.moment])

    def world_about(self, o) -> tuple[np.ndarray, np.ndarray]:
        """(force, moment about the world point ``o``) in world axes."""
        return self.force_world, cross3(self.point_world - np.asarray(o, float), self.force_world) + self.moment_world


def support_wrench(link: str, placement, point, force_world, moment_world=None, force_variance: float = 0.0,
                   moment_variance: float = 0.0) -> SupportWrench:
    """A ``SupportWrench`` from world force/couple at a link point; ``placement`` the link's world
    placement (pin.SE3 or (R, p))."""
    R, t = (placement.rotation, placement.translation) if hasattr(placement, "rotation") else placement
    R = np.asarray(R, dtype=float)
    point = np.asarray(point, dtype=float).copy()
    f_w = np.asarray(force_world, dtype=float).copy()
    m_w = np.zeros(3) if moment_world is None else np.asarray(moment_world, dtype=float).copy()
    return SupportWrench(link, point, R.T @ f_w, R.T @ m_w, f_w, m_w, np.asarray(t, float) + R @ point,
                         wrench_covariance(point, force_variance, moment_variance))


@dataclass(frozen=True)
class DeviceWeight:
    """The device's own mass (kg) and the world position of its centre of mass (m)."""

    mass: float
    com_world: np.ndarray
    gravity: np.ndarray = field(default_factory=lambda: GRAVITY_WORLD.copy())

    @property
    def force(self) -> np.ndarray:
        """Weight m_dev g (N, world)."""
        return self.mass * self.gravity


@dataclass(frozen=True)
class ExoLoads:
    """One frame of a device's support (``wrenches`` on the human), weight and diagnostics.

    ``channels``: device scalars by name (angles rad, forces N, torques N m, pressure kPa ...),
    for messages and logs; ``clamped``: a law was evaluated outside its range (end values held);
    ``detail``: the device module's own result object, if any.
    """

    model: str
    wrenches: tuple
    weight: DeviceWeight
    channels: dict = field(default_factory=dict)
    clamped: bool = False
    detail: object = None  # the device's own result (e.g. paexo.forces.PaexoForces), for its message

    # -- arrays for the estimator, the simulation and messages ------------------------------
    @property
    def links(self) -> tuple:
        return tuple(w.link for w in self.wrenches)

    @property
    def wrenches_link(self) -> np.ndarray:
        """(n, 6) ``[f; p x f + m]`` link axes about the link origins (estimator ``exo_wrenches``)."""
        return np.array([w.wrench for w in self.wrenches]).reshape(-1, 6)

    @property
    def covariances(self) -> np.ndarray:
        """(n, 6, 6) covariance of each row of ``wrenches_link``."""
        return np.array([w.covariance for w in self.wrenches]).reshape(-1, 6, 6)

    @property
    def forces_world(self) -> np.ndarray:
        return np.array([w.force_world for w in self.wrenches]).reshape(-1, 3)

    @property
    def moments_world(self) -> np.ndarray:
        return np.array([w.moment_world for w in self.wrenches]).reshape(-1, 3)

    @property
    def points(self) -> np.ndarray:
        """(n, 3) application points in the link frames (m)."""
        return np.array([w.point for w in self.wrenches]).reshape(-1, 3)

    def wrench(self, link: str) -> SupportWrench:
        """The (first) support wrench on ``link``; KeyError if the device does not act on it."""
        for w in self.wrenches:
            if w.link == link:
                return w
        raise KeyError(link)

    # -- equilibrium ---------------------------------------------------------------------------
    def net_on_human(self, o=(0.0, 0.0, 0.0)) -> tuple[np.ndarray, np.ndarray]:
        """Net (force, moment about world point ``o``) of the support wrenches on the human."""
        F, M = np.zeros(3), np.zeros(3)
        for w in self.wrenches:
            f, m = w.world_about(o)
            F, M = F + f, M + m
        return F, M

    def reactions(self) -> tuple:
        """The wrenches the human applies on the device: ``(link, point_world, -f, -m)`` (world)."""
        return tuple((w.link, w.point_world, -w.force_world, -w.moment_world) for w in self.wrenches)

    def imbalance(self, o=(0.0, 0.0, 0.0)) -> tuple[np.ndarray, np.ndarray]:
        """Net wrench on the device (reactions + weight) about ``o``: zero in equilibrium."""
        o = np.asarray(o, dtype=float)
        F, M = self.net_on_human(o)
        W = self.weight.force
        return -F + W, -M + cross3(self.weight.com_world - o, W)

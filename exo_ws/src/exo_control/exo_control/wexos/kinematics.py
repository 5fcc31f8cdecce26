"""W-EXOS spherical wrist kinematics (seed 001 §4.4.1, Fig. 4.2, Appendix B).

Frames and conventions (decisions where the seed is silent; Table 4.1 is empty in the text):

* Global frame W at the wrist rotation centre, fixed to the forearm: z along the forearm
  (pronation-supination axis), y the radial-ulnar deviation axis, x the flexion-extension
  axis, as in Appendix B ("rotation human axis (PS, RU, FE) = (z, y, x)").
* Device axes in the home configuration q = 0 (all through W, so a_i = d_i = 0):
  a1 = z;  a2 = Rx(gamma1) y;  a3 = Rx(gamma1) Ry(gamma2) x  (gamma1 = 10 deg about x,
  gamma2 = 15 deg about y' = Rx(gamma1) y). a2 is perpendicular to a3, a1.a2 = sin(gamma1).
* Device forward map (product of exponentials, what Appendix B's T_q inv(T_0) computes):
  R(q) = exp(q1 [a1]) exp(q2 [a2]) exp(q3 [a3]), handle orientation relative to home.
* Human wrist angles [PS, RUD, FE] (rad) of the same orientation, serial anatomical chain
  PS (proximal, forearm) -> RUD -> FE (distal): R = Rz(PS) Ry(RUD) Rx(FE).
  Sign decision: RUD > 0 = radial deviation (positive rotation about +y), FE > 0 = flexion
  (positive rotation about +x). (Appendix B multiplies Rx Ry Rz, i.e. PS distal; with that
  order the corners of the ROM box lie outside the reachable set, so the anatomical order
  is used.)

Inverse map: closed form (Paden-Kahan subproblems 2 then 1): R a3 = exp(q1 a1) exp(q2 a2) a3
gives (q1, q2) with two branches; q3 follows. The handle direction R a3 must stay more than
|90 deg - angle(a1, a2)| = gamma1 = 10 deg away from +-a1, otherwise `UnreachableOrientation`.
Angles in rad unless a name ends in `_deg`.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from exo_control.errors import OutOfDeviceRange, UnreachableOrientation, WexosParameterError

GAMMA1_DEG = 10.0  # seed 001 §4.4.1, J2 offset about x
GAMMA2_DEG = 15.0  # seed 001 §4.4.1, J3 offset about y'
_EPS = 1e-12


def _vec3(x, name: str) -> np.ndarray:
    a = np.asarray(x, dtype=float).reshape(-1)
    if a.shape != (3,):
        raise WexosParameterError(name, f"expected 3 values, got {a.shape[0]}")
    if not np.all(np.isfinite(a)):
        raise WexosParameterError(name, f"non-finite value in {a.tolist()}")
    return a


def wrap_angle(a):
    """Wrap angle(s) to (-pi, pi] (rad)."""
    w = np.mod(np.asarray(a, dtype=float) + np.pi, 2.0 * np.pi) - np.pi
    return np.where(w <= -np.pi, w + 2.0 * np.pi, w)


def rotation(axis, angle: float) -> np.ndarray:
    """Rodrigues: rotation matrix of `angle` (rad) about the unit vector `axis`."""
    k = np.asarray(axis, dtype=float)
    kx = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    s, c = np.sin(angle), np.cos(angle)
    return np.eye(3) + s * kx + (1.0 - c) * (kx @ kx)


def rot_x(a: float) -> np.ndarray:
    return rotation((1.0, 0.0, 0.0), a)


def rot_y(a: float) -> np.ndarray:
    return rotation((0.0, 1.0, 0.0), a)


def rot_z(a: float) -> np.ndarray:
    return rotation((0.0, 0.0, 1.0), a)


def joint_axes(gamma1_deg: float = GAMMA1_DEG, gamma2_deg: float = GAMMA2_DEG) -> np.ndarray:
    """Rows a1, a2, a3: unit joint axes in the home configuration (seed 001 Fig. 4.2b)."""
    g1, g2 = np.radians(gamma1_deg), np.radians(gamma2_deg)
    a1 = np.array([0.0, 0.0, 1.0])
    a2 = rot_x(g1) @ np.array([0.0, 1.0, 0.0])
    a3 = rot_x(g1) @ rot_y(g2) @ np.array([1.0, 0.0, 0.0])
    return np.vstack([a1, a2, a3])


@dataclass(frozen=True)
class WristROM:
    """Human wrist range of motion spec (seed 001 SPEC. 1, §4.4.1), deg, [PS, RUD, FE]."""

    lower_deg: tuple = (-90.0, -45.0, -85.0)
    upper_deg: tuple = (90.0, 15.0, 85.0)

    def span_deg(self) -> np.ndarray:
        return np.asarray(self.upper_deg) - np.asarray(self.lower_deg)


@dataclass(frozen=True)
class DeviceRanges:
    """W-EXOS joint ranges (deg) in this module's sign convention (seed 001 §4.4.1).

    Spans 220 / 62 / 159 deg as built. The seed gives the needed extremes +106/-110,
    +46/-16, +72/-94 deg in its own (Appendix B) signs, where J2 is plotted as -q2: here J2
    is [-46, +16] (ulnar deviation is negative). J3 (about +x, flexion positive) was cut to
    159 deg on the extension side ("except for the extension movement"): [-87, +72].
    """

    lower_deg: tuple = (-110.0, -46.0, -87.0)
    upper_deg: tuple = (110.0, 16.0, 72.0)

    def __post_init__(self):
        lo, hi = np.asarray(self.lower_deg, float), np.asarray(self.upper_deg, float)
        if lo.shape != (3,) or hi.shape != (3,) or np.any(hi <= lo):
            raise WexosParameterError("device_ranges", f"need 3 lower < upper values, got {lo}, {hi}")

    @property
    def lower(self) -> np.ndarray:
        return np.radians(np.asarray(self.lower_deg, float))

    @property
    def upper(self) -> np.ndarray:
        return np.radians(np.asarray(self.upper_deg, float))

    def span_deg(self) -> np.ndarray:
        return np.asarray(self.upper_deg, float) - np.asarray(self.lower_deg, float)

    def contains(self, q, tol: float = 1e-9) -> bool:
        q = np.asarray(q, float)
        return bool(np.all(q >= self.lower - tol) and np.all(q <= self.upper + tol))


@dataclass
class WexosKinematics:
    """Forward / inverse maps between W-EXOS joints q (rad) and the wrist orientation."""

    gamma1_deg: float = GAMMA1_DEG
    gamma2_deg: float = GAMMA2_DEG
    ranges: DeviceRanges = field(default_factory=DeviceRanges)

    def __post_init__(self):
        self.axes = joint_axes(self.gamma1_deg, self.gamma2_deg)

    # ---- forward ---------------------------------------------------------------------
    def forward(self, q) -> np.ndarray:
        """R(q) = exp(q1 a1) exp(q2 a2) exp(q3 a3), 3x3 (seed 001 §4.4.1, Appendix B)."""
        q = _vec3(q, "joint_position")
        a = self.axes
        return rotation(a[0], q[0]) @ rotation(a[1], q[1]) @ rotation(a[2], q[2])

    def forward_wrist_angles(self, q) -> np.ndarray:
        """[PS, RUD, FE] (rad) of the handle orientation for joints q (rad)."""
        return wrist_angles(self.forward(q))

    def jacobian(self, q) -> np.ndarray:
        """Spatial angular-velocity Jacobian: omega = J(q) qdot, columns = current joint axes."""
        q = _vec3(q, "joint_position")
        a = self.axes
        r1 = rotation(a[0], q[0])
        r12 = r1 @ rotation(a[1], q[1])
        return np.column_stack([a[0], r1 @ a[1], r12 @ a[2]])

    # ---- inverse ---------------------------------------------------------------------
    def inverse_solutions(self, R) -> list:
        """All joint solutions (<= 2, each wrapped to (-pi, pi]) with forward(q) = R.

        Paden-Kahan subproblem 2 on p = a3, target R a3 about (a1, a2), then subproblem 1
        about a3. Raises `UnreachableOrientation` when the handle direction is within
        gamma1 of the J1 axis.
        """
        R = np.asarray(R, dtype=float)
        if R.shape != (3, 3) or not np.all(np.isfinite(R)):
            raise WexosParameterError("orientation", "expected a finite 3x3 rotation matrix")
        if np.abs(R.T @ R - np.eye(3)).max() > 1e-6 or np.linalg.det(R) < 0:
            raise WexosParameterError("orientation", "not a rotation matrix (R^T R != I or det < 0)")
        w1, w2, w3 = self.axes
        p, t = w3, R @ w3
        c = float(w1 @ w2)
        den = c * c - 1.0
        alpha = (c * (w2 @ p) - w1 @ t) / den
        beta = (c * (w1 @ t) - w2 @ p) / den
        cr = np.cross(w1, w2)
        g2 = (p @ p - alpha**2 - beta**2 - 2.0 * alpha * beta * c) / (cr @ cr)
        if g2 < -1e-9:
            ang = np.degrees(np.arccos(np.clip(abs(t @ w1), -1.0, 1.0)))
            raise UnreachableOrientation(
                f"handle axis R a3 is {ang:.2f} deg from the J1 axis; the chain needs more than "
                f"{90.0 - np.degrees(np.arccos(np.clip(abs(c), 0, 1))):.2f} deg")
        gammas = [0.0] if g2 <= 1e-14 else [np.sqrt(g2), -np.sqrt(g2)]
        sols = []
        for gm in gammas:
            z = alpha * w1 + beta * w2 + gm * cr
            q2 = _subproblem1(w2, p, z)
            q1 = _subproblem1(w1, z, t)
            r12 = rotation(w1, q1) @ rotation(w2, q2)
            rem = r12.T @ R  # = exp(q3 a3)
            v = np.cross(w3, [1.0, 0.0, 0.0])
            v /= np.linalg.norm(v)
            q3 = _subproblem1(w3, v, rem @ v)
            sols.append(wrap_angle(np.array([q1, q2, q3])))
        return sols

    def inverse(self, R, q_ref=None, enforce_ranges: bool = True) -> np.ndarray:
        """The solution closest to `q_ref` (default 0), inside the device ranges if asked.

        Raises `UnreachableOrientation` outside the reachable set and `OutOfDeviceRange`
        when no solution lies inside `self.ranges`.
        """
        sols = self.inverse_solutions(R)
        ref = np.zeros(3) if q_ref is None else _vec3(q_ref, "q_ref")
        if enforce_ranges:
            ok = [s for s in sols if self.ranges.contains(s)]
            if not ok:
                raise OutOfDeviceRange(
                    "no inverse-kinematics solution inside the device ranges "
                    f"{list(self.ranges.lower_deg)}..{list(self.ranges.upper_deg)} deg; solutions "
                    f"{[np.round(np.degrees(s), 2).tolist() for s in sols]} deg",
                    np.round(np.degrees(wrist_angles(R)), 2).tolist())
            sols = ok
        return min(sols, key=lambda s: float(np.linalg.norm(wrap_angle(s - ref))))

    def inverse_wrist_angles(self, angles, q_ref=None, enforce_ranges: bool = True) -> np.ndarray:
        """Joints (rad) for wrist angles [PS, RUD, FE] (rad): the coupling map of Fig. 4.3."""
        return self.inverse(wrist_rotation(angles), q_ref=q_ref, enforce_ranges=enforce_ranges)


def _subproblem1(w, p, q) -> float:
    """Angle (rad) about unit w rotating p onto q (their components normal to w)."""
    pp = p - w * (w @ p)
    qq = q - w * (w @ q)
    return float(np.arctan2(w @ np.cross(pp, qq), pp @ qq))


def wrist_rotation(angles) -> np.ndarray:
    """R = Rz(PS) Ry(RUD) Rx(FE) for wrist angles [PS, RUD, FE] (rad)."""
    ps, rud, fe = _vec3(angles, "wrist_angles")
    return rot_z(ps) @ rot_y(rud) @ rot_x(fe)


def wrist_angles(R) -> np.ndarray:
    """[PS, RUD, FE] (rad) of R = Rz(PS) Ry(RUD) Rx(FE); RUD in [-90, 90] deg."""
    R = np.asarray(R, dtype=float)
    rud = np.arcsin(np.clip(-R[2, 0], -1.0, 1.0))
    ps = np.arctan2(R[1, 0], R[0, 0])
    fe = np.arctan2(R[2, 1], R[2, 2])
    return np.array([ps, rud, fe])

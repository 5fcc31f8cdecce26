"""PAEXO vs. URDF shoulder angles (seed 003 §IV-A, eq. 13-16).

**The URDF shoulder rotation.** In the IIT 48-DoF human models each shoulder is three revolute
joints in series, ``<Side>Shoulder -> jSideShoulder_rotx -> <Side>UpperArm_f1 -> _roty ->
<Side>UpperArm_f2 -> _rotz -> <Side>UpperArm``, axes x, y, z, with identity joint origins
except the first one's translation (checked on the 8 reference URDFs by the tests). Hence the
orientation of the ``<Side>UpperArm`` frame in the ``<Side>Shoulder`` frame is exactly

    R = Rx(u_x) Ry(u_y) Rz(u_z)                                   (seed 003 eq. 13)

with ``u = (q[jSideShoulder_rotx], q[jSideShoulder_roty], q[jSideShoulder_rotz])`` in rad. This
``R`` ("upper arm w.r.t. shoulder") is what this module calls the URDF shoulder rotation.

**ZXY re-parametrization.** The same matrix written as ``R' = Rz(u'_z) Rx(u'_x) Ry(u'_y)``
(eq. 14, explicit entries eq. 15); the angles are recovered with the paper's formulas

    u'_x = atan2(r32, sqrt(r12^2 + r22^2))     in [-pi/2, pi/2]       (eq. 16a)
    u'_y = atan2(-r31, r33)                                          (eq. 16b)
    u'_z = atan2(-r12, r22)                                          (eq. 16c)

Gimbal lock is at ``cos u'_x = 0`` (column 2 of R' vertical), i.e. **the upper arm along the
shoulder's z axis: hanging straight down or straight up**; the arm-lowered posture is a lock
posture, so it is handled explicitly:

* ``sqrt(r12^2 + r22^2) >= NEAR_LOCK`` (1e-6): eq. 16a-c as printed (matrix round trip error
  ~ eps / cos u'_x <= 1e-10);
* ``LOCK < sqrt(...) < NEAR_LOCK``: u'_x, u'_z from eq. 16a/16c, u'_y from the residual
  ``Ry(u'_y) = (Rz(u'_z) Rx(u'_x))^T R`` (keeps the round trip at machine precision where
  eq. 16b divides two tiny numbers);
* ``sqrt(...) <= LOCK`` (1e-12, exact lock): only ``u'_y +- u'_z`` is defined; convention
  ``u'_z = 0`` and u'_y from the residual.

**Elevation angle beta.** Why ZXY: in the model the upper arm's long axis is ``-y`` of
``RightUpperArm`` and ``+y`` of ``LeftUpperArm`` (elbow at ``(0, -+L, 0)``; T-pose at q = 0).
Its direction in the shoulder frame is ``d = -+ R' e_y = -+ (-s_z c_x, c_x c_z, s_x)``, whose
vertical component is ``-+ sin u'_x`` alone: u'_x is the elevation above the shoulder's
horizontal plane, u'_z the azimuth of the elevation plane (0 = frontal/abduction plane,
+-pi/2 = sagittal/flexion plane, forward), u'_y the axial (humeral) rotation. The PAEXO
elevation angle beta is the angle between the upper arm and the shoulder frame's downward
vertical:

    beta_right = pi/2 - u'_x,    beta_left = pi/2 + u'_x            (rad, in [0, pi])

so beta = 0 with the arm lowered along the body, pi/2 with the upper arm horizontal (in any
elevation plane), pi overhead. The shoulder frame moves with ``jSideC7Shoulder_rotx`` (the
shoulder blade), as the PAEXO support structure does (seed 003 §II-E).
"""
from __future__ import annotations

import numpy as np

from ..errors import StateError

NEAR_LOCK = 1e-6
LOCK = 1e-12
SIDES = ("right", "left")


def rot_x(a: float) -> np.ndarray:
    """Elementary rotation about x by ``a`` rad."""
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(a: float) -> np.ndarray:
    """Elementary rotation about y by ``a`` rad."""
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(a: float) -> np.ndarray:
    """Elementary rotation about z by ``a`` rad."""
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _check_angles(u, field: str) -> np.ndarray:
    u = np.asarray(u, dtype=float)
    if u.shape != (3,):
        raise StateError(field, f"expected 3 angles, got shape {u.shape}")
    if not np.all(np.isfinite(u)):
        raise StateError(field, f"non-finite angle in {u.tolist()}")
    return u


def urdf_shoulder_rotation(u) -> np.ndarray:
    """R = Rx(u_x) Ry(u_y) Rz(u_z) (seed 003 eq. 13); ``u`` = URDF shoulder joint angles, rad."""
    ux, uy, uz = _check_angles(u, "u")
    return rot_x(ux) @ rot_y(uy) @ rot_z(uz)


def zxy_rotation(u_prime) -> np.ndarray:
    """R' = Rz(u'_z) Rx(u'_x) Ry(u'_y) (seed 003 eq. 14), ``u_prime = [u'_x, u'_y, u'_z]`` rad."""
    ux, uy, uz = _check_angles(u_prime, "u_prime")
    return rot_z(uz) @ rot_x(ux) @ rot_y(uy)


def zxy_matrix_eq15(u_prime) -> np.ndarray:
    """The explicit entries of R' as printed in seed 003 eq. (15)."""
    ux, uy, uz = _check_angles(u_prime, "u_prime")
    cx, sx, cy, sy, cz, sz = np.cos(ux), np.sin(ux), np.cos(uy), np.sin(uy), np.cos(uz), np.sin(uz)
    return np.array([
        [cy * cz - sx * sy * sz, -sz * cx, sy * cz + sx * cy * sz],
        [sz * cy + sx * sy * cz, cx * cz, sy * sz - sx * cy * cz],
        [-sy * cx, sx, cx * cy],
    ])


def _check_rotation(R) -> np.ndarray:
    R = np.asarray(R, dtype=float)
    if R.shape != (3, 3):
        raise StateError("R", f"expected a 3x3 matrix, got shape {R.shape}")
    if not np.all(np.isfinite(R)):
        raise StateError("R", "non-finite entry")
    if np.abs(R.T @ R - np.eye(3)).max() > 1e-6 or np.linalg.det(R) < 0.0:
        raise StateError("R", "not a rotation matrix (R^T R != I or det < 0)")
    return R


def zxy_angles(R) -> np.ndarray:
    """ZXY Euler angles ``[u'_x, u'_y, u'_z]`` (rad) of a rotation (seed 003 eq. 16a-c).

    Gimbal lock (``cos u'_x ~ 0``) handled as described in the module docstring.
    """
    R = _check_rotation(R)
    c = float(np.hypot(R[0, 1], R[1, 1]))
    ux = float(np.arctan2(R[2, 1], c))  # eq. 16a
    if c >= NEAR_LOCK:
        uy = float(np.arctan2(-R[2, 0], R[2, 2]))  # eq. 16b
        uz = float(np.arctan2(-R[0, 1], R[1, 1]))  # eq. 16c
        return np.array([ux, uy, uz])
    uz = float(np.arctan2(-R[0, 1], R[1, 1])) if c > LOCK else 0.0
    residual = (rot_z(uz) @ rot_x(ux)).T @ R  # = Ry(u'_y)
    uy = float(np.arctan2(residual[0, 2], residual[0, 0]))
    return np.array([ux, uy, uz])


def zxy_from_urdf(u) -> np.ndarray:
    """u' (ZXY, eq. 16) of the URDF shoulder rotation R(u) (eq. 13); rad."""
    return zxy_angles(urdf_shoulder_rotation(u))


def elevation_angle(u_prime, side: str) -> float:
    """PAEXO arm elevation beta (rad, [0, pi]) from the ZXY angles: pi/2 -+ u'_x (right/left)."""
    u_prime = _check_angles(u_prime, "u_prime")
    if side == "right":
        return float(np.pi / 2 - u_prime[0])
    if side == "left":
        return float(np.pi / 2 + u_prime[0])
    raise StateError("side", f"expected 'right' or 'left', got {side!r}")


def arm_direction(u_prime, side: str) -> np.ndarray:
    """Unit vector of the upper arm (shoulder -> elbow) in the shoulder frame: -+ R' e_y."""
    sign = -1.0 if side == "right" else 1.0
    return sign * zxy_rotation(u_prime)[:, 1]


def elevation_direction(u_prime) -> np.ndarray:
    """Unit vector, shoulder frame, perpendicular to the upper arm in its elevation plane, in the
    direction of increasing beta ("pushing the arm up"): d(arm_direction)/d(beta).

    For both sides it is ``(s_z s_x, -c_z s_x, c_x)`` (u'_z = azimuth, u'_x = elevation): defined
    everywhere, including the lowered arm (horizontal, pointing into the elevation plane u'_z).
    """
    ux, _, uz = _check_angles(u_prime, "u_prime")
    return np.array([np.sin(uz) * np.sin(ux), -np.cos(uz) * np.sin(ux), np.cos(ux)])

"""SEES kinematics (seed 001 §3.5.1, eq. 3.6-3.15): six revolute joints R0..R5.

Homogeneous transforms (mm, rad), ``A_i`` from CS_i to CS_(i-1) (eq. 3.9-3.14):

    A0 = [Rz(theta0), 0]                       A1 = [I, (0, -l1 cos theta1, -l1 sin theta1)]
    A2 = [Rx(theta2), (r1, -r3 sin theta2, r3 cos theta2)]
    A3 = [Rz(theta3), (r2 sin theta3, -r2 cos theta3, -r3)]
    A4 = [I, l4 (sin theta4, 0, cos theta4)]   A5 = [Ry(theta5), l5 (sin theta5, 0, cos theta5)]

End effector ``Q = A0 A1 A2 A3 A4 A5 [0, 0, 0, 1]`` (eq. 3.7-3.8); joint positions
``theta_i = theta_0,i + Delta theta_i`` (eq. 3.15). The identity rotations of A1 and A4 are the two
parallelogram decouplers: link 2a only translates with R1, link 4's orientation does not pass to
link 5 (R5's rotation is about the same y axis as R4's, in CS3 axes).

Frames used by the statics (the code's convention, all in GCS2 = the frame of link 2a at the R2
joint, x forward, z up): R2 axis ``x`` at the origin; R3 axis ``Rx(theta2) z`` at
``o3 = Rx(theta2) (r1, 0, r3)``; R4 axis ``Rx(theta2) Rz(theta3) y`` at
``o4 = Rx(theta2) [(r1, 0, 0) + Rz(theta3) (0, -r2, 0)]``; R5 at ``o5 = o4 + A l4 u4`` with
``A = Rx(theta2) Rz(theta3)``, ``u_i = (sin theta_i, 0, cos theta_i)``: link 4 from R4 to the
elbow R5, link 5 (forearm) from R5.
"""
from __future__ import annotations

import numpy as np

from .parameters import INITIAL_DEG, MOVEMENTS, STEPS, SeesGeometry


def rot_x(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _h(R, p) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return T


def transforms(theta, g: SeesGeometry = SeesGeometry()) -> list:
    """[A0, ..., A5] (4x4, mm) at joint positions ``theta`` = (theta0..theta5) rad (eq. 3.9-3.14)."""
    t0, t1, t2, t3, t4, t5 = (float(v) for v in theta)
    return [_h(rot_z(t0), np.zeros(3)),
            _h(np.eye(3), (0.0, -g.l1 * np.cos(t1), -g.l1 * np.sin(t1))),
            _h(rot_x(t2), (g.r1, -g.r3 * np.sin(t2), g.r3 * np.cos(t2))),
            _h(rot_z(t3), (g.r2 * np.sin(t3), -g.r2 * np.cos(t3), -g.r3)),
            _h(np.eye(3), g.l4 * np.array([np.sin(t4), 0.0, np.cos(t4)])),
            _h(rot_y(t5), g.l5 * np.array([np.sin(t5), 0.0, np.cos(t5)]))]


def end_effector(theta, g: SeesGeometry = SeesGeometry()) -> np.ndarray:
    """Q (mm, GCS) of eq. 3.7: the origin of CS6 (the wrist)."""
    A = np.eye(4)
    for Ai in transforms(theta, g):
        A = A @ Ai
    return A[:3, 3].copy()


def movement(mov: int, g: SeesGeometry = SeesGeometry(), steps: int = STEPS) -> np.ndarray:
    """(steps + 1, 6) joint positions (rad) of MOV 1-3 (Table 3.2, eq. 3.15), linear in time."""
    delta = np.deg2rad(np.asarray(MOVEMENTS[mov], dtype=float))
    start = np.deg2rad(np.array([0.0 if v is None else v for v in INITIAL_DEG]))
    start[1] = g.theta1_0
    s = np.linspace(0.0, 1.0, steps + 1)[:, None]
    return start[None, :] + s * delta[None, :]


def joint_frames(theta, g: SeesGeometry = SeesGeometry()) -> dict:
    """Joint origins (mm) and axes of R2..R5 in GCS2 (module docstring), and ``A``, u4, u5."""
    t2, t3, t4, t5 = (float(theta[i]) for i in (2, 3, 4, 5))
    R2, A = rot_x(t2), rot_x(t2) @ rot_z(t3)
    u4 = np.array([np.sin(t4), 0.0, np.cos(t4)])
    u5 = np.array([np.sin(t5), 0.0, np.cos(t5)])
    o3 = R2 @ np.array([g.r1, 0.0, g.r3])
    o4 = R2 @ (np.array([g.r1, 0.0, 0.0]) + rot_z(t3) @ np.array([0.0, -g.r2, 0.0]))
    o5 = o4 + A @ (g.l4 * u4)
    return {"o2": np.zeros(3), "o3": o3, "o4": o4, "o5": o5, "x2": np.array([1.0, 0.0, 0.0]),
            "x3": R2 @ np.array([0.0, 0.0, 1.0]), "x4": A @ np.array([0.0, 1.0, 0.0]),
            "x5": A @ np.array([0.0, 1.0, 0.0]), "R2": R2, "A": A, "u4": u4, "u5": u5}


def angles_from_arm(upper_arm_dir, forearm_dir, flexion_axis) -> tuple:
    """(theta2, theta3, theta4, theta5) rad whose links 4 and 5 point along the given upper-arm
    and forearm directions (unit, GCS2 axes), the elbow flexing about ``flexion_axis`` (unit).

    The SEES arm plane is the xz plane of ``A = Rx(theta2) Rz(theta3)``; its normal ``A e_y =
    (-sin theta3, cos theta2 cos theta3, sin theta2 cos theta3)`` is minus the elbow flexion axis
    (flexion = theta4 - theta5 > 0 turns link 5 about -y). Hence theta3 = asin(-n_x) (|theta3| <=
    90 deg), theta2 = atan2(n_z, n_y), and theta4, theta5 the in-plane angles of the two links
    from the plane's z axis.
    """
    n = -np.asarray(flexion_axis, dtype=float)
    n = n / np.linalg.norm(n)
    t3 = float(np.arcsin(np.clip(-n[0], -1.0, 1.0)))
    t2 = float(np.arctan2(n[2], n[1]))
    A = rot_x(t2) @ rot_z(t3)
    u = A.T @ np.asarray(upper_arm_dir, dtype=float)
    f = A.T @ np.asarray(forearm_dir, dtype=float)
    return t2, t3, float(np.arctan2(u[0], u[2])), float(np.arctan2(f[0], f[2]))

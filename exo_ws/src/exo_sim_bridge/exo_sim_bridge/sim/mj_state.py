"""State and generalized-force conversions between Pinocchio (case files) and MuJoCo.

Pinocchio / case convention (docs/conventions.md): ``q = [p (3, world), quat xyzw (4), s (n)]``,
``v = [v_B (3), w_B (3), ds (n)]`` with the base twist in **base** coordinates (LOCAL), and the
acceleration ``a = dv/dt`` (the free-flyer motion subspace is the identity).

MuJoCo free joint: ``qpos = [p (3), quat wxyz (4)]``, ``qvel = [pdot (3, world), w_B (3, body)]``,
``qacc = d(qvel)/dt``. With ``R`` the base orientation (world_R_base):

    qvel_lin = R v_B                          (m/s)
    qacc_lin = pddot = R (a_B + w_B x v_B)     (m/s^2, classical acceleration of the base origin)
    qvel_ang = w_B,  qacc_ang = dw_B/dt        (rad/s, rad/s^2)

Generalized forces are dual to the velocities (power is invariant):
``tau_pin_lin = R^T f_mj_lin`` (force in base coordinates), ``tau_pin_ang = tau_mj_ang``.
Joint columns are reordered by name (``SimSubject.qpos_adr`` / ``dof_adr``).
"""
from __future__ import annotations

import numpy as np
import pinocchio as pin


def quat_xyzw_to_wxyz(q: np.ndarray) -> np.ndarray:
    q = np.asarray(q, dtype=float)
    return np.concatenate([q[..., 3:4], q[..., :3]], axis=-1)


def quat_wxyz_to_xyzw(q: np.ndarray) -> np.ndarray:
    q = np.asarray(q, dtype=float)
    return np.concatenate([q[..., 1:4], q[..., 0:1]], axis=-1)


def base_rotation(q: np.ndarray) -> np.ndarray:
    """world_R_base from a Pinocchio configuration (quaternion xyzw at q[3:7])."""
    x, y, z, w = q[3:7]
    return pin.Quaternion(w, x, y, z).normalized().toRotationMatrix()


def pin_to_mj(subject, q: np.ndarray, v: np.ndarray, a: np.ndarray | None = None):
    """(qpos, qvel, qacc) for MuJoCo from Pinocchio (q, v, a); qacc is None when a is None."""
    m = subject.mj_model
    qpos = np.zeros(m.nq)
    qvel = np.zeros(m.nv)
    R = base_rotation(q)
    qpos[0:3] = q[0:3]
    qpos[3:7] = quat_xyzw_to_wxyz(q[3:7] / np.linalg.norm(q[3:7]))
    qpos[subject.qpos_adr] = q[7:]
    qvel[0:3] = R @ v[0:3]
    qvel[3:6] = v[3:6]
    qvel[subject.dof_adr] = v[6:]
    if a is None:
        return qpos, qvel, None
    qacc = np.zeros(m.nv)
    qacc[0:3] = R @ (a[0:3] + np.cross(v[3:6], v[0:3]))
    qacc[3:6] = a[3:6]
    qacc[subject.dof_adr] = a[6:]
    return qpos, qvel, qacc


def mj_force_to_pin(subject, q: np.ndarray, qfrc: np.ndarray) -> np.ndarray:
    """Generalized force (nv,) from MuJoCo's to Pinocchio's coordinates and joint order."""
    R = base_rotation(q)
    out = np.zeros(subject.mj_model.nv)
    out[0:3] = R.T @ qfrc[0:3]
    out[3:6] = qfrc[3:6]
    out[6:] = qfrc[subject.dof_adr]
    return out

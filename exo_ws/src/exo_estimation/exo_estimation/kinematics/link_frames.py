"""Batched link rotations and angular Jacobians of a set of links (the IK/velocity workhorse).

After `pin.computeJointJacobians(model, data, q)`, the angular rows of `data.J` are the world
angular Jacobian of every joint (`omega_joint = J_w[:, cols] nu`), and a link's world angular
velocity is `omega_i = (J_w * m_i) nu` with `m_i` the mask of the velocity indices of the joints
supporting the link (its ancestors). In the link frame (Pinocchio LOCAL):
`J_i^local = R_i^T J_i^w`. Evaluated for all links at once with numpy, which is what makes a
Gauss-Newton iteration on 22 links cost a few hundred microseconds in Python.

The least squares of the velocity and acceleration solves, `min sum_i w_i |(J_w m_i)_s x - r_i|^2`
over the joint columns s, never form the stacked (3k, n) matrix: with the masks 0/1,

    A^T A = (J_s^T J_s) .* C ,    C = M_s^T W M_s            (constant for a set of links)
    A^T b = sum over the 3 rows c of  J_s .* (R^T W M_s)      (R: the (k, 3) residual targets)

(`.*` elementwise; `MaskedNormalEquations`). Same normal equations as the stacked form, two
small products instead of k masked copies (measured on 3000 frames of the simulated session, same
hour: velocity solve 0.22 -> 0.15 ms, acceleration solve 0.30 -> 0.17 ms). `solve` forms and
solves them in one compiled kernel (`normal_kernels`: ~70 -> ~30 us a solve).

`log3_batch(R)`: the rotation vectors (rad) of a stack of rotation matrices (Pinocchio's log3,
vectorized; the antisymmetric-part formula, with the series near 0 and the symmetric-part
formula near pi).
"""
from __future__ import annotations

from typing import Sequence

import numpy as np
import pinocchio as pin

from exo_estimation.kinematics import normal_kernels
from exo_estimation.linalg import solve1


def log3_batch(R: np.ndarray) -> np.ndarray:
    """(k, 3) rotation vectors of (k, 3, 3) rotation matrices."""
    R9 = np.asarray(R, dtype=float).reshape(-1, 9)
    theta = np.arccos(np.clip((R9[:, 0] + R9[:, 4] + R9[:, 8] - 1.0) * 0.5, -1.0, 1.0))
    w = R9[:, _LOG_PLUS] - R9[:, _LOG_MINUS]  # (R21 - R12, R02 - R20, R10 - R01)
    if theta.max() < 1e-6 or theta.min() >= 1e-6:
        small = theta.max() < 1e-6
        factor = 0.5 + theta * theta / 12.0 if small else theta / (2.0 * np.sin(theta))
    else:
        small = theta < 1e-6
        factor = np.where(small, 0.5 + theta**2 / 12.0, theta / (2.0 * np.where(small, 1.0, np.sin(theta))))
    out = w * factor[:, None]
    if theta.max() > np.pi - 1e-4:
        for k in np.flatnonzero(theta > np.pi - 1e-4):  # rare: fall back on Pinocchio's robust log3
            out[k] = pin.log3(R9[k].reshape(3, 3))
    return out


_LOG_PLUS = np.array([7, 2, 3])
_LOG_MINUS = np.array([5, 6, 1])


class LinkFrames:
    """Rotations (k, 3, 3) and world angular Jacobians (k, 3, nv) of `links` for a data object."""

    def __init__(self, model, links: Sequence[str]):
        pm = model.model
        self.pm = pm
        self.links = tuple(links)
        self.fids = [model.link_frame_id(l) for l in self.links]
        self.joints = [int(pm.frames[f].parentJoint) for f in self.fids]
        self.placement_R = np.array([pm.frames[f].placement.rotation for f in self.fids])
        mask = np.zeros((len(self.links), pm.nv))
        for k, j in enumerate(self.joints):
            for a in pm.supports[j]:
                if a == 0:
                    continue
                jm = pm.joints[a]
                mask[k, jm.idx_v:jm.idx_v + jm.nv] = 1.0
        self.mask = mask

    def rotations(self, data) -> np.ndarray:
        """World rotations of the links (after forwardKinematics / computeJointJacobians)."""
        Rj = np.array([data.oMi[j].rotation for j in self.joints])
        return Rj @ self.placement_R

    def world_angular_jacobians(self, data) -> np.ndarray:
        """(k, 3, nv): omega_i (world) = J[k] @ nu (after computeJointJacobians)."""
        Jw = data.J[3:6, :]
        return Jw[None, :, :] * self.mask[:, None, :]


class MaskedNormalEquations:
    """`normal_equations(J_w, R)` of the links `rows` of a `LinkFrames` (module docstring): the
    damped normal matrix `(J_s^T J_s) .* C + mu I` and right-hand side over the joint columns
    (6:) for residual targets R (k, 3), world; weights w (k,) >= 0."""

    def __init__(self, frames: LinkFrames, rows, weights, damping: float, compiled: bool = True):
        M = frames.mask[np.asarray(rows, dtype=int)]
        if not np.all(M[:, :6] == 1.0):
            raise ValueError("every link must be carried by the free flyer (mask 1 on the base columns)")
        Ms = M[:, 6:]
        w = np.asarray(weights, dtype=float)
        self.WM = w[:, None] * Ms                       # (k, n)
        self.C = Ms.T @ self.WM                         # (n, n)
        self.damping = float(damping)
        self.damping_eye = self.damping * np.eye(Ms.shape[1])
        self.compiled = bool(compiled) and normal_kernels.available()  # False: numpy + LU (benchmarks)
        if self.compiled:
            normal_kernels.warm_up()

    def normal_equations(self, Jw: np.ndarray, R: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        Js = Jw[:, 6:]
        return (Js.T @ Js) * self.C + self.damping_eye, np.einsum("ca,ca->a", Js, R.T @ self.WM)

    def solve(self, Jw: np.ndarray, R: np.ndarray) -> np.ndarray:
        """The joint columns' solution G^-1 g of `normal_equations` (n,): compiled
        (`normal_kernels`, Cholesky) when Numba is there, else (or for a system the Cholesky
        refuses) numpy + LAPACK's LU."""
        if self.compiled:
            out = np.empty(self.C.shape[0])
            try:
                if normal_kernels.masked_normal_solve(Jw, R, self.WM, self.C, self.damping, out):
                    return out
            except ZeroDivisionError:  # an exactly zero pivot: not positive definite
                pass
        return solve1(*self.normal_equations(Jw, R))

"""Inverse kinematics: MVN segment orientations (+ pelvis position) -> the model's joint angles.

Seed 003 §III-A: the Xsens suit gives the segment orientations; the 48 joint angles of the
human model follow by IK. Each MVN segment is identified with the URDF link of the same name
(ingest/mvn_segments.py): the measured link orientation is `W_R_link = W_R_seg @ seg_R_link`,
with `seg_R_link` a fixed per-segment calibration rotation (identity for the fake suit and the
simulation; a calibration for a real suit).

Base: the floating base is placed from the Pelvis segment pose directly
(`W_H_base = W_H_pelvis_link @ (base_H_pelvis_link)^-1`).
Joints: Gauss-Newton / damped least squares on the orientation errors of all other segments,

    e_i(s) = log3( R_i(q)^T R_i* )        (rad, link frame)
    J_i    = angular rows of the LOCAL frame Jacobian of link i, joint columns
    (sum_i w_i J_i^T J_i + lambda I) ds = sum_i w_i J_i^T e_i ,   s <- clip(s + ds, lower, upper)

iterated until |e|_inf or |ds|_inf < `tol` (rad, default 1e-7), or until a step and the RMS
error before it are both below `step_tol` (1e-3 rad): with the quadratic convergence the
remaining error is then O(h^2) (measured 1e-8 rad on the 240 Hz test motion), and a
warm-started frame needs one iteration or `max_iter`; warm-started from the previous solution
(`SegmentIK.solve(..., q_init)`), which makes 1-3 iterations per 240 Hz frame typical.
The joint limits are enforced by projection (clipping) after each step.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np
import pinocchio as pin

from exo_estimation.errors import MeasurementError
from exo_estimation.linalg import solve1
from exo_estimation.ingest.imu_from_mvn import rotation_matrices
from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES
from exo_estimation.kinematics.link_frames import LinkFrames, log3_batch


@dataclass
class IkResult:
    q: np.ndarray            # Pinocchio configuration (nq)
    iterations: int
    residual_rad: float      # RMS orientation error (rad) at the start of the last iteration
    converged: bool


def quat_xyzw_to_matrix(q: Sequence[float]) -> np.ndarray:
    """The rotation of a (not necessarily unit) quaternion (x, y, z, w)."""
    return rotation_matrices(np.asarray(q, dtype=float), normalize=True)[0]


class SegmentIK:
    """Per-model IK workspace (Pinocchio model/data split). See the module docstring."""

    def __init__(self, model, segments: Sequence[str] = SEGMENT_NAMES,
                 segment_R_link: Mapping[str, np.ndarray] | None = None,
                 weights: Mapping[str, float] | None = None, damping: float = 1e-8,
                 max_iter: int = 30, tol: float = 1e-7, step_tol: float = 1e-3):
        self.model = model
        self.pm = model.model
        self.data = self.pm.createData()
        self.segments = tuple(segments)
        if model.base_link not in self.segments:
            raise MeasurementError("segments", f"the base link '{model.base_link}' must be one of the segments")
        self.base_index = self.segments.index(model.base_link)
        self.frames = [model.link_frame_id(s) for s in self.segments]  # raises UnknownNameError
        self.others = [k for k in range(len(self.segments)) if k != self.base_index]
        self.seg_R_link = np.array([np.asarray((segment_R_link or {}).get(s, np.eye(3)), dtype=float)
                                    for s in self.segments])
        self._calibrated = not np.array_equal(self.seg_R_link, np.broadcast_to(np.eye(3), self.seg_R_link.shape))
        self.w = np.array([float((weights or {}).get(self.segments[k], 1.0)) for k in self.others])
        self.damping, self.max_iter, self.tol = float(damping), int(max_iter), float(tol)
        self.step_tol = float(step_tol)
        self.lower, self.upper = model.joint_lower_limits(), model.joint_upper_limits()
        self.base_H_link = self.pm.frames[self.frames[self.base_index]].placement
        if self.pm.frames[self.frames[self.base_index]].parentJoint != 1:
            raise MeasurementError("segments", f"link '{model.base_link}' is not carried by the free flyer")
        self.link_frames = LinkFrames(model, [self.segments[k] for k in self.others])
        self._lam = self.damping * np.eye(model.n_joints)
        self._q_prev: np.ndarray | None = None

    def link_rotations(self, orientations_xyzw: np.ndarray) -> np.ndarray:
        """Measured link orientations `W_R_seg @ seg_R_link` (MeasurementError on bad quaternions)."""
        q = np.asarray(orientations_xyzw, dtype=float)
        if q.shape != (len(self.segments), 4) or not np.all(np.isfinite(q)):
            raise MeasurementError("orientations", f"expected {len(self.segments)} finite quaternions, got shape {q.shape}")
        n = np.linalg.norm(q, axis=1)
        if np.any(n < 0.5):
            raise MeasurementError("orientations", f"segment '{self.segments[int(np.argmin(n))]}' quaternion norm {n.min():.3g}")
        R = rotation_matrices(q, normalize=True)  # (S, 3, 3)
        return R @ self.seg_R_link if self._calibrated else R

    def solve(self, pelvis_position: Sequence[float], orientations_xyzw: np.ndarray,
              q_init: np.ndarray | None = None) -> IkResult:
        """Joint configuration from the segment orientations (in `segments` order) and the pelvis position (m)."""
        pm, d = self.pm, self.data
        Rt = self.link_rotations(orientations_xyzw)
        p = np.asarray(pelvis_position, dtype=float)
        if p.shape != (3,) or not np.all(np.isfinite(p)):
            raise MeasurementError("pelvis_position", f"expected 3 finite values, got {p}")
        W_H_base = pin.SE3(Rt[self.base_index], p) * self.base_H_link.inverse()
        q = np.array(q_init if q_init is not None else (self._q_prev if self._q_prev is not None else pin.neutral(pm)),
                     dtype=float)
        q[:3] = W_H_base.translation
        q[3:7] = pin.Quaternion(W_H_base.rotation).coeffs()
        lam = self._lam
        targets = Rt[self.others]
        sw = np.sqrt(self.w)[:, None]
        converged = False
        it = 0
        res = np.inf
        for it in range(1, self.max_iter + 1):
            pin.computeJointJacobians(pm, d, q)
            R = self.link_frames.rotations(d)
            e = log3_batch(np.transpose(R, (0, 2, 1)) @ targets)              # (k, 3) link frame
            Jw = self.link_frames.world_angular_jacobians(d)[:, :, 6:]     # (k, 3, n) world
            J = np.transpose(R, (0, 2, 1)) @ Jw                            # LOCAL
            A = (J * sw[:, :, None]).reshape(-1, J.shape[2])
            b = (e * sw).ravel()
            res = float(np.sqrt(np.mean(e * e)))
            if np.max(np.abs(e)) < self.tol:
                converged = True
                break
            ds = solve1(A.T @ A + lam, A.T @ b)  # SPD: damped normal equations (finite inputs)
            q[7:] = np.clip(q[7:] + ds, self.lower, self.upper)
            step = np.max(np.abs(ds))
            if step < self.tol or (step < self.step_tol and res < self.step_tol):
                # Gauss-Newton converges quadratically: after a step of size h from an error of
                # the same order the remaining error is O(h^2)
                converged = True
                break
        self._q_prev = q.copy()
        return IkResult(q, it, res, converged)

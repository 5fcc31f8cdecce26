"""Joint velocities consistent with the gyros: least squares through the frame Jacobians.

Seed 003 §III-A (IMU angular velocities). With the configuration q from the IK, for every
instrumented link i the world angular velocity is linear in the model velocity nu:

    omega_i = J_i^w(q) nu ,   J_i^w = angular rows of the LOCAL_WORLD_ALIGNED frame Jacobian.

The base twist (Pinocchio LOCAL, m/s and rad/s) comes from the base link: its measured
angular velocity omega_B (world) and the velocity of its origin v_B (world, MVN type 21):
`nu_base = [R_B^T v_B; R_B^T omega_B]` (base frame = Pelvis link frame). The joint rates
solve, for the other links,

    min_s_dot  sum_i w_i | J_i,s s_dot - (omega_i - J_i,b nu_base) |^2 + mu |s_dot|^2

(rad/s). Gyros (sensor frame) enter as `omega_i = W_R_sensor omega_gyro`. Links without a
measurement are left out; the 23 segments' angular velocities (type 22) make it
over-determined (66 equations, 48 unknowns).
"""
from __future__ import annotations

from typing import Mapping

import numpy as np
import pinocchio as pin

from exo_estimation.errors import MeasurementError


class JointVelocitySolver:
    """Workspace for `solve(q, base_link_velocity_w, omegas_w)`; `damping` mu in (rad/s)^-2 units of a prior."""

    def __init__(self, model, damping: float = 1e-8, weights: Mapping[str, float] | None = None):
        self.model, self.pm = model, model.model
        self.data = self.pm.createData()
        self.damping = float(damping)
        self.weights = dict(weights or {})
        self.base_fid = model.link_frame_id(model.base_link)
        if not self.pm.frames[self.base_fid].placement.isIdentity(1e-12):
            raise MeasurementError("base_link", "the base link frame must coincide with the free-flyer frame")
        self._fid = {}

    def solve(self, q: np.ndarray, base_link_velocity_w: np.ndarray,
              omegas_w: Mapping[str, np.ndarray]) -> np.ndarray:
        """Model velocity nu (nv): base twist LOCAL, then joint rates (rad/s)."""
        base = self.model.base_link
        if base not in omegas_w:
            raise MeasurementError("angular_velocity", f"no angular velocity for the base link '{base}'")
        vb = np.asarray(base_link_velocity_w, dtype=float)
        if vb.shape != (3,) or not np.all(np.isfinite(vb)):
            raise MeasurementError("base_velocity", f"expected 3 finite values, got {vb}")
        pm, d = self.pm, self.data
        pin.computeJointJacobians(pm, d, q)
        pin.updateFramePlacements(pm, d)
        R = d.oMf[self.base_fid].rotation
        nu = np.zeros(pm.nv)
        nu[:3] = R.T @ vb
        nu[3:6] = R.T @ np.asarray(omegas_w[base], dtype=float)
        rows, rhs, ws = [], [], []
        LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        for link, om in omegas_w.items():
            if link == base:
                continue
            fid = self._fid.get(link)
            if fid is None:
                fid = self._fid[link] = self.model.link_frame_id(link)
            om = np.asarray(om, dtype=float)
            if om.shape != (3,) or not np.all(np.isfinite(om)):
                raise MeasurementError(f"angular_velocity[{link}]", f"expected 3 finite values, got {om}")
            J = pin.getFrameJacobian(pm, d, fid, LWA)[3:6]
            w = np.sqrt(self.weights.get(link, 1.0))
            rows.append(w * J[:, 6:])
            rhs.append(w * (om - J[:, :6] @ nu[:6]))
        if not rows:
            raise MeasurementError("angular_velocity", "no link angular velocity besides the base")
        A = np.vstack(rows)
        b = np.concatenate(rhs)
        n = A.shape[1]
        nu[6:] = np.linalg.solve(A.T @ A + self.damping * np.eye(n), A.T @ b)
        return nu

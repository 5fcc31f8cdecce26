"""Joint and base accelerations from the streamed segment accelerations (MVN types 21/22).

Seed 003 §III-A gives the joint accelerations by differentiating the joint velocities (the
live path: `filters.CausalDifferentiator`, delayed by (N - 1)/2 periods). When the suit (or the
simulation) streams the segments' angular accelerations and the pelvis origin acceleration,
the model acceleration `a = [a_base; s_ddot]` (Pinocchio `ddq`) follows at the same stamp,
without delay, by least squares through the frame Jacobians:

    alpha_i = J_i^w(q) a + Jdot_i^w(q, nu) nu        (rad/s^2, world)

with `J_i^w` the angular rows of the WORLD (= LOCAL_WORLD_ALIGNED for the angular part) frame
Jacobian of link i and `Jdot_i^w` their time variation (`pin.computeJointJacobiansTimeVariation`).

Base (Pelvis link frame = free-flyer frame, HumanState / Pinocchio LOCAL convention): with
`R_B` the base orientation, `(v_b, w_b) = nu_base` the base twist in base coordinates, `a_B` the
classical acceleration of the pelvis origin (world, gravity not included) and `alpha_B` its
angular acceleration (world):

    a_base,lin = R_B^T a_B - w_b x v_b     (the spatial vs classical difference:
                                            a_classical = a_spatial + omega x v at the origin)
    a_base,ang = R_B^T alpha_B             (d/dt (R_B^T omega_B) = R_B^T alpha_B - w_b x w_b)

and the joint accelerations solve, over the other links (weights w_i, damping mu, rad/s^2):

    min_s_ddot  sum_i w_i | J_i,s s_ddot - (alpha_i - J_i,b a_base - Jdot_i nu) |^2 + mu |s_ddot|^2

(23 segments: 66 equations, 48 unknowns, full column rank; mu = 1e-12 only guards a singular
system: its bias is mu |s_ddot| / sigma_min^2, 1e-8 of the rates with 1e-8). Exact on exact segment kinematics (unit test
against Pinocchio forward kinematics: 1e-9).
"""
from __future__ import annotations

from typing import Sequence

import numpy as np
import pinocchio as pin

from exo_estimation.errors import MeasurementError
from exo_estimation.estimation.kinematics_terms import cross
from exo_estimation.kinematics import normal_kernels
from exo_estimation.kinematics.link_frames import LinkFrames, MaskedNormalEquations


class SegmentAccelerationSolver:
    """Workspace for `solve(q, nu, base_acceleration_w, alphas_w)` (see the module docstring)."""

    def __init__(self, model, segments: Sequence[str], damping: float = 1e-12,
                 weights: dict | None = None):
        self.model, self.pm = model, model.model
        self.data = self.pm.createData()
        self.damping = float(damping)
        self.segments = tuple(segments)
        base = model.base_link
        if base not in self.segments:
            raise MeasurementError("segments", f"the base link '{base}' must be one of the segments")
        base_fid = model.link_frame_id(base)
        if (self.pm.frames[base_fid].parentJoint != 1
                or not self.pm.frames[base_fid].placement.isIdentity(1e-12)):
            raise MeasurementError("base_link", "the base link frame must coincide with the free-flyer frame")
        self.base_index = self.segments.index(base)
        self.others = [k for k in range(len(self.segments)) if k != self.base_index]
        self.frames = LinkFrames(model, [self.segments[k] for k in self.others])
        w = np.array([float((weights or {}).get(self.segments[k], 1.0)) for k in self.others])
        self._normal = MaskedNormalEquations(self.frames, range(len(self.others)), w, self.damping)

    def use_compiled(self, on: bool) -> None:
        """Solve with `normal_kernels` (default, when Numba is there) or with numpy + LU (``False``:
        the code before the kernel, for benchmarks and tests)."""
        self._normal.compiled = bool(on) and normal_kernels.available()

    def solve(self, q: np.ndarray, nu: np.ndarray, base_acceleration_w: np.ndarray,
              alphas_w: np.ndarray) -> np.ndarray:
        """Model acceleration (nv): base [linear; angular] LOCAL spatial (d/dt of the base twist),
        then s_ddot (rad/s^2). `base_acceleration_w`: classical acceleration of the base link
        origin (3,) m/s^2, world; `alphas_w`: (S, 3) angular accelerations of `segments`, world."""
        ab = np.asarray(base_acceleration_w, dtype=float)
        al = np.asarray(alphas_w, dtype=float)
        if ab.shape != (3,) or not np.isfinite(ab).all():
            raise MeasurementError("acceleration", f"base link acceleration: expected 3 finite values, got {ab}")
        if al.shape != (len(self.segments), 3) or not np.isfinite(al).all():
            raise MeasurementError("angular_acceleration",
                                   f"expected {len(self.segments)} finite 3-vectors, got shape {al.shape}")
        pm, d = self.pm, self.data
        nu = np.asarray(nu, dtype=float)
        pin.computeJointJacobiansTimeVariation(pm, d, q, nu)   # data.J and data.dJ (WORLD)
        R = d.oMi[1].rotation
        vb, wb = nu[:3], nu[3:6]
        a = np.zeros(pm.nv)
        a[:3] = R.T @ ab - cross(wb, vb)
        a[3:6] = R.T @ al[self.base_index]
        Jw = d.J[3:6, :]
        # Jdot_i nu (k, 3): WORLD columns are the same for every link a joint supports, so the
        # link's Jacobian (and its variation) is data.J (data.dJ) masked
        bias = (self.frames.mask * nu[None, :]) @ d.dJ[3:6, :].T
        rhs = al[self.others] - (Jw[:, :6] @ a[:6])[None, :] - bias   # every link is carried by the base
        a[6:] = self._normal.solve(Jw, rhs)  # SPD: damped normal equations
        return a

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
over-determined (66 equations, 48 unknowns). The normal equations are formed without stacking
the per-link Jacobians (`link_frames.MaskedNormalEquations`; measured on 3000 frames of the
simulated 60 Hz session, before and after in the same hour: 0.22 -> 0.15 ms a solve).
"""
from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np
import pinocchio as pin

from exo_estimation.errors import MeasurementError
from exo_estimation.kinematics import normal_kernels
from exo_estimation.kinematics.link_frames import LinkFrames, MaskedNormalEquations


class JointVelocitySolver:
    """Workspace for `solve(q, base_link_velocity_w, omegas_w)`; `damping` mu regularizes s_dot."""

    def __init__(self, model, links: Sequence[str] | None = None, damping: float = 1e-8,
                 weights: Mapping[str, float] | None = None):
        self.model, self.pm = model, model.model
        self.data = self.pm.createData()
        self.damping = float(damping)
        self.weights = dict(weights or {})
        base_fid = model.link_frame_id(model.base_link)
        if not self.pm.frames[base_fid].placement.isIdentity(1e-12):
            raise MeasurementError("base_link", "the base link frame must coincide with the free-flyer frame")
        links = tuple(links) if links is not None else tuple(model.link_names)
        self.frames = LinkFrames(model, links)
        self.row = {l: k for k, l in enumerate(links)}
        self._normal: dict = {}  # (links, damping) -> MaskedNormalEquations
        self._compiled = True

    def use_compiled(self, on: bool) -> None:
        """Solve with `normal_kernels` (default, when Numba is there) or with numpy + LU (``False``:
        the code before the kernel, for benchmarks and tests), now and for every link set after."""
        self._compiled = bool(on)
        for ne in self._normal.values():
            ne.compiled = self._compiled and normal_kernels.available()

    def solve(self, q: np.ndarray, base_link_velocity_w: np.ndarray,
              omegas_w: Mapping[str, np.ndarray], damping: float | None = None) -> np.ndarray:
        """Model velocity nu (nv): base twist LOCAL, then joint rates (rad/s). `damping`
        overrides mu for this call (the tracker passes 1e-12 with all 23 segment rates: the
        system then has full column rank and mu = 1e-8 would bias s_dot by ~1e-8 relative)."""
        base = self.model.base_link
        if base not in omegas_w:
            raise MeasurementError("angular_velocity", f"no angular velocity for the base link '{base}'")
        vb = np.asarray(base_link_velocity_w, dtype=float)
        if vb.shape != (3,) or not np.isfinite(vb).all():
            raise MeasurementError("base_velocity", f"expected 3 finite values, got {vb}")
        names = [l for l in omegas_w if l != base]
        if not names:
            raise MeasurementError("angular_velocity", "no link angular velocity besides the base")
        for l in names:
            if l not in self.row:
                raise MeasurementError(f"angular_velocity[{l}]", "not a link of the solver")
        om = np.array([omegas_w[l] for l in names], dtype=float)
        if om.shape != (len(names), 3) or not np.isfinite(om).all():
            raise MeasurementError("angular_velocity", f"expected finite 3-vectors, got shape {om.shape}")
        pm, d = self.pm, self.data
        pin.computeJointJacobians(pm, d, q)
        R = d.oMi[1].rotation
        nu = np.zeros(pm.nv)
        nu[:3] = R.T @ vb
        nu[3:6] = R.T @ np.asarray(omegas_w[base], dtype=float)
        mu = self.damping if damping is None else float(damping)
        key = (tuple(names), mu)
        ne = self._normal.get(key)
        if ne is None:
            if len(self._normal) > 64:
                self._normal.clear()
            ne = self._normal[key] = MaskedNormalEquations(
                self.frames, [self.row[l] for l in names], [self.weights.get(l, 1.0) for l in names], mu,
                compiled=self._compiled)
        Jw = d.J[3:6, :]                                   # world angular rows; every link is carried
        nu[6:] = ne.solve(Jw, om - Jw[:, :6] @ nu[:6])  # by the base: same base columns; SPD (damped)
        return nu

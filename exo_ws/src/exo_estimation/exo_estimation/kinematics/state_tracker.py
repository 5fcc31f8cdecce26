"""`HumanStateTracker`: per-frame floating-base human state from the suit (seed 003 §II-B, §III-A).

Pipeline per MVN frame (one call to `update`):
1. `SegmentIK` (ik.py): base pose and joint angles s (rad) from the segment orientations and
   the pelvis position, warm-started from the previous frame extrapolated with its velocity;
   the frame is **flagged** (`HumanStateData.ik_flagged`, with the reason) when the IK did not
   converge, when a segment's weighted residual exceeds `residual_threshold_deg` (45 deg), or
   when a fitted segment points more than `direction_threshold_deg` (30 deg) away from its
   measured child segment (a wrong calibration: docs/models/human-state.md). The callers
   (`state_assembler.HumanStateAssembler`) count flagged frames and do not pass them on;
2. `JointVelocitySolver` (velocity.py): base twist (LOCAL, m/s, rad/s) and s_dot (rad/s) from
   the angular velocities (gyros rotated to world for instrumented links; the segments' type-22
   angular velocities for the others, when streamed) and the pelvis origin velocity (type 21);
   without any angular velocity, s_dot is the backward difference of s (delay half a period);
3. accelerations, `acceleration_source`:
   - "segments" (default): when the frame carries the segments' angular accelerations and the
     base link's linear acceleration (MVN types 21/22, sim_human), `SegmentAccelerationSolver`
     (acceleration.py): base acceleration (LOCAL, d/dt of the base twist) and s_ddot by least
     squares through the frame Jacobians and their time variation, at the frame's own stamp
     (`filter_delay` 0); a frame without them (or without measured angular velocities, which
     the term Jdot nu needs) falls back on the filter (next item);
   - "filter": `CausalDifferentiator` (filters.py) of [base twist; s_dot], delayed by
     `filter_delay` = (window - 1) / 2 periods (reported in HumanState.filter_delay). The filter
     is fed every frame in both modes, so a fallback frame has a full window.
   `HumanStateData.acceleration_source` says which one a frame used.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np
import pinocchio as pin

from exo_estimation.errors import MeasurementError
from exo_estimation.kinematics.acceleration import SegmentAccelerationSolver
from exo_estimation.kinematics.filters import CausalDifferentiator
from exo_estimation.kinematics.ik import SegmentIK
from exo_estimation.kinematics.velocity import JointVelocitySolver


@dataclass
class HumanStateData:
    """Floating-base state at time `t` (s). Accelerations refer to `t - filter_delay`."""

    t: float
    base_position: np.ndarray        # (3,) m, world
    base_orientation_xyzw: np.ndarray  # (4,)
    base_twist: np.ndarray           # (6,) [v; omega] LOCAL, m/s, rad/s
    base_acceleration: np.ndarray    # (6,) d/dt base_twist, m/s^2, rad/s^2
    position: np.ndarray             # (n,) rad
    velocity: np.ndarray             # (n,) rad/s
    acceleration: np.ndarray         # (n,) rad/s^2
    filter_delay: float              # s
    ik_iterations: int = 0
    ik_residual_rad: float = 0.0
    acceleration_source: str = "filter"   # "segments" | "filter" (this frame)
    ik_converged: bool = True
    ik_flagged: bool = False
    ik_flag_reason: str = ""
    ik_flag_kind: str = ""          # the reason without its numbers (for counting)
    ik_segment_residual_rad: np.ndarray | None = None  # weighted residual per `HumanStateTracker.fitted` segment
    ik_direction_error_rad: np.ndarray | None = None   # per `HumanStateTracker.directed` segment

    @property
    def q(self) -> np.ndarray:
        return np.concatenate([self.base_position, self.base_orientation_xyzw, self.position])

    @property
    def nu(self) -> np.ndarray:
        return np.concatenate([self.base_twist, self.velocity])


ACCELERATION_SOURCES = ("segments", "filter")
RESIDUAL_THRESHOLD_DEG = 45.0
DIRECTION_THRESHOLD_DEG = 30.0


class HumanStateTracker:
    def __init__(self, model, segments: Sequence[str], rate_hz: float = 240.0, window: int = 5,
                 segment_R_link: Mapping[str, np.ndarray] | None = None, ik_tol: float = 1e-7,
                 ik_max_iter: int = 30, acceleration_source: str = "segments",
                 residual_threshold_deg: float = RESIDUAL_THRESHOLD_DEG,
                 direction_threshold_deg: float = DIRECTION_THRESHOLD_DEG):
        if acceleration_source not in ACCELERATION_SOURCES:
            raise MeasurementError("acceleration_source",
                                   f"expected one of {ACCELERATION_SOURCES}, got '{acceleration_source}'")
        self.model = model
        self.acceleration_source = acceleration_source
        for name, v in (("residual_threshold_deg", residual_threshold_deg), ("direction_threshold_deg", direction_threshold_deg)):
            if not float(v) > 0:
                raise MeasurementError(name, f"must be > 0 deg, got {v}")
        self.residual_threshold = np.radians(float(residual_threshold_deg))
        self.direction_threshold = np.radians(float(direction_threshold_deg))
        self.ik = SegmentIK(model, segments, segment_R_link, tol=ik_tol, max_iter=ik_max_iter)
        self.fitted, self.directed = self.ik.fitted, self.ik.directed
        self.vel = JointVelocitySolver(model, segments)
        self.acc = SegmentAccelerationSolver(model, segments)
        self.diff = CausalDifferentiator(window, rate_hz)
        self.segments = tuple(segments)
        self._prev: tuple[float, np.ndarray] | None = None
        self._prev_nu: np.ndarray | None = None

    def reset(self) -> None:
        self.diff.reset()
        self._prev = None
        self._prev_nu = None
        self.ik.reset()

    def set_calibration(self, segment_R_link: Mapping[str, np.ndarray] | None) -> None:
        """Use new segment-to-link rotations from the next frame on (kinematics/calibration.py)."""
        self.ik.set_calibration(segment_R_link)

    def update(self, t: float, positions: np.ndarray, orientations_xyzw: np.ndarray,
               base_velocity_w: np.ndarray | None = None,
               omegas_w: Mapping[str, np.ndarray] | None = None,
               base_acceleration_w: np.ndarray | None = None,
               alphas_w: np.ndarray | None = None) -> HumanStateData:
        """One frame: segment positions (S,3) m and orientations (S,4) in `segments` order;
        optional: the base link origin velocity (3,) m/s, world, the link angular velocities
        {link: (3,)} rad/s, world, the base link origin classical acceleration (3,) m/s^2, world,
        gravity not included, and the segment angular accelerations (S,3) rad/s^2, world."""
        positions = np.asarray(positions, dtype=float)
        q_init = None
        if self._prev is not None and self._prev_nu is not None and t > self._prev[0]:
            # warm start extrapolated with the last velocity: the IK then needs ~1 step
            q_init = pin.integrate(self.model.model, self._prev[1], self._prev_nu * (t - self._prev[0]))
        r = self.ik.solve(positions[self.ik.base_index], orientations_xyzw, q_init,
                          positions=positions if positions.shape == (len(self.segments), 3) else None)
        q = r.q
        reason = kind = ""
        if not r.converged:
            reason = kind = f"IK did not converge in {self.ik.max_iter} iterations"
        else:
            k = int(np.argmax(r.weighted_segment_residual_rad))
            if r.weighted_segment_residual_rad[k] > self.residual_threshold:
                kind = f"segment {self.fitted[k]}: IK residual above {np.degrees(self.residual_threshold):.0f} deg"
                reason = f"{kind} ({np.degrees(r.weighted_segment_residual_rad[k]):.1f} deg)"
            elif r.direction_error_rad is not None and len(r.direction_error_rad):
                k = int(np.argmax(r.direction_error_rad))
                if r.direction_error_rad[k] > self.direction_threshold:
                    kind = (f"segment {self.directed[k]}: points more than {np.degrees(self.direction_threshold):.0f} deg "
                            "away from its measured child segment (calibration?)")
                    reason = f"{kind} ({np.degrees(r.direction_error_rad[k]):.1f} deg)"
        if omegas_w and base_velocity_w is not None:
            full = all(seg in omegas_w for seg in self.segments)
            nu = self.vel.solve(q, base_velocity_w, omegas_w, damping=1e-12 if full else None)
        elif self._prev is not None:
            t0, q0 = self._prev
            if t <= t0:
                raise MeasurementError("stamp", f"time {t} does not increase (last {t0})")
            nu = pin.difference(self.model.model, q0, q) / (t - t0)
        else:
            nu = np.zeros(self.model.nv)
        self._prev = (t, q.copy())
        self._prev_nu = nu.copy()
        self.diff.push(t, nu)  # the filter's window stays filled for a frame that needs it
        if (self.acceleration_source == "segments" and base_acceleration_w is not None and alphas_w is not None
                and omegas_w and base_velocity_w is not None):
            acc = self.acc.solve(q, nu, base_acceleration_w, alphas_w)
            source, delay = "segments", 0.0
        else:
            acc = self.diff.value()
            source, delay = "filter", self.diff.delay
        return HumanStateData(t, q[:3].copy(), q[3:7].copy(), nu[:6], acc[:6], q[7:].copy(), nu[6:], acc[6:],
                              delay, r.iterations, r.residual_rad, source, r.converged, bool(reason), reason, kind,
                              r.weighted_segment_residual_rad, r.direction_error_rad)

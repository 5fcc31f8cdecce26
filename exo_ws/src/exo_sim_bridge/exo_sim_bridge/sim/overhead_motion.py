"""Prescribed kinematics of the overhead pointing task (seed 003 §III).

The motion is the solution of a second-order differential inverse kinematics (an acceleration-
level, weighted least-norm resolution, integrated with RK4 on the configuration Lie group):

    a = argmin ||a - a_post||_W^2   s.t.   J_h a = xdd_h - Jdot_h v + feedback     (hard tasks)

- hard tasks (exact at the acceleration level at every sample, with PD feedback on the position
  error so nothing drifts): both feet fixed (6-D each, the sole flat on the floor), tool tip on
  its reference (3-D, minimum-jerk from the start point to the target, ``min_jerk``), left-hand
  contact point fixed on the screen frame (3-D);
- soft posture task: the standing reference of ``task_geometry`` plus a smooth trunk and head
  posture variation (random per trial, seeded, amplitude ``posture_variation`` rad) and an
  optional light sway of the pelvis (``sway_amplitude`` m at ``sway_frequency`` Hz).

So ``(q, v, a)`` at every sample are mutually consistent (``a`` is the exact time derivative of
``v`` along the integrated trajectory and ``v`` the derivative of ``q`` up to the integrator's
error), and the feet have zero velocity and acceleration: the floating-base state satisfies the
contact constraints of seed 003 eq. (3)-(4). Units: m, rad, s.

Two target modes: ``BuiltinSequence`` (trials over the 4 start points, seeded order: move to the
start point, pause, reach the target, dwell 2 s) and ``TargetFollower`` (targets given from
outside, e.g. the game's ``game/target``, each reached by a minimum-jerk motion from the
current reference state).
"""
from __future__ import annotations

import bisect
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np
import pinocchio as pin

from exo_sim_bridge.errors import MotionSolveError, SimParameterError
from exo_sim_bridge.sim.min_jerk import QuinticSegment
from exo_sim_bridge.sim.task_geometry import TaskGeometry

TRUNK_JOINTS = ("jL5S1_roty", "jL4L3_roty", "jL1T12_roty", "jT9T8_roty", "jT9T8_rotx", "jT9T8_rotz")
HEAD_JOINTS = ("jT1C7_roty", "jC1Head_roty", "jC1Head_rotx")
DWELL_S = 2.0  # seed 003 §III


@dataclass
class MotionFrame:
    """One sample: Pinocchio (q, v, a) and the tool-tip reference (world, m)."""

    t: float
    q: np.ndarray
    v: np.ndarray
    a: np.ndarray
    tip_ref: np.ndarray
    trial: int = -1
    phase: str = ""


class BuiltinSequence:
    """Trials of seed 003 §III: for each, go to a start point, pause, reach the target, dwell.

    ``order`` is the sequence of start-point indices (default: seeded random order, each of the 4
    start points in turn). Durations in s: ``reach_duration`` (as fast as possible: 0.8 s),
    ``return_duration`` (target -> next start point), ``pause`` at the start point.
    """

    def __init__(self, geometry: TaskGeometry, n_trials: int = 8, *, reach_duration: float = 0.8,
                 return_duration: float = 1.2, pause: float = 0.4, dwell: float = DWELL_S,
                 seed: int = 0, order: Sequence[int] | None = None) -> None:
        if n_trials < 1:
            raise SimParameterError("n_trials", f"must be >= 1, got {n_trials}")
        for name, val in (("reach_duration", reach_duration), ("return_duration", return_duration),
                          ("dwell", dwell)):
            if not np.isfinite(val) or val <= 0:
                raise SimParameterError(name, f"must be > 0 s, got {val}")
        if pause < 0:
            raise SimParameterError("pause", f"must be >= 0 s, got {pause}")
        rng = np.random.default_rng(seed)
        if order is None:
            order = np.concatenate([rng.permutation(4) for _ in range((n_trials + 3) // 4)])[:n_trials]
        self.order = [int(k) for k in order]
        for k in self.order:
            if not 0 <= k < len(geometry.start_points):
                raise SimParameterError("order", f"start point index {k} outside 0..3")
        self.geometry = geometry
        self.segments: list[tuple[float, QuinticSegment, int, str]] = []
        t = 0.0
        pos = geometry.start_points[self.order[0]]
        self.start = pos.copy()
        for i, k in enumerate(self.order):
            sp = geometry.start_points[k]
            if i > 0:
                self.segments.append((t, QuinticSegment.between(t, return_duration, pos, sp), i, "return"))
                t += return_duration
            t += pause
            self.segments.append((t, QuinticSegment.between(t, reach_duration, sp, geometry.target), i, "reach"))
            t += reach_duration + dwell
            pos = geometry.target
        self.duration = t
        self._starts = [s[0] for s in self.segments]

    def reference(self, t: float):
        """(x, xd, xdd, trial, phase) of the tool tip at time t."""
        k = bisect.bisect_right(self._starts, t) - 1
        if k < 0:
            z = np.zeros(3)
            return self.start.copy(), z, z.copy(), 0, "pause"
        _, seg, i, ph = self.segments[k]
        x, xd, xdd = seg(t)
        if t >= seg.end_time:
            ph = "dwell" if ph == "reach" else "pause"
        return x, xd, xdd, i, ph


class TargetFollower:
    """Targets from outside: ``set_target(point, t)`` starts a minimum-jerk motion to it.

    The new segment starts from the current reference state (position, velocity, acceleration),
    so re-targeting mid-motion keeps the reference C2. Every point is checked for reach.
    """

    def __init__(self, geometry: TaskGeometry, start=None, *, reach_duration: float = 0.8) -> None:
        if not np.isfinite(reach_duration) or reach_duration <= 0:
            raise SimParameterError("reach_duration", f"must be > 0 s, got {reach_duration}")
        self.geometry = geometry
        self.reach_duration = float(reach_duration)
        self.start = np.array(geometry.start_points[0] if start is None else start, dtype=float)
        geometry.check_reachable(self.start, "start")
        self._seg: QuinticSegment | None = None
        self._n = 0

    def set_target(self, point, t: float) -> None:
        self.geometry.check_reachable(point, "target")
        x, xd, xdd, _, _ = self.reference(t)
        self._seg = QuinticSegment.between(t, self.reach_duration, x, np.asarray(point, float), xd, xdd)
        self._n += 1

    def reference(self, t: float):
        if self._seg is None:
            z = np.zeros(3)
            return self.start.copy(), z, z.copy(), self._n - 1, "wait"
        x, xd, xdd = self._seg(t)
        return x, xd, xdd, self._n - 1, "reach" if t < self._seg.end_time else "dwell"


@dataclass
class PostureVariation:
    """Smooth trunk/head joint offsets (rad) per trial and a pelvis sway (m), all seeded."""

    amplitude: float = 0.05
    sway_amplitude: float = 0.01
    sway_frequency: float = 0.2
    period: float = 4.0
    seed: int = 0
    _cache: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not np.isfinite(self.amplitude) or not 0 <= self.amplitude <= 0.3:
            raise SimParameterError("posture_variation", f"must be in [0, 0.3] rad, got {self.amplitude}")
        if not np.isfinite(self.sway_amplitude) or not 0 <= self.sway_amplitude <= 0.05:
            raise SimParameterError("sway_amplitude", f"must be in [0, 0.05] m, got {self.sway_amplitude}")
        if not np.isfinite(self.sway_frequency) or self.sway_frequency <= 0:
            raise SimParameterError("sway_frequency", f"must be > 0 Hz, got {self.sway_frequency}")

    def _offsets(self, k: int, n: int) -> np.ndarray:
        if k not in self._cache:
            rng = np.random.default_rng([self.seed, k])
            self._cache[k] = self.amplitude * rng.uniform(-1.0, 1.0, n) if k > 0 else np.zeros(n)
        return self._cache[k]

    def joint_offsets(self, t: float, n: int):
        """(offset, rate, acceleration) of the n trunk/head joints: min-jerk between knots."""
        k = int(t // self.period)
        u = (t - k * self.period) / self.period
        s = 10 * u**3 - 15 * u**4 + 6 * u**5
        ds = (30 * u**2 - 60 * u**3 + 30 * u**4) / self.period
        dds = (60 * u - 180 * u**2 + 120 * u**3) / self.period**2
        a, b = self._offsets(k, n), self._offsets(k + 1, n)
        return a + (b - a) * s, (b - a) * ds, (b - a) * dds

    def sway(self, t: float):
        """(position, velocity, acceleration) of the pelvis sway, world x and y."""
        w = 2 * np.pi * self.sway_frequency
        A = self.sway_amplitude
        p = A * np.array([np.sin(w * t), 0.5 * np.sin(0.5 * w * t)])
        v = A * np.array([w * np.cos(w * t), 0.25 * w * np.cos(0.5 * w * t)])
        acc = A * np.array([-w**2 * np.sin(w * t), -0.125 * w**2 * np.sin(0.5 * w * t)])
        return p, v, acc


class OverheadMotion:
    """Integrates the prescribed motion; ``step()`` returns the next ``MotionFrame``.

    ``rate`` (Hz) is the output rate, ``substeps`` RK4 steps per output sample. Gains (1/s^2,
    1/s): hard tasks ``kp_task``/``kd_task``, posture ``kp_posture``/``kd_posture``.
    """

    def __init__(self, subject, geometry: TaskGeometry, planner, *, rate: float = 60.0,
                 substeps: int = 4, variation: PostureVariation | None = None,
                 kp_task: float = 400.0, kd_task: float = 40.0,
                 kp_posture: float = 25.0, kd_posture: float = 10.0) -> None:
        if not np.isfinite(rate) or rate <= 0:
            raise SimParameterError("rate", f"must be > 0 Hz, got {rate}")
        if substeps < 1:
            raise SimParameterError("substeps", f"must be >= 1, got {substeps}")
        self.subject, self.geometry, self.planner = subject, geometry, planner
        self.rate, self.substeps = float(rate), int(substeps)
        self.variation = variation or PostureVariation()
        self.kp, self.kd, self.kpp, self.kdp = kp_task, kd_task, kp_posture, kd_posture
        h = subject.human
        self.model = pin.Model(h.model)
        m = self.model
        hand_f = h.link_frame_id("RightHand")
        lh_f = h.link_frame_id("LeftHand")
        self.f_tip = m.addFrame(pin.Frame("sim_tool_tip", m.frames[hand_f].parentJoint, hand_f,
                                          m.frames[hand_f].placement * pin.SE3(np.eye(3), subject.tool.tip),
                                          pin.FrameType.OP_FRAME))
        self.f_lh = m.addFrame(pin.Frame("sim_left_hand_contact", m.frames[lh_f].parentJoint, lh_f,
                                         m.frames[lh_f].placement * pin.SE3(np.eye(3), geometry.left_hand_link_point),
                                         pin.FrameType.OP_FRAME))
        self.f_feet = [m.getFrameId(f) for f in ("LeftFoot", "RightFoot")]
        self.feet_ref = [geometry.feet["LeftFoot"], geometry.feet["RightFoot"]]
        self.data = m.createData()
        self.var_idx = np.array([6 + h.joint_indices([j])[0] for j in TRUNK_JOINTS + HEAD_JOINTS])
        W = np.ones(m.nv)
        W[:6] = 10.0  # keep the pelvis near its reference: the legs do the work of the sway
        W[self.var_idx] = 5.0
        self.Winv = 1.0 / W
        self.t = 0.0
        self.q = self._initial_configuration()
        self.v = np.zeros(m.nv)

    # ----------------------------------------------------------------- references
    def _posture(self, t: float):
        """(q_ref, v_ref, a_ref) of the soft posture task."""
        n = len(self.var_idx)
        off, doff, ddoff = self.variation.joint_offsets(t, n)
        sp, sv, sa = self.variation.sway(t)
        dq = np.zeros(self.model.nv)
        vr = np.zeros(self.model.nv)
        ar = np.zeros(self.model.nv)
        dq[:2], vr[:2], ar[:2] = sp, sv, sa  # the reference base orientation is the identity
        dq[self.var_idx], vr[self.var_idx], ar[self.var_idx] = off, doff, ddoff
        return pin.integrate(self.model, self.geometry.q_standing, dq), vr, ar

    # ----------------------------------------------------------------- initial IK
    def _initial_configuration(self) -> np.ndarray:
        """Position IK at t = 0 (Gauss-Newton on the hard tasks, posture in the null space)."""
        m, d = self.model, self.data
        q = self.geometry.q_standing.copy()
        x0 = self.planner.reference(0.0)[0]
        qref = self._posture(0.0)[0]
        for _ in range(200):
            pin.computeJointJacobians(m, d, q)
            pin.updateFramePlacements(m, d)
            J, e = self._position_errors(q, x0)
            post = pin.difference(m, q, qref)
            dq = self._project(J, -e, 0.5 * post)
            q = pin.integrate(m, q, dq)
            if np.linalg.norm(e) < 1e-11:
                break
        else:
            raise MotionSolveError(f"initial IK did not converge (task error {np.linalg.norm(e):.2e} m): "
                                   f"start point {np.round(x0, 3).tolist()} not reachable with fixed feet")
        return q

    def _position_errors(self, q, x_tip):
        d = self.data
        rows, errs = [], []
        for fid, ref in zip(self.f_feet, self.feet_ref):
            rows.append(pin.getFrameJacobian(self.model, d, fid, pin.LOCAL))
            errs.append(pin.log6(ref.inverse() * d.oMf[fid]).vector)
        for fid, ref in ((self.f_tip, x_tip), (self.f_lh, self.geometry.left_hand_point)):
            rows.append(pin.getFrameJacobian(self.model, d, fid, pin.LOCAL_WORLD_ALIGNED)[:3])
            errs.append(d.oMf[fid].translation - ref)
        return np.vstack(rows), np.concatenate(errs)

    def _project(self, J, b, x_ref):
        """argmin ||x - x_ref||_W s.t. J x = b (weighted least norm)."""
        JW = J * self.Winv
        A = JW @ J.T
        lam = np.linalg.solve(A + 1e-12 * np.eye(len(A)), b - J @ x_ref)
        return x_ref + JW.T @ lam

    # ----------------------------------------------------------------- dynamics of the reference
    def acceleration(self, t: float, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        m, d = self.model, self.data
        x, xd, xdd, _, _ = self.planner.reference(t)
        pin.forwardKinematics(m, d, q, v, np.zeros(m.nv))
        pin.computeJointJacobians(m, d, q)
        pin.updateFramePlacements(m, d)
        rows, rhs = [], []
        for fid, ref in zip(self.f_feet, self.feet_ref):
            J = pin.getFrameJacobian(m, d, fid, pin.LOCAL)
            drift = pin.getFrameAcceleration(m, d, fid, pin.LOCAL).vector
            err = pin.log6(ref.inverse() * d.oMf[fid]).vector
            rows.append(J)
            rhs.append(-drift - self.kp * err - self.kd * (J @ v))
        for fid, (p, pd, pdd) in ((self.f_tip, (x, xd, xdd)),
                                  (self.f_lh, (self.geometry.left_hand_point, np.zeros(3), np.zeros(3)))):
            J = pin.getFrameJacobian(m, d, fid, pin.LOCAL_WORLD_ALIGNED)[:3]
            drift = pin.getFrameClassicalAcceleration(m, d, fid, pin.LOCAL_WORLD_ALIGNED).linear
            err = d.oMf[fid].translation - p
            rows.append(J)
            rhs.append(pdd - drift - self.kp * err - self.kd * (J @ v - pd))
        qr, vr, ar = self._posture(t)
        a_post = ar + self.kpp * pin.difference(m, q, qr) + self.kdp * (vr - v)
        return self._project(np.vstack(rows), np.concatenate(rhs), a_post)

    def _rk4(self, t, q, v, h):
        m = self.model
        a1 = self.acceleration(t, q, v)
        q2, v2 = pin.integrate(m, q, 0.5 * h * v), v + 0.5 * h * a1
        a2 = self.acceleration(t + 0.5 * h, q2, v2)
        q3, v3 = pin.integrate(m, q, 0.5 * h * v2), v + 0.5 * h * a2
        a3 = self.acceleration(t + 0.5 * h, q3, v3)
        q4, v4 = pin.integrate(m, q, h * v3), v + h * a3
        a4 = self.acceleration(t + h, q4, v4)
        dq = h / 6.0 * (v + 2 * v2 + 2 * v3 + v4)
        dv = h / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4)
        return pin.integrate(m, q, dq), v + dv

    def current(self) -> MotionFrame:
        a = self.acceleration(self.t, self.q, self.v)
        x, _, _, trial, phase = self.planner.reference(self.t)
        return MotionFrame(self.t, self.q.copy(), self.v.copy(), a, x, trial, phase)

    def step(self) -> MotionFrame:
        """Advance by one output period and return the new sample."""
        h = 1.0 / (self.rate * self.substeps)
        for _ in range(self.substeps):
            self.q, self.v = self._rk4(self.t, self.q, self.v, h)
            self.t += h
        if not (np.all(np.isfinite(self.q)) and np.all(np.isfinite(self.v))):
            raise MotionSolveError(f"the motion diverged at t = {self.t:.3f} s")
        return self.current()

    def run(self, n_samples: int) -> list[MotionFrame]:
        """The first ``n_samples`` samples, t = 0, 1/rate, ..."""
        frames = [self.current()]
        while len(frames) < n_samples:
            frames.append(self.step())
        return frames

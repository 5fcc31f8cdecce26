"""Inverse kinematics: MVN segment orientations (+ pelvis position) -> the model's joint angles.

Seed 003 §III-A: the Xsens suit gives the segment orientations; the 48 joint angles of the
human model follow by IK. Each MVN segment is identified with the URDF link of the same name
(ingest/mvn_segments.py): the measured link orientation is `R_c* = W_R_seg,c seg_R_link,c`,
with `seg_R_link` the fixed per-segment calibration (kinematics/calibration.py; identity for
the fake suit and the simulation).

Base: placed from the Pelvis segment pose directly
(`W_H_base = W_H_pelvis_link @ (base_H_pelvis_link)^-1`).

Joints, articulation by articulation from the pelvis outwards (an articulation = the 1-3
revolute joints between two segment links, e.g. `jRightElbow_roty`, `_rotz` between
`RightUpperArm` and `RightForeArm`): with the parent link already fitted (`R_p,fit`), its
joint angles `s_a` are

    s_a = argmin  sum_i w_c,i e_c,i^2 ,   e_c = log3( R_c(s_a)^T R_c* ) ,   lower <= s_a <= upper
    R_c(s_a) = R_p,fit R_rel,a(s_a)                                  (rad, link frame of c)

i.e. each segment is brought as close to its own measurement as its articulation allows, given
its parent. Decision (docs/models/human-state.md): a segment the model cannot reach (beyond a
joint limit, or a rotation the 48-DoF structure lacks) keeps its residual and does not drag its
ancestors: on real recordings the whole-body least squares of all segments at once put 6-9
joints on a limit per frame and moved the elbows by tens of degrees to absorb the residual of
the hands and clavicles. Each MVN segment carries its own tracker; a distal model error is no
evidence about the proximal segments.

Weights `w_c` (link frame): 1, except the twist about the long axis (link y) of the forearms
and hands, `twist_weight` (1e-3): the 48-DoF structure has no pronation-supination (the elbow
is a y-z chain, y about the upper arm before the flexion), so their twist is fitted only weakly
and their direction, hence the elbow flexion, exactly.

Each articulation's problem (<= 3 unknowns) is solved by the compiled bounded
Levenberg-Marquardt of `ik_kernels.solve_tree` (exact derivative of the log residual, active
set on the bounds), started from the warm start, and also from the Euler-angle decompositions
of the target in the chain's axis order on a cold start or when the warm start ends on a bound
or costs more than `RESTART_COST`; it stops, **converged**, when the largest step is below `tol`
(rad, default 1e-7), otherwise at `max_iter` iterations (not converged: `IkResult.converged`
False, flagged by the caller). The result carries each segment's residual angle `|e_c|` (rad),
its weighted residual and the joints at a limit.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np
import pinocchio as pin

from exo_estimation.errors import MeasurementError, ModelError
from exo_estimation.ingest.imu_from_mvn import rotation_matrices
from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES
from exo_estimation.kinematics import ik_kernels

#: links whose twist about their long axis (link y) the 48-DoF structure cannot produce
#: independently (no pronation-supination): weighted `twist_weight` (module docstring)
UNREPRESENTED_TWIST = {"RightForeArm": 1, "RightHand": 1, "LeftForeArm": 1, "LeftHand": 1}
TWIST_WEIGHT = 1e-3
#: an articulation whose warm-started optimum costs more than this (rad^2, (5.7 deg)^2) also tries
#: the Euler-angle starts (ik_kernels): a large residual may be a wrong basin
RESTART_COST = 1e-2
_AXES = {"JointModelRX": (1.0, 0.0, 0.0), "JointModelRY": (0.0, 1.0, 0.0), "JointModelRZ": (0.0, 0.0, 1.0)}


@dataclass
class IkResult:
    q: np.ndarray                 # Pinocchio configuration (nq)
    iterations: int               # the largest number of LM iterations of one articulation (kept start)
    residual_rad: float           # RMS of the weighted segment residuals (rad)
    converged: bool               # every articulation converged
    segment_residual_rad: np.ndarray | None = None           # |e_c| per fitted segment (`SegmentIK.fitted`), rad
    weighted_segment_residual_rad: np.ndarray | None = None  # sqrt(F_c / max w_c) per fitted segment, rad:
    #   the residual in the components the IK fits (the unrepresented twist counts `twist_weight`)
    at_limit: int = 0             # joints on a bound at the solution
    total_iterations: int = 0     # LM iterations of all articulations (all starts)
    articulation_iterations: np.ndarray | None = None  # LM iterations of the kept start, per fitted segment
    direction_error_rad: np.ndarray | None = None  # per segment of `SegmentIK.directed`: angle between the
    #   fitted link's direction to its child joint and the measured child position (with `positions`)


def quat_xyzw_to_matrix(q: Sequence[float]) -> np.ndarray:
    """The rotation of a (not necessarily unit) quaternion (x, y, z, w)."""
    return rotation_matrices(np.asarray(q, dtype=float), normalize=True)[0]


_WARM = []


def _warm_up() -> None:
    """Compile (or load from the disk cache) the kernel once per process, not on the first frame."""
    if not _WARM:
        ik_kernels.warm_up()
        _WARM.append(True)


def _axis(joint) -> tuple[float, float, float]:
    name = joint.shortname()
    if name in _AXES:
        return _AXES[name]
    if name == "JointModelRevoluteUnaligned":
        return tuple(float(x) for x in joint.extract().axis)
    raise ModelError(f"joint type {name} is not a revolute joint")


class SegmentIK:
    """Per-model IK workspace (Pinocchio model/data split). See the module docstring.

    `weights`: {segment: scalar or 3 link-frame weights} overriding the defaults (1, and
    `twist_weight` on the y axis of `UNREPRESENTED_TWIST`)."""

    def __init__(self, model, segments: Sequence[str] = SEGMENT_NAMES,
                 segment_R_link: Mapping[str, np.ndarray] | None = None,
                 weights: Mapping[str, float | Sequence[float]] | None = None,
                 max_iter: int = 30, tol: float = 1e-7, twist_weight: float = TWIST_WEIGHT):
        self.model = model
        self.pm = pm = model.model
        self.segments = tuple(segments)
        if model.base_link not in self.segments:
            raise MeasurementError("segments", f"the base link '{model.base_link}' must be one of the segments")
        self.base_index = self.segments.index(model.base_link)
        fids = [model.link_frame_id(s) for s in self.segments]  # raises UnknownNameError
        self.base_H_link = pm.frames[fids[self.base_index]].placement
        self._base_R_link = np.ascontiguousarray(self.base_H_link.rotation)
        self._base_t_link = np.ascontiguousarray(self.base_H_link.translation)
        if pm.frames[fids[self.base_index]].parentJoint != 1:
            raise MeasurementError("segments", f"link '{model.base_link}' is not carried by the free flyer")
        self.max_iter, self.tol = int(max_iter), float(tol)
        self.lower, self.upper = model.joint_lower_limits(), model.joint_upper_limits()
        self._build_articulations(fids)
        w = np.ones((len(self.fitted), 3))
        for a, s in enumerate(self.fitted):
            if s in UNREPRESENTED_TWIST:
                w[a, UNREPRESENTED_TWIST[s]] = float(twist_weight)
            if weights and s in weights:
                w[a] = np.broadcast_to(np.asarray(weights[s], dtype=float), 3)
        if np.any(w < 0) or not np.isfinite(w).all() or np.any(w.sum(axis=1) <= 0):
            raise MeasurementError("weights", "IK weights must be finite, >= 0, not all 0 for a segment")
        self.w = w
        self.set_calibration(segment_R_link)
        self._q_prev: np.ndarray | None = None
        _warm_up()

    # ------------------------------------------------------------------ model tables
    def _build_articulations(self, fids: list[int]) -> None:
        """The articulation of every non-base segment: its joints (consecutive in the model), the
        parent segment, the fixed rotations of the chain; ordered parents first."""
        pm = self.pm
        seg_of_joint = {int(pm.frames[f].parentJoint): k for k, f in enumerate(fids)}
        arts = []
        for k, f in enumerate(fids):
            if k == self.base_index:
                continue
            chain = [int(pm.frames[f].parentJoint)]
            while int(pm.parents[chain[0]]) not in seg_of_joint:
                if int(pm.parents[chain[0]]) <= 1:
                    raise ModelError(f"link '{self.segments[k]}' has no segment link above it")
                chain.insert(0, int(pm.parents[chain[0]]))
            jp = int(pm.parents[chain[0]])
            if len(chain) > 3:
                raise ModelError(f"articulation of '{self.segments[k]}' has {len(chain)} joints (at most 3)")
            idx = [pm.joints[j].idx_q - 7 for j in chain]
            if idx != list(range(idx[0], idx[0] + len(idx))):
                raise ModelError(f"joints of the articulation of '{self.segments[k]}' are not consecutive")
            arts.append((chain[-1], k, seg_of_joint[jp], chain, idx[0]))
        arts.sort()
        self.fitted = tuple(self.segments[k] for _, k, _, _, _ in arts)
        self.fitted_rows = np.array([k for _, k, _, _, _ in arts], dtype=np.int64)
        pos = {k: a for a, (_, k, _, _, _) in enumerate(arts)}
        m = len(arts)
        self._parent = np.array([-1 if p == self.base_index else pos[p] for _, _, p, _, _ in arts], dtype=np.int64)
        self._j0 = np.array([a[4] for a in arts], dtype=np.int64)
        self._k = np.array([len(a[3]) for a in arts], dtype=np.int64)
        pre, mid, post = np.zeros((m, 3, 3)), np.tile(np.eye(3), (m, 3, 1, 1)), np.zeros((m, 3, 3))
        axes, euler = np.zeros((m, 3, 3)), -np.ones((m, 3), dtype=np.int64)
        for a, (_, k, p, chain, _) in enumerate(arts):
            Fp = pm.frames[fids[p]].placement.rotation
            pre[a] = Fp.T @ pm.jointPlacements[chain[0]].rotation
            for jj, j in enumerate(chain):
                if jj:
                    mid[a, jj] = pm.jointPlacements[j].rotation
                axes[a, jj] = _axis(pm.joints[j])
            post[a] = pm.frames[fids[k]].placement.rotation
            fixed_identity = all(np.allclose(M, np.eye(3), atol=1e-12) for M in (pre[a], post[a], *mid[a]))
            coord = [int(np.argmax(axes[a, jj])) for jj in range(len(chain))]
            if fixed_identity and all(np.allclose(axes[a, jj], np.eye(3)[c]) for jj, c in enumerate(coord)) \
                    and len(set(coord)) == len(coord):
                euler[a, :len(chain)] = coord
        self._pre, self._mid, self._post, self._axes, self._euler = pre, mid, post, axes, euler
        # the first child segment of every segment that has one: its joint origin in the link frame
        pm_data = pm.createData()
        pin.framesForwardKinematics(pm, pm_data, pin.neutral(pm))
        frm, to, off = [], [], []
        for a, (_, k, p, _, _) in enumerate(arts):
            if p in frm:
                continue
            Hp, Hc = pm_data.oMf[fids[p]], pm_data.oMf[fids[k]]
            frm.append(p)
            to.append(k)
            off.append(Hp.rotation.T @ (Hc.translation - Hp.translation))
        self._dir_from, self._dir_to = np.array(frm, dtype=np.int64), np.array(to, dtype=np.int64)
        self._dir_offset = np.ascontiguousarray(off, dtype=float)
        self.directed = tuple(self.segments[k] for k in frm)
        covered = np.zeros(self.model.n_joints, dtype=bool)
        for j0, k in zip(self._j0, self._k):
            covered[j0:j0 + k] = True
        self.uncovered = tuple(n for n, c in zip(self.model.joint_names, covered) if not c)

    def set_calibration(self, segment_R_link: Mapping[str, np.ndarray] | None) -> None:
        """Replace the segment-to-link rotations (e.g. after a live calibration)."""
        self.seg_R_link = np.ascontiguousarray([np.asarray((segment_R_link or {}).get(s, np.eye(3)), dtype=float)
                                                for s in self.segments])

    def reset(self) -> None:
        """Forget the warm start (a new stream)."""
        self._q_prev = None

    def link_rotations(self, orientations_xyzw: np.ndarray) -> np.ndarray:
        """Measured link orientations `W_R_seg @ seg_R_link` (MeasurementError on bad quaternions)."""
        q = np.asarray(orientations_xyzw, dtype=float)
        if q.shape != (len(self.segments), 4) or not np.isfinite(q).all():
            raise MeasurementError("orientations", f"expected {len(self.segments)} finite quaternions, got shape {q.shape}")
        n = np.linalg.norm(q, axis=1)
        if np.any(n < 0.5):
            raise MeasurementError("orientations", f"segment '{self.segments[int(np.argmin(n))]}' quaternion norm {n.min():.3g}")
        return rotation_matrices(q, normalize=True) @ self.seg_R_link

    # ------------------------------------------------------------------ solve
    def solve(self, pelvis_position: Sequence[float], orientations_xyzw: np.ndarray,
              q_init: np.ndarray | None = None, max_iter: int | None = None, tol: float | None = None,
              positions: np.ndarray | None = None) -> IkResult:
        """Joint configuration from the segment orientations (in `segments` order) and the pelvis
        position (m). With all segment `positions` (S, 3) (m, world; not used by the fit), the
        result also says how far each fitted segment points from its measured child segment
        (`direction_error_rad`): a check of the calibration and of the fit that the orientations
        alone cannot give."""
        quats = np.ascontiguousarray(orientations_xyzw, dtype=float)
        S = len(self.segments)
        if quats.shape != (S, 4):
            raise MeasurementError("orientations", f"expected {S} finite quaternions, got shape {quats.shape}")
        p = np.asarray(pelvis_position, dtype=float)
        if p.shape != (3,) or not np.isfinite(p).all():
            raise MeasurementError("pelvis_position", f"expected 3 finite values, got {p}")
        if positions is not None:
            P = np.ascontiguousarray(positions, dtype=float)
            if P.shape != (S, 3) or not np.isfinite(P).all():
                raise MeasurementError("positions", f"expected {S} finite positions, got shape {P.shape}")
            P = P.copy()
        else:
            P = np.zeros((S, 3))
        P[self.base_index] = p
        init = q_init if q_init is not None else self._q_prev
        cold = init is None
        s = np.clip(init[7:] if init is not None else np.zeros(self.model.n_joints), self.lower, self.upper)
        m, D = len(self.fitted), len(self.directed)
        q = np.empty(self.pm.nq)
        R_fit, res, wres = np.empty((m, 3, 3)), np.empty(m), np.empty(m)
        iters, conv = np.empty((m, 2), dtype=np.int64), np.empty(m, dtype=np.bool_)
        direction = np.empty(D)
        status = ik_kernels.solve_frame(
            quats, P, positions is not None, self.seg_R_link, self.base_index, self.fitted_rows, self._base_R_link,
            self._base_t_link, self._parent, self._j0, self._k, self._pre, self._mid, self._post, self._axes,
            self._euler, self.w, self.lower, self.upper, s, self.max_iter if max_iter is None else int(max_iter),
            self.tol if tol is None else float(tol), bool(cold), RESTART_COST, self._dir_from, self._dir_to,
            self._dir_offset, q, R_fit, res, wres, iters, conv, direction)
        if status < 0:
            k = -status - 1
            raise MeasurementError("orientations", f"segment '{self.segments[k]}' quaternion "
                                                   f"{np.round(quats[k], 4).tolist()} is not a finite rotation")
        q[7:] = s
        self._q_prev = q.copy()
        at_limit = int(np.count_nonzero((s <= self.lower + 1e-9) | (s >= self.upper - 1e-9)))
        return IkResult(q, int(iters[:, 0].max()) if m else 0, float(np.sqrt(np.mean(wres * wres))) if m else 0.0,
                        bool(conv.all()), res, wres, at_limit, int(iters[:, 1].sum()), iters[:, 0],
                        direction if positions is not None else None)

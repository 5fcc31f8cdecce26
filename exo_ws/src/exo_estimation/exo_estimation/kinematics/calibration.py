"""Segment-to-link calibration: the fixed rotations `seg_R_link` between the suit's segment
frames and the model's link frames, from one calibration pose.

The IK fits the link orientations `W_R_link = W_R_seg seg_R_link` (kinematics/ik.py). The
segment frame convention of a recording is not the model's: MVN 2019 exports (MVNX v4) store
segment orientations whose identity is the model's zero pose, MVN Studio 4 exports (v3) store
ISB-style frames (an upper arm hanging down is the identity), and any suit may be mounted or
calibrated differently. The calibration measures the convention from a pose in which the
segment **positions** say where the body is (positions are world data, free of any frame
convention):

1. the link orientation of every segment in the calibration pose is the rotation that carries
   the model's offsets to its child joints (link frame, zero configuration: `d_k`) onto the
   measured child segment origins relative to its own (world: `p_child_k - p_seg`):

       W_R_link = argmin_R  sum_k | R d_k / |d_k| - (p_child_k - p_seg) / |p_child_k - p_seg| |^2

   (Kabsch/Wahba, SVD; the Pelvis has 3 children, T8 3). A segment with one child (limbs, spine)
   starts from its parent's fitted orientation with the joint between them at zero, and turns
   by the smallest rotation that brings its child onto the measured direction: its twist
   relative to the parent is taken as zero (palms down in a T-pose, facing the thighs in an
   N-pose). A segment without child joint (Head, Hands, Toes) takes its parent's orientation:
   the calibration assumes the neck-head, wrist and toe joints at zero in that pose;
2. `seg_R_link = W_R_seg^T W_R_link` with `W_R_seg` the segment orientation in that pose.

The pose may be any calibration frame of a recording stored in the convention of its normal
frames (MVNX `identity`, `tpose`, `npose`, all handled the same way; not `tpose-isb`, which is
the same pose in the ISB frames of the joint angles) or a pose the subject holds live (`human_state`'s
`~/calibrate` service averages the next frames: `average_frames`). A pose with a straight limb
leaves that limb's twist undetermined by the positions: hold a T-pose with the palms down, or an
N-pose with the palms on the thighs. On the two real exports of the conformance data the
identity/npose and tpose calibrations agree within a few degrees per segment (measured in the
tests, docs/models/human-state.md), the residual of the fit of step 1 is reported per segment.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Iterable, Sequence

import numpy as np
import pinocchio as pin

from exo_estimation.errors import MeasurementError
from exo_estimation.ingest.imu_from_mvn import rotation_matrices
from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES

#: model parent of each MVN segment (the IIT tree restricted to the 23 segment links)
SEGMENT_PARENT = {
    "L5": "Pelvis", "L3": "L5", "T12": "L3", "T8": "T12", "Neck": "T8", "Head": "Neck",
    "RightShoulder": "T8", "RightUpperArm": "RightShoulder", "RightForeArm": "RightUpperArm",
    "RightHand": "RightForeArm", "LeftShoulder": "T8", "LeftUpperArm": "LeftShoulder",
    "LeftForeArm": "LeftUpperArm", "LeftHand": "LeftForeArm", "RightUpperLeg": "Pelvis",
    "RightLowerLeg": "RightUpperLeg", "RightFoot": "RightLowerLeg", "RightToe": "RightFoot",
    "LeftUpperLeg": "Pelvis", "LeftLowerLeg": "LeftUpperLeg", "LeftFoot": "LeftLowerLeg",
    "LeftToe": "LeftFoot",
}
#: calibration frames usable for the normal frames' convention (not `tpose-isb`: that frame gives
#: the pose in the ISB segment frames, which the normal frames of an MVNX v4 file do not use)
CALIBRATION_SOURCES = ("identity", "npose", "tpose", "none")


@dataclass
class SegmentCalibration:
    """`segment_R_link` {segment: (3, 3)}; `fit_residual_deg` {segment: deg} of step 1 (0 for
    segments with fewer than two children); `source` says which pose it came from."""

    source: str
    segment_R_link: dict
    fit_residual_deg: dict = field(default_factory=dict)

    @classmethod
    def identity(cls, source: str = "none") -> "SegmentCalibration":
        return cls(source, {s: np.eye(3) for s in SEGMENT_NAMES})

    def rpy(self) -> list[float]:
        """69 roll-pitch-yaw values (rad), MVN ID order: `human_state`'s `segment_calibration_rpy`."""
        return [float(x) for s in SEGMENT_NAMES for x in pin.rpy.matrixToRpy(np.asarray(self.segment_R_link[s]))]

    @classmethod
    def from_rpy(cls, values: Sequence[float], source: str = "segment_calibration_rpy") -> "SegmentCalibration":
        v = np.asarray(values, dtype=float)
        if v.shape != (3 * len(SEGMENT_NAMES),) or not np.all(np.isfinite(v)):
            raise MeasurementError("segment_calibration_rpy", f"expected {3 * len(SEGMENT_NAMES)} finite values, got {v.size}")
        rpy = v.reshape(-1, 3)
        return cls(source, {s: pin.rpy.rpyToMatrix(*rpy[k]) for k, s in enumerate(SEGMENT_NAMES)})

    def angles_deg(self) -> dict[str, float]:
        """{segment: rotation angle of seg_R_link (deg)}: how far the convention is from identity."""
        return {s: float(np.degrees(np.linalg.norm(pin.log3(np.asarray(R))))) for s, R in self.segment_R_link.items()}

    def difference_deg(self, other: "SegmentCalibration") -> dict[str, float]:
        """{segment: angle (deg) between this calibration's seg_R_link and `other`'s}."""
        return {s: float(np.degrees(np.linalg.norm(pin.log3(np.asarray(R).T @ np.asarray(other.segment_R_link[s])))))
                for s, R in self.segment_R_link.items()}

    def to_json(self) -> str:
        """The session record: source, the 69 rpy values and the fit residuals (rad, deg)."""
        return json.dumps({"source": self.source, "segments": list(SEGMENT_NAMES), "rpy": self.rpy(),
                           "fit_residual_deg": {k: round(float(v), 4) for k, v in self.fit_residual_deg.items()}})

    @classmethod
    def from_json(cls, text: str) -> "SegmentCalibration":
        try:
            doc = json.loads(text)
            if list(doc["segments"]) != list(SEGMENT_NAMES):
                raise MeasurementError("calibration", "segment list differs from the 23 MVN segments")
            cal = cls.from_rpy(doc["rpy"], str(doc["source"]))
        except (ValueError, KeyError, TypeError) as exc:
            raise MeasurementError("calibration", f"not a calibration record: {exc}") from None
        cal.fit_residual_deg = dict(doc.get("fit_residual_deg", {}))
        return cal


def _smallest_rotation(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The rotation of least angle carrying direction a onto direction b."""
    a = a / np.linalg.norm(a)
    b = b / np.linalg.norm(b)
    axis = np.cross(a, b)
    s, c = np.linalg.norm(axis), float(a @ b)
    if s < 1e-12:
        if c > 0:
            return np.eye(3)
        perp = np.cross(a, [1.0, 0, 0] if abs(a[0]) < 0.9 else [0, 1.0, 0])
        return pin.exp3(np.pi * perp / np.linalg.norm(perp))
    return pin.exp3(axis / s * np.arctan2(s, c))


def _kabsch(d_link: np.ndarray, d_world: np.ndarray) -> tuple[np.ndarray, float]:
    """(R, rms angle residual in deg) minimizing sum |R a_k - b_k|^2 over unit directions."""
    a = d_link / np.linalg.norm(d_link, axis=1)[:, None]
    b = d_world / np.linalg.norm(d_world, axis=1)[:, None]
    U, _, Vt = np.linalg.svd(b.T @ a)
    D = np.diag([1.0, 1.0, float(np.sign(np.linalg.det(U @ Vt)))])
    R = U @ D @ Vt
    cos = np.clip(np.sum((a @ R.T) * b, axis=1), -1.0, 1.0)
    return R, float(np.degrees(np.sqrt(np.mean(np.arccos(cos) ** 2))))


class PoseCalibrator:
    """Per-model workspace: the zero-configuration child offsets of the 23 segment links."""

    def __init__(self, model):
        self.model = model
        pm = model.model
        data = pm.createData()
        pin.framesForwardKinematics(pm, data, pin.neutral(pm))
        self._R0 = {s: data.oMf[model.link_frame_id(s)].rotation.copy() for s in SEGMENT_NAMES}
        p0 = {s: data.oMf[model.link_frame_id(s)].translation.copy() for s in SEGMENT_NAMES}
        self.children = {s: [c for c, p in SEGMENT_PARENT.items() if p == s] for s in SEGMENT_NAMES}
        self.offsets = {s: np.array([self._R0[s].T @ (p0[c] - p0[s]) for c in cs]) for s, cs in self.children.items() if cs}

    def link_rotations(self, positions: np.ndarray) -> tuple[dict[str, np.ndarray], dict[str, float]]:
        """({segment: W_R_link}, {segment: fit residual deg}) in a pose given by the segment
        origin positions (23, 3) m, MVN ID order (step 1 of the module docstring)."""
        p = np.asarray(positions, dtype=float)
        if p.shape != (len(SEGMENT_NAMES), 3) or not np.all(np.isfinite(p)):
            raise MeasurementError("positions", f"expected {len(SEGMENT_NAMES)} finite positions, got shape {p.shape}")
        idx = {s: k for k, s in enumerate(SEGMENT_NAMES)}
        R, res = {}, {}
        for s in SEGMENT_NAMES:  # parents before children
            cs = self.children[s]
            par = SEGMENT_PARENT.get(s)
            # the orientation with the joint to the parent at zero (no parent: the world axes)
            pred = R[par] @ self._R0[par].T @ self._R0[s] if par else self._R0[s]
            if not cs:  # leaves: the parent's orientation (joint at zero)
                R[s], res[s] = pred, 0.0
                continue
            d_world = np.array([p[idx[c]] - p[idx[s]] for c in cs])
            if np.any(np.linalg.norm(d_world, axis=1) < 1e-6):
                raise MeasurementError("positions", f"segment '{s}' and a child segment share their origin")
            if len(cs) == 1:
                R[s] = _smallest_rotation(pred @ self.offsets[s][0], d_world[0]) @ pred
                res[s] = 0.0
            else:
                Rk, r = _kabsch(self.offsets[s], d_world)
                R[s], res[s] = Rk @ self._R0[s], r
        return R, res

    def calibrate(self, positions: np.ndarray, orientations_xyzw: np.ndarray, source: str) -> SegmentCalibration:
        """`seg_R_link = W_R_seg^T W_R_link` in the given pose (module docstring)."""
        R_link, res = self.link_rotations(positions)
        q = np.asarray(orientations_xyzw, dtype=float)
        if q.shape != (len(SEGMENT_NAMES), 4) or not np.all(np.isfinite(q)):
            raise MeasurementError("orientations", f"expected {len(SEGMENT_NAMES)} finite quaternions, got shape {q.shape}")
        n = np.linalg.norm(q, axis=1)
        if np.any(n < 0.5):
            raise MeasurementError("orientations", f"segment '{SEGMENT_NAMES[int(np.argmin(n))]}' quaternion norm {n.min():.3g}")
        R_seg = rotation_matrices(q, normalize=True)
        seg_R_link = {s: R_seg[k].T @ R_link[s] for k, s in enumerate(SEGMENT_NAMES)}
        return SegmentCalibration(source, seg_R_link, res)


def average_frames(positions: Iterable[np.ndarray], orientations_xyzw: Iterable[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Mean positions and chordal-mean orientations (xyzw) of several frames of a held pose."""
    P = np.array(list(positions), dtype=float)
    Q = np.array(list(orientations_xyzw), dtype=float)
    if len(P) == 0 or len(P) != len(Q):
        raise MeasurementError("calibration", f"{len(P)} position and {len(Q)} orientation frames")
    R = rotation_matrices(Q.reshape(-1, 4), normalize=True).reshape(Q.shape[0], Q.shape[1], 3, 3)
    out = []
    for k in range(Q.shape[1]):
        U, _, Vt = np.linalg.svd(R[:, k].mean(axis=0))
        M = U @ np.diag([1.0, 1.0, float(np.sign(np.linalg.det(U @ Vt)))]) @ Vt
        out.append(pin.Quaternion(M).coeffs())
    return P.mean(axis=0), np.array(out)


def calibration_from_mvnx(model, info, source: str) -> SegmentCalibration:
    """The calibration of a recording (`MvnxInfo`) from its calibration frame `source`
    (identity, npose, tpose, tpose-isb), or identity rotations for "none". MeasurementError
    naming the file and its calibration frames when the frame is absent."""
    if source == "none":
        return SegmentCalibration.identity("none")
    if source not in CALIBRATION_SOURCES:
        raise MeasurementError("calibration", f"'{source}' is not one of {', '.join(CALIBRATION_SOURCES)}")
    if source not in info.calibration:
        have = ", ".join(info.calibration) or "none"
        raise MeasurementError("calibration", f"{info.path or 'the recording'} has no '{source}' calibration frame "
                                              f"(its calibration frames: {have})")
    pose = info.calibration[source]
    return PoseCalibrator(model).calibrate(pose.position, pose.orientation_xyzw, source)


def default_calibration_source(info) -> str:
    """The first calibration frame the recording has, in the order identity, npose, tpose; "none" if it has none."""
    for name in ("identity", "npose", "tpose"):
        if name in info.calibration:
            return name
    return "none"


def sensor_rotations(frames, calibration: SegmentCalibration) -> dict[str, np.ndarray]:
    """{segment: link_R_sensor} of the suit's trackers, averaged over `frames` (MvnFrames with
    sensor orientations): `link_R_sensor = seg_R_link^T mean_k(W_R_seg^T W_R_sensor)` (a rigid mount)."""
    acc: dict[str, list] = {}
    for f in frames:
        if f.tracker_orientation_xyzw is None or f.tracker_segment_ids is None:
            continue
        R_seg = rotation_matrices(f.orientation_xyzw, normalize=True)
        R_sen = rotation_matrices(f.tracker_orientation_xyzw, normalize=True)
        for k, sid in enumerate(f.tracker_segment_ids):
            s = SEGMENT_NAMES[int(sid) - 1]
            row = int(np.flatnonzero(f.segment_ids == sid)[0])
            acc.setdefault(s, []).append(R_seg[row].T @ R_sen[k])
    out = {}
    for s, Rs in acc.items():
        U, _, Vt = np.linalg.svd(np.mean(Rs, axis=0))
        M = U @ np.diag([1.0, 1.0, float(np.sign(np.linalg.det(U @ Vt)))]) @ Vt
        out[s] = np.asarray(calibration.segment_R_link[s]).T @ M
    return out

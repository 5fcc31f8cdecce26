"""Xsens' own joint angles (MVNX `jointAngle`) from segment orientations: the yardstick of the IK.

MVN reports, per joint (parent segment p -> child segment c of the MVNX header's `<joints>`),
the ZXY Euler angles of the child's orientation relative to the parent in ISB-style segment
frames (y up the segment, z to the right, x forward, for both sides):

    R_rel = P (C_p^T R_p^T R_c C_c) P^T = Rz(a) Rx(b) Ry(c)                       (intrinsic Z, X, Y)
    jointAngle = (s_x b, s_y c, s_z a)  deg,  P = [[1,0,0],[0,0,1],[0,-1,0]]  (MVN axes -> ISB axes)

with `R_s` the segment -> world rotation as the file stores it and `C_s` the fixed rotation from
the file's segment frame to the ISB segment frame:
- a file with a `tpose-isb` calibration frame (MVNX v4, MVN 2018 and later) stores its segment
  orientations in MVN's T-pose frames; `C_s = R_tpose,s^T R_tpose-isb,s` (the two calibration
  frames give the same pose in both conventions);
- a file without it (MVNX v3, MVN Studio 4.x) stores them in the ISB frames already: `C_s = I`.
The last component (`a`, about the ISB z axis) is flexion/extension. Signs (`s_x, s_y, s_z`),
Xsens' anatomical conventions as the two real exports show them: `s_x = -1` for right-side
joints, `s_y = -1` for left-side joints, `s_z = -1` for the spine/neck joints, the knees and the
balls of the feet, +1 otherwise (tested to 0.01 deg against the `jointAngle` of an MVN Studio 4.2 and an MVN 2019
export: docs/models/human-state.md).

Near `|b| = 90 deg` the decomposition is singular (`a` and `c` trade off): a real elbow with a
large ISB "abduction" (b around -80 deg in an MVN 2019 export) has a `jointAngle` flexion that
jumps by 150 deg while the elbow barely moves. The comparison of the IK with these angles uses
the same decomposition on both sides, so it compares orientations, not conventions.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from exo_estimation.errors import MeasurementError
from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES

#: MVN axes (x forward, y left, z up) -> ISB axes (x forward, y up, z right)
P_ISB = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
SPINE_JOINTS = ("jL5S1", "jL4L3", "jL1T12", "jT9T8", "jT1C7", "jC1Head")


def joint_signs(label: str) -> np.ndarray:
    """(s_x, s_y, s_z) of a joint label (module docstring)."""
    s = np.ones(3)
    if "Right" in label:
        s[0] = -1.0
    if "Left" in label:
        s[1] = -1.0
    if label in SPINE_JOINTS or "Knee" in label or "BallFoot" in label:
        s[2] = -1.0
    return s


def zxy_angles(R: np.ndarray) -> np.ndarray:
    """(k, 3) intrinsic ZXY angles (b, c, a) in rad of (k, 3, 3) rotations `R = Rz(a) Rx(b) Ry(c)`
    (b = asin(R21) in [-pi/2, pi/2])."""
    R = np.asarray(R, dtype=float).reshape(-1, 3, 3)
    b = np.arcsin(np.clip(R[:, 2, 1], -1.0, 1.0))
    a = np.arctan2(-R[:, 0, 1], R[:, 1, 1])
    c = np.arctan2(-R[:, 2, 0], R[:, 2, 2])
    return np.column_stack([b, c, a])


class MvnJointAngles:
    """Xsens' `jointAngle` of a file's joints from segment rotations (module docstring).

    `joints`: (label, parent segment, child segment) triples (MVNX header order);
    `isb_offsets`: {segment: C_s} (missing = identity)."""

    def __init__(self, joints: Sequence[tuple[str, str, str]], isb_offsets: dict | None = None):
        self.labels = tuple(j[0] for j in joints)
        idx = {s: k for k, s in enumerate(SEGMENT_NAMES)}
        try:
            self.parent = np.array([idx[j[1]] for j in joints], dtype=int)
            self.child = np.array([idx[j[2]] for j in joints], dtype=int)
        except KeyError as exc:
            raise MeasurementError("joints", f"segment {exc} is not an MVN segment") from None
        C = np.tile(np.eye(3), (len(SEGMENT_NAMES), 1, 1))
        for s, m in (isb_offsets or {}).items():
            C[idx[s]] = np.asarray(m, dtype=float)
        self.C = C
        self.signs = np.array([joint_signs(lab) for lab in self.labels])

    @classmethod
    def from_mvnx(cls, info) -> "MvnJointAngles":
        """The joints and ISB offsets of an `MvnxInfo` (ingest/mvnx.py)."""
        from exo_estimation.ingest.imu_from_mvn import rotation_matrices

        joints = [(j.label, j.parent, j.child) for j in info.joints]
        offsets = None
        cal = info.calibration
        if "tpose-isb" in cal and "tpose" in cal:
            Rt = rotation_matrices(cal["tpose"].orientation_xyzw)
            Ri = rotation_matrices(cal["tpose-isb"].orientation_xyzw)
            offsets = {s: Rt[k].T @ Ri[k] for k, s in enumerate(SEGMENT_NAMES)}
        return cls(joints, offsets)

    def angles_deg(self, R_segments: np.ndarray) -> np.ndarray:
        """(J, 3) joint angles (deg) from (23, 3, 3) segment -> world rotations in the file's
        convention, MVN ID order."""
        R = np.asarray(R_segments, dtype=float) @ self.C
        rel = np.transpose(R[self.parent], (0, 2, 1)) @ R[self.child]
        M = P_ISB @ rel @ P_ISB.T
        return np.degrees(zxy_angles(M)) * self.signs

    def flexion_deg(self, R_segments: np.ndarray) -> dict[str, float]:
        """{joint label: flexion/extension (deg)}, the last `jointAngle` component."""
        return dict(zip(self.labels, self.angles_deg(R_segments)[:, 2]))


class FlexionAgreement:
    """Accumulates the flexion of a model's fitted segments against the file's `jointAngle`.

    Per frame: `add(R_segments_model, joint_angle_deg)` with the model's fitted segment
    rotations expressed in the file's convention (`R_link seg_R_link^T`) and the frame's
    `jointAngle`; the differences of the last component are wrapped to [-180, 180) deg.
    `summary()` -> {joint: (RMS deg, max |difference| deg, Xsens min deg, Xsens max deg, frames)}."""

    def __init__(self, angles: MvnJointAngles, joints: Sequence[str] = ("jRightKnee", "jLeftKnee", "jRightHip",
                                                                        "jLeftHip", "jRightElbow", "jLeftElbow")):
        self.angles = angles
        self.joints = tuple(j for j in joints if j in angles.labels)
        self._rows = [angles.labels.index(j) for j in self.joints]
        self._diff: list[np.ndarray] = []
        self._xsens: list[np.ndarray] = []

    def add(self, R_segments: np.ndarray, joint_angle_deg: np.ndarray) -> None:
        ours = self.angles.angles_deg(R_segments)[self._rows, 2]
        theirs = np.asarray(joint_angle_deg, dtype=float)[self._rows, 2]
        self._diff.append((ours - theirs + 180.0) % 360.0 - 180.0)
        self._xsens.append(theirs)

    @property
    def frames(self) -> int:
        return len(self._diff)

    def summary(self) -> dict[str, tuple[float, float, float, float, int]]:
        if not self._diff:
            return {}
        D, X = np.array(self._diff), np.array(self._xsens)
        return {j: (float(np.sqrt(np.mean(D[:, k] ** 2))), float(np.max(np.abs(D[:, k]))), float(X[:, k].min()),
                    float(X[:, k].max()), len(D)) for k, j in enumerate(self.joints)}

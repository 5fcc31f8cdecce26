"""MVN body segment and tracker tables (docs/formats/mvn-stream.md, docs/formats/mvnx.md).

Segment ID = 0-based index + 1 in `SEGMENT_NAMES`. `TRACKER_SEGMENTS` are the 17 segments that
carry a motion tracker in a full-body suit, in the MVNX sensor-list order.

Decision: an MVN segment pose is identified with the URDF link frame of the same name
(the 23 names below are links of the IIT human models). For a real suit, a fixed per-segment
calibration rotation (`segment_R_link`, identity by default) maps MVN segment frames to link
frames; see `kinematics/ik.py`.
"""
from __future__ import annotations

import numpy as np

SEGMENT_NAMES: tuple[str, ...] = (
    "Pelvis", "L5", "L3", "T12", "T8", "Neck", "Head",
    "RightShoulder", "RightUpperArm", "RightForeArm", "RightHand",
    "LeftShoulder", "LeftUpperArm", "LeftForeArm", "LeftHand",
    "RightUpperLeg", "RightLowerLeg", "RightFoot", "RightToe",
    "LeftUpperLeg", "LeftLowerLeg", "LeftFoot", "LeftToe",
)
N_SEGMENTS = len(SEGMENT_NAMES)  # 23
#: the body segment IDs 1..23 in MVN's order (read-only: shared by every frame that has them all)
BODY_SEGMENT_IDS = np.arange(1, N_SEGMENTS + 1)
BODY_SEGMENT_IDS.setflags(write=False)

#: segment IDs carrying a tracker (note §1.5 type 23: 1,5,7,8,...,22), in ID order
TRACKER_SEGMENT_IDS: tuple[int, ...] = (1, 5, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 20, 21, 22)
#: the same segments in MVNX `<sensors>` order (note §2.1)
TRACKER_SEGMENTS: tuple[str, ...] = (
    "Pelvis", "T8", "Head", "RightShoulder", "RightUpperArm", "RightForeArm", "RightHand",
    "LeftShoulder", "LeftUpperArm", "LeftForeArm", "LeftHand",
    "RightUpperLeg", "RightLowerLeg", "RightFoot", "LeftUpperLeg", "LeftLowerLeg", "LeftFoot",
)

_ID_OF = {name: i + 1 for i, name in enumerate(SEGMENT_NAMES)}


def segment_id(name: str) -> int:
    """MVN segment ID (1..23) of a segment name; KeyError-free: raises ValueError naming it."""
    try:
        return _ID_OF[name]
    except KeyError:
        raise ValueError(f"unknown MVN segment '{name}'") from None


def segment_name(seg_id: int) -> str:
    if not 1 <= seg_id <= N_SEGMENTS:
        raise ValueError(f"MVN segment id {seg_id} outside 1..{N_SEGMENTS}")
    return SEGMENT_NAMES[seg_id - 1]

"""`MvnFrame`: everything the MVN stream (or an MVNX file) says about one sample of one character.

Arrays are numpy float64, world frame Z-up (note §1.7), SI units: positions m, velocities m/s,
accelerations m/s^2 (classical, gravity not included), angular velocity rad/s, angular
acceleration rad/s^2, quaternions **x, y, z, w** (segment/sensor -> world). Segment arrays are in
the order of `segment_ids` (1..23, `mvn_segments.SEGMENT_NAMES`), tracker arrays in the order of
`tracker_segment_ids`. Optional parts are None when the stream/file does not carry them.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES


@dataclass
class MvnFrame:
    sample_counter: int
    time_code_ms: int
    segment_ids: np.ndarray
    position: np.ndarray | None = None            # (S, 3) m
    orientation_xyzw: np.ndarray | None = None    # (S, 4)
    velocity: np.ndarray | None = None            # (S, 3) m/s
    acceleration: np.ndarray | None = None        # (S, 3) m/s^2
    angular_velocity: np.ndarray | None = None    # (S, 3) rad/s
    angular_acceleration: np.ndarray | None = None  # (S, 3) rad/s^2
    tracker_segment_ids: np.ndarray | None = None
    tracker_orientation_xyzw: np.ndarray | None = None   # (N, 4) sensor -> world
    tracker_free_acceleration: np.ndarray | None = None  # (N, 3) world, gravity removed
    tracker_acceleration: np.ndarray | None = None       # (N, 3) sensor frame (68-byte form only)
    tracker_angular_velocity: np.ndarray | None = None   # (N, 3) sensor frame (68-byte form only)
    tracker_magnetic_field: np.ndarray | None = None     # (N, 3) sensor frame, a.u.
    com_position: np.ndarray | None = None
    com_velocity: np.ndarray | None = None
    com_acceleration: np.ndarray | None = None
    time_code: str | None = None                  # type 25 "HH:MM:SS.mmm"
    joint_angle_deg: np.ndarray | None = None     # (J, 3) deg, MVNX jointAngle (Xsens' ZXY angles), header joint order
    foot_contacts: np.ndarray | None = None       # MVNX footContacts: 1/0 per contact definition (heel/toe of each foot)
    character_id: int = 0
    message_types: tuple[str, ...] = ()

    @property
    def segment_names(self) -> tuple[str, ...]:
        return tuple(SEGMENT_NAMES[i - 1] if 1 <= i <= len(SEGMENT_NAMES) else f"segment{i}"
                     for i in self.segment_ids)

    @property
    def tracker_segment_names(self) -> tuple[str, ...]:
        if self.tracker_segment_ids is None:
            return ()
        return tuple(SEGMENT_NAMES[i - 1] for i in self.tracker_segment_ids)

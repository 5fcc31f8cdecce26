"""The synchronized IMU frame of one MVN sample, and MVN sample -> ROS time stamps.

Per tracker k (segment carrying it, note §1.5 type 23), in the **sensor** frame:
- orientation `q_k` (sensor -> world, xyzw) as streamed;
- proper acceleration `a_k = R_k^T (a_free_k - g)` with `g = [0, 0, -9.81]` m/s^2 and
  `a_free_k` the streamed free acceleration (world axes, gravity removed): at rest
  `a_k = R_k^T [0, 0, +9.81]`, i.e. +9.81 along the sensor's up axis (docs/conventions.md);
  a recording without free accelerations (MVNX v3 exports: `sensorAcceleration` only) gives
  its sensor-frame acceleration, which *is* that quantity (the accelerometer's specific force:
  it equals `R_k^T [0, 0, 9.81]` within 0.25 m/s^2 on the near-static frames of a real MVN
  Studio 4 export, tested) and is used as it is;
- angular velocity (rad/s): the 68-byte form's sensor-frame gyro when streamed
  (`gyro_source="tracker"`), else the carrying segment's world angular velocity (type 22)
  rotated into the sensor frame, `omega_k = R_k^T omega_seg` (rigid mounting).
Sensor names are `<segment>_imu` (the model's IMU names); arrays follow the MVNX sensor order
(`mvn_segments.TRACKER_SEGMENTS`) restricted to the trackers present.

Stamps (`StampMapper`): MVN has no absolute clock on the wire (the time code is ms since the
recording start, type 25 a time of day without date). ROS time of sample n:
`t(n) = (n - n0) / rate + offset` with `n` the unwrapped sample counter, `n0` the counter of the
stream's first sample, `rate` the MVN output rate (Hz, parameter) and `offset` the receiver -
device clock offset, the smallest delay over the last 10 s (`arrival_clock.ClockOffset`: it
follows the drift of the device's clock; the first sample's stamp is its receive time). With
`mode="time_code"` the header time code is used instead of the counter: `(tc - tc0) / 1000`. The
origin is re-latched when the counter or time code jumps backwards (MVN restarted/recording
started, note §1.2) or moves forward by more than `resync_s` seconds.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from exo_estimation.errors import MeasurementError
from exo_estimation.ingest.arrival_clock import ClockOffset
from exo_estimation.ingest.mvn_frame import MvnFrame
from exo_estimation.ingest.mvn_segments import BODY_SEGMENT_IDS, SEGMENT_NAMES, TRACKER_SEGMENTS

GRAVITY = np.array([0.0, 0.0, -9.81])


@dataclass
class ImuFrameData:
    """17 (or fewer) IMUs at one instant; SI units, sensor frame (see module docstring)."""

    sample_counter: int
    sensor_names: tuple[str, ...]
    link_names: tuple[str, ...]
    orientation_xyzw: np.ndarray      # (N, 4) sensor -> world
    angular_velocity: np.ndarray      # (N, 3) rad/s, sensor frame
    proper_acceleration: np.ndarray   # (N, 3) m/s^2, sensor frame, +9.81 up at rest


# R = (q q^T).ravel() @ _QUAT_TO_R: each entry of R is a quadratic form of the unit quaternion
# (1 = x^2 + y^2 + z^2 + w^2 makes the diagonal homogeneous), so the whole stack is one outer
# product and one matrix product (the per-entry formulas cost ~30 us in numpy calls per frame).
_QUAT_TO_R = np.zeros((16, 9))
for _r, _terms in enumerate((
        {(3, 3): 1, (0, 0): 1, (1, 1): -1, (2, 2): -1}, {(0, 1): 2, (2, 3): -2}, {(0, 2): 2, (1, 3): 2},
        {(0, 1): 2, (2, 3): 2}, {(3, 3): 1, (0, 0): -1, (1, 1): 1, (2, 2): -1}, {(1, 2): 2, (0, 3): -2},
        {(0, 2): 2, (1, 3): -2}, {(1, 2): 2, (0, 3): 2}, {(3, 3): 1, (0, 0): -1, (1, 1): -1, (2, 2): 1})):
    for (_i, _j), _c in _terms.items():
        _QUAT_TO_R[4 * _i + _j, _r] = _c


def rotation_matrices(q_xyzw: np.ndarray, normalize: bool = False) -> np.ndarray:
    """(N, 3, 3) rotation matrices of quaternions (x, y, z, w), unit ones (`normalize`: divided
    by their squared norm first, i.e. the rotation of any non-zero quaternion)."""
    q = np.asarray(q_xyzw, dtype=float).reshape(-1, 4)
    qq = (q[:, :, None] * q[:, None, :]).reshape(-1, 16)
    R = (qq @ _QUAT_TO_R).reshape(-1, 3, 3)
    if normalize:
        R /= qq[:, ::5].sum(axis=1)[:, None, None]
    return R


def world_angular_velocities(frame: "ImuFrameData") -> dict[str, np.ndarray]:
    """{link name: gyro rate rotated to world (3,) rad/s} of an IMU frame (what human_state's
    velocity solver takes for the instrumented links)."""
    w = (rotation_matrices(frame.orientation_xyzw) @ np.asarray(frame.angular_velocity, dtype=float)[:, :, None])[:, :, 0]
    return dict(zip(frame.link_names, w))


def proper_acceleration(orientation_xyzw: np.ndarray, free_acceleration: np.ndarray,
                        gravity: np.ndarray = GRAVITY) -> np.ndarray:
    """`R^T (a_free - g)` per sensor (m/s^2, sensor frame)."""
    R = rotation_matrices(orientation_xyzw)
    return np.einsum("nji,nj->ni", R, np.asarray(free_acceleration, float) - gravity)


_TRACKER_LAYOUTS: dict[bytes, tuple] = {}


def _tracker_layout(tracker_segment_ids: np.ndarray) -> tuple[tuple[str, ...], tuple[str, ...], np.ndarray]:
    """(link names, sensor names, rows) of the streamed trackers in TRACKER_SEGMENTS order: the
    same every frame of a stream, so built once per set of tracker ids (2026-12-17: the name
    look-ups were a third of this function's time, at 240 Hz)."""
    ids = np.asarray(tracker_segment_ids)
    key = ids.astype(np.int64).tobytes()
    hit = _TRACKER_LAYOUTS.get(key)
    if hit is None:
        by_id = {int(s): k for k, s in enumerate(ids)}
        names = tuple(n for n in TRACKER_SEGMENTS if SEGMENT_NAMES.index(n) + 1 in by_id)
        rows = np.array([by_id[SEGMENT_NAMES.index(n) + 1] for n in names], dtype=int)
        rows.setflags(write=False)
        hit = (names, tuple(f"{n}_imu" for n in names), rows)
        if len(_TRACKER_LAYOUTS) < 64:  # a stream has one set; a bound against odd inputs
            _TRACKER_LAYOUTS[key] = hit
    return hit


def imu_frame_from_mvn(frame: MvnFrame, gravity: np.ndarray = GRAVITY, gyro_source: str = "auto") -> ImuFrameData:
    """The IMU frame of one MVN frame. `gyro_source`: "tracker", "segment" or "auto" (tracker if streamed).

    Raises MeasurementError (field named) if the frame has no tracker data or no gyro source.
    """
    if frame.tracker_segment_ids is None or frame.tracker_orientation_xyzw is None or (
            frame.tracker_free_acceleration is None and frame.tracker_acceleration is None):
        raise MeasurementError("tracker_kinematics", "the MVN frame has no motion tracker accelerations "
                                                     "(type 23, MVNX sensorFreeAcceleration / sensorAcceleration)")
    names, sensors, rows = _tracker_layout(frame.tracker_segment_ids)
    q = frame.tracker_orientation_xyzw[rows]
    if frame.tracker_free_acceleration is not None:
        acc = proper_acceleration(q, frame.tracker_free_acceleration[rows], gravity)
    else:  # sensor-frame specific force (MVNX v3): already the proper acceleration
        acc = np.array(frame.tracker_acceleration[rows], dtype=float)
    use_tracker = gyro_source == "tracker" or (gyro_source == "auto" and frame.tracker_angular_velocity is not None)
    if use_tracker:
        if frame.tracker_angular_velocity is None:
            raise MeasurementError("tracker_angular_velocity", "gyro_source 'tracker' but the stream has 44-byte type 23")
        gyro = frame.tracker_angular_velocity[rows]
    else:
        if frame.angular_velocity is None:
            raise MeasurementError("angular_velocity", "no tracker gyro and no segment angular velocity (type 22)")
        sid = frame.segment_ids
        if len(sid) == len(SEGMENT_NAMES) and (sid == BODY_SEGMENT_IDS).all():  # 1..23 in order (the stream's)
            seg_rows = [SEGMENT_NAMES.index(n) for n in names]
        else:
            seg_rows = [int(np.flatnonzero(sid == SEGMENT_NAMES.index(n) + 1)[0]) for n in names]
        R = rotation_matrices(q)
        gyro = np.einsum("nji,nj->ni", R, frame.angular_velocity[seg_rows])
    return ImuFrameData(frame.sample_counter, sensors, names, q, gyro, acc)


class StampMapper:
    """MVN sample counter (or time code) -> seconds on the receiver's clock (module docstring)."""

    def __init__(self, rate_hz: float = 240.0, mode: str = "sample_counter", resync_s: float = 5.0):
        if mode not in ("sample_counter", "time_code"):
            raise ValueError(f"stamp mode '{mode}' is not 'sample_counter' or 'time_code'")
        if not rate_hz > 0:
            raise ValueError(f"rate_hz {rate_hz} must be > 0")
        self.rate, self.mode, self.resync = float(rate_hz), mode, float(resync_s)
        self._started = False
        self._last = 0
        self._ticks = 0  # unwrapped counter (or time code) since the stream's first sample
        self._offset = ClockOffset()

    def stamp(self, sample_counter: int, time_code_ms: int, now_s: float) -> float:
        raw = sample_counter if self.mode == "sample_counter" else time_code_ms
        scale = 1.0 / self.rate if self.mode == "sample_counter" else 1e-3
        d = (raw - self._last) % (1 << 32)
        if d >= (1 << 31):
            d -= 1 << 32
        if not self._started or d < 0 or d * scale > self.resync:  # a (new) stream: a new origin
            self._started, self._ticks = True, 0
            self._offset.reset()
        else:
            self._ticks += d
        self._last = raw
        device_t = self._ticks * scale
        return device_t + self._offset.update(device_t, now_s)

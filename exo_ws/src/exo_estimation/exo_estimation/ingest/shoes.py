"""IIT ftShoes (seed 003 §III-A): two 6-axis F/T sensors per shoe, one wrench per foot.

Each shoe carries a **front** and a **rear** F/T sensor at a fixed pose `foot_H_sensor`
(rotation R_i, position p_i in the foot link frame, m). A sensor reads the wrench the ground
exerts on the shoe, `w_i = [f_i; tau_i]` (N, N m) in its own frame, about its own origin. The
foot wrench, in the foot link frame about the foot origin, is the sum of the sensor wrenches
moved by the wrench (dual) adjoint:

    f_foot   = sum_i R_i f_i
    tau_foot = sum_i ( R_i tau_i + p_i x (R_i f_i) )

Default poses (parameters `<foot>.<sensor>.xyz`, `.rpy`): sensors axis-aligned with the foot
frame, 0.09 m below the ankle (the IIT model's foot box reaches z = -0.0785 at the sole, plus
the shoe), front at x = +0.11 m (forefoot), rear at x = -0.02 m (heel); y = 0. They describe the
IIT reference models' feet; change them for a real pair of shoes. A model that carries the sensor
frames (`<foot>_<front|rear>_ft`, as the project's generated subjects do) gives them instead:
`ShoeGeometry.from_model(model)`.

`WrenchLowPass` (causal Butterworth, per channel) and `Decimator` bring the 1 kHz stream to the
estimator rate.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin
from scipy.signal import butter, lfilter, lfilter_zi

from exo_estimation.errors import MeasurementError

FEET = ("LeftFoot", "RightFoot")
SENSORS = ("front", "rear")
#: the four readings of a sample in their canonical order (the sender's, and `feet_matrix`'s)
READINGS = tuple((f, s) for f in FEET for s in SENSORS)
DEFAULT_XYZ = {"front": (0.11, 0.0, -0.09), "rear": (-0.02, 0.0, -0.09)}


@dataclass(frozen=True)
class SensorPose:
    """Pose of one F/T sensor in its foot frame: rotation R (3x3) and position p (m)."""

    R: np.ndarray
    p: np.ndarray

    @classmethod
    def from_xyz_rpy(cls, xyz, rpy=(0.0, 0.0, 0.0)) -> "SensorPose":
        xyz, rpy = np.asarray(xyz, dtype=float), np.asarray(rpy, dtype=float)
        if xyz.shape != (3,) or rpy.shape != (3,) or not np.all(np.isfinite(np.r_[xyz, rpy])):
            raise MeasurementError("sensor_pose", f"xyz and rpy must be 3 finite numbers each, got {xyz}, {rpy}")
        return cls(pin.rpy.rpyToMatrix(*rpy), xyz)


@dataclass
class ShoeGeometry:
    """Sensor poses of both shoes: `poses[(foot, sensor)]`."""

    poses: dict = field(default_factory=lambda: {(f, s): SensorPose.from_xyz_rpy(DEFAULT_XYZ[s])
                                                 for f in FEET for s in SENSORS})
    _combine: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    def combination_matrix(self, foot: str) -> np.ndarray:
        """(6, 12) map of [front wrench; rear wrench] (sensor frames, about their origins) to the
        foot wrench (foot frame, about its origin): the two dual adjoints [[R, 0], [p^ R, R]] side
        by side (the module docstring's sums as one product). Built once per foot from `poses`."""
        M = self._combine.get(foot)
        if M is None:
            blocks = []
            for sensor in SENSORS:
                pose = self.pose(foot, sensor)
                X = np.zeros((6, 6))
                X[:3, :3] = X[3:, 3:] = pose.R
                X[3:, :3] = pin.skew(np.asarray(pose.p, dtype=float)) @ pose.R
                blocks.append(X)
            M = self._combine[foot] = np.hstack(blocks)
        return M

    def feet_matrix(self) -> np.ndarray:
        """(12, 24) map of the four readings [LeftFoot front; LeftFoot rear; RightFoot front;
        RightFoot rear] to [LeftFoot wrench; RightFoot wrench]: the two `combination_matrix` on the
        diagonal (one product for a whole sample: `combine_feet`)."""
        M = self._combine.get("feet")
        if M is None:
            M = np.zeros((6 * len(FEET), 12 * len(FEET)))
            for k, foot in enumerate(FEET):
                M[6 * k:6 * k + 6, 12 * k:12 * k + 12] = self.combination_matrix(foot)
            self._combine["feet"] = M
        return M

    def pose(self, foot: str, sensor: str) -> SensorPose:
        try:
            return self.poses[(foot, sensor)]
        except KeyError:
            raise MeasurementError("foot/sensor", f"no sensor '{sensor}' on '{foot}'") from None

    @classmethod
    def from_model(cls, model) -> "ShoeGeometry | None":
        """The sensor poses of a `HumanModel` (or a `pin.Model`) whose URDF carries the frames
        `<foot>_<sensor>_ft`, relative to the foot link frame; None when any of the four is absent."""
        pm = getattr(model, "model", model)
        names = {(f, s): f"{f}_{s}_ft" for f in FEET for s in SENSORS}
        if not all(pm.existFrame(n) for n in names.values()) or not all(pm.existFrame(f) for f in FEET):
            return None
        data = pm.createData()
        pin.framesForwardKinematics(pm, data, pin.neutral(pm))
        poses = {}
        for key, name in names.items():
            foot_H_sensor = data.oMf[pm.getFrameId(key[0])].actInv(data.oMf[pm.getFrameId(name)])
            poses[key] = SensorPose(foot_H_sensor.rotation.copy(), foot_H_sensor.translation.copy())
        return cls(poses)


def sensor_to_foot(pose: SensorPose, wrench: np.ndarray) -> np.ndarray:
    """One sensor wrench [f; tau] (sensor frame, about its origin) -> foot frame about the foot origin."""
    w = np.asarray(wrench, dtype=float)
    if w.shape != (6,) or not np.all(np.isfinite(w)):
        raise MeasurementError("wrench", f"expected 6 finite values [f; tau], got {w}")
    f = pose.R @ w[:3]
    return np.concatenate([f, pose.R @ w[3:] + np.cross(pose.p, f)])


def foot_to_sensor(pose: SensorPose, wrench_foot: np.ndarray) -> np.ndarray:
    """Inverse of `sensor_to_foot`."""
    w = np.asarray(wrench_foot, dtype=float)
    f = w[:3]
    tau = w[3:] - np.cross(pose.p, f)
    return np.concatenate([pose.R.T @ f, pose.R.T @ tau])


def combine_foot_wrench(geometry: ShoeGeometry, foot: str, front: np.ndarray, rear: np.ndarray) -> np.ndarray:
    """Foot wrench (foot frame, about the foot origin, [f; tau] N, N m) of the two sensor readings:
    `ShoeGeometry.combination_matrix` times both (the sum of two `sensor_to_foot`; 1 kHz x 2 feet
    in insole_ingest, so one 6x12 product: ~4 us instead of ~90 us for the two numpy paths)."""
    w = np.concatenate([np.asarray(front, dtype=float).reshape(-1), np.asarray(rear, dtype=float).reshape(-1)])
    if w.shape != (12,) or not np.isfinite(w).all():
        raise MeasurementError("wrench", f"expected two wrenches of 6 finite values [f; tau], got {front}, {rear}")
    return geometry.combination_matrix(foot) @ w


def combine_feet(geometry: ShoeGeometry, raw: dict) -> dict:
    """{foot: (6,) foot wrench} of one sample's four readings {(foot, sensor): (6,) finite wrench}
    (`shoe_stream.ShoeSampleAssembler`, whose parser has checked them): `combine_foot_wrench` for
    both feet as one (12, 24) product (`ShoeGeometry.feet_matrix`; 1 kHz in insole_ingest: one
    product and no checks of its own, against two products with their checks)."""
    return feet_of_readings(geometry, np.concatenate([raw[key] for key in READINGS]))


def feet_of_readings(geometry: ShoeGeometry, readings: np.ndarray) -> dict:
    """{foot: (6,) foot wrench} of the (24,) readings in `READINGS` order (`combine_feet` of a
    whole parsed sample, `shoe_stream.parse_sample_datagram`)."""
    y = geometry.feet_matrix() @ readings
    return {f: y[6 * k:6 * k + 6] for k, f in enumerate(FEET)}


def split_foot_wrench(geometry: ShoeGeometry, foot: str, wrench_foot: np.ndarray,
                      front_share: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
    """Sensor readings (front, rear) whose combination is `wrench_foot` (for fakes and simulation):
    the front sensor carries `front_share` of the foot wrench, the rear one the rest."""
    w = np.asarray(wrench_foot, dtype=float)
    return (foot_to_sensor(geometry.pose(foot, "front"), front_share * w),
            foot_to_sensor(geometry.pose(foot, "rear"), (1.0 - front_share) * w))


class WrenchLowPass:
    """Causal Butterworth low-pass of 6-vectors (order, cut-off Hz, sample rate Hz); delay ~ order/(2 pi fc)."""

    def __init__(self, rate_hz: float, cutoff_hz: float, order: int = 2, channels: int = 6):
        if not 0 < cutoff_hz < rate_hz / 2:
            raise MeasurementError("cutoff_hz", f"cut-off {cutoff_hz} Hz must be in (0, {rate_hz / 2})")
        self.b, self.a = butter(order, cutoff_hz / (rate_hz / 2))
        self._zi0 = lfilter_zi(self.b, self.a)
        self._zi: np.ndarray | None = None
        self.channels = channels

    def update(self, x: np.ndarray) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        if self._zi is None:  # start in steady state at the first value (no start-up transient)
            self._zi = np.outer(self._zi0, x)
        y, self._zi = lfilter(self.b, self.a, x[None, :], axis=0, zi=self._zi)
        return y[0]


class Decimator:
    """Keeps one sample in `factor` (the first one, then every factor-th)."""

    def __init__(self, factor: int):
        if factor < 1:
            raise MeasurementError("decimation", f"factor must be >= 1, got {factor}")
        self.factor, self._k = int(factor), 0

    def keep(self) -> bool:
        keep = self._k == 0
        self._k = (self._k + 1) % self.factor
        return keep

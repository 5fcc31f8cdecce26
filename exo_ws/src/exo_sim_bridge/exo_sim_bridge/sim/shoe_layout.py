"""Sensorized-shoe layout: two 6-axis F/T sensors per foot (front, rear), seed 003 §III-A.

The IIT shoes carry four F/T sensors (front and rear of each shoe). A sensor pose is given as
``foot_H_sensor`` (4x4 homogeneous transform, metres) in the URDF foot link frame (origin at the
ankle joint, x forward, z up in the standing posture). The defaults below put the sensors on the
sole plane of the IIT reference feet (foot box bottom at z = -0.0785 m in humanSubject01):
front under the metatarsals (x = +0.10 m), rear under the heel (x = -0.01 m), axes aligned with
the foot frame.

The shoe combiner of the ingestion (``exo_estimation.ingest.shoes.ShoeGeometry``) is the single
definition when it is importable (its defaults: front x = +0.11 m, rear x = -0.02 m, z = -0.09 m,
axis-aligned), so that simulation and ingestion agree; the local table below is only the
fall-back. Sensor names are ``<foot>_<front|rear>``. The floor (z = 0 in the world) is the
sensors' plane: ``sole_z()`` is the lowest sensor z in the foot frame.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SOLE_Z = -0.0785  # m, sole plane in the foot frame (IIT reference foot)


def _pose(x: float, y: float, z: float) -> np.ndarray:
    H = np.eye(4)
    H[:3, 3] = (x, y, z)
    return H


_LOCAL_DEFAULTS: dict[str, tuple[str, np.ndarray]] = {
    "LeftFoot_front": ("LeftFoot", _pose(0.10, 0.0, SOLE_Z)),
    "LeftFoot_rear": ("LeftFoot", _pose(-0.01, 0.0, SOLE_Z)),
    "RightFoot_front": ("RightFoot", _pose(0.10, 0.0, SOLE_Z)),
    "RightFoot_rear": ("RightFoot", _pose(-0.01, 0.0, SOLE_Z)),
}


def _defaults() -> dict[str, tuple[str, np.ndarray]]:
    try:  # the ingestion's table wins when it exists (one definition for both sides)
        from exo_estimation.ingest.shoes import ShoeGeometry  # type: ignore

        out = {}
        for (foot, sensor), pose in ShoeGeometry().poses.items():
            H = np.eye(4)
            H[:3, :3], H[:3, 3] = pose.R, pose.p
            out[f"{foot}_{sensor}"] = (str(foot), H)
        if out:
            return out
    except ImportError:  # module absent: keep the local table
        pass
    return dict(_LOCAL_DEFAULTS)


@dataclass(frozen=True)
class ShoeSensor:
    """One shoe F/T sensor: ``name``, carried by ``foot`` (URDF link), pose ``foot_H_sensor``."""

    name: str
    foot: str
    foot_H_sensor: np.ndarray

    @property
    def position(self) -> np.ndarray:
        return self.foot_H_sensor[:3, 3]

    @property
    def rotation(self) -> np.ndarray:
        return self.foot_H_sensor[:3, :3]


def sole_z(sensors=None) -> float:
    """z (m, foot frame) of the floor plane under the feet: the lowest sensor origin."""
    sensors = default_shoe_sensors() if sensors is None else sensors
    return float(min(s.position[2] for s in sensors))


def default_shoe_sensors() -> tuple[ShoeSensor, ...]:
    """The four sensors (LeftFoot_front, LeftFoot_rear, RightFoot_front, RightFoot_rear)."""
    return tuple(ShoeSensor(n, foot, H.copy()) for n, (foot, H) in sorted(_defaults().items()))


def combine(sensors, readings: np.ndarray, feet=("LeftFoot", "RightFoot")) -> np.ndarray:
    """Foot wrenches (len(feet), 6), foot frame about the foot origin, from sensor readings.

    ``f_foot = sum_i R_i f_i``, ``tau_foot = sum_i (R_i tau_i + p_i x R_i f_i)`` over the sensors
    of each foot (readings in the sensor frames, about the sensor origins; N, N m).
    """
    readings = np.asarray(readings, dtype=float)
    out = np.zeros((len(feet), 6))
    for s, w in zip(sensors, readings):
        k = feet.index(s.foot)
        f = s.rotation @ w[:3]
        out[k, :3] += f
        out[k, 3:] += s.rotation @ w[3:] + np.cross(s.position, f)
    return out

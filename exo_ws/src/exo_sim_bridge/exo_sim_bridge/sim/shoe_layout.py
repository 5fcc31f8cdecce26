"""Sensorized-shoe layout: two 6-axis F/T sensors per foot (front, rear), seed 003 §III-A.

The IIT shoes carry four F/T sensors (front and rear of each shoe). A sensor pose is given as
``foot_H_sensor`` (4x4 homogeneous transform, metres) in the URDF foot link frame (origin at the
ankle joint, x forward, z up in the standing posture). One definition serves the simulation and
the ingestion (``exo_estimation.ingest.shoes.ShoeGeometry``), so that both agree: the model's
``<foot>_<front|rear>_ft`` frames when it has them (the project's generated subjects), else the
ingestion's default table (front x = +0.11 m, rear x = -0.02 m, z = -0.09 m, axis-aligned: the
IIT models' feet). Sensor names are ``<foot>_<front|rear>``. The floor (z = 0 in the world) is
the sensors' plane: ``sole_z()`` is the lowest sensor z in the foot frame.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from exo_estimation.ingest.shoes import ShoeGeometry


def _sensors(geometry: ShoeGeometry) -> tuple["ShoeSensor", ...]:
    out = []
    for (foot, sensor), pose in sorted(geometry.poses.items()):
        H = np.eye(4)
        H[:3, :3], H[:3, 3] = pose.R, pose.p
        out.append(ShoeSensor(f"{foot}_{sensor}", str(foot), H))
    return tuple(out)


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
    """The four sensors (LeftFoot_front, LeftFoot_rear, RightFoot_front, RightFoot_rear) of the
    ingestion's default table."""
    return _sensors(ShoeGeometry())


def shoe_sensors_of(human) -> tuple[ShoeSensor, ...]:
    """The sensors of a `HumanModel`: its ``*_ft`` frames, else the default table."""
    geometry = ShoeGeometry.from_model(human)
    return _sensors(geometry) if geometry is not None else default_shoe_sensors()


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

"""Sensorized-shoe layout: two 6-axis F/T sensors per foot (front, rear), seed 003 §III-A.

The IIT shoes carry four F/T sensors (front and rear of each shoe). A sensor pose is given as
``foot_H_sensor`` (4x4 homogeneous transform, metres) in the URDF foot link frame (origin at the
ankle joint, x forward, z up in the standing posture). The defaults below put the sensors on the
sole plane of the IIT reference feet (foot box bottom at z = -0.0785 m in humanSubject01):
front under the metatarsals (x = +0.10 m), rear under the heel (x = -0.01 m), axes aligned with
the foot frame.

If the shoe combiner of the ingestion (``exo_estimation.ingest.shoes``) defines
``DEFAULT_SENSOR_POSES`` (same structure: name -> (foot link, 4x4)), those are used instead so
that simulation and ingestion agree; otherwise the table below is the single definition.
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
        from exo_estimation.ingest import shoes  # type: ignore

        table = getattr(shoes, "DEFAULT_SENSOR_POSES", None)
        if table:
            return {str(k): (str(v[0]), np.asarray(v[1], dtype=float)) for k, v in table.items()}
    except Exception:  # noqa: BLE001 - module absent or different: keep the local table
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


def default_shoe_sensors() -> tuple[ShoeSensor, ...]:
    """The four sensors (LeftFoot_front, LeftFoot_rear, RightFoot_front, RightFoot_rear)."""
    return tuple(ShoeSensor(n, foot, H.copy()) for n, (foot, H) in sorted(_defaults().items()))

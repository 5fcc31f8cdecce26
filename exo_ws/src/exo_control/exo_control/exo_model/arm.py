"""The arm's elevation plane in the world, for devices modelled in that plane (PAM, cam).

From the URDF shoulder angles ``u`` of a side (seed 003 eq. 13) and the ZXY angles ``u'``
(eq. 16), as PAEXO (docs/models/paexo.md): the elevation ``beta`` (rad; 0 arm down, pi/2
horizontal, pi overhead, measured from the downward vertical of the ``<Side>Shoulder`` frame),
and, in world axes,

* ``d``: the upper arm's direction (shoulder -> elbow);
* ``n``: perpendicular to the arm in its elevation plane, towards increasing beta ("lifting");
* ``down``: the shoulder frame's downward vertical; ``h = sin(beta) d + cos(beta) n``: the
  horizontal of the elevation plane on the side the arm rises towards (defined for every beta);
* ``axis = d x n``: the elevation axis; a positive moment about it lifts the arm;
* ``gh``: the shoulder joint centre (the ``<Side>UpperArm`` origin).

So ``d = cos(beta) down + sin(beta) h``. A planar device law written with "theta1 from the
downward vertical, x towards the elevation side, z up" maps its in-plane point ``(x, z)`` to
``gh + x h - z down``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..paexo.angles import arm_direction, elevation_angle, elevation_direction, urdf_shoulder_rotation, zxy_angles
from .loads import cross3

UPPER_ARM = {"right": "RightUpperArm", "left": "LeftUpperArm"}


@dataclass(frozen=True)
class ArmFrame:
    side: str
    beta: float
    gh: np.ndarray
    d: np.ndarray
    n: np.ndarray
    down: np.ndarray
    h: np.ndarray
    axis: np.ndarray
    R_upper_arm: np.ndarray   # world rotation of the upper-arm link
    u_prime: np.ndarray

    def in_plane(self, x: float, z: float) -> np.ndarray:
        """World point of the in-plane coordinates (x towards the elevation side, z up), m."""
        return self.gh + x * self.h - z * self.down

    def to_link(self, p_world) -> np.ndarray:
        """A world point in the upper-arm link frame (m)."""
        return self.R_upper_arm.T @ (np.asarray(p_world, float) - self.gh)


def arm_frame(kin, side: str) -> ArmFrame:
    """The ``ArmFrame`` of ``side`` from a ``HumanKinematics`` after its update."""
    u = kin.shoulder_angles(side)
    R_s = urdf_shoulder_rotation(u)
    up = zxy_angles(R_s)
    beta = elevation_angle(up, side)
    X = kin.placement(UPPER_ARM[side])
    to_world = X.rotation @ R_s.T                      # shoulder-frame axes -> world
    d = to_world @ arm_direction(up, side)
    n = to_world @ elevation_direction(up)
    down = to_world @ np.array([0.0, 0.0, -1.0])
    h = np.sin(beta) * d + np.cos(beta) * n
    return ArmFrame(side, float(beta), np.asarray(X.translation, float).copy(), d, n, down, h, cross3(d, n),
                    np.asarray(X.rotation, float).copy(), up)

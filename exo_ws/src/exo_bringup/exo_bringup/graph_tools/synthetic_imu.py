"""A synthetic, analytically exact motion of the 17 suit IMUs, for the demo publisher and tests.

Each sensor k sits on a body that turns about the world vertical and bobs up and down:

    psi_k(t) = A sin(w t + phi_k),   z_k(t) = B sin(w t + phi_k),   w = 2 pi f,  phi_k = 2 pi k / n

so its orientation is R_k = Rz(psi_k) (quaternion [x, y, z, w] = [0, 0, sin(psi/2), cos(psi/2)]),
its angular velocity in the sensor frame is [0, 0, psi_dot] rad/s (the rotation axis is the
sensor's z axis), and its proper acceleration in the sensor frame is (docs/conventions.md)

    a = R^T (p_ddot - g) = [0, 0, 9.81 + z_ddot],  z_ddot = -B w^2 sin(w t + phi_k)   [m/s^2]

which reads +9.81 along the sensor z axis at rest (A = B = 0).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

GRAVITY = 9.81  # m/s^2, |g| with g = [0, 0, -9.81] (docs/conventions.md)

#: the 17 Xsens suit sensors, named after the IIT human model links carrying them
#: (`<link>_accelerometer` / `<link>_gyro` sensors of reference/human-gazebo/*.urdf)
SUIT_LINKS = (
    "Pelvis", "T8", "Head",
    "RightShoulder", "RightUpperArm", "RightForeArm", "RightHand",
    "LeftShoulder", "LeftUpperArm", "LeftForeArm", "LeftHand",
    "RightUpperLeg", "RightLowerLeg", "RightFoot",
    "LeftUpperLeg", "LeftLowerLeg", "LeftFoot",
)


def sensor_name(link: str) -> str:
    """The IMU name of a suit link, e.g. 'RightUpperArm' -> 'RightUpperArm_imu' (ImuFrame.msg)."""
    return f"{link}_imu"


@dataclass(frozen=True)
class ImuSample:
    """One synchronized sample of n sensors (rows = sensors)."""

    orientation: np.ndarray          # (n, 4) quaternion [x, y, z, w], sensor in world
    angular_velocity: np.ndarray     # (n, 3) rad/s, sensor frame
    proper_acceleration: np.ndarray  # (n, 3) m/s^2, sensor frame


def synthetic_imu_sample(
    t: float,
    n_sensors: int = len(SUIT_LINKS),
    frequency_hz: float = 0.5,
    yaw_amplitude_rad: float = 0.3,
    bob_amplitude_m: float = 0.05,
) -> ImuSample:
    """The exact IMU readings at time `t` (s) of the motion in the module docstring."""
    if n_sensors < 1:
        raise ValueError(f"n_sensors must be >= 1, got {n_sensors}")
    w = 2.0 * np.pi * frequency_hz
    phase = w * t + 2.0 * np.pi * np.arange(n_sensors) / n_sensors
    psi = yaw_amplitude_rad * np.sin(phase)
    psi_dot = yaw_amplitude_rad * w * np.cos(phase)
    z_ddot = -bob_amplitude_m * w * w * np.sin(phase)
    zeros = np.zeros(n_sensors)
    orientation = np.column_stack([zeros, zeros, np.sin(psi / 2.0), np.cos(psi / 2.0)])
    angular_velocity = np.column_stack([zeros, zeros, psi_dot])
    proper_acceleration = np.column_stack([zeros, zeros, GRAVITY + z_ddot])
    return ImuSample(orientation, angular_velocity, proper_acceleration)

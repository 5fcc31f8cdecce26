"""fake_imu_publisher: a synthetic 17-sensor ImuFrame stream for demos and graph tests.

Publishes ``imu/frame`` (exo_msgs/ImuFrame) at ``rate_hz``: the 17 suit sensors
(``<link>_imu`` on the IIT model links) moving as in
:mod:`exo_bringup.graph_tools.synthetic_imu` (yaw oscillation + vertical bob, exact
readings; proper acceleration +9.81 m/s^2 along the sensor z axis at rest).

Parameters: rate_hz (50.0, Hz, > 0), motion_frequency_hz (0.5, Hz), yaw_amplitude_rad (0.3, rad),
bob_amplitude_m (0.05, m), crash_after_s (0.0 = never; > 0 raises after that many seconds, to
test the launcher's crash handling).
"""
from __future__ import annotations

import sys

import rclpy
from exo_runtime.node_runner import run_node
from exo_msgs.msg import ImuFrame
from rclpy.node import Node
from exo_estimation.convert import f64

from exo_bringup.graph_tools.synthetic_imu import SUIT_LINKS, sensor_name, synthetic_imu_sample


class InjectedCrash(RuntimeError):
    """Raised on purpose when crash_after_s elapses (launcher tests)."""


class FakeImuPublisher(Node):
    """Publishes the synthetic suit motion as exo_msgs/ImuFrame on imu/frame."""

    def __init__(self) -> None:
        super().__init__("fake_imu_publisher")
        self.rate_hz = float(self.declare_parameter("rate_hz", 50.0).value)
        self.motion_frequency_hz = float(self.declare_parameter("motion_frequency_hz", 0.5).value)
        self.yaw_amplitude_rad = float(self.declare_parameter("yaw_amplitude_rad", 0.3).value)
        self.bob_amplitude_m = float(self.declare_parameter("bob_amplitude_m", 0.05).value)
        self.crash_after_s = float(self.declare_parameter("crash_after_s", 0.0).value)
        if not self.rate_hz > 0.0:
            raise ValueError(f"parameter rate_hz must be > 0 Hz, got {self.rate_hz}")
        self._publisher = self.create_publisher(ImuFrame, "imu/frame", 10)
        self._t0 = self.get_clock().now()
        self._counter = 0
        self._timer = self.create_timer(1.0 / self.rate_hz, self._publish)
        self.get_logger().info(
            f"publishing {len(SUIT_LINKS)} IMUs on {self._publisher.topic_name} at {self.rate_hz:g} Hz"
        )

    def _publish(self) -> None:
        now = self.get_clock().now()
        t = (now - self._t0).nanoseconds * 1e-9
        if self.crash_after_s > 0.0 and t >= self.crash_after_s:
            raise InjectedCrash(f"crash_after_s={self.crash_after_s:g} s elapsed (injected crash)")
        sample = synthetic_imu_sample(
            t, len(SUIT_LINKS), self.motion_frequency_hz, self.yaw_amplitude_rad, self.bob_amplitude_m
        )
        msg = ImuFrame()
        msg.header.stamp = now.to_msg()
        msg.header.frame_id = "world"
        msg.sample_counter = self._counter
        msg.link_names = list(SUIT_LINKS)
        msg.sensor_names = [sensor_name(link) for link in SUIT_LINKS]
        msg.orientation = f64(sample.orientation)
        msg.angular_velocity = f64(sample.angular_velocity)
        msg.linear_acceleration = f64(sample.proper_acceleration)
        self._publisher.publish(msg)
        self._counter += 1


def main(args: list[str] | None = None) -> int:
    return run_node(FakeImuPublisher, "fake_imu_publisher", args, startup_errors=(ValueError,))


if __name__ == "__main__":
    sys.exit(main())

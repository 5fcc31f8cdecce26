"""rate_listener: subscribes one topic of a given type and logs the achieved rate every period.

Parameters: topic ("imu/frame"), message_type ("exo_msgs/msg/ImuFrame"), report_period_s (1.0 s).
The subscription is best-effort (depth 100, so a briefly starved listener loses nothing), so it
matches reliable and best-effort publishers alike.
Each report is one log line in the format of
:data:`exo_bringup.graph_tools.rate.RATE_LINE_FORMAT`
(``rate /imu/frame: 49.98 Hz (50 msgs in 1.00 s, 250 total)``).
"""
from __future__ import annotations

import time

import sys

import rclpy
from exo_runtime.node_runner import run_node
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy

from exo_bringup.graph_tools.errors import MessageTypeError
from exo_bringup.graph_tools.msg_types import import_message
from exo_bringup.graph_tools.rate import RATE_LINE_FORMAT, RateMeter


class RateListener(Node):
    """Counts the messages of one topic and logs their rate."""

    def __init__(self) -> None:
        super().__init__("rate_listener")
        topic = str(self.declare_parameter("topic", "imu/frame").value)
        type_name = str(self.declare_parameter("message_type", "exo_msgs/msg/ImuFrame").value)
        period = float(self.declare_parameter("report_period_s", 1.0).value)
        if not period > 0.0:
            raise ValueError(f"parameter report_period_s must be > 0 s, got {period}")
        msg_type = import_message(type_name)  # MessageTypeError names the bad type
        self._meter = RateMeter()
        self._subscription = self.create_subscription(
            msg_type, topic, self._on_message,
            QoSProfile(depth=100, reliability=ReliabilityPolicy.BEST_EFFORT), raw=True,
        )
        self._timer = self.create_timer(period, self._report)
        self.get_logger().info(f"listening to {self._subscription.topic_name} ({type_name})")

    def _on_message(self, _raw: bytes) -> None:
        self._meter.tick(time.monotonic())

    def _report(self) -> None:
        topic = self._subscription.topic_name
        hz = self._meter.rate()
        if hz is None:
            self.get_logger().info(f"rate {topic}: no messages ({self._meter.total} total)")
        else:
            window = (self._meter.last or 0.0) - (self._meter.first or 0.0)
            self.get_logger().info(RATE_LINE_FORMAT.format(
                topic=topic, hz=hz, count=self._meter.count - 1, window=window, total=self._meter.total
            ))
        self._meter.reset()


def main(args: list[str] | None = None) -> int:
    return run_node(RateListener, "rate_listener", args, startup_errors=(MessageTypeError, ValueError))


if __name__ == "__main__":
    sys.exit(main())

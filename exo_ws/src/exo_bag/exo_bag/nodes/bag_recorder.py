"""bag_recorder: record topics to a rosbag2 MCAP bag (the core is ``exo_bag.writer``).

Parameters
----------
bag_path (str)            bag directory to create; refused if it exists. Default
                          ``bags/exo_<YYYYmmdd_HHMMSS>``.
topics (str[])            topics to record; empty = every topic whose type is exo_msgs/* or one
                          of ``STANDARD_TYPES``, discovered every ``discovery_period`` s.
exclude_topics (str[])    topics never recorded (besides /rosout, /parameter_events).
discovery_period (s)      how often the graph is scanned for (new) topics/publishers.
queue_depth (int)         minimum subscription depth, default 10000 (10 s at 1 kHz: stalls of a loaded
                          machine are queued, not dropped; 1000 lost 0.1 % in the 10-minute benchmark).
subject, session, profile, git_revision (str)
                          session metadata in the bag's custom_data (git revision: ``git
                          rev-parse HEAD`` of the working directory when empty).
split_size_mb (MB), split_duration_s (s)
                          start a new storage file after this size / duration (0 = never).
chunk_size_kb (KiB), compression (none|lz4|zstd), flush_period_s (s)
                          MCAP chunking; the open chunk is flushed every flush_period_s, which
                          bounds what a SIGKILL can lose.

QoS: per topic, matched to the publishers (reliable only if all are, transient local only if
all are, depth >= queue_depth); the publishers' offered profiles are stored in the bag.
SIGINT / SIGTERM: the bag is closed (summary, footer, metadata.yaml) and the node exits 0.
Messages are taken raw (CDR bytes, no deserialization) and stamped with the reception time
of the middleware (``received_timestamp``, ns). No executor: the main loop drains every
subscription with ``take_message`` until empty (about 10x less CPU per message than executor
callbacks, which matters at 2 300 msg/s on a shared 2-core machine), then runs discovery and the
periodic flush, and sleeps ``poll_period`` (1 ms) only when nothing was waiting.
"""
from __future__ import annotations

import datetime
import signal
import subprocess
import sys
import time

import rclpy
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from exo_bag.writer import BagWriter, normalize_topic
from exo_bag.errors import BagError
from exo_bag.nodes.bag_convert import matched_qos, message_class, qos_to_dict

STANDARD_TYPES = {
    "sensor_msgs/msg/Imu", "sensor_msgs/msg/JointState", "geometry_msgs/msg/WrenchStamped",
    "diagnostic_msgs/msg/DiagnosticArray", "visualization_msgs/msg/MarkerArray",
    "rosgraph_msgs/msg/Clock", "geometry_msgs/msg/PoseStamped", "std_msgs/msg/String", "tf2_msgs/msg/TFMessage",
}
ALWAYS_EXCLUDED = {"/rosout", "/parameter_events"}


def git_revision() -> str:
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, timeout=5)
        return out.stdout.strip() if out.returncode == 0 else "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


class BagRecorder(Node):
    """Record topics into a rosbag2 MCAP bag with session metadata."""

    def __init__(self):
        super().__init__("bag_recorder")
        stamp = datetime.datetime.now().strftime("%Y%m%d_%H%M%S")
        p = self.declare_parameter
        self.bag_path = p("bag_path", f"bags/exo_{stamp}").value
        self.requested = [normalize_topic(t) for t in p("topics", [""]).value if t]
        self.excluded = {normalize_topic(t) for t in p("exclude_topics", [""]).value if t} | ALWAYS_EXCLUDED
        self.queue_depth = int(p("queue_depth", 10000).value)
        meta = {
            "subject": p("subject", "").value, "session": p("session", "").value,
            "profile": p("profile", "").value, "git_revision": p("git_revision", "").value or git_revision(),
            "recorder": "exo_bag/bag_recorder",
        }
        self.writer = BagWriter(
            self.bag_path, custom_data=meta,
            split_size=int(float(p("split_size_mb", 0.0).value) * 1e6),
            split_duration=float(p("split_duration_s", 0.0).value),
            chunk_size=int(p("chunk_size_kb", 768).value) * 1024,
            compression=p("compression", "none").value,
            flush_period=float(p("flush_period_s", 1.0).value),
        )
        self.subs: dict[str, object] = {}
        self.received: dict[str, int] = {}
        self.discovery_period = float(p("discovery_period", 1.0).value)
        self.poll_period = float(p("poll_period", 0.001).value)
        self.get_logger().info(f"recording to {self.bag_path} ({'all exo topics' if not self.requested else self.requested})")
        self._discover()

    def _wanted(self, topic: str, types: list[str]) -> str | None:
        if topic in self.excluded or topic in self.subs:
            return None
        if self.requested:
            return types[0] if topic in self.requested and types else None
        for t in types:
            if t.startswith("exo_msgs/") or t in STANDARD_TYPES:
                return t
        return None

    def _discover(self) -> None:
        for topic, types in self.get_topic_names_and_types():
            msgtype = self._wanted(topic, types)
            if msgtype is None:
                continue
            pubs = self.get_publishers_info_by_topic(topic)
            if not pubs:
                continue
            offered = [i.qos_profile for i in pubs]
            try:
                cls = message_class(msgtype)
                self.writer.add_topic(topic, msgtype, qos_profiles=[qos_to_dict(q) for q in offered])
            except (ImportError, BagError) as exc:
                self.get_logger().error(f"cannot record {topic} ({msgtype}): {exc}")
                self.excluded.add(topic)
                continue
            qos = matched_qos(offered, self.queue_depth)
            self.received[topic] = 0
            self.subs[topic] = self.create_subscription(
                cls, topic, lambda data, info, t=topic: self._on_message(t, data, info), qos, raw=True)
            self._takers = [(t, s.handle, s.msg_type) for t, s in self.subs.items()]
            self.get_logger().info(f"recording {topic} [{msgtype}] {qos.reliability.name.lower()} depth {qos.depth}")

    def _on_message(self, topic: str, data: bytes, info) -> None:
        stamp = info.get("received_timestamp") if isinstance(info, dict) else None
        if not stamp:
            stamp = self.get_clock().now().nanoseconds
        self.writer.write(topic, stamp, data)
        self.received[topic] += 1

    def drain(self) -> int:
        """Take and write every waiting message of every subscription; return how many."""
        n = 0
        for topic, handle, msg_type in getattr(self, "_takers", ()):
            while True:
                with handle:
                    got = handle.take_message(msg_type, True)
                if got is None:
                    break
                self._on_message(topic, got[0], got[1])
                n += 1
        return n

    def run(self, stop) -> None:
        """Record until ``stop()`` is true (drain, discover, flush; sleep only when idle)."""
        next_discovery = time.monotonic() + self.discovery_period
        while not stop() and rclpy.ok():
            n = self.drain()
            now = time.monotonic()
            if now >= next_discovery:
                self._discover()
                next_discovery = now + self.discovery_period
            self.writer.flush_if_due()
            if n == 0:
                time.sleep(self.poll_period)
        self.drain()

    def close(self) -> None:
        self.writer.close()
        self.get_logger().info(f"bag {self.bag_path} closed: {self.writer.message_count} messages "
                               f"{dict(sorted(self.received.items()))}")


def main(args=None) -> int:
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stop = {"flag": False}

    def _stop(signum, frame):
        stop["flag"] = True

    signal.signal(signal.SIGINT, _stop)
    signal.signal(signal.SIGTERM, _stop)
    try:
        node = BagRecorder()
    except BagError as exc:
        print(f"bag_recorder: {exc}", file=sys.stderr)
        rclpy.try_shutdown()
        return 1
    try:
        node.run(lambda: stop["flag"])
    finally:
        node.close()
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""bag_replay: publish a bag's topics with their original timing (core ``exo_bag.reader``).

Parameters
----------
bag_path (str)          bag: a folder (MCAP or SQLite3 storage, any rosbag2 writer, metadata.yaml
                        versions 1-9 or none) or a lone .db3 / .mcap file (``exo_bag.reader``).
rate (float)            time factor: 2.0 plays twice as fast. > 0.
start_offset (s)        skip the first ``start_offset`` seconds of the bag.
topics (str[])          topics to publish (empty = every replayable topic); an unknown or a
                        non-replayable topic asked for is an error.
loop (bool)             start over at the end (otherwise the node exits by itself, code 0).
publish_clock (bool)    publish rosgraph_msgs/Clock on /clock with each message's bag time.
wait_for_subscribers (int)
                        wait (up to ``wait_timeout`` s) until every topic has this many
                        subscribers before starting (0 = start at once).
start_delay (s)         pause after creating the publishers (discovery) before the first message.
qos_depth (int)         publisher depth. QoS reliability/durability follow the bag's offered profiles.

Timing: message k is published at ``t0 + (stamp_k - stamp_first) / rate`` of the monotonic
clock (sleep, then a busy wait for the last 0.5 ms), so inter-message intervals follow
the bag's reception timestamps independently of how long publishing takes.
Payloads are published as raw CDR bytes (no deserialization), so a topic is replayed when
``exo bag info`` calls it decodable with this environment's definition of its type
(``TopicStatus.replayable``: the bag's definition, if it carries one, equals Jazzy's / exo_msgs';
an installed rclpy class exists). Every other topic is skipped and named in the log with the
reason (no definition, a definition older than Jazzy's such as ``sensor_msgs/Range`` without
``variance``, a type not installed here, a non-CDR MCAP channel).
"""
from __future__ import annotations

import gc
import signal
import sys
import time

import rclpy
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions

from exo_bag.reader import BagReader
from exo_bag.writer import normalize_topic
from exo_bag.errors import BagError
from exo_bag.nodes.bag_convert import message_class, qos_from_dicts

SPIN_WAIT_S = 0.0005  # busy-wait window before each publish, s (short: a spinning process loses the
                      # scheduler's wake-up preference on a loaded machine)


def sleep_until(deadline: float, stop) -> None:
    """Sleep until ``time.monotonic() >= deadline`` (coarse sleep, then busy wait)."""
    while not stop():
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            return
        if remaining > SPIN_WAIT_S:
            time.sleep(min(remaining - SPIN_WAIT_S, 0.1))


class BagReplay(Node):
    """Publish the messages of a bag with their original inter-message timing."""

    def __init__(self):
        super().__init__("bag_replay")
        p = self.declare_parameter
        self.bag_path = p("bag_path", "").value
        self.rate = float(p("rate", 1.0).value)
        self.start_offset = float(p("start_offset", 0.0).value)
        self.topic_filter = [t for t in p("topics", [""]).value if t] or None
        self.loop = bool(p("loop", False).value)
        self.publish_clock = bool(p("publish_clock", False).value)
        self.wait_subs = int(p("wait_for_subscribers", 0).value)
        self.wait_timeout = float(p("wait_timeout", 10.0).value)
        self.start_delay = float(p("start_delay", 0.5).value)
        depth = int(p("qos_depth", 100).value)
        if self.rate <= 0:
            raise BagError(f"parameter rate must be > 0, got {self.rate}")
        if not self.bag_path:
            raise BagError("parameter bag_path is empty")
        self.reader = BagReader(self.bag_path)
        statuses = self.reader.statuses()
        self.skipped: dict[str, str] = {}
        self.publishers_: dict[str, object] = {}
        for topic in self.topic_filter or sorted(self.reader.topics):
            t = topic if topic in self.reader.topics else normalize_topic(topic)
            if t not in self.reader.topics:
                raise BagError(f"topic {t} not in bag {self.bag_path}; it has {sorted(self.reader.topics)}")
            why = statuses[t].why_not_replayable
            cls = None
            if not why:
                try:
                    cls = message_class(self.reader.topics[t])
                except ImportError as exc:
                    why = str(exc)
            if why:
                if self.topic_filter:
                    raise BagError(f"topic {t} ({self.reader.topics[t] or 'no type'}) of bag {self.bag_path} "
                                   f"cannot be replayed: {why}")
                self.skipped[t] = why
                continue
            self.publishers_[t] = self.create_publisher(cls, t, qos_from_dicts(self.reader.qos.get(t, []), depth))
        for t, why in self.skipped.items():
            self.get_logger().warning(f"not replayed: {t} ({self.reader.topics[t] or 'no type'}, "
                                      f"{self.reader.counts.get(t, 0)} messages): {why}")
        if not self.publishers_:
            raise BagError(f"bag {self.bag_path} has no replayable topic: "
                           + "; ".join(f"{t}: {w}" for t, w in self.skipped.items()))
        self.clock_pub = None
        if self.publish_clock:
            from rosgraph_msgs.msg import Clock
            self._clock_cls = Clock
            self.clock_pub = self.create_publisher(
                Clock, "/clock", QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                                            durability=DurabilityPolicy.VOLATILE))
        self.sent: dict[str, int] = {t: 0 for t in self.publishers_}

    def wait_ready(self, stop) -> None:
        deadline = time.monotonic() + self.wait_timeout
        if self.wait_subs > 0:
            while not stop() and time.monotonic() < deadline:
                if all(p.get_subscription_count() >= self.wait_subs for p in self.publishers_.values()):
                    break
                time.sleep(0.05)
        time.sleep(self.start_delay)

    def play_once(self, stop) -> None:
        first = None
        t0 = None
        offset_ns = int(self.start_offset * 1e9)
        for m in self.reader.messages(list(self.publishers_)):
            if stop():
                return
            if first is None:
                first = m.timestamp + offset_ns
            if m.timestamp < first:
                continue
            if t0 is None:
                t0 = time.monotonic()
            sleep_until(t0 + (m.timestamp - first) / 1e9 / self.rate, stop)
            if self.clock_pub is not None:
                c = self._clock_cls()
                c.clock.sec, c.clock.nanosec = divmod(m.timestamp, 10**9)
                self.clock_pub.publish(c)
            self.publishers_[m.topic].publish(m.data)
            self.sent[m.topic] += 1


def main(args=None) -> int:
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    state = {"stop": False}

    def _stop(signum, frame):
        state["stop"] = True

    signal.signal(signal.SIGINT, _stop)
    signal.signal(signal.SIGTERM, _stop)
    stop = lambda: state["stop"]  # noqa: E731
    try:
        node = BagReplay()
    except (BagError, ImportError) as exc:
        print(f"bag_replay: {exc}", file=sys.stderr)
        rclpy.try_shutdown()
        return 1
    code = 0
    gc.disable()  # no collector pauses inside the timed loop (payloads are plain bytes)
    try:
        node.wait_ready(stop)
        while not stop():
            node.play_once(stop)
            if not node.loop:
                break
        time.sleep(0.2)  # let reliable writers deliver the tail
        node.get_logger().info(f"replayed {dict(node.sent)}")
    except BagError as exc:
        node.get_logger().error(str(exc))
        code = 1
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return code


if __name__ == "__main__":
    sys.exit(main())

"""Several exo graph nodes in one process with a direct hand-off (no serialization between them).

rclpy has no intra-process transport: between two nodes of one process a message still goes
through serialization and the DDS loopback. `ExoNode` (the base class of the graph's nodes)
behaves exactly like `rclpy.node.Node` unless a `LocalBus` is active (the `compose` executable
of exo_bringup activates one): then

- a publisher of the process delivers each message object synchronously to the subscriptions of
  the same topic in the process (the subscriber's callback runs inside `publish`), and hands it
  to DDS only when an external subscriber (another process: the recorder, `exo echo`) is
  matched;
- a subscription whose topic has a publisher in the process takes the messages from the bus
  only (no DDS subscription, so nothing arrives twice); the others subscribe through DDS as
  usual (e.g. the shoes from an insole_ingest process). Subscriptions are created once every
  node of the process is built (`LocalBus.finalize`), when all local publishers are known;
- every callback of the composed nodes (timers, DDS subscriptions, bus deliveries, and the
  receive threads that publish) runs under one re-entrant lock, so the nodes' state is never
  touched by two threads at once.

The messages handed over are the publisher's own objects: a subscriber must not modify them
(the graph's nodes only read their inputs).
"""
from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field

from rclpy.node import Node

_BUS: "LocalBus | None" = None


def current_bus() -> "LocalBus | None":
    return _BUS


@dataclass
class _Pending:
    node: Node
    msg_type: type
    topic: str
    callback: object
    qos: object
    kwargs: dict


@dataclass
class LocalBus:
    """The in-process hand-off of one composed process (see the module docstring)."""

    lock: threading.RLock = field(default_factory=threading.RLock)
    publishers: dict = field(default_factory=dict)   # topic -> [BusPublisher]
    local: dict = field(default_factory=dict)        # topic -> [callback]
    pending: list = field(default_factory=list)      # subscriptions to create at finalize
    types: dict = field(default_factory=dict)        # topic -> message type
    finalized: bool = False
    delivered: int = 0
    subscriber_nodes: dict = field(default_factory=dict)  # topic -> {node name} (its subscriptions)

    def activate(self) -> "LocalBus":
        global _BUS
        _BUS = self
        return self

    def deactivate(self) -> None:
        global _BUS
        if _BUS is self:
            _BUS = None

    def _check_type(self, topic: str, msg_type) -> None:
        known = self.types.setdefault(topic, msg_type)
        if known is not msg_type:
            raise TypeError(f"topic {topic}: {msg_type.__name__} and {known.__name__} in one process")

    def finalize(self) -> dict:
        """Create the subscriptions: bus-only where the topic has a local publisher, DDS otherwise.
        Returns {topic: "local" | "dds"}."""
        how = {}
        for p in self.pending:
            if p.topic in self.publishers:
                self.local.setdefault(p.topic, []).append(p.callback)
                how[p.topic] = "local"
            else:
                Node.create_subscription(p.node, p.msg_type, p.topic, self.guarded(p.callback), p.qos, **p.kwargs)
                how.setdefault(p.topic, "dds")
        self.pending.clear()
        self.finalized = True
        return how

    def guarded(self, fn):
        """`fn` run under the bus lock (timers, DDS callbacks, receive threads)."""
        lock = self.lock

        def run(*args, **kw):
            with lock:
                return fn(*args, **kw)
        return run


def subscriber_nodes(node: Node, topic: str) -> set[str]:
    """The names of the nodes subscribed to `topic`: those DDS knows of (other processes, and this
    one's DDS subscriptions) and, in a composed process, those of the process's bus (which DDS
    does not see)."""
    name = node.resolve_topic_name(topic)
    names = {info.node_name for info in node.get_subscriptions_info_by_topic(name)}
    bus = current_bus()
    if bus is not None:
        names |= bus.subscriber_nodes.get(name, set())
    return names


class BusPublisher:
    """A publisher that hands its messages to the process's subscribers, then to DDS if needed."""

    def __init__(self, bus: LocalBus, topic: str, real):
        self.bus, self.topic, self.real = bus, topic, real

    def publish(self, msg) -> None:
        with self.bus.lock:
            for cb in self.bus.local.get(self.topic, ()):
                cb(msg)
                self.bus.delivered += 1
            if self.real.get_subscription_count() > 0:
                self.real.publish(msg)

    def get_subscription_count(self) -> int:
        return self.real.get_subscription_count() + len(self.bus.local.get(self.topic, ()))

    def __getattr__(self, name):  # topic_name, destroy, ...
        return getattr(self.real, name)


class ExoNode(Node):
    """`rclpy.node.Node` that joins the process's `LocalBus` when one is active."""

    def create_publisher(self, msg_type, topic, qos_profile, **kwargs):
        real = super().create_publisher(msg_type, topic, qos_profile, **kwargs)
        bus = current_bus()
        if bus is None:
            return real
        name = self.resolve_topic_name(topic)
        bus._check_type(name, msg_type)
        pub = BusPublisher(bus, name, real)
        bus.publishers.setdefault(name, []).append(pub)
        return pub

    def create_subscription(self, msg_type, topic, callback, qos_profile, **kwargs):
        bus = current_bus()
        if bus is None:
            return super().create_subscription(msg_type, topic, callback, qos_profile, **kwargs)
        if kwargs.get("raw"):
            raise ValueError(f"{self.get_name()}: raw subscription on {topic} cannot join the local bus")
        name = self.resolve_topic_name(topic)
        bus._check_type(name, msg_type)
        bus.subscriber_nodes.setdefault(name, set()).add(self.get_name())
        p = _Pending(self, msg_type, name, callback, qos_profile, kwargs)
        if bus.finalized:  # a late subscription: decide now
            bus.pending.append(p)
            bus.finalize()
        else:
            bus.pending.append(p)
        return p

    def create_timer(self, timer_period_sec, callback, *args, **kwargs):
        bus = current_bus()
        if bus is not None:
            callback = bus.guarded(callback)
        return super().create_timer(timer_period_sec, callback, *args, **kwargs)

    def now_s(self) -> float:
        """The node's ROS time, s. Without simulated time (`use_sim_time`, a /clock) that is the
        system clock, which is read directly: `time.time_ns`, the CLOCK_REALTIME that rcl's ROS
        clock reads then (0.1 + 1 us for the check, against 3.6 us for `get_clock().now()`, which
        builds a Time; measured 2026-12-17; insole_ingest reads it 1000 times a second)."""
        clock = self.get_clock()
        if clock.ros_time_is_active:
            return clock.now().nanoseconds * 1e-9
        return time.time_ns() * 1e-9

    def guarded(self, fn):
        """`fn` under the process's bus lock when composed (for a node's own receive thread)."""
        bus = current_bus()
        return bus.guarded(fn) if bus is not None else fn

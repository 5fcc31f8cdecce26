"""A short-lived rclpy node for the graph tools (`exo topics`, `exo echo`): the only rclpy user here.

Provides the node, a spin-for-a-while helper, topic-name resolution and the QoS that matches a
topic's publishers (as `ros2 topic echo` adapts its QoS).
"""
from __future__ import annotations

import contextlib
import time
from collections.abc import Callable, Iterator

import rclpy
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy


@contextlib.contextmanager
def graph_node(name: str) -> Iterator[tuple[Node, SingleThreadedExecutor]]:
    """A node (with its own context and executor) destroyed and shut down on exit."""
    context = Context()
    rclpy.init(args=[], context=context)
    node = Node(name, context=context, start_parameter_services=False)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    try:
        yield node, executor
    finally:
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown(context=context)


def spin_for(executor: SingleThreadedExecutor, seconds: float, until: Callable[[], bool] | None = None) -> bool:
    """Spin for up to `seconds` s, or until `until()` is true (then returns True)."""
    deadline = time.monotonic() + seconds
    while True:
        if until is not None and until():
            return True
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            return False
        executor.spin_once(timeout_sec=min(0.05, remaining))


def absolute_topic(name: str) -> str:
    """'/imu/frame' from 'imu/frame' (the tools run in the root namespace)."""
    return name if name.startswith("/") else "/" + name


def matching_qos(node: Node, topic: str, depth: int = 100) -> QoSProfile:
    """A QoS compatible with every publisher of `topic` (reliable / transient-local only if all are)."""
    infos = node.get_publishers_info_by_topic(topic)
    reliable = bool(infos) and all(i.qos_profile.reliability == ReliabilityPolicy.RELIABLE for i in infos)
    latched = bool(infos) and all(
        i.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for i in infos
    )
    return QoSProfile(
        depth=depth,
        reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE,
    )

"""`exo echo TOPIC`: print the messages of a topic as YAML text (ROS 2 `ros2 topic echo` stand-in).

Usage::

    exo echo TOPIC [--count N] [--timeout S] [--full] [--max-items K]

The type is resolved from the graph (the topic must appear within ``--timeout`` s, default 5,
and, once found, send its first message within ``--timeout`` s too); the subscription's QoS
matches the publishers. Each message is printed by introspection (:mod:`.msg_text`), followed
by ``---``; sequences longer than ``--max-items`` (default 5) are shortened unless ``--full``.
Exit 0 after N messages (or on Ctrl-C without ``--count``); 1 with a message naming the topic
when it does not exist, has several types, or stays silent.
"""
from __future__ import annotations

import argparse
import sys

from rclpy.executors import ExternalShutdownException

from .errors import GraphToolError, MessageTypeError, TopicNotFound
from .graph_client import absolute_topic, graph_node, matching_qos, spin_for
from .msg_text import message_to_text
from .msg_types import import_message


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="exo echo", description="print the messages of a topic")
    p.add_argument("topic")
    p.add_argument("--count", type=int, default=None, metavar="N", help="exit after N messages")
    p.add_argument("--timeout", type=float, default=5.0, metavar="S",
                   help="s to wait for the topic to appear, then for its first message (default 5)")
    p.add_argument("--full", action="store_true", help="print sequences in full (valid YAML)")
    p.add_argument("--max-items", type=int, default=5, metavar="K", help="items shown per sequence (default 5)")
    args = p.parse_args(argv)
    if args.count is not None and args.count < 1 or args.max_items < 1 or args.timeout <= 0:
        print("exo echo: error: --count and --max-items must be >= 1, --timeout > 0", file=sys.stderr)
        return 2
    try:
        return echo(absolute_topic(args.topic), args.count, args.timeout, args.full, args.max_items)
    except GraphToolError as exc:
        print(f"exo echo: error: {exc}", file=sys.stderr)
        return 1


def echo(topic: str, count: int | None, timeout: float, full: bool, max_items: int) -> int:
    """Print the messages of `topic` (see the module docstring); returns the exit code."""
    with graph_node("exo_echo") as (node, executor):
        def types_of() -> list[str]:
            return dict(node.get_topic_names_and_types()).get(topic, [])

        if not spin_for(executor, timeout, until=lambda: bool(types_of()) and node.count_publishers(topic) > 0):
            known = sorted(n for n, _ in node.get_topic_names_and_types())
            raise TopicNotFound(
                f"topic '{topic}' has no publisher in the ROS graph after {timeout:g} s"
                f" (topics seen: {', '.join(known) or 'none'})"
            )
        types = types_of()
        if len(types) != 1:
            raise MessageTypeError(f"topic '{topic}' has several types: {', '.join(types)}")
        msg_type = import_message(types[0])
        received = 0

        def on_message(msg: object) -> None:
            nonlocal received
            if count is not None and received >= count:
                return
            received += 1
            sys.stdout.write(message_to_text(msg, full=full, max_items=max_items) + "\n---\n")
            sys.stdout.flush()

        node.create_subscription(msg_type, topic, on_message, matching_qos(node, topic))
        try:
            if not spin_for(executor, timeout, until=lambda: received > 0):
                raise TopicNotFound(f"topic '{topic}' ({types[0]}) sent no message within {timeout:g} s")
            while count is None or received < count:
                executor.spin_once(timeout_sec=0.1)
        except (KeyboardInterrupt, ExternalShutdownException):
            return 0 if count is None else 130
        return 0

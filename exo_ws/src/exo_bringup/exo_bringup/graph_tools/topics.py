"""`exo topics`: list the topics of the ROS graph with their types, publisher counts and rates.

Usage::

    exo topics [--duration S] [--discovery S]

Waits ``--discovery`` s (default 1) for the graph, then counts each topic's messages for
``--duration`` s (default 2) with raw (not deserialized) subscriptions whose QoS matches the
publishers (topics appearing during the measurement are added when seen). Rate = (n - 1) / (t_last - t_first) Hz (:mod:`.rate`); '-' when fewer than two
messages arrived, '?' when the type's Python module is not importable here.
"""
from __future__ import annotations

import argparse
import sys
import time
from dataclasses import dataclass

from .errors import MessageTypeError
from .graph_client import graph_node, matching_qos, spin_for
from .msg_types import import_message
from .rate import RateMeter


@dataclass
class TopicRow:
    """One line of the listing."""

    name: str
    types: list[str]
    publishers: int
    rate_hz: float | None
    measurable: bool


def survey(duration: float, discovery: float) -> list[TopicRow]:
    """Discover the topics (s) and measure their rates for `duration` s.

    Topics discovered during the measurement are subscribed when seen (the graph is re-read
    every 0.5 s), so their rate is measured over the rest of the window.
    """
    with graph_node("exo_topics") as (node, executor):
        spin_for(executor, discovery)
        types_of: dict[str, list[str]] = {}
        meters: dict[str, RateMeter] = {}

        def subscribe_new() -> None:
            for name, types in node.get_topic_names_and_types():
                if name in types_of:
                    continue
                types_of[name] = list(types)
                try:
                    msg_type = import_message(types[0])
                except MessageTypeError:
                    continue
                meter = meters[name] = RateMeter()
                node.create_subscription(
                    msg_type, name, lambda _raw, m=meter: m.tick(time.monotonic()),
                    matching_qos(node, name), raw=True,
                )

        deadline = time.monotonic() + duration
        while (remaining := deadline - time.monotonic()) > 0:
            subscribe_new()
            spin_for(executor, min(0.5, remaining))
        return [
            TopicRow(name, types_of[name], node.count_publishers(name),
                     meters[name].rate() if name in meters else None, name in meters)
            for name in sorted(types_of)
        ]


def format_rows(rows: list[TopicRow]) -> str:
    """The listing as aligned text columns: topic, type, publishers, rate."""
    table = [("TOPIC", "TYPE", "PUBS", "RATE")]
    for r in rows:
        rate = "?" if not r.measurable else "-" if r.rate_hz is None else f"{r.rate_hz:.2f} Hz"
        table.append((r.name, ",".join(r.types), str(r.publishers), rate))
    widths = [max(len(row[i]) for row in table) for i in range(4)]
    return "\n".join("  ".join(c.ljust(w) for c, w in zip(row, widths)).rstrip() for row in table)


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(prog="exo topics", description="list topics with types and rates")
    p.add_argument("--duration", type=float, default=2.0, metavar="S", help="s of rate measurement (default 2)")
    p.add_argument("--discovery", type=float, default=1.0, metavar="S", help="s to discover the graph (default 1)")
    args = p.parse_args(argv)
    if args.duration <= 0 or args.discovery < 0:
        print("exo topics: error: --duration must be > 0 and --discovery >= 0", file=sys.stderr)
        return 2
    print(format_rows(survey(args.duration, args.discovery)))
    return 0

"""Every exo_msgs type survives a publish in one process and a receive in another.

A peer process (msg_roundtrip_peer.py) publishes each type, filled with seeded random
non-default values by introspection (nested standard messages, sequences, fixed arrays,
strings); this process regenerates the same messages from the seed and compares the received
ones field by field (bit-exact). One peer and one subscriber node serve all the parametrized tests.
"""
from __future__ import annotations

import time
from pathlib import Path

import pytest
import rclpy
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node

import msg_fill
from graph_helpers import GraphSession, python_command

SEED = 20261214
NAMES = msg_fill.exo_msg_names()


@pytest.fixture(scope="module")
def received():
    """Start the peer, receive one message of every type (at most ~20 s), return {name: msg}."""
    got: dict[str, object] = {}
    context = Context()
    rclpy.init(args=[], context=context)
    node = Node("msg_roundtrip_receiver", context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    with GraphSession() as session:
        for name in NAMES:
            cls = msg_fill.message_class(f"exo_msgs/{name}")
            node.create_subscription(cls, f"/roundtrip/{name}", lambda m, n=name: got.setdefault(n, m), 10)
        peer = session.start(python_command(Path(__file__).with_name("msg_roundtrip_peer.py"), str(SEED)),
                             name="peer", cwd=Path(__file__).parent)
        peer.wait_for_line(r"^ready \d+", timeout=20)
        deadline = time.monotonic() + 20
        while len(got) < len(NAMES) and time.monotonic() < deadline and peer.running:
            executor.spin_once(timeout_sec=0.05)
        code = peer.stop()
        assert code == 0, (f"peer exit code {code} ({len(got)} of {len(NAMES)} types received, "
                           f"{time.monotonic() - deadline + 20:.1f} s after 'ready'):\n{peer.tail()}")
    executor.shutdown()
    node.destroy_node()
    rclpy.try_shutdown(context=context)
    return got


def test_all_twelve_types_are_covered():
    assert len(NAMES) == 12, NAMES


@pytest.mark.parametrize("name", NAMES)
def test_filled_message_differs_from_default_in_every_field(name):
    """Guard: the fill sets every field, so a receiver seeing defaults would fail the round trip."""
    cls = msg_fill.message_class(f"exo_msgs/{name}")
    filled = msg_fill.random_message(cls, msg_fill.rng_for(SEED, name))
    changed = {d.split(".")[0].split("[")[0].split(":")[0] for d in msg_fill.diff_messages(cls(), filled)}
    assert changed == set(cls.get_fields_and_field_types()), changed


def test_diff_finds_a_single_nested_change():
    from exo_msgs.msg import PaexoForces
    a = msg_fill.random_message(PaexoForces, msg_fill.rng_for(1, "x"))
    b = msg_fill.random_message(PaexoForces, msg_fill.rng_for(1, "x"))
    assert msg_fill.diff_messages(a, b) == []
    cov = list(b.wrenches.covariances)
    cov[-1] += 1e-12
    b.wrenches.covariances = cov
    b.wrenches.source = a.wrenches.source + "x"
    diff = msg_fill.diff_messages(a, b)
    assert [d.split(":")[0] for d in diff] == ["wrenches.source", f"wrenches.covariances[{len(cov) - 1}]"], diff


@pytest.mark.graph
@pytest.mark.parametrize("name", NAMES)
def test_roundtrip_preserves_every_field(received, name):
    assert name in received, f"no {name} received from the peer (got {sorted(received)})"
    cls = msg_fill.message_class(f"exo_msgs/{name}")
    expected = msg_fill.random_message(cls, msg_fill.rng_for(SEED, name))
    assert msg_fill.diff_messages(expected, received[name]) == []

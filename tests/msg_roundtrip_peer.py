"""Publisher peer of test_msgs_roundtrip.py: publishes every exo_msgs type, seeded random values.

Usage: python msg_roundtrip_peer.py SEED [PERIOD_S]
Publishes message `Name` on /roundtrip/<Name> (reliable, depth 10) every PERIOD_S s (default
0.2), the same message each time: msg_fill.random_message(cls, msg_fill.rng_for(SEED, Name)).
Prints 'ready N' once its N publishers exist; exits cleanly on SIGINT/SIGTERM.

It runs like every node of the graph (`exo_runtime.node_runner.run_node`): a stop signal that lands
while the timer callback is publishing is a clean stop, not a crash. With a plain `rclpy.spin` that
race ended the peer with exit code 1 ("context is not valid"), about one clean-clone run in three,
and failed the 12 round-trip tests at once.
"""
from __future__ import annotations

import sys

from rclpy.node import Node

from exo_runtime.node_runner import run_node

import msg_fill


class RoundtripPeer(Node):
    def __init__(self, seed: int, period: float):
        super().__init__("msg_roundtrip_peer")
        self._pairs = []
        for name in msg_fill.exo_msg_names():
            cls = msg_fill.message_class(f"exo_msgs/{name}")
            msg = msg_fill.random_message(cls, msg_fill.rng_for(seed, name))
            self._pairs.append((self.create_publisher(cls, f"/roundtrip/{name}", 10), msg))
        self.create_timer(period, self._publish)
        print(f"ready {len(self._pairs)}", flush=True)

    def _publish(self) -> None:
        for pub, msg in self._pairs:
            pub.publish(msg)


def main() -> int:
    seed = int(sys.argv[1])
    period = float(sys.argv[2]) if len(sys.argv) > 2 else 0.2
    return run_node(lambda: RoundtripPeer(seed, period), "msg_roundtrip_peer", args=[])


if __name__ == "__main__":
    sys.exit(main())

"""flight_game: the W-EXOS Flight Simulator game node (seed 001 §4.5.2; core exo_control.game.flight).

Subscribes `wexos/state` (exo_msgs/WexosState: J1 -> roll, J2 -> pitch). Publishes at
`rate_hz` `game/aircraft` (exo_msgs/AircraftState), `game/target` (exo_msgs/GameTarget,
game "flight", radius = hit radius) and `game/status` (exo_msgs/GameStatus, trial = target
index, block 1, phase REACH / DONE, result of the last trial); `/diagnostics`. The game
starts at the first joint state; without a state for `stale_timeout_s` the aircraft keeps
the last joint values.
"""
from __future__ import annotations

import sys

import rclpy
from exo_runtime.node_runner import run_node
from diagnostic_msgs.msg import DiagnosticArray
from exo_runtime.diagnostics import OK, WARN, diagnostic_array
from exo_msgs.msg import AircraftState, GameStatus, GameTarget, WexosState
from rclpy.node import Node

from exo_control.errors import GameConfigError
from exo_control.game.flight import FlightGame, FlightParams


class FlightGameNode(Node):
    def __init__(self):
        super().__init__("flight_game")
        d = self.declare_parameter
        d("state_topic", "wexos/state")
        d("aircraft_topic", "game/aircraft")
        d("target_topic", "game/target")
        d("status_topic", "game/status")
        d("rate_hz", 50.0)
        d("session", "assist")
        d("stale_timeout_s", 0.5)
        defaults = FlightParams()
        for name in FlightParams.__dataclass_fields__:
            d(name, getattr(defaults, name))
        g = lambda n: self.get_parameter(n).value  # noqa: E731
        try:
            params = FlightParams(**{n: type(getattr(defaults, n))(g(n)) for n in FlightParams.__dataclass_fields__})
        except GameConfigError as exc:
            raise SystemExit(f"flight_game: {exc}")
        self.game = FlightGame(params)
        self.session = str(g("session"))
        self.dt = 1.0 / float(g("rate_hz"))
        self.q = None
        self.pub_a = self.create_publisher(AircraftState, g("aircraft_topic"), 10)
        self.pub_t = self.create_publisher(GameTarget, g("target_topic"), 10)
        self.pub_s = self.create_publisher(GameStatus, g("status_topic"), 10)
        self.diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.create_subscription(WexosState, g("state_topic"), self.on_state, 10)
        self.create_timer(self.dt, self.tick)
        self.create_timer(1.0, self.publish_diagnostics)

    def on_state(self, msg):
        self.q = (float(msg.joint_position[0]), float(msg.joint_position[1]))

    def tick(self):
        if self.q is None:
            return
        try:
            self.game.step(self.q[0], self.q[1], self.dt)
        except GameConfigError as exc:
            self.get_logger().warn(str(exc))
            return
        stamp = self.get_clock().now().to_msg()
        g, a = self.game, self.game.aircraft
        am = AircraftState()
        am.header.stamp = stamp
        am.header.frame_id = "game"
        am.position.x, am.position.y, am.position.z = (float(v) for v in a.position)
        am.heading, am.roll, am.pitch, am.speed = a.heading, a.roll, a.pitch, g.p.speed
        self.pub_a.publish(am)
        if g.target is not None:
            tm = GameTarget(game="flight", target_id=g.target_id, radius=g.p.hit_radius)
            tm.header.stamp = stamp
            tm.header.frame_id = "game"
            tm.position.x, tm.position.y, tm.position.z = (float(v) for v in g.target)
            self.pub_t.publish(tm)
        sm = GameStatus(game="flight", session=self.session, block=1, trial=g.target_id, phase=g.phase,
                        result=g.result, target_id=g.target_id, trial_time=float(g.trial_time))
        sm.header.stamp = stamp
        self.pub_s.publish(sm)

    def publish_diagnostics(self):
        running = self.q is not None
        self.diag.publish(diagnostic_array(
            self.get_clock().now().to_msg(), "flight_game", "flight_simulator", OK if running else WARN,
            "running" if running else "waiting for wexos/state",
            [("target", self.game.target_id), ("hits", sum(r == 1 for r in self.game.results))]))


def main(args: list[str] | None = None) -> int:
    return run_node(FlightGameNode, "flight_game", args, startup_errors=(GameConfigError, ValueError))


if __name__ == "__main__":
    sys.exit(main())

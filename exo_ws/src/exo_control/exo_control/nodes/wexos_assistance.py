"""wexos_assistance: W-EXOS three-layer assistive controller node (seed 001 §4.5.2.4, eq. 4.8-4.11).

Subscribes `wexos/state` (exo_msgs/WexosState), `game/aircraft` (exo_msgs/AircraftState),
`game/target` (exo_msgs/GameTarget, game "flight"). Publishes `wexos/command`
(exo_msgs/WexosCommand) for every state and, from a watchdog timer, a zero-torque command
with fault "stale_joint_state" when no state arrived for `stale_timeout_s`; `/diagnostics`.
The game errors e_J1, e_J2 are computed here from the aircraft and the target
(exo_control.game.flight); without fresh game data (`game_timeout_s`) they are 0.
"""
from __future__ import annotations

import numpy as np
import sys

import rclpy
from exo_runtime.node_runner import run_node
from diagnostic_msgs.msg import DiagnosticArray
from exo_runtime.diagnostics import OK, WARN, diagnostic_array
from exo_msgs.msg import AircraftState, GameTarget, WexosCommand, WexosState
from rclpy.node import Node

from exo_control.errors import ExoControlError
from exo_control.game.flight import heading_error_deg, vertical_error
from exo_control.wexos.control import (MODE_NAMES, MODE_POSITION, AssistanceGains, FrictionCompensation,
                                       GravityModel, PositionGains, WexosController)
from exo_control.wexos.kinematics import DeviceRanges
from exo_control.wexos.safety import SafetyLimits
from exo_control.wexos.transmission import Transmission


class WexosAssistance(Node):
    def __init__(self):
        super().__init__("wexos_assistance")
        d = self.declare_parameter
        d("mode", "assist")                      # off | transparent | assist | position
        d("state_topic", "wexos/state")
        d("command_topic", "wexos/command")
        d("aircraft_topic", "game/aircraft")
        d("target_topic", "game/target")
        d("watchdog_rate_hz", 20.0)
        d("stale_timeout_s", 0.1)
        d("game_timeout_s", 1.0)
        d("kp_j1_nm_per_deg", 0.016)
        d("kp_j2_nm_per_unit", 0.010)
        d("assist_saturation_nm", 2.0)
        d("k_f1", [0.3, 0.01, 0.01])
        d("k_f2", [0.7, 0.01, 0.01])
        d("v_ft_deg_s", [0.7, 11.0, 11.0])
        d("gravity_sin_nm", [0.0, 0.0, 0.0])
        d("gravity_cos_nm", [0.0, 0.0, 0.0])
        d("joint_torque_limit_nm", [6.38, 2.24, 2.24])
        d("range_lower_deg", [-110.0, -46.0, -87.0])
        d("range_upper_deg", [110.0, 16.0, 72.0])
        d("range_margin_deg", 1.0)
        d("position_kp", [100.0, 50.0, 50.0])
        d("position_kv", [1.0, 0.5, 0.5])
        d("position_reference_deg", [0.0, 0.0, 0.0])
        d("torque_constant_nm_per_a", [0.0335, 0.0206, 0.0206])
        g = lambda n: self.get_parameter(n).value  # noqa: E731
        mode = str(g("mode")).lower()
        if mode not in MODE_NAMES:
            raise SystemExit(f"wexos_assistance: parameter mode: unknown '{mode}' (one of {list(MODE_NAMES)})")
        self.mode = MODE_NAMES[mode]
        ranges = DeviceRanges(tuple(g("range_lower_deg")), tuple(g("range_upper_deg")))
        self.ctrl = WexosController(
            transmission=Transmission(torque_constant=tuple(g("torque_constant_nm_per_a"))),
            friction=FrictionCompensation(tuple(g("k_f1")), tuple(g("k_f2")), tuple(g("v_ft_deg_s"))),
            gravity=GravityModel(tuple(g("gravity_sin_nm")), tuple(g("gravity_cos_nm"))),
            gains=AssistanceGains(g("kp_j1_nm_per_deg"), g("kp_j2_nm_per_unit"), g("assist_saturation_nm")),
            position_gains=PositionGains(tuple(g("position_kp")), tuple(g("position_kv"))),
            limits=SafetyLimits(tuple(g("joint_torque_limit_nm")), ranges, g("range_margin_deg"),
                                g("stale_timeout_s")))
        self.q_ref = np.radians(np.asarray(g("position_reference_deg"), float))
        self.game_timeout = float(g("game_timeout_s"))
        self.aircraft = None
        self.target = None
        self.t_game = None
        self.last_state = None
        self.t_state = None
        self.n_cmd = 0
        self.pub = self.create_publisher(WexosCommand, g("command_topic"), 10)
        self.diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.create_subscription(WexosState, g("state_topic"), self.on_state, 10)
        self.create_subscription(AircraftState, g("aircraft_topic"), self.on_aircraft, 10)
        self.create_subscription(GameTarget, g("target_topic"), self.on_target, 10)
        self.create_timer(1.0 / float(g("watchdog_rate_hz")), self.on_watchdog)
        self.create_timer(1.0, self.publish_diagnostics)
        self.last_faults: list = []

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def on_aircraft(self, msg):
        self.aircraft = msg
        self.t_game = self._now()

    def on_target(self, msg):
        if msg.game == "flight":
            self.target = msg

    def errors(self) -> tuple:
        if self.aircraft is None or self.target is None or self.t_game is None \
                or self._now() - self.t_game > self.game_timeout:
            return 0.0, 0.0
        a, t = self.aircraft.position, self.target.position
        pa, pt = (a.x, a.y, a.z), (t.x, t.y, t.z)
        return heading_error_deg(pa, self.aircraft.heading, pt), vertical_error(pa, pt)

    def on_state(self, msg):
        self.last_state = msg
        self.t_state = self._now()
        self.compute_and_publish(0.0)

    def on_watchdog(self):
        age = None if self.t_state is None else self._now() - self.t_state
        if age is None or age > self.ctrl.limits.stale_timeout_s:
            self.compute_and_publish(age)

    def compute_and_publish(self, age):
        e1, e2 = self.errors()
        q = np.zeros(3) if self.last_state is None else np.asarray(self.last_state.joint_position, float)
        qd = np.zeros(3) if self.last_state is None else np.asarray(self.last_state.joint_velocity, float)
        try:
            out = self.ctrl.command(self.mode, q, qd, e1, e2, state_age_s=age,
                                    q_des=self.q_ref if self.mode == MODE_POSITION else None)
        except ExoControlError as exc:  # defensive: the controller reports faults itself
            self.get_logger().warn(str(exc))
            return
        m = WexosCommand()
        m.header.stamp = self.get_clock().now().to_msg()
        m.mode = self.mode
        m.joint_torque = [float(v) for v in out.joint_torque]
        m.assistive_torque = [float(v) for v in out.assistive_torque]
        m.motor_torque = [float(v) for v in out.motor_torque]
        m.motor_current = [float(v) for v in out.motor_current]
        m.e_j1, m.e_j2 = float(e1), float(e2)
        m.faults = list(out.faults)
        self.pub.publish(m)
        self.n_cmd += 1
        self.last_faults = out.faults

    def publish_diagnostics(self):
        self.diag.publish(diagnostic_array(
            self.get_clock().now().to_msg(), "wexos_assistance", "wexos", WARN if self.last_faults else OK,
            ", ".join(self.last_faults) if self.last_faults else "ok", [("commands", self.n_cmd), ("mode", self.mode)]))


def main(args: list[str] | None = None) -> int:
    return run_node(WexosAssistance, "wexos_assistance", args, startup_errors=(ExoControlError, ValueError))


if __name__ == "__main__":
    sys.exit(main())

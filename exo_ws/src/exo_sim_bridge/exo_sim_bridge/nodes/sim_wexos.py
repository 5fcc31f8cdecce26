"""sim_wexos: simulated W-EXOS device (and optionally the subject holding it) (seed 001 Ch. 4).

Core: exo_sim_bridge.wexos.device (inertia, eq.-4.8-shaped friction, stoppers) and
exo_sim_bridge.wexos.subject (delayed, noisy pilot with a grip-force model).
Subscribes `wexos/command` (exo_msgs/WexosCommand: joint_torque applied; zero torque when no
command for `command_timeout_s`), `game/aircraft` + `game/target` (what the simulated subject
sees). Publishes `wexos/state` (exo_msgs/WexosState) at `rate_hz`; `/diagnostics`.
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

from exo_control.game.flight import heading_error_deg, vertical_error
from exo_control.wexos.control import FrictionCompensation
from exo_control.wexos.kinematics import WexosKinematics
from exo_sim_bridge.wexos.device import SIM_FRICTION, DeviceParams, WexosDevice
from exo_sim_bridge.wexos.subject import SimulatedSubject, SubjectParams


class SimWexos(Node):
    def __init__(self):
        super().__init__("sim_wexos")
        d = self.declare_parameter
        d("state_topic", "wexos/state")
        d("command_topic", "wexos/command")
        d("aircraft_topic", "game/aircraft")
        d("target_topic", "game/target")
        d("rate_hz", 100.0)
        d("command_timeout_s", 0.2)
        d("inertia", list(DeviceParams().inertia))
        d("friction_k_f1", list(SIM_FRICTION.k_f1))
        d("friction_k_f2", list(SIM_FRICTION.k_f2))
        d("friction_v_ft_deg_s", list(SIM_FRICTION.v_ft_deg_s))
        d("subject", True)
        d("subject_seed", 0)
        d("subject_delay_s", SubjectParams().delay_s)
        g = lambda n: self.get_parameter(n).value  # noqa: E731
        self.dt = 1.0 / float(g("rate_hz"))
        self.cmd_timeout = float(g("command_timeout_s"))
        fr = FrictionCompensation(tuple(g("friction_k_f1")), tuple(g("friction_k_f2")), tuple(g("friction_v_ft_deg_s")))
        p = DeviceParams(inertia=tuple(g("inertia")), friction=fr)
        self.dev = WexosDevice(p)
        self.kin = WexosKinematics()
        self.rng = np.random.default_rng(int(g("subject_seed")))
        self.subject = None
        if g("subject"):
            sp = SubjectParams(delay_s=float(g("subject_delay_s")))
            self.subject = SimulatedSubject(sp, self.dt, self.rng, (p.ranges.lower[1], p.ranges.upper[1]))
        self.tau = np.zeros(3)
        self.t_cmd = None
        self.aircraft = None
        self.target = None
        self.n_cmd = 0
        self.pub = self.create_publisher(WexosState, g("state_topic"), 10)
        self.diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.create_subscription(WexosCommand, g("command_topic"), self.on_command, 10)
        self.create_subscription(AircraftState, g("aircraft_topic"), lambda m: setattr(self, "aircraft", m), 10)
        self.create_subscription(GameTarget, g("target_topic"), self.on_target, 10)
        self.create_timer(self.dt, self.tick)
        self.create_timer(1.0, self.publish_diagnostics)

    def _now(self):
        return self.get_clock().now().nanoseconds * 1e-9

    def on_command(self, msg):
        tau = np.asarray(msg.joint_torque, float)
        self.tau = tau if np.all(np.isfinite(tau)) else np.zeros(3)
        self.t_cmd = self._now()
        self.n_cmd += 1

    def on_target(self, msg):
        if msg.game == "flight":
            self.target = msg

    def tick(self):
        stale = self.t_cmd is None or self._now() - self.t_cmd > self.cmd_timeout
        tau_cmd = np.zeros(3) if stale else self.tau
        tau_h = np.zeros(3)
        grasp = 0.0
        if self.subject is not None:
            e1 = e2 = 0.0
            if self.aircraft is not None and self.target is not None:
                a, t = self.aircraft.position, self.target.position
                e1 = heading_error_deg((a.x, a.y, a.z), self.aircraft.heading, (t.x, t.y, t.z))
                e2 = vertical_error((a.x, a.y, a.z), (t.x, t.y, t.z))
            self.subject.observe(e1, e2)
            tau_h = self.subject.torque(self.dev.q, self.dev.qd)
            grasp = self.subject.grasp_force()
        self.dev.step(tau_cmd, tau_h, self.dt)
        m = WexosState()
        m.header.stamp = self.get_clock().now().to_msg()
        m.header.frame_id = "wexos_base"
        m.joint_position = [float(v) for v in self.dev.q]
        m.joint_velocity = [float(v) for v in self.dev.qd]
        m.motor_position = [float(v) for v in self.dev.motor_position]
        m.wrist_angles = [float(v) for v in self.kin.forward_wrist_angles(self.dev.q)]
        m.grasp_force = float(grasp)
        self.pub.publish(m)

    def publish_diagnostics(self):
        commanded = self.t_cmd is not None
        self.diag.publish(diagnostic_array(
            self.get_clock().now().to_msg(), "sim_wexos", "sim_wexos", OK if commanded else WARN,
            "commanded" if commanded else "no wexos/command yet", [("commands", self.n_cmd)]))


def main(args: list[str] | None = None) -> int:
    return run_node(SimWexos, "sim_wexos", args, startup_errors=(ValueError,))


if __name__ == "__main__":
    sys.exit(main())

"""game_targets: the overhead pointing task of seed 003 §III (core: exo_control.game.overhead).

Subscribes ``human_state`` (exo_msgs/HumanState); the tool tip is computed from it with the
model and ``tool_length`` / ``tool_axis`` (``game.overhead_geometry``). Publishes
``game/target`` (exo_msgs/GameTarget, transient-local: late joiners get the current target) at
every new trial, and ``game/status`` (exo_msgs/GameStatus) at every human-state frame, at every
trial end (with that trial's result) and on timer ticks when no state arrives (timeouts and breaks
still run). Bad frames: diagnostic on ``/diagnostics`` naming the field, the game continues.

The screen centre is the tool tip in the calibration posture (right shoulder and elbow flexed
90 deg) at the base pose of the first valid human state, unless ``screen_center`` is given
([x, y, z] m, world). Parameters: urdf_path, session ("NE"), seed (0), subject_height (1.793 m),
start_angle_deg (45: start points at 45/135/225/315 deg from world +x, see game.overhead_geometry),
tool_length (0.25 m), tool_axis ([0, -1, 0], RightHand frame), trial_timeout (20 s), hold_time
(2 s), break_time (30 s), time_scale (1.0, multiplies breaks), contact_tolerance (0.02 m),
start_tolerance (0.03 m), start_dwell (0.5 s), screen_center ([] = calibrate), tick_rate_hz (20).
"""
from __future__ import annotations

import sys

import rclpy
from exo_runtime.node_runner import run_node
from diagnostic_msgs.msg import DiagnosticArray
from exo_runtime.diagnostics import ERROR, diagnostic_array
from exo_msgs.msg import GameStatus, GameTarget, HumanState
from exo_runtime.composition import ExoNode
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data

from exo_estimation import convert
from exo_estimation.errors import ModelError
from exo_estimation.model.resolve import resolve_urdf
from exo_control.errors import ExoControlError, StateError
from exo_control.game import overhead_geometry as G
from exo_control.game.overhead import EventKind, OverheadGame, OverheadProtocol
from exo_control.paexo import kinematics as K

NODE_NAME = "game_targets"
TARGET_QOS = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)


def tool_tip_from_state(model, data, offset, required, msg: HumanState):
    """World tool-tip position (m) of one HumanState (StateError names a bad field)."""
    p, o = convert.base_pose_from_msg(msg)
    q = K.configuration_from_state(model, list(msg.joint_names), list(msg.position), p, o, required)
    return q, G.tool_tip_position(model, data, q, offset)


def target_message(target, stamp) -> GameTarget:
    out = GameTarget()
    out.header.stamp = stamp
    out.header.frame_id = "world"
    out.game = "overhead"
    out.target_id = target.target_id
    out.position.x, out.position.y, out.position.z = (float(v) for v in target.position)
    out.radius = float(target.radius)
    out.start_point.x, out.start_point.y, out.start_point.z = (float(v) for v in target.start_point)
    out.start_index = int(target.start_index)
    return out


def status_message(status, stamp, block=None, trial=None, target_id=None, result=None, phase=None) -> GameStatus:
    out = GameStatus()
    out.header.stamp = stamp
    out.game = "overhead"
    out.session = status.session
    out.block = int(status.block if block is None else block)
    out.trial = int(status.trial if trial is None else trial)
    out.phase = int(status.phase if phase is None else phase)
    out.result = int(status.result if result is None else result)
    out.target_id = int(status.target_id if target_id is None else target_id)
    out.trial_time = float(status.trial_time)
    return out


class GameTargets(ExoNode):
    """Thin adapter: HumanState -> tool tip -> OverheadGame -> GameTarget / GameStatus."""

    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        P = self.declare_parameter
        urdf = str(P("urdf_path", "").value)
        if not urdf:
            raise ExoControlError("parameter urdf_path is empty: a 48-DoF human URDF is required")
        import pinocchio as pin
        try:
            self._model = pin.buildModelFromUrdf(str(resolve_urdf(urdf, str(P("models_dir", "").value) or None)),
                                                 pin.JointModelFreeFlyer())
        except (ValueError, RuntimeError, OSError, ModelError) as exc:
            raise ExoControlError(f"urdf_path {urdf!r}: {exc}") from None
        self._data = self._model.createData()
        self._offset = G.tool_offset(float(P("tool_length", G.DEFAULT_TOOL_LENGTH).value),
                                     list(P("tool_axis", list(G.DEFAULT_TOOL_AXIS)).value))
        self._required = K.required_joints(self._model, [G.TOOL_LINK])
        self._settings = dict(
            session=str(P("session", "NE").value), seed=int(P("seed", 0).value),
            subject_height=float(P("subject_height", 1.793).value),
            start_angle_deg=float(P("start_angle_deg", 45.0).value),
            trial_timeout=float(P("trial_timeout", 20.0).value), hold_time=float(P("hold_time", 2.0).value),
            break_time=float(P("break_time", 30.0).value), time_scale=float(P("time_scale", 1.0).value),
            contact_tolerance=float(P("contact_tolerance", 0.02).value),
            start_tolerance=float(P("start_tolerance", 0.03).value),
            start_dwell=float(P("start_dwell", 0.5).value))
        centre = list(P("screen_center", Parameter.Type.DOUBLE_ARRAY).value or [])  # unset = calibrate
        tick = float(P("tick_rate_hz", 20.0).value)
        self._game = self._make_game(centre) if centre else None
        self._last_target_id = 0
        self._last_state_time = None
        self._target_pub = self.create_publisher(GameTarget, "game/target", TARGET_QOS)
        self._status_pub = self.create_publisher(GameStatus, "game/status", 10)
        self._diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self._sub = self.create_subscription(HumanState, "human_state", self._on_state, qos_profile_sensor_data)
        self._timer = self.create_timer(1.0 / tick, self._on_tick) if tick > 0 else None
        self.get_logger().info(f"overhead game, session {self._settings['session']}, seed {self._settings['seed']}")

    def _make_game(self, centre) -> OverheadGame:
        game = OverheadGame(OverheadProtocol(target=tuple(float(v) for v in centre), **self._settings))
        self.get_logger().info(f"screen centre {[round(float(v), 4) for v in centre]} m")
        return game

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _on_state(self, msg: HumanState) -> None:
        try:
            q, tip = tool_tip_from_state(self._model, self._data, self._offset, self._required, msg)
            if self._game is None:
                self._game = self._make_game(G.screen_center(self._model, self._offset, q[:3], q[3:7]))
        except ExoControlError as exc:
            self._diagnostic(ERROR, f"frame ignored: {exc}",
                             exc.field if isinstance(exc, StateError) else "")
            return
        now = self._now()
        self._last_state_time = now
        self._step(now, tip, msg.header.stamp)

    def _on_tick(self) -> None:
        if self._game is None:
            return
        now = self._now()
        if self._last_state_time is None or now - self._last_state_time > 0.1:
            self._step(now, None, self.get_clock().now().to_msg())

    def _step(self, now: float, tip, stamp) -> None:
        try:
            events = self._game.update(now, tip)
        except ExoControlError as exc:
            self._diagnostic(ERROR, str(exc), "time")
            return
        status = self._game.status
        for ev in events:
            if ev.kind == EventKind.TRIAL_END:
                self._status_pub.publish(status_message(status, stamp, ev.block, ev.trial, ev.target_id,
                                                        ev.result, ev.phase))
        target = self._game.target
        if target is not None and target.target_id != self._last_target_id:
            self._last_target_id = target.target_id
            self._target_pub.publish(target_message(target, stamp))
        if tip is not None or events:
            self._status_pub.publish(status_message(status, stamp))

    def _diagnostic(self, level, message: str, field: str) -> None:
        self._diag.publish(diagnostic_array(self.get_clock().now().to_msg(), NODE_NAME, "overhead_game", level,
                                            message, [("field", field)]))


def main(args: list[str] | None = None) -> int:
    return run_node(GameTargets, NODE_NAME, args, startup_errors=(ExoControlError,))


if __name__ == "__main__":
    sys.exit(main())

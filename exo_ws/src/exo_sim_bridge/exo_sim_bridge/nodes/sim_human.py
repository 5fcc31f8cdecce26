"""sim_human: the simulated subject of the overhead task with a MuJoCo ground truth.

Core: ``exo_sim_bridge.sim.streamer.SimStreamer`` (prescribed motion, MuJoCo truth, noise).
Streams the subject at ``rate`` Hz (shoes at ``shoe_rate``, an integer multiple) either
- ``output: udp``: MVN datagrams (MXTP, ``exo_estimation.ingest.mvn_stream``) to
  ``mvn_host:mvn_port`` for ``xsens_ingest`` and the ftShoes line protocol
  (``exo_estimation.ingest.shoe_stream``) to ``shoe_host:shoe_port`` for ``insole_ingest``; or
- ``output: direct``: ``xsens/imu_frame`` (exo_msgs/ImuFrame), ``xsens/segments``
  (exo_msgs/SegmentKinematics) and ``shoes/wrenches`` (exo_msgs/LinkWrenches, feet, link frame).
Always publishes the truth: ``sim/truth/joint_torques`` (exo_msgs/JointTorques, mode "truth")
and ``sim/truth/wrenches`` (exo_msgs/LinkWrenches, source "ground_truth": feet, hands, exo;
link frame, about the link origin; the exo wrenches ``[f; p x f + m]`` include PAEXO's belt
couple), and ``/diagnostics`` every second. WE: ``exo_model`` (``paexo``, ``pam``, ``sees``, ``cam``;
"" = NE) puts that exoskeleton model (``exo_control.exo_model``, docs/models/exo-interface.md)
on the subject; its parameters are ``exo.<field>`` (e.g. ``exo.device_mass``, PAEXO 1.8 kg on
the hip belt; ``exo.belt_couple``), defaults the seed's device, so the subject wears what
``exo_injection`` (or ``paexo_injection``) computes with the same values.
Follows the overhead game once a ``game/target`` (exo_msgs/GameTarget) arrives: to the trial's
start point, then to the target when ``game/status`` enters REACH; else runs the built-in
sequence (``n_trials``, then holds the target). NB: the game must know the screen centre of the
simulated subject (game_targets ``screen_center`` = the target logged at start-up).
The clock is the node's own: sample k is stamped ``t0 + k / rate``; slow
consumers do not slow it (publishing never blocks); if the simulation itself falls behind the
wall clock, the late samples are counted in the diagnostics.
``start_delay_s`` (default 0) keeps the subject silent for that long after start-up: DDS matches
the graph's endpoints pair by pair, which takes 1-3 s between some nodes, and a stream started
before paexo_injection's ``paexo/forces`` reached torque_estimator gives WE frames estimated
without the exoskeleton (flagged degraded); the overhead profiles use 3 s.
``wait_for_nodes`` (comma-separated node names, default none) then keeps it silent until each of
them subscribes to one of its topics (`exo_runtime.composition.subscriber_nodes`: DDS's graph and,
composed, the process's bus), at most ``wait_for_nodes_timeout_s`` (30 s; then it starts anyway,
with a warning naming the absent nodes). A fixed delay alone was not enough on a loaded machine
(2026-12-18: human_state took 5 s to start beside six other nodes; the first 13 samples were lost
and the estimates started 0.4 s behind). The overhead profiles wait for human_state,
torque_estimator and bag_recorder.
Parameters are validated at start-up: a bad one stops the node with a message naming it.
"""
from __future__ import annotations

import socket
import sys
import time

import numpy as np
import rclpy
import rclpy.exceptions
from diagnostic_msgs.msg import DiagnosticArray
from exo_runtime.diagnostics import OK, WARN, diagnostic_array
from exo_msgs.msg import GameStatus, GameTarget, ImuFrame, JointTorques, LinkWrenches, SegmentKinematics
from exo_runtime.composition import ExoNode, subscriber_nodes
from exo_runtime.node_runner import run_node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from exo_sim_bridge.errors import SimError, SimParameterError, TargetOutOfReach
from exo_sim_bridge.sim.noise import NoiseParams
from exo_sim_bridge.sim.session import SessionConfig
from exo_sim_bridge.sim.truth import FEET, HAND_LINKS

OUTPUTS = ("direct", "udp")


MAX_CATCH_UP = 3  # samples emitted at most per timer call when behind the wall clock
LATE_PERIODS = 2 + MAX_CATCH_UP  # a sample emitted later than this (periods) is counted late


class SimHuman(ExoNode):
    def __init__(self):
        super().__init__("sim_human")
        d = self.declare_parameter
        d("urdf", "")
        d("models_dir", "")
        d("output", "direct")
        d("rate", 60.0)
        d("shoe_rate", 60.0)
        d("seed", 0)
        d("n_trials", 120)  # one session of seed 003 §III (5 x 24, without the breaks); then holds
        d("duration", 0.0)  # s, 0 = run until stopped
        d("start_delay_s", 0.0)  # s of silence before the first sample (the graph's DDS discovery)
        d("wait_for_nodes", "")  # comma-separated: silent until each subscribes to one of its topics
        d("wait_for_nodes_timeout_s", 30.0)
        d("tool_mass", 0.66)
        d("tool_length", 0.20)
        d("left_hand_force", [0.0, 0.0, 15.0])
        d("posture_variation", 0.05)
        d("sway_amplitude", 0.01)
        d("reach_duration", 0.8)
        d("noise", True)
        d("exo_model", "")  # "" = no exoskeleton (NE); paexo, pam, sees, cam: WE, parameters exo.<field>
        d("mvn_host", "127.0.0.1")
        d("mvn_port", 9763)
        d("shoe_host", "127.0.0.1")
        d("shoe_port", 9764)
        d("imu_topic", "xsens/imu_frame")
        d("segments_topic", "xsens/segments")
        d("shoes_topic", "shoes/wrenches")
        d("target_topic", "game/target")
        d("status_topic", "game/status")
        d("truth_torques_topic", "sim/truth/joint_torques")
        d("truth_wrenches_topic", "sim/truth/wrenches")
        p = lambda name: self.get_parameter(name).value  # noqa: E731
        self.output = str(p("output"))
        if self.output not in OUTPUTS:
            raise SimParameterError("output", f"must be one of {OUTPUTS}, got '{self.output}'")
        self.duration = float(p("duration"))
        if not np.isfinite(self.duration) or self.duration < 0:
            raise SimParameterError("duration", f"must be >= 0 s, got {self.duration}")
        self.start_delay = float(p("start_delay_s"))
        if not np.isfinite(self.start_delay) or self.start_delay < 0:
            raise SimParameterError("start_delay_s", f"must be >= 0 s, got {self.start_delay}")
        self.wait_for = tuple(n.strip() for n in str(p("wait_for_nodes")).split(",") if n.strip())
        self.wait_timeout = float(p("wait_for_nodes_timeout_s"))
        if not np.isfinite(self.wait_timeout) or self.wait_timeout < 0:
            raise SimParameterError("wait_for_nodes_timeout_s", f"must be >= 0 s, got {self.wait_timeout}")
        self.started_without: tuple[str, ...] = ()  # the awaited nodes absent when the timeout started it
        self.t_created = time.monotonic()
        from exo_estimation.errors import ModelError
        from exo_estimation.model.resolve import resolve_urdf
        from exo_sim_bridge.sim.subject import DEFAULT_URDF
        try:  # a path, package:// URI or subject name (models_dir: third-party models)
            urdf = str(resolve_urdf(p("urdf") or DEFAULT_URDF, str(p("models_dir")) or None))
        except ModelError as exc:
            raise SimParameterError("urdf", str(exc)) from None
        exo = None
        exo_name = str(p("exo_model"))
        if exo_name:
            exo = self._exo_source(exo_name, urdf)
        config = SessionConfig(
            urdf=urdf, n_trials=int(p("n_trials")), rate=float(p("rate")),
            shoe_rate=float(p("shoe_rate")), seed=int(p("seed")), tool_mass=float(p("tool_mass")),
            tool_length=float(p("tool_length")), left_hand_force=tuple(float(x) for x in p("left_hand_force")),
            posture_variation=float(p("posture_variation")), sway_amplitude=float(p("sway_amplitude")),
            reach_duration=float(p("reach_duration")), noise=NoiseParams() if p("noise") else None, exo=exo)
        from exo_sim_bridge.sim.streamer import SimStreamer
        self.sim = SimStreamer(config)  # validates every parameter (SimParameterError names it)
        self.rate = config.rate
        self.session = "WE" if exo is not None else "NE"
        s = self.sim.subject
        self.body_area = [s.human.body_area[j] for j in s.joint_names]
        if self.output == "udp":
            from exo_estimation.ingest.fake_mvn import FakeMvnSender
            self.mvn = FakeMvnSender(str(p("mvn_host")), int(p("mvn_port")), rate_hz=self.rate)
            self.shoe_sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            self.shoe_addr = (str(p("shoe_host")), int(p("shoe_port")))
        else:
            self.pub_imu = self.create_publisher(ImuFrame, p("imu_topic"), 10)
            self.pub_seg = self.create_publisher(SegmentKinematics, p("segments_topic"), 10)
            self.pub_shoes = self.create_publisher(LinkWrenches, p("shoes_topic"), 10)
        self.pub_tau = self.create_publisher(JointTorques, p("truth_torques_topic"), 10)
        self.pub_wr = self.create_publisher(LinkWrenches, p("truth_wrenches_topic"), 10)
        self.diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        # game_targets publishes its target latched (reliable, transient local)
        qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.create_subscription(GameTarget, p("target_topic"), self.on_target, qos)
        self.create_subscription(GameStatus, p("status_topic"), self.on_status, 10)
        self.sent, self.late, self.rejected, self.targets = 0, 0, 0, 0
        self.last_target_id = None
        self.t0_wall = time.monotonic()
        self.t0_ros = self.get_clock().now().nanoseconds * 1e-9
        self.done = False
        self.failed = False
        self.create_timer(1.0 / self.rate, self.tick)
        self.create_timer(1.0, self.publish_diagnostics)
        self.get_logger().info(f"sim_human: {self.output} output at {self.rate:g} Hz (shoes {config.shoe_rate:g} Hz), "
                               f"session {self.session}, target (screen centre) "
                               f"{np.round(self.sim.geometry.target, 4).tolist()} m")

    # ----------------------------------------------------------------- inputs
    def on_target(self, msg: GameTarget) -> None:
        if msg.game not in ("", "overhead") or msg.target_id == self.last_target_id:
            return
        self.last_target_id = msg.target_id
        point = np.array([msg.position.x, msg.position.y, msg.position.z])
        start = np.array([msg.start_point.x, msg.start_point.y, msg.start_point.z])
        try:
            self.sim.on_game_target(msg.target_id, point, start)
            self.targets += 1
        except TargetOutOfReach as exc:
            self.rejected += 1
            self.get_logger().warning(f"target {msg.target_id} ignored: {exc}")

    def on_status(self, msg: GameStatus) -> None:
        if msg.game not in ("", "overhead"):
            return
        try:
            self.sim.on_game_phase(msg.target_id, msg.phase)
        except TargetOutOfReach as exc:
            self.rejected += 1
            self.get_logger().warning(f"target {msg.target_id} ignored: {exc}")

    # ----------------------------------------------------------------- output
    def tick(self) -> None:
        """Emit the samples due by now: normally one; after a late timer call (rcl skips the missed
        periods of a late timer) up to ``MAX_CATCH_UP``, so the stream keeps the wall-clock rate on
        average. A sample emitted more than `LATE_PERIODS` periods after its due time (one late
        timer call is caught up within that) is counted late, once."""
        if self.sent == 0 and (time.monotonic() - self.t_created < self.start_delay or not self._consumers_ready()):
            return
        if self.sent == 0:  # the clock starts with the first sample (not at construction)
            self.t0_wall = time.monotonic()
            if self.wait_for:
                self.get_logger().info(f"sim_human: streaming {self.t0_wall - self.t_created:.1f} s after start-up"
                                       + (f" ({', '.join(self.wait_for)} subscribed)" if not self.started_without else ""))
            self.t0_ros = self.get_clock().now().nanoseconds * 1e-9
        elapsed = (time.monotonic() - self.t0_wall) * self.rate  # periods since sample 0 was due
        due = int(elapsed) + 1
        for _ in range(min(max(due - self.sent, 1), MAX_CATCH_UP)):
            if self.done:
                return
            if elapsed - self.sent > LATE_PERIODS:
                self.late += 1
            self._emit_sample()

    def _consumers_ready(self) -> bool:
        """Whether every node of `wait_for_nodes` subscribes to one of this node's topics (or the
        wait has lasted `wait_for_nodes_timeout_s`: then True, with a warning)."""
        if not self.wait_for:
            return True
        topics = [pub.topic_name for pub in (getattr(self, "pub_imu", None), getattr(self, "pub_seg", None),
                                             getattr(self, "pub_shoes", None), self.pub_tau, self.pub_wr) if pub]
        present = set().union(*(subscriber_nodes(self, t) for t in topics))
        missing = tuple(n for n in self.wait_for if n not in present)
        if not missing:
            return True
        waited = time.monotonic() - self.t_created - self.start_delay
        if waited < self.wait_timeout:
            return False
        self.started_without = missing
        self.get_logger().warning(f"sim_human: starting after {waited:.1f} s without {', '.join(missing)} "
                                  f"(not subscribed to any of {', '.join(topics)})")
        return True

    def _emit_sample(self) -> None:
        k = self.sent
        if self.duration and k / self.rate > self.duration:
            self.done = True
            self.get_logger().info(f"sim_human: duration {self.duration:g} s reached ({k} samples)")
            return
        try:
            sample = self.sim.next_sample()
        except SimError as exc:
            self.get_logger().error(f"simulation step failed: {exc}")
            self.done = self.failed = True
            return
        stamp = self.t0_ros + sample.frame.t
        if self.output == "udp":
            self._send_udp(sample, stamp)
        else:
            self._publish_direct(sample, stamp)
        self._publish_truth(sample, stamp)
        self.sent += 1

    def _send_udp(self, sample, stamp: float) -> None:
        from exo_estimation.ingest.shoe_stream import ShoeReading, format_line
        from exo_sim_bridge.sim.streamer import mvn_frame
        self.mvn.send(mvn_frame(sample, self.sim.subject))
        sensors = self.sim.subject.shoe_sensors
        decim = len(sample.shoe_t)
        for j, (t, readings) in enumerate(zip(sample.shoe_t, sample.shoe_readings)):
            seq = sample.index * decim + j
            lines = "".join(format_line(ShoeReading(seq, float(t), s.foot, s.name.split("_")[-1], w))
                            for s, w in zip(sensors, readings))
            self.shoe_sock.sendto(lines.encode("ascii"), self.shoe_addr)

    # Flat messages (exo_estimation.convert): building and publishing the three costs well under
    # a millisecond (bench_codec.py), a small part of the 16.7 ms period at 60 Hz.
    def _publish_direct(self, sample, stamp: float) -> None:
        from exo_estimation.convert import imu_frame_to_msg, link_wrenches_to_msg, segment_kinematics_to_msg
        from exo_estimation.ingest.imu_from_mvn import ImuFrameData
        from exo_sim_bridge.sim.streamer import mvn_frame
        s = self.sim.subject
        data = ImuFrameData(sample.index, s.imu_names, s.imu_links, sample.imu_quat_xyzw,
                            sample.imu_gyro, sample.imu_acc)
        self.pub_imu.publish(imu_frame_to_msg(data, stamp))
        self.pub_seg.publish(segment_kinematics_to_msg(mvn_frame(sample, s), stamp))
        feet = sample.foot_wrenches_measured(s.shoe_sensors)
        self.pub_shoes.publish(link_wrenches_to_msg((FEET, feet), "shoes", stamp))

    def _exo_source(self, name: str, urdf: str):
        """The registry model ``name`` on the subject, its fields declared as ``exo.<field>`` with
        the device's defaults (SimParameterError names ``exo_model`` or ``exo.<field>``)."""
        from exo_control.errors import UnknownExoModel
        from exo_control.exo_model.registry import exo_model_class, parameter_defaults
        from exo_estimation.model import HumanModel
        from exo_sim_bridge.sim.exo_loads import model_source

        try:
            key = exo_model_class(name).name
        except UnknownExoModel as exc:
            raise SimParameterError("exo_model", str(exc).split(": ", 1)[-1]) from None
        overrides = {k: self.declare_parameter(f"exo.{k}", v).value for k, v in parameter_defaults(key).items()}
        return model_source(HumanModel.from_urdf(urdf), key, overrides)

    def _publish_truth(self, sample, stamp: float) -> None:
        from types import SimpleNamespace

        from exo_estimation.convert import joint_torques_to_msg, link_wrenches_to_msg
        tr = sample.truth
        truth = SimpleNamespace(joint_names=self.sim.subject.joint_names, tau=np.asarray(tr.tau, dtype=float),
                                tau_var=np.zeros(len(tr.tau)), body_area=self.body_area, mode="truth",
                                session=self.session)
        self.pub_tau.publish(joint_torques_to_msg(truth, stamp))
        wr = {f: tr.foot_wrenches[k] for k, f in enumerate(FEET)}
        wr.update({h: tr.hand_wrenches[k] for k, h in enumerate(HAND_LINKS)})
        if self.session == "WE":
            pts = self.sim.config.exo(sample.frame.t, sample.frame.q)[1]
            for k, e in enumerate(self.sim.exo_links):  # (a link loaded twice: its wrenches summed)
                w = np.r_[tr.exo_forces_link[k], np.cross(pts[k], tr.exo_forces_link[k]) + tr.exo_moments_link[k]]
                wr[e] = wr[e] + w if e in wr else w
        self.pub_wr.publish(link_wrenches_to_msg(wr, "ground_truth", stamp))

    def publish_diagnostics(self) -> None:
        self.diag.publish(diagnostic_array(
            self.get_clock().now().to_msg(), "sim_human", "sim_human", WARN if self.late or self.rejected else OK,
            "done" if self.done else ("running, late samples" if self.late else "running"),
            [("samples", self.sent), ("late_samples", self.late), ("sim_time_s", f"{self.sim.t:.3f}"),
             ("targets_followed", self.targets), ("targets_rejected", self.rejected),
             ("output", self.output), ("session", self.session)]))


def _publish_final_diagnostics(node: SimHuman) -> None:
    if node.done:
        node.publish_diagnostics()


def main(args=None):
    """Runs until stopped (Ctrl-C / SIGTERM) or, with ``duration`` > 0, until the duration is done
    (exit code 1 if the simulation failed)."""
    return run_node(SimHuman, "sim_human", args,
                    startup_errors=(SimParameterError, SimError, rclpy.exceptions.InvalidParameterTypeException),
                    on_close=_publish_final_diagnostics, finished=lambda node: node.done,
                    exit_code=lambda node: 1 if node.failed else 0)


if __name__ == "__main__":
    sys.exit(main())

"""human_viz: the subject for any ROS tool (RViz, Foxglove, rosbag2): /robot_description, /tf, markers.

Subscribes ``human_state`` (exo_msgs/HumanState), ``joint_torques`` (JointTorques),
``paexo/forces`` (PaexoForces) and ``exo/wrenches`` (LinkWrenches: other exoskeletons' support),
``estimator/wrenches`` (LinkWrenches), ``game/target`` (GameTarget), ``game/status`` (GameStatus).
Publishes

- ``/robot_description`` (std_msgs/String, reliable, transient local, once): the URDF in use;
- ``/tf`` (tf2_msgs/TFMessage): every link of the model for each human state (at most
  ``tf_rate_hz``), computed with Pinocchio forward kinematics of the estimator's model
  (`scene.link_frames`): ``world -> Pelvis`` (the base pose) and one ``parent -> child``
  transform per URDF joint, stamped with the state's stamp;
- ``viz/markers`` (visualization_msgs/MarkerArray, ``markers_rate_hz``): one sphere per
  anatomical joint whose size and colour follow its effort, green to red (seed 003 Fig. 11;
  ``sphere_mode: change`` with ``reference_bag``: the change against the NE session, for WE
  sessions), the support force arrows (PAEXO and other exoskeletons), the estimated external
  force arrows, the game target (`convert.marker_array_to_msg`);
- ``/diagnostics``.

The inputs are subscribed best effort with a small queue (``queue_depth``, 5): the node keeps the
latest sample of each and never holds back a publisher of the graph. It decodes only what it
draws: the messages arrive serialized (rclpy ``raw``) and a callback only stores the newest one
(`exo_viz.latest.LatestMessage`); a human state is decoded when its /tf is due (``tf_rate_hz``,
30), the other inputs when the markers are built (``markers_rate_hz``, 20). Measured in the
simulated WE session (`exo demo --sessions WE`, py-spy, 2026-12-17): the node took 40 % of a core
decoding every 60 Hz message of five topics and computing /tf for each state, 30 % after.
When it draws (``draw_after``): by default /tf and the markers are computed right after a frame's
joint torques arrive, the newest state's /tf (if due at ``tf_rate_hz``) and the markers (if due at
``markers_rate_hz``). On 2 cores, drawing on the state's arrival ran while the estimator solved
that same state, on the other core: human_viz's decoding, forward kinematics and publishing, and
the recorder's and `exo view`'s receiving of /tf, all fell in the estimator's time
(bench_view_latency, docs/graph.md). While no torques come (none for ``TORQUES_FLOWING_S``: no
estimator, a replay of states only), /tf is computed on the state's arrival and the markers on
their timer, as with ``draw_after: state``.
Composable (exo_bringup ``compose``): in one process the local bus hands over message objects,
which `LatestMessage` passes through (there, the torques' local delivery runs before their DDS
hand-off: compose human_viz with ``draw_after: state``).
"""
from __future__ import annotations

import os
import sys
import time

from diagnostic_msgs.msg import DiagnosticArray
from exo_runtime.diagnostics import OK, WARN, diagnostic_array
from exo_msgs.msg import GameStatus, GameTarget, HumanState, JointTorques, LinkWrenches, PaexoForces
from exo_runtime.composition import ExoNode, current_bus
from exo_runtime.node_runner import run_node
from exo_runtime.parameters import ParameterError, declare
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import MarkerArray

from exo_viz import convert as V
from exo_viz.errors import VizError
from exo_viz.latest import LatestMessage
from exo_viz.params import HumanVizParams
from exo_viz.scene.subject import SubjectScene

NODE_NAME = "human_viz"
TORQUES_FLOWING_S = 0.5  # torques within this long: the drawing waits for them (draw_after: torques)


class Schedule:
    """A fixed-rate schedule of a jittery stream: 30 Hz of a 60 Hz stream stays 30 Hz, and a gap is
    never followed by a burst. `period` 0: always due."""

    def __init__(self, period: float) -> None:
        self.period, self.next = period, -1e9

    def due(self, now: float) -> bool:
        if not self.period:
            return True
        if now < self.next:
            return False
        # on schedule (a late sample keeps the phase); after a gap the schedule restarts from now
        self.next = self.next + self.period if now - self.next < self.period else now + self.period
        return True


def build_scene(p: HumanVizParams) -> SubjectScene:
    """The scene of the node's parameters (model, sphere style, NE reference)."""
    from exo_estimation.model.human_model import HumanModel

    from exo_viz.scene.reference import reference_from_bag

    hm = HumanModel.from_urdf(p.urdf_path, p.models_dir or None)
    scene = SubjectScene(hm, p.style(), force_scale=p.force_scale_m_per_n, external_scale=p.external_scale_m_per_n,
                         min_force=p.min_force_n)
    if p.reference_bag:
        scene.reference = reference_from_bag(scene.effort_map, p.reference_bag)
    return scene


class HumanViz(ExoNode):
    """Thin adapter: messages -> SubjectScene -> TFMessage / MarkerArray."""

    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        self.p = p = declare(self, HumanVizParams)
        if p.nice > 0:
            os.nice(p.nice)  # the graph first (bench_view_latency: the view must not slow it)
        self.scene = build_scene(p)
        latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.pub_desc = self.create_publisher(String, p.description_topic, latched)
        self.pub_tf = self.create_publisher(TFMessage, p.tf_topic, 10)
        self.pub_markers = self.create_publisher(MarkerArray, p.markers_topic, 10)
        self.pub_diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.pub_desc.publish(V.robot_description_to_msg(self.scene.human_model.urdf_text))
        small = QoSProfile(depth=p.queue_depth, reliability=ReliabilityPolicy.BEST_EFFORT)
        s = self.scene
        self.states = self.tf_sent = self.markers_sent = self.errors = 0
        self.last_error = ""
        self._tf_due = Schedule(1.0 / p.tf_rate_hz if p.tf_rate_hz > 0 else 0.0)
        self._markers_due = Schedule(1.0 / p.markers_rate_hz)
        self._after_torques = p.draw_after == "torques"
        self._torques_at = -1e9  # monotonic time of the latest torques
        self._dirty = False
        self._stamp = None
        self._tf_encoder = V.TfEncoder(s.tree.edges)   # /tf as CDR bytes: ~0.1 ms per state
        raw = current_bus() is None  # serialized bytes from DDS; objects from the local bus
        self._state = LatestMessage(HumanState)
        self.create_subscription(HumanState, p.state_topic, self._on_state, small, raw=raw)
        self._torques_stamp = None

        def on_torques(msg):
            s.on_torques(msg)
            self._torques_stamp = msg.header.stamp
        self._inputs = []  # (LatestMessage, what the scene does with it), read when markers are built
        for msg_type, topic, fn in (
                (JointTorques, p.torques_topic, on_torques),
                (PaexoForces, p.paexo_topic, lambda m: s.on_support("paexo", m)),
                (LinkWrenches, p.exo_wrenches_topic, lambda m: s.on_support("exo", m)),
                (LinkWrenches, p.external_topic, s.on_external)):
            latest = LatestMessage(msg_type)
            self._inputs.append((latest, self._guard(fn)))
            store = self._store(latest)
            if msg_type is JointTorques:
                store = self._on_torques(store)
            self.create_subscription(msg_type, topic, store, small, raw=raw)
        self.create_subscription(GameStatus, p.status_topic, self._guard(s.on_status), small)
        target_qos = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                                durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.create_subscription(GameTarget, p.target_topic, self._guard(s.on_target), target_qos)
        self.create_timer(1.0 / p.markers_rate_hz, self._markers_timer)
        if p.diagnostic_period_s > 0:
            self.create_timer(p.diagnostic_period_s, self._diagnostics)
        self.get_logger().info(
            f"human_viz: {len(s.tree.links)} links, {len(s.groups)} joint spheres ({p.sphere_mode}"
            f"{', NE reference ' + p.reference_bag if s.reference is not None else ''}) on {p.urdf_path}; "
            f"publishing {p.description_topic}, {p.tf_topic}, {p.markers_topic}")

    def _guard(self, fn):
        def run(msg):
            try:
                fn(msg)
                self._dirty = True
            except (VizError, ValueError) as exc:  # a bad message: count it, keep running
                self.errors += 1
                self.last_error = str(exc)
        return run

    def _store(self, latest: LatestMessage):
        def run(data):
            latest.put(data)
            self._dirty = True
        return run

    def _torques_flowing(self, now: float) -> bool:
        return self._after_torques and now - self._torques_at < TORQUES_FLOWING_S

    def _on_torques(self, store):
        def run(data):
            store(data)
            self._torques_at = now = time.monotonic()
            if self._after_torques:  # the frame is estimated: draw now, out of the estimator's way
                self._publish_tf(now)
                if self._markers_due.due(now):
                    self._publish_markers()
        return run

    def _on_state(self, data) -> None:
        self._state.put(data)
        self.states += 1
        self._dirty = True
        now = time.monotonic()
        if not self._torques_flowing(now):
            self._publish_tf(now)

    def _markers_timer(self) -> None:
        now = time.monotonic()
        if not self._torques_flowing(now) and self._markers_due.due(now):
            self._publish_markers()

    def _publish_tf(self, now: float) -> None:
        """The /tf of the newest state not drawn yet, if one is due (else not decoded)."""
        if not self._state.pending or not self._tf_due.due(now):
            return
        try:
            msg = self._state.take()
            self.scene.on_state(msg)
            self._stamp = msg.header.stamp
            poses = self.scene.poses()
        except (VizError, ValueError) as exc:
            self.errors += 1
            self.last_error = str(exc)
            return
        self.pub_tf.publish(self._tf_encoder.encode(poses, msg.header.stamp.sec, msg.header.stamp.nanosec))
        self.tf_sent += 1

    def _publish_markers(self) -> None:
        if not self._dirty or self._stamp is None:
            return
        for latest, apply in self._inputs:
            msg = latest.take()
            if msg is not None:
                apply(msg)
        self._dirty = False
        s = self.scene
        try:
            arr = V.marker_array_cdr(V.marker_specs(self._stamp, s.spheres(), s.support_arrows(), s.external_arrows(),
                                                    s.target, spheres_stamp=self._torques_stamp))
        except (VizError, ValueError) as exc:
            self.errors += 1
            self.last_error = str(exc)
            return
        self.pub_markers.publish(arr)
        self.markers_sent += 1

    def _diagnostics(self) -> None:
        self.pub_diag.publish(diagnostic_array(
            self.get_clock().now().to_msg(), NODE_NAME, "human_model", OK if self.errors == 0 else WARN,
            "publishing" if self.states else "waiting for human_state",
            [("frames", self.states), ("tf_published", self.tf_sent), ("markers_published", self.markers_sent),
             ("errors", self.errors), ("last_error", self.last_error)]))


def main(args: list[str] | None = None) -> int:
    from exo_estimation.errors import ExoEstimationError

    return run_node(HumanViz, NODE_NAME, args, startup_errors=(VizError, ParameterError, ExoEstimationError))


if __name__ == "__main__":
    sys.exit(main())

"""torque_estimator: synchronized sensor frames -> joint torques (seed 003 §II-D, eq. 11-12).

Core: `exo_estimation.estimation.estimator_core.TorqueEstimatorCore` (synchronization of the
sensor groups with the human state, Task 1 + Task 2 MAP or Task 2 alone, counters); the same
object runs `exo reestimate`. This node only subscribes, calls the core and publishes.

Subscribes `human_state` (exo_msgs/HumanState, drives the estimation), `xsens/imu_frame`
(exo_msgs/ImuFrame), `shoes/wrenches` (exo_msgs/LinkWrenches) and, in session WE, the
exoskeleton on `exo_topic`: `paexo/forces` (exo_msgs/PaexoForces of paexo_injection, its
`wrenches`; the default) or `exo/wrenches` (exo_msgs/LinkWrenches of exo_injection, any model:
PAEXO, PAM, SEES, cam, on the links it loads); `exo_type` gives the type ("auto": by the topic
name). Publishes `joint_torques`
(exo_msgs/JointTorques), `joint_torques/joint_states` (sensor_msgs/JointState, effort),
`estimator/wrenches` (exo_msgs/LinkWrenches, source "estimate", link frames), `effort`
(exo_msgs/EffortSummary), `/diagnostics` (rate, solve time, frames, dropped, degraded, last
error). A frame that cannot be estimated (NaN, wrong size, unknown name, not identifiable) is
dropped with an ERROR diagnostic naming the field; the node keeps running.

Parameters: the fields of `TorqueEstimatorParams` (model, mode, session, synchronization,
payloads, topics) and of `EstimatorParams` (every covariance), each declared with its unit,
range and description (`ros2 param describe` / `exo_runtime.parameters`). The estimator is
warmed up on the model's standing posture before the subscriptions open, so the first frame is
as timely as the hundredth.
"""
from __future__ import annotations

import sys
import time
from collections import deque

from diagnostic_msgs.msg import DiagnosticArray
from exo_msgs.msg import EffortSummary, HumanState, ImuFrame, JointTorques, LinkWrenches, PaexoForces
from exo_runtime.diagnostics import OK, WARN, ERROR, diagnostic_array
from exo_runtime.latency import LatencyLog
from exo_runtime.node_runner import run_node
from exo_runtime.parameters import ParameterError, declare
from exo_runtime.composition import ExoNode
from rclpy.qos import QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState

from exo_estimation.errors import ExoEstimationError
from exo_estimation.estimation.estimator_core import NODE_NAME, TorqueEstimatorCore, TorqueEstimatorParams
from exo_estimation.estimation.params import EstimatorParams

DEFAULT_URDF = TorqueEstimatorParams.urdf_path


class TorqueEstimatorNode(ExoNode):
    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        p, est_params = declare(self, TorqueEstimatorParams, EstimatorParams)
        self.core = TorqueEstimatorCore(p, est_params)
        self.model = self.core.model
        warm = self.core.warm_up()
        qos = QoSProfile(depth=p.queue_depth, reliability=ReliabilityPolicy.RELIABLE)
        self.pub_tau = self.create_publisher(JointTorques, p.torques_topic, qos)
        self.pub_js = self.create_publisher(JointState, p.torque_states_topic, qos)
        self.pub_w = self.create_publisher(LinkWrenches, p.wrenches_topic, qos)
        self.pub_eff = self.create_publisher(EffortSummary, p.effort_topic, qos)
        self.pub_diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.create_subscription(HumanState, p.state_topic, self.on_state, qos)
        self.create_subscription(ImuFrame, p.imu_topic, lambda m: self.on_group("imu", m), qos)
        if "shoes" in self.core.groups:
            self.create_subscription(LinkWrenches, p.shoes_topic, lambda m: self.on_group("shoes", m), qos)
        if "contacts" in self.core.groups:
            self.create_subscription(JointState, p.foot_contacts_topic, lambda m: self.on_group("contacts", m), qos)
        if "exo" in self.core.groups:
            exo_cls = PaexoForces if p.exo_message_type == "PaexoForces" else LinkWrenches
            self.create_subscription(exo_cls, p.exo_topic, lambda m: self.on_group("exo", m), qos)
        self.create_timer(0.02, self.process)
        if p.diagnostic_period_s > 0:
            self.create_timer(p.diagnostic_period_s, self.publish_diagnostics)
        self.stamps: deque = deque(maxlen=200)
        self.latency = LatencyLog()  # publication time of the torques - their stamp (exo_runtime.latency)
        self.rejected_logged_at, self.rejected_unlogged = -1e9, 0
        self.missing_groups: set[str] = set()
        self.get_logger().info(f"torque_estimator: {p.urdf_path} ({self.model.n_joints} joints), mode {p.mode}, "
                               f"session {p.session}, warmed up in {warm * 1e3:.0f} ms")

    # ---------------------------------------------------------------- input
    def on_state(self, msg: HumanState) -> None:
        self.core.add_state(msg, time.monotonic())
        self.process()

    def on_group(self, name: str, msg) -> None:
        self.core.add_group(name, msg)
        self.process()

    def process(self) -> None:
        for r in self.core.ready(time.monotonic()):
            est = self.core.estimate(r)
            if est is None:
                # at most one line a second (rclpy's logger costs ~0.1 ms a call, its throttle
                # included: a burst of rejected frames must not slow the ones that follow)
                self.rejected_unlogged += 1
                now = time.monotonic()
                if now - self.rejected_logged_at >= 1.0:
                    more = f" ({self.rejected_unlogged - 1} more since the last line)" if self.rejected_unlogged > 1 else ""
                    self.get_logger().warning(f"rejected frame: {self.core.last_error}{more}")
                    self.rejected_logged_at, self.rejected_unlogged = now, 0
                self.publish_diagnostics(error=(self.core.last_field, self.core.last_error))
                continue
            self.stamps.append(time.monotonic())
            missing = sorted(set(r.missing) | set(est.degraded))
            if missing:
                self.missing_groups = set(missing)
            pubs = (self.pub_tau, self.pub_js, self.pub_w, self.pub_eff)
            # the three outputs besides the torques are built only while someone listens (another
            # process, or a node of this one: the bus counts both). A/B 2026-12-18 (bench_latency
            # --deployments separate --rates 60 --repeats 3, the recorder not listening): this
            # process 19.7, 23.2, 19.7 % of a core before, 17.5, 20.8, 16.4 % after (~0.4 ms a frame)
            wanted = (True,) + tuple(p.get_subscription_count() > 0 for p in pubs[1:])
            for k, (pub, msg) in enumerate(zip(pubs, self.core.outputs(est, r.state, wanted))):
                if msg is None:
                    continue
                pub.publish(msg)
                if k == 0:  # the torques: handed to DDS (and, in one process, to the local subscribers)
                    self.latency.add(self.get_clock().now().nanoseconds * 1e-9 - r.t)

    # ---------------------------------------------------------------- diagnostics
    def rate(self) -> float:
        if len(self.stamps) < 2:
            return 0.0
        return (len(self.stamps) - 1) / max(self.stamps[-1] - self.stamps[0], 1e-9)

    def publish_diagnostics(self, error: tuple[str, str] | None = None) -> None:
        c = self.core
        med, mx = c.timing_ms()
        if error is not None:
            level, message = ERROR, f"rejected frame: {error[0]}: {error[1]}"
        elif self.missing_groups:
            level, message = WARN, f"degraded: missing {', '.join(sorted(self.missing_groups))}"
        else:
            level, message = OK, "estimating" if c.frames else "waiting for human_state"
        stamp = self.get_clock().now().to_msg()
        self.pub_diag.publish(diagnostic_array(stamp, NODE_NAME, "human_model", level, message, (
            ("frames", c.frames), ("dropped", c.dropped), ("degraded", c.degraded),
            ("rate_hz", f"{self.rate():.2f}"), ("solve_time_median_ms", f"{med:.3f}"),
            ("solve_time_max_ms", f"{mx:.3f}"),
            ("sensor_to_torques_ms", "{:.2f} {:.2f} {:.2f}".format(*self.latency.window_ms())),  # median p99 max
            ("mode", c.mode), ("session", c.session),
            ("ground_contacts", c.est_params.ground_contacts),
            ("missing_groups", ",".join(sorted(self.missing_groups))), ("last_error", c.last_error),
            ("field", error[0] if error else ""))))
        self.missing_groups = set()


def _report(node: TorqueEstimatorNode) -> None:
    c = node.core
    med, mx = c.timing_ms()
    print(f"torque_estimator: {c.frames} frames, {c.dropped} dropped, {c.degraded} degraded, "
          f"solve time median {med:.3f} ms max {mx:.3f} ms, sensor -> torques at publication "
          f"{LatencyLog.text(node.latency.session_ms())} ({len(node.latency)} frames)", flush=True)


def main(args=None) -> int:
    return run_node(TorqueEstimatorNode, NODE_NAME, args, startup_errors=(ExoEstimationError, ParameterError),
                    on_close=_report)


if __name__ == "__main__":
    sys.exit(main())

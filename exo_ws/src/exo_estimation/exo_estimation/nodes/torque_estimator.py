"""torque_estimator: synchronized sensor frames -> joint torques (seed 003 §II-D, eq. 11-12).

Core: `exo_estimation.estimation.estimator.Estimator` (Task 1 + Task 2 MAP, or Task 2 alone).

Subscribes `human_state` (exo_msgs/HumanState, drives the estimation), `xsens/imu_frame`
(exo_msgs/ImuFrame), `shoes/wrenches` (exo_msgs/LinkWrenches) and, in session WE,
`paexo/forces` (exo_msgs/PaexoForces, its `wrenches`). A human state at stamp t is estimated
with the messages of each group whose stamp is within `sync_tolerance_s` of t; a group with no
such message once its newer messages have passed t, or after `stale_timeout_s` (wall time) of
waiting, is removed from that frame's estimate and the frame is flagged degraded (a stale message
is never reused; the rule is `estimation.frame_sync`, shared with `exo reestimate`). A group that has not delivered any message yet (its node still starting, e.g.
paexo_injection loading its model while the suit already streams) is waited for up to
`startup_timeout_s` (default 5 s) instead: the first frames of a WE session are then estimated
with the exoskeleton forces, not without them (up to `max_pending` states are held). Publishes `joint_torques` (exo_msgs/JointTorques), `joint_torques/joint_states`
(sensor_msgs/JointState, effort), `estimator/wrenches` (exo_msgs/LinkWrenches, source
"estimate", link frames), `effort` (exo_msgs/EffortSummary), `/diagnostics` (rate, solve time,
frames, dropped, degraded, last error). A frame that cannot be estimated (NaN, wrong size,
unknown name, not identifiable) is dropped with an ERROR diagnostic naming the field; the node
keeps running.

Parameters: urdf_path, mode (sot|task2), session (NE|WE), params_file ("" = the parameters
below), prior_mean, prior_cov, model_cov, accelerometer_cov, joint_acc_cov,
unmeasured_wrench_cov, foot_ft_cov (6), exo_force_cov, exo_torque_cov, payload_link,
payload_mass (kg, 0 = none), payload_point (3, m, link frame), sync_tolerance_s, stale_timeout_s,
startup_timeout_s, max_pending,
compute_variance, topic names (state_topic, imu_topic, shoes_topic, paexo_topic, torques_topic,
torque_states_topic, wrenches_topic, effort_topic), diagnostic_period_s.
"""
from __future__ import annotations

import sys
import time
from collections import deque

import numpy as np
import rclpy
from exo_runtime.node_runner import run_node
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from exo_msgs.msg import EffortSummary, HumanState, ImuFrame, JointTorques, LinkWrenches, PaexoForces
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState

from exo_estimation.errors import ExoEstimationError, MeasurementError
from exo_estimation.estimation.estimator import Estimator
from exo_estimation.estimation.frame_sync import WAIT, StampBuffer, group_choice
from exo_estimation.estimation.params import EstimatorParams, Payload
from exo_estimation.model.human_model import HumanModel
from exo_estimation.model.resolve import DEFAULT_SUBJECT, resolve_urdf
from exo_estimation.nodes import convert

NODE_NAME = "torque_estimator"
DEFAULT_URDF = DEFAULT_SUBJECT  # a path, a package:// URI or a subject name (model.resolve)


def params_from_node(P) -> EstimatorParams:
    """EstimatorParams from the node parameters (`P(name, default)` declares and reads one)."""
    d = EstimatorParams()
    path = str(P("params_file", ""))
    base = EstimatorParams.from_yaml(path) if path else d
    mass = float(P("payload_mass", 0.66))
    payloads = (Payload(str(P("payload_link", "RightHand")), mass,
                        tuple(float(x) for x in P("payload_point", [0.0, 0.0, 0.0]))),) if mass > 0 else ()
    if path:
        return base
    vals = {k: float(P(k, getattr(d, k))) for k in (
        "prior_mean", "prior_cov", "model_cov", "accelerometer_cov", "joint_acc_cov",
        "unmeasured_wrench_cov", "exo_force_cov", "exo_torque_cov")}
    ft = tuple(float(x) for x in P("foot_ft_cov", list(d.foot_ft_cov)))
    return d.replace(foot_ft_cov=ft, payloads=payloads, **vals)


class TorqueEstimatorNode(Node):
    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        P = lambda n, v: self.declare_parameter(n, v).value  # noqa: E731
        urdf = str(P("urdf_path", DEFAULT_URDF))
        self.mode = str(P("mode", "sot"))
        self.session = str(P("session", "WE"))
        self.tol = float(P("sync_tolerance_s", 0.005))
        self.stale = float(P("stale_timeout_s", 0.5))
        self.startup_timeout = float(P("startup_timeout_s", 5.0))
        self.want_var = bool(P("compute_variance", True))
        params = params_from_node(P)
        self.model = HumanModel.from_urdf(urdf, str(P("models_dir", "")) or None)
        self.est = Estimator(self.model, params, mode=self.mode, session=self.session)
        qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
        self.pub_tau = self.create_publisher(JointTorques, str(P("torques_topic", "joint_torques")), qos)
        self.pub_js = self.create_publisher(JointState, str(P("torque_states_topic", "joint_torques/joint_states")), qos)
        self.pub_w = self.create_publisher(LinkWrenches, str(P("wrenches_topic", "estimator/wrenches")), qos)
        self.pub_eff = self.create_publisher(EffortSummary, str(P("effort_topic", "effort")), qos)
        self.pub_diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.groups = {"imu": StampBuffer(), "shoes": StampBuffer()}
        if self.session == "WE":
            self.groups["exo"] = StampBuffer()
        self.pending: deque = deque(maxlen=int(P("max_pending", 2000)))  # (t, HumanState, wall arrival)
        self.create_subscription(HumanState, str(P("state_topic", "human_state")), self.on_state, qos)
        self.create_subscription(ImuFrame, str(P("imu_topic", "xsens/imu_frame")),
                                 lambda m: self.on_group("imu", m), qos)
        self.create_subscription(LinkWrenches, str(P("shoes_topic", "shoes/wrenches")),
                                 lambda m: self.on_group("shoes", m), qos)
        if "exo" in self.groups:
            self.create_subscription(PaexoForces, str(P("paexo_topic", "paexo/forces")),
                                     lambda m: self.on_group("exo", m), qos)
        period = float(P("diagnostic_period_s", 1.0))
        self.create_timer(0.02, self.process)
        if period > 0:
            self.create_timer(period, self.publish_diagnostics)
        self.frames = self.dropped = self.degraded = 0
        self.solve_times: deque = deque(maxlen=2000)
        self.stamps: deque = deque(maxlen=200)
        self.last_error = ""
        self.missing_groups: set[str] = set()
        self.get_logger().info(f"torque_estimator: {urdf} ({self.model.n_joints} joints), mode {self.mode}, "
                               f"session {self.session}")

    # ---------------------------------------------------------------- input
    def on_state(self, msg: HumanState) -> None:
        self.pending.append((convert.stamp_from_msg(msg.header.stamp), msg, time.monotonic()))
        self.process()

    def on_group(self, name: str, msg) -> None:
        self.groups[name].push(convert.stamp_from_msg(msg.header.stamp), msg)
        self.process()

    # ---------------------------------------------------------------- synchronization
    def process(self) -> None:
        while self.pending:
            t, state, arrived = self.pending[0]
            waited = time.monotonic() - arrived
            chosen, missing = {}, []
            for name, buf in self.groups.items():  # the rule of estimation/frame_sync.py
                timeout = self.stale if buf.received else self.startup_timeout
                i = group_choice(buf, t, self.tol, complete=False, give_up=waited >= timeout)
                if i is WAIT:
                    return  # wait for it
                if i is None:
                    missing.append(name)  # passed or stale: removed from this frame
                else:
                    chosen[name] = buf.items[i]
            self.pending.popleft()
            self.estimate(t, state, chosen, missing)
            for buf in self.groups.values():
                buf.drop_before(t - 2 * self.tol - self.stale)

    def estimate(self, t: float, state: HumanState, chosen: dict, missing: list) -> None:
        try:
            exo = chosen["exo"].wrenches if "exo" in chosen else None
            frame = convert.estimator_frame_from_msgs(state, chosen.get("imu"), chosen.get("shoes"), exo)
            t0 = time.perf_counter()
            r = self.est.estimate(frame, want_var=self.want_var)
            self.solve_times.append(time.perf_counter() - t0)
        except ExoEstimationError as exc:
            self.dropped += 1
            field = exc.field if isinstance(exc, MeasurementError) else type(exc).__name__
            self.last_error = f"frame t={t:.6f}: {exc}"
            self.get_logger().warning(f"rejected frame: {self.last_error}")
            self.publish_diagnostics(error=(field, str(exc)))
            return
        self.frames += 1
        self.stamps.append(time.monotonic())
        flags = sorted(set(missing) | set(r.degraded))
        if flags:
            self.degraded += 1
            self.missing_groups = set(flags)
        for pub, msg in zip((self.pub_tau, self.pub_js, self.pub_w, self.pub_eff),
                            convert.estimate_to_msgs(self.model, r, state)):
            pub.publish(msg)

    # ---------------------------------------------------------------- diagnostics
    def timing(self) -> tuple[float, float]:
        st = np.asarray(self.solve_times) * 1e3
        return (float(np.median(st)), float(st.max())) if len(st) else (0.0, 0.0)

    def rate(self) -> float:
        if len(self.stamps) < 2:
            return 0.0
        return (len(self.stamps) - 1) / max(self.stamps[-1] - self.stamps[0], 1e-9)

    def publish_diagnostics(self, error: tuple[str, str] | None = None) -> None:
        med, mx = self.timing()
        st = DiagnosticStatus(name=NODE_NAME, hardware_id="human_model")
        if error is not None:
            st.level, st.message = DiagnosticStatus.ERROR, f"rejected frame: {error[0]}: {error[1]}"
        elif self.missing_groups:
            st.level, st.message = DiagnosticStatus.WARN, f"degraded: missing {', '.join(sorted(self.missing_groups))}"
        else:
            st.level = DiagnosticStatus.OK
            st.message = "estimating" if self.frames else "waiting for human_state"
        st.values = [KeyValue(key=k, value=str(v)) for k, v in (
            ("frames", self.frames), ("dropped", self.dropped), ("degraded", self.degraded),
            ("rate_hz", f"{self.rate():.2f}"), ("solve_time_median_ms", f"{med:.3f}"),
            ("solve_time_max_ms", f"{mx:.3f}"), ("mode", self.mode), ("session", self.session),
            ("missing_groups", ",".join(sorted(self.missing_groups))), ("last_error", self.last_error),
            ("field", error[0] if error else ""))]
        arr = DiagnosticArray(status=[st])
        arr.header.stamp = self.get_clock().now().to_msg()
        self.pub_diag.publish(arr)
        self.missing_groups = set()


def _report(node: TorqueEstimatorNode) -> None:
    med, mx = node.timing()
    print(f"torque_estimator: {node.frames} frames, {node.dropped} dropped, {node.degraded} degraded, "
          f"solve time median {med:.3f} ms max {mx:.3f} ms", flush=True)


def main(args=None) -> int:
    return run_node(TorqueEstimatorNode, "torque_estimator", args, startup_errors=(ExoEstimationError,),
                    on_close=_report)


if __name__ == "__main__":
    sys.exit(main())

"""human_state: `xsens/segments` (+ `xsens/imu_frame` gyros) -> `human_state`, `joint_states`.

Core: `exo_estimation.kinematics.state_assembler.HumanStateAssembler` (the pairing below, shared
with `exo reestimate`) around `exo_estimation.kinematics.state_tracker.HumanStateTracker` (IK of the 23 segment
orientations + pelvis position, gyro-consistent joint rates, causal acceleration filter with
delay `(accel_window - 1) / 2 / rate_hz`, reported in HumanState.filter_delay).

Per SegmentKinematics message, angular velocities (`velocity_source`):
- "segments": the segments' twists (MVN type 22 angular velocity, all 23 segments) when the
  message has them; a message without twists falls back on the gyros (the simulated sessions,
  exo_bringup's overhead_common.yaml: MuJoCo's exact segment kinematics);
- "gyros" (default; tests/test_ingest_graph.py checks its gyro pairing):
  the ImuFrame with the same sample counter (`use_gyros`, sensor gyro rotated to world
  with the sensor orientation) for the instrumented links, the segments' twists for the others.
Whenever the gyros are to be used and IMU frames flow, segments messages wait in arrival order
for their ImuFrame, at most `max_wait_frames` (10) of them; beyond, the oldest goes without
gyros. The base linear velocity comes from the Pelvis twist. Without twists or gyros the rates
are finite differences of the IK.
Accelerations (`acceleration_source`): "segments" (default): from the segments' angular
accelerations and the Pelvis linear acceleration (kinematics/acceleration.py, no delay,
HumanState.filter_delay = 0) when the message has them (and angular velocities), else the
causal filter for that frame; "filter": always the causal filter.
Decimation (`decimation` N, default 1): only the frames whose sample counter is a multiple of N
are decoded and become states (and so torques: the estimator follows the states), at
`rate_hz / N`; e.g. a 240 Hz suit estimated at 60 Hz with N = 4 (state_assembler.py says why).
The diagnostics count the frames of each source (`frames_acc_segments`, `frames_acc_filter`)
and those the decimation left out (`frames_decimated`).
Publishes `human_state` (exo_msgs/HumanState, stamp = the segments' stamp) and `joint_states`
(sensor_msgs/JointState: position, velocity); `/diagnostics` (frames, errors, IK time, IK
iterations, frames flagged by the IK (not published: kinematics/state_assembler.py) and the
last reason, the per-segment IK residual `ik_residual_deg/<segment>` = "mean max" deg over
the last 240 frames, the calibration in use).
Calibration: the service `~/calibrate` (std_srvs/Trigger) averages the next
`calibration_frames` (120) segment frames while the subject holds a T-pose (palms down) or an
N-pose (palms on the thighs) and uses the resulting segment-to-link rotations
(kinematics/calibration.py); the calibration is published on `calibration_topic`
(`human_state/calibration`, std_msgs/String, JSON with the 69 rpy values that
`segment_calibration_rpy` takes; transient local, so a bag recorder started later records it).

Parameters: the fields of `kinematics.state_assembler.HumanStateParams` (model, sources, rates,
IK, calibration, topics), each declared with its unit, range and description. The IK and the
tracker are warmed up on the model's zero posture before the subscriptions open.
"""
from __future__ import annotations

import sys

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from exo_runtime.diagnostics import OK, WARN, diagnostic_array
from exo_msgs.msg import HumanState, ImuFrame, SegmentKinematics
from exo_runtime.parameters import ParameterError, declare
from exo_runtime.composition import ExoNode
from exo_runtime.node_runner import default_executor, run_node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState
from std_msgs.msg import String
from std_srvs.srv import Trigger

from exo_estimation import convert
from exo_estimation.errors import ExoEstimationError
from exo_estimation.kinematics.state_assembler import HumanStateAssembler, HumanStateParams

NODE_NAME = "human_state"


class HumanStateNode(ExoNode):
    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        self.params = p = declare(self, HumanStateParams)
        # the pairing rule and the tracker (kinematics/state_assembler.py, shared with exo reestimate)
        self.asm = HumanStateAssembler.from_params(p)  # ExoEstimationError names a bad parameter
        self.model, self.tracker, urdf = self.asm.model, self.asm.tracker, self.asm.urdf
        warm = self.asm.warm_up()
        qos = QoSProfile(depth=p.queue_depth, reliability=ReliabilityPolicy.RELIABLE)
        self.pub_state = self.create_publisher(HumanState, p.state_topic, qos)
        self.pub_js = self.create_publisher(JointState, p.joint_states_topic, qos)
        self.pub_diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.create_subscription(ImuFrame, p.imu_topic, self.on_imu, qos)
        self.create_subscription(SegmentKinematics, p.segments_topic, self.on_segments, qos)
        latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.pub_calib = self.create_publisher(String, p.calibration_topic, latched)
        self.create_service(Trigger, "~/calibrate", self.on_calibrate)
        if self.asm.calibration is not None:
            self.pub_calib.publish(String(data=self.asm.calibration.to_json()))
        if p.diagnostic_period_s > 0:
            self.create_timer(p.diagnostic_period_s, self.publish_diagnostics)
        self.get_logger().info(f"human_state: model {urdf} ({self.model.n_joints} joints), velocities from "
                               f"{self.asm.velocity_source}, accelerations from {self.tracker.acceleration_source} (filter delay "
                               f"{self.tracker.diff.delay * 1e3:.2f} ms when used), warmed up in {warm * 1e3:.0f} ms")

    def on_imu(self, msg: ImuFrame) -> None:
        if not self.asm.use_gyros or not self.asm.keeps(msg.sample_counter):
            return
        try:
            _, data = convert.imu_frame_from_msg(msg)
        except ExoEstimationError as exc:
            self.asm.decode_error("xsens/imu_frame", exc)
            return
        self._publish(self.asm.add_imu(data))

    def on_segments(self, msg: SegmentKinematics) -> None:
        if not self.asm.keeps(msg.sample_counter):  # the decimation: not decoded either
            self.asm.decimated += 1
            return
        try:
            seg = convert.segment_kinematics_from_msg(msg)
        except ExoEstimationError as exc:
            self.asm.decode_error("xsens/segments", exc)
            return
        self._publish(self.asm.add_segments(seg))

    def on_calibrate(self, request, response):
        """Start a held-pose calibration on the next `calibration_frames` frames."""
        try:
            self.asm.request_calibration(self.params.calibration_frames)
        except ExoEstimationError as exc:
            response.success, response.message = False, str(exc)
            return response
        response.success = True
        response.message = (f"calibrating on the next {self.params.calibration_frames} frames: hold a T-pose (palms down) "
                            "or an N-pose (palms on the thighs); the result is published on the calibration topic")
        self.get_logger().info(f"human_state: {response.message}")
        return response

    def _publish(self, states) -> None:
        if self.asm.calibration_changed:
            self.asm.calibration_changed = False
            self.pub_calib.publish(String(data=self.asm.calibration.to_json()))
            self.get_logger().info(f"human_state: calibration from a {self.asm.calibration.source} in use")
        names, base = self.model.joint_names, self.model.base_link
        for seg, st in states:
            self.pub_state.publish(convert.human_state_to_msg(st, names, base, seg["t"]))
            self.pub_js.publish(convert.joint_state_to_msg(names, st.position, st.velocity, seg["t"]))

    def timing(self) -> tuple[float, float]:
        t = self.asm.ik_time.view() * 1e3
        return (float(t.mean()), float(t.max())) if len(t) else (0.0, 0.0)

    def publish_diagnostics(self) -> None:
        mean, mx = self.timing()
        a = self.asm
        values = [
            ("frames", a.frames), ("decimation", a.decimation), ("frames_decimated", a.decimated),
            ("errors", a.errors), ("frames_with_gyros", a.with_gyros),
            ("state_time_mean_ms", f"{mean:.3f}"), ("state_time_max_ms", f"{mx:.3f}"),
            ("velocity_source", a.velocity_source), ("acceleration_source", self.tracker.acceleration_source),
            ("frames_acc_segments", a.acc_frames["segments"]), ("frames_acc_filter", a.acc_frames["filter"]),
            ("filter_delay_s", f"{self.tracker.diff.delay:.6f}"), ("last_error", a.last_error),
            ("ik_iterations_mean", f"{a.iterations_mean:.2f}"), ("ik_flagged", a.ik_flagged),
            ("last_flagged", a.last_flagged),
            ("calibration", a.calibration.source if a.calibration else "none (identity)"),
            ("calibrating", a.calibrating)]
        values += [(f"ik_residual_deg/{seg}", f"{m:.2f} {x:.2f}") for seg, (m, x) in a.residual_summary().items()]
        level = OK if a.errors == 0 and a.ik_flagged == 0 else WARN
        self.pub_diag.publish(diagnostic_array(self.get_clock().now().to_msg(), NODE_NAME, "human_model", level,
                                               "tracking" if a.frames else "waiting for xsens/segments", values))


def _report(node: HumanStateNode) -> None:
    """The session's counts (read by operators and the demo)."""
    mean, mx = node.timing()
    a = node.asm
    dec = f" (decimation {a.decimation}: {a.decimated} suit frames left out)" if a.decimation > 1 else ""
    print(f"human_state: {a.frames} frames{dec}, {a.errors} errors, {a.with_gyros} with gyros, {a.ik_flagged} flagged by "
          f"the IK, state time mean {mean:.3f} ms max {mx:.3f} ms, accelerations from segments "
          f"{a.acc_frames['segments']} / filter {a.acc_frames['filter']} frames", flush=True)


def main(args=None) -> int:
    return run_node(HumanStateNode, "human_state", args, startup_errors=(ExoEstimationError, ParameterError),
                    on_close=_report, executor=lambda node: default_executor(node.params.executor))


if __name__ == "__main__":
    sys.exit(main())

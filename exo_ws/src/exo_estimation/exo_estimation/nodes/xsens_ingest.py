"""xsens_ingest: Xsens MVN network stream (UDP) or an MVNX file -> `xsens/imu_frame`, `xsens/segments`.

Core: `exo_estimation.ingest` (mvn_stream, mvn_assembler, imu_from_mvn, mvnx). Per complete
MVN frame it publishes `xsens/imu_frame` (exo_msgs/ImuFrame: 17 sensors, proper acceleration
R^T (a_free - g) and gyro in the sensor frame) and then `xsens/segments`
(exo_msgs/SegmentKinematics, world frame); `/diagnostics` every `diagnostic_period_s` with the
counts of datagrams, frames, parse errors, truncated, unknown types, other characters,
incomplete frames, wrong segment counts, gaps / missing samples, out-of-order, duplicates.

Stamps (ingest/imu_from_mvn.py `StampMapper`): t = (n - n0) / `mvn_rate_hz` + offset with n the
unwrapped MVN sample counter, n0 the first sample's and offset the smallest receive delay over
the last 10 s (ingest/arrival_clock.py: it follows the drift of the suit's clock)
(`stamp_mode: time_code` uses the header's ms time code instead). MVNX replay stamps the
frames with the replay start time + the file's `time` (ms).

Parameters: source (udp | mvnx), bind_address (127.0.0.1), port (9763), mvnx_file,
replay_speed (1.0 = the file's rate, 0 = as fast as possible), replay_wait_s (5: wait up to
this for a `segments_topic` subscriber before replaying), character_id (0),
expected_types ("" = learned from the stream, else e.g. "02,21,22,23"), quat_tolerance (1e-3),
mvn_rate_hz (240: also bounds how far the sample counter may advance per second, see
ingest/mvn_assembler.py "Streams that restart or lie"), stamp_mode (sample_counter),
gyro_source (auto | tracker | segment), scale_urdf_path ("": when set, the subject model built
from the stream's type-13 scaling message is written there, model/mvn_subject.py, with
subject_mass_kg, 72.7),
imu_topic, segments_topic, diagnostic_period_s (1.0), queue_depth (1000: reliable QoS history, ~4 s at 240 Hz).
A port in use or an address that cannot be bound: error message and exit code 2.
"""
from __future__ import annotations

import socket
import sys
import threading
import time

import rclpy
from exo_runtime.node_runner import run_node
from diagnostic_msgs.msg import DiagnosticArray
from exo_runtime.diagnostics import OK, WARN, diagnostic_array
from exo_msgs.msg import ImuFrame, SegmentKinematics
from rcl_interfaces.msg import ParameterDescriptor
from exo_runtime.composition import ExoNode
from rclpy.qos import QoSProfile, ReliabilityPolicy

from exo_estimation.errors import ExoEstimationError, MeasurementError, ParseError
from exo_estimation.ingest.imu_from_mvn import StampMapper, imu_frame_from_mvn
from exo_estimation.ingest.mvn_assembler import FrameAssembler
from exo_estimation.ingest.mvn_stream import MAX_DATAGRAM
from exo_estimation import convert

NODE_NAME = "xsens_ingest"


class StartupError(Exception):
    """A configuration the node cannot start with (bad bind address, port in use, bad file)."""


class XsensIngest(ExoNode):
    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        P = lambda n, v: self.declare_parameter(n, v).value  # noqa: E731
        self.source = str(P("source", "udp"))
        bind = str(P("bind_address", "127.0.0.1"))
        port = int(P("port", 9763))
        self.mvnx_file = str(P("mvnx_file", ""))
        self.replay_speed = float(P("replay_speed", 1.0))
        self.replay_wait = float(P("replay_wait_s", 5.0))
        # dynamic typing: a single type on the command line ("02") arrives as the integer 2
        raw_types = self.declare_parameter("expected_types", "", ParameterDescriptor(dynamic_typing=True)).value
        if isinstance(raw_types, int):
            raw_types = f"{raw_types:02d}"
        types = [t.strip().zfill(2) for t in str(raw_types or "").split(",") if t.strip()]
        rate = float(P("mvn_rate_hz", 240.0))
        self.assembler = FrameAssembler(types, int(P("character_id", 0)), float(P("quat_tolerance", 1e-3)), rate_hz=rate)
        self.stamps = StampMapper(rate, str(P("stamp_mode", "sample_counter")))
        # a stream's type-13 scaling message -> the subject's URDF (model/mvn_subject.py), when set
        self.scale_urdf_path = str(P("scale_urdf_path", ""))
        self.subject_mass = float(P("subject_mass_kg", 72.7))
        self._scale_written = None
        self._stream_events = 0
        self.gyro_source = str(P("gyro_source", "auto"))
        qos = QoSProfile(depth=int(P("queue_depth", 1000)), reliability=ReliabilityPolicy.RELIABLE)
        self.pub_imu = self.create_publisher(ImuFrame, str(P("imu_topic", "xsens/imu_frame")), qos)
        self.pub_seg = self.create_publisher(SegmentKinematics, str(P("segments_topic", "xsens/segments")), qos)
        self.pub_diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        period = float(P("diagnostic_period_s", 1.0))
        self.imu_errors = 0
        self.published = 0
        self.last_imu_error = ""
        self._stop = threading.Event()
        self.sock = None
        if self.source == "udp":
            self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            try:
                self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4 * 1024 * 1024)
                self.sock.bind((bind, port))
            except (OSError, OverflowError) as exc:
                self.sock.close()
                raise StartupError(f"cannot bind UDP {bind}:{port}: {exc}") from None
            self.sock.settimeout(0.2)
            self._worker = threading.Thread(target=self._receive_loop, daemon=True)
            where = f"UDP {bind}:{self.sock.getsockname()[1]}"
        elif self.source == "mvnx":
            from exo_estimation.ingest.mvnx import iter_mvnx
            try:
                self.mvnx_info, self._mvnx_frames = iter_mvnx(self.mvnx_file)
            except (OSError, ParseError) as exc:
                raise StartupError(f"cannot read MVNX file '{self.mvnx_file}': {exc}") from None
            self._worker = threading.Thread(target=self._replay_loop, daemon=True)
            where = f"MVNX {self.mvnx_file} ({self.mvnx_info.frame_rate:g} Hz, speed {self.replay_speed:g})"
        else:
            raise StartupError(f"parameter source '{self.source}' is not 'udp' or 'mvnx'")
        if period > 0:
            self.create_timer(period, self.publish_diagnostics)
        self._worker.start()
        self.get_logger().info(f"xsens_ingest: listening on {where}")

    # ------------------------------------------------------------------ sources
    def _receive_loop(self) -> None:
        while not self._stop.is_set():
            try:
                data = self.sock.recv(MAX_DATAGRAM)
            except socket.timeout:
                continue
            except OSError:
                break
            try:
                for frame in self.assembler.push(data):
                    self._publish(frame, self.stamps.stamp(frame.sample_counter, frame.time_code_ms, self._now()))
            except Exception:
                if self._stop.is_set() or not rclpy.ok():
                    return  # stopped (Ctrl-C / SIGTERM) while publishing: a clean end
                raise
            self._report_stream_events()

    def _report_stream_events(self) -> None:
        """Log each stream restart / counter jump / ignored counter once; write the subject model
        of a new type-13 scaling message (`scale_urdf_path`)."""
        s = self.assembler.stats
        n = s.stream_restarts + s.counter_jumps + s.rejected_counters
        if n != self._stream_events:
            self._stream_events = n
            self.get_logger().warning(f"xsens_ingest: {s.last_stream_event}")
        scale = self.assembler.scale
        if self.scale_urdf_path and scale is not None and scale is not self._scale_written:
            from exo_estimation.model.mvn_subject import geometry_from_scale, subject_urdf
            try:
                text = subject_urdf(geometry_from_scale(scale), self.subject_mass, name="mvn_stream_subject")
            except ExoEstimationError as exc:  # points still missing: wait for the next scaling datagram
                self.assembler.stats.last_error = f"scaling message: {exc}"
                return
            self._scale_written = scale
            try:
                with open(self.scale_urdf_path, "w", encoding="utf-8") as fh:
                    fh.write(text)
            except OSError as exc:
                self.get_logger().error(f"xsens_ingest: cannot write {self.scale_urdf_path}: {exc}")
                return
            self.get_logger().info(f"xsens_ingest: subject model of the stream's scaling message written to "
                                   f"{self.scale_urdf_path} ({self.subject_mass:g} kg)")

    def _replay_loop(self) -> None:
        rate = self.mvnx_info.frame_rate or 60.0
        deadline = time.monotonic() + self.replay_wait  # give subscribers a chance to match first
        while time.monotonic() < deadline and self.pub_seg.get_subscription_count() == 0 and not self._stop.is_set():
            time.sleep(0.05)
        if self.pub_seg.get_subscription_count():
            time.sleep(0.5)
        start = time.perf_counter()
        t_ros0 = self._now()
        first_ms = None
        n = 0
        try:
            for frame in self._mvnx_frames:
                if self._stop.is_set():
                    return
                if first_ms is None:
                    first_ms = frame.time_code_ms
                rel = (frame.time_code_ms - first_ms) / 1000.0
                if self.replay_speed > 0:
                    delay = start + rel / self.replay_speed - time.perf_counter()
                    if delay > 0:
                        time.sleep(delay)
                self.assembler.stats.frames += 1
                self._publish(frame, t_ros0 + rel)
                n += 1
        except ParseError as exc:
            self.assembler.stats.parse_errors += 1
            self.assembler.stats.last_error = str(exc)
            self.get_logger().error(f"MVNX replay stopped: {exc}")
        self.get_logger().info(f"xsens_ingest: MVNX replay done, {n} frames at {rate:g} Hz")

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    # ------------------------------------------------------------------ publishing
    def _publish(self, frame, t: float) -> None:
        if frame.orientation_xyzw is None or frame.position is None:
            self.assembler.stats.incomplete += 1
            return
        if frame.tracker_segment_ids is not None:
            try:
                imu = imu_frame_from_mvn(frame, gyro_source=self.gyro_source)
                self.pub_imu.publish(convert.imu_frame_to_msg(imu, t))
            except MeasurementError as exc:
                self.imu_errors += 1
                self.last_imu_error = str(exc)
        self.pub_seg.publish(convert.segment_kinematics_to_msg(frame, t))
        self.published += 1

    def publish_diagnostics(self) -> None:
        s = self.assembler.stats
        bad = s.parse_errors + s.incomplete + s.gaps + s.out_of_order + self.imu_errors
        values = {k: v for k, v in s.as_dict().items() if k != "unknown_type_ids"}
        values["unknown_type_ids"] = ",".join(f"{k}:{v}" for k, v in sorted(s.unknown_type_ids.items()))
        values["published"] = self.published
        values["imu_errors"] = self.imu_errors
        self.pub_diag.publish(diagnostic_array(
            self.get_clock().now().to_msg(), NODE_NAME, "xsens_mvn", OK if bad == 0 else WARN,
            "receiving" if self.published else "waiting for MVN data", values))

    def close(self) -> None:
        self._stop.set()
        if self.sock is not None:
            self.sock.close()


def _close(node: XsensIngest) -> None:
    """Release the socket and print the session's counts (read by operators and the demo)."""
    node.close()
    s = node.assembler.stats
    print(f"xsens_ingest: {s.frames} frames, {node.published} published, {s.parse_errors} parse errors, "
          f"{s.gaps} gaps ({s.gap_samples} samples), {s.incomplete} incomplete", flush=True)


def main(args=None) -> int:
    return run_node(XsensIngest, "xsens_ingest", args, startup_errors=(StartupError, ExoEstimationError), on_close=_close)


if __name__ == "__main__":
    sys.exit(main())

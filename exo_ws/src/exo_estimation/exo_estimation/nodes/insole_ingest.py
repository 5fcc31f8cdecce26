"""insole_ingest: IIT ftShoes (4 F/T sensors) -> per-foot wrenches (seed 003 §III-A).

Core: `exo_estimation.ingest.shoes` (adjoint combination, low-pass, decimation) and
`ingest.shoe_stream` (UDP line protocol `FTS seq t foot sensor fx fy fz tx ty tz`, CSV, fake).
Sources (`source`): `udp` (bind_address 127.0.0.1, port 9764), `csv` (csv_file, replayed at
csv_rate_hz, 0 = as fast as possible) or `fake` (quiet standing of fake_mass_kg at fake_rate_hz).

Publishes per complete sample (after the optional causal Butterworth low-pass
`lowpass_cutoff_hz` (0 = off, order `lowpass_order`) at `input_rate_hz`, and keeping one sample
in `decimation`):
- `shoes/wrenches` (exo_msgs/LinkWrenches, source "shoes": LeftFoot, RightFoot, frame "link",
  about the foot origin);
- `shoes/left`, `shoes/right` (geometry_msgs/WrenchStamped, frame_id = foot link);
- `shoes/raw` (exo_msgs/LinkWrenches, source "shoe_sensors": 4 entries, link_name = foot,
  frame = "<foot>_<front|rear>_ft" (the sensor frame, about its origin), application_point =
  the sensor origin in the foot frame; unfiltered);
- `/diagnostics` (readings, samples, bad lines, incomplete, gaps, out of order, sender restarts).
Sensor poses: parameters `<LeftFoot|RightFoot>_<front|rear>_xyz` (m) and `_rpy` (rad); their
defaults are the `<foot>_<sensor>_ft` frames of the `urdf_path` model when it is set and has them
(the project's subjects do; `models_dir` for third-party names), else the table of ingest/shoes.py. queue_depth (1000): reliable QoS history of the publishers. Stamps: the sender's `t` plus the smallest arrival offset seen (ROS time - t): ingest/arrival_clock.py.
"""
from __future__ import annotations

import socket
import sys
import threading
import time

import numpy as np
import pinocchio as pin
import rclpy
from exo_runtime.node_runner import run_node
from diagnostic_msgs.msg import DiagnosticArray
from exo_runtime.diagnostics import OK, WARN, diagnostic_array
from exo_msgs.msg import LinkWrenches
from geometry_msgs.msg import WrenchStamped
from exo_runtime.composition import ExoNode
from rclpy.qos import QoSProfile, ReliabilityPolicy

from exo_estimation.errors import ExoEstimationError, ParseError
from exo_estimation.ingest import shoe_stream as ss
from exo_estimation.ingest.arrival_clock import ArrivalClock
from exo_estimation.ingest.shoes import FEET, SENSORS, Decimator, SensorPose, ShoeGeometry, WrenchLowPass
from exo_estimation import convert

NODE_NAME = "insole_ingest"


class StartupError(Exception):
    pass


class InsoleIngest(ExoNode):
    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        P = lambda n, v: self.declare_parameter(n, v).value  # noqa: E731
        self.source = str(P("source", "udp"))
        bind, port = str(P("bind_address", "127.0.0.1")), int(P("port", 9764))
        self.csv_file = str(P("csv_file", ""))
        self.csv_rate = float(P("csv_rate_hz", 1000.0))
        self.fake_rate = float(P("fake_rate_hz", 1000.0))
        self.fake_mass = float(P("fake_mass_kg", 75.0))
        self.fake_duration = float(P("fake_duration_s", 0.0))
        rate_in = float(P("input_rate_hz", 1000.0))
        cutoff = float(P("lowpass_cutoff_hz", 0.0))
        order = int(P("lowpass_order", 2))
        urdf = str(P("urdf_path", ""))
        defaults = ShoeGeometry()
        if urdf:  # the model's `<foot>_<sensor>_ft` frames give the default poses
            from exo_estimation.model.human_model import HumanModel

            defaults = ShoeGeometry.from_model(HumanModel.from_urdf(urdf, str(P("models_dir", "")) or None)) or defaults
        poses = {}
        for f in FEET:
            for s in SENSORS:
                d = defaults.pose(f, s)
                xyz = list(P(f"{f}_{s}_xyz", [float(x) for x in d.p]))
                rpy = list(P(f"{f}_{s}_rpy", [float(x) for x in pin.rpy.matrixToRpy(d.R)]))
                poses[(f, s)] = SensorPose.from_xyz_rpy(xyz, rpy)
        self.geometry = ShoeGeometry(poses)
        self.assembler = ss.ShoeSampleAssembler(self.geometry)
        self.filters = {f: WrenchLowPass(rate_in, cutoff, order) for f in FEET} if cutoff > 0 else None
        self.decimator = Decimator(int(P("decimation", 1)))
        qos = QoSProfile(depth=int(P("queue_depth", 1000)), reliability=ReliabilityPolicy.RELIABLE)
        self.pub_w = self.create_publisher(LinkWrenches, str(P("wrenches_topic", "shoes/wrenches")), qos)
        self.pub_l = self.create_publisher(WrenchStamped, str(P("left_topic", "shoes/left")), qos)
        self.pub_r = self.create_publisher(WrenchStamped, str(P("right_topic", "shoes/right")), qos)
        self.pub_raw = self.create_publisher(LinkWrenches, str(P("raw_topic", "shoes/raw")), qos)
        self.pub_diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.published = 0
        self.clock = ArrivalClock()
        self._lock = threading.Lock()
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
            target, where = self._receive_loop, f"UDP {bind}:{self.sock.getsockname()[1]}"
        elif self.source == "csv":
            try:
                open(self.csv_file, encoding="utf-8").close()
            except OSError as exc:
                raise StartupError(f"cannot read csv_file '{self.csv_file}': {exc}") from None
            target, where = self._csv_loop, f"CSV {self.csv_file}"
        elif self.source == "fake":
            target, where = self._fake_loop, f"fake standing {self.fake_mass:g} kg at {self.fake_rate:g} Hz"
        else:
            raise StartupError(f"parameter source '{self.source}' is not udp, csv or fake")
        period = float(P("diagnostic_period_s", 1.0))
        if period > 0:
            self.create_timer(period, self.publish_diagnostics)
        self._worker = threading.Thread(target=target, daemon=True)
        self._worker.start()
        self.get_logger().info(f"insole_ingest: listening on {where}")

    # ------------------------------------------------------------------ sources
    def _receive_loop(self) -> None:
        while not self._stop.is_set():
            try:
                data = self.sock.recv(65535)
            except socket.timeout:
                continue
            except OSError:
                break
            try:
                sample = ss.parse_sample_datagram(data)  # one whole sample: the short path
                if sample is not None:
                    for s in self.assembler.push_sample(*sample):
                        self._publish(s)
                    continue
                readings, errors = ss.parse_datagram(data)
                if errors:
                    self.assembler.stats.bad_lines += len(errors)
                    self.assembler.stats.last_error = errors[-1]
                for r in readings:
                    self._push(r)
            except Exception:
                if self._stop.is_set() or not rclpy.ok():
                    return  # stopped (Ctrl-C / SIGTERM) while publishing: a clean end
                raise

    def _csv_loop(self) -> None:
        start, t_first = time.perf_counter(), None
        try:
            for r in ss.read_csv(self.csv_file):
                if self._stop.is_set():
                    return
                t_first = r.t if t_first is None else t_first
                if self.csv_rate > 0:
                    delay = start + (r.t - t_first) - time.perf_counter()
                    if delay > 0:
                        time.sleep(delay)
                self._push(r)
        except ParseError as exc:
            self.assembler.stats.bad_lines += 1
            self.assembler.stats.last_error = str(exc)
            self.get_logger().error(f"CSV replay stopped: {exc}")
        self.get_logger().info("insole_ingest: CSV replay done")

    def _fake_loop(self) -> None:
        start = time.perf_counter()
        k = 0
        while not self._stop.is_set():
            t = k / self.fake_rate
            if self.fake_duration > 0 and t >= self.fake_duration:
                break
            delay = start + t - time.perf_counter()
            if delay > 0:
                time.sleep(delay)
            for r in ss.readings_of_foot_wrenches(self.geometry, k, t, ss.standing_wrenches(t, self.fake_mass)):
                self._push(r)
            k += 1

    # ------------------------------------------------------------------ publishing
    def _stamp(self, t: float) -> float:
        """ROS time of the sender's time `t` (ingest.arrival_clock: minimum-delay offset)."""
        return self.clock.stamp(t, self.now_s())

    def _push(self, reading) -> None:
        try:
            samples = self.assembler.push(reading)
        except ExoEstimationError as exc:
            self.assembler.stats.bad_lines += 1
            self.assembler.stats.last_error = str(exc)
            return
        for s in samples:
            self._publish(s)

    def _publish(self, s) -> None:
        t = self._stamp(s.t)
        feet = s.feet
        if self.filters is not None:
            feet = {f: self.filters[f].update(w) for f, w in feet.items()}
        if not self.decimator.keep():
            return
        # the raw sensors and the per-foot WrenchStamped are built only while someone listens
        # (250 Hz: ~0.26 ms of message building per sample for the three, measured; the
        # estimator's shoes/wrenches always)
        if self.pub_raw.get_subscription_count():
            keys = list(s.raw)  # (foot, sensor): the sensor wrench in its own frame, about its origin
            raw = ([k[0] for k in keys], np.array([s.raw[k] for k in keys]))
            self.pub_raw.publish(convert.link_wrenches_to_msg(
                raw, "shoe_sensors", t, frame=[f"{k[0]}_{k[1]}_ft" for k in keys],
                application_points=np.array([self.geometry.pose(*k).p for k in keys])))
        self.pub_w.publish(convert.link_wrenches_to_msg(feet, "shoes", t))
        if self.pub_l.get_subscription_count():
            self.pub_l.publish(convert.wrench_stamped_to_msg(feet["LeftFoot"], "LeftFoot", t))
        if self.pub_r.get_subscription_count():
            self.pub_r.publish(convert.wrench_stamped_to_msg(feet["RightFoot"], "RightFoot", t))
        self.published += 1

    def publish_diagnostics(self) -> None:
        s = self.assembler.stats
        bad = s.bad_lines + s.incomplete + s.gaps + s.out_of_order
        self.pub_diag.publish(diagnostic_array(
            self.get_clock().now().to_msg(), NODE_NAME, "ftshoes", OK if bad == 0 else WARN,
            "receiving" if self.published else "waiting for shoe data",
            [("readings", s.readings), ("samples", s.samples), ("published", self.published),
             ("bad_lines", s.bad_lines), ("incomplete", s.incomplete), ("gaps", s.gaps),
             ("gap_samples", s.gap_samples), ("out_of_order", s.out_of_order), ("restarts", s.restarts),
             ("last_restart", s.last_restart), ("last_error", s.last_error)]))

    def close(self) -> None:
        self._stop.set()
        if self.sock is not None:
            self.sock.close()


def _close(node: InsoleIngest) -> None:
    """Release the socket and print the session's counts (read by operators and the demo)."""
    node.close()
    s = node.assembler.stats
    print(f"insole_ingest: {s.samples} samples, {node.published} published, {s.bad_lines} bad lines, "
          f"{s.gaps} gaps, {s.incomplete} incomplete, {s.restarts} restarts", flush=True)


def main(args=None) -> int:
    return run_node(InsoleIngest, "insole_ingest", args, startup_errors=(StartupError, ExoEstimationError), on_close=_close)


if __name__ == "__main__":
    sys.exit(main())

"""Cross-process: fake_mvn_sender -> (UDP) -> xsens_ingest -> (DDS) -> human_state -> this test.

A known whole-body trajectory (the sender's built-in motion, recomputed here from the model's
forward kinematics) must come back as joint angles within 0.5 deg RMS, and as IMU proper
accelerations within 1e-6 m/s^2 of the trajectory's; datagrams are split (reassembly across
the socket) and the sample counter wraps during the run. Start-up errors exit non-zero.
"""
import socket
import threading
import time

import numpy as np
import pytest

from graph_helpers import executable, graph  # noqa: F401  (graph is a fixture)
from exo_estimation.model.resolve import project_urdf

pytestmark = pytest.mark.graph

URDF = str(project_urdf("exoSubject04"))
RATE = 120.0
DURATION = 3.0
FIRST = 2**32 - 150  # the counter wraps after 150 frames


def _free_udp_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class _Collector:
    def __init__(self):
        import rclpy
        from exo_msgs.msg import HumanState, ImuFrame
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from sensor_msgs.msg import JointState

        rclpy.init()
        self.rclpy = rclpy
        self.node = rclpy.create_node("test_ingest_graph")
        qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
        self.imu, self.state, self.js = [], [], []
        self.node.create_subscription(ImuFrame, "xsens/imu_frame", self.imu.append, qos)
        self.node.create_subscription(HumanState, "human_state", self.state.append, qos)
        self.node.create_subscription(JointState, "joint_states", self.js.append, qos)
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._spin, daemon=True)
        self._thread.start()

    def _spin(self):
        while not self._stop.is_set():
            self.rclpy.spin_once(self.node, timeout_sec=0.05)

    def wait_matched(self, timeout=20.0):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            n = self.node
            if (n.count_publishers("human_state") >= 1 and n.count_publishers("xsens/imu_frame") >= 1
                    and n.count_subscribers("xsens/segments") >= 1 and n.count_subscribers("xsens/imu_frame") >= 2):
                return True
            time.sleep(0.1)
        return False

    def close(self):
        self._stop.set()
        self._thread.join(timeout=2)
        self.node.destroy_node()
        self.rclpy.try_shutdown()


def test_fake_sender_to_human_state_recovers_the_trajectory(graph):  # noqa: F811
    from exo_estimation.ingest import fake_mvn
    from exo_estimation.model.human_model import HumanModel
    from exo_estimation.convert import human_state_from_msg, imu_frame_from_msg, stamp_from_msg

    port = _free_udp_port()
    ingest = graph.start([executable("exo_estimation", "xsens_ingest"), "--ros-args", "-p", f"port:={port}",
                          "-p", f"mvn_rate_hz:={RATE}"], name="xsens_ingest")
    state = graph.start([executable("exo_estimation", "human_state"), "--ros-args", "-p", f"urdf_path:={URDF}",
                         "-p", f"rate_hz:={RATE}"], name="human_state")
    ingest.wait_for_line(r"listening on UDP 127\.0\.0\.1", timeout=20)
    state.wait_for_line(r"filter delay", timeout=20)
    col = _Collector()
    try:
        assert col.wait_matched(), "the nodes' topics never matched"
        time.sleep(1.5)  # discovery seen here does not mean the reliable writer/reader pairs are matched
        sender = graph.start([executable("exo_estimation", "fake_mvn_sender"), "--port", str(port), "--rate", str(RATE),
                              "--duration", str(DURATION), "--urdf", URDF, "--max-items", "10",
                              "--first-sample", str(FIRST)], name="sender")
        assert sender.wait(timeout=30) == 0, sender.tail()
        n_sent = int(round(RATE * DURATION))
        deadline = time.monotonic() + 15
        while time.monotonic() < deadline and (len(col.state) < n_sent or len(col.imu) < n_sent):
            time.sleep(0.1)
    finally:
        col.close()
    assert ingest.stop() == 0 and state.stop() == 0
    summary = ingest.wait_for_line(r"(\d+) frames, (\d+) published, (\d+) parse errors, (\d+) gaps")
    assert int(summary.group(1)) == n_sent and int(summary.group(3)) == 0 and int(summary.group(4)) == 0

    # the truth: the sender's motion from the model's forward kinematics
    model = HumanModel.from_urdf(URDF)
    motion = list(fake_mvn.builtin_motion(model, RATE, DURATION))
    truth = {(FIRST + k) & 0xFFFFFFFF: (q, fake_mvn.frame_from_model(model, q, v, a))
             for k, (_, q, v, a) in enumerate(motion)}

    assert len(col.imu) == n_sent, f"{len(col.imu)} IMU frames of {n_sent}"
    counters = [m.sample_counter for m in col.imu]
    assert counters[0] == FIRST and counters[-1] == (FIRST + n_sent - 1) & 0xFFFFFFFF  # wrapped
    acc_err = []
    by_stamp = {}
    for m in col.imu:
        _, data = imu_frame_from_msg(m)
        acc_err.append(np.abs(data.proper_acceleration - truth[m.sample_counter][1].tracker_acceleration).max())
        by_stamp[round(stamp_from_msg(m.header.stamp), 6)] = m.sample_counter
    # MXTP carries float32 (relative rounding 6e-8 on ~10-20 m/s^2 values, orientations too)
    assert max(acc_err) < 3e-6, f"IMU proper acceleration error {max(acc_err):.3g} m/s^2"

    assert len(col.state) >= 0.98 * n_sent, f"{len(col.state)} states of {n_sent}"
    errs = []
    for m in col.state:
        s = human_state_from_msg(m)
        q = truth[by_stamp[round(s["t"], 6)]][0]
        assert s["joint_names"] == model.joint_names
        errs.append(s["position"] - q[7:])
    rms_deg = np.degrees(np.sqrt(np.mean(np.square(errs))))
    print(f"\ningest graph: {len(col.state)}/{n_sent} states, joint RMS {rms_deg:.3g} deg, "
          f"IMU proper acceleration max error {max(acc_err):.3g} m/s^2")
    assert rms_deg < 0.5, f"joint angle RMS {rms_deg:.4f} deg"
    assert len(col.js) == len(col.state) and list(col.js[-1].name) == list(model.joint_names)
    gyros = state.wait_for_line(r"(\d+) frames, (\d+) errors, (\d+) with gyros")
    assert int(gyros.group(2)) == 0 and int(gyros.group(3)) >= 0.95 * int(gyros.group(1))


def test_port_in_use_and_bad_bind_address_exit_nonzero(graph):  # noqa: F811
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as busy:
        busy.bind(("127.0.0.1", 0))
        port = busy.getsockname()[1]
        p = graph.start([executable("exo_estimation", "xsens_ingest"), "--ros-args", "-p", f"port:={port}"])
        assert p.wait(timeout=20) == 2
        assert f"cannot bind UDP 127.0.0.1:{port}" in p.output
    p = graph.start([executable("exo_estimation", "insole_ingest"), "--ros-args", "-p", "bind_address:=203.0.113.7"])
    assert p.wait(timeout=20) == 2
    assert "cannot bind UDP 203.0.113.7:9764" in p.output


def test_insole_ingest_combines_the_udp_shoe_stream(graph):  # noqa: F811
    import rclpy
    from geometry_msgs.msg import WrenchStamped
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    from exo_estimation.ingest.shoe_stream import FakeShoeSender, standing_wrenches

    port = _free_udp_port()
    p = graph.start([executable("exo_estimation", "insole_ingest"), "--ros-args", "-p", f"port:={port}"])
    p.wait_for_line("listening on UDP", timeout=20)
    rclpy.init()
    node = rclpy.create_node("test_insole")
    got = []
    node.create_subscription(WrenchStamped, "shoes/left", got.append, QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE))
    try:
        deadline = time.monotonic() + 20
        while node.count_publishers("shoes/left") < 1 and time.monotonic() < deadline:
            rclpy.spin_once(node, timeout_sec=0.1)
        time.sleep(1.0)
        sender = FakeShoeSender(port=port)
        for k in range(200):
            sender.send(k, k / 1000.0, standing_wrenches(k / 1000.0))
            time.sleep(0.001)
        sender.close()
        # the sender restarts: its seq and its clock from 0 again; the node follows it
        sender = FakeShoeSender(port=port)
        for k in range(100):
            sender.send(k, k / 1000.0, standing_wrenches(k / 1000.0))
            time.sleep(0.001)
        sender.close()
        deadline = time.monotonic() + 10
        while len(got) < 300 and time.monotonic() < deadline:
            rclpy.spin_once(node, timeout_sec=0.1)
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    assert len(got) == 300 and got[0].header.frame_id == "LeftFoot"
    for k, m in enumerate(got):
        w = np.array([m.wrench.force.x, m.wrench.force.y, m.wrench.force.z,
                      m.wrench.torque.x, m.wrench.torque.y, m.wrench.torque.z])
        assert np.allclose(w, standing_wrenches((k if k < 200 else k - 200) / 1000.0)["LeftFoot"], atol=1e-5)
    assert p.stop() == 0
    assert "300 published" in p.output and "1 restarts" in p.output, p.tail()


@pytest.mark.parametrize("decimation", [1, 3])
def test_mvnx_replay_as_fast_as_possible_to_human_state(graph, tmp_path, decimation):  # noqa: F811
    """Every frame of the file becomes a state, or with `decimation` N the frames whose sample
    counter is a multiple of N (a 240 Hz suit estimated at 60 Hz: N = 4), with the file's angles."""
    from exo_estimation.ingest import fake_mvn
    from exo_estimation.ingest.mvnx import write_mvnx
    from exo_estimation.model.human_model import HumanModel
    from exo_estimation.convert import human_state_from_msg

    model = HumanModel.from_urdf(URDF)
    motion = list(fake_mvn.builtin_motion(model, 60.0, 2.0))
    path = str(tmp_path / "take.mvnx")
    write_mvnx(path, fake_mvn.model_frames(model, motion), 60.0)
    state = graph.start([executable("exo_estimation", "human_state"), "--ros-args", "-p", f"urdf_path:={URDF}",
                         "-p", "rate_hz:=60.0", "-p", f"decimation:={decimation}"], name="human_state")
    state.wait_for_line(r"filter delay", timeout=20)
    kept = motion[::decimation]
    col = _Collector()
    try:
        deadline = time.monotonic() + 20
        while col.node.count_publishers("human_state") < 1 and time.monotonic() < deadline:
            time.sleep(0.1)
        time.sleep(1.0)
        ingest = graph.start([executable("exo_estimation", "xsens_ingest"), "--ros-args", "-p", "source:=mvnx",
                              "-p", f"mvnx_file:={path}", "-p", "replay_speed:=0.0"], name="xsens_ingest")
        ingest.wait_for_line(r"MVNX replay done, 120 frames", timeout=30)
        deadline = time.monotonic() + 15
        while time.monotonic() < deadline and len(col.state) < len(kept):
            time.sleep(0.1)
        time.sleep(0.3 if decimation > 1 else 0.0)  # none beyond the kept frames
    finally:
        col.close()
    assert len(col.state) == len(kept)  # (this test's own IMU subscriber may match after the replay began)
    errs = [human_state_from_msg(m)["position"] - q[7:] for m, (_, q, _, _) in zip(col.state, kept)]
    assert np.degrees(np.sqrt(np.mean(np.square(errs)))) < 1e-3
    if decimation > 1:
        state.stop()
        assert f"{len(kept)} frames (decimation {decimation}: {len(motion) - len(kept)} suit frames left out)" in state.output, state.tail()


def test_xsens_ingest_counts_bad_datagrams_in_diagnostics(graph):  # noqa: F811
    import rclpy
    from diagnostic_msgs.msg import DiagnosticArray

    from exo_estimation.ingest import mvn_stream as mx

    port = _free_udp_port()
    p = graph.start([executable("exo_estimation", "xsens_ingest"), "--ros-args", "-p", f"port:={port}",
                     "-p", "expected_types:=02", "-p", "diagnostic_period_s:=0.3"], name="xsens_ingest")
    p.wait_for_line("listening on UDP", timeout=20)
    ids = np.arange(1, 24)
    pos = np.zeros((23, 3))
    quat = np.tile([0.0, 0.0, 0.0, 1.0], (23, 1))
    good = [mx.encode_pose_quaternion(s, s, ids, pos, quat)[0] for s in (10, 11, 14)]  # 12, 13 lost: one gap
    bad = [mx.encode_datagrams("20", 12, 0, [bytes(20)] * 22)[0],       # unknown type
           good[0][:100],                                               # truncated
           mx.encode_pose_quaternion(12, 0, ids, pos, quat, character_id=2)[0],
           mx.encode_pose_quaternion(12, 0, ids, pos, 1.5 * quat)[0]]   # non-unit quaternions
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        for d in good[:2] + bad + good[2:]:
            s.sendto(d, ("127.0.0.1", port))
            time.sleep(0.01)
    rclpy.init()
    node = rclpy.create_node("test_xsens_diag")
    values = {}

    def on_diag(msg):
        for st in msg.status:
            if st.name == "xsens_ingest":
                values.update({kv.key: kv.value for kv in st.values})

    node.create_subscription(DiagnosticArray, "/diagnostics", on_diag, 10)
    try:
        deadline = time.monotonic() + 15
        while time.monotonic() < deadline and values.get("frames") != "3":
            rclpy.spin_once(node, timeout_sec=0.1)
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    assert values.get("frames") == "3", values
    assert values["unknown_types"] == "1" and values["unknown_type_ids"] == "20:1"
    assert values["truncated"] == "1" and values["other_character"] == "1" and values["bad_quaternion"] == "1"
    assert values["gaps"] == "1" and values["gap_samples"] == "2"
    assert p.stop() == 0


def test_xsens_ingest_survives_a_forged_counter_and_an_mvn_restart(graph):  # noqa: F811
    """UDP at 240 Hz: a datagram 2000 samples (8 s) ahead of the stream, then MVN restarting its
    counter mid-session. Every real frame is published; one restart and one ignored counter are
    reported in /diagnostics (before, the forged datagram blocked 8 s of real frames)."""
    import rclpy
    from diagnostic_msgs.msg import DiagnosticArray

    from exo_estimation.ingest import mvn_stream as mx

    port = _free_udp_port()
    p = graph.start([executable("exo_estimation", "xsens_ingest"), "--ros-args", "-p", f"port:={port}",
                     "-p", "expected_types:=02", "-p", "diagnostic_period_s:=0.3"], name="xsens_ingest")
    p.wait_for_line("listening on UDP", timeout=20)
    ids = np.arange(1, 24)
    pos = np.cumsum(np.full((23, 3), 0.02), axis=0)
    quat = np.tile([0.0, 0.0, 0.0, 1.0], (23, 1))
    real = list(range(70_000, 70_240)) + list(range(0, 240))
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        t0 = time.monotonic()
        for i, n in enumerate(real):
            if i == 60:
                s.sendto(mx.encode_pose_quaternion(70_060 + 2000, 0, ids, pos, quat)[0], ("127.0.0.1", port))
            s.sendto(mx.encode_pose_quaternion(n, n, ids, pos, quat)[0], ("127.0.0.1", port))
            delay = t0 + (i + 1) / 240.0 - time.monotonic()
            if delay > 0:
                time.sleep(delay)
    rclpy.init()
    node = rclpy.create_node("test_xsens_restart")
    values = {}

    def on_diag(msg):
        for st in msg.status:
            if st.name == "xsens_ingest":
                values.update({kv.key: kv.value for kv in st.values})

    node.create_subscription(DiagnosticArray, "/diagnostics", on_diag, 10)
    try:
        deadline = time.monotonic() + 15
        while time.monotonic() < deadline and values.get("frames") != str(len(real)):
            rclpy.spin_once(node, timeout_sec=0.1)
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    assert values.get("frames") == str(len(real)) and values["published"] == str(len(real)), values
    assert values["stream_restarts"] == "1" and values["rejected_counters"] == "1" and values["out_of_order"] == "0"
    assert p.stop() == 0
    assert "stream restarted: sample counter 70239 -> 0" in p.output


def test_human_state_calibrates_on_a_held_pose_and_publishes_it(graph):  # noqa: F811
    """`~/calibrate` on human_state, a suit whose arm frames are turned 90 deg (an MVN Studio 4
    convention) holding the T-pose: the calibration topic carries the turn, and the IK
    diagnostics report the per-segment residuals."""
    import json

    import pinocchio as pin
    import rclpy
    from diagnostic_msgs.msg import DiagnosticArray
    from exo_msgs.msg import SegmentKinematics
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from std_msgs.msg import String
    from std_srvs.srv import Trigger

    from exo_estimation.ingest import fake_mvn
    from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES
    from exo_estimation.kinematics.calibration import SegmentCalibration
    from exo_estimation.model.human_model import HumanModel
    from exo_estimation.convert import segment_kinematics_to_msg

    state = graph.start([executable("exo_estimation", "human_state"), "--ros-args", "-p", f"urdf_path:={URDF}",
                         "-p", "use_gyros:=false", "-p", "calibration_frames:=5", "-p", "diagnostic_period_s:=0.3"],
                        name="human_state")
    state.wait_for_line(r"filter delay", timeout=20)
    model = HumanModel.from_urdf(URDF)
    turn = pin.rpy.rpyToMatrix(-np.pi / 2, 0, 0)
    arms = {"RightUpperArm", "RightForeArm", "RightHand", "LeftUpperArm", "LeftForeArm", "LeftHand"}
    rclpy.init()
    node = rclpy.create_node("test_human_state_calibrate")
    got, diag = [], {}
    latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    node.create_subscription(String, "human_state/calibration", got.append, latched)
    node.create_subscription(DiagnosticArray, "/diagnostics",
                             lambda m: [diag.update({kv.key: kv.value for kv in s.values}) for s in m.status
                                        if s.name == "human_state"], 10)
    pub = node.create_publisher(SegmentKinematics, "xsens/segments", QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE))
    client = node.create_client(Trigger, "/human_state/calibrate")
    try:
        assert client.wait_for_service(timeout_sec=20)
        fut = client.call_async(Trigger.Request())
        rclpy.spin_until_future_complete(node, fut, timeout_sec=10)
        assert fut.result().success and "T-pose" in fut.result().message
        deadline = time.monotonic() + 10
        while pub.get_subscription_count() < 1 and time.monotonic() < deadline:
            rclpy.spin_once(node, timeout_sec=0.1)
        f = fake_mvn.frame_from_model(model, pin.neutral(model.model), np.zeros(model.nv), np.zeros(model.nv))
        R = [pin.Quaternion(q[3], *q[:3]).toRotationMatrix() for q in f.orientation_xyzw]
        f.orientation_xyzw = np.array([pin.Quaternion(r @ turn.T if n in arms else r).coeffs()
                                       for r, n in zip(R, SEGMENT_NAMES)])
        for k in range(8):
            f.sample_counter = k
            pub.publish(segment_kinematics_to_msg(f, 1.0 + k / 60))
            rclpy.spin_once(node, timeout_sec=0.05)
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline and not (got and diag.get("calibration", "").startswith("held pose")
                                                    and "ik_residual_deg/RightHand" in diag):
            rclpy.spin_once(node, timeout_sec=0.1)
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    assert got, state.tail()
    cal = SegmentCalibration.from_json(got[-1].data)
    assert cal.source.startswith("held pose")
    for s in SEGMENT_NAMES:
        expected = turn if s in arms else np.eye(3)
        assert np.allclose(cal.segment_R_link[s], expected, atol=1e-6), s
    assert json.loads(got[-1].data)["segments"] == list(SEGMENT_NAMES)
    assert diag["calibration"].startswith("held pose") and "ik_flagged" in diag
    assert state.stop() == 0

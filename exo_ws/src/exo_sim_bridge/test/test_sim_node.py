"""Cross-process test of the sim_human node: streams at its rate, truth and readings as the core."""
import os
import subprocess
import time

import numpy as np
import pytest

pytestmark = pytest.mark.graph


def _executable(name):
    from exo_bringup.graph_tools.executables import find_executable, search_prefixes

    return str(find_executable("exo_sim_bridge", name, search_prefixes()))


def test_sim_human_streams_direct_topics_and_truth():
    import rclpy
    from diagnostic_msgs.msg import DiagnosticArray
    from exo_msgs.msg import ImuFrame, JointTorques, LinkWrenches

    from exo_sim_bridge.sim.session import SessionConfig
    from exo_sim_bridge.sim.streamer import SimStreamer

    proc = subprocess.Popen([_executable("sim_human"), "--ros-args", "-p", "seed:=4", "-p", "duration:=4.0"],
                            env=os.environ.copy(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    rclpy.init()
    node = rclpy.create_node("test_sim_human")
    imus, taus, wrenches, arrivals, late = [], [], [], [], [0]

    def on_diagnostics(msg):
        for st in msg.status:
            if st.name == "sim_human":
                late[0] = max(late[0], int(next((kv.value for kv in st.values if kv.key == "late_samples"), 0)))
    try:
        node.create_subscription(ImuFrame, "xsens/imu_frame", lambda m: (imus.append(m), arrivals.append(time.monotonic())), 100)
        node.create_subscription(JointTorques, "sim/truth/joint_torques", taus.append, 100)
        node.create_subscription(LinkWrenches, "sim/truth/wrenches", wrenches.append, 100)
        node.create_subscription(DiagnosticArray, "/diagnostics", on_diagnostics, 10)
        # start-up (imports, MuJoCo, DDS matching) may take long on a loaded machine: 60 s for the
        # first frame, then the 4 s stream
        end = time.monotonic() + 60.0
        while time.monotonic() < end and (len(imus) < 120 or proc.poll() is None):
            rclpy.spin_once(node, timeout_sec=0.05)
            if len(imus) == 1:
                end = min(end, time.monotonic() + 15.0)
            if proc.poll() is not None and len(imus) >= 120:
                break
    finally:
        node.destroy_node()
        rclpy.shutdown()
        if proc.poll() is None:
            proc.terminate()
        out = proc.communicate(timeout=10)[0]
    assert len(imus) >= 120, out
    span = arrivals[-1] - arrivals[0]
    rate = (len(arrivals) - 1) / span
    print(f"sim_human direct: {len(imus)} IMU frames, {rate:.1f} Hz, {len(taus)} truth torque messages")
    # the stream keeps its 60 Hz clock (never faster: no burst), or, when the simulation itself
    # falls behind the wall clock on a loaded machine (32.9 Hz in one full run), it says so in its
    # diagnostics (late_samples)
    assert rate < 75.0
    assert rate > 40.0 or late[0] > 0, f"{rate:.1f} Hz and no late samples reported"
    assert len(taus[0].joint_names) == 48 and taus[0].mode == "truth"
    assert set(wrenches[0].link_names) >= {"LeftFoot", "RightFoot", "LeftHand", "RightHand"}
    # the readings of sample k are those of the core with the same seed (noise included)
    core = SimStreamer(SessionConfig(seed=4, n_trials=120))
    msg = imus[5]
    samples = [core.next_sample() for _ in range(msg.sample_counter + 1)]
    got = np.array(msg.linear_acceleration).reshape(-1, 3)
    np.testing.assert_array_equal(got, samples[-1].imu_acc)


def test_sim_human_bad_parameter_names_it():
    res = subprocess.run([_executable("sim_human"), "--ros-args", "-p", "tool_mass:=-1.0"],
                         env=os.environ.copy(), capture_output=True, text=True, timeout=30)
    assert res.returncode == 2
    assert "tool_mass" in res.stderr


def _free_udp_port():
    import socket
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def test_sim_human_over_udp_through_the_real_ingest_nodes():
    import rclpy
    from exo_msgs.msg import ImuFrame, LinkWrenches
    from exo_bringup.graph_tools.executables import find_executable, search_prefixes
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    from exo_sim_bridge.sim.session import SessionConfig
    from exo_sim_bridge.sim.streamer import SimStreamer

    mvn_port, shoe_port = _free_udp_port(), _free_udp_port()
    ing = lambda n: str(find_executable("exo_estimation", n, search_prefixes()))  # noqa: E731
    procs = [subprocess.Popen([ing("xsens_ingest"), "--ros-args", "-p", f"port:={mvn_port}", "-p", "mvn_rate_hz:=60.0"],
                              env=os.environ.copy(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL),
             subprocess.Popen([ing("insole_ingest"), "--ros-args", "-p", f"port:={shoe_port}", "-p", "input_rate_hz:=60.0",
                               "-p", "urdf_path:=exoSubject01"],
                              env=os.environ.copy(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    rclpy.init()
    node = rclpy.create_node("test_sim_human_udp")
    imus, shoes = [], []
    try:
        qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
        node.create_subscription(ImuFrame, "xsens/imu_frame", imus.append, qos)
        node.create_subscription(LinkWrenches, "shoes/wrenches", shoes.append, qos)
        end = time.monotonic() + 3.0
        while time.monotonic() < end:  # let the ingest nodes bind and be discovered
            rclpy.spin_once(node, timeout_sec=0.05)
        procs.append(subprocess.Popen([_executable("sim_human"), "--ros-args", "-p", "output:=udp", "-p", "seed:=2",
                                       "-p", "duration:=3.0", "-p", f"mvn_port:={mvn_port}", "-p", f"shoe_port:={shoe_port}"],
                                      env=os.environ.copy(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        end = time.monotonic() + 15.0
        while time.monotonic() < end and (len(imus) < 150 or len(shoes) < 150):
            rclpy.spin_once(node, timeout_sec=0.05)
    finally:
        node.destroy_node()
        rclpy.shutdown()
        for p in procs:
            if p.poll() is None:
                p.terminate()
            p.wait(timeout=10)
    print(f"sim_human over UDP: {len(imus)} IMU frames from xsens_ingest, {len(shoes)} shoe samples from insole_ingest")
    assert len(imus) >= 150 and len(shoes) >= 150
    core = SimStreamer(SessionConfig(seed=2, n_trials=120))
    msg = imus[10]
    samples = [core.next_sample() for _ in range(msg.sample_counter + 1)]
    got = np.array(msg.linear_acceleration).reshape(-1, 3)
    np.testing.assert_allclose(got, samples[-1].imu_acc, atol=1e-5)  # MXTP carries float32


def test_sim_human_clock_start_delay_and_catch_up(monkeypatch):
    """In process, on a fake wall clock: silent during start_delay_s; then one sample per timer call;
    after a late call (rcl skips the missed periods of a late timer) up to MAX_CATCH_UP samples at
    once, so the stream keeps the wall-clock rate; a sample emitted more than LATE_PERIODS after its
    due time counts as late, once (not once per timer call)."""
    import rclpy

    from exo_sim_bridge.nodes import sim_human as sh

    clock = {"t": 100.0}
    monkeypatch.setattr(sh.time, "monotonic", lambda: clock["t"])
    rclpy.init(args=["--ros-args", "-p", "seed:=1", "-p", "start_delay_s:=2.0", "-p", "noise:=false"])
    try:
        node = sh.SimHuman()
        sent = []
        monkeypatch.setattr(node, "_publish_direct", lambda sample, stamp: sent.append(sample.index))
        monkeypatch.setattr(node, "_publish_truth", lambda sample, stamp: None)
        period = 1.0 / node.rate
        node.tick()
        clock["t"] += 1.9
        node.tick()
        assert sent == []                       # still in the start delay
        clock["t"] += 0.2
        t0 = clock["t"]
        node.tick()
        assert sent == [0]                      # the clock starts with the first sample
        clock["t"] = t0 + 1.5 * period
        node.tick()
        assert sent == [0, 1] and node.late == 0
        clock["t"] = t0 + 6.5 * period          # a late timer call: samples 2..6 due
        node.tick()
        assert sent == list(range(2 + sh.MAX_CATCH_UP)) and node.late == 0
        node.tick()                             # the next call catches up the rest
        assert sent == list(range(7))
        clock["t"] = t0 + 30.5 * period         # far behind: catching up, each late sample counted once
        node.tick()
        assert len(sent) == 7 + sh.MAX_CATCH_UP and node.late == sh.MAX_CATCH_UP  # samples 7-9, 21-24 periods late
        node.tick()
        assert len(sent) == 7 + 2 * sh.MAX_CATCH_UP and node.late == 2 * sh.MAX_CATCH_UP
        clock["t"] = t0 + 40.2 * period         # samples 13..40 due: the first ones late, the last not
        while len(sent) < 41:
            node.tick()
        # sample k is late when emitted more than LATE_PERIODS after its due time k: k < 40.2 - 5
        assert node.late == 2 * sh.MAX_CATCH_UP + len([k for k in range(13, 41) if 40.2 - k > sh.LATE_PERIODS])
        node.destroy_node()
    finally:
        rclpy.try_shutdown()


def test_sim_human_waits_for_its_consumers_then_for_at_most_the_timeout(monkeypatch):
    """`wait_for_nodes`: silent until each named node subscribes to one of its topics (here a node
    of this process, seen through DDS's graph), then streaming; a node that never comes is waited
    for `wait_for_nodes_timeout_s` at most, then named (`started_without`)."""
    import rclpy
    from rclpy.qos import QoSProfile

    from exo_msgs.msg import ImuFrame
    from exo_sim_bridge.nodes import sim_human as sh

    clock = {"t": 100.0}
    monkeypatch.setattr(sh.time, "monotonic", lambda: clock["t"])
    rclpy.init(args=["--ros-args", "-p", "noise:=false", "-p", "wait_for_nodes:=late_consumer, never_there",
                     "-p", "wait_for_nodes_timeout_s:=5.0"])
    consumer = None
    try:
        node = sh.SimHuman()
        sent = []
        monkeypatch.setattr(node, "_publish_direct", lambda sample, stamp: sent.append(sample.index))
        monkeypatch.setattr(node, "_publish_truth", lambda sample, stamp: None)
        assert node.wait_for == ("late_consumer", "never_there")
        node.tick()
        assert sent == []
        consumer = rclpy.create_node("late_consumer")
        consumer.create_subscription(ImuFrame, "xsens/imu_frame", lambda m: None, QoSProfile(depth=10))
        deadline = time.time() + 10
        while "late_consumer" not in sh.subscriber_nodes(node, "xsens/imu_frame") and time.time() < deadline:
            time.sleep(0.05)
        assert "late_consumer" in sh.subscriber_nodes(node, "xsens/imu_frame")
        clock["t"] += 4.9
        node.tick()
        assert sent == [] and node.started_without == ()   # never_there still awaited
        clock["t"] += 0.2
        node.tick()
        assert sent == [0] and node.started_without == ("never_there",)
        node.destroy_node()
    finally:
        if consumer is not None:
            consumer.destroy_node()
        rclpy.try_shutdown()

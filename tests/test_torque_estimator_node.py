"""Cross-process test of torque_estimator: a published frame's torques equal the core's.

One synchronized frame of a generated case (exact inverse dynamics: overhead motion, exo forces,
tool payload, unmeasured left-hand support) is published as HumanState + ImuFrame + shoe
LinkWrenches + PaexoForces; the node's JointTorques must equal `Estimator.estimate` on the same
frame, and the truth within an RMSE of 1e-3 N m. A NaN frame is rejected with a diagnostic naming the field.
"""
import os
import subprocess
import time

import numpy as np
import pytest
from graph_helpers import stop_process

URDF = "exoSubject02"  # resolved by model.resolve (node parameter and core alike)
PAYLOAD_POINT = (0.0, 0.0, -0.05)

pytestmark = pytest.mark.graph


def _executable(name):
    from exo_bringup.graph_tools.executables import find_executable, search_prefixes

    return str(find_executable("exo_estimation", name, search_prefixes()))


def test_torque_estimator_node_matches_core():
    import rclpy
    from diagnostic_msgs.msg import DiagnosticArray
    from exo_msgs.msg import EffortSummary, HumanState, ImuFrame, JointTorques, LinkWrenches, PaexoForces
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from sensor_msgs.msg import JointState

    from exo_estimation.estimation.case_generator import generate_case
    from exo_estimation.estimation.case_io import case_frames
    from exo_estimation.estimation.estimator import Estimator
    from exo_estimation.estimation.params import EstimatorParams, Payload
    from exo_estimation.model.human_model import HumanModel
    from exo_estimation.convert import case_frame_to_msgs, link_wrench_arrays_from_msg

    from exo_estimation.model.resolve import resolve_urdf

    hm = HumanModel.from_urdf(resolve_urdf(URDF))
    case = generate_case(hm, 3, payload_point=PAYLOAD_POINT)
    f = 2
    core = Estimator(hm, EstimatorParams().replace(payloads=(Payload("RightHand", 0.66, PAYLOAD_POINT),)))
    expected = core.estimate(list(case_frames(case))[f])

    proc = subprocess.Popen(
        [_executable("torque_estimator"), "--ros-args", "-p", f"urdf_path:={URDF}", "-p", "mode:=sot",
         "-p", "session:=WE", "-p", "payload_points:=[0.0, 0.0, -0.05]", "-p", "diagnostic_period_s:=0.0",
         "-p", "stale_timeout_s:=5.0"],
        env=os.environ.copy(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    rclpy.init()
    node = rclpy.create_node("test_torque_estimator_node")
    got, states, wrenches, efforts, diags = [], [], [], [], []
    try:
        qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
        node.create_subscription(JointTorques, "joint_torques", got.append, qos)
        node.create_subscription(JointState, "joint_torques/joint_states", states.append, qos)
        node.create_subscription(LinkWrenches, "estimator/wrenches", wrenches.append, qos)
        node.create_subscription(EffortSummary, "effort", efforts.append, qos)
        node.create_subscription(DiagnosticArray, "/diagnostics", diags.append, 10)
        pubs = [node.create_publisher(t, n, qos) for t, n in (
            (HumanState, "human_state"), (ImuFrame, "xsens/imu_frame"), (LinkWrenches, "shoes/wrenches"),
            (PaexoForces, "paexo/forces"))]
        # publish only once the node subscribes to all four topics: a message sent before its
        # topic is matched is lost (volatile), and a frame whose shoes were lost that way is
        # rightly rejected as not identifiable (both feet and the left hand unmeasured)
        deadline = time.monotonic() + 25.0
        while time.monotonic() < deadline and not all(p.get_subscription_count() for p in pubs):
            rclpy.spin_once(node, timeout_sec=0.1)
            assert proc.poll() is None, proc.stdout.read()
        assert all(p.get_subscription_count() for p in pubs), "torque_estimator never subscribed"

        def nan_error():
            return [s for d in diags for s in d.status if s.level == s.ERROR and "imu_acc" in s.message]

        sec = 100
        while time.monotonic() < deadline and not (got and efforts and wrenches and states and nan_error()):
            good = case_frame_to_msgs(hm, case, f, float(sec))
            bad = case_frame_to_msgs(hm, case, f, float(sec) + 0.5)
            acc = np.array(bad[1].linear_acceleration)
            acc[3 * 3 + 1] = float("nan")
            bad[1].linear_acceleration = acc.tolist()
            for pub, m in zip(pubs[::-1], good[::-1]):  # sensors first, then the state
                pub.publish(m)
            for pub, m in zip(pubs[::-1], bad[::-1]):
                pub.publish(m)
            for _ in range(5):
                rclpy.spin_once(node, timeout_sec=0.1)
            sec += 1
            assert proc.poll() is None, proc.stdout.read()
        assert got, "no JointTorques received"
        assert all(m.header.stamp.nanosec == 0 for m in got), "the NaN frame must not be published"
        m = got[0]
        assert list(m.joint_names) == list(hm.joint_names) and m.mode == "sot" and m.session == "WE"
        np.testing.assert_allclose(m.torque, expected.tau, atol=1e-9)
        np.testing.assert_allclose(m.variance, expected.tau_var, rtol=1e-9)
        assert np.sqrt(np.mean((np.array(m.torque) - case["tau_true"][f]) ** 2)) < 1e-3
        np.testing.assert_allclose(states[0].effort, expected.tau, atol=1e-9)
        names, W, _ = link_wrench_arrays_from_msg(wrenches[0])
        np.testing.assert_allclose(W[names.index("LeftHand")][:3], expected.ext_wrenches[expected.ext_wrench_links.index("LeftHand")][:3],
                                   atol=1e-9)
        assert efforts[0].whole_body == pytest.approx(expected.effort_whole_body, rel=1e-12)
        assert nan_error(), [s.message for d in diags for s in d.status]
        assert proc.poll() is None  # still running after the bad frame
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        stop_process(proc)
    assert proc.returncode in (0, -15), f"node exit code {proc.returncode}"
    # the closing line: the latency of publication against the stamps (here 100 s, 101 s, ...
    # after the epoch: the wall clock minus about 100 s) and the frames it covers
    import re
    out = proc.stdout.read()
    m = re.search(r"sensor -> torques at publication median ([0-9.]+) p99 [0-9.]+ max [0-9.]+ ms \((\d+) frames\)", out)
    assert m, out
    assert int(m.group(2)) >= len(got)  # (the last frames published may not have reached this test)
    assert time.time() - sec - 120 < float(m.group(1)) * 1e-3 < time.time() - 100, m.group(0)

"""torque_estimator's synchronization in-process (no spinning): stamp matching within the
tolerance, a group that stops arriving is removed (never reused stale) and flagged, a group not
received yet is waited for up to the start-up timeout."""
from __future__ import annotations

import numpy as np
import pytest

rclpy = pytest.importorskip("rclpy")

from exo_estimation.estimation.case_generator import generate_case  # noqa: E402
from test_estimation_exact import model  # noqa: E402

URDF = "exoSubject02"


@pytest.fixture()
def node():
    from exo_estimation.nodes.torque_estimator import TorqueEstimatorNode

    rclpy.init(args=["--ros-args", "-p", f"urdf_path:={URDF}", "-p", "mode:=task2", "-p", "session:=WE",
                     "-p", "stale_timeout_s:=0.0", "-p", "sync_tolerance_s:=0.002", "-p", "startup_timeout_s:=0.3",
                     "-p", "diagnostic_period_s:=0.0", "-p", "payload_point:=[0.0, 0.0, -0.05]"])
    n = TorqueEstimatorNode()
    n.out = []
    n.pub_tau.publish = n.out.append
    n.diag = []
    n.pub_diag.publish = n.diag.append
    yield n
    n.destroy_node()
    rclpy.try_shutdown()


def test_stale_group_removed_and_flagged(node):
    from exo_estimation.nodes.convert import case_frame_to_msgs as _messages

    hm = model("02")
    case = generate_case(hm, 2, payload_point=(0.0, 0.0, -0.05), left_hand_support=False)
    st, imu, shoes, px = _messages(hm, case, 0, 10.0)
    for name, m in (("imu", imu), ("shoes", shoes), ("exo", px)):
        node.on_group(name, m)
    node.on_state(st)
    assert len(node.out) == 1 and node.degraded == 0
    full = np.array(node.out[0].torque)
    assert np.sqrt(np.mean((full - case["tau_true"][0]) ** 2)) < 1e-3
    # next frame: IMU and exo at t = 11 s, the shoes stopped (last message at 10 s): not reused
    st2, imu2, _, px2 = _messages(hm, case, 1, 11.0)
    node.on_group("imu", imu2)
    node.on_group("exo", px2)
    node.on_state(st2)
    assert len(node.out) == 2 and node.degraded == 1
    node.publish_diagnostics()
    # (flags are reported once, then cleared)
    assert node.frames == 2 and node.dropped == 0
    # a message with a NaN is rejected with its field named, the node keeps going
    st3, imu3, shoes3, px3 = _messages(hm, case, 1, 12.0)
    imu3.imus[0].linear_acceleration.x = float("nan")
    for name, m in (("imu", imu3), ("shoes", shoes3), ("exo", px3)):
        node.on_group(name, m)
    node.on_state(st3)
    assert node.dropped == 1 and len(node.out) == 2
    assert "imu_acc" in node.diag[-1].status[0].message


def test_group_not_received_yet_is_waited_for_until_the_startup_timeout(node):
    """The exo group has never arrived (paexo_injection still starting): with stale_timeout 0 the
    frame would go without it at once; it waits up to startup_timeout_s, and is estimated with the
    exo forces when they come in time."""
    import time

    from exo_estimation.nodes.convert import case_frame_to_msgs as _messages

    hm = model("02")
    case = generate_case(hm, 3, payload_point=(0.0, 0.0, -0.05), left_hand_support=False)
    st, imu, shoes, px = _messages(hm, case, 0, 10.0)
    node.on_group("imu", imu)
    node.on_group("shoes", shoes)
    node.on_state(st)
    assert node.out == [] and len(node.pending) == 1  # waiting for the first exo message
    node.on_group("exo", px)
    assert len(node.out) == 1 and node.degraded == 0
    # once the group has been received, the stale rule (0 s here) applies again: no waiting
    st2, imu2, shoes2, _ = _messages(hm, case, 1, 11.0)
    node.on_group("imu", imu2)
    node.on_group("shoes", shoes2)
    node.on_state(st2)
    assert len(node.out) == 2 and node.degraded == 1
    # a fresh node whose exo group never comes: the frame goes without it after the start-up timeout
    from exo_estimation.estimation.frame_sync import StampBuffer
    node.groups["exo"] = StampBuffer()
    st3, imu3, shoes3, _ = _messages(hm, case, 2, 12.0)
    node.on_group("imu", imu3)
    node.on_group("shoes", shoes3)
    node.on_state(st3)
    assert len(node.out) == 2
    time.sleep(0.35)
    node.process()
    assert len(node.out) == 3 and node.degraded == 2

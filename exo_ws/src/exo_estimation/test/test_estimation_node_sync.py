"""torque_estimator's synchronization (estimation/estimator_core.py, no ROS, a fake clock): stamp
matching within the tolerance, a group that stops arriving is removed (never reused stale) and
flagged, a group not received yet is waited for up to the start-up timeout; the node itself
(declared parameters with ranges) in one in-process check."""
from __future__ import annotations

import numpy as np
import pytest

from exo_estimation.convert import case_frame_to_msgs as _messages
from exo_estimation.estimation.case_generator import generate_case
from exo_estimation.estimation.estimator_core import TorqueEstimatorCore, TorqueEstimatorParams
from exo_estimation.estimation.params import EstimatorParams
from test_estimation_exact import model

URDF = "exoSubject02"


def _core(**kw):
    p = TorqueEstimatorParams(urdf_path=URDF, mode="task2", session="WE", stale_timeout_s=0.0,
                              sync_tolerance_s=0.002, startup_timeout_s=0.3, payload_points=(0.0, 0.0, -0.05), **kw)
    return TorqueEstimatorCore(p, EstimatorParams(), model=model("02"))


def _run(core, now=0.0):
    return [(r, core.estimate(r)) for r in core.ready(now)]


def test_stale_group_removed_and_flagged():
    core, hm = _core(), model("02")
    case = generate_case(hm, 2, payload_point=(0.0, 0.0, -0.05), left_hand_support=False)
    st, imu, shoes, px = _messages(hm, case, 0, 10.0)
    for name, m in (("imu", imu), ("shoes", shoes), ("exo", px)):
        core.add_group(name, m)
    core.add_state(st)
    out = _run(core)
    assert len(out) == 1 and core.degraded == 0
    assert np.sqrt(np.mean((out[0][1].tau - case["tau_true"][0]) ** 2)) < 1e-3
    # next frame: IMU and exo at t = 11 s, the shoes stopped (last message at 10 s): not reused
    st2, imu2, _, px2 = _messages(hm, case, 1, 11.0)
    core.add_group("imu", imu2)
    core.add_group("exo", px2)
    core.add_state(st2)
    out = _run(core)
    assert len(out) == 1 and out[0][0].missing == ["shoes"] and core.degraded == 1
    assert core.frames == 2 and core.dropped == 0 and core.missing_counts == {"shoes": 1}
    # a message with a NaN is rejected with its field named, the core keeps going
    st3, imu3, shoes3, px3 = _messages(hm, case, 1, 12.0)
    acc = np.array(imu3.linear_acceleration)
    acc[0] = float("nan")
    imu3.linear_acceleration = acc.tolist()
    for name, m in (("imu", imu3), ("shoes", shoes3), ("exo", px3)):
        core.add_group(name, m)
    core.add_state(st3)
    out = _run(core)
    assert out[0][1] is None and core.dropped == 1 and core.last_field == "imu_acc"


def test_group_not_received_yet_is_waited_for_until_the_startup_timeout():
    """The exo group has never arrived (paexo_injection still starting): with stale_timeout 0 the
    frame would go without it at once; it waits up to startup_timeout_s, and is estimated with the
    exo forces when they come in time."""
    core, hm = _core(), model("02")
    case = generate_case(hm, 3, payload_point=(0.0, 0.0, -0.05), left_hand_support=False)
    st, imu, shoes, px = _messages(hm, case, 0, 10.0)
    core.add_group("imu", imu)
    core.add_group("shoes", shoes)
    core.add_state(st, now=100.0)
    assert _run(core, now=100.1) == [] and len(core.pending) == 1  # waiting for the first exo message
    core.add_group("exo", px)
    assert len(_run(core, now=100.2)) == 1 and core.degraded == 0
    # once the group has been received, the stale rule (0 s here) applies again: no waiting
    st2, imu2, shoes2, _ = _messages(hm, case, 1, 11.0)
    core.add_group("imu", imu2)
    core.add_group("shoes", shoes2)
    core.add_state(st2, now=101.0)
    out = _run(core, now=101.0)
    assert len(out) == 1 and core.degraded == 1
    # a fresh core whose exo group never comes: the frame goes without it after the start-up timeout
    core = _core()
    st3, imu3, shoes3, _ = _messages(hm, case, 2, 12.0)
    core.add_group("imu", imu3)
    core.add_group("shoes", shoes3)
    core.add_state(st3, now=200.0)
    assert _run(core, now=200.29) == []
    out = _run(core, now=200.31)
    assert len(out) == 1 and out[0][0].missing == ["exo"]


def test_pending_states_are_bounded():
    core, hm = _core(max_pending=3), model("02")
    case = generate_case(hm, 5, payload_point=(0.0, 0.0, -0.05), left_hand_support=False)
    for k in range(5):
        core.add_state(_messages(hm, case, k, 10.0 + k)[0])
    assert len(core.pending) == 3 and core.overflow == 2 and core.dropped == 2


def test_warm_up_makes_the_first_frame_as_fast_as_the_next(tmp_path):
    """After warm_up the first estimate takes no longer than a few times a later one (the kernels,
    caches and first-call costs are paid before the first sample). Timed on this thread's CPU
    clock: the first-call costs (compilation, imports, allocations) are CPU work, while a
    preemption by the other processes of a loaded machine is not (the wall clock failed this test
    twice in full runs on a saturated machine: 21 ms against a median of 3.7 ms)."""
    import time

    core, hm = _core(), model("02")
    assert core.warm_up() > 0
    case = generate_case(hm, 12, payload_point=(0.0, 0.0, -0.05), left_hand_support=False)
    times = []
    for k in range(12):
        st, imu, shoes, px = _messages(hm, case, k, 10.0 + k)
        for name, m in (("imu", imu), ("shoes", shoes), ("exo", px)):
            core.add_group(name, m)
        core.add_state(st)
        t0 = time.thread_time()
        assert _run(core)[0][1] is not None
        times.append(time.thread_time() - t0)
    assert times[0] < 5 * np.median(times[1:]) + 2e-3, times


def test_node_declares_the_schema_with_ranges():
    rclpy = pytest.importorskip("rclpy")
    from exo_runtime.parameters import ParameterError

    from exo_estimation.nodes.torque_estimator import TorqueEstimatorNode

    rclpy.init(args=["--ros-args", "-p", f"urdf_path:={URDF}", "-p", "session:=NE", "-p", "accelerometer_cov:=2",
                     "-p", "payload_masses:=[0.5]", "-p", "diagnostic_period_s:=0.0"])
    try:
        n = TorqueEstimatorNode()
        c = n.core
        assert c.session == "NE" and c.est_params.accelerometer_cov == 2.0  # an integer YAML value: coerced
        assert c.est_params.payloads[0].mass == 0.5
        d = n.describe_parameter("sync_tolerance_s")
        assert "[s]" in d.description and d.floating_point_range[0].to_value == 1.0
        n.destroy_node()
    finally:
        rclpy.try_shutdown()
    rclpy.init(args=["--ros-args", "-p", f"urdf_path:={URDF}", "-p", "mode:=magic"])
    try:
        with pytest.raises(ParameterError, match="mode"):
            TorqueEstimatorNode()
    finally:
        rclpy.try_shutdown()


def test_recorded_foot_contacts_choose_the_feet_in_contact():
    """ground_contacts estimated + foot_contacts_topic: the core waits for a contact-flag JointState
    (names <Foot>_Heel/_Toe as exo import-mvnx writes them) and the estimate uses the recorded feet,
    not a detection: only the left foot flagged -> only the left foot in contact."""
    from types import SimpleNamespace

    from exo_estimation import convert

    hm = model("02")
    p = TorqueEstimatorParams(urdf_path=URDF, mode="task2", session="NE", stale_timeout_s=0.0,
                              sync_tolerance_s=0.002, startup_timeout_s=0.3, foot_contacts_topic="xsens/foot_contacts")
    core = TorqueEstimatorCore(p, EstimatorParams(ground_contacts="estimated", unknown_wrench_links=()), model=hm)
    assert set(core.groups) == {"imu", "contacts"}
    case = generate_case(hm, 1, payload_point=(0.0, 0.0, -0.05), left_hand_support=False)
    st, imu, _, _ = _messages(hm, case, 0, 10.0)
    flags = SimpleNamespace(header=st.header, name=["LeftFoot_Heel", "LeftFoot_Toe", "RightFoot_Heel", "RightFoot_Toe"],
                            position=[1.0, 0.0, 0.0, 0.0])
    assert convert.feet_in_contact(flags) == ("LeftFoot",)
    core.add_group("imu", imu)
    core.add_state(st)
    assert _run(core) == []  # the contacts have not arrived: waited for
    core.add_group("contacts", flags)
    (r, est), = _run(core)
    assert est is not None, (core.last_error, core.last_field)
    assert tuple(est.feet_in_contact) == ("LeftFoot",) and est.contact_source == "estimated"

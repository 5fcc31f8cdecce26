"""Message conversions of the ingest nodes: array -> message -> (rclpy serialization) -> arrays."""
import numpy as np
import pytest
from rclpy.serialization import serialize_message

from exo_estimation.ingest import fake_mvn
from exo_estimation.ingest.imu_from_mvn import imu_frame_from_mvn
from exo_estimation.model.human_model import HumanModel
from exo_estimation.nodes import convert
from exo_estimation.model.resolve import project_urdf


@pytest.fixture(scope="module")
def frame():
    model = HumanModel.from_urdf(str(project_urdf("exoSubject06")))
    _, q, v, a = next(iter(fake_mvn.builtin_motion(model, 240.0, 0.1)))
    return fake_mvn.frame_from_model(model, q, v, a, sample_counter=4_000_000_000, time_code_ms=5)


def test_segment_kinematics_cdr_decoder_matches_the_message(frame):
    msg = convert.segment_kinematics_to_msg(frame, 1234.5678)
    ref = convert.segment_kinematics_from_msg(msg)
    fast = convert.segment_kinematics_from_cdr(serialize_message(msg))
    assert fast["names"] == frame.segment_names and fast["sample_counter"] == 4_000_000_000
    assert fast["t"] == pytest.approx(1234.5678, abs=1e-9)
    for k in ("position", "orientation_xyzw", "velocity", "angular_velocity", "acceleration", "angular_acceleration", "com"):
        assert np.array_equal(fast[k], ref[k]), k
    assert np.array_equal(fast["position"], frame.position) and np.array_equal(fast["velocity"], frame.velocity)
    frame_pose_only = fake_mvn.MvnFrame(**{**frame.__dict__, "velocity": None, "acceleration": None})
    fast = convert.segment_kinematics_from_cdr(serialize_message(convert.segment_kinematics_to_msg(frame_pose_only, 1.0)))
    assert fast["velocity"] is None and fast["acceleration"] is None and np.array_equal(fast["position"], frame.position)


def test_imu_frame_cdr_decoder_matches_the_arrays(frame):
    data = imu_frame_from_mvn(frame)
    t, back = convert.imu_frame_from_cdr(serialize_message(convert.imu_frame_to_msg(data, 7.25)))
    assert t == 7.25 and back.sensor_names == data.sensor_names and back.link_names == data.link_names
    for k in ("orientation_xyzw", "angular_velocity", "proper_acceleration"):
        assert np.array_equal(getattr(back, k), getattr(data, k)), k


def test_cdr_encoders_are_what_rclpy_deserializes(frame):
    from exo_msgs.msg import ImuFrame, SegmentKinematics
    from rclpy.serialization import deserialize_message

    raw = convert.segment_kinematics_to_cdr(frame, 99.5)
    ref = convert.segment_kinematics_from_msg(deserialize_message(raw, SegmentKinematics))
    assert ref["names"] == frame.segment_names and ref["t"] == 99.5 and ref["sample_counter"] == 4_000_000_000
    assert np.array_equal(ref["orientation_xyzw"], frame.orientation_xyzw)
    assert np.array_equal(ref["angular_acceleration"], frame.angular_acceleration)
    assert np.array_equal(ref["com"], frame.com_position)
    data = imu_frame_from_mvn(frame)
    raw = convert.imu_frame_to_cdr(data, 3.0)
    _, back = convert.imu_frame_from_msg(deserialize_message(raw, ImuFrame))
    assert np.array_equal(back.proper_acceleration, data.proper_acceleration)


def test_wrench_cdr_encoders_are_what_rclpy_deserializes():
    from exo_msgs.msg import LinkWrenches
    from geometry_msgs.msg import WrenchStamped
    from rclpy.serialization import deserialize_message

    w = {"LeftFoot": np.arange(6.0), "RightFoot": -np.arange(6.0)}
    msg = deserialize_message(convert.link_wrenches_to_cdr(w, "shoes", 2.5), LinkWrenches)
    assert msg.source == "shoes" and msg.header.stamp.sec == 2 and msg.header.stamp.nanosec == 500_000_000
    back = convert.link_wrenches_from_msg(msg)
    assert set(back) == set(w) and all(np.array_equal(back[k], w[k]) for k in w)
    assert msg.wrenches[0].frame == "link" and list(msg.wrenches[0].covariance) == [0.0] * 36
    raw = deserialize_message(convert.link_wrenches_to_cdr({("LeftFoot", "front"): np.ones(6)}, "shoe_sensors", 1.0,
                                                           frames={("LeftFoot", "front"): ("LeftFoot", "LeftFoot_front_ft")},
                                                           points={("LeftFoot", "front"): np.array([0.1, 0.0, -0.09])}),
                              LinkWrenches)
    assert raw.wrenches[0].link_name == "LeftFoot" and raw.wrenches[0].frame == "LeftFoot_front_ft"
    assert raw.wrenches[0].application_point.x == 0.1 and raw.wrenches[0].wrench.torque.z == 1.0
    ws = deserialize_message(convert.wrench_stamped_to_cdr(np.arange(6.0), "LeftFoot", 3.0), WrenchStamped)
    assert ws.header.frame_id == "LeftFoot" and ws.wrench.force.y == 1.0 and ws.wrench.torque.z == 5.0


def test_state_cdr_encoders_are_what_rclpy_deserializes():
    from exo_msgs.msg import HumanState
    from rclpy.serialization import deserialize_message
    from sensor_msgs.msg import JointState

    from exo_estimation.kinematics.state_tracker import HumanStateData

    rng = np.random.default_rng(2)
    n = 48
    names = [f"j{k}" for k in range(n)]
    st = HumanStateData(12.125, rng.normal(size=3), np.array([0.1, 0.2, 0.3, 0.9]), rng.normal(size=6),
                        rng.normal(size=6), rng.normal(size=n), rng.normal(size=n), rng.normal(size=n), 0.0083)
    back = convert.human_state_from_msg(deserialize_message(convert.human_state_to_cdr(st, names, "Pelvis", 12.125),
                                                            HumanState))
    assert back["t"] == 12.125 and back["base_link"] == "Pelvis" and list(back["joint_names"]) == names
    for k in ("base_position", "base_orientation_xyzw", "base_twist", "base_acceleration", "position", "velocity",
              "acceleration"):
        assert np.array_equal(back[k], getattr(st, k)), k
    assert back["filter_delay"] == 0.0083
    js = deserialize_message(convert.joint_state_to_cdr(names, st.position, st.velocity, 1.5), JointState)
    assert list(js.name) == names and np.array_equal(js.position, st.position) and list(js.effort) == []
    assert np.array_equal(js.velocity, st.velocity)

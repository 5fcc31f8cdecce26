"""The one message path (exo_estimation.convert): arrays -> message -> bytes -> arrays, with rclpy's
serializer and with rosbags' (an independent implementation of CDR), and messages of the former
nested definitions (as older bags hold them) read through the same functions."""
import numpy as np
import pytest
from rclpy.serialization import deserialize_message, serialize_message
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from exo_estimation import convert
from exo_estimation.errors import MeasurementError
from exo_estimation.ingest import fake_mvn
from exo_estimation.ingest.imu_from_mvn import imu_frame_from_mvn
from exo_estimation.kinematics.state_tracker import HumanStateData
from exo_estimation.model.human_model import HumanModel
from exo_estimation.model.resolve import project_urdf


@pytest.fixture(scope="module")
def frame():
    model = HumanModel.from_urdf(str(project_urdf("exoSubject06")))
    _, q, v, a = next(iter(fake_mvn.builtin_motion(model, 240.0, 0.1)))
    return fake_mvn.frame_from_model(model, q, v, a, sample_counter=4_000_000_000, time_code_ms=5)


@pytest.fixture(scope="module")
def rosbags_store():
    """rosbags' Jazzy typestore with the installed exo_msgs definitions (the .msg texts)."""
    from exo_estimation.model.resolve import package_share

    store = get_typestore(Stores.ROS2_JAZZY)
    for p in sorted((package_share("exo_msgs") / "msg").glob("*.msg")):
        store.register(get_types_from_msg(p.read_text(), f"exo_msgs/msg/{p.stem}"))
    return store


def _both(msg, msgtype: str, store):
    """The message read back by rclpy and by rosbags from rclpy's bytes."""
    raw = serialize_message(msg)
    return deserialize_message(raw, type(msg)), store.deserialize_cdr(raw, msgtype)


def test_segment_kinematics_round_trip(frame, rosbags_store):
    msg = convert.segment_kinematics_to_msg(frame, 1234.5678)
    for back in _both(msg, "exo_msgs/msg/SegmentKinematics", rosbags_store):
        seg = convert.segment_kinematics_from_msg(back)
        assert seg["names"] == frame.segment_names and seg["sample_counter"] == 4_000_000_000
        assert seg["t"] == pytest.approx(1234.5678, abs=1e-9)
        for key, ref in (("position", frame.position), ("orientation_xyzw", frame.orientation_xyzw),
                         ("velocity", frame.velocity), ("angular_velocity", frame.angular_velocity),
                         ("acceleration", frame.acceleration), ("angular_acceleration", frame.angular_acceleration),
                         ("com", frame.com_position)):
            assert np.array_equal(seg[key], ref), key
    pose_only = fake_mvn.MvnFrame(**{**frame.__dict__, "velocity": None, "acceleration": None})
    seg = convert.segment_kinematics_from_msg(deserialize_message(
        serialize_message(convert.segment_kinematics_to_msg(pose_only, 1.0)), type(msg)))
    assert seg["velocity"] is None and seg["acceleration"] is None and np.array_equal(seg["position"], frame.position)


def test_imu_frame_round_trip(frame, rosbags_store):
    data = imu_frame_from_mvn(frame)
    msg = convert.imu_frame_to_msg(data, 7.25)
    for back in _both(msg, "exo_msgs/msg/ImuFrame", rosbags_store):
        t, d = convert.imu_frame_from_msg(back)
        assert t == 7.25 and d.sensor_names == data.sensor_names and d.link_names == data.link_names
        for k in ("orientation_xyzw", "angular_velocity", "proper_acceleration"):
            assert np.array_equal(getattr(d, k), getattr(data, k)), k
        links, acc = convert.imu_links_and_accelerations(back)
        assert links == data.link_names and np.array_equal(acc, data.proper_acceleration)


def test_inconsistent_lengths_are_named(frame):
    msg = convert.imu_frame_to_msg(imu_frame_from_mvn(frame), 1.0)
    msg.linear_acceleration = convert.f64(np.zeros(3 * (len(msg.sensor_names) - 1)))
    with pytest.raises(MeasurementError, match="linear_acceleration"):
        convert.imu_frame_from_msg(msg)


def test_wrenches_round_trip(rosbags_store):
    from exo_msgs.msg import LinkWrenches

    w = {"LeftFoot": np.arange(6.0), "RightFoot": -np.arange(6.0)}
    C = np.stack([np.eye(6), 2 * np.eye(6)])
    msg = convert.link_wrenches_to_msg(w, "shoes", 2.5, covariances=C, application_points=[[0.1, 0, 0], [0, 0.2, 0]])
    for back in _both(msg, "exo_msgs/msg/LinkWrenches", rosbags_store):
        assert back.source == "shoes" and back.header.stamp.sec == 2 and back.header.stamp.nanosec == 500_000_000
        names, W, frames = convert.link_wrench_arrays_from_msg(back)
        assert names == ("LeftFoot", "RightFoot") and frames == ("link", "link")
        assert np.array_equal(W, np.stack(list(w.values())))
        assert np.array_equal(convert.link_wrench_covariances_from_msg(back), C)
    plain = deserialize_message(serialize_message(convert.link_wrenches_to_msg(w, "shoes", 1.0)), LinkWrenches)
    assert convert.link_wrench_covariances_from_msg(plain) is None
    ws = convert.wrench_stamped_to_msg(np.arange(6.0), "LeftFoot", 3.0)
    assert ws.header.frame_id == "LeftFoot" and ws.wrench.force.y == 1.0 and ws.wrench.torque.z == 5.0


def test_state_round_trip(rosbags_store):
    rng = np.random.default_rng(2)
    n = 48
    names = [f"j{k}" for k in range(n)]
    st = HumanStateData(12.125, rng.normal(size=3), np.array([0.1, 0.2, 0.3, 0.9]), rng.normal(size=6),
                        rng.normal(size=6), rng.normal(size=n), rng.normal(size=n), rng.normal(size=n), 0.0083)
    msg = convert.human_state_to_msg(st, names, "Pelvis", 12.125)
    for back in _both(msg, "exo_msgs/msg/HumanState", rosbags_store):
        b = convert.human_state_from_msg(back)
        assert b["t"] == 12.125 and b["base_link"] == "Pelvis" and list(b["joint_names"]) == names
        for k in ("base_position", "base_orientation_xyzw", "base_twist", "base_acceleration", "position", "velocity",
                  "acceleration"):
            assert np.array_equal(b[k], getattr(st, k)), k
        assert b["filter_delay"] == 0.0083
    js = deserialize_message(serialize_message(convert.joint_state_to_msg(names, st.position, st.velocity, 1.5)),
                             type(convert.joint_state_to_msg(names, st.position, st.velocity, 1.5)))
    assert list(js.name) == names and np.array_equal(js.position, st.position) and list(js.effort) == []


def test_messages_of_the_former_nested_definitions_still_read(frame):
    """A bag recorded before the flat messages holds nested ImuFrame / SegmentKinematics /
    LinkWrenches: decoded by rosbags with those definitions, they read through convert."""
    store = get_typestore(Stores.ROS2_JAZZY)
    from exo_estimation.former_messages import FORMER_DEFINITIONS

    for name, text in FORMER_DEFINITIONS.items():
        store.register(get_types_from_msg(text, name))
    T = store.types
    header = T["std_msgs/msg/Header"](stamp=T["builtin_interfaces/msg/Time"](sec=5, nanosec=250_000_000), frame_id="")
    V3 = T["geometry_msgs/msg/Vector3"]
    data = imu_frame_from_mvn(frame)
    cov = np.zeros(9)
    imus = [T["sensor_msgs/msg/Imu"](header=header, orientation=T["geometry_msgs/msg/Quaternion"](*q),
                                     orientation_covariance=cov, angular_velocity=V3(*w), angular_velocity_covariance=cov,
                                     linear_acceleration=V3(*a), linear_acceleration_covariance=cov)
            for q, w, a in zip(data.orientation_xyzw, data.angular_velocity, data.proper_acceleration)]
    old_imu = T["exo_msgs/msg/ImuFrame"](header=header, sample_counter=7, sensor_names=list(data.sensor_names),
                                        link_names=list(data.link_names), imus=imus)
    back = store.deserialize_cdr(store.serialize_cdr(old_imu, "exo_msgs/msg/ImuFrame"), "exo_msgs/msg/ImuFrame")
    t, d = convert.imu_frame_from_msg(back)
    assert t == 5.25 and d.sample_counter == 7
    assert np.array_equal(d.proper_acceleration, data.proper_acceleration)
    assert np.array_equal(d.orientation_xyzw, data.orientation_xyzw)
    P = T["geometry_msgs/msg/Point"]
    poses = [T["geometry_msgs/msg/Pose"](position=P(*p), orientation=T["geometry_msgs/msg/Quaternion"](*q))
             for p, q in zip(frame.position, frame.orientation_xyzw)]
    twists = [T["geometry_msgs/msg/Twist"](linear=V3(*v), angular=V3(*w)) for v, w in zip(frame.velocity, frame.angular_velocity)]
    accs = [T["geometry_msgs/msg/Accel"](linear=V3(*v), angular=V3(*w))
            for v, w in zip(frame.acceleration, frame.angular_acceleration)]
    old_seg = T["exo_msgs/msg/SegmentKinematics"](header=header, sample_counter=7, segment_names=list(frame.segment_names),
                                                 poses=poses, twists=twists, accelerations=accs, center_of_mass=P(0, 0, 1))
    seg = convert.segment_kinematics_from_msg(store.deserialize_cdr(
        store.serialize_cdr(old_seg, "exo_msgs/msg/SegmentKinematics"), "exo_msgs/msg/SegmentKinematics"))
    assert np.array_equal(seg["position"], frame.position) and np.array_equal(seg["angular_acceleration"],
                                                                               frame.angular_acceleration)
    W = T["geometry_msgs/msg/Wrench"]
    lw = [T["exo_msgs/msg/LinkWrench"](link_name=n, frame="world", application_point=P(0, 0, 0),
                                       wrench=W(force=V3(1.0 * k, 2, 3), torque=V3(4, 5, 6)), covariance=np.zeros(36))
          for k, n in enumerate(("LeftFoot", "RightFoot"))]
    old_w = T["exo_msgs/msg/LinkWrenches"](header=header, source="shoes", wrenches=lw)
    back = store.deserialize_cdr(store.serialize_cdr(old_w, "exo_msgs/msg/LinkWrenches"), "exo_msgs/msg/LinkWrenches")
    names, Wa, frames = convert.link_wrench_arrays_from_msg(back)
    assert names == ("LeftFoot", "RightFoot") and frames == ("world", "world")
    assert np.array_equal(Wa, [[0, 2, 3, 4, 5, 6], [1, 2, 3, 4, 5, 6]])
    assert convert.exo_fields(back.wrenches)["exo_links"] == ("LeftFoot", "RightFoot")  # PaexoForces.wrenches list

    old_st = T["exo_msgs/msg/HumanState"](
        header=header, base_link="Pelvis", base_pose=poses[0], base_twist=twists[0], base_acceleration=accs[0],
        joint_names=["a", "b"], position=np.array([0.1, 0.2]), velocity=np.zeros(2), acceleration=np.ones(2),
        filter_delay=0.0)
    st = convert.human_state_from_msg(store.deserialize_cdr(
        store.serialize_cdr(old_st, "exo_msgs/msg/HumanState"), "exo_msgs/msg/HumanState"))
    assert np.array_equal(st["base_position"], frame.position[0])
    assert np.array_equal(st["base_twist"], np.r_[frame.velocity[0], frame.angular_velocity[0]])
    assert np.array_equal(st["position"], [0.1, 0.2])

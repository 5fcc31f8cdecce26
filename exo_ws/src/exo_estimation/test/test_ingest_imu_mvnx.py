"""IMU frame from MVN (sign of gravity), stamps, MVNX write/read round trip."""
import os

import numpy as np
import pinocchio as pin
import pytest

from exo_estimation.errors import MeasurementError, ParseError
from exo_estimation.ingest import fake_mvn
from exo_estimation.ingest.imu_from_mvn import StampMapper, imu_frame_from_mvn, proper_acceleration
from exo_estimation.ingest.mvnx import read_mvnx, write_mvnx
from exo_estimation.model.human_model import HumanModel
from exo_estimation.model.resolve import project_urdf

URDF = str(project_urdf("exoSubject03"))


@pytest.fixture(scope="module")
def model():
    return HumanModel.from_urdf(URDF)


@pytest.fixture(scope="module")
def frames(model):
    return list(fake_mvn.model_frames(model, fake_mvn.builtin_motion(model, 60.0, 0.5)))


def test_proper_acceleration_reads_plus_g_up_at_rest():
    ident = np.array([[0.0, 0.0, 0.0, 1.0]])
    assert np.allclose(proper_acceleration(ident, np.zeros((1, 3))), [[0, 0, 9.81]])
    # sensor rolled 90 deg about x: its +y axis points up -> +9.81 on y
    q = pin.Quaternion(pin.rpy.rpyToMatrix(np.pi / 2, 0, 0)).coeffs()[None]
    assert np.allclose(proper_acceleration(q, np.zeros((1, 3))), [[0, 9.81, 0]], atol=1e-12)
    # free fall (a_free = g) reads 0
    assert np.allclose(proper_acceleration(q, [[0, 0, -9.81]]), 0, atol=1e-12)


def test_imu_frame_matches_the_model_sensor_truth(model, frames):
    f = frames[7]
    imu = imu_frame_from_mvn(f)
    assert imu.sensor_names == tuple(i.name for i in model.imus)  # MVNX sensor order = URDF order
    # truth: the accelerometer computed from the model directly in fake_mvn (sensor frame R^T (a - g))
    assert np.allclose(imu.proper_acceleration, f.tracker_acceleration, atol=1e-12)
    # the gyro from the segment angular velocities equals the sensor-frame gyro (rigid mounting)
    seg = imu_frame_from_mvn(f, gyro_source="segment")
    assert np.allclose(seg.angular_velocity, f.tracker_angular_velocity, atol=1e-12)
    f44 = fake_mvn.MvnFrame(**{**f.__dict__, "tracker_angular_velocity": None, "angular_velocity": None})
    with pytest.raises(MeasurementError, match="angular_velocity"):
        imu_frame_from_mvn(f44)


def test_stamps_follow_the_sample_counter_through_the_wrap():
    sm = StampMapper(240.0)
    assert sm.stamp(0xFFFFFFFE, 0, 100.0) == 100.0
    # received late (a backlog): the stamps still follow the counter
    assert sm.stamp(0xFFFFFFFF, 0, 100.5) == pytest.approx(100.0 + 1 / 240)
    assert sm.stamp(3, 0, 101.0) == pytest.approx(100.0 + 5 / 240)
    assert sm.stamp(1, 0, 200.0) == 200.0  # backwards: re-latched on the receive time
    tc = StampMapper(240.0, mode="time_code")
    tc.stamp(0, 1000, 10.0)
    assert tc.stamp(1, 1250, 12.0) == pytest.approx(10.25)


def _drifting_stream(rate, ppm, seconds, rng):
    """(send times on the receiver's clock, device times, receive times) of a stream whose device
    clock runs `ppm` off: delays 0.2 ms + exponential 0.5 ms, and a 3 s backlog of +40 ms a minute."""
    n = int(seconds * rate)
    send = np.arange(n) / rate * (1.0 + ppm * 1e-6) + 1000.0  # the device's ticks on the PC's clock
    delay = 2e-4 + rng.exponential(5e-4, n)
    delay[(send % 60.0) < 3.0] += 0.04
    return send, np.arange(n), send + delay


@pytest.mark.parametrize("ppm", [-100.0, 100.0])
def test_stamps_follow_a_drifting_device_clock(ppm):
    """An hour of 60 Hz suit samples from a device clock `ppm` off the PC's: each stamp stays
    within 1.5 ms of the sample's true send time (anchored at the first sample, they would end
    360 ms off at 100 ppm, 72 times the estimator's 5 ms sync tolerance)."""
    send, counter, recv = _drifting_stream(60.0, ppm, 3600.0, np.random.default_rng(1))
    sm = StampMapper(60.0)
    stamps = np.array([sm.stamp(int(c) & 0xFFFFFFFF, 0, float(r)) for c, r in zip(counter, recv)])
    err = stamps - send
    assert np.max(np.abs(err[600:])) < 1.5e-3, np.max(np.abs(err[600:]))
    assert np.all(np.diff(stamps) > 0)  # never out of order


def test_mvnx_round_trip(tmp_path, frames):
    path = os.fspath(tmp_path / "take.mvnx")
    write_mvnx(path, frames, 60.0)
    info, back = read_mvnx(path)
    assert info.frame_rate == 60.0 and len(info.segment_labels) == 23 and len(info.sensor_labels) == 17
    assert len(back) == len(frames)  # the identity calibration frame is skipped
    for a, b in zip(frames, back):
        assert a.sample_counter == b.sample_counter and a.time_code_ms == b.time_code_ms
        for name in ("position", "orientation_xyzw", "velocity", "acceleration", "angular_velocity",
                     "angular_acceleration", "tracker_orientation_xyzw", "tracker_free_acceleration",
                     "tracker_magnetic_field", "tracker_acceleration", "tracker_angular_velocity", "com_position"):
            assert np.allclose(getattr(a, name), getattr(b, name), atol=1e-8), name
    imu = imu_frame_from_mvn(back[3])
    assert np.allclose(imu.proper_acceleration, frames[3].tracker_acceleration, atol=1e-7)


def test_mvnx_bad_vector_length_names_the_element(tmp_path, frames):
    path = os.fspath(tmp_path / "bad.mvnx")
    write_mvnx(path, frames[:2], 60.0)
    text = open(path, encoding="utf-8").read()
    i = text.index("<velocity>", text.index('type="normal"'))
    j = text.index(" ", i + len("<velocity>") + 1)
    open(path, "w", encoding="utf-8").write(text[:i + len("<velocity>")] + text[j + 1:])
    with pytest.raises(ParseError, match=r"<velocity> has 68 values, expected 69"):
        read_mvnx(path)
    open(path, "w", encoding="utf-8").write("<mvnx><subject>")
    with pytest.raises(ParseError):
        read_mvnx(path)


def test_imu_frame_from_sensor_frame_accelerations_when_there_is_no_free_acceleration(frames):
    """MVNX v3 exports carry the sensor-frame specific force only: it is the proper acceleration."""
    f = frames[4]
    v3 = fake_mvn.MvnFrame(**{**f.__dict__, "tracker_free_acceleration": None})
    imu = imu_frame_from_mvn(v3)
    assert np.allclose(imu.proper_acceleration, imu_frame_from_mvn(f).proper_acceleration, atol=1e-12)
    none = fake_mvn.MvnFrame(**{**v3.__dict__, "tracker_acceleration": None})
    with pytest.raises(MeasurementError, match="sensorFreeAcceleration / sensorAcceleration"):
        imu_frame_from_mvn(none)


@pytest.mark.parametrize("version", ["3", "4"])
def test_mvnx_header_points_joints_calibration_contacts_and_joint_angles_round_trip(tmp_path, frames, version):
    from exo_estimation.ingest.mvnx import CalibrationPose, MvnxJoint
    from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES
    rng = np.random.default_rng(5)
    points = {s: {"j" + s: rng.normal(size=3), "pTip": rng.normal(size=3)} for s in SEGMENT_NAMES}
    joints = [MvnxJoint("jA", "Pelvis", "jL5", "L5", "jL5"), MvnxJoint("jB", "L5", "jL3", "L3", "jL3")]
    q = rng.normal(size=(23, 4))
    cal = [CalibrationPose("npose", q / np.linalg.norm(q, axis=1)[:, None], rng.normal(size=(23, 3))),
           CalibrationPose("tpose", np.tile([0, 0, 0, 1.0], (23, 1)), rng.normal(size=(23, 3)))]
    contacts = ("LeftFoot_Heel", "LeftFoot_Toe", "RightFoot_Heel", "RightFoot_Toe")
    fr = [fake_mvn.MvnFrame(**{**f.__dict__, "joint_angle_deg": rng.normal(size=(2, 3)),
                               "foot_contacts": np.array([1.0, 0, 1, 1])}) for f in frames[:3]]
    path = os.fspath(tmp_path / "take.mvnx")
    write_mvnx(path, fr, 240.0, segment_points=points, joints=joints, calibration=cal,
               foot_contact_labels=contacts, version=version)
    text = open(path, encoding="utf-8").read()
    assert ("<pos_s>" in text) == (version == "3") and ('index="-3"' in text) == (version == "3")
    info, back = read_mvnx(path)
    assert info.version == version and info.joints == tuple(joints) and info.foot_contact_labels == contacts
    assert list(info.calibration) == ["npose", "tpose"]
    assert np.allclose(info.calibration["npose"].orientation_xyzw, cal[0].orientation_xyzw, atol=1e-8)
    assert np.allclose(info.calibration["tpose"].position, cal[1].position, atol=1e-8)
    assert all(np.allclose(info.segment_points[s][k], points[s][k], atol=1e-8) for s in SEGMENT_NAMES for k in points[s])
    assert info.start_time_ms == frames[0].time_code_ms and info.start_epoch_ms == 0
    for a, b in zip(fr, back):
        assert np.allclose(a.joint_angle_deg, b.joint_angle_deg, atol=1e-7) and list(b.foot_contacts) == [1, 0, 1, 1]

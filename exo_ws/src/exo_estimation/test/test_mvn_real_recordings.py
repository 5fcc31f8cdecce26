"""Real Xsens recordings of the optional data (every `realdata/xsens/**.mvnx`, whatever a user
drops there): Xsens' own joint angles, IMU frames, calibration, subject model and the IK
against them, and the real MXTP header capture. Nothing here names or tunes to one file: each
check is a rule every real MVN export must pass. Skipped when the optional data is absent."""
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from exo_estimation import optional_data
from exo_estimation.ingest.imu_from_mvn import imu_frame_from_mvn, rotation_matrices
from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES
from exo_estimation.ingest.mvnx import read_mvnx

pytestmark = pytest.mark.realdata


def _recordings() -> list[Path]:
    root = optional_data.realdata_dir()
    return sorted((root / "xsens").glob("**/*.mvnx")) if root else []


REC = _recordings()
FILES = pytest.mark.parametrize("path", REC or [None], ids=[p.name for p in REC] or ["absent"])
#: flexion agreement with Xsens' jointAngle required of the IK (deg RMS)
FLEXION_LIMIT = {"jRightKnee": 2.0, "jLeftKnee": 2.0, "jRightHip": 3.0, "jLeftHip": 3.0,
                 "jRightElbow": 5.0, "jLeftElbow": 5.0}


@pytest.fixture(scope="module")
def loaded():
    cache = {}

    def get(path):
        if path is None:
            pytest.skip("no real MVNX file")
        if path not in cache:
            cache[path] = read_mvnx(str(path))
        return cache[path]
    return get


@pytest.fixture(scope="module")
def fitted(loaded):
    """The subject model, the default calibration and the IK results of every frame of a file."""
    from exo_estimation.kinematics.calibration import calibration_from_mvnx, default_calibration_source
    from exo_estimation.kinematics.ik import SegmentIK
    from exo_estimation.model.human_model import HumanModel
    from exo_estimation.model.mvn_subject import geometry_from_mvnx, subject_urdf
    cache = {}

    def get(path):
        if path not in cache:
            info, frames = loaded(path)
            model = HumanModel.from_urdf_string(subject_urdf(geometry_from_mvnx(info)))
            cal = calibration_from_mvnx(model, info, default_calibration_source(info))
            ik = SegmentIK(model, segment_R_link=cal.segment_R_link)
            results = [ik.solve(f.position[0], f.orientation_xyzw, positions=f.position) for f in frames]
            cache[path] = (info, frames, model, cal, ik, results)
        return cache[path]
    return get


def _links(model, q):
    d = model.create_data()
    pin.framesForwardKinematics(model.model, d, q)
    return d, np.array([d.oMf[model.link_frame_id(s)].rotation for s in SEGMENT_NAMES])


@FILES
def test_xsens_joint_angles_are_reproduced_from_the_segment_orientations(path, loaded):
    from exo_estimation.kinematics.mvn_joint_angles import MvnJointAngles
    info, frames = loaded(path)
    if not info.joints or frames[0].joint_angle_deg is None:
        pytest.skip(f"{path.name} has no jointAngle")
    ja = MvnJointAngles.from_mvnx(info)
    err = np.array([ja.angles_deg(rotation_matrices(f.orientation_xyzw)) - f.joint_angle_deg for f in frames])
    assert np.abs((err + 180) % 360 - 180).max() < 0.01  # the file's 6-decimal rounding


@FILES
def test_every_frame_gives_an_imu_frame_reading_gravity(path, loaded):
    """Also the exports without free accelerations (their sensor-frame acceleration is used)."""
    info, frames = loaded(path)
    imus = [imu_frame_from_mvn(f) for f in frames]
    assert all(len(i.sensor_names) == len(info.sensor_labels) for i in imus)
    norms = np.linalg.norm(np.array([i.proper_acceleration for i in imus]), axis=2)
    assert 8.3 < np.median(norms) < 11.3
    if frames[0].tracker_free_acceleration is not None and frames[0].tracker_acceleration is not None:
        # both forms present: the same proper acceleration
        f = frames[len(frames) // 2]
        R = rotation_matrices(f.tracker_orientation_xyzw)
        assert np.allclose(np.einsum("nji,nj->ni", R, f.tracker_free_acceleration - [0, 0, -9.81]),
                           f.tracker_acceleration, atol=0.3)


@FILES
def test_calibrations_from_every_calibration_frame_agree_and_make_the_segments_point_at_their_children(path, fitted):
    from exo_estimation.kinematics.calibration import CALIBRATION_SOURCES, PoseCalibrator, calibration_from_mvnx
    info, frames, model, cal, ik, results = fitted(path)
    sources = [s for s in info.calibration if s in CALIBRATION_SOURCES]
    if not sources:
        pytest.skip(f"{path.name} has no calibration frame")
    cals = [calibration_from_mvnx(model, info, s) for s in sources]
    for c in cals[1:]:
        assert max(c.difference_deg(cals[0]).values()) < 3.0
    pc = PoseCalibrator(model)
    idx = {s: k for k, s in enumerate(SEGMENT_NAMES)}
    worst = 0.0
    for c in cals:
        for f in frames:
            R = rotation_matrices(f.orientation_xyzw)
            for s, children in pc.children.items():
                for k, ch in enumerate(children):
                    a = R[idx[s]] @ c.segment_R_link[s] @ pc._R0[s] @ pc.offsets[s][k]
                    b = f.position[idx[ch]] - f.position[idx[s]]
                    worst = max(worst, np.degrees(np.arccos(np.clip(a @ b / np.linalg.norm(a) / np.linalg.norm(b), -1, 1))))
    assert worst < 2.0


@FILES
def test_the_subject_model_reproduces_the_recorded_segment_positions(path, fitted):
    """The IK fits orientations only; the model built from the file's points puts the segment
    origins where MVN put them (within the clavicle's residual)."""
    info, frames, model, cal, ik, results = fitted(path)
    assert model.n_joints == 48
    err = []
    for f, r in zip(frames, results):
        d, _ = _links(model, r.q)
        P = np.array([d.oMf[model.link_frame_id(s)].translation for s in SEGMENT_NAMES])
        err.append(np.linalg.norm(P - f.position, axis=1))
    err = np.array(err)
    assert np.sqrt(np.mean(err ** 2)) < 0.02 and err.max() < 0.04


@FILES
def test_the_ik_converges_within_the_limits_to_its_optimum_and_flags_nothing(path, fitted):
    info, frames, model, cal, ik, results = fitted(path)
    assert all(r.converged for r in results)
    lo, hi = model.joint_lower_limits(), model.joint_upper_limits()
    assert all(np.all(r.q[7:] >= lo - 1e-12) and np.all(r.q[7:] <= hi + 1e-12) for r in results)
    assert max(np.degrees(r.direction_error_rad).max() for r in results) < 15.0
    assert max(np.degrees(r.weighted_segment_residual_rad).max() for r in results) < 45.0
    # a 200-iteration solve of the same objective is not better by more than 0.1 deg RMS
    for f, r in list(zip(frames, results))[:: max(1, len(frames) // 20)]:
        saved = ik._q_prev
        r200 = ik.solve(f.position[0], f.orientation_xyzw, q_init=r.q, max_iter=200, tol=0.0)
        ik._q_prev = saved
        assert np.degrees(r.residual_rad - r200.residual_rad) < 0.1


@FILES
def test_flexion_agrees_with_xsens_joint_angles(path, fitted):
    from exo_estimation.kinematics.mvn_joint_angles import FlexionAgreement, MvnJointAngles
    info, frames, model, cal, ik, results = fitted(path)
    if not info.joints or frames[0].joint_angle_deg is None:
        pytest.skip(f"{path.name} has no jointAngle")
    agree = FlexionAgreement(MvnJointAngles.from_mvnx(info), tuple(FLEXION_LIMIT))
    R_inv = np.array([np.asarray(cal.segment_R_link[s]).T for s in SEGMENT_NAMES])
    for f, r in zip(frames, results):
        agree.add(_links(model, r.q)[1] @ R_inv, f.joint_angle_deg)
    summary = agree.summary()
    assert set(summary) == set(FLEXION_LIMIT)
    for joint, (rms, *_rest) in summary.items():
        assert rms <= FLEXION_LIMIT[joint], (joint, rms)


def test_the_real_mxtp02_header_capture():
    """The 24-byte header of a real MXTP02 datagram (the payload was not published): the parser
    reads its fields and reports the missing payload; its payload size / item count is the
    32-byte item of the quaternion pose message, whose positions are metres (mvn-stream.md)."""
    from exo_estimation.ingest import mvn_stream as mx
    root = optional_data.realdata_dir()
    files = sorted((root / "xsens").glob("**/mxtp02*.bin")) if root else []
    if not files:
        pytest.skip("no real MXTP header capture")
    data = files[0].read_bytes()
    fields = mx.HEADER.unpack(data[:24])
    assert fields[0] == b"MXTP02" and fields[1] == 1007 and fields[2] == 0x80 and fields[3] == 63
    assert fields[4] == 4195 and fields[6:9] == (23, 0, 40) and fields[10] == 2016
    assert fields[10] / fields[3] == 32 == mx.ITEM_SIZES["02"][0]
    assert 1007 / 4.195 == pytest.approx(240.0, rel=0.01)  # the sample counter of a 240 Hz stream
    with pytest.raises(mx.TruncatedDatagram, match="payload_size 2016 but only 0 bytes"):
        mx.parse_datagram(data)

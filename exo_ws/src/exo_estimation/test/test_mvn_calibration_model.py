"""Xsens' ZXY joint angles, the segment-to-link calibration and the subject model from MVN points,
against the model's own forward kinematics (truth by construction), round trips and scipy."""
import numpy as np
import pinocchio as pin
import pytest
from scipy.spatial.transform import Rotation

from exo_estimation.errors import MeasurementError, ModelError
from exo_estimation.ingest import mvn_stream as mx
from exo_estimation.ingest.imu_from_mvn import rotation_matrices
from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES
from exo_estimation.kinematics.calibration import (PoseCalibrator, SegmentCalibration, average_frames,
                                                   calibration_from_mvnx, default_calibration_source)
from exo_estimation.kinematics.mvn_joint_angles import MvnJointAngles, joint_signs, zxy_angles
from exo_estimation.model import anthropometric as A
from exo_estimation.model.human_model import HumanModel
from exo_estimation.model.mvn_subject import (JOINT_CHILD, JOINT_POINTS, SegmentGeometry, body_spec,
                                              geometry_from_scale, subject_urdf)
from exo_estimation.model.resolve import project_urdf

IDX = {s: k for k, s in enumerate(SEGMENT_NAMES)}


@pytest.fixture(scope="module")
def model():
    return HumanModel.from_urdf(str(project_urdf("exoSubject03")))


def _poses(model, q):
    """(positions (23, 3), link rotations (23, 3, 3)) of the 23 segment links at q."""
    d = model.create_data()
    pin.framesForwardKinematics(model.model, d, q)
    P = np.array([d.oMf[model.link_frame_id(s)].translation for s in SEGMENT_NAMES])
    R = np.array([d.oMf[model.link_frame_id(s)].rotation for s in SEGMENT_NAMES])
    return P, R


def _q(model, base_yaw=0.0, joints=None):
    q = pin.neutral(model.model)
    q[:3] = [0.3, -0.2, 0.95]
    q[3:7] = pin.Quaternion(pin.rpy.rpyToMatrix(0, 0, base_yaw)).coeffs()
    for name, v in (joints or {}).items():
        q[7 + model.joint_indices([name])[0]] = v
    return q


def _quats(R):
    return np.array([Rotation.from_matrix(r).as_quat() for r in R])  # x, y, z, w


# ------------------------------------------------------------------ Xsens' joint angles
def test_zxy_angles_invert_the_intrinsic_zxy_product():
    rng = np.random.default_rng(0)
    abc = rng.uniform([-1.4, -3, -3], [1.4, 3, 3], size=(50, 3))  # (b about x, c about y, a about z)
    R = Rotation.from_euler("ZXY", abc[:, [2, 0, 1]]).as_matrix()
    assert np.allclose(zxy_angles(R), abc, atol=1e-12)


def test_joint_sign_table():
    assert list(joint_signs("jRightElbow")) == [-1, 1, 1] and list(joint_signs("jLeftElbow")) == [1, -1, 1]
    assert list(joint_signs("jRightKnee")) == [-1, 1, -1] and list(joint_signs("jL5S1")) == [1, 1, -1]
    assert list(joint_signs("jLeftBallFoot")) == [1, -1, -1] and list(joint_signs("jRightHip")) == [-1, 1, 1]


def test_knee_flexion_is_positive_for_a_bent_knee_and_matches_the_model_angle(model):
    """Xsens' convention (positive flexion) on a model whose knee is bent by 40 deg."""
    q = _q(model, 0.3, {"jRightKnee_roty": np.radians(40), "jRightHip_roty": np.radians(-25)})
    _, R = _poses(model, q)
    ja = MvnJointAngles([("jRightKnee", "RightUpperLeg", "RightLowerLeg"), ("jRightHip", "Pelvis", "RightUpperLeg")])
    flex = ja.flexion_deg(R)
    assert flex["jRightKnee"] == pytest.approx(40.0, abs=1e-9)
    assert flex["jRightHip"] == pytest.approx(25.0, abs=1e-9)   # hip flexion (thigh forward) positive


# ------------------------------------------------------------------ calibration
@pytest.mark.parametrize("pose", ["tpose", "npose"])
def test_calibration_recovers_the_suit_convention_from_a_held_pose(model, pose):
    """A suit whose segment frames differ from the link frames by C_s (random): calibrated on a
    T-pose or an N-pose (palms on the thighs) with any heading, it gives C_s back exactly."""
    rng = np.random.default_rng(1 if pose == "tpose" else 2)
    C = {s: pin.exp3(rng.normal(size=3)) for s in SEGMENT_NAMES}
    joints = {} if pose == "tpose" else {"jRightShoulder_rotx": np.pi / 2, "jLeftShoulder_rotx": -np.pi / 2}
    P, R_link = _poses(model, _q(model, 1.1, joints))
    R_seg = np.array([R_link[k] @ C[s].T for k, s in enumerate(SEGMENT_NAMES)])
    cal = PoseCalibrator(model).calibrate(P, _quats(R_seg), pose)
    for s in SEGMENT_NAMES:
        assert np.allclose(cal.segment_R_link[s], C[s], atol=1e-9), s
    assert max(cal.fit_residual_deg.values()) < 1e-6


def test_calibration_record_round_trips_and_rejects_bad_input(model):
    rng = np.random.default_rng(3)
    cal = SegmentCalibration("tpose", {s: pin.exp3(rng.normal(size=3)) for s in SEGMENT_NAMES}, {"Pelvis": 0.5})
    back = SegmentCalibration.from_json(cal.to_json())
    assert back.source == "tpose" and max(back.difference_deg(cal).values()) < 1e-9
    assert max(SegmentCalibration.from_rpy(cal.rpy()).difference_deg(cal).values()) < 1e-9
    with pytest.raises(MeasurementError, match="calibration"):
        SegmentCalibration.from_json('{"source": "x"}')
    with pytest.raises(MeasurementError, match="positions"):
        PoseCalibrator(model).calibrate(np.zeros((5, 3)), np.zeros((23, 4)), "x")


def test_average_frames_of_a_held_pose(model):
    P, R = _poses(model, _q(model, 0.4))
    rng = np.random.default_rng(4)
    frames = [(P + rng.normal(scale=1e-3, size=P.shape), _quats(np.array([r @ pin.exp3(rng.normal(scale=1e-3, size=3))
                                                                          for r in R]))) for _ in range(50)]
    p, q = average_frames([f[0] for f in frames], [f[1] for f in frames])
    assert np.abs(p - P).max() < 1e-3
    err = [np.linalg.norm(pin.log3(R[k].T @ rotation_matrices(q[k:k + 1])[0])) for k in range(23)]
    assert max(err) < 1e-3


# ------------------------------------------------------------------ subject model from points
def _generator_geometry(height=1.74, mass=68.0) -> tuple[SegmentGeometry, A.BodySpec]:
    """MVN-style points of a generated body: each joint centre in its parent segment frame."""
    spec = A.body_spec(height, mass)
    pts: dict = {s: {} for s in SEGMENT_NAMES}
    for joint, (segment, labels, _axis) in JOINT_POINTS.items():
        pts[segment][labels[-1]] = np.array(spec.joint_origins[joint])
    return SegmentGeometry(pts, "generated"), spec


def test_subject_model_takes_the_joint_offsets_of_the_points():
    geom, spec = _generator_geometry()
    m = HumanModel.from_urdf_string(subject_urdf(geom, 68.0))
    assert m.n_joints == 48 and m.total_mass == pytest.approx(68.0)
    pm = m.model
    first_axis = {art: axes[0] for art, _p, _c, axes, _l in A._ARTICULATIONS if axes}
    for joint in JOINT_POINTS:
        first = pm.getJointId(f"{joint}_rot{first_axis[joint]}")
        assert np.allclose(pm.jointPlacements[first].translation, spec.joint_origins[joint]), joint
    # the elbow's first rotation (about the humerus) gets the whole circle (human-model.md)
    k = m.joint_indices(["jRightElbow_roty", "jLeftElbow_rotz"])
    assert m.joint_lower_limits()[k[0]] == pytest.approx(-np.pi) and m.joint_upper_limits()[k[1]] == pytest.approx(0.0)


def test_points_not_in_the_reference_pose_frames_are_refused():
    geom, _ = _generator_geometry()
    pts = {s: dict(v) for s, v in geom.points.items()}
    pts["RightUpperArm"]["jRightElbow"] = np.array([0.0, 0.0, -0.28])  # an arm frame hanging down (ISB-like)
    with pytest.raises(ModelError, match="RightUpperArm/jRightElbow"):
        body_spec(SegmentGeometry(pts, "rotated"), 70.0)
    del pts["RightUpperArm"]["jRightElbow"]
    with pytest.raises(ModelError, match="no point jRightElbow"):
        body_spec(SegmentGeometry(pts, "missing"), 70.0)


def test_scale_message_round_trip_to_the_same_model():
    """Type 13: the points sent over the stream, or only the segment origins of the reference
    pose, give the model the MVNX points give."""
    geom, _spec = _generator_geometry(1.66, 58.0)
    ref = HumanModel.from_urdf_string(subject_urdf(geom, 58.0))
    d = ref.create_data()
    pin.framesForwardKinematics(ref.model, d, pin.neutral(ref.model))
    origins = {s: d.oMf[ref.link_frame_id(s)].translation.copy() for s in SEGMENT_NAMES}
    points = [(IDX[seg] + 1, k, lab, 0, v) for seg, pts in geom.points.items() for k, (lab, v) in enumerate(pts.items())]
    dgrams = mx.encode_scale(0, 0, origins, points, points_per_datagram=7)
    msgs = [mx.decode_scale(mx.parse_datagram(dg)) for dg in dgrams]
    merged = msgs[0]
    for m in msgs[1:]:
        merged = merged.merged(m)
    assert len(merged.points) == len(points) and set(merged.segment_origins) == set(SEGMENT_NAMES)
    assert _same_offsets(subject_urdf(geometry_from_scale(merged), 58.0), ref)
    # only the segment origins (no points): the joint centres from the origins
    only = geometry_from_scale(mx.ScaleMessage(origins, {}))
    for joint, child in JOINT_CHILD.items():
        seg, labels, _ = JOINT_POINTS[joint]
        assert np.allclose(only.point(seg, labels), origins[child] - origins[seg], atol=1e-6)
    assert _same_offsets(subject_urdf(only, 58.0), ref, atol=1e-6)
    with pytest.raises(Exception):
        mx.decode_scale(mx.parse_datagram(dgrams[0][:30]))


def _same_offsets(text, ref, atol=1e-6) -> bool:
    m = HumanModel.from_urdf_string(text)
    return all(np.allclose(a.translation, b.translation, atol=atol)
               for a, b in zip(m.model.jointPlacements, ref.model.jointPlacements))


def test_calibration_from_an_mvnx_header_names_the_missing_frame(model):
    from exo_estimation.ingest.mvnx import CalibrationPose, MvnxInfo
    info = MvnxInfo(60.0, SEGMENT_NAMES, (), path="take.mvnx")
    assert default_calibration_source(info) == "none"
    with pytest.raises(MeasurementError, match="take.mvnx has no 'tpose' calibration frame"):
        calibration_from_mvnx(model, info, "tpose")
    P, R = _poses(model, _q(model))
    info.calibration["npose"] = CalibrationPose("npose", _quats(R), P)
    assert default_calibration_source(info) == "npose"
    cal = calibration_from_mvnx(model, info, "npose")
    assert max(cal.angles_deg().values()) < 1e-6
    with pytest.raises(MeasurementError, match="tpose-isb"):
        calibration_from_mvnx(model, info, "tpose-isb")

"""`exo import-mvnx`: an MVNX recording -> a bag of the graph's topics, read back with rosbags
(another reader) and compared with the motion that wrote the file (truth by construction)."""
import json
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from rosbags.highlevel import AnyReader

from exo_bag.import_mvnx import import_mvnx, main
from exo_estimation import optional_data
from exo_estimation.ingest import fake_mvn
from exo_estimation.ingest.imu_from_mvn import rotation_matrices
from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES
from exo_estimation.ingest.mvnx import CalibrationPose, MvnxJoint, write_mvnx
from exo_estimation.kinematics.calibration import SegmentCalibration
from exo_estimation.kinematics.mvn_joint_angles import MvnJointAngles
from exo_estimation.model import anthropometric as A
from exo_estimation.model.human_model import HumanModel
from exo_estimation.model.mvn_subject import JOINT_CHILD, JOINT_POINTS

HEIGHT, MASS, RATE = 1.76, 79.4, 120.0
CONTACTS = ("LeftFoot_Heel", "LeftFoot_Toe", "RightFoot_Heel", "RightFoot_Toe")


def _joints():
    """MVN's joint list (label, parent, child) for the model articulations."""
    return [MvnxJoint(j, seg, JOINT_POINTS[j][1][-1], JOINT_CHILD[j], JOINT_POINTS[j][1][-1]) for j, (seg, _l, _a)
            in JOINT_POINTS.items()]


@pytest.fixture(scope="module")
def take(tmp_path_factory):
    """A v3-style recording of the fake suit: points of the generated body, a reference (npose)
    calibration frame, jointAngle as Xsens computes it, foot contacts; the motion is the truth."""
    spec = A.body_spec(HEIGHT, MASS)
    model = HumanModel.from_urdf_string(A.urdf_from_spec(spec, "truth"))
    points = {s: {} for s in SEGMENT_NAMES}
    for j, (seg, labels, _a) in JOINT_POINTS.items():
        points[seg][labels[-1]] = np.array(spec.joint_origins[j])
        points[JOINT_CHILD[j]].setdefault(labels[-1], np.zeros(3))
    motion = list(fake_mvn.builtin_motion(model, RATE, 1.0))
    d = model.create_data()
    pin.framesForwardKinematics(model.model, d, pin.neutral(model.model))
    ref = CalibrationPose("npose", np.tile([0, 0, 0, 1.0], (23, 1)),
                          np.array([d.oMf[model.link_frame_id(s)].translation for s in SEGMENT_NAMES]))
    joints = _joints()
    angles = MvnJointAngles([(j.label, j.parent, j.child) for j in joints])
    frames = []
    for k, f in enumerate(fake_mvn.model_frames(model, motion)):
        f.joint_angle_deg = angles.angles_deg(rotation_matrices(f.orientation_xyzw))
        f.foot_contacts = np.array([1.0, 1.0, float(k % 2), 0.0])
        frames.append(f)
    path = tmp_path_factory.mktemp("mvnx") / "take.mvnx"
    write_mvnx(str(path), frames, RATE, segment_points=points, joints=joints, calibration=[ref],
               foot_contact_labels=CONTACTS, version="3")
    urdf = tmp_path_factory.mktemp("urdf") / "truth.urdf"
    urdf.write_text(model.urdf_text)
    return path, urdf, model, motion, frames


def _read(bag):
    out = {}
    with AnyReader([Path(bag)]) as r:
        for c, t, raw in r.messages():
            out.setdefault(c.topic, []).append((t, r.deserialize(raw, c.msgtype)))
        meta = dict(r.metadata.get("custom_data") or {}) if hasattr(r, "metadata") else {}
    return out, meta


@pytest.mark.parametrize("use_model", [True, False], ids=["--model", "subject model"])
def test_import_round_trip_recovers_the_motion(take, tmp_path, use_model):
    path, urdf, model, motion, frames = take
    out = tmp_path / "bag"
    s = import_mvnx(str(path), str(out), model=str(urdf) if use_model else None, mass=None if use_model else 70.0)
    assert s.frames == s.imu_frames == s.states == len(motion) and s.flagged == 0 and s.errors == 0
    assert s.calibration == "npose" and s.foot_contacts == len(motion)
    topics, _ = _read(out)
    for topic in ("/xsens/imu_frame", "/xsens/segments", "/human_state", "/joint_states", "/xsens/foot_contacts"):
        assert len(topics[topic]) == len(motion), topic
    # stamps: the file's time (no `ms` wall clock in this file: from 0)
    stamps = [t for t, _ in topics["/human_state"]]
    assert np.allclose(np.array(stamps) * 1e-9, [f.time_code_ms / 1000.0 for f in frames], atol=1e-9)
    names = list(topics["/human_state"][0][1].joint_names)
    order = model.joint_indices(names)
    for (t, msg), (_, q, _v, _a) in zip(topics["/human_state"], motion):
        assert np.max(np.abs(np.asarray(msg.position) - q[7:][order])) < 1e-6
    # flexion of the fitted model against the file's jointAngle: the same motion
    assert max(v[0] for v in s.flexion.values()) < 1e-4
    contacts = topics["/xsens/foot_contacts"]
    assert list(contacts[1][1].name) == list(CONTACTS) and list(contacts[1][1].position) == [1, 1, 1, 0]
    (_, cal_msg), = topics["/human_state/calibration"]
    assert max(SegmentCalibration.from_json(cal_msg.data).angles_deg().values()) < 1e-6
    saved = HumanModel.from_urdf(str(out / "model.urdf"))
    assert saved.n_joints == 48 and (saved.total_mass == pytest.approx(MASS if use_model else 70.0))
    import yaml
    meta = yaml.safe_load((out / "metadata.yaml").read_text())["rosbag2_bagfile_information"]["custom_data"]
    assert meta["calibration"] == cal_msg.data and meta["ik_flagged"] == "0" and meta["mvnx_version"] == "3"
    assert "/xsens/foot_contacts" in meta["foot_contacts"] and json.loads(meta["flexion_vs_jointangle_deg"])


def test_import_errors_are_one_line_and_leave_no_wrong_bag(take, tmp_path, capsys):
    path, urdf, *_ = take
    out = tmp_path / "bag"
    assert main([str(path), "--out", str(out), "--quiet"]) == 0
    assert "flexion vs the file's jointAngle" in capsys.readouterr().out
    assert main([str(path), "--out", str(out)]) == 2
    assert "exists already" in capsys.readouterr().err
    assert main([str(tmp_path / "none.mvnx"), "--out", str(tmp_path / "b2")]) == 2
    assert "none.mvnx" in capsys.readouterr().err and not (tmp_path / "b2").exists()
    assert main([str(path), "--out", str(tmp_path / "b3"), "--calibration", "tpose"]) == 2
    assert "no 'tpose' calibration frame" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main([str(path), "--out", str(tmp_path / "b4"), "--model", str(urdf), "--mass", "70"])


def test_an_error_in_the_middle_of_the_file_leaves_a_readable_partial_bag(take, tmp_path, capsys):
    path, *_ = take
    text = path.read_text()
    i = text.index("<velocity>", text.index('index="60"'))
    bad = tmp_path / "bad.mvnx"
    bad.write_text(text[:i + len("<velocity>")] + "x " + text[i + len("<velocity>"):])
    out = tmp_path / "bag"
    assert main([str(bad), "--out", str(out), "--quiet"]) == 2
    assert "non-numeric" in capsys.readouterr().err
    partial = tmp_path / "bag.partial"
    assert partial.is_dir() and not out.exists()
    topics, _ = _read(partial)
    assert len(topics["/xsens/segments"]) == 60


def _recordings():
    root = optional_data.realdata_dir()
    return sorted((root / "xsens").glob("**/*.mvnx")) if root else []


REC = _recordings()


@pytest.mark.realdata
@pytest.mark.parametrize("path", REC or [None], ids=[p.name for p in REC] or ["absent"])
def test_real_recordings_import_with_every_frame_and_flexion_agreement(path, tmp_path):
    if path is None:
        pytest.skip("no real MVNX file")
    out = tmp_path / "bag"
    s = import_mvnx(str(path), str(out), mass=75.0)
    assert s.frames > 0 and s.imu_frames == s.frames == s.states and s.flagged == 0 and s.errors == 0
    topics, _ = _read(out)
    assert len(topics["/human_state"]) == s.frames and len(topics["/xsens/imu_frame"]) == s.frames
    stamps = np.array([t for t, _ in topics["/xsens/segments"]]) * 1e-9
    from exo_estimation.ingest.mvnx import iter_mvnx
    info, _ = iter_mvnx(str(path))
    assert np.all(np.diff(stamps) > 0)
    assert stamps[0] == pytest.approx(info.start_epoch_ms / 1000.0)   # the recording's wall clock (`ms`)
    limits = {"jRightKnee": 2, "jLeftKnee": 2, "jRightHip": 3, "jLeftHip": 3, "jRightElbow": 5, "jLeftElbow": 5}
    for joint, (rms, *_r) in s.flexion.items():
        assert rms <= limits[joint], (joint, rms)
    HumanModel.from_urdf(str(out / "model.urdf"))


@pytest.mark.realdata
@pytest.mark.parametrize("path", REC or [None], ids=[p.name for p in REC] or ["absent"])
def test_real_recordings_decimated_keep_the_counters_multiple_of_n_with_the_same_angles(path, tmp_path):
    """human_state's `decimation: 4` on files MVN wrote: a state for the frames whose sample counter
    is a multiple of 4 only, with the joint angles of the every-frame import (the IK's warm start
    differs, its tolerance does not: within 1e-5 deg; 2.5e-7 measured on test_mocap.mvnx)."""
    if path is None:
        pytest.skip("no real MVNX file")
    params = tmp_path / "d4.yaml"
    params.write_text("human_state:\n  ros__parameters:\n    decimation: 4\n")
    every, dec = import_mvnx(str(path), str(tmp_path / "b1"), mass=75.0), \
        import_mvnx(str(path), str(tmp_path / "b4"), mass=75.0, params_file=str(params))
    t1, _ = _read(tmp_path / "b1")
    t4, _ = _read(tmp_path / "b4")
    kept = [t for t, m in t1["/xsens/segments"] if m.sample_counter % 4 == 0]
    assert [t for t, _ in t4["/human_state"]] == kept and dec.states == len(kept) < every.states
    q1 = {t: np.asarray(m.position) for t, m in t1["/human_state"]}
    for t, m in t4["/human_state"]:
        np.testing.assert_allclose(np.degrees(m.position), np.degrees(q1[t]), atol=1e-5, rtol=0)

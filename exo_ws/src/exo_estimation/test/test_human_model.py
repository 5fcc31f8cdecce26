"""HumanModel on the project's subjects (exo_description) and on the eight IIT human-gazebo URDFs
(optional data): sizes, masses (the published figures), IMU tags; how a urdf setting resolves."""
import os
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin
import pytest

from exo_estimation import optional_data
from exo_estimation.errors import ModelError, UnknownNameError
from exo_estimation.model import HumanModel, body_area_of_joint
from exo_estimation.model.resolve import project_subjects, project_urdf, resolve_urdf

# masses (kg) of IIT's human-gazebo subjects, from that repository's README
README_MASS = {1: 62.2, 2: 79.4, 3: 75.4, 4: 72.7, 5: 55.0, 6: 71.2, 7: 78.9, 8: 55.2}
SUBJECT_MASS = {f"exoSubject{k:02d}": m for k, m in README_MASS.items()} | {"exoSubjectMean": 72.7}
IIT = optional_data.human_models_dir()
IIT_URDFS = [str(IIT / f"humanSubject{k:02d}_48dof.urdf") for k in range(1, 9)] if IIT else []
AREA_COUNTS = {"torso": 14, "left_arm": 8, "right_arm": 8, "left_leg": 9, "right_leg": 9}


def _check_48dof(h: HumanModel, mass: float) -> None:
    assert h.n_joints == 48 and h.nv == 54 and h.nq == 55
    assert h.base_link == "Pelvis"
    assert len(h.imus) == 17
    assert {i.link for i in h.imus} >= {"Pelvis", "T8", "Head", "RightUpperArm", "LeftFoot"}
    assert h.total_mass == pytest.approx(mass, abs=0.01)
    counts = {a: sum(1 for j in h.joint_names if h.body_area[j] == a) for a in h.body_areas}
    assert counts == AREA_COUNTS


def test_project_subjects_shipped():
    assert project_subjects() == sorted(SUBJECT_MASS)


@pytest.mark.parametrize("name", sorted(SUBJECT_MASS))
def test_project_subject_loads(name):
    h = HumanModel.from_urdf(name)
    _check_48dof(h, SUBJECT_MASS[name])
    assert {"LeftHandCOM", "RightHandCOM", "LeftFoot_front_ft", "RightFoot_rear_ft"} <= set(h.link_names)


@pytest.mark.iit_models
def test_eight_iit_models_present():
    assert all(os.path.isfile(p) for p in IIT_URDFS) and len(IIT_URDFS) == 8


@pytest.mark.iit_models
@pytest.mark.parametrize("k", range(1, 9))
def test_iit_model_loads(k):
    _check_48dof(HumanModel.from_urdf(IIT_URDFS[k - 1]), README_MASS[k])


def test_imu_placement_matches_urdf_tag():
    path = project_urdf("exoSubject01")
    h = HumanModel.from_urdf(path)
    tag = next(s for s in ET.parse(path).getroot().iter("sensor") if s.get("name") == "Pelvis_accelerometer")
    origin = tag.find("origin")
    xyz = [float(x) for x in origin.get("xyz").split()]
    rpy = [float(x) for x in origin.get("rpy").split()]
    imu = h.imu("Pelvis_imu")
    np.testing.assert_allclose(imu.link_H_sensor.translation, xyz, atol=1e-15)
    np.testing.assert_allclose(imu.link_H_sensor.rotation, pin.rpy.rpyToMatrix(*rpy), atol=1e-12)


@pytest.mark.iit_models
def test_imu_placement_matches_iit_urdf_tag():
    h = HumanModel.from_urdf(IIT_URDFS[0])
    imu = h.imu("Pelvis_imu")
    # <origin xyz="-0.056756 -5.6944e-06 0.097055" rpy="-0.3247 0.95826 2.4984"/> in subject 01
    np.testing.assert_allclose(imu.link_H_sensor.translation, [-0.056756, -5.6944e-06, 0.097055])
    R = pin.rpy.rpyToMatrix(-0.3247, 0.95826, 2.4984)
    np.testing.assert_allclose(imu.link_H_sensor.rotation, R, atol=1e-12)


def test_configuration_packing_and_bad_names():
    h = HumanModel.from_urdf("exoSubject01")
    q = h.configuration([0, 0, 1], [0, 0, 0, 1], [0.3], joint_names=["jRightShoulder_rotx"])
    assert q[7 + h.joint_indices(["jRightShoulder_rotx"])[0]] == 0.3
    with pytest.raises(UnknownNameError, match="jNoSuchJoint"):
        h.joint_indices(["jNoSuchJoint"])
    with pytest.raises(ModelError, match="expected 48"):
        h.configuration([0, 0, 1], [0, 0, 0, 1], np.zeros(3))


def test_body_area_rule():
    assert body_area_of_joint("jRightC7Shoulder_rotx") == "right_arm"
    assert body_area_of_joint("jLeftBallFoot_roty") == "left_leg"
    assert body_area_of_joint("jT9T8_rotz") == "torso"


def test_unreadable_urdf_is_a_model_error(tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'><link name='a'></robot>")
    with pytest.raises(ModelError, match="bad.urdf"):
        HumanModel.from_urdf(bad)


def test_urdf_setting_resolves_project_names_and_package_uris():
    full = project_urdf("exoSubject02")
    assert resolve_urdf("exoSubject02") == full
    assert resolve_urdf("exoSubject02.urdf") == full
    assert resolve_urdf("package://exo_description/urdf/exoSubject02.urdf") == full
    assert resolve_urdf(str(full)) == full
    with pytest.raises(ModelError, match="exoSubject09"):
        resolve_urdf("exoSubject09")
    with pytest.raises(ModelError, match="no file"):
        resolve_urdf("package://exo_description/urdf/nothing.urdf")
    with pytest.raises(ModelError, match="not in the ament index"):
        resolve_urdf("package://no_such_package/x.urdf")


def test_third_party_names_resolve_in_the_models_folder(tmp_path, monkeypatch):
    """`humanSubjectNN` resolves in the folder named by models_dir / EXO_HUMAN_MODELS; without one
    the error says what to set."""
    monkeypatch.setenv("EXO_DATA_DIR", str(tmp_path / "none"))  # no optional data at all
    monkeypatch.delenv("EXO_HUMAN_MODELS", raising=False)
    with pytest.raises(ModelError, match="models_dir.*EXO_HUMAN_MODELS"):
        resolve_urdf("humanSubject02")
    folder = tmp_path / "models"
    folder.mkdir()
    (folder / "humanSubject02_48dof.urdf").write_text(project_urdf("exoSubject02").read_text())
    assert resolve_urdf("humanSubject02", models_dir=folder) == folder / "humanSubject02_48dof.urdf"
    monkeypatch.setenv("EXO_HUMAN_MODELS", str(folder))
    assert resolve_urdf("humanSubject02_48dof.urdf") == folder / "humanSubject02_48dof.urdf"
    with pytest.raises(ModelError, match=f"not in the models folder {folder}"):
        resolve_urdf("humanSubject09")


@pytest.mark.iit_models
def test_iit_names_resolve_in_the_optional_data():
    full = resolve_urdf(IIT_URDFS[1])
    assert resolve_urdf("humanSubject02") == full
    assert resolve_urdf("humanSubject02_48dof.urdf") == full
    assert HumanModel.from_urdf("humanSubject02").total_mass == pytest.approx(README_MASS[2], abs=0.01)

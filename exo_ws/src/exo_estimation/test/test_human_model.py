"""HumanModel on the eight IIT reference URDFs: sizes, masses from their README, IMU tags."""
import glob
import os

import numpy as np
import pinocchio as pin
import pytest

from exo_estimation.errors import ModelError, UnknownNameError
from exo_estimation.model import HumanModel, body_area_of_joint
from exo_estimation.model.reference import reference_dir, resolve_urdf

REF = str(reference_dir())
URDFS = sorted(glob.glob(os.path.join(REF, "humanSubject0*_48dof.urdf")))
# masses (kg) from the reference models' README (human-gazebo)
README_MASS = {1: 62.2, 2: 79.4, 3: 75.4, 4: 72.7, 5: 55.0, 6: 71.2, 7: 78.9, 8: 55.2}


def test_eight_reference_models_present():
    assert len(URDFS) == 8


@pytest.mark.parametrize("path", URDFS, ids=os.path.basename)
def test_reference_model_loads(path):
    h = HumanModel.from_urdf(path)
    assert h.n_joints == 48 and h.nv == 54 and h.nq == 55
    assert h.base_link == "Pelvis"
    assert len(h.imus) == 17
    assert {i.link for i in h.imus} >= {"Pelvis", "T8", "Head", "RightUpperArm", "LeftFoot"}
    subject = int(os.path.basename(path)[len("humanSubject"):][:2])
    assert h.total_mass == pytest.approx(README_MASS[subject], abs=0.01)
    counts = {a: sum(1 for j in h.joint_names if h.body_area[j] == a) for a in h.body_areas}
    assert counts == {"torso": 14, "left_arm": 8, "right_arm": 8, "left_leg": 9, "right_leg": 9}


def test_imu_placement_matches_urdf_tag():
    h = HumanModel.from_urdf(URDFS[0])
    imu = h.imu("Pelvis_imu")
    # <origin xyz="-0.056756 -5.6944e-06 0.097055" rpy="-0.3247 0.95826 2.4984"/> in subject 01
    np.testing.assert_allclose(imu.link_H_sensor.translation, [-0.056756, -5.6944e-06, 0.097055])
    R = pin.rpy.rpyToMatrix(-0.3247, 0.95826, 2.4984)
    np.testing.assert_allclose(imu.link_H_sensor.rotation, R, atol=1e-12)


def test_configuration_packing_and_bad_names():
    h = HumanModel.from_urdf(URDFS[0])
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


def test_urdf_setting_resolves_reference_names():
    full = resolve_urdf(URDFS[1])
    assert resolve_urdf("humanSubject02") == full
    assert resolve_urdf("humanSubject02_48dof.urdf") == full
    assert HumanModel.from_urdf("humanSubject02").total_mass == pytest.approx(README_MASS[2], abs=0.01)
    with pytest.raises(ModelError, match="humanSubject09"):
        resolve_urdf("humanSubject09")

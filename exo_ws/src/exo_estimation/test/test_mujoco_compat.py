"""`to_mujoco_spec`: generated and reference URDFs in MuJoCo match their Pinocchio models
(48 hinges with the same names, axes, anchors and limits; total mass within 1e-6 relative;
IMU sites at the URDF sensor poses) and the free pelvis falls freely (no self-contacts)."""
import os

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from exo_estimation.errors import ModelError
from exo_estimation.model import HumanModel
from exo_estimation.model.anthropometric import generate_urdf
from exo_estimation.model.mujoco_compat import FREE_JOINT, to_mujoco_model, to_mujoco_spec
from exo_estimation import optional_data
from exo_estimation.model.resolve import project_urdf

REF_DIR = str(optional_data.human_models_dir())
CASES = {
    "generated_1.70_70": lambda: generate_urdf(1.70, 70.0),
    "generated_1.95_110": lambda: generate_urdf(1.95, 110.0),
    "exoSubjectMean": lambda: project_urdf("exoSubjectMean").read_text(),
    "iit_humanSubject01": lambda: open(os.path.join(REF_DIR, "humanSubject01_48dof.urdf")).read(),
    "iit_humanSubject06": lambda: open(os.path.join(REF_DIR, "humanSubject06_48dof.urdf")).read(),
}


@pytest.fixture(scope="module", params=[pytest.param(k, marks=pytest.mark.iit_models) if k.startswith("iit") else k
                                        for k in sorted(CASES)])
def pair(request):
    text = CASES[request.param]()
    return HumanModel.from_urdf_string(text), to_mujoco_model(text)


def _pin_world_axes(h):
    """World axis and anchor of each 1-DoF joint at q = neutral (Jacobian columns, WORLD)."""
    m, d = h.model, h.create_data()
    q = pin.neutral(m)
    pin.computeJointJacobians(m, d, q)
    out = {}
    for i in range(2, m.njoints):
        J = pin.getJointJacobian(m, d, i, pin.ReferenceFrame.WORLD)
        out[m.names[i]] = (J[3:, m.joints[i].idx_v].copy(), d.oMi[i].translation.copy())
    return out


def test_same_48_hinges_axes_anchors_limits(pair):
    h, mj = pair
    d = mujoco.MjData(mj)
    mujoco.mj_kinematics(mj, d)
    names = [mj.joint(i).name for i in range(mj.njnt)]
    assert mj.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE and names[0] == FREE_JOINT
    hinges = [n for i, n in enumerate(names) if mj.jnt_type[i] == mujoco.mjtJoint.mjJNT_HINGE]
    assert len(hinges) == 48 and sorted(hinges) == sorted(h.joint_names)
    assert mj.nv == h.nv and mj.nq == h.nq
    pin_axes = _pin_world_axes(h)
    lo, hi = h.joint_lower_limits(), h.joint_upper_limits()
    for n in hinges:
        j = mj.joint(n).id
        axis, anchor = pin_axes[n]
        np.testing.assert_allclose(d.xaxis[j], axis, atol=1e-9, err_msg=n)
        np.testing.assert_allclose(d.xanchor[j], anchor, atol=1e-9, err_msg=n)
        k = h.joint_indices([n])[0]
        np.testing.assert_allclose(mj.jnt_range[j], [lo[k], hi[k]], atol=1e-9, err_msg=n)
        assert mj.jnt_limited[j]


def test_same_total_mass(pair):
    h, mj = pair
    assert mj.body_mass.sum() == pytest.approx(h.total_mass, rel=1e-6)


def test_same_whole_body_com(pair):
    h, mj = pair
    d = mujoco.MjData(mj)
    mujoco.mj_forward(mj, d)
    com_pin = pin.centerOfMass(h.model, h.create_data(), pin.neutral(h.model))
    np.testing.assert_allclose(d.subtree_com[0], com_pin, atol=1e-6)


def test_imu_sites_at_sensor_poses(pair):
    h, mj = pair
    d = mujoco.MjData(mj)
    mujoco.mj_kinematics(mj, d)
    m, pd = h.model, h.create_data()
    pin.framesForwardKinematics(m, pd, pin.neutral(m))
    assert mj.nsite == 17 and mj.nsensor == 34
    for imu in h.imus:
        w = pd.oMf[imu.frame_id] * imu.link_H_sensor
        s = mj.site(imu.name).id
        np.testing.assert_allclose(d.site_xpos[s], w.translation, atol=1e-9, err_msg=imu.name)
        np.testing.assert_allclose(d.site_xmat[s].reshape(3, 3), w.rotation, atol=1e-6, err_msg=imu.name)


def test_free_fall_without_self_contacts(pair):
    """No self-collisions: the free body falls, every accelerometer reads ~0 (proper acc)."""
    _, mj = pair
    d = mujoco.MjData(mj)
    mujoco.mj_forward(mj, d)
    assert d.ncon == 0
    assert np.abs(d.sensordata).max() < 1e-6


def test_bad_inputs():
    with pytest.raises(ModelError, match="urdf_text"):
        to_mujoco_spec("<robot")
    with pytest.raises(ModelError, match="min_mass"):
        to_mujoco_spec(generate_urdf(1.7, 70.0), min_mass=0.0)
    with pytest.raises(ModelError, match="Pelvis"):
        to_mujoco_spec('<robot name="x"><link name="base"/></robot>')

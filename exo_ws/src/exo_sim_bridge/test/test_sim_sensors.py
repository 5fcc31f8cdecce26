"""IMU and shoe readings from MuJoCo vs analytic kinematics from Pinocchio."""
import numpy as np
import pinocchio as pin
import pytest

from exo_sim_bridge.sim.overhead_motion import BuiltinSequence, OverheadMotion
from exo_sim_bridge.sim.shoe_layout import combine
from exo_sim_bridge.sim.subject import SimSubject
from exo_sim_bridge.sim.task_geometry import build_task_geometry
from exo_sim_bridge.sim.truth import FEET, AppliedLoads, TruthComputer

G = np.array([0.0, 0.0, -9.81])


@pytest.fixture(scope="module")
def sim():
    subject = SimSubject.from_urdf()
    geo = build_task_geometry(subject, start_angle_deg=45.0)
    frames = OverheadMotion(subject, geo, BuiltinSequence(geo, n_trials=1)).run(50)
    return subject, geo, frames, TruthComputer(subject)


def _analytic_imu(subject, q, v, a):
    """Proper acceleration R^T (p_ddot - g), gyro and orientation of every IMU (Pinocchio)."""
    h = subject.human
    d = h.create_data()
    pin.forwardKinematics(h.model, d, q, v, a)
    out = []
    for imu in h.imus:
        X = imu.joint_H_sensor
        M = d.oMi[imu.joint_id] * X
        vs, as_ = X.actInv(d.v[imu.joint_id]), X.actInv(d.a[imu.joint_id])
        acc = as_.linear + np.cross(vs.angular, vs.linear) - M.rotation.T @ G
        out.append((acc, vs.angular, M.rotation))
    return out


def test_imu_readings_equal_pinocchio_kinematics(sim):
    subject, geo, frames, tc = sim
    worst = np.zeros(3)
    for f in frames[::5]:
        tr = tc.compute(f.q, f.v, f.a, AppliedLoads(np.zeros(3), geo.left_hand_link_point))
        for k, (acc, gyro, R) in enumerate(_analytic_imu(subject, f.q, f.v, f.a)):
            x, y, z, w = tr.imu_quat_xyzw[k]
            R_mj = pin.Quaternion(w, x, y, z).toRotationMatrix()
            worst = np.maximum(worst, [np.abs(acc - tr.imu_acc[k]).max(), np.abs(gyro - tr.imu_gyro[k]).max(),
                                       np.abs(R - R_mj).max()])
    print(f"IMU MuJoCo vs Pinocchio: acc {worst[0]:.1e} m/s^2, gyro {worst[1]:.1e} rad/s, R {worst[2]:.1e}")
    assert worst[0] < 1e-9 and worst[1] < 1e-10 and worst[2] < 1e-10
    assert len(subject.imu_names) == 17


def test_imus_read_plus_g_up_at_rest(sim):
    subject, geo, frames, tc = sim
    zero = np.zeros(subject.human.nv)
    tr = tc.compute(frames[0].q, zero, zero, AppliedLoads(np.zeros(3), geo.left_hand_link_point))
    for k in range(17):
        x, y, z, w = tr.imu_quat_xyzw[k]
        R = pin.Quaternion(w, x, y, z).toRotationMatrix()
        np.testing.assert_allclose(R @ tr.imu_acc[k], [0.0, 0.0, 9.81], atol=1e-9)
        np.testing.assert_allclose(tr.imu_gyro[k], 0.0, atol=1e-12)


def test_shoe_readings_recombine_to_the_foot_wrenches(sim):
    subject, geo, frames, tc = sim
    f = frames[30]
    tr = tc.compute(f.q, f.v, f.a, AppliedLoads(np.array([0, 0, 15.0]), geo.left_hand_link_point))
    np.testing.assert_allclose(combine(subject.shoe_sensors, tr.shoe_wrenches, FEET), tr.foot_wrenches,
                               atol=1e-9)
    # each sensor carries part of the vertical load (CoP between front and rear)
    assert np.all(tr.shoe_wrenches[:, 2] > 0)
    # agrees with the ingestion's combiner on the same model's sensor frames
    from exo_estimation.ingest import shoes
    geo_in = shoes.ShoeGeometry.from_model(subject.human)
    by = {s.name: w for s, w in zip(subject.shoe_sensors, tr.shoe_wrenches)}
    for k, foot in enumerate(FEET):
        w = shoes.combine_foot_wrench(geo_in, foot, by[f"{foot}_front"], by[f"{foot}_rear"])
        np.testing.assert_allclose(w, tr.foot_wrenches[k], atol=1e-9)


def test_motion_meets_its_tasks(sim):
    """Tool tip on its minimum-jerk reference, feet fixed (zero velocity and acceleration)."""
    subject, geo, frames, tc = sim
    h = subject.human
    d = h.create_data()
    for f in frames:
        pin.forwardKinematics(h.model, d, f.q, f.v, f.a)
        pin.updateFramePlacements(h.model, d)
        tip = d.oMf[h.link_frame_id("RightHand")].act(subject.tool.tip)
        assert np.linalg.norm(tip - f.tip_ref) < 1e-6
        for foot in FEET:
            fid = h.link_frame_id(foot)
            assert np.linalg.norm(d.oMf[fid].translation - geo.feet[foot].translation) < 1e-7
            assert np.abs(pin.getFrameVelocity(h.model, d, fid).vector).max() < 1e-6
            assert np.abs(pin.getFrameAcceleration(h.model, d, fid).vector).max() < 1e-5
    # the reach moves the tip from the start point (radius height/6) towards the target
    assert np.linalg.norm(frames[0].tip_ref - geo.target) == pytest.approx(geo.height / 6, rel=1e-9)
    assert np.linalg.norm(frames[-1].tip_ref - geo.target) < 0.5 * geo.height / 6


def test_segment_kinematics_are_those_of_the_link_origins(sim):
    """The segment stream (SegmentKinematics: origin velocity / classical acceleration, world axes)
    equals Pinocchio's kinematics of the URDF link frames (regression: MuJoCo's mjOBJ_BODY is the CoM)."""
    subject, geo, frames, tc = sim
    h = subject.human
    links = ("Pelvis", "RightUpperArm", "LeftHand", "RightFoot")
    bodies = [subject.body_id(link) for link in links]
    worst = 0.0
    for f in frames[::7]:
        tc.compute(f.q, f.v, f.a, AppliedLoads(np.zeros(3), geo.left_hand_link_point))
        pos, quat, lv, av, la, aa = tc.segment_kinematics(bodies)
        d = h.create_data()
        pin.forwardKinematics(h.model, d, f.q, f.v, f.a)
        pin.updateFramePlacements(h.model, d)
        for k, link in enumerate(links):
            fid = h.link_frame_id(link)
            rf = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
            vel = pin.getFrameVelocity(h.model, d, fid, rf)
            acc = pin.getFrameClassicalAcceleration(h.model, d, fid, rf)
            worst = max(worst, np.abs(pos[k] - d.oMf[fid].translation).max(),
                        np.abs(lv[k] - vel.linear).max(), np.abs(av[k] - vel.angular).max(),
                        np.abs(la[k] - acc.linear).max(), np.abs(aa[k] - acc.angular).max())
    print(f"segment kinematics MuJoCo vs Pinocchio link origins: {worst:.1e}")
    assert worst < 1e-9

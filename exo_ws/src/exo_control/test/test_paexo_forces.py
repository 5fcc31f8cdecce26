"""PAEXO forces on RightUpperArm, LeftUpperArm, Pelvis (seed 003 §IV-B) and the link poses."""
import numpy as np
import pinocchio as pin
import pytest

from exo_control.errors import ControlModelError, StateError
from exo_control.paexo import angles as A
from exo_control.paexo import kinematics as K
from exo_control.paexo.forces import PaexoConfig, paexo_forces
from exo_control.paexo.support_model import DefaultSupportModel
from exo_control.paexo.support_table import parse_force_table
from exo_estimation.model.resolve import project_urdf

URDF = str(project_urdf("exoSubject02"))


@pytest.fixture(scope="module")
def model():
    return pin.buildModelFromUrdf(URDF, pin.JointModelFreeFlyer())


def _random_q(m, seed):
    rng = np.random.default_rng(seed)
    q = pin.neutral(m)
    q[:3] = rng.normal(size=3)
    q[3:7] = pin.Quaternion(pin.SE3.Random().rotation).coeffs()
    q[7:] = rng.uniform(-0.8, 0.8, m.nq - 7)
    return q


def _frame(m, q):
    d = m.createData()
    pl = K.paexo_link_placements(m, d, q)
    return pl, K.shoulder_angles(m, q, "right"), K.shoulder_angles(m, q, "left")


def test_weightless_device_is_balanced_and_forces_are_perpendicular(model):
    for seed in range(20):
        q = _random_q(model, seed)
        pl, ur, ul = _frame(model, q)
        r = paexo_forces(ur, ul, pl)
        total, moment = r.resultant({k: (v.rotation, v.translation) for k, v in pl.items()})
        np.testing.assert_allclose(total, 0.0, atol=1e-12)
        np.testing.assert_allclose(moment, 0.0, atol=1e-12)  # the belt carries the couple
        right, left, hip = r.links
        assert abs(right.force[1]) < 1e-12 and abs(left.force[1]) < 1e-12  # no force along the arm
        assert np.linalg.norm(right.force) == pytest.approx(r.f_rsrf, abs=1e-12)
        assert np.linalg.norm(hip.force) == pytest.approx(r.f_rhf, abs=1e-12)
        # the link force is the world force expressed in the link (independent path via Pinocchio)
        for lf in r.links:
            np.testing.assert_allclose(pl[lf.link].rotation @ lf.force, lf.force_world, atol=1e-12)
            np.testing.assert_allclose(lf.wrench[3:], np.cross(lf.point, lf.force) + lf.moment, atol=1e-15)
            np.testing.assert_allclose(pl[lf.link].rotation @ lf.moment, lf.moment_world, atol=1e-12)
        assert not right.moment.any() and not left.moment.any()  # the arm forces stay pure (seed 003 §IV-B)


def _net_wrench_about(r, pl, c):
    """Net world wrench of the link wrenches (link origin, link axes) about the world point c,
    recomputed from the published 6-D wrenches only (independent of resultant())."""
    F, M = np.zeros(3), np.zeros(3)
    for lf in r.links:
        R, o = pl[lf.link].rotation, pl[lf.link].translation
        w = lf.wrench
        F += R @ w[:3]
        M += R @ w[3:] + np.cross(o - c, R @ w[:3])
    return F, M


def test_weightless_device_net_wrench_is_zero_about_any_point(model):
    rng = np.random.default_rng(7)
    for seed in range(10):
        q = _random_q(model, seed)
        pl, ur, ul = _frame(model, q)
        r = paexo_forces(ur, ul, pl)
        assert r.f_rsrf > 0 or r.f_rslf > 0
        for c in rng.normal(scale=2.0, size=(3, 3)):
            F, M = _net_wrench_about(r, pl, c)
            np.testing.assert_allclose(F, 0.0, atol=1e-12)
            np.testing.assert_allclose(M, 0.0, atol=1e-11)


def test_pure_force_option_keeps_the_seed_assumption(model):
    """belt_couple=False: three pure forces, balanced in force but not in moment (seed 003 §IV-B)."""
    for seed in range(5):
        pl, ur, ul = _frame(model, _random_q(model, seed))
        r = paexo_forces(ur, ul, pl, PaexoConfig(belt_couple=False))
        total, moment = r.resultant({k: (v.rotation, v.translation) for k, v in pl.items()})
        np.testing.assert_allclose(total, 0.0, atol=1e-12)
        hip = r.links[2]
        assert not hip.moment.any() and hip.moment_variance == 0.0
        if r.f_rsrf + r.f_rslf > 1.0:
            assert np.linalg.norm(moment) > 0.1  # the neglected couple
        # same arm forces and belt force as the default (couple) model: only the belt moment differs
        r2 = paexo_forces(ur, ul, pl)
        for a, b in zip(r.links, r2.links):
            np.testing.assert_allclose(a.force, b.force, atol=1e-12)


def test_device_mass_goes_to_the_hips(model):
    pl, ur, ul = _frame(model, _random_q(model, 3))
    r = paexo_forces(ur, ul, pl, PaexoConfig(device_mass=1.8))
    np.testing.assert_allclose(r.resultant()[0], [0, 0, -1.8 * 9.81], atol=1e-12)
    # the net wrench is the device weight acting at the belt point: zero moment about that point
    belt = pl["Pelvis"].act(np.array(r.links[2].point))
    F, M = _net_wrench_about(r, pl, belt)
    np.testing.assert_allclose(F, [0, 0, -1.8 * 9.81], atol=1e-12)
    np.testing.assert_allclose(M, 0.0, atol=1e-11)


def test_horizontal_arms_get_peak_support_pushing_up(model):
    """Standing upright, both arms flexed forward 90 deg: upward forces of the default peak."""
    q = pin.neutral(model)
    for name, v in (("jRightShoulder_rotz", np.pi / 2), ("jLeftShoulder_rotz", -np.pi / 2)):
        q[model.joints[model.getJointId(name)].idx_q] = v
    pl, ur, ul = _frame(model, q)
    r = paexo_forces(ur, ul, pl, PaexoConfig(support_level=0.5))
    peak = 0.5 * DefaultSupportModel(lever=0.18).torque(np.pi / 2) / 0.18
    assert (r.f_rsrf, r.f_rslf) == (pytest.approx(peak, rel=1e-12), pytest.approx(peak, rel=1e-12))
    np.testing.assert_allclose(r.links[0].force_world, [0, 0, peak], atol=1e-12)
    np.testing.assert_allclose(r.links[2].force_world, [0, 0, -2 * peak], atol=1e-12)
    assert r.beta_right == pytest.approx(np.pi / 2) and r.support_level == 0.5
    np.testing.assert_allclose(r.u_prime_right, [0, 0, np.pi / 2], atol=1e-12)
    # shoulder flexion torque of the support = lever * F (about the shoulder joint, world y)
    R = pl["RightUpperArm"]
    torque_about_shoulder = np.cross(R.rotation @ r.links[0].point, r.links[0].force_world)
    assert np.linalg.norm(torque_about_shoulder) == pytest.approx(0.5 * 9.628, abs=1e-3)


def test_lowered_arms_get_no_support(model):
    q = pin.neutral(model)
    q[model.joints[model.getJointId("jRightShoulder_rotx")].idx_q] = np.pi / 2
    q[model.joints[model.getJointId("jLeftShoulder_rotx")].idx_q] = -np.pi / 2
    pl, ur, ul = _frame(model, q)
    r = paexo_forces(ur, ul, pl)
    assert r.f_rsrf < 1e-12 and r.f_rslf < 1e-12 and r.f_rhf < 1e-12


def test_table_source_and_clamp_flag(model):
    table = "beta_deg,F_RSRF_N,F_RHF_N\n0,0,0\n60,40,30\n"
    cfg = PaexoConfig(source_right=parse_force_table(table, "right"), belt_couple=False)
    q = pin.neutral(model)  # T-pose: right beta = 90 deg, beyond the table -> clamped
    pl, ur, ul = _frame(model, q)
    r = paexo_forces(ur, ul, pl, cfg)
    assert r.clamped and r.f_rsrf == 40.0
    right, left, hip = r.links
    expected_hip = -(30.0 * right.force_world / 40.0 + left.force_world)  # the table's hip share
    np.testing.assert_allclose(hip.force_world, expected_hip, atol=1e-12)
    # with the belt couple (default) the belt force is the equilibrium force, the hip column unused
    r = paexo_forces(ur, ul, pl, PaexoConfig(source_right=parse_force_table(table, "right")))
    right, left, hip = r.links
    np.testing.assert_allclose(hip.force_world, -(right.force_world + left.force_world), atol=1e-12)


def test_covariance_propagation():
    q = pin.neutral(pin.buildModelFromUrdf(URDF, pin.JointModelFreeFlyer()))
    m = pin.buildModelFromUrdf(URDF, pin.JointModelFreeFlyer())
    pl, ur, ul = _frame(m, q)
    lf = paexo_forces(ur, ul, pl).links[0]
    C = lf.covariance(4.0)
    # Monte Carlo-free check: the wrench is linear in f, W = J f
    J = np.vstack([np.eye(3), np.array([[0, -lf.point[2], lf.point[1]], [lf.point[2], 0, -lf.point[0]],
                                        [-lf.point[1], lf.point[0], 0]])])
    np.testing.assert_allclose(J @ lf.force, lf.wrench, atol=1e-14)
    np.testing.assert_allclose(C, 4.0 * J @ J.T)
    assert C.shape == (6, 6) and np.allclose(C, C.T)
    # belt: the isotropic torque term (default force_variance * 0.5^2) on the torque block only
    hip = paexo_forces(ur, ul, pl).links[2]
    Jh = np.vstack([np.eye(3), np.array([[0, -hip.point[2], hip.point[1]], [hip.point[2], 0, -hip.point[0]],
                                         [-hip.point[1], hip.point[0], 0]])])
    Ch = hip.covariance(4.0)
    np.testing.assert_allclose(Ch - 4.0 * Jh @ Jh.T, np.diag([0, 0, 0, 1.0, 1.0, 1.0]), atol=1e-14)
    hip = paexo_forces(ur, ul, pl, PaexoConfig(belt_torque_variance=0.3)).links[2]
    np.testing.assert_allclose(np.diag(hip.covariance(4.0) - 4.0 * Jh @ Jh.T), [0, 0, 0, .3, .3, .3], atol=1e-14)


def test_state_conversion_errors_name_the_field(model):
    names = [model.names[i] for i in range(2, model.njoints)]
    pos = np.zeros(len(names))
    req = K.required_joints(model, K.PAEXO_LINKS)
    assert "jRightShoulder_rotx" in req and "jRightKnee_roty" not in req
    q = K.configuration_from_state(model, names, pos + 0.1, [0, 0, 1], [0, 0, 0, 1], req)
    assert q[7] == 0.1 and q[2] == 1.0
    bad = pos.copy()
    bad[names.index("jRightShoulder_roty")] = np.nan
    with pytest.raises(StateError, match=r"position\[jRightShoulder_roty\]"):
        K.configuration_from_state(model, names, bad, [0, 0, 1], [0, 0, 0, 1], req)
    i = names.index("jLeftShoulder_rotz")
    with pytest.raises(StateError, match=r"joint_names\[jLeftShoulder_rotz\].*missing"):
        K.configuration_from_state(model, names[:i] + names[i + 1:], np.delete(pos, i), [0, 0, 1], [0, 0, 0, 1], req)
    with pytest.raises(StateError, match="base_orientation"):
        K.configuration_from_state(model, names, pos, [0, 0, 1], [0, 0, 0, 2], req)
    with pytest.raises(ControlModelError, match="bracelet_right"):
        PaexoConfig(bracelet_right=(0, 0.18, 0))


def test_accepts_a_human_model_like_object(model):
    class Holder:
        pass
    h = Holder()
    h.model = model
    assert K.as_pin_model(h) is model
    with pytest.raises(ControlModelError):
        K.as_pin_model(object())

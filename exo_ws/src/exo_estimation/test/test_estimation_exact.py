"""Task 1 + Task 2 against exact inverse dynamics (Pinocchio RNEA) on the project's subjects, a
freshly generated model and IIT's human-gazebo models (optional data).

Truth: `case_generator` (RNEA with the external wrenches, feet fixed), independent of the MAP
code; joint wrenches against Pinocchio `data.f`; static posture against `pin.rnea` with gravity.
"""
from __future__ import annotations

import functools
import os

import numpy as np
import pinocchio as pin
import pytest

from exo_estimation.errors import NotIdentifiable
from exo_estimation.estimation.case_generator import generate_case
from exo_estimation.estimation.case_io import case_frames, case_payloads, read_case, write_case
from exo_estimation.estimation.estimator import Estimator
from exo_estimation.estimation.frame import EstimatorFrame
from exo_estimation.estimation.kinematics_terms import FrameKinematics
from exo_estimation.estimation.params import EstimatorParams
from exo_estimation.estimation.task2 import Task2Solver
from exo_estimation.model.human_model import HumanModel
from exo_estimation.model.resolve import project_urdf
from exo_estimation import optional_data

IIT = optional_data.human_models_dir()


def iit(subject: str):
    """A parameter of IIT's humanSubject<subject> (skipped without the optional data)."""
    return pytest.param(f"iit{subject}", marks=pytest.mark.iit_models, id=f"humanSubject{subject}")


@functools.lru_cache(maxsize=None)
def model(subject: str) -> HumanModel:
    """'01'..'08': the project's exoSubjectNN; 'generated': a fresh 1.75 m / 72 kg model;
    'iitNN': IIT's humanSubjectNN (optional data)."""
    if subject == "generated":
        from exo_estimation.model.anthropometric import generate_human_model
        return generate_human_model(1.75, 72.0)
    if subject.startswith("iit"):
        return HumanModel.from_urdf(os.path.join(str(IIT), f"humanSubject{subject[3:]}_48dof.urdf"))
    return HumanModel.from_urdf(project_urdf(f"exoSubject{subject}"))


def estimate_case(hm, case, params=None, mode="sot", session="WE"):
    P = (params or EstimatorParams()).replace(payloads=case_payloads(case))
    est = Estimator(hm, P, mode=mode, session=session)
    return est, [est.estimate(f) for f in case_frames(case)]


def roundtrip(case, tmp_path):
    p = tmp_path / "case.npz"
    write_case(str(p), case)
    return read_case(str(p))


@pytest.mark.parametrize("subject", ["01", "04", "07", "generated", iit("01"), iit("04"), iit("07")])
def test_exact_overhead_motion_with_exo_torque_rmse(subject, tmp_path):
    hm = model(subject)
    case = roundtrip(generate_case(hm, 12), tmp_path)
    # the case really is the overhead scenario: exo forces on, base tilted and moving
    assert np.abs(case["exo_forces"]).max() > 20
    assert np.ptp(case["base_quat_xyzw"][:, 1]) > 1e-3 and np.ptp(case["base_pos"][:, 1]) > 1e-3
    _, res = estimate_case(hm, case)
    tau = np.array([r.tau for r in res])
    rmse = np.sqrt(np.mean((tau - case["tau_true"]) ** 2))
    assert rmse <= 1e-3, rmse
    assert np.sqrt(np.mean(case["tau_true"] ** 2)) > 1.0  # non-trivial torques


def test_feet_do_not_move_in_generated_case():
    hm = model("02")
    case = generate_case(hm, 8)
    m, d = hm.model, hm.create_data()
    fid = hm.link_frame_id("LeftFoot")
    poses, vels = [], []
    for f in range(8):
        q = hm.configuration(case["base_pos"][f], case["base_quat_xyzw"][f], case["s"][f])
        v = hm.velocity(case["base_twist"][f], case["ds"][f])
        pin.forwardKinematics(m, d, q, v)
        pin.updateFramePlacements(m, d)
        poses.append(d.oMf[fid].translation.copy())
        vels.append(pin.getFrameVelocity(m, d, fid).vector)
    assert np.ptp(np.array(poses), axis=0).max() < 1e-9
    assert np.abs(np.array(vels)).max() < 1e-9


def test_payload_and_unmeasured_left_hand_recovered():
    hm = model("05")
    case = generate_case(hm, 10)
    est, res = estimate_case(hm, case)
    k = list(case["hand_wrench_links"]).index("LeftHand")
    for f, r in enumerate(res):
        true = case["hand_wrenches_true"][f, k]
        got = r.task1_wrenches["LeftHand"]
        assert np.linalg.norm(got - true) <= 0.02 * np.linalg.norm(true)
        # the estimator's external wrench on LeftHand (Task 2 output) too
        assert np.linalg.norm(r.ext_wrenches[est.body_links.index("LeftHand")] - true) <= 0.02 * np.linalg.norm(true)
    tau = np.array([r.tau for r in res])
    assert np.sqrt(np.mean((tau - case["tau_true"]) ** 2)) <= 1e-2
    # without Task 1 (the hand assumed free) the torques are wrong: the support force matters
    _, res2 = estimate_case(hm, case, mode="task2")
    tau2 = np.array([r.tau for r in res2])
    assert np.sqrt(np.mean((tau2 - case["tau_true"]) ** 2)) > 0.1


def test_two_unknown_hand_wrenches_not_identifiable():
    hm = model("01")
    case = generate_case(hm, 2, payload_mass=0.0)  # no known payload: both hands unmeasured
    est = Estimator(hm, EstimatorParams(payloads=()), mode="sot")
    with pytest.raises(NotIdentifiable, match="LeftHand.*RightHand|RightHand.*LeftHand"):
        est.estimate(next(case_frames(case)))


def test_missing_shoes_make_task1_not_identifiable_and_are_flagged_in_task2():
    hm = model("01")
    case = generate_case(hm, 1)
    frame = next(case_frames(case))
    frame.contact_links, frame.contact_wrenches = (), np.zeros((0, 6))
    P = EstimatorParams(payloads=case_payloads(case))
    with pytest.raises(NotIdentifiable):
        Estimator(hm, P, mode="sot").estimate(frame)
    r = Estimator(hm, P, mode="task2").estimate(frame)
    assert "shoes" in r.degraded


def test_ne_session_ignores_exo_and_is_then_wrong():
    hm = model("01")
    case = generate_case(hm, 3)
    _, res = estimate_case(hm, case, session="NE")
    tau = np.array([r.tau for r in res])
    assert np.sqrt(np.mean((tau - case["tau_true"]) ** 2)) > 0.1  # the 30-45 N exo forces are missing


def _consistent_random_state(hm, seed):
    m, d = hm.model, hm.create_data()
    rng = np.random.default_rng(seed)
    q = pin.randomConfiguration(m, -0.6 * np.ones(m.nq), 0.6 * np.ones(m.nq))
    v, a = rng.normal(size=m.nv) * 0.7, rng.normal(size=m.nv)
    nb = m.njoints - 1
    fx = rng.normal(size=(nb, 6)) * 3.0

    def rnea(fx):
        fv = pin.StdVec_Force()
        fv.append(pin.Force.Zero())
        for b in range(nb):
            fv.append(pin.Force(fx[b]))
        return pin.rnea(m, d, q, v, a, fv).copy()

    fx[0] += rnea(fx)[:6]  # the base wrench balances: tau[:6] = 0
    tau = rnea(fx)
    f = [d.f[i].vector.copy() for i in range(m.njoints)]
    pin.forwardKinematics(m, d, q, v, a)  # data.a after rnea-with-fext is not the motion's
    return q, v, a, fx, tau, d, f


def _imu_readings(hm, d, g=np.array([0, 0, -9.81])):
    acc = []
    for imu in hm.imus:
        X = imu.joint_H_sensor
        vs, as_ = X.actInv(d.v[imu.joint_id]), X.actInv(d.a[imu.joint_id])
        R = d.oMi[imu.joint_id].rotation @ X.rotation
        acc.append(as_.linear + np.cross(vs.angular, vs.linear) - R.T @ g)
    return np.array(acc)


def test_joint_wrenches_equal_pinocchio_data_f():
    hm = model("03")
    q, v, a, fx, tau, d, f = _consistent_random_state(hm, 3)
    assert np.abs(tau[:6]).max() < 1e-9
    P = EstimatorParams(prior_cov=1e10)  # near-flat prior: the MAP is the exact solution
    imus = hm.imus
    solver = Task2Solver(hm, [i.joint_id - 1 for i in imus], [i.joint_H_sensor.rotation for i in imus],
                         [i.joint_H_sensor.translation for i in imus], P)
    kin = FrameKinematics(hm).update(q, v)
    res = solver.solve(kin, v[6:], a[6:], _imu_readings(hm, d), np.ones(len(imus)), fx,
                       np.full(fx.shape, 1e-6))
    for k in range(hm.n_joints):
        np.testing.assert_allclose(res.f[k], f[k + 2], atol=1e-5)
    np.testing.assert_allclose(res.tau, tau[6:], atol=1e-5)
    # posterior torque variances: positive and equal to S^T Sigma S from a dense inverse
    assert np.all(res.tau_var > 0)
    Sigma = np.linalg.inv(solver.last_information.toarray())
    for k in (0, 13, 47):
        i0 = 12 * solver.nb + 6 * k
        Sk = solver.S[k]
        assert res.tau_var[k] == pytest.approx(Sk @ Sigma[i0:i0 + 6, i0:i0 + 6] @ Sk, rel=1e-6)


def test_imu_at_rest_reads_plus_g_and_static_torques_match_rnea():
    hm = model("06")
    m, d = hm.model, hm.create_data()
    q = hm.configuration([0, 0, 1.0], [0, 0, 0, 1], np.zeros(hm.n_joints))
    zero = np.zeros(m.nv)
    pin.forwardKinematics(m, d, q, zero, zero)
    acc = _imu_readings(hm, d)
    # upright model: the pelvis IMU's proper acceleration is +9.81 along the world up axis
    R = d.oMi[hm.imus[0].joint_id].rotation @ hm.imus[0].joint_H_sensor.rotation
    np.testing.assert_allclose(R @ acc[0], [0, 0, 9.81], atol=1e-12)
    # standing on both feet, half the weight each (about each foot origin, so with a moment)
    est = Estimator(hm, EstimatorParams(payloads=()), mode="task2", session="NE")
    pin.framesForwardKinematics(m, d, q)
    com = pin.centerOfMass(m, d, q)
    W = np.array([0, 0, hm.total_mass * 9.81])
    cw = []
    for foot in ("LeftFoot", "RightFoot"):
        M = d.oMf[hm.link_frame_id(foot)]
        F = M.rotation.T @ (W / 2)
        lever = M.rotation.T @ (np.array([com[0], com[1], M.translation[2]]) - M.translation)
        cw.append(np.concatenate([F, np.cross(lever, F)]))
    frame = EstimatorFrame(base_pos=[0, 0, 1.0], base_quat_xyzw=[0, 0, 0, 1], base_twist=np.zeros(6),
                           base_acc=np.zeros(6), s=np.zeros(hm.n_joints), ds=np.zeros(hm.n_joints),
                           dds=np.zeros(hm.n_joints), imu_links=[i.link for i in hm.imus], imu_acc=acc,
                           contact_links=("LeftFoot", "RightFoot"), contact_wrenches=np.array(cw))
    r = est.estimate(frame)
    fv = pin.StdVec_Force()
    for i in range(m.njoints):
        fv.append(pin.Force.Zero())
    for foot, w in zip(("LeftFoot", "RightFoot"), cw):
        jid = hm.link_joint_id(foot)
        fv[jid] = pin.Force(fv[jid].vector + hm.joint_H_link(foot).act(pin.Force(w)).vector)
    tau = pin.rnea(m, d, q, zero, zero, fv)
    assert np.abs(tau[:6]).max() < 0.5  # feet balance the weight (CoM above the feet line)
    # the estimated proper accelerations reproduce the +g readings of all 17 IMUs
    assert r.relative_error["accelerometers"] < 1e-4
    tau_est = r.tau
    np.testing.assert_allclose(tau_est[hm.joint_indices(["jLeftShoulder_rotx", "jRightElbow_roty"])],
                               tau[6:][hm.joint_indices(["jLeftShoulder_rotx", "jRightElbow_roty"])], atol=1e-3)


def test_tree_solver_equals_sparse_lu_solver():
    """The tree elimination (production) and SuperLU on the assembled matrix give the same MAP,
    also with a missing IMU and a link without wrench measurement (infinite variance)."""
    from exo_estimation.estimation.task2_tree import TreeTask2Solver

    hm = model("08")
    q, v, a, fx, tau, d, f = _consistent_random_state(hm, 5)
    imus = hm.imus
    args = ([i.joint_id - 1 for i in imus], [i.joint_H_sensor.rotation for i in imus],
            [i.joint_H_sensor.translation for i in imus], EstimatorParams())
    sparse, tree = Task2Solver(hm, *args), TreeTask2Solver(hm, *args)
    kin = FrameKinematics(hm).update(q, v)
    w = np.ones(len(imus))
    w[4] = 0.0
    var = np.full(fx.shape, 1e-6)
    var[hm.link_joint_id("LeftFoot") - 1] = [0.059, 0.059, 0.036, 2.25e-3, 2.25e-3, 5.6e-4]
    var[hm.link_joint_id("LeftHand") - 1] = np.inf
    acc = _imu_readings(hm, d)
    r1 = sparse.solve(kin, v[6:], a[6:], acc, w, fx, var)
    r2 = tree.solve(kin, v[6:], a[6:], acc, w, fx, var)
    np.testing.assert_allclose(r2.d, r1.d, atol=1e-7 * np.abs(r1.d).max())
    np.testing.assert_allclose(r2.tau_var, r1.tau_var, rtol=1e-7)
    r3 = tree.solve(kin, v[6:], a[6:], acc, w, fx, var, want_var=False)
    np.testing.assert_allclose(r3.tau, r2.tau, atol=1e-9)


def test_without_shoes_the_ground_wrench_comes_from_the_centroidal_equations(tmp_path):
    """No shoes (ground_contacts = estimated): the total ground wrench is exact (six centroidal
    equations, every other wrench known), so every joint above the pelvis has the exact torque;
    the leg torques carry only the split between the feet (the CoM-projection rule vs the truth's
    split), and the frame is flagged as estimated contacts."""
    import dataclasses

    hm = model("01")
    case = generate_case(hm, 8, left_hand_support=False)
    P = EstimatorParams(ground_contacts="estimated", unknown_wrench_links=()).replace(payloads=case_payloads(case))
    est = Estimator(hm, P, mode="sot", session="WE")
    frames = [dataclasses.replace(f, contact_links=(), contact_wrenches=np.zeros((0, 6))) for f in case_frames(case)]
    res = [est.estimate(f) for f in frames]
    assert all(r.contact_source == "estimated" and set(r.feet_in_contact) == {"LeftFoot", "RightFoot"} for r in res)
    assert all("shoes" not in r.degraded for r in res)
    tau = np.array([r.tau for r in res])
    legs = [k for k, j in enumerate(hm.joint_names) if hm.body_area[j] in ("left_leg", "right_leg")]
    upper = [k for k in range(hm.n_joints) if k not in legs]
    err = tau - case["tau_true"]
    assert np.sqrt(np.mean(err[:, upper] ** 2)) < 1e-3
    # the two feet together take the true total ground wrench (world axes about the CoM)
    r0, f0 = res[0], frames[0]
    P_true = EstimatorParams().replace(payloads=case_payloads(case))
    truth = Estimator(hm, P_true, mode="sot", session="WE").estimate(list(case_frames(case))[0])
    feet = [r0.ext_wrench_links.index(f) for f in ("LeftFoot", "RightFoot")]
    k = est.kin
    from exo_estimation.estimation.task1 import centroidal_maps
    A = centroidal_maps(k.oR, k.op, k.data.com[0])
    bodies = [est.body_of(f, "x") for f in ("LeftFoot", "RightFoot")]
    tot_est = sum(A[b] @ r0.ext_wrenches[i] for b, i in zip(bodies, feet))
    tot_true = sum(A[b] @ truth.ext_wrenches[i] for b, i in zip(bodies, feet))
    np.testing.assert_allclose(tot_est, tot_true, atol=0.05)  # (Task 2 refines the feet within their variance)
    # an unknown hand cannot be estimated with the feet unknown too: said, not invented
    est2 = Estimator(hm, EstimatorParams(ground_contacts="estimated"), mode="sot", session="WE")
    with pytest.raises(NotIdentifiable, match="LeftHand"):
        est2.estimate(frames[0])


def _split_reference(W_g, com, soles, contact, min_vertical_force=10.0):
    """The numpy implementation of `split_ground_wrench` before 2026-12-17 (the reference of its
    Python-float rewrite): the module docstring's rule written on arrays."""
    def cross(a, b):
        return np.cross(a, b)
    contact = np.asarray(contact, dtype=bool)
    out = np.zeros((len(soles), 6))
    if not contact.any():
        return out
    floor_z = float(np.mean(soles[contact, 2]))
    F, M = W_g[:3], W_g[3:]

    def shares(point):
        w = np.zeros(len(soles))
        on = np.flatnonzero(contact)
        if len(on) == 1:
            w[on[0]] = 1.0
        elif len(on) >= 2:
            a, b = soles[on[0], :2], soles[on[1], :2]
            d = b - a
            r = 0.5 if d @ d < 1e-12 else float(np.clip((point[:2] - a) @ d / (d @ d), 0.0, 1.0))
            w[on[0]], w[on[1]] = 1.0 - r, r
        return w
    if W_g[2] < min_vertical_force or F[2] < 1e-6:
        w = shares(com)
        resid = M - sum(cross(soles[i] - com, w[i] * F) for i in range(len(soles)))
        for i in range(len(soles)):
            out[i] = np.r_[w[i] * F, cross(soles[i] - com, w[i] * F) + w[i] * resid]
        return out
    rz = floor_z - com[2]
    rx, ry = (rz * F[0] - M[1]) / F[2], (M[0] + rz * F[1]) / F[2]
    tau = M[2] - (rx * F[1] - ry * F[0])
    c_p = com + np.array([rx, ry, rz])
    w = shares(c_p)
    delta = c_p - w @ soles
    for i in range(len(soles)):
        if w[i]:
            f = w[i] * F
            out[i] = np.r_[f, cross(soles[i] + delta - com, f) + [0.0, 0.0, w[i] * tau]]
    return out


def test_split_ground_wrench_sums_to_the_total_and_follows_the_rule():
    """Random ground wrenches, CoM and sole positions, every contact pattern and both branches (a
    clear support, and a vertical force under min_vertical_force): the feet's wrenches sum to the
    total (about the CoM) whenever a foot touches, a foot in the air carries nothing, and each
    foot's wrench is the reference rule's (the former numpy code) to 1e-12."""
    from exo_estimation.estimation.ground_contact import split_ground_wrench

    rng = np.random.default_rng(7)
    for k in range(200):
        com = rng.normal(size=3) * 0.1 + [0.0, 0.0, 1.0]
        soles = np.array([[0.05, 0.1, 0.0], [-0.05, -0.1, 0.0]]) + rng.normal(size=(2, 3)) * 0.03
        W = np.r_[rng.normal(size=2) * 20, (700.0 if k % 2 else 5.0) + rng.normal() * 3, rng.normal(size=3) * 30]
        for contact in ((True, True), (True, False), (False, True), (False, False)):
            got = split_ground_wrench(W, com, soles, contact)
            np.testing.assert_allclose(got, _split_reference(W, com, soles, contact), rtol=0, atol=1e-12)
            if any(contact):
                np.testing.assert_allclose(got.sum(axis=0), W, atol=1e-9)
            for i, c in enumerate(contact):
                if not c:
                    assert not got[i].any()


def test_ground_contact_rules():
    from exo_estimation.estimation.ground_contact import ContactDetector, foot_shares

    soles = np.array([[0.0, 0.1, 0.0], [0.0, -0.1, 0.0]])
    np.testing.assert_allclose(foot_shares(np.array([0.0, 0.0, 1.0]), soles, (True, True)), [0.5, 0.5])
    np.testing.assert_allclose(foot_shares(np.array([0.0, 0.05, 1.0]), soles, (True, True)), [0.75, 0.25])
    np.testing.assert_allclose(foot_shares(np.array([0.0, 0.3, 1.0]), soles, (True, True)), [1.0, 0.0])
    np.testing.assert_allclose(foot_shares(np.array([0.0, 0.0, 1.0]), soles, (False, True)), [0.0, 1.0])
    np.testing.assert_allclose(foot_shares(np.array([0.0, 0.0, 1.0]), soles, (False, False)), [0.0, 0.0])
    d = ContactDetector(height_tol=0.03, speed_tol=0.3)
    assert d.update(0.0, soles) == (True, True)
    lifted = soles + [[0.0, 0.0, 0.10], [0.0, 0.0, 0.0]]
    assert d.update(1.0, lifted) == (False, True)  # 10 cm up
    swing = soles + [[0.5, 0.0, 0.0], [0.0, 0.0, 0.0]]
    assert d.update(1.1, swing) == (False, True)   # on the floor but moving at 5 m/s

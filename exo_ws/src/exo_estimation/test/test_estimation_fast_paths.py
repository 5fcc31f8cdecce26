"""The per-frame fast paths of the estimator against independent references.

- `FrameKinematics` (Rodrigues + pointer doubling for the placements, twists from the world
  Jacobian) against Pinocchio's own `oMi`, `liMi` and `v`, on the fast path and on the generic
  fallback;
- the tree solver (f_ext and s_ddot integrated out, accelerometer information cached per IMU
  pattern, fused covariance recursion) against the assembled sparse LU solver (`task2`) when the
  IMU pattern changes from frame to frame and back;
- the accelerometer prediction (bias reused from the last solve) against the reference solver's
  after the kinematics moved on.
"""
from __future__ import annotations

import os

import numpy as np
import pinocchio as pin
import pytest

from exo_estimation.estimation import kinematics_kernels
from exo_estimation.estimation.kinematics_terms import FrameKinematics
from exo_estimation.estimation.params import EstimatorParams
from exo_estimation.estimation.task2 import Task2Solver
from exo_estimation.estimation.task2_tree import TreeTask2Solver
from exo_estimation.model.human_model import HumanModel
from exo_estimation.model.resolve import project_urdf

URDF = str(project_urdf("exoSubject03"))


@pytest.fixture(scope="module")
def hm() -> HumanModel:
    return HumanModel.from_urdf(URDF)


def _random_state(m, rng):
    q = pin.randomConfiguration(m, -1.5 * np.ones(m.nq), 1.5 * np.ones(m.nq))
    return q, rng.normal(size=m.nv), rng.normal(size=m.nv)


def _kinematics(hm, variant: str) -> FrameKinematics:
    """FrameKinematics on its compiled fast path, its numpy fast path or the generic fallback."""
    kin = FrameKinematics(hm)
    assert kin._fast  # the IIT models only have revolute x/y/z joints
    assert kin.compiled == kinematics_kernels.available()
    if variant == "compiled" and not kin.compiled:
        pytest.skip("Numba is not in use")
    kin.use_compiled(variant == "compiled")
    kin._fast = variant != "generic"
    return kin


VARIANTS = ["compiled", "numpy", "generic"]


@pytest.mark.parametrize("variant", VARIANTS)
def test_frame_kinematics_matches_pinocchio(hm, variant):
    m = hm.model
    kin = _kinematics(hm, variant)
    ref = m.createData()
    rng = np.random.default_rng(3)
    for _ in range(3):
        q, v, a = _random_state(m, rng)
        kin.update(q, v, a, centroidal=True)
        pin.forwardKinematics(m, ref, q, v)
        oM = np.array([M.homogeneous for M in ref.oMi])[1:]
        lM = np.array([M.homogeneous for M in ref.liMi])[2:]
        vb = np.array([x.vector for x in ref.v])[1:]
        np.testing.assert_allclose(kin.oR, oM[:, :3, :3], atol=1e-12)
        np.testing.assert_allclose(kin.op, oM[:, :3, 3], atol=1e-12)
        np.testing.assert_allclose(kin.R_lp, lM[:, :3, :3], atol=1e-12)
        np.testing.assert_allclose(kin.p_lp, lM[:, :3, 3], atol=1e-12)
        np.testing.assert_allclose(kin.v, vb, atol=1e-11)


@pytest.mark.parametrize("variant", VARIANTS)
def test_placements_are_those_of_update_batch_bit_for_bit(hm, variant):
    """`placements` (position-only forward kinematics, what `exo reestimate` detects the ground
    contacts with) gives exactly the oR, op of `update_batch` with velocities and accelerations
    (what the estimator detects them with), frame by frame and in a batch; and Pinocchio's oMi."""
    m = hm.model
    kin = _kinematics(hm, variant)
    rng = np.random.default_rng(5)
    states = [_random_state(m, rng) for _ in range(4)]
    Q, V, A = (np.array(x) for x in zip(*states))
    kb = kin.update_batch(Q, V, A, centroidal=True)
    oR, op = kin.placements(Q)
    assert np.array_equal(oR, kb.oR) and np.array_equal(op, kb.op)
    oR1, op1 = kin.placements(Q[2:3])
    assert np.array_equal(oR1[0], kb.oR[2]) and np.array_equal(op1[0], kb.op[2])
    ref = m.createData()
    pin.forwardKinematics(m, ref, Q[1])
    np.testing.assert_allclose(op[1], np.array([M.translation for M in ref.oMi])[1:], atol=1e-12)


def test_compiled_kinematics_equal_the_numpy_path_in_a_batch(hm):
    """The compiled pass down the tree and numpy's batched products (pointer doubling) give the
    same terms to rounding, frame by frame in a batch of 48 (the chunks of `exo reestimate`)."""
    m = hm.model
    kin = _kinematics(hm, "compiled")
    rng = np.random.default_rng(11)
    Q, V, A = (np.array(x) for x in zip(*[_random_state(m, rng) for _ in range(48)]))
    a = kin.update_batch(Q, V, A, centroidal=True)
    kin.use_compiled(False)
    b = kin.update_batch(Q, V, A, centroidal=True)
    for name in ("R_lp", "p_lp", "oR", "op", "v", "com", "dhg"):
        x, y = getattr(a, name), getattr(b, name)
        assert x.shape == y.shape
        assert np.max(np.abs(x - y)) <= 1e-13 * max(1.0, np.max(np.abs(y))), name


def test_sole_points_are_what_the_contact_detector_is_given(monkeypatch):
    """`Estimator.sole_points` of a frame equals, bit for bit, the soles the estimator hands its own
    `ContactDetector` when it solves that frame in a batch (estimated ground contacts)."""
    from exo_estimation.estimation import ground_contact
    from exo_estimation.estimation.case_generator import generate_case
    from exo_estimation.estimation.case_io import case_frames
    from exo_estimation.estimation.estimator import Estimator

    hm = HumanModel.from_urdf(URDF)
    est = Estimator(hm, EstimatorParams().replace(ground_contacts="estimated", unknown_wrench_links=()),
                    session="NE")
    frames = list(case_frames(generate_case(hm, 5, left_hand_support=False)))
    for f in frames:
        f.contact_links, f.contact_wrenches = (), np.zeros((0, 6))
    seen = []
    orig = ground_contact.ContactDetector.update
    monkeypatch.setattr(ground_contact.ContactDetector, "update",
                        lambda self, t, soles: seen.append(np.array(soles)) or orig(self, t, soles))
    out = est.estimate_batch(frames)
    assert all(not isinstance(r, Exception) for r in out) and len(seen) == len(frames)
    for f, soles in zip(frames, seen):
        assert np.array_equal(est.sole_points(f), soles)


def test_tree_solver_follows_imu_pattern_changes(hm):
    imus = hm.imus
    args = ([i.joint_id - 1 for i in imus], [i.joint_H_sensor.rotation for i in imus],
            [i.joint_H_sensor.translation for i in imus], EstimatorParams())
    sparse, tree = Task2Solver(hm, *args), TreeTask2Solver(hm, *args)
    m = hm.model
    rng = np.random.default_rng(11)
    nb, K = m.njoints - 1, len(imus)
    kin = FrameKinematics(hm)
    patterns = [np.ones(K), np.r_[0.0, np.ones(K - 1)], np.ones(K), np.r_[np.ones(K - 2), 0.0, 0.0]]
    for w in patterns:
        q, v, a = _random_state(m, rng)
        kin.update(q, v)
        acc = rng.normal(size=(K, 3)) + [0, 0, 9.81]
        Y = rng.normal(size=(nb, 6))
        V = np.full((nb, 6), 1e-6)
        V[3] = np.inf
        V[7] = [0.059, 0.059, 0.036, 2.25e-3, 2.25e-3, 5.6e-4]
        r1 = sparse.solve(kin, v[6:], a[6:], acc, w, Y, V)
        r2 = tree.solve(kin, v[6:], a[6:], acc, w, Y, V)
        np.testing.assert_allclose(r2.d, r1.d, atol=1e-9 * np.abs(r1.d).max())
        np.testing.assert_allclose(r2.tau_var, r1.tau_var, rtol=1e-8)
        # prediction with the bias of this solve == the reference's from scratch
        np.testing.assert_allclose(tree.predicted_imu(kin, r2.alpha), sparse.predicted_imu(kin, r2.alpha),
                                   atol=1e-12)
    # the kinematics moved on without a solve: the cached bias must not be reused
    q, v, _ = _random_state(m, rng)
    kin.update(q, v)
    alpha = rng.normal(size=(nb, 6))
    np.testing.assert_allclose(tree.predicted_imu(kin, alpha), sparse.predicted_imu(kin, alpha), atol=1e-12)


@pytest.mark.parametrize("want_var", [True, False])
def test_compiled_tree_loops_equal_numpy_loops_and_sparse_reference(hm, want_var):
    """The Numba elimination/back-substitution (task2_kernels) against the batched numpy loops
    and the assembled sparse solver, on a frame with a missing IMU and an unmeasured link."""
    from exo_estimation.estimation import task2_kernels
    if not task2_kernels.available():
        pytest.skip("numba disabled (EXO_NO_NUMBA)")
    imus = hm.imus
    args = ([i.joint_id - 1 for i in imus], [i.joint_H_sensor.rotation for i in imus],
            [i.joint_H_sensor.translation for i in imus], EstimatorParams())
    sparse, tree = Task2Solver(hm, *args), TreeTask2Solver(hm, *args)
    assert tree.use_kernels
    m = hm.model
    rng = np.random.default_rng(5)
    nb, K = m.njoints - 1, len(imus)
    kin = FrameKinematics(hm)
    q, v, a = _random_state(m, rng)
    kin.update(q, v)
    acc = rng.normal(size=(K, 3)) + [0, 0, 9.81]
    w = np.r_[0.0, np.ones(K - 1)]
    Y = rng.normal(size=(nb, 6))
    V = np.full((nb, 6), 1e-6)
    V[5] = np.inf
    compiled = tree.solve(kin, v[6:], a[6:], acc, w, Y, V, want_var=want_var)
    tree.use_kernels = False
    batched = tree.solve(kin, v[6:], a[6:], acc, w, Y, V, want_var=want_var)
    ref = sparse.solve(kin, v[6:], a[6:], acc, w, Y, V)
    scale = np.abs(ref.d).max()
    np.testing.assert_allclose(compiled.d, batched.d, atol=1e-12 * scale)
    np.testing.assert_allclose(compiled.d, ref.d, atol=1e-9 * scale)
    if want_var:
        np.testing.assert_allclose(compiled.tau_var, batched.tau_var, rtol=1e-9)
        np.testing.assert_allclose(compiled.tau_var, ref.tau_var, rtol=1e-8)
    else:
        assert compiled.tau_var is None and batched.tau_var is None


def test_compiled_cholesky_inverse_is_the_inverse_whole_and_symmetric():
    """`task2_kernels._cholesky_inverse` (the marginal covariances of the variance path) against
    numpy's inverse, for every block size the solver meets (1 to 24), in a larger work array."""
    from exo_estimation.estimation import task2_kernels
    if not task2_kernels.available():
        pytest.skip("numba disabled (EXO_NO_NUMBA)")
    rng = np.random.default_rng(11)
    for n in range(1, 25):
        A = rng.normal(size=(n, n))
        A = A @ A.T + n * np.eye(n)
        C, Li, Y = np.zeros((24, 24)), np.full((24, 24), np.nan), np.full((24, 24), np.nan)
        C[:n, :n] = A
        task2_kernels._cholesky(C, n)
        task2_kernels._cholesky_inverse(C, Li, n, Y)
        np.testing.assert_allclose(Li[:n, :n], np.linalg.inv(A), rtol=1e-12, atol=1e-14)
        assert np.array_equal(Li[:n, :n], Li[:n, :n].T)
        assert np.isnan(Li[n:, :]).all() and np.isnan(Li[:, n:]).all()  # nothing outside the block


def test_compiled_tree_loops_report_an_indefinite_system(hm):
    """Negative accelerometer weights make the information blocks indefinite: the Cholesky of
    the compiled loops fails and the solver raises instead of returning a number."""
    from exo_estimation.errors import MeasurementError
    from exo_estimation.estimation import task2_kernels
    if not task2_kernels.available():
        pytest.skip("numba disabled (EXO_NO_NUMBA)")
    imus = hm.imus
    tree = TreeTask2Solver(hm, [i.joint_id - 1 for i in imus], [i.joint_H_sensor.rotation for i in imus],
                           [i.joint_H_sensor.translation for i in imus], EstimatorParams())
    m = hm.model
    rng = np.random.default_rng(7)
    kin = FrameKinematics(hm)
    q, v, a = _random_state(m, rng)
    kin.update(q, v)
    nb, K = m.njoints - 1, len(imus)
    with pytest.raises(MeasurementError, match="not positive definite"):
        tree.solve(kin, v[6:], a[6:], rng.normal(size=(K, 3)), np.full(K, -1e6), rng.normal(size=(nb, 6)),
                   np.full((nb, 6), 1e-6))


@pytest.mark.parametrize("mode,session", [("sot", "WE"), ("task2", "NE")])
def test_batch_of_frames_equals_frame_by_frame(hm, mode, session):
    """`Estimator.estimate_batch` (what `exo reestimate` runs) gives every frame the same bits as
    `Estimator.estimate` (what the torque_estimator node runs), whatever the batch holds: frames
    of different structure (an IMU missing, the exo absent) and a frame that cannot be estimated
    (a NaN) keep their place; the other frames are untouched by it."""
    import dataclasses

    from exo_estimation.errors import MeasurementError
    from exo_estimation.estimation.case_generator import generate_case
    from exo_estimation.estimation.case_io import case_frames, case_payloads
    from exo_estimation.estimation.estimator import Estimator

    case = generate_case(hm, 12)
    est = Estimator(hm, EstimatorParams().replace(payloads=case_payloads(case)), mode=mode, session=session)
    frames = list(case_frames(case))
    frames[3] = dataclasses.replace(frames[3], imu_links=tuple(frames[3].imu_links)[1:], imu_acc=frames[3].imu_acc[1:])
    frames[5] = dataclasses.replace(frames[5], s=np.where(np.arange(len(frames[5].s)) == 2, np.nan, frames[5].s))
    frames[7] = dataclasses.replace(frames[7], exo_links=(), exo_forces=np.zeros((0, 3)), exo_points=np.zeros((0, 3)),
                                    exo_wrenches=None)
    batch = est.estimate_batch(frames)
    assert isinstance(batch[5], MeasurementError) and batch[5].field == "s"
    with pytest.raises(MeasurementError):
        est.estimate(frames[5])
    for k, f in enumerate(frames):
        if k == 5:
            continue
        one = est.estimate(f)
        b = batch[k]
        assert b.degraded == one.degraded
        for name in ("tau", "tau_var", "ext_wrenches", "joint_wrenches"):
            assert np.array_equal(getattr(b, name), getattr(one, name)), (k, name)
        assert b.effort_area == one.effort_area and b.effort_whole_body == one.effort_whole_body
        assert np.array_equal(list(b.relative_error.values()), list(one.relative_error.values()), equal_nan=True)
        assert b.task1_wrenches.keys() == one.task1_wrenches.keys()
        assert all(np.array_equal(b.task1_wrenches[u], one.task1_wrenches[u]) for u in one.task1_wrenches)
    assert "accelerometers" in batch[3].degraded
    assert session == "NE" or "exo" in batch[7].degraded

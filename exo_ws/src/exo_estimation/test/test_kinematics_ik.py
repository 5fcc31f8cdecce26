"""IK, gyro-consistent joint rates and the acceleration filters, against the model's forward kinematics."""
import numpy as np
import pinocchio as pin
import pytest

from exo_estimation.errors import MeasurementError
from exo_estimation.ingest import fake_mvn
from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES
from exo_estimation.kinematics.filters import CausalDifferentiator, zero_phase_derivative
from exo_estimation.kinematics.ik import SegmentIK
from exo_estimation.kinematics.link_frames import log3_batch
from exo_estimation.kinematics.state_tracker import HumanStateTracker
from exo_estimation.model.human_model import HumanModel
from exo_estimation.model.resolve import project_urdf

URDF = str(project_urdf("exoSubject05"))


@pytest.fixture(scope="module")
def model():
    return HumanModel.from_urdf(URDF)


@pytest.fixture(scope="module")
def motion(model):
    return list(fake_mvn.builtin_motion(model, 120.0, 0.5))


def test_log3_batch_matches_pinocchio():
    rng = np.random.default_rng(0)
    R = np.array([pin.exp3(rng.normal(size=3) * s) for s in (1e-9, 1e-3, 0.5, 2.0, 3.14159)])
    assert np.allclose(log3_batch(R), [pin.log3(r) for r in R], atol=1e-9)


def test_log3_batch_uniform_stacks_match_pinocchio():
    """All-small and all-large stacks take the batch's uniform branches."""
    rng = np.random.default_rng(1)
    for scale in (1e-8, 1.0):
        R = np.array([pin.exp3(rng.normal(size=3) * scale) for _ in range(6)])
        assert np.allclose(log3_batch(R), [pin.log3(r) for r in R], atol=1e-12)


def test_rotation_matrices_match_pinocchio_and_normalize():
    from exo_estimation.ingest.imu_from_mvn import rotation_matrices, world_angular_velocities
    from exo_estimation.ingest.imu_from_mvn import ImuFrameData
    rng = np.random.default_rng(2)
    q = rng.normal(size=(7, 4))
    unit = q / np.linalg.norm(q, axis=1)[:, None]
    ref = np.array([pin.Quaternion(u[3], u[0], u[1], u[2]).toRotationMatrix() for u in unit])
    assert np.allclose(rotation_matrices(unit), ref, atol=1e-15)
    assert np.allclose(rotation_matrices(3.0 * q, normalize=True), ref, atol=1e-14)
    w = rng.normal(size=(7, 3))
    f = ImuFrameData(0, tuple("abcdefg"), tuple("ABCDEFG"), unit, w, np.zeros((7, 3)))
    got = world_angular_velocities(f)
    assert list(got) == list("ABCDEFG")
    assert np.allclose(np.array(list(got.values())), np.einsum("kij,kj->ki", ref, w), atol=1e-14)


def test_ik_recovers_the_joint_angles_from_cold_start(model, motion):
    _, q, v, a = motion[10]
    f = fake_mvn.frame_from_model(model, q, v, a)
    r = SegmentIK(model).solve(f.position[0], f.orientation_xyzw)
    assert r.converged
    assert np.max(np.abs(r.q[7:] - q[7:])) < 1e-7
    assert np.allclose(r.q[:3], q[:3]) and abs(abs(np.dot(r.q[3:7], q[3:7])) - 1) < 1e-12


def test_ik_respects_joint_limits(model, motion):
    _, q, v, a = motion[0]
    q = q.copy()
    k = model.joint_indices(["jRightKnee_roty"])[0]
    q[7 + k] = model.joint_upper_limits()[k] + 0.3   # measured pose beyond the limit
    f = fake_mvn.frame_from_model(model, q, v, a)
    r = SegmentIK(model).solve(f.position[0], f.orientation_xyzw)
    assert np.all(r.q[7:] <= model.joint_upper_limits() + 1e-12) and np.all(r.q[7:] >= model.joint_lower_limits() - 1e-12)
    assert r.q[7 + k] == pytest.approx(model.joint_upper_limits()[k])


def test_calibration_rotation_maps_segment_to_link_frames(model, motion):
    _, q, v, a = motion[5]
    f = fake_mvn.frame_from_model(model, q, v, a)
    C = {s: pin.rpy.rpyToMatrix(0.1 * k, -0.05, 0.02 * k) for k, s in enumerate(SEGMENT_NAMES)}
    # a suit whose segment frames are rotated: W_R_seg = W_R_link C^T
    from exo_estimation.ingest.imu_from_mvn import rotation_matrices
    R = rotation_matrices(f.orientation_xyzw)
    seg_q = np.array([pin.Quaternion(R[k] @ C[s].T).coeffs() for k, s in enumerate(SEGMENT_NAMES)])
    r = SegmentIK(model, segment_R_link=C).solve(f.position[0], seg_q)
    assert np.max(np.abs(r.q[7:] - q[7:])) < 1e-7
    with pytest.raises(MeasurementError, match="orientations"):
        SegmentIK(model).solve(f.position[0], seg_q[:5])


def test_tracker_velocities_match_and_accelerations_have_the_documented_delay(model, motion):
    tr = HumanStateTracker(model, SEGMENT_NAMES, rate_hz=120.0, window=5)
    out = []
    for t, q, v, a in motion:
        f = fake_mvn.frame_from_model(model, q, v, a)
        om = dict(zip(SEGMENT_NAMES, f.angular_velocity))
        out.append(tr.update(t, f.position, f.orientation_xyzw, f.velocity[0], om))
    k = 2  # (5 - 1) / 2 samples
    assert out[0].filter_delay == pytest.approx(k / 120.0)
    for s, (t, q, v, a) in zip(out, motion):
        assert np.max(np.abs(s.position - q[7:])) < 1e-6
        assert np.max(np.abs(s.nu - v)) < 1e-6
    err = np.array([out[i].acceleration - motion[i - k][3][6:] for i in range(10, len(motion))])
    scale = np.max(np.abs([m[3][6:] for m in motion]))
    assert np.max(np.abs(err)) < 0.02 * scale   # LS slope of a sinusoid: O(w^2 h^2) error
    wrong = np.array([out[i].acceleration - motion[i][3][6:] for i in range(10, len(motion))])
    assert np.max(np.abs(wrong)) > 5 * np.max(np.abs(err))  # the delay is real


def test_causal_differentiator_is_exact_for_quadratics_at_the_window_centre():
    d = CausalDifferentiator(5, 100.0)
    t = np.arange(20) / 100.0
    x = 3.0 + 2.0 * t - 4.0 * t**2
    out = [d.update(ti, np.array([xi])) for ti, xi in zip(t, x)]
    assert out[-1][0] == pytest.approx(2.0 - 8.0 * (t[-1] - d.delay), abs=1e-9)
    with pytest.raises(MeasurementError, match="stamp"):
        d.update(t[-1], np.array([0.0]))


def test_zero_phase_derivative_has_no_delay():
    t = np.arange(0, 4, 1 / 240.0)
    x = np.sin(2 * np.pi * 1.0 * t)
    dx = zero_phase_derivative(t, x, cutoff_hz=10.0)
    inner = slice(100, -100)
    assert np.max(np.abs(dx[inner] - 2 * np.pi * np.cos(2 * np.pi * t[inner]))) < 0.01


def test_offline_states_have_zero_phase_accelerations(model):
    from exo_estimation.kinematics.offline import offline_states
    motion = list(fake_mvn.builtin_motion(model, 120.0, 4.0))
    frames = [fake_mvn.frame_from_model(model, q, v, a) for _, q, v, a in motion]
    states = offline_states(model, [m[0] for m in motion], frames, cutoff_hz=20.0)
    inner = range(60, len(motion) - 60)
    err = np.array([states[i].acceleration - motion[i][3][6:] for i in inner])
    scale = np.max(np.abs([m[3][6:] for m in motion]))
    assert states[0].filter_delay == 0.0
    assert np.max(np.abs(err)) < 0.01 * scale  # no delay: compared at the same instant


# ------------------------------------------------------------------ the per-articulation fit
def _frame_of(model, q):
    from exo_estimation.ingest import fake_mvn
    return fake_mvn.frame_from_model(model, q, np.zeros(model.nv), np.zeros(model.nv))


def test_a_segment_beyond_a_limit_keeps_its_residual_and_does_not_drag_its_parents(model, motion):
    """The right wrist bent 40 deg beyond its limit: the hand carries the residual, the elbow and
    the shoulder are the measured ones (the whole-body least squares moved them)."""
    _, q, _, _ = motion[3]
    q = q.copy()
    k = model.joint_indices(["jRightWrist_rotx"])[0]
    q[7 + k] = model.joint_lower_limits()[k] - np.radians(40)
    f = _frame_of(model, q)
    r = SegmentIK(model).solve(f.position[0], f.orientation_xyzw)
    arm = model.joint_indices(["jRightC7Shoulder_rotx", "jRightShoulder_rotx", "jRightShoulder_roty",
                               "jRightShoulder_rotz", "jRightElbow_roty", "jRightElbow_rotz"])
    assert np.max(np.abs(r.q[7 + arm] - q[7 + arm])) < 1e-7
    assert r.q[7 + k] == pytest.approx(model.joint_lower_limits()[k])
    hand = SegmentIK(model).fitted.index("RightHand")
    assert np.degrees(r.segment_residual_rad[hand]) == pytest.approx(40.0, abs=0.5)
    assert r.converged and r.at_limit >= 1


def test_each_articulation_reaches_the_bounded_optimum_of_scipy(model, motion):
    """Noisy, partly unreachable targets: every articulation's angles equal scipy's bounded
    least squares (trust region reflective) of the same objective, given the fitted parent."""
    from scipy.optimize import least_squares

    rng = np.random.default_rng(7)
    _, q, _, _ = motion[7]
    f = _frame_of(model, q)
    quats = np.array([pin.Quaternion(pin.Quaternion(x[3], *x[:3]).toRotationMatrix()
                                     @ pin.exp3(rng.normal(scale=0.15, size=3))).coeffs() for x in f.orientation_xyzw])
    ik = SegmentIK(model)
    r = ik.solve(f.position[0], quats)
    d = model.create_data()
    pin.framesForwardKinematics(model.model, d, r.q)
    targets = ik.link_rotations(quats)
    for a, seg in enumerate(ik.fitted):
        j0, k = int(ik._j0[a]), int(ik._k[a])
        parent = SEGMENT_NAMES[ik.base_index] if ik._parent[a] < 0 else ik.fitted[ik._parent[a]]
        row = ik.segments.index(seg)

        def residual(x, j0=j0, k=k, row=row):
            qq = r.q.copy()
            qq[7 + j0:7 + j0 + k] = x
            dd = model.create_data()
            pin.framesForwardKinematics(model.model, dd, qq)
            e = pin.log3(dd.oMf[model.link_frame_id(seg)].rotation.T @ targets[row])
            return np.sqrt(ik.w[a]) * e

        x0 = r.q[7 + j0:7 + j0 + k]
        lo, hi = model.joint_lower_limits()[j0:j0 + k], model.joint_upper_limits()[j0:j0 + k]
        ref = least_squares(residual, np.clip(x0 + 0.05, lo, hi), bounds=(lo, hi), xtol=1e-14, ftol=1e-14, gtol=1e-14)
        assert 0.5 * np.sum(residual(x0) ** 2) <= ref.cost + 1e-10, (seg, parent)
        assert np.max(np.abs(x0 - ref.x)) < 1e-5, seg


def test_compiled_kernel_equals_its_python_source(model, motion):
    from exo_estimation.kinematics import ik_kernels
    if not ik_kernels.available():
        pytest.skip("numba disabled: only the Python path runs")
    _, q, _, _ = motion[11]
    f = _frame_of(model, q)
    ik = SegmentIK(model)
    args = lambda s, out: (np.ascontiguousarray(f.orientation_xyzw), np.ascontiguousarray(f.position), True,  # noqa: E731
                           ik.seg_R_link, ik.base_index, ik.fitted_rows, ik._base_R_link, ik._base_t_link, ik._parent,
                           ik._j0, ik._k, ik._pre, ik._mid, ik._post, ik._axes, ik._euler, ik.w, ik.lower, ik.upper, s,
                           30, 1e-9, True, 1e-2, ik._dir_from, ik._dir_to, ik._dir_offset, *out)
    outs = []
    for fn in (ik_kernels.solve_frame, ik_kernels.solve_frame.py_func):
        m = len(ik.fitted)
        s = np.zeros(model.n_joints)
        out = (np.zeros(7), np.zeros((m, 3, 3)), np.zeros(m), np.zeros(m), np.zeros((m, 2), dtype=np.int64),
               np.zeros(m, dtype=np.bool_), np.zeros(len(ik.directed)))
        assert fn(*args(s, out)) == 0
        outs.append((s, out))
    assert np.allclose(outs[0][0], outs[1][0], atol=1e-12) and np.allclose(outs[0][0], q[7:], atol=1e-7)
    assert np.allclose(outs[0][1][0], outs[1][1][0], atol=1e-12)


def test_frames_are_flagged_for_a_wrong_calibration_and_an_unreachable_segment(model, motion):
    """The tracker flags (never silently uses) a frame whose segments point away from their
    measured children (arms in another frame convention) or whose residual is too large."""
    _, q, _, _ = motion[2]
    f = _frame_of(model, q)
    tr = HumanStateTracker(model, SEGMENT_NAMES, 120.0)
    ok = tr.update(0.0, f.position, f.orientation_xyzw)
    assert not ok.ik_flagged and ok.ik_converged and ok.ik_segment_residual_rad.max() < 1e-6
    R = np.array([pin.Quaternion(x[3], *x[:3]).toRotationMatrix() for x in f.orientation_xyzw])
    wrong = R.copy()
    for s in ("RightUpperArm", "RightForeArm", "RightHand"):  # an ISB-like arm frame: hanging = identity
        wrong[SEGMENT_NAMES.index(s)] = R[SEGMENT_NAMES.index(s)] @ pin.rpy.rpyToMatrix(-np.pi / 2, 0, 0)
    bad = tr.update(1 / 120, f.position, np.array([pin.Quaternion(m).coeffs() for m in wrong]))
    assert bad.ik_flagged and "RightUpperArm" in bad.ik_flag_reason and "calibration" in bad.ik_flag_reason
    q2 = q.copy()
    k = model.joint_indices(["jLeftKnee_roty"])[0]
    q2[7 + k] = model.joint_lower_limits()[k] - np.radians(60)   # knee hyper-extended by 60 deg
    f2 = _frame_of(model, q2)
    tr2 = HumanStateTracker(model, SEGMENT_NAMES, 120.0, residual_threshold_deg=45.0, direction_threshold_deg=90.0)
    st = tr2.update(0.0, f2.position, f2.orientation_xyzw)
    assert st.ik_flagged and "LeftLowerLeg: IK residual above 45 deg" in st.ik_flag_reason

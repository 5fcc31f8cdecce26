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

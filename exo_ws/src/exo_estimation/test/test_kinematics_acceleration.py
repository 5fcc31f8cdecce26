"""Accelerations (and rates) from the streamed segment kinematics, against Pinocchio forward kinematics."""
from exo_estimation.model.resolve import project_urdf
import numpy as np
import pinocchio as pin
import pytest

from exo_estimation.errors import MeasurementError
from exo_estimation.ingest import fake_mvn
from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES
from exo_estimation.kinematics.acceleration import SegmentAccelerationSolver
from exo_estimation.kinematics.state_tracker import HumanStateTracker
from exo_estimation.model.human_model import HumanModel

URDF = str(project_urdf("exoSubject05"))


@pytest.fixture(scope="module")
def model():
    return HumanModel.from_urdf(URDF)


def _random_state(model, seed, spread=(0.2, 0.8)):
    """A random state with a moving, rotating base (so the classical/spatial terms are not 0);
    joint angles uniform over `spread` of their range."""
    rng = np.random.default_rng(seed)
    pm = model.model
    q = pin.neutral(pm)
    q[:3] = rng.normal(size=3)
    q[3:7] = pin.Quaternion(pin.exp3(rng.normal(size=3))).coeffs()
    lo, hi = model.joint_lower_limits(), model.joint_upper_limits()
    q[7:] = lo + (hi - lo) * rng.uniform(*spread, size=len(lo))
    return q, rng.normal(size=pm.nv), rng.normal(size=pm.nv)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_accelerations_from_exact_segment_kinematics(model, seed):
    q, v, a = _random_state(model, seed)
    f = fake_mvn.frame_from_model(model, q, v, a)  # Pinocchio FK: classical linear, angular acc (world)
    got = SegmentAccelerationSolver(model, SEGMENT_NAMES).solve(q, v, f.acceleration[0], f.angular_acceleration)
    assert np.max(np.abs(got - a)) < 1e-9
    # the classical/spatial difference matters: without the omega x v term the base is off
    assert np.max(np.abs(model.model.frames[1].placement.rotation @ np.cross(v[3:6], v[:3]))) > 1e-2


@pytest.mark.parametrize("seed", [3, 4])
def test_tracker_recovers_q_v_a_at_the_same_stamp(model, seed):
    # nearer the mid-range: a cold-started IK (from the neutral pose) can stall in a local minimum
    # for a pose far from it; tracking warm-starts from the previous frame
    q, v, a = _random_state(model, seed, (0.4, 0.6))
    f = fake_mvn.frame_from_model(model, q, v, a)
    tr = HumanStateTracker(model, SEGMENT_NAMES, 240.0, 5, ik_tol=1e-12)
    tr.ik.step_tol = 0.0  # converge fully (the live default stops at O(h^2) ~ 1e-8 rad)
    st = tr.update(0.0, f.position, f.orientation_xyzw, f.velocity[0], dict(zip(SEGMENT_NAMES, f.angular_velocity)),
                   f.acceleration[0], f.angular_acceleration)
    assert st.acceleration_source == "segments" and st.filter_delay == 0.0
    assert np.max(np.abs(pin.difference(model.model, q, st.q))) < 1e-9
    assert np.max(np.abs(st.nu - v)) < 1e-9
    assert np.max(np.abs(np.concatenate([st.base_acceleration, st.acceleration]) - a)) < 1e-9


def test_tracker_falls_back_on_the_filter_per_frame(model):
    motion = list(fake_mvn.builtin_motion(model, 120.0, 0.2))
    tr = HumanStateTracker(model, SEGMENT_NAMES, 120.0, 5)
    filt = HumanStateTracker(model, SEGMENT_NAMES, 120.0, 5, acceleration_source="filter")
    for k, (t, q, v, a) in enumerate(motion):
        f = fake_mvn.frame_from_model(model, q, v, a)
        om = dict(zip(SEGMENT_NAMES, f.angular_velocity))
        acc = (f.acceleration[0], f.angular_acceleration) if k % 3 else (None, None)
        s = tr.update(t, f.position, f.orientation_xyzw, f.velocity[0], om, *acc)
        r = filt.update(t, f.position, f.orientation_xyzw, f.velocity[0], om, f.acceleration[0], f.angular_acceleration)
        assert r.acceleration_source == "filter" and r.filter_delay == pytest.approx(2 / 120.0)
        if k % 3:
            assert s.acceleration_source == "segments" and s.filter_delay == 0.0
            assert np.max(np.abs(s.acceleration - a[6:])) < 1e-6
        else:  # the filter's window is fed on every frame: same output as the filter-only tracker
            assert s.acceleration_source == "filter" and s.filter_delay == pytest.approx(2 / 120.0)
            assert np.allclose(s.acceleration, r.acceleration, atol=1e-9)


def test_bad_input_names_the_field(model):
    q, v, a = _random_state(model, 5)
    f = fake_mvn.frame_from_model(model, q, v, a)
    s = SegmentAccelerationSolver(model, SEGMENT_NAMES)
    with pytest.raises(MeasurementError, match="angular_acceleration"):
        s.solve(q, v, f.acceleration[0], f.angular_acceleration[:5])
    bad = f.acceleration[0].copy()
    bad[1] = np.nan
    with pytest.raises(MeasurementError, match="acceleration"):
        s.solve(q, v, bad, f.angular_acceleration)
    with pytest.raises(MeasurementError, match="acceleration_source"):
        HumanStateTracker(model, SEGMENT_NAMES, acceleration_source="magic")

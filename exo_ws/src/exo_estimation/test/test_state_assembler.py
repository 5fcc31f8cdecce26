"""human_state's pairing rule (kinematics/state_assembler.py), shared by the node and exo reestimate:
segment frames wait for the ImuFrame of their sample counter, at most max_wait of them, and the
joint angles come out of the tracker as from the model's forward kinematics."""
import numpy as np
import pytest
from exo_runtime.parameters import ParameterError

from exo_estimation import convert
from exo_estimation.errors import ExoEstimationError
from exo_estimation.ingest import fake_mvn
from exo_estimation.ingest.imu_from_mvn import imu_frame_from_mvn
from exo_estimation.kinematics.state_assembler import HumanStateAssembler, HumanStateParams
from exo_estimation.model.resolve import project_urdf

URDF = str(project_urdf("exoSubject05"))


def _asm(**kw):
    return HumanStateAssembler.from_params(HumanStateParams(urdf_path=URDF, **kw))


@pytest.fixture(scope="module")
def stream():
    asm = _asm(rate_hz=120.0)
    motion = list(fake_mvn.builtin_motion(asm.model, 120.0, 0.2))
    frames = list(fake_mvn.model_frames(asm.model, motion))
    segs = [convert.segment_kinematics_from_msg(convert.segment_kinematics_to_msg(f, t))
            for f, (t, *_) in zip(frames, motion)]
    return motion, segs, [imu_frame_from_mvn(f) for f in frames]


def test_segments_wait_for_their_imu_frame_then_pair(stream):
    motion, segs, imus = stream
    asm = _asm(rate_hz=120.0, max_wait_frames=3)
    assert asm.add_imu(imus[0]) == []                  # gyros kept, nothing to pair yet
    out = asm.add_segments(segs[0])
    assert [s["sample_counter"] for s, _ in out] == [0] and asm.with_gyros == 1
    # segments 1..4 before their ImuFrames: 1..3 wait; the 4th in the queue releases the oldest
    assert asm.add_segments(segs[1]) == [] and asm.add_segments(segs[2]) == [] and asm.add_segments(segs[3]) == []
    out = asm.add_segments(segs[4])
    assert [s["sample_counter"] for s, _ in out] == [1] and asm.with_gyros == 1  # went without gyros
    out = asm.add_imu(imus[2])
    assert [s["sample_counter"] for s, _ in out] == [2] and asm.with_gyros == 2
    assert asm.pending == 2
    # the states: the model's joint angles (exact segment orientations)
    _, st = out[0]
    np.testing.assert_allclose(st.position, motion[2][1][7:], atol=1e-6)


def test_without_gyros_every_segment_frame_goes_at_once(stream):
    _, segs, imus = stream
    asm = _asm(rate_hz=120.0, use_gyros=False)
    assert asm.add_imu(imus[0]) == []
    assert [len(asm.add_segments(s)) for s in segs[:3]] == [1, 1, 1] and asm.with_gyros == 0


def test_bad_parameters_and_inputs_are_named(stream):
    _, segs, _ = stream
    with pytest.raises(ParameterError, match="velocity_source"):
        _asm(velocity_source="magic")
    with pytest.raises(ParameterError, match="rate_hz"):
        _asm(rate_hz=-1.0)
    with pytest.raises(ExoEstimationError, match="segment_calibration_rpy"):
        _asm(segment_calibration_rpy=[0.1, 0.2])
    asm = _asm(use_gyros=False)
    bad = dict(segs[0], names=list(segs[0]["names"])[1:])
    assert asm.add_segments(bad) == [] and asm.errors == 1 and "segment_names" in asm.last_error
    asm.decode_error("xsens/segments", ValueError("short"))
    assert asm.errors == 2 and asm.last_error == "xsens/segments: undecodable message: short"


def test_warm_up_leaves_the_assembler_untouched(stream):
    motion, segs, imus = stream
    warm, cold = _asm(rate_hz=120.0), _asm(rate_hz=120.0)
    assert warm.warm_up() > 0
    assert warm.frames == 0 and warm.pending == 0
    for s, i in zip(segs[:5], imus[:5]):
        a = warm.add_imu(i) + warm.add_segments(s)
        b = cold.add_imu(i) + cold.add_segments(s)
        assert [np.array_equal(x[1].position, y[1].position) for x, y in zip(a, b)] == [True] * len(a)


def test_a_held_pose_calibration_maps_a_rotated_suit_back_to_the_model(stream):
    """The suit's segment frames turned by C_s: uncalibrated, its frames are flagged (segments
    pointing away from their children); after `request_calibration` on a held T-pose, the states
    are the model's joint angles again."""
    import pinocchio as pin

    motion, segs, _ = stream
    asm = _asm(rate_hz=120.0, use_gyros=False)
    rng = np.random.default_rng(8)
    C = {s: pin.exp3(rng.normal(size=3)) for s in fake_mvn.SEGMENT_NAMES}

    def turned(seg):
        out = dict(seg)
        R = [pin.Quaternion(q[3], *q[:3]).toRotationMatrix() for q in seg["orientation_xyzw"]]
        out["orientation_xyzw"] = np.array([pin.Quaternion(r @ C[n].T).coeffs() for r, n in zip(R, seg["names"])])
        return out

    model = asm.model
    tpose = fake_mvn.frame_from_model(model, pin.neutral(model.model), np.zeros(model.nv), np.zeros(model.nv))
    held = convert.segment_kinematics_from_msg(convert.segment_kinematics_to_msg(tpose, 0.0))
    assert asm.add_segments(turned(segs[0])) == [] and asm.ik_flagged == 1 and asm.last_flagged
    asm.request_calibration(3)
    for k in range(3):
        h = dict(turned(held), sample_counter=100 + k, t=10.0 + k / 120)
        asm.add_segments(h)
    assert asm.calibration is not None and asm.calibration_changed and not asm.calibrating
    assert max(asm.calibration.difference_deg(type(asm.calibration)("x", C)).values()) < 1e-6
    asm.tracker.reset()
    for seg, (t, q, _v, _a) in zip(segs[1:4], motion[1:4]):
        out = asm.add_segments(dict(turned(seg), t=t + 20.0))
        np.testing.assert_allclose(out[0][1].position, q[7:], atol=1e-6)
        assert out[0][1].ik_segment_residual_rad.max() < 1e-6 and not out[0][1].ik_flagged
    assert asm.residual_summary()["RightHand"][1] > 1.0   # the window still holds the uncalibrated frame


def test_decimation_keeps_the_frames_of_every_nth_sample_counter(stream):
    """decimation N: the states of the counters that are multiples of N only, whatever was lost on
    the way, with the model's joint angles; the acceleration filter runs at rate_hz / N, so the
    decimated stream gives the states of a 40 Hz suit sending those frames alone (bit for bit)."""
    motion, segs, imus = stream
    lost = {4}  # a lost frame shifts nothing: the rule is the sample counter
    dec = _asm(rate_hz=120.0, decimation=3, acceleration_source="filter")
    out = []
    for s, i in zip(segs, imus):
        if s["sample_counter"] not in lost:
            out += dec.add_imu(i) + dec.add_segments(s)
    counters = [s["sample_counter"] for s, _ in out]
    assert counters == list(range(0, len(segs), 3)) and dec.decimated == len(segs) - len(counters) - len(lost)
    assert dec.with_gyros == len(counters)  # every kept frame found its gyros
    for seg, st in out:
        np.testing.assert_allclose(st.position, motion[seg["sample_counter"]][1][7:], atol=1e-6)
    assert dec.tracker.diff.delay == pytest.approx((5 - 1) / 2 / 40.0)
    at40 = _asm(rate_hz=40.0, acceleration_source="filter")
    ref = []
    for s, i in zip(segs[::3], imus[::3]):
        ref += at40.add_imu(i) + at40.add_segments(s)
    assert len(ref) == len(out)
    for (_, a), (_, b) in zip(out, ref):
        assert np.array_equal(a.position, b.position) and np.array_equal(a.acceleration, b.acceleration)
    with pytest.raises(ParameterError, match="decimation"):
        _asm(decimation=0)

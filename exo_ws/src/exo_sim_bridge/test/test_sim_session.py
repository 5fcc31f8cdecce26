"""Session recording, case export, noise reproducibility and bad parameters."""
import numpy as np
import pinocchio as pin
import pytest

from exo_sim_bridge.errors import SimParameterError, TargetOutOfReach
from exo_sim_bridge.sim.noise import NoiseParams, SensorNoise
from exo_sim_bridge.sim.overhead_motion import OverheadMotion, TargetFollower
from exo_sim_bridge.sim.session import SessionConfig, export_case, run_session
from exo_sim_bridge.sim.subject import SimSubject
from exo_sim_bridge.sim.task_geometry import build_task_geometry


@pytest.fixture(scope="module")
def recording():
    return run_session(SessionConfig(duration=0.5, seed=7))


def test_same_seed_same_readings_bit_for_bit(recording):
    again = run_session(SessionConfig(duration=0.5, seed=7))
    for key in ("imu_acc", "imu_gyro", "imu_quat_xyzw", "shoe_wrenches", "tau_true", "s"):
        assert np.array_equal(recording[key], again[key]), key
    other = run_session(SessionConfig(duration=0.2, seed=8))
    n = other.n_frames
    assert not np.array_equal(recording["imu_acc"][:n], other["imu_acc"])
    assert not np.array_equal(recording["s"][:n], other["s"])  # the seed also draws the trial order


def test_noise_statistics_follow_the_parameters():
    p = NoiseParams(acc_std=0.1, acc_bias_std=0.0, gyro_std=0.0, gyro_bias_std=0.0, orient_std=0.0,
                    orient_bias_std=0.0, force_std=0.0, torque_std=0.0, force_offset_std=2.0,
                    torque_offset_std=0.0)
    n = SensorNoise(p, 17, 4, seed=1)
    acc = np.zeros((17, 3))
    samples = np.array([n.imu(acc, acc, np.tile([0, 0, 0, 1.0], (17, 1)))[0] for _ in range(400)])
    assert samples.std() == pytest.approx(0.1, rel=0.05)
    w = np.array([n.shoes(np.zeros((4, 6))) for _ in range(5)])
    assert np.array_equal(w[0], w[-1])  # a constant offset, no white noise
    assert np.abs(w[0, :, :3]).max() > 0


def test_recording_and_case_export(recording, tmp_path):
    r = recording
    assert r.n_frames == 31  # 0.5 s at 60 Hz, both ends
    assert r["segment_pos"].shape == (31, 23, 3)
    # segment kinematics agree with the base state (Pelvis is the base link)
    np.testing.assert_allclose(r["segment_pos"][:, 0], r["base_pos"], atol=1e-12)
    R = np.array([pin.Quaternion(q[3], *q[:3]).toRotationMatrix() for q in r["base_quat_xyzw"]])
    np.testing.assert_allclose(np.einsum("tij,tj->ti", R, r["base_twist"][:, 3:]), r["segment_ang_vel"][:, 0],
                               atol=1e-12)
    path = export_case(r, tmp_path / "case.npz", measured=False)
    case = np.load(path)
    for key in ("urdf", "t", "joint_names", "base_pos", "base_quat_xyzw", "base_twist", "s", "ds", "dds",
                "imu_links", "imu_acc", "imu_gyro", "contact_links", "contact_wrenches", "tau_true",
                "payload_links", "payload_masses", "payload_points", "hand_wrenches_true"):
        assert key in case, key
    assert str(case["contact_wrench_frame"]) == "link"
    np.testing.assert_allclose(case["contact_wrenches"], r["foot_wrenches_true"])
    noisy = np.load(export_case(r, tmp_path / "noisy.npz"))
    err = np.abs(noisy["contact_wrenches"] - noisy["contact_wrenches_true"]).max()
    assert 0 < err < 10


def test_bad_parameters_name_the_parameter():
    with pytest.raises(SimParameterError) as e:
        SimSubject.from_urdf(tool_mass=-1.0)
    assert e.value.parameter == "tool_mass" and "tool_mass" in str(e.value)
    with pytest.raises(SimParameterError) as e:
        run_session(SessionConfig(rate=0.0))
    assert e.value.parameter == "rate"
    with pytest.raises(SimParameterError) as e:
        run_session(SessionConfig(shoe_rate=90.0))
    assert e.value.parameter == "shoe_rate"
    with pytest.raises(SimParameterError) as e:
        NoiseParams(acc_std=-0.1)
    assert e.value.parameter == "noise.acc_std"
    subject = SimSubject.from_urdf()
    geo = build_task_geometry(subject)
    follower = TargetFollower(geo)
    with pytest.raises(TargetOutOfReach) as e:
        follower.set_target(geo.target + np.array([0.0, 0.0, 1.0]), 0.0)
    assert e.value.parameter == "target"
    with pytest.raises(SimParameterError) as e:
        OverheadMotion(subject, geo, follower, rate=0.0)
    assert e.value.parameter == "rate"


def test_followed_targets_are_reached():
    subject = SimSubject.from_urdf()
    geo = build_task_geometry(subject)
    follower = TargetFollower(geo, start=geo.start_points[1], reach_duration=0.5)
    motion = OverheadMotion(subject, geo, follower, rate=60.0)
    follower.set_target(geo.target, 0.0)
    frames = motion.run(40)
    h = subject.human
    d = h.create_data()
    pin.framesForwardKinematics(h.model, d, frames[-1].q)
    tip = d.oMf[h.link_frame_id("RightHand")].act(subject.tool.tip)
    assert np.linalg.norm(tip - geo.target) < 1e-6


def test_screen_height_is_the_90_90_posture(recording):
    """The target is the tool tip with the right upper arm horizontal forward, forearm vertical."""
    subject = SimSubject.from_urdf()
    geo = build_task_geometry(subject)
    h = subject.human
    d = h.create_data()
    pin.framesForwardKinematics(h.model, d, geo.q_standing)
    p = {n: d.oMf[h.link_frame_id(n)].translation for n in ("RightUpperArm", "RightForeArm", "RightHand")}
    ua, fa = p["RightForeArm"] - p["RightUpperArm"], p["RightHand"] - p["RightForeArm"]
    assert np.degrees(np.arccos(ua @ [1, 0, 0] / np.linalg.norm(ua))) < 2.0
    assert np.degrees(np.arccos(fa @ [0, 0, 1] / np.linalg.norm(fa))) < 2.0
    assert geo.screen_height == pytest.approx(geo.target[2])
    r = np.linalg.norm(geo.start_points - geo.target, axis=1)
    np.testing.assert_allclose(r, geo.height / 6)


@pytest.mark.parametrize("source", ["exoSubject05", "anthropometric",
                                    pytest.param("humanSubject05", marks=pytest.mark.iit_models)])
def test_other_subjects_load_and_move(source):
    """Another project subject, a freshly generated one and an IIT model (optional data) load in
    MuJoCo and perform a reach."""
    from exo_sim_bridge.sim.overhead_motion import BuiltinSequence
    from exo_sim_bridge.sim.truth import AppliedLoads, TruthComputer

    if source == "anthropometric":
        subject = SimSubject.from_anthropometrics(1.79, 72.7)
    else:
        subject = SimSubject.from_urdf(source)
    geo = build_task_geometry(subject)
    frames = OverheadMotion(subject, geo, BuiltinSequence(geo, n_trials=1)).run(60)
    tr = TruthComputer(subject).compute(frames[-1].q, frames[-1].v, frames[-1].a,
                                        AppliedLoads(np.zeros(3), geo.left_hand_link_point))
    assert np.abs(tr.base_residual).max() < 1e-8
    assert tr.foot_wrenches_world[:, 2].sum() == pytest.approx(subject.mass() * 9.81, rel=0.05)


def test_game_trial_goes_to_the_start_point_then_to_the_target_on_reach():
    from exo_sim_bridge.sim.session import SessionConfig
    from exo_sim_bridge.sim.streamer import SimStreamer

    sim = SimStreamer(SessionConfig(noise=None))
    geo = sim.geometry
    sim.on_game_target(7, geo.target, geo.start_points[2])
    for _ in range(90):
        s = sim.next_sample()
    np.testing.assert_allclose(s.frame.tip_ref, geo.start_points[2], atol=1e-9)
    sim.on_game_phase(6, 2)  # another trial's status: ignored
    sim.on_game_phase(7, 1)  # still START
    s = sim.next_sample()
    np.testing.assert_allclose(s.frame.tip_ref, geo.start_points[2], atol=1e-9)
    sim.on_game_phase(7, 2)  # REACH
    for _ in range(60):
        s = sim.next_sample()
    np.testing.assert_allclose(s.frame.tip_ref, geo.target, atol=1e-9)
    with pytest.raises(TargetOutOfReach):
        sim.on_game_target(8, geo.target + np.array([0.0, 0.0, 1.0]), geo.start_points[0])


def test_simulate_command_writes_a_case_and_names_bad_parameters(tmp_path, capsys):
    from exo_sim_bridge.sim.session import main

    out = tmp_path / "c.npz"
    assert main(["--out", str(out), "--duration", "0.2", "--no-noise"]) == 0
    case = np.load(out)
    assert case["s"].shape == (13, 48)
    np.testing.assert_array_equal(case["contact_wrenches"], case["contact_wrenches_true"])
    assert main(["--out", str(out), "--rate", "0"]) == 2
    assert "rate" in capsys.readouterr().err


def test_default_noise_is_consistent_with_the_estimator_covariances():
    """noise.py rule: white std = sqrt(estimator covariance), bias/offset = 0.2 x that."""
    from exo_estimation.estimation.params import EstimatorParams

    est, p = EstimatorParams(), NoiseParams()
    assert p.acc_std == pytest.approx(np.sqrt(est.accelerometer_cov))
    assert p.force_std == pytest.approx(np.sqrt(est.foot_ft_cov[0]))
    assert p.torque_std == pytest.approx(np.sqrt(est.foot_ft_cov[3]))
    for white, offset in ((p.acc_std, p.acc_bias_std), (p.force_std, p.force_offset_std),
                          (p.torque_std, p.torque_offset_std)):
        assert offset == pytest.approx(0.2 * white)

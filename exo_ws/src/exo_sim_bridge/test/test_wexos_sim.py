"""Simulated W-EXOS device, subject and study (seed 001 §4.5.1, §4.6.2)."""
import numpy as np
import pytest

from exo_control.wexos.control import MODE_POSITION, WexosController
from exo_sim_bridge.wexos.device import DeviceParams, WexosDevice
from exo_sim_bridge.wexos.study import run_study, summary_lines, write_report


def test_device_free_motion_matches_inertia():
    dev = WexosDevice(DeviceParams(friction=DeviceParams().friction.__class__((0, 0, 0), (0, 0, 0))))
    for _ in range(100):
        dev.step([0.12, 0, 0], [0, 0, 0], 0.001)   # 0.1 s at alpha = 0.12 / 0.012 = 10 rad/s^2
    assert dev.qd[0] == pytest.approx(1.0, rel=1e-9)
    assert dev.q[0] == pytest.approx(0.5 * 10 * 0.1 ** 2, rel=0.01)
    assert np.allclose(dev.motor_position, dev.tr.motor_from_joint_angles(dev.q))


def test_stopper_holds_range():
    dev = WexosDevice()
    for _ in range(2000):
        dev.step([0.0, 2.0, 0.0], [0, 0, 0], 0.001)   # stop spring 30 N m/rad: 2 N m -> 3.8 deg over
    assert 16.0 < np.degrees(dev.q[1]) < 16.0 + np.degrees(2.0 / 30.0) + 0.5


def test_position_control_tracks_within_1_deg():
    """Seed 001 §4.6.1: sinusoid 0.2 Hz tracked with error < 1 deg (Kp/Kv of eq. 4.6)."""
    dev, ctrl = WexosDevice(), WexosController(friction=DeviceParams().friction)
    dt, err = 0.001, []
    for k in range(5000):
        t = k * dt
        ref = np.radians([30.0, 10.0, 20.0]) * np.sin(2 * np.pi * 0.2 * t)
        vref = np.radians([30.0, 10.0, 20.0]) * 2 * np.pi * 0.2 * np.cos(2 * np.pi * 0.2 * t)
        out = ctrl.command(MODE_POSITION, dev.q, dev.qd, q_des=ref, qd_des=vref)
        dev.step(out.joint_torque, np.zeros(3), dt)
        err.append(np.degrees(np.abs(dev.q - ref)))
    print(f"position-control max error {np.max(err[500:], axis=0)} deg")
    assert np.max(err[500:]) < 1.0


def test_simulated_study_assist_lowers_ps_error(tmp_path):
    res = run_study(n_subjects=5, n_targets=4, seed=0, progress=None)
    t = {r["feature"]: r for r in res["tests"]}["mean_err_ps_deg"]
    print("\n".join(summary_lines(res)))
    print(f"PS error median assist {t['median_assist']:.2f} vs no assist {t['median_no_assist']:.2f} deg, "
          f"Wilcoxon p(subjects) = {t['p_subjects']:.3g}, p(trials) = {t['p_trials']:.3g}")
    assert t["median_assist"] < t["median_no_assist"]
    assert t["p_trials"] < 0.05
    paths = write_report(res, str(tmp_path))
    assert (tmp_path / "trials.csv").read_text().count("\n") == 1 + 5 * 2 * 4
    assert (tmp_path / "box_mean_err_ps_deg.png").stat().st_size > 1000
    assert all(p for p in paths)

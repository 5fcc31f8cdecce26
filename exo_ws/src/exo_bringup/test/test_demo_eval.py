"""demo_eval on synthetic data with known answers (the graph version: tests/test_overhead_graph.py)."""
import numpy as np
import pytest

from exo_bringup import demo_eval as de

URDF = "exoSubject01"  # the demo's subject (exo_description)


def test_match_stamps_pairs_nearest_within_tolerance():
    ta = np.array([0, 10, 20, 30, 45]) * 1_000_000
    tb = np.array([30, 0, 20, 60]) * 1_000_000 + 200_000  # unsorted, 0.2 ms off; 45 has none within 1 ms
    ia, ib = de.match_stamps(ta, tb)
    assert ia.tolist() == [0, 2, 3] and ib.tolist() == [1, 2, 0]
    assert de.match_stamps(ta, np.zeros(0))[0].size == 0


def test_rmse_effort_and_reduction_by_area():
    areas = ["torso", "torso", "right_arm", "left_leg"]
    truth = np.zeros((4, 4))
    est = np.tile([3.0, 4.0, 1.0, -2.0], (4, 1))
    r = de.rmse_by_area(est, truth, areas)
    assert r["torso"] == pytest.approx(np.sqrt(12.5)) and r["right_arm"] == 1.0 and r["left_leg"] == 2.0
    assert r["all"] == pytest.approx(np.sqrt((9 + 16 + 1 + 4) / 4))
    e = de.area_effort(est, areas)
    assert e["torso"] == pytest.approx(5.0) and e["whole_body"] == pytest.approx(np.sqrt(30))
    red = de.reduction_percent({"torso": 10.0, "left_leg": 4.0}, {"torso": 7.5, "left_leg": 5.0})
    assert red == {"torso": pytest.approx(25.0), "left_leg": pytest.approx(-25.0)}


def test_holds_are_the_still_stretches_trimmed():
    t = (np.arange(600) * 1e9 / 60).astype(np.int64)  # 10 s at 60 Hz
    speed = np.full(600, 1.0)
    speed[60:240] = 0.01   # 3 s still: a hold
    speed[300:330] = 0.01  # 0.5 s: too short
    holds = de.hold_segments(t, speed, min_hold=1.0, trim=0.25, smooth=1)
    assert len(holds) == 1
    a, b = holds[0]
    assert a == 60 + 15 and b == 240 - 15  # 0.25 s trimmed at both ends


def test_rates_from_reception_times():
    rec = {"/human_state": np.arange(61) * 1_000_000_000 // 60}
    assert de.rates(rec)["/human_state"] == pytest.approx(60.0, rel=1e-6)


def test_support_flexion_is_the_moment_of_the_bracelet_force_about_the_lateral_axis():
    """Arm flexed forward 90 deg (rotz = pi/2): an upward force F at the bracelet 0.18 m from the
    shoulder gives a flexion moment of magnitude 0.18 F about the lateral axis (independent
    truth: r x F by hand), whatever the Jacobian/axis bookkeeping."""
    sm = de.ShoulderModel(URDF)
    names = list(sm.human.joint_names)
    pos = np.zeros(len(names))
    pos[names.index("jRightShoulder_rotz")] = np.pi / 2
    pos[names.index("jRightShoulder_roty")] = 0.3  # some roty as well: the flexion moment is unchanged
    base = np.array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0])
    q = sm.q(base, pos, names)
    sm.pin.framesForwardKinematics(sm.model, sm.data, q)
    R = sm.data.oMf[sm.frame].rotation
    p_bracelet_world = sm.data.oMf[sm.frame].act(np.array([0.0, -0.18, 0.0]))
    F_world = np.array([0.0, 0.0, 40.0])
    f_link = R.T @ F_world
    tau_link = np.cross(np.array([0.0, -0.18, 0.0]), f_link)  # pure force at the bracelet, about the link origin
    tau3 = sm.support(q, np.concatenate([f_link, tau_link]))
    A = sm.axes(q)
    lat = de._lateral(base)
    shoulder = sm.data.oMi[sm.model.getJointId("jRightShoulder_rotx")].translation
    expected = lat @ np.cross(p_bracelet_world - shoulder, F_world)
    assert sm.flexion(tau3, A, lat) == pytest.approx(expected, rel=1e-9)
    assert abs(expected) > 0.15 * 40.0  # the lever is mostly horizontal here

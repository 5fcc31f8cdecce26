"""The overhead pointing task protocol (seed 003 §III)."""
from collections import Counter

import numpy as np
import pinocchio as pin
import pytest

from exo_control.errors import GameConfigError
from exo_control.game import overhead_geometry as G
from exo_control.game.overhead import EventKind, OverheadGame, OverheadProtocol, Phase, Result
import xml.etree.ElementTree as ET

from exo_estimation import optional_data
from exo_estimation.model.resolve import project_urdf

URDF = str(project_urdf("exoSubject02"))
_IIT = optional_data.human_models_dir()
TARGET = np.array([0.3, -0.2, 2.0])
DT = 1.0 / 60.0  # Xsens rate of the study


def _proto(**kw):
    base = dict(target=tuple(TARGET), subject_height=1.8, break_time=30.0, time_scale=0.01,
                trial_timeout=10.0, start_dwell=0.2, seed=11)
    base.update(kw)
    return OverheadProtocol(**base)


def test_each_combination_three_times_per_block_and_seeded():
    p = _proto()
    sched = OverheadGame(p).schedule
    assert len(sched) == 5 and all(len(b) == 24 for b in sched)
    for block in sched:
        counts = Counter((t.size_index, t.start_index) for t in block)
        assert len(counts) == 8 and set(counts.values()) == {3}
    assert [t.target_id for b in sched for t in b] == list(range(1, 121))
    orders = [[(t.size_index, t.start_index) for t in b] for b in sched]
    assert len({tuple(o) for o in orders}) == 5  # shuffled per block
    assert OverheadGame(_proto()).schedule == sched  # same seed, same session
    assert OverheadGame(_proto(seed=12)).schedule != sched


def test_start_points_at_45_deg_azimuths_by_default():
    """Decision (overhead_geometry): the 4 points at 45/135/225/315 deg from world +x."""
    for proto, first in ((_proto(), 45.0), (_proto(start_angle_deg=0.0), 0.0), (_proto(start_angle_deg=10.0), 10.0)):
        d = proto.start_points[:, :2] - TARGET[:2]
        az = np.degrees(np.arctan2(d[:, 1], d[:, 0])) % 360.0
        np.testing.assert_allclose(az, (first + np.array([0.0, 90.0, 180.0, 270.0])) % 360.0, atol=1e-9)
    with pytest.raises(GameConfigError, match="start_angle_deg"):
        _proto(start_angle_deg=float("nan"))


def test_start_points_on_circle_of_radius_height_over_6():
    pts = _proto().start_points
    assert pts.shape == (4, 3)
    np.testing.assert_allclose(np.linalg.norm(pts[:, :2] - TARGET[:2], axis=1), 1.8 / 6, atol=1e-15)
    np.testing.assert_allclose(pts[:, 2], TARGET[2])
    ang = np.arctan2(pts[:, 1] - TARGET[1], pts[:, 0] - TARGET[0])
    np.testing.assert_allclose(np.diff(np.unwrap(ang)), np.pi / 2, atol=1e-12)  # equally spaced


def test_target_radii_are_half_the_seed_diameters():
    g = OverheadGame(_proto())
    radii = set()
    t = 0.0
    g.update(t)
    while g.phase != Phase.BREAK:
        radii.add(g.target.radius)
        t += 10.0
        g.update(t)
    assert radii == {0.0115, 0.023}


def _path(a, b, n):
    return [a + (b - a) * s for s in np.linspace(0, 1, n)]


def _run(g, t, points):
    events = []
    for p in points:
        events += g.update(t, p)
        t += DT
    return t, events


def _start_and_hold_at(g, t):
    """Tip at the current start point for start_dwell + a frame (-> REACH)."""
    s = g.target.start_point
    return _run(g, t, [s] * 20)


def test_direct_hit_path_and_event_order():
    g = OverheadGame(_proto())
    t, ev = _run(g, 0.0, [None])
    t, e2 = _start_and_hold_at(g, t)
    ev += e2
    assert g.phase == Phase.REACH
    s = g.target.start_point
    lowered = s - [0, 0, 0.1]
    path = _path(s, lowered, 10) + _path(lowered, TARGET - [0, 0, 0.1], 30) + _path(TARGET - [0, 0, 0.1], TARGET, 10)
    t, e3 = _run(g, t, path + [TARGET + [0.005, 0, 0]] * 130)  # 2.17 s on target
    ev += e3
    kinds = [e.kind for e in ev]
    assert kinds[:7] == [EventKind.SESSION_START, EventKind.BLOCK_START, EventKind.TRIAL_START,
                         EventKind.REACH_START, EventKind.FIRST_CONTACT, EventKind.HOLD_START,
                         EventKind.TRIAL_END]
    assert kinds[7] == EventKind.TRIAL_START and ev[7].trial == 2 and ev[7].target_id == 2
    first = ev[4]
    assert first.result == Result.HIT and ev[6].result == Result.HIT and ev[6].phase == Phase.HOLD
    hold = ev[6].time - ev[5].time
    assert 2.0 <= hold < 2.0 + 1.5 * DT
    times = [e.time for e in ev]
    assert times == sorted(times)


def test_miss_then_adjust_until_hit():
    g = OverheadGame(_proto())
    t, _ = _run(g, 0.0, [None])
    t, _ = _start_and_hold_at(g, t)
    r = g.target.radius
    off = TARGET + [r + 0.004, 0, 0]  # lands 4 mm outside the rim
    low = off - [0, 0, 0.1]
    t, ev = _run(g, t, [low, off, off, TARGET + [r - 0.001, 0, 0]] + [TARGET] * 125)
    kinds = [e.kind for e in ev]
    assert kinds[:3] == [EventKind.FIRST_CONTACT, EventKind.HOLD_START, EventKind.TRIAL_END]
    assert ev[0].result == Result.MISS and ev[2].result == Result.MISS
    assert g.status.trial == 2


def test_leaving_the_target_restarts_the_hold():
    g = OverheadGame(_proto())
    t, _ = _run(g, 0.0, [None])
    t, _ = _start_and_hold_at(g, t)
    r = g.target.radius
    t, ev = _run(g, t, [TARGET] * 60 + [TARGET + [2 * r, 0, 0]] + [TARGET] * 119)
    kinds = [e.kind for e in ev]
    assert kinds == [EventKind.FIRST_CONTACT, EventKind.HOLD_START, EventKind.HOLD_BROKEN, EventKind.HOLD_START]
    assert g.phase == Phase.HOLD  # 119 frames < 2 s since the restart
    t, ev = _run(g, t, [TARGET] * 3)  # 2 s after the restart (+ float rounding of t += DT)
    assert ev and ev[0].kind == EventKind.TRIAL_END


def test_timeout_is_marked_and_the_session_continues():
    g = OverheadGame(_proto(trial_timeout=1.0))
    t, _ = _run(g, 0.0, [None])
    t, _ = _start_and_hold_at(g, t)
    far = TARGET + [0.1, 0.1, 0.0]
    t, ev = _run(g, t, [far] * 60)
    end = [e for e in ev if e.kind == EventKind.TRIAL_END]
    assert len(end) == 1 and end[0].result == Result.TIMEOUT and end[0].phase == Phase.REACH
    assert end[0].time == pytest.approx(1.0, abs=DT)
    assert g.status.trial == 2 and g.phase == Phase.START and g.status.result == Result.NONE


def test_whole_session_blocks_breaks_and_done():
    g = OverheadGame(_proto(trial_timeout=1.0, time_scale=0.1))  # breaks of 3 s
    t, events = 0.0, []
    while g.phase != Phase.DONE and t < 1000:
        events += g.update(t, None)
        t += 0.05
    kinds = [e.kind for e in events]
    assert kinds.count(EventKind.TRIAL_END) == 120 and kinds.count(EventKind.BREAK_START) == 4
    assert kinds.count(EventKind.BLOCK_START) == 5 and kinds[-1] == EventKind.SESSION_END
    breaks = [e.time for e in events if e.kind == EventKind.BREAK_START]
    starts = [e.time for e in events if e.kind == EventKind.BLOCK_START][1:]
    np.testing.assert_allclose(np.subtract(starts, breaks), 3.0, atol=0.051)
    assert g.status.phase == Phase.DONE and g.status.block == 5


def _urdf_arm(path):
    """From the URDF text (no Pinocchio): the right shoulder joint in the Pelvis frame at the zero
    posture (sum of the joint origins, all rpy zero), the upper-arm and forearm lengths."""
    joints = {j.find("child").get("link"): (j.find("parent").get("link"),
                                            np.array([float(x) for x in j.find("origin").get("xyz").split()]))
              for j in ET.parse(path).getroot().findall("joint")}
    link = joints["RightUpperArm_f1"][0]  # the shoulder joint's parent link
    p = joints["RightUpperArm_f1"][1].copy()
    while link != "Pelvis":
        link, off = joints[link]
        p += off
    return p, abs(joints["RightForeArm_f1"][1][1]), abs(joints["RightHand_f1"][1][1])


@pytest.mark.parametrize("urdf", [URDF, pytest.param(str(_IIT / "humanSubject02_48dof.urdf") if _IIT else "",
                                                     marks=pytest.mark.iit_models, id="humanSubject02")])
def test_screen_from_model_calibration_posture(urdf):
    m = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer())
    off = G.tool_offset(0.25)
    c = G.screen_center(m, off, base_position=(0.0, 0.0, 1.0))
    # the shoulder joint from the pelvis, the upper arm forward, the forearm up, then the 0.25 m
    # tool along the forearm: analytic value from the URDF's joint origins
    shoulder, upper_arm, forearm = _urdf_arm(urdf)
    expected = [upper_arm, shoulder[1], 1.0 + shoulder[2] + forearm + 0.25]
    np.testing.assert_allclose(c, expected, atol=2e-3)
    d = m.createData()
    q = G.calibration_configuration(m, (0.0, 0.0, 1.0))
    pin.framesForwardKinematics(m, d, q)
    ua = d.oMf[m.getBodyId("RightUpperArm")]
    fa = d.oMf[m.getBodyId("RightForeArm")]
    np.testing.assert_allclose(ua.rotation @ [0, -1, 0], [1, 0, 0], atol=1e-12)  # shoulder flexed 90 deg
    np.testing.assert_allclose(fa.rotation @ [0, -1, 0], [0, 0, 1], atol=1e-12)  # elbow flexed 90 deg
    # wrist joint origin in RightForeArm (URDF), hand frame aligned at q = 0
    wrist = m.jointPlacements[m.getJointId("jRightWrist_rotx")].translation
    np.testing.assert_allclose(c, fa.translation + fa.rotation @ (wrist + [0.0, -0.25, 0.0]), atol=1e-12)


def test_bad_configuration_is_named():
    with pytest.raises(GameConfigError, match="target"):
        OverheadProtocol(target=(0, 0, np.nan))
    with pytest.raises(GameConfigError, match="trial_timeout"):
        _proto(trial_timeout=0.0)
    with pytest.raises(GameConfigError, match="subject_height"):
        _proto(subject_height=-1).start_points
    with pytest.raises(GameConfigError, match="time must be"):
        g = OverheadGame(_proto())
        g.update(1.0)
        g.update(0.5)

"""exo view without a browser: the view model (latest sample, rates, stale), the page's panel
content, the loopback rule and the network warning, the NE reference from a bag."""
from __future__ import annotations

import socket

import numpy as np
import pytest

from exo_estimation import convert as C
from exo_estimation.kinematics.state_tracker import HumanStateData
from exo_estimation.model.human_model import HumanModel
from exo_viz.scene.subject import SubjectScene
from exo_viz.view.app import is_loopback
from exo_viz.view.model import ViewModel


@pytest.fixture(scope="module")
def hm():
    return HumanModel.from_urdf("exoSubject01")


def _state(hm, t, s=None):
    n = hm.n_joints
    st = HumanStateData(t=t, base_position=np.array([0.0, 0.0, 1.0]), base_orientation_xyzw=np.array([0, 0, 0, 1.0]),
                        base_twist=np.zeros(6), base_acceleration=np.zeros(6),
                        position=np.zeros(n) if s is None else s, velocity=np.zeros(n), acceleration=np.zeros(n),
                        filter_delay=0.0)
    return C.human_state_to_msg(st, hm.joint_names, "Pelvis", t)


def _effort(t, wb):
    from exo_msgs.msg import EffortSummary
    m = EffortSummary(whole_body=float(wb), area_names=["torso", "right_arm"], area_effort=C.f64([wb / 2, wb / 4]))
    m.header.stamp = C.stamp_to_msg(t)
    return m


def _torques(hm, t, tau):
    from exo_msgs.msg import JointTorques
    m = JointTorques(joint_names=list(hm.joint_names), torque=C.f64(tau), session="WE")
    m.header.stamp = C.stamp_to_msg(t)
    return m


def test_rates_latest_sample_and_stale(hm):
    vm = ViewModel(SubjectScene(hm), stale_after_s=1.0)
    for k in range(60):  # 2 s at 30 Hz
        t = k / 30.0
        vm.ingest("human_state", _state(hm, t), t)
        vm.ingest("effort", _effort(t, 10.0 + k), t)
    snap = vm.snapshot(2.0)
    assert snap.streams["human_state"].count == 60
    assert snap.streams["human_state"].rate_hz == pytest.approx(30.0, rel=0.05)
    assert snap.effort["whole_body"] == pytest.approx(69.0)          # the latest only
    assert len(snap.history[0]) == 60 and snap.history[1][-1] == pytest.approx(69.0)
    assert snap.stale_streams == ()
    assert snap.streams["joint_torques"].waiting
    later = vm.snapshot(3.5)                                          # 1.5 s without data
    assert set(later.stale_streams) == {"human_state", "effort"}
    assert later.streams["human_state"].age_s == pytest.approx(3.5 - 59 / 30.0)


def test_arrivals_without_messages_count_for_the_rate(hm):
    vm = ViewModel(SubjectScene(hm))
    vm.arrived("human_state", [0.0, 0.01, 0.02, 0.03])
    vm.ingest("human_state", _state(hm, 0.03), 0.03, count=False)
    snap = vm.snapshot(0.04)
    assert snap.streams["human_state"].count == 4 and vm.scene.state is not None


def test_page_panel_and_network_warning(hm):
    viser = pytest.importorskip("viser")
    from exo_viz.view.page import Page

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    server = viser.ViserServer(host="127.0.0.1", port=port, verbose=False)
    try:
        scene = SubjectScene(hm)
        page = Page(server, scene, exposed_host="192.0.2.7:8080")   # as if bound to another address
        vm = ViewModel(scene, stale_after_s=1.0)
        s = np.zeros(hm.n_joints)
        s[list(hm.joint_names).index("jRightShoulder_rotx")] = -1.0
        tau = np.zeros(hm.n_joints)
        tau[list(hm.joint_names).index("jRightShoulder_roty")] = 12.0
        vm.ingest("human_state", _state(hm, 0.0, s), 0.0)
        vm.ingest("joint_torques", _torques(hm, 0.0, tau), 0.0)
        vm.ingest("effort", _effort(0.0, 42.5), 0.0)
        page.draw(vm.snapshot(0.1), wall=0.0)  # no browser connected: nothing is drawn
        assert "42.50" not in page.h_effort.content and "Session WE" not in page.h_session.content
        server.get_clients = lambda: {1: object()}  # as if a browser watched the page
        page.draw(vm.snapshot(0.1), wall=0.0)
        assert 'id="exo-effort-whole_body">42.50<' in page.h_effort.content
        assert 'class="live"' in page.h_stale.content
        assert "Session WE" in page.h_session.content
        # the spheres: the right shoulder's 12 N m of 30 -> c = 0.4
        pos = page.spheres.batched_positions
        assert pos.shape == (22, 3) and np.all(np.isfinite(pos))
        k = [g.name for g in scene.groups].index("jRightShoulder")
        np.testing.assert_array_equal(page.spheres.batched_colors[k], np.round(255 * np.array([0.8, 1.0, 0.0])))
        page.draw(vm.snapshot(5.0), wall=1.0)
        assert 'class="stale"' in page.h_stale.content and "human_state" in page.h_stale.content
        assert "visible to the network" in page.h_warning.content and "192.0.2.7:8080" in page.h_warning.content
        assert Page(server, scene).h_warning is None   # bound to loopback: no warning
    finally:
        server.stop()


def test_loopback_rule():
    assert is_loopback("127.0.0.1") and is_loopback("localhost") and is_loopback("::1") and is_loopback("127.0.0.2")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.168.1.10") and not is_loopback("::")
    assert not is_loopback("lab-pc.example.org")


def test_a_bad_message_is_counted_not_raised(hm):
    vm = ViewModel(SubjectScene(hm))
    from exo_msgs.msg import JointTorques
    bad = JointTorques(joint_names=["jRightShoulder_rotx"], torque=C.f64([1.0, 2.0]))
    vm.ingest("joint_torques", bad, 0.0)
    assert vm.errors == 1 and "joint_torques" in vm.last_error
    assert vm.snapshot(0.1).streams["joint_torques"].count == 1

"""When human_viz draws (`draw_after`): the node in this process, fed message objects on a fake clock.

- with torques flowing, the /tf of a state is computed only once that frame's torques have come
  (never on the state's arrival, when the estimator is solving it), at most at ``tf_rate_hz``, and
  the markers right after torques at ``markers_rate_hz``, their timer idle;
- when the torques stop (none for ``TORQUES_FLOWING_S``), /tf follows the states again and the
  markers their timer;
- ``draw_after: state``: /tf on each state's arrival whatever the torques.
The transforms themselves are checked against Pinocchio in tests/test_view_graph.py.
"""
from __future__ import annotations

import numpy as np
import pytest

rclpy = pytest.importorskip("rclpy")

RATE = 60.0


class Clock:
    def __init__(self):
        self.t = 100.0

    def __call__(self):
        return self.t


@pytest.fixture
def viz(monkeypatch):
    from exo_viz.nodes import human_viz as hv

    clock = Clock()
    monkeypatch.setattr(hv.time, "monotonic", clock)
    made = []

    def make(*params: str):
        args = ["--ros-args", "-p", "nice:=0"] + [a for p in params for a in ("-p", p)]
        rclpy.init(args=args)
        node = hv.HumanViz()
        sent = {"tf": [], "markers": []}
        node.pub_tf.publish = lambda data: sent["tf"].append(clock.t)
        node.pub_markers.publish = lambda data: sent["markers"].append(clock.t)
        made.append(node)
        return node, sent

    yield clock, make
    for n in made:
        n.destroy_node()
    rclpy.try_shutdown()


def _msgs(hm):
    """Message objects of frame k (as the local bus hands them over): the state and its torques."""
    from types import SimpleNamespace

    from exo_msgs.msg import JointTorques

    from exo_estimation import convert as C

    n = hm.n_joints
    state = SimpleNamespace(base_position=[0.0, 0.0, 1.0], base_orientation_xyzw=[0.0, 0.0, 0.0, 1.0],
                            base_twist=np.zeros(6), base_acceleration=np.zeros(6), position=np.zeros(n),
                            velocity=np.zeros(n), acceleration=np.zeros(n), filter_delay=0.0)

    def at(k):
        t = 10.0 + k / RATE
        st = C.human_state_to_msg(state, hm.joint_names, hm.base_link, t)
        tq = JointTorques(joint_names=list(hm.joint_names), torque=[1.0] * n, variance=[0.0] * n,
                          body_area=[""] * n, mode="sot", session="NE")
        tq.header.stamp = st.header.stamp
        return st, tq
    return at


def _torques_callback(node):
    """The node's JointTorques subscription callback (the one the executor would call)."""
    from exo_msgs.msg import JointTorques
    for sub in node.subscriptions:
        if sub.msg_type is JointTorques:
            return sub.callback
    raise AssertionError("no JointTorques subscription")


def test_draws_after_the_torques_while_they_flow_then_on_the_states(viz):
    clock, make = viz
    node, sent = make()
    at = _msgs(node.scene.human_model)
    on_torques = _torques_callback(node)
    # 60 frames of 60 Hz: state, then its torques 5 ms later
    for k in range(60):
        clock.t = 100.0 + k / RATE
        st, tq = at(k)
        n_tf = len(sent["tf"])
        node._on_state(st)
        if k > 0:  # torques flowing: nothing drawn on the state's arrival
            assert len(sent["tf"]) == n_tf, k
        clock.t += 0.005
        on_torques(tq)
        node._markers_timer()  # the timer firing right after: idle while torques flow
    # /tf of every second frame (30 Hz of 60); the first on its state (no torques had come yet), the
    # others each at a torques arrival (5 ms after its state)
    assert 29 <= len(sent["tf"]) <= 31 and sent["tf"][0] == 100.0
    assert all(abs((t - 100.005) * RATE - round((t - 100.005) * RATE)) < 1e-6 for t in sent["tf"][1:])
    assert 19 <= len(sent["markers"]) <= 21  # markers_rate_hz 20, after torques too
    assert all(t in sent["tf"] or abs((t - 100.005) * RATE - round((t - 100.005) * RATE)) < 1e-6
               for t in sent["markers"])
    # the torques stop: after TORQUES_FLOWING_S the states are drawn on arrival again
    from exo_viz.nodes.human_viz import TORQUES_FLOWING_S
    t_stop = clock.t
    n_tf, n_markers = len(sent["tf"]), len(sent["markers"])
    for k in range(60, 120):
        clock.t = 100.0 + k / RATE
        node._on_state(at(k)[0])
        node._markers_timer()
    late = sent["tf"][n_tf:]
    assert late and min(late) >= t_stop + TORQUES_FLOWING_S - 1e-9
    assert len(late) >= 0.5 * (60 / RATE - TORQUES_FLOWING_S) * 30
    assert len(sent["markers"]) > n_markers  # the timer draws them again


def test_draw_after_state_draws_on_each_state(viz):
    clock, make = viz
    node, sent = make("draw_after:=state")
    at = _msgs(node.scene.human_model)
    on_torques = _torques_callback(node)
    for k in range(30):
        clock.t = 100.0 + k / RATE
        st, tq = at(k)
        node._on_state(st)
        n = len(sent["tf"])
        clock.t += 0.005
        on_torques(tq)
        assert len(sent["tf"]) == n, k  # never on the torques
    assert 14 <= len(sent["tf"]) <= 16  # 30 Hz of 60, each on a state's arrival
    assert all(abs((t - 100.0) * RATE - round((t - 100.0) * RATE)) < 1e-6 for t in sent["tf"])

"""The re-estimation's output bytes by template filling (fixed_layout, frame_messages) against the
reference: the nodes' builders (`exo_estimation.convert` with the rosbags kit) serialized by
rosbags, message by message, on varied numbers, stamps and lengths."""
from __future__ import annotations

import numpy as np
import pytest

from exo_bag.fixed_layout import FixedLayout, LayoutError
from exo_bag.frame_messages import EstimateMessages, StateMessages
from exo_bag.typestore import bag_kit, serialize
from exo_estimation import convert
from exo_estimation.estimation.estimator import TorqueEstimate
from exo_estimation.kinematics.state_tracker import HumanStateData
from exo_estimation.model.human_model import HumanModel

TOPICS = {"torques_topic": "joint_torques", "torque_states_topic": "joint_torques/joint_states",
          "wrenches_topic": "estimator/wrenches", "effort_topic": "effort"}


@pytest.fixture(scope="module")
def hm():
    return HumanModel.from_urdf("exoSubject01")


def _state(rng, n):
    q = rng.normal(size=4)
    return HumanStateData(t=0.0, base_position=rng.normal(size=3), base_orientation_xyzw=q / np.linalg.norm(q),
                          base_twist=rng.normal(size=6), base_acceleration=rng.normal(size=6),
                          position=rng.normal(size=n), velocity=rng.normal(size=n), acceleration=rng.normal(size=n),
                          filter_delay=float(rng.uniform(0, 0.1)))


def _estimate(rng, hm, var=True, rel=("accelerometers", "shoes", "exo")):
    n, links = hm.n_joints, tuple(f"L{k}" for k in range(hm.model.njoints - 1))
    return TorqueEstimate(t=0.0, joint_names=hm.joint_names, tau=rng.normal(size=n),
                          tau_var=rng.uniform(size=n) if var else None,
                          body_area=tuple(hm.body_area[j] for j in hm.joint_names), ext_wrench_links=links,
                          ext_wrenches=rng.normal(size=(len(links), 6)), task1_wrenches={},
                          effort_whole_body=float(rng.uniform()),
                          effort_area={a: float(rng.uniform()) for a in hm.body_areas},
                          relative_error={g: (float("nan") if g == "exo" else float(rng.uniform())) for g in rel},
                          mode="sot", session="NE")


def test_state_messages_equal_the_builders(hm):
    rng = np.random.default_rng(1)
    sm = StateMessages(hm.joint_names, hm.base_link)
    for k in range(40):
        st = _state(rng, hm.n_joints)
        t = 1000.0 + k / 60.0 + (0.9999999999 if k == 7 else 0.0)  # a stamp that rounds up to the next second
        assert sm.encode(st, t) == tuple(serialize(m) for m in sm.messages(st, t))
        assert sm.fallback == "", sm.fallback  # the templates are used, not the slow path


def test_estimate_messages_equal_the_builders(hm):
    """Including a change of structure (no variances, other error groups: new templates) and a
    state whose joints are in another order (scattered to the model's, as the node does)."""
    rng = np.random.default_rng(2)
    em = EstimateMessages(hm, TOPICS)
    names = hm.joint_names
    perm = tuple(reversed(names))
    for k in range(30):
        est = _estimate(rng, hm, var=k % 10 != 3, rel=("accelerometers", "shoes") if k > 20 else
                        ("accelerometers", "shoes", "exo"))
        sec, nsec = 1000 + k, int(rng.integers(0, 10**9))
        jn = perm if k % 7 == 5 else names
        pos, vel = rng.normal(size=len(jn)), rng.normal(size=len(jn))
        got = em.encode(est, sec, nsec, jn, pos, vel)
        ref = dict(zip(em.topics, (serialize(m) for m in em.messages(est, sec, nsec, jn, pos, vel))))
        assert got == ref, k
        assert em.fallback == "", (k, em.fallback)


def test_fixed_layout_refuses_fields_that_move_bytes():
    kit = bag_kit()
    m = convert.joint_state_to_msg(["a", "b"], np.zeros(2), np.zeros(2), 5.0, kit=kit)
    with pytest.raises(LayoutError, match="not a number"):
        FixedLayout(m, ["name"])
    with pytest.raises(LayoutError, match="empty"):
        FixedLayout(m, ["effort"])  # no bytes to place
    lay = FixedLayout(m, ["header.stamp.sec", "position"])
    with pytest.raises(LayoutError, match="3 values"):
        lay.encode([1, np.zeros(3)])


def test_estimate_outputs_not_wanted_are_not_built(hm):
    """The torque_estimator node builds the three outputs besides the torques only while someone
    listens (`convert.iter_estimate_msgs(..., wanted)`): an unwanted one is None and the others are
    the same bytes as when all are built."""
    from types import SimpleNamespace
    rng = np.random.default_rng(4)
    est, st = _estimate(rng, hm), _state(rng, hm.n_joints)
    state = SimpleNamespace(header=SimpleNamespace(stamp=SimpleNamespace(sec=12, nanosec=345)),
                            joint_names=hm.joint_names, position=st.position, velocity=st.velocity)
    kit = bag_kit()
    everything = [serialize(m) for m in convert.iter_estimate_msgs(hm, est, state, kit)]
    for wanted in [(True, False, False, False), (True, False, True, False), (False, True, False, True)]:
        got = list(convert.iter_estimate_msgs(hm, est, state, kit, wanted=wanted))
        assert len(got) == 4
        for k, (w, m) in enumerate(zip(wanted, got)):
            assert (m is None) == (not w), (wanted, k)
            if w:
                assert serialize(m) == everything[k]

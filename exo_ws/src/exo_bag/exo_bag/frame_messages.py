"""The re-estimation's six output messages of one frame, as CDR bytes, from the cores' arrays.

human_state + joint_states of a `HumanStateData` (`StateMessages`) and the torque_estimator's
four outputs of a `TorqueEstimate` (`EstimateMessages`). The messages are those of the nodes'
builders (`exo_estimation.convert` with the rosbags kit `typestore.bag_kit()`, serialized by
rosbags): the first frame's messages are built that way and become `fixed_layout.FixedLayout`
templates, and every later frame whose names, mode, session and lengths are the same is written
by filling the template's numbers (stamp, arrays): the same bytes as building and serializing it
(checked against rosbags when a template is made, and by tests/test_reestimate.py against the
builders on a session). Anything else (other lengths or names, a layout rosbags does not allow)
is built and serialized message by message as before.

Measured (one 60 Hz frame, this machine at load ~5): building + serializing the six messages
0.27 + 1.0 ms; filling the templates ~0.05 ms.
"""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np
from exo_estimation import convert

from .fixed_layout import FixedLayout, LayoutError
from .typestore import bag_kit, serialize

_STAMP = ("header.stamp.sec", "header.stamp.nanosec")
# the flat HumanState's fixed-size base arrays: adjacent float64s, one slot of 19 numbers
_BASE = ("base_position", "base_orientation", "base_twist", "base_acceleration")


def _layouts(msgs, fields) -> tuple[tuple | None, str]:
    """The templates, or None and why not (kept as `fallback`: a silent fallback once hid a
    renamed field and cost 0.5 ms a frame)."""
    try:
        return tuple(FixedLayout(m, f) for m, f in zip(msgs, fields)), ""
    except LayoutError as exc:
        return None, str(exc)


class StateMessages:
    """human_state (exo_msgs/HumanState) and joint_states (sensor_msgs/JointState) of the states
    of one model: `encode(state, t)` -> (HumanState bytes, JointState bytes), stamped `t` (s)."""

    def __init__(self, joint_names, base_link: str):
        self.names, self.base = tuple(joint_names), base_link
        self.kit = bag_kit()
        self._key = None
        self._lay = None
        self.fallback = ""  # why the last structure is serialized message by message ("": templates)

    def messages(self, state, t: float) -> tuple:
        """The two rosbags messages (the nodes' builders)."""
        kit = self.kit
        return (convert.human_state_to_msg(state, self.names, self.base, t, kit),
                convert.joint_state_to_msg(self.names, state.position, state.velocity, t, kit=kit))

    def encode(self, state, t: float) -> tuple[bytes, bytes]:
        n = len(state.position)
        if n != self._key:
            self._key = n
            self._lay, self.fallback = _layouts(self.messages(state, t), (
                _STAMP + (_BASE, "position", "velocity", "acceleration", "filter_delay"), _STAMP + ("position", "velocity")))
        if self._lay is None or n == 0:
            return tuple(serialize(m) for m in self.messages(state, t))
        sec, nsec = convert.stamp_parts(t)
        base = np.concatenate([state.base_position, state.base_orientation_xyzw, state.base_twist,
                               state.base_acceleration])
        hs, js = self._lay
        return (hs.encode((sec, nsec, base, state.position, state.velocity, state.acceleration,
                           float(state.filter_delay))),
                js.encode((sec, nsec, state.position, state.velocity)))


class EstimateMessages:
    """The torque_estimator's outputs of one estimate (JointTorques, the torques' JointState,
    LinkWrenches "estimate", EffortSummary; `convert.estimate_to_msgs`) as {topic: bytes}:
    `encode(est, sec, nsec, joint_names, position, velocity)` with the human state's stamp and
    joint positions / velocities (in `joint_names` order)."""

    def __init__(self, model, topics):
        self.model, self.kit = model, bag_kit()
        self.topics = (topics["torques_topic"], topics["torque_states_topic"], topics["wrenches_topic"],
                       topics["effort_topic"])
        self._key = None
        self._lay = None
        self.fallback = ""  # why the last structure is serialized message by message ("": templates)
        self._idx: dict = {}

    def messages(self, est, sec: int, nsec: int, joint_names, position, velocity) -> tuple:
        """The four rosbags messages (the node's builder)."""
        state = SimpleNamespace(header=SimpleNamespace(stamp=SimpleNamespace(sec=sec, nanosec=nsec)),
                                joint_names=joint_names, position=position, velocity=velocity)
        return convert.estimate_to_msgs(self.model, est, state, self.kit)

    def _model_order(self, names, values):
        idx = self._idx.get(names)
        if idx is None:
            n = self.model.n_joints
            idx = self._idx[names] = self.model.joint_indices(names) if names else np.arange(n)
        out = np.zeros(self.model.n_joints)
        out[idx] = convert.arr(values)
        return out

    def encode(self, est, sec: int, nsec: int, joint_names, position, velocity) -> dict:
        key = (est.mode, est.session, est.joint_names, est.body_area, tuple(est.effort_area),
               tuple(est.relative_error), est.ext_wrench_links, est.tau_var is not None)
        if key != self._key:
            self._key = key
            self._lay, self.fallback = _layouts(self.messages(est, sec, nsec, joint_names, position, velocity), (
                _STAMP + ("torque", "variance"), _STAMP + ("position", "velocity", "effort"), _STAMP + ("wrenches",),
                _STAMP + ("whole_body", "area_effort", "relative_error")))
        if self._lay is None:
            return dict(zip(self.topics, (serialize(m) for m in self.messages(est, sec, nsec, joint_names,
                                                                               position, velocity))))
        jt, js, lw, ef = self._lay
        names = joint_names if isinstance(joint_names, tuple) else tuple(joint_names)
        var = est.tau_var if est.tau_var is not None else np.zeros(len(est.tau))
        return dict(zip(self.topics, (
            jt.encode((sec, nsec, est.tau, var)),
            js.encode((sec, nsec, self._model_order(names, position), self._model_order(names, velocity), est.tau)),
            lw.encode((sec, nsec, est.ext_wrenches)),
            ef.encode((sec, nsec, float(est.effort_whole_body), list(est.effort_area.values()),
                       list(est.relative_error.values()))))))

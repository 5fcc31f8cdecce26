"""The human_state and torque_estimator cores driven by a bag, for `exo reestimate`.

The live nodes and this module run the same objects: `kinematics.state_assembler.HumanStateAssembler`
(pairing, IK, rates, accelerations) with `HumanStateParams`, and
`estimation.estimator_core.TorqueEstimatorCore` (synchronization, counters) with
`TorqueEstimatorParams` + `EstimatorParams`; the messages are the bag's, read by
`exo_estimation.convert` (the one message path of the nodes); the outputs are the nodes' messages
(`frame_messages`: the same builders with rosbags classes, rosbags' bytes).

Synchronization (seed 003 §II-D): the rule of `estimation.frame_sync`. Offline, two differences
from the live node, both because a bag has no wall clock:
1. ``stale_timeout_s`` (wall time) never fires while messages come; at the end of the bag the
   frames still waiting are estimated with the groups that never came marked missing (what the
   stale timeout does live);
2. with ``complete=True`` (default for `exo reestimate`) a group without an exact-stamp message is
   decided only once a message past ``t + tol`` is seen, so the nearest message is the nearest of
   all of them; the live node decides on the first message within the tolerance that has
   *arrived* (arrival order depends on DDS timing, not reproducible). Both give the same choice
   when the groups share the state's stamps (the simulated suit, xsens_ingest + insole_ingest at
   the suit rate). ``complete=False`` is the node's greedy rule on the bag's storage order.
tests/test_reestimate_graph.py checks the two paths against each other on a live recording.

Messages cross process boundaries undecoded (`StoredMessage`: type, CDR bytes, stamp) when the
bag's definition of their type is this environment's (`BagTypes.same`): they are then decoded
where they are used (the human_state stage, the estimator workers) with `typestore.exo_typestore`,
which is what `BagReader.decode` does for them; otherwise this process decodes them with the bag's
definitions and passes what the cores read (`convert`'s arrays). A group message's stamp for the
synchronization is read from its header (`StoredMessage.of`). Measured (rosbags, this machine at
load ~5, per 60 Hz frame): ImuFrame 0.14 ms, SegmentKinematics 0.12 ms, LinkWrenches 0.055 ms;
rclpy's `deserialize_message` of the same bytes 0.15, 0.09, 0.055 ms: no gain worth a second
decoder, so rosbags decodes everything, in the process that needs the message.

Estimation jobs (`EstimatorJob`: the state, the chosen group messages, the missing groups) are
independent given their synchronized inputs: `estimator_workers.EstimatorDispatcher` solves them
here or in worker processes (`estimator_workers.EstimatorWorker`, the same code in both), so the
output bag is byte-identical for any number of workers.
"""
from __future__ import annotations

import struct
from types import SimpleNamespace

import numpy as np
from exo_estimation import convert

from .errors import BagError
from .frame_messages import StateMessages
from .typestore import exo_typestore, message_definition


class ReestimateError(BagError):
    """A bag cannot be re-estimated (missing topic, bad parameter file...)."""


# ============================================================================ stored messages
class BagTypes:
    """Which of a bag's message types decode with this environment's definition (cached)."""

    def __init__(self, reader):
        self.reader = reader
        self._same: dict[str, bool] = {}

    def same(self, msgtype: str) -> bool:
        """True when the reader decodes `msgtype` with this environment's definition (the bag
        stores none, or the same text): its raw CDR then decodes with `exo_typestore()` in any
        process exactly as `BagReader.decode` does."""
        hit = self._same.get(msgtype)
        if hit is None:
            store = exo_typestore()
            text = self.reader.definitions.get(msgtype, "")
            hit = self._same[msgtype] = msgtype in store.fielddefs and (
                not text or text == message_definition(store, msgtype)[0])
        return hit


def _header_first(msgtype: str) -> bool:
    """The type's first field is a std_msgs/Header: its stamp is the first 8 bytes of the CDR body."""
    fields = exo_typestore().fielddefs[msgtype][1]
    return bool(fields) and fields[0][0] == "header" and fields[0][1][1] == "std_msgs/msg/Header"


_STAMP = {0: struct.Struct(">iI"), 1: struct.Struct("<iI")}


class StoredMessage:
    """A message passed on undecoded: type, CDR bytes, stamp (s, `convert.stamp_from_msg`).
    Picklable; `decode()` gives the rosbags message of this environment's definition."""

    __slots__ = ("msgtype", "data", "t")

    def __init__(self, msgtype: str, data: bytes, t: float = 0.0):
        self.msgtype, self.data, self.t = msgtype, data, t

    @classmethod
    def of(cls, msgtype: str, data) -> "StoredMessage":
        """With the stamp of its header: read from the CDR (bytes 4-11: header.stamp sec, nanosec,
        after the encapsulation header, its byte 1 the endianness) when the type starts with a
        std_msgs/Header, else from the decoded message."""
        data = bytes(data)
        if _header_first(msgtype) and len(data) >= 12:
            sec, nsec = _STAMP[data[1] & 1].unpack_from(data, 4)
            return cls(msgtype, data, sec + nsec * 1e-9)
        m = cls(msgtype, data)
        m.t = convert.stamp_from_msg(m.decode().header.stamp)
        return m

    def decode(self):
        return exo_typestore().deserialize_cdr(self.data, self.msgtype)

    def __getstate__(self):
        return (self.msgtype, self.data, self.t)

    def __setstate__(self, s):
        self.msgtype, self.data, self.t = s


def group_item(types: BagTypes, m):
    """A sensor group's bag message as the synchronization keeps it: a `StoredMessage`, or (a bag
    definition of its own) the decoded message's fields the estimator reads, with `t`."""
    if types.same(m.msgtype):
        return StoredMessage.of(m.msgtype, m.data)
    return flat_group_message(m.decode())


class Unreadable:
    """A group message whose fields `convert` could not read: the frame that takes it is dropped
    with this error (as when the node assembles it)."""

    __slots__ = ("t", "text")

    def __init__(self, t: float, text: str):
        self.t, self.text = t, text

    def __getstate__(self):
        return (self.t, self.text)

    def __setstate__(self, s):
        self.t, self.text = s


def flat_group_message(msg):
    """What `convert.estimator_frame` reads of an ImuFrame / LinkWrenches / PaexoForces message,
    as a picklable namespace of the flat fields (the message's own stamp as `t`)."""
    from exo_estimation.errors import ExoEstimationError

    t = convert.stamp_from_msg(msg.header.stamp)
    try:
        return _flat(msg, t)
    except ExoEstimationError as exc:
        return Unreadable(t, str(exc))


def _flat(msg, t: float):
    if hasattr(msg, "linear_acceleration") or hasattr(msg, "imus"):
        links, acc = convert.imu_links_and_accelerations(msg)
        return SimpleNamespace(t=t, link_names=links, sensor_names=links, linear_acceleration=acc.ravel())
    if hasattr(msg, "f_rsrf"):
        return SimpleNamespace(t=t, wrenches=_flat_wrenches(msg.wrenches))
    return _flat_wrenches(msg, t)


def _flat_wrenches(msg, t: float = 0.0):
    names, W, frames = convert.link_wrench_arrays_from_msg(msg)
    return SimpleNamespace(t=t, link_names=names, wrenches=W.ravel(), frames=frames)


def decoded(item):
    """A group item as a message object (`StoredMessage` decoded; the flat namespace as it is;
    `Unreadable` raises its error)."""
    if isinstance(item, StoredMessage):
        return item.decode()
    if isinstance(item, Unreadable):
        from exo_estimation.errors import ExoEstimationError
        raise ExoEstimationError(item.text)
    return item


# ============================================================================ human_state
class StateOut:
    """One human state of the human_state stage: its stamp (sec, nanosec, as the HumanState
    message carries it), the model's joint names, the numbers ([base position (3), base
    orientation xyzw (4), base twist (6), base acceleration (6) | position | velocity |
    acceleration (n each) | filter delay]) and its two messages' CDR bytes (human_state,
    joint_states; None for a state read from the bag). Picklable."""

    __slots__ = ("sec", "nsec", "names", "values", "hs", "js")

    def __init__(self, sec: int, nsec: int, names: tuple, values: np.ndarray, hs=None, js=None):
        self.sec, self.nsec, self.names, self.values, self.hs, self.js = sec, nsec, names, values, hs, js

    @property
    def t(self) -> float:
        """The stamp in s, as `convert.stamp_from_msg` reads it from the message."""
        return self.sec + self.nsec * 1e-9

    @property
    def position(self) -> np.ndarray:
        n = len(self.names)
        return self.values[19:19 + n]

    @property
    def velocity(self) -> np.ndarray:
        n = len(self.names)
        return self.values[19 + n:19 + 2 * n]

    def as_dict(self) -> dict:
        """The state as `convert.human_state_from_msg` gives it (for `convert.estimator_frame`)."""
        v, n = self.values, len(self.names)
        return {"t": self.t, "joint_names": self.names, "base_position": v[0:3], "base_orientation_xyzw": v[3:7],
                "base_twist": v[7:13], "base_acceleration": v[13:19], "position": v[19:19 + n],
                "velocity": v[19 + n:19 + 2 * n], "acceleration": v[19 + 2 * n:19 + 3 * n],
                "filter_delay": float(v[19 + 3 * n])}

    @classmethod
    def from_msg(cls, msg) -> "StateOut":
        """A HumanState message of the bag (``--state-from-bag``)."""
        s = convert.human_state_from_msg(msg)
        values = np.concatenate([s["base_position"], s["base_orientation_xyzw"], s["base_twist"],
                                 s["base_acceleration"], s["position"], s["velocity"], s["acceleration"],
                                 [s["filter_delay"]]])
        st = msg.header.stamp
        return cls(int(st.sec), int(st.nanosec), s["joint_names"], values)

    def __getstate__(self):
        return (self.sec, self.nsec, self.names, self.values, self.hs, self.js)

    def __setstate__(self, s):
        self.sec, self.nsec, self.names, self.values, self.hs, self.js = s


class Undecodable:
    """A suit message this process could not read (`convert` raised): counted by the assembler."""

    __slots__ = ("topic", "text")

    def __init__(self, topic: str, text: str):
        self.topic, self.text = topic, text

    def __getstate__(self):
        return (self.topic, self.text)

    def __setstate__(self, s):
        self.topic, self.text = s


def suit_item(types: BagTypes, m, kind: str):
    """A segments (``kind="segments"``) or IMU (``"imu"``) bag message for the human_state stage:
    a `StoredMessage` (decoded there), or, with a bag definition of its own, the decoded frame
    (`convert.segment_kinematics_from_msg` dict / `ImuFrameData`) or `Undecodable`."""
    from exo_estimation.errors import ExoEstimationError

    if types.same(m.msgtype):
        return StoredMessage(m.msgtype, bytes(m.data))
    msg = m.decode()
    try:
        return convert.segment_kinematics_from_msg(msg) if kind == "segments" else convert.imu_frame_from_msg(msg)[1]
    except (ExoEstimationError, AttributeError, ValueError) as exc:
        return Undecodable("xsens/segments" if kind == "segments" else "xsens/imu_frame", str(exc))


class HumanStatePipeline:
    """The human_state node without rclpy: feed the suit's messages with :meth:`feed` (or decoded
    messages with :meth:`on_imu` / :meth:`on_segments`); each returns the states completed by that
    message as `StateOut` (with their human_state and joint_states bytes)."""

    def __init__(self, params=None):
        from exo_estimation.kinematics.state_assembler import HumanStateAssembler, HumanStateParams

        self.params = params or HumanStateParams()
        self.asm = HumanStateAssembler.from_params(self.params)
        self.model, self.tracker, self.urdf = self.asm.model, self.asm.tracker, self.asm.urdf
        p = self.params
        self.topics = {"segments_topic": p.segments_topic, "imu_topic": p.imu_topic,
                       "state_topic": p.state_topic, "joint_states_topic": p.joint_states_topic}
        self.messages = StateMessages(self.model.joint_names, self.model.base_link)

    def feed(self, kind: str, item) -> list:
        """A `suit_item` of kind "imu" or "segments"."""
        if isinstance(item, StoredMessage):
            item = item.decode()
            return self.on_imu(item) if kind == "imu" else self.on_segments(item)
        if kind == "imu" and not self.asm.use_gyros:
            return []
        if isinstance(item, Undecodable):
            self.asm.decode_error(item.topic, ValueError(item.text))
            return []
        return self._outputs(self.asm.add_imu(item) if kind == "imu" else self.asm.add_segments(item))

    def on_imu(self, msg) -> list:
        """An ImuFrame (any message object)."""
        from exo_estimation.errors import ExoEstimationError

        if not self.asm.use_gyros:
            return []
        try:
            _, data = convert.imu_frame_from_msg(msg)
        except (ExoEstimationError, AttributeError, ValueError) as exc:
            self.asm.decode_error("xsens/imu_frame", exc)
            return []
        return self._outputs(self.asm.add_imu(data))

    def on_segments(self, msg) -> list:
        from exo_estimation.errors import ExoEstimationError

        try:
            seg = convert.segment_kinematics_from_msg(msg)
        except (ExoEstimationError, AttributeError, ValueError) as exc:
            self.asm.decode_error("xsens/segments", exc)
            return []
        return self._outputs(self.asm.add_segments(seg))

    def _outputs(self, states) -> list:
        names = self.model.joint_names
        out = []
        for seg, st in states:
            t = seg["t"]
            sec, nsec = convert.stamp_parts(t)
            hs, js = self.messages.encode(st, t)
            values = np.concatenate([st.base_position, st.base_orientation_xyzw, st.base_twist, st.base_acceleration,
                                     st.position, st.velocity, st.acceleration, [st.filter_delay]])
            out.append(StateOut(sec, nsec, names, values, hs, js))
        return out

    def summary(self) -> dict:
        """The counters `exo reestimate` reports."""
        return {"errors": self.asm.errors, "last_error": self.asm.last_error, "pending": self.asm.pending,
                "frames": self.asm.frames}


# ============================================================================ torque_estimator
class EstimatorJob:
    """One synchronized frame: the state (`StateOut`), the chosen group messages (name -> item,
    `group_item`) and the groups missing from it. Picklable."""

    __slots__ = ("t", "state", "groups", "missing")

    def __init__(self, t: float, state, groups: dict, missing: tuple = ()):
        self.t, self.state, self.groups, self.missing = t, state, groups, missing

    @property
    def sec(self) -> int:
        return self.state.sec

    @property
    def nsec(self) -> int:
        return self.state.nsec

    def frame(self):
        """The EstimatorFrame (MeasurementError naming a bad field), as the node assembles it."""
        g = self.groups
        exo = decoded(g["exo"]).wrenches if "exo" in g else None
        return convert.estimator_frame(self.state.as_dict(), decoded(g["imu"]) if "imu" in g else None,
                                       decoded(g["shoes"]) if "shoes" in g else None, exo)

    def __getstate__(self):
        return (self.t, self.state, self.groups, self.missing)

    def __setstate__(self, s):
        self.t, self.state, self.groups, self.missing = s


class EstimatorPipeline:
    """The torque_estimator node without rclpy: :meth:`on_state` (a `StateOut`) and
    :meth:`on_group` (``"imu"``, ``"shoes"``, ``"exo"`` items of `group_item`, stamped) return the
    :class:`EstimatorJob` s they completed; :meth:`finish` releases what still waits at the end of
    the bag; :meth:`collect` counts a solved job (in stamp order) and returns its outputs."""

    def __init__(self, params=None, est_params=None, *, complete: bool = True):
        from exo_estimation.estimation.estimator_core import TorqueEstimatorCore, TorqueEstimatorParams
        from exo_estimation.estimation.params import EstimatorParams

        self.params = params or TorqueEstimatorParams()
        self.core = TorqueEstimatorCore(self.params, est_params or EstimatorParams())
        self.model, self.mode, self.session = self.core.model, self.core.mode, self.core.session
        self.complete = complete
        p = self.params
        self.topics = {"state_topic": p.state_topic, "imu_topic": p.imu_topic, "shoes_topic": p.shoes_topic,
                       "paexo_topic": p.paexo_topic, "torques_topic": p.torques_topic,
                       "torque_states_topic": p.torque_states_topic, "wrenches_topic": p.wrenches_topic,
                       "effort_topic": p.effort_topic}

    # the counters are the core's
    dropped = property(lambda self: self.core.dropped)
    degraded = property(lambda self: self.core.degraded)
    frames = property(lambda self: self.core.frames)
    missing_counts = property(lambda self: self.core.missing_counts)
    last_error = property(lambda self: self.core.last_error)

    def on_state(self, state) -> list:
        self.core.add_state(state, t=state.t)
        return self._jobs(self.core.ready(complete=self.complete))

    def on_group(self, name: str, item) -> list:
        if name not in self.core.groups:
            return []
        self.core.add_group(name, item, t=item.t)
        return self._jobs(self.core.ready(complete=self.complete))

    def finish(self) -> list:
        """End of the bag: the waiting frames go with what they have (the live stale timeout)."""
        return self._jobs(self.core.ready(complete=self.complete, end=True))

    @staticmethod
    def _jobs(ready) -> list:
        return [EstimatorJob(r.t, r.state, r.chosen, tuple(r.missing)) for r in ready]

    def worker_spec(self) -> dict:
        """What a worker process needs to build the same estimator (picklable)."""
        return {"params": self.params, "est_params": self.core.est_params, "topics": dict(self.topics)}

    def collect(self, job: EstimatorJob, result) -> dict | None:
        """Count one solved job (in stamp order) and return its serialized outputs (None: dropped)."""
        if isinstance(result, str):
            self.core.dropped += 1
            self.core.last_error = f"frame t={job.t:.6f}: {result}"
            return None
        outputs, degraded = result
        self.core.count(job.missing, degraded)
        return outputs

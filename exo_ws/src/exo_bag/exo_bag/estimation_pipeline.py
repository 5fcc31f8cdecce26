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

Every message is decoded once, in the reading process, with the bag's own definitions
(`BagReader.decode`), and what the cores read of it (`convert`'s arrays: `suit_item`,
`group_item`) is what goes to the other processes. Measured (rosbags, this machine at load ~5, per
60 Hz frame): ImuFrame 0.14 ms, SegmentKinematics 0.12 ms, LinkWrenches 0.055 ms; rclpy's
`deserialize_message` of the same bytes 0.15, 0.09, 0.055 ms: no gain worth a second decoder
(and rosbags reads old bags with their own definitions). Decoding here rather than in the
human_state process keeps the sequential stage to the pairing and the tracker (decoding was 0.28
of its 2.15 ms per frame at load ~12), and the ImuFrame is decoded once for both its users.

Estimation jobs (`EstimatorJob`: the state, the chosen group messages, the missing groups) are
independent given their synchronized inputs: `estimator_workers.EstimatorDispatcher` solves them
here or in worker processes (`estimator_workers.EstimatorWorker`, the same code in both), so the
output bag is byte-identical for any number of workers.
"""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np
from exo_estimation import convert

from .errors import BagError


class ReestimateError(BagError):
    """A bag cannot be re-estimated (missing topic, bad parameter file...)."""


# ============================================================================ decoded messages
class Names:
    """One tuple object per distinct name list (so that the pickled batches carry each list once)."""

    def __init__(self):
        self._seen: dict = {}

    def __call__(self, names) -> tuple:
        t = tuple(names)
        return self._seen.setdefault(t, t)


class Unreadable:
    """A message whose fields `convert` could not read: counted as the node counts it (a suit
    message: the assembler's decode error; a group message: the frame that takes it is dropped
    with this error)."""

    __slots__ = ("t", "topic", "text")

    def __init__(self, t: float, topic: str, text: str):
        self.t, self.topic, self.text = t, topic, text

    def __getstate__(self):
        return (self.t, self.topic, self.text)

    def __setstate__(self, s):
        self.t, self.topic, self.text = s


_READ_ERRORS = None


def _read_errors() -> tuple:
    global _READ_ERRORS
    if _READ_ERRORS is None:
        from exo_estimation.errors import ExoEstimationError
        _READ_ERRORS = (ExoEstimationError, AttributeError, ValueError)
    return _READ_ERRORS


def suit_item(msg, kind: str, names: Names | None = None):
    """A decoded SegmentKinematics (``kind="segments"``) or ImuFrame (``"imu"``) as the human_state
    stage takes it: `convert.segment_kinematics_from_msg`'s dict / `convert.imu_frame_from_msg`'s
    `ImuFrameData`, or `Unreadable`."""
    names = names or Names()
    try:
        if kind == "segments":
            seg = convert.segment_kinematics_from_msg(msg)
            seg["names"] = names(seg["names"])
            return seg
        _, data = convert.imu_frame_from_msg(msg)
        data.sensor_names, data.link_names = names(data.sensor_names), names(data.link_names)
        return data
    except _read_errors() as exc:
        return Unreadable(0.0, "xsens/segments" if kind == "segments" else "xsens/imu_frame", str(exc))


def group_item(msg, names: Names | None = None):
    """A decoded ImuFrame / LinkWrenches / PaexoForces / JointState (foot contacts) as the synchronization keeps it: what
    `convert.estimator_frame` reads of it, as a picklable namespace of flat fields, with its stamp
    `t` (s); `Unreadable` when `convert` cannot read it."""
    names = names or Names()
    t = convert.stamp_from_msg(msg.header.stamp)
    try:
        if hasattr(msg, "linear_acceleration") or hasattr(msg, "imus"):
            links, acc = convert.imu_links_and_accelerations(msg)
            links = names(links)
            return SimpleNamespace(t=t, link_names=links, sensor_names=links, linear_acceleration=acc.ravel())
        if hasattr(msg, "f_rsrf"):
            return SimpleNamespace(t=t, wrenches=_flat_wrenches(msg.wrenches, names))
        if hasattr(msg, "position") and hasattr(msg, "name"):  # sensor_msgs/JointState: foot contact flags
            return SimpleNamespace(t=t, feet=convert.feet_in_contact(msg))
        return _flat_wrenches(msg, names, t)
    except _read_errors() as exc:
        return Unreadable(t, "", str(exc))


def _flat_wrenches(msg, names: Names, t: float = 0.0):
    n, W, frames = convert.link_wrench_arrays_from_msg(msg)
    return SimpleNamespace(t=t, link_names=names(n), wrenches=W.ravel(), frames=names(frames))


def readable(item):
    """A group item for `convert` (`Unreadable` raises its error, as `convert` did)."""
    if isinstance(item, Unreadable):
        from exo_estimation.errors import ExoEstimationError
        raise ExoEstimationError(item.text)
    return item


# ============================================================================ human_state
class StateOut:
    """One human state of the human_state stage: its stamp (sec, nanosec, as the HumanState
    message carries it; `time` the segment frame's time in s, what the messages are stamped
    from), the joint names and the numbers ([base position (3), base orientation xyzw (4), base
    twist (6), base acceleration (6) | position | velocity | acceleration (n each) | filter
    delay]), readable as the `HumanStateData` attributes. Picklable."""

    __slots__ = ("sec", "nsec", "time", "names", "values", "base")

    def __init__(self, sec: int, nsec: int, time: float, names: tuple, values: np.ndarray, base: str = ""):
        self.sec, self.nsec, self.time, self.names, self.values, self.base = sec, nsec, time, names, values, base

    @property
    def t(self) -> float:
        """The stamp in s, as `convert.stamp_from_msg` reads it from the message."""
        return self.sec + self.nsec * 1e-9

    base_position = property(lambda self: self.values[0:3])
    base_orientation_xyzw = property(lambda self: self.values[3:7])
    base_twist = property(lambda self: self.values[7:13])
    base_acceleration = property(lambda self: self.values[13:19])
    position = property(lambda self: self.values[19:19 + len(self.names)])
    velocity = property(lambda self: self.values[19 + len(self.names):19 + 2 * len(self.names)])
    acceleration = property(lambda self: self.values[19 + 2 * len(self.names):19 + 3 * len(self.names)])
    filter_delay = property(lambda self: float(self.values[-1]))

    def as_dict(self) -> dict:
        """The state as `convert.human_state_from_msg` gives it (for `convert.estimator_frame`)."""
        return {"t": self.t, "joint_names": self.names, "base_position": self.base_position,
                "base_orientation_xyzw": self.base_orientation_xyzw, "base_twist": self.base_twist,
                "base_acceleration": self.base_acceleration, "position": self.position, "velocity": self.velocity,
                "acceleration": self.acceleration, "filter_delay": self.filter_delay}

    @classmethod
    def of(cls, state, t: float, names: tuple, base: str) -> "StateOut":
        """A `HumanStateData` of the segment frame at `t` (s), model joint `names`, base link `base`."""
        sec, nsec = convert.stamp_parts(t)
        values = np.concatenate([state.base_position, state.base_orientation_xyzw, state.base_twist,
                                 state.base_acceleration, state.position, state.velocity, state.acceleration,
                                 [state.filter_delay]])
        return cls(sec, nsec, t, names, values, base)

    @classmethod
    def from_msg(cls, msg) -> "StateOut":
        """A HumanState message of the bag (``--state-from-bag``)."""
        s = convert.human_state_from_msg(msg)
        values = np.concatenate([s["base_position"], s["base_orientation_xyzw"], s["base_twist"],
                                 s["base_acceleration"], s["position"], s["velocity"], s["acceleration"],
                                 [s["filter_delay"]]])
        st = msg.header.stamp
        return cls(int(st.sec), int(st.nanosec), s["t"], s["joint_names"], values)

    def __getstate__(self):
        return (self.sec, self.nsec, self.time, self.names, self.values, self.base)

    def __setstate__(self, s):
        self.sec, self.nsec, self.time, self.names, self.values, self.base = s


class HumanStatePipeline:
    """The human_state node without rclpy: :meth:`feed` the suit's messages as `suit_item` s, in
    storage order; each returns the states completed by that message as `StateOut` (their
    messages: `frame_messages.StateMessages`)."""

    def __init__(self, params=None):
        from exo_estimation.kinematics.state_assembler import HumanStateAssembler, HumanStateParams

        self.params = params or HumanStateParams()
        self.asm = HumanStateAssembler.from_params(self.params)
        self.model, self.tracker, self.urdf = self.asm.model, self.asm.tracker, self.asm.urdf
        p = self.params
        self.topics = {"segments_topic": p.segments_topic, "imu_topic": p.imu_topic,
                       "state_topic": p.state_topic, "joint_states_topic": p.joint_states_topic}

    def feed(self, kind: str, item) -> list:
        """A `suit_item` of kind "imu" or "segments" (what the node's callbacks do with the message)."""
        if kind == "imu" and not self.asm.use_gyros:
            return []
        if isinstance(item, Unreadable):
            self.asm.decode_error(item.topic, ValueError(item.text))
            return []
        states = self.asm.add_imu(item) if kind == "imu" else self.asm.add_segments(item)
        names, base = self.model.joint_names, self.model.base_link
        return [StateOut.of(st, seg["t"], names, base) for seg, st in states]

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
        exo = convert.exo_link_wrenches(readable(g["exo"])) if "exo" in g else None
        frame = convert.estimator_frame(self.state.as_dict(), readable(g["imu"]) if "imu" in g else None,
                                        readable(g["shoes"]) if "shoes" in g else None, exo)
        if "contacts" in g:
            frame.foot_contacts = readable(g["contacts"]).feet
        return frame

    def __getstate__(self):
        return (self.t, self.state, self.groups, self.missing)

    def __setstate__(self, s):
        self.t, self.state, self.groups, self.missing = s


class EstimatorPipeline:
    """The torque_estimator node without rclpy: :meth:`on_state` (a `StateOut`) and
    :meth:`on_group` (``"imu"``, ``"shoes"``, ``"exo"``, ``"contacts"`` items of `group_item`, stamped) return the
    :class:`EstimatorJob` s they completed; :meth:`finish` releases what still waits at the end of
    the bag; :meth:`collect` counts a solved job (in stamp order) and returns its outputs."""

    def __init__(self, params=None, est_params=None, *, complete: bool = True):
        from exo_estimation.estimation.estimator_core import TorqueEstimatorCore, TorqueEstimatorParams
        from exo_estimation.estimation.params import EstimatorParams

        self.params = params or TorqueEstimatorParams()
        self.core = TorqueEstimatorCore(self.params, est_params or EstimatorParams())
        self.model, self.mode, self.session = self.core.model, self.core.mode, self.core.session
        self.complete = complete
        # ground contacts detected from the feet's motion (no recorded flags): the detector follows
        # the frames in order, so it runs here, on each job as it is released (the sequential
        # stage), and the job carries the feet it found as a "contacts" group: the frames can then
        # be solved in any order and in any process (--jobs N) with the same result
        est = self.core.est
        self.detector = est.contact_detector if "contacts" not in self.core.groups else None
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

    def _jobs(self, ready) -> list:
        jobs = [EstimatorJob(r.t, r.state, r.chosen, tuple(r.missing)) for r in ready]
        if self.detector is not None:
            for job in jobs:
                self._detect_contacts(job)
        return jobs

    def _detect_contacts(self, job: EstimatorJob) -> None:
        """The feet in contact at the job's state (`ContactDetector`, in job order), as its
        "contacts" group; a state the estimator rejects is left to fail there (not detected)."""
        from exo_estimation.errors import ExoEstimationError

        frame = convert.estimator_frame(job.state.as_dict())
        try:
            soles = self.core.est.sole_points(frame)
        except ExoEstimationError:
            return
        on = self.detector.update(float(frame.t), soles)
        feet = tuple(f for f, c in zip(self.core.est.contact_links, on) if c)
        job.groups = dict(job.groups, contacts=SimpleNamespace(t=job.t, feet=feet))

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

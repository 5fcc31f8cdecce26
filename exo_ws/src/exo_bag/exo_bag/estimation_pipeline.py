"""The human_state and torque_estimator node logic without DDS, for `exo reestimate`.

The two nodes keep their per-message logic (IMU/segment pairing, stamp synchronization) in
their ``rclpy`` classes; these two classes are the same logic, message for message, driven by
raw CDR payloads from a bag instead of subscriptions:

- :class:`HumanStatePipeline` = ``exo_estimation.nodes.human_state.HumanStateNode``
  (``on_imu`` / ``on_segments`` / ``_process``): core ``kinematics.state_tracker.HumanStateTracker``
  built with the node's parameters and defaults; the output is the node's serialized
  ``human_state`` / ``joint_states`` (``convert.human_state_to_cdr`` / ``joint_state_to_cdr``).
- :class:`EstimatorPipeline` = ``exo_estimation.nodes.torque_estimator.TorqueEstimatorNode``
  (``on_state`` / ``on_group`` / ``process`` / ``estimate``): core ``estimation.estimator.Estimator``
  with ``torque_estimator.params_from_node``; the frame is assembled by
  ``convert.estimator_frame_from_msgs`` from the rclpy messages the node would receive (payloads
  are deserialized only when chosen for a frame), and the outputs are the node's messages.

Synchronization (seed 003 §II-D; torque_estimator docstring), one rule for the node and this
pipeline: ``exo_estimation.estimation.frame_sync`` (buffers in stamp order, ``group_choice``). A human state at stamp t takes, per
sensor group, the message whose stamp is nearest t within ``sync_tolerance_s``; a group that has
none once its newer messages passed t is missing from that frame (degraded). Offline, two
differences from the live node, both because a bag has no wall clock:
1. ``stale_timeout_s`` (wall time) never fires while messages come; at the end of the bag the
   frames still waiting are estimated with the groups that never came marked missing (what the
   stale timeout does live);
2. with ``complete=True`` (default for `exo reestimate`) a group without an exact-stamp message is
   decided only once a message past ``t + tol`` is seen, so the nearest message is the nearest of
   all of them; the live node decides on the first message within the tolerance that has
   *arrived* (arrival order depends on DDS timing, not reproducible). Both give the same choice
   when the groups share the state's stamps (the simulated suit, xsens_ingest + insole_ingest at
   the suit rate). ``complete=False`` is the node's greedy rule on the bag's storage order.

Both rules (human_state's IMU/segment pairing, the estimator's group synchronization) exist once,
in exo_estimation (``kinematics.state_assembler``, ``estimation.frame_sync``); only the decoding
and the output serialization are this module's. tests/test_reestimate_graph.py checks the two
paths against each other on a live recording.
"""
from __future__ import annotations

import struct
from typing import Mapping

import numpy as np
from exo_estimation.estimation.frame_sync import WAIT, StampBuffer, group_choice
from exo_estimation.nodes import convert

from .errors import BagError

#: the topics the two nodes read / write by default (parameter name -> topic)
HUMAN_STATE_TOPICS = {"segments_topic": "xsens/segments", "imu_topic": "xsens/imu_frame",
                      "state_topic": "human_state", "joint_states_topic": "joint_states"}
ESTIMATOR_TOPICS = {"state_topic": "human_state", "imu_topic": "xsens/imu_frame",
                    "shoes_topic": "shoes/wrenches", "paexo_topic": "paexo/forces",
                    "torques_topic": "joint_torques", "torque_states_topic": "joint_torques/joint_states",
                    "wrenches_topic": "estimator/wrenches", "effort_topic": "effort"}


class ReestimateError(BagError):
    """A bag cannot be re-estimated (missing topic, bad parameter file...)."""


def node_parameters(path: str | None, node_name: str) -> dict:
    """The ``ros__parameters`` of ``node_name`` in a standard ROS 2 parameter YAML file.

    ``/**`` (wildcard) entries first, then ``node_name`` / ``/node_name`` override them; a flat
    mapping without ``ros__parameters`` is not accepted (the file is the nodes' file).
    """
    if not path:
        return {}
    import yaml
    try:
        with open(path, encoding="utf-8") as fh:
            data = yaml.safe_load(fh) or {}
    except (OSError, yaml.YAMLError) as exc:
        raise ReestimateError(f"--params {path}: cannot read ROS 2 parameter file: {exc}", path) from None
    if not isinstance(data, Mapping):
        raise ReestimateError(f"--params {path}: not a mapping of node names", path)
    out: dict = {}
    for key in ("/**", node_name, "/" + node_name):
        entry = data.get(key)
        if entry is None:
            continue
        if not isinstance(entry, Mapping) or not isinstance(entry.get("ros__parameters", {}), Mapping):
            raise ReestimateError(f"--params {path}: '{key}' must hold 'ros__parameters:' (a mapping)", path)
        out.update(entry.get("ros__parameters") or {})
    return out


def _getter(params: Mapping):
    """`P(name, default)` as the nodes' ``declare_parameter(name, default).value``."""
    return lambda name, default: params.get(name, default)


def stamp_parts(raw: bytes) -> tuple[int, int]:
    """(sec, nanosec) of the std_msgs/Header that opens a serialized message."""
    if len(raw) >= 12 and raw[0] == 0 and raw[1] == 1:
        return struct.unpack_from("<iI", raw, 4)
    from std_msgs.msg import Header
    from rclpy.serialization import deserialize_message
    st = deserialize_message(bytes(raw), Header).stamp  # pragma: no cover (our writers are little endian)
    return int(st.sec), int(st.nanosec)


def cdr_stamp(raw: bytes) -> float:
    """Header stamp (s) of a serialized message whose first field is a std_msgs/Header."""
    if len(raw) >= 12 and raw[0] == 0 and raw[1] == 1:
        sec, nsec = struct.unpack_from("<iI", raw, 4)
        return sec + nsec * 1e-9
    from std_msgs.msg import Header
    from rclpy.serialization import deserialize_message
    # big-endian or other encapsulation: the Header is the message's first member
    st = deserialize_message(raw, Header).stamp  # pragma: no cover (our writers are little endian)
    return st.sec + st.nanosec * 1e-9


# ============================================================================ fast message views
# rclpy's deserialization costs ~0.5-1 ms per ImuFrame / HumanState (a third of the estimator's
# time). These views decode the XCDR1 little-endian payload (the layouts of convert.*_to_cdr) into
# objects with the attributes `convert.estimator_frame_from_msgs` and the node's `estimate` read,
# holding the same doubles; any other encapsulation goes through rclpy. Checked against rclpy's
# messages in test_reestimate.py (frames equal bit for bit).
class _NS:
    def __init__(self, **kw):
        self.__dict__.update(kw)


def _xyz(v) -> _NS:
    return _NS(x=v[0], y=v[1], z=v[2])


def _time(sec: int, nsec: int):
    from builtin_interfaces.msg import Time
    return Time(sec=sec, nanosec=nsec)


def _le(raw) -> bool:
    return len(raw) >= 12 and raw[0] == 0 and raw[1] == 1


def human_state_view(raw: bytes):
    """Serialized exo_msgs/HumanState -> an object with the message's fields (see above)."""
    from exo_msgs.msg import HumanState
    from rclpy.serialization import deserialize_message

    from exo_estimation.nodes.convert import _Cdr
    if not _le(raw):
        return deserialize_message(bytes(raw), HumanState)
    c = _Cdr(raw)
    sec, nsec = c.i32(), c.u32()
    frame_id, base_link = c.string(), c.string()
    b = c.doubles(19)
    names = list(_cached_strings(c, "human_state.joint_names"))
    pos = c.doubles(c.u32())
    vel = c.doubles(c.u32())
    acc = c.doubles(c.u32())
    delay = float(c.doubles(1)[0])
    return _NS(header=_NS(stamp=_time(sec, nsec), frame_id=frame_id), base_link=base_link,
               base_pose=_NS(position=_xyz(b[0:3]), orientation=_NS(x=b[3], y=b[4], z=b[5], w=b[6])),
               base_twist=_NS(linear=_xyz(b[7:10]), angular=_xyz(b[10:13])),
               base_acceleration=_NS(linear=_xyz(b[13:16]), angular=_xyz(b[16:19])),
               joint_names=names, position=pos, velocity=vel, acceleration=acc, filter_delay=delay)


_IMU_MEMO: dict = {}
_STRINGS_SEEN: dict = {}


def _cached_strings(c, slot: str) -> tuple:
    """``tuple(c.strings())`` at the reader's position; when the encoded block there is byte-equal
    to the one last decoded for ``slot`` (the same name list, every frame), it is skipped."""
    c.align(4)
    hit = _STRINGS_SEEN.get(slot)
    if hit is not None:
        block, names = hit
        if c.b[c.p:c.p + len(block)] == block:
            c.p += len(block)
            return names
    p0 = c.p
    names = tuple(c.strings())
    _STRINGS_SEEN[slot] = (bytes(c.b[p0:c.p]), names)
    return names


def imu_frame_from_cdr_fast(raw: bytes):
    """``convert.imu_frame_from_cdr`` (same arrays): name lists skipped when repeated, the per-IMU
    doubles gathered in one numpy indexing."""
    from exo_estimation.ingest.imu_from_mvn import ImuFrameData
    from exo_estimation.nodes.convert import _Cdr, imu_frame_from_cdr
    if not _le(raw):
        return imu_frame_from_cdr(raw)
    c = _Cdr(raw)
    t = c.stamp()
    c.string()
    counter = c.u32()
    sensors, links = _cached_strings(c, "imu.sensors"), _cached_strings(c, "imu.links")
    n = c.u32()
    b, p = c.b, c.p
    rows = []
    for _ in range(n):
        p += 8  # stamp (p is 4-aligned here)
        ln = int.from_bytes(b[p:p + 4], "little")
        p += 4 + ln
        r = (p - 4) % 8
        if r:
            p += 8 - r
        rows.append((p - 4) // 8)
        p += 8 * 37
        r = (p - 4) % 4
        if r:
            p += 4 - r
    if p > len(b):
        raise ValueError(f"ImuFrame: {len(b)} bytes, {p} needed")
    if n:
        base = np.frombuffer(b, dtype="<f8", count=(len(b) - 4) // 8, offset=4)
        v = base[np.asarray(rows, dtype=np.intp)[:, None] + np.arange(28)]
        q, w, a = v[:, 0:4].copy(), v[:, 13:16].copy(), v[:, 25:28].copy()
    else:
        q, w, a = np.empty((0, 4)), np.empty((0, 3)), np.empty((0, 3))
    return t, ImuFrameData(counter, sensors, links, q, w, a)


def imu_frame_decoded(raw: bytes):
    """``convert.imu_frame_from_cdr(raw)``, remembered for the last few payloads (by identity, the
    payload kept alive): human_state and the estimator decode the same ImuFrame (read only)."""
    hit = _IMU_MEMO.get(id(raw))
    if hit is not None and hit[0] is raw:
        return hit[1]
    d = imu_frame_from_cdr_fast(raw)
    if len(_IMU_MEMO) >= 16:
        del _IMU_MEMO[next(iter(_IMU_MEMO))]
    _IMU_MEMO[id(raw)] = (raw, d)
    return d


def imu_frame_view(raw: bytes):
    """Serialized exo_msgs/ImuFrame -> an object with link_names, sensor_names, imus[k].linear_acceleration."""
    from exo_msgs.msg import ImuFrame
    from rclpy.serialization import deserialize_message

    if not _le(raw):
        return deserialize_message(bytes(raw), ImuFrame)
    _, d = imu_frame_decoded(raw)
    return _NS(sensor_names=list(d.sensor_names), link_names=list(d.link_names),
               imus=[_NS(linear_acceleration=_xyz(a)) for a in d.proper_acceleration])


def link_wrenches_view(raw: bytes):
    """Serialized exo_msgs/LinkWrenches -> an object with header, source, wrenches[k] (link_name,
    frame, wrench.force/torque)."""
    from exo_msgs.msg import LinkWrenches
    from rclpy.serialization import deserialize_message

    from exo_estimation.nodes.convert import _Cdr
    if not _le(raw):
        return deserialize_message(bytes(raw), LinkWrenches)
    c = _Cdr(raw)
    sec, nsec = c.i32(), c.u32()
    frame_id, source = c.string(), c.string()
    ws = []
    for _ in range(c.u32()):
        link, frame = c.string(), c.string()
        v = c.doubles(3 + 6 + 36)
        ws.append(_NS(link_name=link, frame=frame, point=_xyz(v[0:3]),
                      wrench=_NS(force=_xyz(v[3:6]), torque=_xyz(v[6:9]))))
    return _NS(header=_NS(stamp=_time(sec, nsec), frame_id=frame_id), source=source, wrenches=ws)


def _link_wrench_arrays_cdr(raw: bytes) -> tuple:
    """``convert.link_wrench_arrays_from_msg`` of a serialized LinkWrenches (XCDR1 LE)."""
    from exo_estimation.nodes.convert import _Cdr
    c = _Cdr(raw)
    c.i32(), c.u32(), c.string(), c.string()
    names, rows, frames = [], [], []
    for _ in range(c.u32()):
        link, frame = c.string(), c.string()
        rows.append(c.doubles(3 + 6 + 36)[3:9])
        names.append(link)
        frames.append(frame or "link")
    return tuple(names), np.array(rows).reshape(-1, 6), tuple(frames)


def estimator_frame_from_cdr(state: bytes, imu: bytes | None, shoes: bytes | None, exo: bytes | None):
    """``convert.estimator_frame_from_msgs`` of the serialized messages (None: group missing),
    decoded straight into the frame's arrays (no message objects: a quarter of the worker's time
    went into the views and back); the same doubles bit for bit (test_reestimate.py compares the
    outputs with the rclpy path). Any encapsulation but XCDR1 LE goes through the views."""
    from exo_estimation.estimation.frame import EstimatorFrame
    exo_w = None
    if exo is not None:
        from exo_msgs.msg import PaexoForces
        from rclpy.serialization import deserialize_message
        exo_w = deserialize_message(exo, PaexoForces).wrenches
    if not (_le(state) and (imu is None or _le(imu)) and (shoes is None or _le(shoes))):
        return convert.estimator_frame_from_msgs(human_state_view(state), None if imu is None else imu_frame_view(imu),
                                                 None if shoes is None else link_wrenches_view(shoes), exo_w)
    c = convert._Cdr(state)
    sec, nsec = c.i32(), c.u32()
    c.string(), c.string()
    b = c.doubles(19)
    names = _cached_strings(c, "human_state.joint_names")
    pos = c.doubles(c.u32())
    vel = c.doubles(c.u32())
    acc = c.doubles(c.u32())
    kw = {}
    if imu is not None:
        _, d = imu_frame_decoded(imu)
        a = d.proper_acceleration
        links = d.link_names if len(d.link_names) == len(a) else d.sensor_names
        if len(links) != len(a):
            from exo_estimation.errors import MeasurementError
            raise MeasurementError("imu_frame.link_names", f"{len(links)} names for {len(a)} IMUs")
        kw["imu_links"], kw["imu_acc"] = tuple(links), a
    if shoes is not None:
        kw.update(convert.contact_fields(*_link_wrench_arrays_cdr(shoes)))
    if exo_w:
        kw.update(convert.exo_fields(exo_w))
    return EstimatorFrame(base_pos=b[0:3], base_quat_xyzw=b[3:7], base_twist=b[7:13], base_acc=b[13:19],
                          s=pos, ds=vel, dds=acc, joint_names=names, t=sec + nsec * 1e-9, **kw)


def link_wrenches_cdr(wrenches: dict, source: str, stamp) -> bytes:
    """Serialized exo_msgs/LinkWrenches of the node's ``link_wrenches_to_msg(wrenches, source, t)``
    with ``header.stamp = stamp`` (builtin_interfaces/Time), as rclpy serializes it."""
    from exo_estimation.nodes.convert import link_wrenches_to_cdr
    raw = bytearray(link_wrenches_to_cdr(wrenches, source, 0.0))
    struct.pack_into("<iI", raw, 4, int(stamp.sec), int(stamp.nanosec))
    return bytes(raw)


# ============================================================================ human_state
class HumanStatePipeline:
    """``HumanStateNode`` without rclpy: feed raw CDR with :meth:`on_imu` / :meth:`on_segments`;
    each returns the frames completed by that message as ``(t, human_state_cdr, joint_states_cdr)``.
    The pairing and the tracker are the node's own (``kinematics.state_assembler``), built from the
    same parameters; only the decoding differs (the memoized fast ImuFrame decoder)."""

    def __init__(self, params: Mapping | None = None):
        from exo_estimation.kinematics.state_assembler import HumanStateAssembler

        P = _getter(params or {})
        self.asm = HumanStateAssembler.from_parameters(P)
        self.model, self.tracker, self.urdf = self.asm.model, self.asm.tracker, self.asm.urdf
        self.topics = {k: str(P(k, v)) for k, v in HUMAN_STATE_TOPICS.items()}

    def on_imu(self, raw: bytes) -> list:
        if not self.asm.use_gyros:
            return []
        try:
            _, data = imu_frame_decoded(raw)
        except (ValueError, IndexError, UnicodeDecodeError) as exc:
            self.asm.decode_error("xsens/imu_frame", exc)
            return []
        return self._serialized(self.asm.add_imu(data))

    def on_segments(self, raw: bytes) -> list:
        try:
            seg = convert.segment_kinematics_from_cdr(raw)
        except (ValueError, IndexError, UnicodeDecodeError) as exc:
            self.asm.decode_error("xsens/segments", exc)
            return []
        return self._serialized(self.asm.add_segments(seg))

    def _serialized(self, states) -> list:
        names, base = self.model.joint_names, self.model.base_link
        return [(seg["t"], convert.human_state_to_cdr(st, names, base, seg["t"]),
                 convert.joint_state_to_cdr(names, st.position, st.velocity, seg["t"])) for seg, st in states]

    @property
    def errors(self) -> int:
        return self.asm.errors

    @property
    def last_error(self) -> str:
        return self.asm.last_error

    @property
    def frames(self) -> int:
        return self.asm.frames

    @property
    def pending(self) -> int:
        """Segment frames still waiting for their ImuFrame (the node would keep them waiting too)."""
        return self.asm.pending


# ============================================================================ torque_estimator
class _Buffer(StampBuffer):
    """`frame_sync.StampBuffer` of raw CDR payloads, decoded when chosen (rclpy path)."""

    def __init__(self, msgtype, maxlen: int = 400, view=None):
        super().__init__(maxlen)
        self.msgtype = msgtype
        self.view = view

    @property
    def raw(self) -> list:
        return self.items

    def message(self, i: int):
        from rclpy.serialization import deserialize_message

        m = self.items[i]
        if isinstance(m, (bytes, bytearray, memoryview)):
            m = self.items[i] = self.view(m) if self.view else deserialize_message(bytes(m), self.msgtype)
        return m


class EstimatorPipeline:
    """``TorqueEstimatorNode`` without rclpy. Feed :meth:`on_state` (human_state CDR or message)
    and :meth:`on_group` (``"imu"``, ``"shoes"``, ``"exo"`` raw CDR); each returns the frames it
    completed: with ``fast`` (default) as :class:`EstimatorJob` s (inputs decoded by the views
    above; solve them with :class:`EstimatorDispatcher` / :class:`EstimatorCore`, which count them
    through :meth:`collect` and serialize the four outputs directly, bytes field-equal to rclpy's),
    otherwise as ``{output topic: rclpy message}`` dicts (the node's exact path, header stamps =
    the state's). :meth:`finish` releases what still waits at the end of the bag."""

    def __init__(self, params: Mapping | None = None, *, mode: str | None = None, session: str | None = None,
                 urdf: str | None = None, complete: bool = True, fast: bool = True):
        from exo_msgs.msg import ImuFrame, LinkWrenches, PaexoForces

        from exo_estimation.estimation.estimator import Estimator
        from exo_estimation.model.human_model import HumanModel
        from exo_estimation.nodes.torque_estimator import DEFAULT_URDF, params_from_node

        params = dict(params or {})
        self.params = params
        P = _getter(params)
        self.urdf = str(urdf or P("urdf_path", DEFAULT_URDF))
        self.mode = str(mode or P("mode", "sot"))
        self.session = str(session or P("session", "WE"))
        self.tol = float(P("sync_tolerance_s", 0.005))
        self.stale = float(P("stale_timeout_s", 0.5))
        self.want_var = bool(P("compute_variance", True))
        self.complete = complete
        est_params = params_from_node(P)
        self.model = HumanModel.from_urdf(self.urdf)
        self.est = Estimator(self.model, est_params, mode=self.mode, session=self.session)
        self.topics = {k: str(P(k, v)) for k, v in ESTIMATOR_TOPICS.items()}
        self.fast = fast
        self.groups = {"imu": _Buffer(ImuFrame, view=imu_frame_view if fast else None),
                       "shoes": _Buffer(LinkWrenches, view=link_wrenches_view if fast else None)}
        if self.session == "WE":
            self.groups["exo"] = _Buffer(PaexoForces)
        self.pending: list = []  # (t, HumanState message)
        self.frames = self.dropped = self.degraded = 0
        self.last_error = ""
        self.missing_counts: dict[str, int] = {}

    def on_state(self, state) -> list:
        from exo_msgs.msg import HumanState
        from rclpy.serialization import deserialize_message

        if self.fast:  # the payload goes to the job as is, decoded where it is solved
            if not isinstance(state, (bytes, bytearray, memoryview)):
                from rclpy.serialization import serialize_message
                state = serialize_message(state)
            sec, nsec = stamp_parts(state)
            self.pending.append((sec + nsec * 1e-9, (bytes(state), sec, nsec)))
            return self.process()
        if isinstance(state, (bytes, bytearray, memoryview)):
            state = deserialize_message(bytes(state), HumanState)
        self.pending.append((convert.stamp_from_msg(state.header.stamp), state))
        return self.process()

    def on_group(self, name: str, raw: bytes) -> list:
        if name not in self.groups:
            return []
        self.groups[name].push(cdr_stamp(raw), raw)
        return self.process()

    def finish(self) -> list:
        """End of the bag: the waiting frames go with what they have (the live stale timeout)."""
        return self.process(final=True)

    def process(self, final: bool = False) -> list:
        out: list = []
        while self.pending:
            t, state = self.pending[0]
            chosen, missing = {}, []
            for name, buf in self.groups.items():  # the node's rule (exo_estimation frame_sync)
                i = group_choice(buf, t, self.tol, complete=self.complete, give_up=final)
                if i is WAIT:
                    return out  # wait for it
                if i is None:
                    missing.append(name)  # passed (or the bag ended): removed from this frame
                else:
                    chosen[name] = bytes(buf.items[i]) if self.fast else buf.message(i)
            self.pending.pop(0)
            r = self.estimate(t, state, chosen, missing)
            if r is not None:
                out.append(r)
            for buf in self.groups.values():
                buf.drop_before(t - 2 * self.tol - self.stale)
        return out


    def estimate(self, t: float, state, chosen: dict, missing: list):
        """The node's ``estimate``. ``fast``: the frame is assembled here and returned as an
        :class:`EstimatorJob` (solved by :class:`EstimatorCore`, here or in a worker, and counted by
        :meth:`collect`); otherwise the node's rclpy path: the four output messages (None: dropped)."""
        from exo_estimation.errors import ExoEstimationError
        if self.fast:
            raw, sec, nsec = state
            return EstimatorJob(t, sec, nsec, (raw, chosen.get("imu"), chosen.get("shoes"), chosen.get("exo")),
                                tuple(missing))
        try:
            exo = chosen["exo"].wrenches if "exo" in chosen else None
            frame = convert.estimator_frame_from_msgs(state, chosen.get("imu"), chosen.get("shoes"), exo)
            r = self.est.estimate(frame, want_var=self.want_var)
        except ExoEstimationError as exc:
            self.dropped += 1
            self.last_error = f"frame t={t:.6f}: {exc}"
            return None
        self._count(tuple(missing), r.degraded)
        tau_msg, js, w, e = convert.estimate_to_msgs(self.model, r, state)
        T = self.topics
        return {T["torques_topic"]: tau_msg, T["torque_states_topic"]: js, T["wrenches_topic"]: w,
                T["effort_topic"]: e}

    def _count(self, missing: tuple, degraded) -> None:
        self.frames += 1
        flags = sorted(set(missing) | set(degraded))
        if flags:
            self.degraded += 1
            for f in flags:
                self.missing_counts[f] = self.missing_counts.get(f, 0) + 1

    def core_spec(self) -> dict:
        """What a worker process needs to build the same :class:`EstimatorCore` (picklable)."""
        return {"params": self.params, "urdf": self.urdf, "mode": self.mode, "session": self.session,
                "want_var": self.want_var, "topics": dict(self.topics)}

    def collect(self, job: "EstimatorJob", result) -> dict | None:
        """Count one solved job (in stamp order) and return its serialized outputs (None: dropped)."""
        if isinstance(result, str):
            self.dropped += 1
            self.last_error = f"frame t={job.t:.6f}: {result}"
            return None
        outputs, degraded = result
        self._count(job.missing, degraded)
        return outputs


# ============================================================================ estimator jobs
class EstimatorJob:
    """One synchronized frame, compact: the state's stamp and the serialized payloads chosen by the
    synchronization (human_state, imu, shoes, exo; None = missing), no rclpy message: what a
    worker decodes (the views above), assembles (``convert.estimator_frame_from_msgs``) and solves."""

    __slots__ = ("t", "sec", "nsec", "frame", "missing")

    def __init__(self, t: float, sec: int, nsec: int, frame, missing: tuple = ()):
        self.t, self.sec, self.nsec, self.frame, self.missing = t, sec, nsec, frame, missing

    def __getstate__(self):
        return (self.t, self.sec, self.nsec, self.frame, self.missing)

    def __setstate__(self, s):
        self.t, self.sec, self.nsec, self.frame, self.missing = s


_WRENCH_TEMPLATES: dict = {}


def link_wrenches_fast_cdr(links, W, source: str, sec: int, nsec: int) -> bytes:
    """``link_wrenches_cdr(dict(zip(links, W)), source, stamp)`` from a template per link list:
    the layout (strings, alignment, zero points and covariances) is fixed, only the stamp and the
    (L, 6) wrenches are filled in (same bytes, test_reestimate.py)."""
    key = (tuple(links), source)
    if len(set(key[0])) != len(key[0]):  # a repeated link: the dict keeps the last one
        return link_wrenches_cdr(dict(zip(links, W)), source, _NS(sec=sec, nanosec=nsec))
    tp = _WRENCH_TEMPLATES.get(key)
    if tp is None:
        w = convert._CdrWriter()
        w.stamp(0.0)
        w.string("")
        w.string(source)
        w.u32(len(links))
        offs = []
        for link in links:
            w.string(link)
            w.string("link")
            w.align(8)
            offs.append(len(w.b) + 24)  # after the application point (3 doubles)
            w.b += bytes(8 * 45)
        idx = (np.asarray(offs, dtype=np.intp)[:, None] + np.arange(48)).ravel() if offs else np.zeros(0, np.intp)
        tp = _WRENCH_TEMPLATES[key] = (bytes(w.b), idx)
    buf = bytearray(tp[0])
    struct.pack_into("<iI", buf, 4, int(sec), int(nsec))
    if len(links):
        np.frombuffer(buf, dtype=np.uint8)[tp[1]] = np.ascontiguousarray(
            np.asarray(W, dtype="<f8").reshape(len(links), 6)[:, :6]).view(np.uint8).ravel()
    return bytes(buf)


class EstimatorCore:
    """The estimator stage of one process: ``Estimator.estimate`` + the four serialized outputs
    (bytes field-equal to the node's rclpy messages, test_reestimate.py). Stateless across frames,
    so jobs may be solved in any process; :meth:`run` keeps their order."""

    def __init__(self, model, est, want_var: bool, topics: Mapping):
        self.model, self.est, self.want_var, self.topics = model, est, want_var, dict(topics)

    @classmethod
    def build(cls, spec: Mapping) -> "EstimatorCore":
        from exo_estimation.estimation.estimator import Estimator
        from exo_estimation.model.human_model import HumanModel
        from exo_estimation.nodes.torque_estimator import params_from_node

        model = HumanModel.from_urdf(spec["urdf"])
        est = Estimator(model, params_from_node(_getter(spec["params"])), mode=spec["mode"], session=spec["session"])
        return cls(model, est, spec["want_var"], spec["topics"])

    def solve(self, job: EstimatorJob):
        """(outputs {topic: bytes}, degraded groups) or the error text (frame dropped)."""
        from exo_estimation.errors import ExoEstimationError

        try:
            f = self.frame(job.frame)
            r = self.est.estimate(f, want_var=self.want_var)
            n = self.model.n_joints
            idx = self.model.joint_indices(f.joint_names) if f.joint_names else np.arange(n)
            pos, vel = np.zeros(n), np.zeros(n)
            pos[idx], vel[idx] = f.s, f.ds
        except ExoEstimationError as exc:
            return str(exc)
        sec, nsec, T = job.sec, job.nsec, self.topics
        w = link_wrenches_fast_cdr(r.ext_wrench_links, r.ext_wrenches, "estimate", sec, nsec)
        return ({T["torques_topic"]: convert.joint_torques_to_cdr(r, sec, nsec),
                 T["torque_states_topic"]: convert.joint_torque_state_to_cdr(r, pos, vel, sec, nsec),
                 T["wrenches_topic"]: w, T["effort_topic"]: convert.effort_to_cdr(r, sec, nsec)}, tuple(r.degraded))

    @staticmethod
    def frame(payloads):
        """The node's frame assembly from the serialized messages (an EstimatorFrame passes)."""
        if not isinstance(payloads, tuple):
            return payloads
        return estimator_frame_from_cdr(*payloads)

    def run(self, jobs) -> list:
        return [self.solve(j) for j in jobs]


_WORKER_CORE: EstimatorCore | None = None
_WORKER_ERROR = ""


def _worker_init(spec: Mapping) -> None:
    """Pool initializer: one Estimator per worker, built once; Ctrl-C is the parent's to handle.
    A failure is kept and raised by the first task (an initializer that raises would make the
    pool restart workers forever)."""
    import signal
    global _WORKER_CORE, _WORKER_ERROR
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        _WORKER_CORE = EstimatorCore.build(spec)
    except Exception as exc:  # noqa: BLE001 - reported to the parent by _worker_run
        _WORKER_ERROR = f"{type(exc).__name__}: {exc}"


def _worker_run(jobs: list) -> list:
    if _WORKER_CORE is None:
        raise RuntimeError(f"reestimate worker could not build its estimator: {_WORKER_ERROR}")
    return _WORKER_CORE.run(jobs)


class EstimatorDispatcher:
    """Solves :class:`EstimatorJob` s in chunks. ``jobs=1``: in this process, as they come.
    ``jobs=N>1``: ``N`` worker processes (multiprocessing 'forkserver' context, each with its own
    Estimator built once); this process keeps the sequential stages (reading, human_state,
    synchronization, writing) and never solves a chunk itself: on 2 cores, 2 workers + this one
    measured 9.2x real time where 1 worker + this one solving when the worker lagged gave 7.5x
    (this process, saturated by human_state, became the bottleneck). At most ``3 N`` chunks are
    in flight; beyond that this process waits for the oldest (bounded memory). The other bag
    writes go through :meth:`write` and are kept in sequence with the jobs, so the output bag is
    written in exactly the order of the sequential path (``jobs=1``), whatever the workers'
    timing: same bytes."""

    def __init__(self, pipeline: "EstimatorPipeline", emit, write, jobs: int = 1, chunk: int = 48,
                 context: str = "forkserver"):
        from collections import deque

        self.pipeline, self.emit, self.raw_write, self.chunk_size = pipeline, emit, write, max(int(chunk), 1)
        self.core = EstimatorCore(pipeline.model, pipeline.est, pipeline.want_var, pipeline.topics)
        self.workers = int(jobs) if int(jobs) > 1 else 0
        self.pool = None
        if self.workers:
            import multiprocessing as mp
            import os
            for k in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
                os.environ.setdefault(k, "1")  # one core per process
            self.pool = mp.get_context(context).Pool(self.workers, _worker_init, (pipeline.core_spec(),))
        self.items: list = []  # (None, job, ts) or (topic, ts, data), in the sequential order
        self.n_jobs = 0
        self.queue: deque = deque()  # (items, AsyncResult | list of results)
        self.in_pool = 0
        self.local_chunks = self.pool_chunks = 0

    def submit(self, job: EstimatorJob, ts: int) -> None:
        self.items.append((None, job, ts))
        self.n_jobs += 1
        if self.n_jobs >= self.chunk_size:
            self._flush_chunk()

    def write(self, topic: str, ts: int, data) -> None:
        if self.items or self.queue:
            self.items.append((topic, ts, data))
        else:
            self.raw_write(topic, ts, data)

    def _flush_chunk(self) -> None:
        if not self.items:
            return
        items, self.items, self.n_jobs = self.items, [], 0
        jobs = [it[1] for it in items if it[0] is None]
        if not jobs:
            res: object = []
        elif self.pool is not None:
            res = self.pool.apply_async(_worker_run, (jobs,))
            self.in_pool += 1
            self.pool_chunks += 1
        else:
            res = self.core.run(jobs)
            self.local_chunks += 1
        self.queue.append((items, res))
        self._drain(block=False)
        while self.in_pool > 3 * self.workers:  # back-pressure: wait for the oldest chunk
            self._drain_one()

    def _drain(self, block: bool) -> None:
        """Emit the finished chunks at the head of the queue (all of them with ``block``)."""
        while self.queue:
            res = self.queue[0][1]
            if not (block or isinstance(res, list) or res.ready()):
                return
            self._drain_one()

    def _drain_one(self) -> None:
        """Emit the oldest chunk, waiting for its worker if needed."""
        items, res = self.queue.popleft()
        if not isinstance(res, list):
            res = res.get()
            self.in_pool -= 1
        results = iter(res)
        for it in items:
            if it[0] is None:
                out = self.pipeline.collect(it[1], next(results))
                if out is not None:
                    self.emit(out, it[2])
            else:
                self.raw_write(*it)

    def finish(self) -> None:
        """Solve what is left and emit everything, in order."""
        self._flush_chunk()
        self._drain(block=True)
        self.close()

    def close(self, terminate: bool = False) -> None:
        if self.pool is not None:
            if terminate:
                self.pool.terminate()
            else:
                self.pool.close()
            self.pool.join()
            self.pool = None

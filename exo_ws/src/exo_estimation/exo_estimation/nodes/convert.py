"""Message <-> array conversion for the exo_estimation nodes (shared module: add, do not rewrite).

Quaternions are x, y, z, w in arrays as in geometry_msgs; wrenches [force; torque].
"""
from __future__ import annotations

import math

import numpy as np
from builtin_interfaces.msg import Time
from geometry_msgs.msg import Accel, Point, Pose, Twist, Vector3, WrenchStamped
from sensor_msgs.msg import Imu, JointState

from exo_msgs.msg import HumanState, ImuFrame, LinkWrench, LinkWrenches, SegmentKinematics


# ------------------------------------------------------------------ time (ingest helper)
def stamp_to_msg(t: float) -> Time:
    """Seconds -> builtin_interfaces/Time."""
    sec = math.floor(t)
    nsec = int(round((t - sec) * 1e9))
    if nsec >= 1_000_000_000:
        sec, nsec = sec + 1, nsec - 1_000_000_000
    return Time(sec=int(sec), nanosec=nsec)


def stamp_from_msg(stamp: Time) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def _v3(v) -> Vector3:
    return Vector3(x=float(v[0]), y=float(v[1]), z=float(v[2]))


def _a3(v) -> np.ndarray:
    return np.array([v.x, v.y, v.z])


def _a4(q) -> np.ndarray:
    return np.array([q.x, q.y, q.z, q.w])


# ------------------------------------------------------------------ ImuFrame (ingest helper)
def imu_frame_to_msg(data, t: float) -> ImuFrame:
    """`ingest.imu_from_mvn.ImuFrameData` -> exo_msgs/ImuFrame (stamp t seconds)."""
    msg = ImuFrame()
    msg.header.stamp = stamp_to_msg(t)
    msg.header.frame_id = "world"
    msg.sample_counter = int(data.sample_counter) & 0xFFFFFFFF
    msg.sensor_names = list(data.sensor_names)
    msg.link_names = list(data.link_names)
    imus = []
    for k, name in enumerate(data.sensor_names):
        m = Imu()
        m.header.stamp = msg.header.stamp
        m.header.frame_id = name
        q = data.orientation_xyzw[k]
        m.orientation.x, m.orientation.y, m.orientation.z, m.orientation.w = (float(x) for x in q)
        m.angular_velocity = _v3(data.angular_velocity[k])
        m.linear_acceleration = _v3(data.proper_acceleration[k])
        imus.append(m)
    msg.imus = imus
    return msg


def imu_frame_from_msg(msg: ImuFrame):
    """exo_msgs/ImuFrame -> (t seconds, ImuFrameData)."""
    from exo_estimation.ingest.imu_from_mvn import ImuFrameData

    q = np.array([_a4(m.orientation) for m in msg.imus]).reshape(-1, 4)
    w = np.array([_a3(m.angular_velocity) for m in msg.imus]).reshape(-1, 3)
    a = np.array([_a3(m.linear_acceleration) for m in msg.imus]).reshape(-1, 3)
    return stamp_from_msg(msg.header.stamp), ImuFrameData(msg.sample_counter, tuple(msg.sensor_names),
                                                          tuple(msg.link_names), q, w, a)


# ------------------------------------------------------------------ SegmentKinematics (ingest helper)
def segment_kinematics_to_msg(frame, t: float) -> SegmentKinematics:
    """`ingest.mvn_frame.MvnFrame` -> exo_msgs/SegmentKinematics (world frame; empty arrays if absent)."""
    msg = SegmentKinematics()
    msg.header.stamp = stamp_to_msg(t)
    msg.header.frame_id = "world"
    msg.sample_counter = int(frame.sample_counter) & 0xFFFFFFFF
    msg.segment_names = list(frame.segment_names)
    S = len(frame.segment_ids)
    poses = []
    for k in range(S):
        p = Pose()
        p.position = Point(x=float(frame.position[k, 0]), y=float(frame.position[k, 1]), z=float(frame.position[k, 2]))
        q = frame.orientation_xyzw[k]
        p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = (float(x) for x in q)
        poses.append(p)
    msg.poses = poses
    if frame.velocity is not None and frame.angular_velocity is not None:
        msg.twists = [Twist(linear=_v3(frame.velocity[k]), angular=_v3(frame.angular_velocity[k])) for k in range(S)]
    if frame.acceleration is not None and frame.angular_acceleration is not None:
        msg.accelerations = [Accel(linear=_v3(frame.acceleration[k]), angular=_v3(frame.angular_acceleration[k]))
                             for k in range(S)]
    c = frame.com_position if frame.com_position is not None else (math.nan,) * 3
    msg.center_of_mass = Point(x=float(c[0]), y=float(c[1]), z=float(c[2]))
    return msg


def segment_kinematics_from_msg(msg: SegmentKinematics) -> dict:
    """exo_msgs/SegmentKinematics -> dict of arrays: t, sample_counter, names, position (S,3),
    orientation_xyzw (S,4), velocity / angular_velocity / acceleration / angular_acceleration
    (S,3) or None, com (3,)."""
    S = len(msg.poses)
    out = {
        "t": stamp_from_msg(msg.header.stamp), "sample_counter": msg.sample_counter,
        "names": tuple(msg.segment_names),
        "position": np.array([_a3(p.position) for p in msg.poses]).reshape(S, 3),
        "orientation_xyzw": np.array([_a4(p.orientation) for p in msg.poses]).reshape(S, 4),
        "velocity": None, "angular_velocity": None, "acceleration": None, "angular_acceleration": None,
        "com": _a3(msg.center_of_mass),
    }
    if len(msg.twists) == S and S:
        out["velocity"] = np.array([_a3(t.linear) for t in msg.twists])
        out["angular_velocity"] = np.array([_a3(t.angular) for t in msg.twists])
    if len(msg.accelerations) == S and S:
        out["acceleration"] = np.array([_a3(t.linear) for t in msg.accelerations])
        out["angular_acceleration"] = np.array([_a3(t.angular) for t in msg.accelerations])
    return out


# ------------------------------------------------------------------ HumanState (ingest helper)
def human_state_to_msg(state, joint_names, base_link: str, t: float) -> HumanState:
    """`kinematics.state_tracker.HumanStateData` -> exo_msgs/HumanState."""
    msg = HumanState()
    msg.header.stamp = stamp_to_msg(t)
    msg.header.frame_id = "world"
    msg.base_link = base_link
    p, q = state.base_position, state.base_orientation_xyzw
    msg.base_pose.position = Point(x=float(p[0]), y=float(p[1]), z=float(p[2]))
    msg.base_pose.orientation.x, msg.base_pose.orientation.y, msg.base_pose.orientation.z, msg.base_pose.orientation.w = (
        float(x) for x in q)
    msg.base_twist = Twist(linear=_v3(state.base_twist[:3]), angular=_v3(state.base_twist[3:]))
    msg.base_acceleration = Accel(linear=_v3(state.base_acceleration[:3]), angular=_v3(state.base_acceleration[3:]))
    msg.joint_names = list(joint_names)
    msg.position = [float(x) for x in state.position]
    msg.velocity = [float(x) for x in state.velocity]
    msg.acceleration = [float(x) for x in state.acceleration]
    msg.filter_delay = float(state.filter_delay)
    return msg


def human_state_from_msg(msg: HumanState) -> dict:
    """exo_msgs/HumanState -> dict: t, base_link, joint_names, base_position, base_orientation_xyzw,
    base_twist (6,), base_acceleration (6,), position, velocity, acceleration (n,), filter_delay."""
    bp = msg.base_pose
    return {
        "t": stamp_from_msg(msg.header.stamp), "base_link": msg.base_link, "joint_names": tuple(msg.joint_names),
        "base_position": _a3(bp.position), "base_orientation_xyzw": _a4(bp.orientation),
        "base_twist": np.r_[_a3(msg.base_twist.linear), _a3(msg.base_twist.angular)],
        "base_acceleration": np.r_[_a3(msg.base_acceleration.linear), _a3(msg.base_acceleration.angular)],
        "position": np.array(msg.position), "velocity": np.array(msg.velocity),
        "acceleration": np.array(msg.acceleration), "filter_delay": msg.filter_delay,
    }


def joint_state_to_msg(joint_names, position, velocity, t: float) -> JointState:
    msg = JointState()
    msg.header.stamp = stamp_to_msg(t)
    msg.name = list(joint_names)
    msg.position = [float(x) for x in position]
    msg.velocity = [float(x) for x in velocity]
    return msg


# ------------------------------------------------------------------ wrenches (ingest helper)
def link_wrench_to_msg(link: str, wrench, frame: str = "link") -> LinkWrench:
    m = LinkWrench()
    m.link_name = link
    m.frame = frame
    m.wrench.force = _v3(wrench[:3])
    m.wrench.torque = _v3(wrench[3:6])
    return m


def link_wrenches_to_msg(wrenches: dict, source: str, t: float, frame: str = "link") -> LinkWrenches:
    """{link name: (6,) [f; tau]} -> exo_msgs/LinkWrenches."""
    msg = LinkWrenches()
    msg.header.stamp = stamp_to_msg(t)
    msg.source = source
    msg.wrenches = [link_wrench_to_msg(name, w, frame) for name, w in wrenches.items()]
    return msg


def link_wrenches_from_msg(msg: LinkWrenches) -> dict:
    """exo_msgs/LinkWrenches -> {link name: (6,) [f; tau]}."""
    return {w.link_name: np.r_[_a3(w.wrench.force), _a3(w.wrench.torque)] for w in msg.wrenches}


def wrench_stamped_to_msg(wrench, frame_id: str, t: float) -> WrenchStamped:
    m = WrenchStamped()
    m.header.stamp = stamp_to_msg(t)
    m.header.frame_id = frame_id
    m.wrench.force = _v3(wrench[:3])
    m.wrench.torque = _v3(wrench[3:6])
    return m


# ------------------------------------------------------------------ torque estimator (estimation helper)
def link_wrench_arrays_from_msg(msg: LinkWrenches) -> tuple[tuple[str, ...], np.ndarray, tuple[str, ...]]:
    """exo_msgs/LinkWrenches -> (link names, wrenches (k,6) [f; tau], frames ("link"/"world"))."""
    names = tuple(w.link_name for w in msg.wrenches)
    W = np.array([np.r_[_a3(w.wrench.force), _a3(w.wrench.torque)] for w in msg.wrenches]).reshape(-1, 6)
    frames = tuple(w.frame or "link" for w in msg.wrenches)
    return names, W, frames


def contact_fields(names: tuple, W: np.ndarray, frames: tuple) -> dict:
    """The EstimatorFrame fields of the shoes' link wrenches (names, (k,6) [f; tau], frames)."""
    from exo_estimation.errors import MeasurementError
    if len(set(frames)) > 1:
        raise MeasurementError("shoes.wrenches.frame", f"mixed frames {sorted(set(frames))}")
    return dict(contact_links=names, contact_wrenches=W,
                contact_wrench_frame="mixed" if frames and frames[0] == "world" else "link")


def exo_fields(exo_wrenches: list) -> dict:
    """The EstimatorFrame fields of exo_msgs/PaexoForces.wrenches (LinkWrench list)."""
    from exo_estimation.errors import MeasurementError
    names = tuple(w.link_name for w in exo_wrenches)
    W = np.array([np.r_[_a3(w.wrench.force), _a3(w.wrench.torque)] for w in exo_wrenches]).reshape(-1, 6)
    frames = {w.frame or "link" for w in exo_wrenches}
    if len(frames) > 1:
        raise MeasurementError("paexo.wrenches.frame", f"mixed frames {sorted(frames)}")
    return dict(exo_links=names, exo_wrenches=W, exo_force_frame=frames.pop())


def estimator_frame_from_msgs(state: HumanState, imu: ImuFrame | None, shoes: LinkWrenches | None,
                              exo_wrenches: list | None):
    """Synchronized messages -> `estimation.frame.EstimatorFrame` (a missing group: None).

    `exo_wrenches`: the `wrenches` of exo_msgs/PaexoForces (LinkWrench list, about the link origins).
    Link-wrench frames: "link" or "world" (world axes about the link origin = the case format's
    "mixed"); one frame per message is required (mixed lists raise MeasurementError).
    """
    from exo_estimation.errors import MeasurementError
    from exo_estimation.estimation.frame import EstimatorFrame

    s = human_state_from_msg(state)
    kw = {}
    if imu is not None:
        kw["imu_links"] = tuple(imu.link_names) if len(imu.link_names) == len(imu.imus) else tuple(imu.sensor_names)
        kw["imu_acc"] = np.array([_a3(m.linear_acceleration) for m in imu.imus]).reshape(-1, 3)
        if len(kw["imu_links"]) != len(kw["imu_acc"]):
            raise MeasurementError("imu_frame.link_names", f"{len(kw['imu_links'])} names for {len(kw['imu_acc'])} IMUs")
    if shoes is not None:
        kw.update(contact_fields(*link_wrench_arrays_from_msg(shoes)))
    if exo_wrenches:
        kw.update(exo_fields(exo_wrenches))
    return EstimatorFrame(base_pos=s["base_position"], base_quat_xyzw=s["base_orientation_xyzw"],
                          base_twist=s["base_twist"], base_acc=s["base_acceleration"], s=s["position"],
                          ds=s["velocity"], dds=s["acceleration"], joint_names=s["joint_names"], t=s["t"], **kw)


def joint_torques_to_msg(est, t: float):
    """`estimation.estimator.TorqueEstimate` -> exo_msgs/JointTorques."""
    from exo_msgs.msg import JointTorques

    msg = JointTorques()
    msg.header.stamp = stamp_to_msg(t)
    msg.joint_names = list(est.joint_names)
    msg.torque = [float(x) for x in est.tau]
    msg.variance = [float(x) for x in (est.tau_var if est.tau_var is not None else np.zeros(len(est.tau)))]
    msg.body_area = list(est.body_area)
    msg.mode, msg.session = est.mode, est.session
    return msg


def joint_torque_state_to_msg(est, position, velocity, t: float) -> JointState:
    """TorqueEstimate -> sensor_msgs/JointState (effort = torque, N m; position/velocity echoed)."""
    msg = joint_state_to_msg(est.joint_names, position, velocity, t)
    msg.effort = [float(x) for x in est.tau]
    return msg


def effort_to_msg(est, t: float):
    """TorqueEstimate -> exo_msgs/EffortSummary (eq. 18-19 norms, eq. 17 relative errors)."""
    from exo_msgs.msg import EffortSummary

    msg = EffortSummary()
    msg.header.stamp = stamp_to_msg(t)
    msg.whole_body = float(est.effort_whole_body)
    msg.area_names = list(est.effort_area)
    msg.area_effort = [float(v) for v in est.effort_area.values()]
    msg.group_names = list(est.relative_error)
    msg.relative_error = [float(v) for v in est.relative_error.values()]
    return msg


def estimate_to_msgs(model, est, state: HumanState) -> tuple:
    """The torque_estimator's four outputs of one estimate, stamped like the human state it came
    from: (JointTorques, JointState of the torques with the state's joint positions/velocities in
    the model's order, LinkWrenches "estimate", EffortSummary)."""
    t = stamp_from_msg(state.header.stamp)
    tau = joint_torques_to_msg(est, t)
    s = human_state_from_msg(state)
    n = model.n_joints
    idx = model.joint_indices(s["joint_names"]) if s["joint_names"] else np.arange(n)
    pos, vel = np.zeros(n), np.zeros(n)
    pos[idx], vel[idx] = s["position"], s["velocity"]
    js = joint_torque_state_to_msg(est, pos, vel, t)
    w = link_wrenches_to_msg(dict(zip(est.ext_wrench_links, est.ext_wrenches)), "estimate", t)
    eff = effort_to_msg(est, t)
    for m in (tau, js, w, eff):
        m.header.stamp = state.header.stamp
    return tau, js, w, eff


# ------------------------------------------------------------------ fast CDR decoding (ingest helper)
# rclpy's Python message conversion costs ~1.7 ms for a SegmentKinematics and ~0.6 ms for an
# ImuFrame; human_state subscribes with `raw=True` and decodes the serialized bytes directly.
# Layout: XCDR1 (OMG CDR) little endian, 4-byte encapsulation header 00 01 00 00, primitives
# aligned to their size relative to the byte after that header. Any other encapsulation falls
# back on rclpy's deserializer. Checked against rclpy in test_ingest_convert.py.
class _Cdr:
    def __init__(self, raw: bytes):
        self.b = memoryview(raw)
        self.p = 4

    def align(self, n: int) -> None:
        r = (self.p - 4) % n
        if r:
            self.p += n - r

    def u32(self) -> int:
        self.align(4)
        v = int.from_bytes(self.b[self.p:self.p + 4], "little")
        self.p += 4
        return v

    def i32(self) -> int:
        v = self.u32()
        return v - (1 << 32) if v >= 1 << 31 else v

    def string(self) -> str:
        n = self.u32()
        s = bytes(self.b[self.p:self.p + n - 1]).decode("utf-8") if n else ""
        self.p += n
        return s

    def strings(self) -> list:
        return [self.string() for _ in range(self.u32())]

    def doubles(self, n: int) -> np.ndarray:
        self.align(8)
        v = np.frombuffer(self.b, dtype="<f8", count=n, offset=self.p)
        self.p += 8 * n
        return v

    def stamp(self) -> float:
        sec = self.i32()
        return sec + self.u32() * 1e-9


def _is_cdr_le(raw: bytes) -> bool:
    return len(raw) >= 4 and raw[0] == 0 and raw[1] == 1


def segment_kinematics_from_cdr(raw: bytes) -> dict:
    """Serialized exo_msgs/SegmentKinematics -> the dict of `segment_kinematics_from_msg`."""
    if not _is_cdr_le(raw):
        from rclpy.serialization import deserialize_message
        return segment_kinematics_from_msg(deserialize_message(raw, SegmentKinematics))
    c = _Cdr(raw)
    t = c.stamp()
    c.string()  # frame_id
    counter = c.u32()
    names = tuple(c.strings())
    n = c.u32()
    poses = c.doubles(7 * n).reshape(n, 7) if n else np.zeros((0, 7))
    nt = c.u32()
    tw = c.doubles(6 * nt).reshape(nt, 6) if nt else None
    na = c.u32()
    ac = c.doubles(6 * na).reshape(na, 6) if na else None
    com = c.doubles(3).copy()
    ok_t = tw is not None and nt == n and n > 0
    ok_a = ac is not None and na == n and n > 0
    return {"t": t, "sample_counter": counter, "names": names, "position": poses[:, :3].copy(),
            "orientation_xyzw": poses[:, 3:7].copy(),
            "velocity": tw[:, :3].copy() if ok_t else None, "angular_velocity": tw[:, 3:].copy() if ok_t else None,
            "acceleration": ac[:, :3].copy() if ok_a else None,
            "angular_acceleration": ac[:, 3:].copy() if ok_a else None, "com": com}


def imu_frame_from_cdr(raw: bytes):
    """Serialized exo_msgs/ImuFrame -> (t seconds, ImuFrameData), as `imu_frame_from_msg`."""
    from exo_estimation.ingest.imu_from_mvn import ImuFrameData

    if not _is_cdr_le(raw):
        from rclpy.serialization import deserialize_message
        return imu_frame_from_msg(deserialize_message(raw, ImuFrame))
    c = _Cdr(raw)
    t = c.stamp()
    c.string()
    counter = c.u32()
    sensors, links = tuple(c.strings()), tuple(c.strings())
    n = c.u32()
    q, w, a = np.empty((n, 4)), np.empty((n, 3)), np.empty((n, 3))
    for k in range(n):
        c.stamp()
        c.string()
        v = c.doubles(4 + 9 + 3 + 9 + 3 + 9)
        q[k], w[k], a[k] = v[0:4], v[13:16], v[25:28]
    return t, ImuFrameData(counter, sensors, links, q, w, a)


_STRING_BLOCKS: dict = {}


class _CdrWriter:
    """XCDR1 little-endian writer (the inverse of `_Cdr`), for `Publisher.publish(bytes)`."""

    def __init__(self):
        self.b = bytearray(b"\x00\x01\x00\x00")

    def align(self, n: int) -> None:
        r = (len(self.b) - 4) % n
        if r:
            self.b += bytes(n - r)

    def u32(self, v: int) -> None:
        self.align(4)
        self.b += int(v & 0xFFFFFFFF).to_bytes(4, "little")

    def string(self, s: str) -> None:
        raw = s.encode("utf-8") + b"\x00"
        self.u32(len(raw))
        self.b += raw

    def strings(self, items) -> None:
        """A string[]; the encoded block of a name list is cached (it only needs 4-byte alignment,
        so its bytes do not depend on where it starts: the joint / link / area lists repeat every
        frame)."""
        key = tuple(items)
        block = _STRING_BLOCKS.get(key)
        if block is None:
            b = bytearray(int(len(key)).to_bytes(4, "little"))
            for s in key:
                raw = s.encode("utf-8") + b"\x00"
                b += bytes((-len(b)) % 4) + len(raw).to_bytes(4, "little") + raw
            block = bytes(b)
            if len(_STRING_BLOCKS) > 256:
                _STRING_BLOCKS.clear()
            _STRING_BLOCKS[key] = block
        self.align(4)
        self.b += block

    def header(self, sec: int, nsec: int, frame_id: str = "") -> None:
        """A std_msgs/Header from an integer stamp."""
        self.u32(sec)
        self.u32(nsec)
        self.string(frame_id)

    def doubles(self, v) -> None:
        self.align(8)
        self.b += np.ascontiguousarray(v, dtype="<f8").tobytes()

    def stamp(self, t: float) -> None:
        st = stamp_to_msg(t)
        self.u32(st.sec)
        self.u32(st.nanosec)


def segment_kinematics_to_cdr(frame, t: float) -> bytes:
    """Serialized exo_msgs/SegmentKinematics of an MvnFrame (same content as `segment_kinematics_to_msg`)."""
    w = _CdrWriter()
    w.stamp(t)
    w.string("world")
    w.u32(int(frame.sample_counter))
    w.strings(frame.segment_names)
    S = len(frame.segment_ids)
    w.u32(S)
    w.doubles(np.hstack([frame.position, frame.orientation_xyzw]))
    if frame.velocity is not None and frame.angular_velocity is not None:
        w.u32(S)
        w.doubles(np.hstack([frame.velocity, frame.angular_velocity]))
    else:
        w.u32(0)
    if frame.acceleration is not None and frame.angular_acceleration is not None:
        w.u32(S)
        w.doubles(np.hstack([frame.acceleration, frame.angular_acceleration]))
    else:
        w.u32(0)
    w.doubles(frame.com_position if frame.com_position is not None else np.full(3, np.nan))
    return bytes(w.b)


def imu_frame_to_cdr(data, t: float) -> bytes:
    """Serialized exo_msgs/ImuFrame of an ImuFrameData (same content as `imu_frame_to_msg`; covariances 0)."""
    w = _CdrWriter()
    w.stamp(t)
    w.string("world")
    w.u32(int(data.sample_counter))
    w.strings(data.sensor_names)
    w.strings(data.link_names)
    w.u32(len(data.sensor_names))
    zeros9 = np.zeros(9)
    for k, name in enumerate(data.sensor_names):
        w.stamp(t)
        w.string(name)
        w.doubles(np.concatenate([data.orientation_xyzw[k], zeros9, data.angular_velocity[k], zeros9,
                                  data.proper_acceleration[k], zeros9]))
    return bytes(w.b)


def link_wrenches_to_cdr(wrenches: dict, source: str, t: float, frames: dict | None = None,
                         points: dict | None = None, default_frame: str = "link") -> bytes:
    """Serialized exo_msgs/LinkWrenches: {name: (6,)} (name = link, or any key with `frames[key]`
    giving (link_name, frame)); application points (3,) per key, covariances 0."""
    w = _CdrWriter()
    w.stamp(t)
    w.string("")
    w.string(source)
    w.u32(len(wrenches))
    zeros36 = np.zeros(36)
    for key, wr in wrenches.items():
        link, frame = (frames or {}).get(key, (key, default_frame))
        w.string(link)
        w.string(frame)
        p = (points or {}).get(key, np.zeros(3))
        w.doubles(np.concatenate([p, np.asarray(wr, dtype=float)[:6], zeros36]))
    return bytes(w.b)


def wrench_stamped_to_cdr(wrench, frame_id: str, t: float) -> bytes:
    """Serialized geometry_msgs/WrenchStamped."""
    w = _CdrWriter()
    w.stamp(t)
    w.string(frame_id)
    w.doubles(np.asarray(wrench, dtype=float)[:6])
    return bytes(w.b)


def _double_seq(w: _CdrWriter, values) -> None:
    v = np.asarray(values, dtype=float)
    w.u32(len(v))
    if len(v):
        w.doubles(v)


def human_state_to_cdr(state, joint_names, base_link: str, t: float) -> bytes:
    """Serialized exo_msgs/HumanState (same content as `human_state_to_msg`)."""
    w = _CdrWriter()
    w.stamp(t)
    w.string("world")
    w.string(base_link)
    w.doubles(np.concatenate([state.base_position, state.base_orientation_xyzw, state.base_twist,
                              state.base_acceleration]))
    w.strings(joint_names)
    _double_seq(w, state.position)
    _double_seq(w, state.velocity)
    _double_seq(w, state.acceleration)
    w.doubles([state.filter_delay])
    return bytes(w.b)


def joint_state_to_cdr(joint_names, position, velocity, t: float) -> bytes:
    """Serialized sensor_msgs/JointState (position, velocity; effort empty)."""
    w = _CdrWriter()
    w.stamp(t)
    w.string("")
    w.strings(joint_names)
    _double_seq(w, position)
    _double_seq(w, velocity)
    w.u32(0)
    return bytes(w.b)


def joint_torques_to_cdr(est, sec: int, nsec: int) -> bytes:
    """Serialized exo_msgs/JointTorques of `joint_torques_to_msg(est)` stamped (sec, nsec)."""
    w = _CdrWriter()
    w.header(sec, nsec)
    w.strings(est.joint_names)
    _double_seq(w, est.tau)
    _double_seq(w, est.tau_var if est.tau_var is not None else np.zeros(len(est.tau)))
    w.strings(est.body_area)
    w.string(est.mode)
    w.string(est.session)
    return bytes(w.b)


def joint_torque_state_to_cdr(est, position, velocity, sec: int, nsec: int) -> bytes:
    """Serialized sensor_msgs/JointState of `joint_torque_state_to_msg` (effort = tau)."""
    w = _CdrWriter()
    w.header(sec, nsec)
    w.strings(est.joint_names)
    _double_seq(w, position)
    _double_seq(w, velocity)
    _double_seq(w, est.tau)
    return bytes(w.b)


def effort_to_cdr(est, sec: int, nsec: int) -> bytes:
    """Serialized exo_msgs/EffortSummary of `effort_to_msg`."""
    w = _CdrWriter()
    w.header(sec, nsec)
    w.doubles([float(est.effort_whole_body)])
    w.strings(est.effort_area)
    _double_seq(w, [float(v) for v in est.effort_area.values()])
    w.strings(est.relative_error)
    _double_seq(w, [float(v) for v in est.relative_error.values()])
    return bytes(w.b)


def case_frame_to_msgs(hm, case: dict, f: int, sec: float):
    """Frame f of an estimator case (estimator-case-format.md) -> (HumanState, ImuFrame, shoe
    LinkWrenches, PaexoForces) stamped `sec`; PAEXO forces as wrenches in world axes about the link
    origins ([F; (R p) x F]). For tests, replays and the simulation."""
    import pinocchio as pin
    from exo_msgs.msg import HumanState, ImuFrame, LinkWrenches, PaexoForces
    from sensor_msgs.msg import Imu

    stamp = stamp_to_msg(sec)
    st = HumanState()
    st.header.stamp = stamp
    st.base_link = "Pelvis"
    p, q = case["base_pos"][f], case["base_quat_xyzw"][f]
    st.base_pose.position.x, st.base_pose.position.y, st.base_pose.position.z = (float(x) for x in p)
    o = st.base_pose.orientation
    o.x, o.y, o.z, o.w = (float(x) for x in q)
    tw, ac = case["base_twist"][f], case["base_acc"][f]
    (st.base_twist.linear.x, st.base_twist.linear.y, st.base_twist.linear.z,
     st.base_twist.angular.x, st.base_twist.angular.y, st.base_twist.angular.z) = (float(x) for x in tw)
    (st.base_acceleration.linear.x, st.base_acceleration.linear.y, st.base_acceleration.linear.z,
     st.base_acceleration.angular.x, st.base_acceleration.angular.y, st.base_acceleration.angular.z) = (float(x) for x in ac)
    st.joint_names = list(case["joint_names"])
    st.position = [float(x) for x in case["s"][f]]
    st.velocity = [float(x) for x in case["ds"][f]]
    st.acceleration = [float(x) for x in case["dds"][f]]
    imu = ImuFrame()
    imu.header.stamp = stamp
    imu.sensor_names = list(case["imu_names"])
    imu.link_names = list(case["imu_links"])
    msgs = []
    for k in range(len(imu.link_names)):
        m = Imu()
        m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z = (float(x) for x in case["imu_acc"][f, k])
        m.orientation.w = 1.0
        msgs.append(m)
    imu.imus = msgs
    shoes = link_wrenches_to_msg(dict(zip(case["contact_links"], case["contact_wrenches"][f])), "shoes", sec)
    # PAEXO wrenches in world axes about the link origins: [F; (R p) x F]
    m, d = hm.model, hm.create_data()
    pin.framesForwardKinematics(m, d, hm.configuration(p, q, case["s"][f], case["joint_names"]))
    exo = {}
    for link, pt, F in zip(case.get("exo_links", ()), case.get("exo_points", ()),
                           case["exo_forces"][f] if "exo_forces" in case else ()):
        R = d.oMf[hm.link_frame_id(link)].rotation
        exo[link] = np.r_[F, np.cross(R @ pt, F)]
    px = PaexoForces()
    px.header.stamp = stamp
    if "exo_links" in case and len(case["exo_links"]):
        px.wrenches = link_wrenches_to_msg(exo, "paexo", sec, frame="world").wrenches
    return st, imu, shoes, px

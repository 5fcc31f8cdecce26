"""The one message path: exo graph messages <-> the cores' arrays, for nodes, bags and tests.

The hot messages (ImuFrame, SegmentKinematics, LinkWrenches) carry their values as flat
`float64[]` arrays with the names once, so the middleware's own (de)serialization is fast
(benchmarks/bench_codec.py; on this machine an ImuFrame of 17 IMUs deserializes in ~0.1 ms with
rclpy against ~4.6 ms for the former 17 nested sensor_msgs/Imu, and ~1 ms for the hand-written
CDR decoder this module used to hold). Nothing here reads or writes bytes.

Builders (`*_to_msg`) take a message kit: `RCLPY` (default: rclpy message classes, what the
nodes publish) or `rosbags_kit(typestore)` (rosbags message classes, what the bag tools
serialize with `typestore.serialize_cdr`: exact length and zeroed padding, so the bytes are
deterministic; rclpy's `serialize_message` leaves padding bytes uninitialized and adds up to
12 trailing bytes of its size estimate, which rosbags refuses). Both kinds of class take the
same field names, so one builder serves both. Readers (`*_from_msg`) take any object with the
message's attributes: an rclpy message, or a rosbags message decoded from a bag. A bag recorded
with the former nested definitions (ImuFrame.imus, SegmentKinematics.poses/twists/accelerations,
LinkWrenches.wrenches of LinkWrench) decodes with its own definitions and reads through the
same functions (`_legacy_*` below): old recordings stay usable.

Conventions: quaternions x, y, z, w; wrenches [force; torque] about the link origin; SI units.
"""
from __future__ import annotations

import math
from array import array

import numpy as np

_NAN3 = (math.nan, math.nan, math.nan)


# ------------------------------------------------------------------ message kits
class MessageKit:
    """Message classes by type name (`pkg/msg/Name`) and the form of float64[] values."""

    def __init__(self, classes, float_array):
        self._classes, self.float_array, self._cache = classes, float_array, {}

    def T(self, name: str):
        cls = self._cache.get(name)
        if cls is None:
            cls = self._cache[name] = self._classes(name)
        return cls

    def stamp(self, t: float):
        sec, nsec = stamp_parts(t)
        return self.T("builtin_interfaces/msg/Time")(sec=sec, nanosec=nsec)

    def header(self, t: float, frame_id: str = ""):
        return self.T("std_msgs/msg/Header")(stamp=self.stamp(t), frame_id=frame_id)

    def vec(self, name: str, v):
        return self.T(name)(x=float(v[0]), y=float(v[1]), z=float(v[2]))


def stamp_parts(t: float) -> tuple[int, int]:
    """Seconds -> the (sec, nanosec) of builtin_interfaces/Time (nanoseconds rounded)."""
    sec = math.floor(t)
    nsec = int(round((t - sec) * 1e9))
    if nsec >= 1_000_000_000:
        sec, nsec = sec + 1, nsec - 1_000_000_000
    return int(sec), nsec


def _rclpy_class(name: str):
    import importlib

    pkg, kind, cls = name.split("/")
    return getattr(importlib.import_module(f"{pkg}.{kind}"), cls)


def f64(values) -> array:
    """An rclpy `float64[]` field value from any array-like (no per-element checks or copies
    beyond one contiguous buffer)."""
    out = array("d")
    out.frombytes(np.ascontiguousarray(values, dtype=np.float64).tobytes())
    return out


def _np64(values) -> np.ndarray:
    return np.ascontiguousarray(values, dtype=np.float64).ravel()


#: rclpy message classes (the nodes)
RCLPY = MessageKit(_rclpy_class, f64)


def rosbags_kit(typestore) -> MessageKit:
    """rosbags message classes of `typestore` (serialize with `typestore.serialize_cdr`)."""
    return MessageKit(lambda name: typestore.types[name], _np64)


# ------------------------------------------------------------------ scalars and arrays
def stamp_to_msg(t: float, kit: MessageKit = RCLPY):
    """Seconds -> builtin_interfaces/Time."""
    return kit.stamp(t)


def stamp_from_msg(stamp) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def arr(field, width: int | None = None) -> np.ndarray:
    """A float64[] field (array.array, numpy array or list) as a numpy array, `(n, width)` when
    `width` is given (an empty field gives shape (0, width))."""
    a = np.frombuffer(field, dtype=np.float64) if isinstance(field, array) else np.asarray(field, dtype=np.float64)
    return a.reshape(-1, width) if width else a


def _a3(v) -> np.ndarray:
    return np.array([v.x, v.y, v.z], dtype=float)


def _a4(q) -> np.ndarray:
    return np.array([q.x, q.y, q.z, q.w], dtype=float)


def _check(name: str, a: np.ndarray, n: int) -> np.ndarray:
    if len(a) != n:
        from exo_estimation.errors import MeasurementError
        raise MeasurementError(name, f"{len(a)} entries for {n} names")
    return a


# ------------------------------------------------------------------ ImuFrame
def imu_frame_to_msg(data, t: float, kit: MessageKit = RCLPY):
    """`ingest.imu_from_mvn.ImuFrameData` -> exo_msgs/ImuFrame (stamp t seconds)."""
    F = kit.float_array
    return kit.T("exo_msgs/msg/ImuFrame")(
        header=kit.header(t, "world"), sample_counter=int(data.sample_counter) & 0xFFFFFFFF,
        sensor_names=list(data.sensor_names), link_names=list(data.link_names),
        orientation=F(data.orientation_xyzw), angular_velocity=F(data.angular_velocity),
        linear_acceleration=F(data.proper_acceleration))


def imu_frame_from_msg(msg):
    """exo_msgs/ImuFrame -> (t seconds, ImuFrameData); MeasurementError on inconsistent lengths."""
    from exo_estimation.ingest.imu_from_mvn import ImuFrameData

    if hasattr(msg, "imus"):
        q, w, a = _legacy_imu_arrays(msg)
    else:
        n = len(msg.sensor_names)
        q = _check("imu_frame.orientation", arr(msg.orientation, 4), n)
        w = _check("imu_frame.angular_velocity", arr(msg.angular_velocity, 3), n)
        a = _check("imu_frame.linear_acceleration", arr(msg.linear_acceleration, 3), n)
    return stamp_from_msg(msg.header.stamp), ImuFrameData(int(msg.sample_counter), tuple(msg.sensor_names),
                                                          tuple(msg.link_names), q, w, a)


def imu_links_and_accelerations(msg) -> tuple[tuple[str, ...], np.ndarray]:
    """The estimator's view of an ImuFrame: (carrying links, proper accelerations (N, 3))."""
    if hasattr(msg, "imus"):
        acc = _legacy_imu_arrays(msg)[2]
    else:
        acc = arr(msg.linear_acceleration, 3)
    links = tuple(msg.link_names) if len(msg.link_names) == len(acc) else tuple(msg.sensor_names)
    return links, _check("imu_frame.link_names", acc, len(links))


def _legacy_imu_arrays(msg):
    """ImuFrame of the former definition (17 nested sensor_msgs/Imu)."""
    imus = msg.imus
    q = np.array([_a4(m.orientation) for m in imus]).reshape(-1, 4)
    w = np.array([_a3(m.angular_velocity) for m in imus]).reshape(-1, 3)
    a = np.array([_a3(m.linear_acceleration) for m in imus]).reshape(-1, 3)
    return q, w, a


# ------------------------------------------------------------------ SegmentKinematics
def segment_kinematics_to_msg(frame, t: float, kit: MessageKit = RCLPY):
    """`ingest.mvn_frame.MvnFrame` (or any object with its array attributes) ->
    exo_msgs/SegmentKinematics (world frame; absent rates as empty arrays)."""
    F, empty = kit.float_array, ()
    vel = frame.velocity is not None and frame.angular_velocity is not None
    acc = frame.acceleration is not None and frame.angular_acceleration is not None
    c = frame.com_position if getattr(frame, "com_position", None) is not None else _NAN3
    return kit.T("exo_msgs/msg/SegmentKinematics")(
        header=kit.header(t, "world"), sample_counter=int(frame.sample_counter) & 0xFFFFFFFF,
        segment_names=list(frame.segment_names), position=F(frame.position), orientation=F(frame.orientation_xyzw),
        linear_velocity=F(frame.velocity if vel else empty), angular_velocity=F(frame.angular_velocity if vel else empty),
        linear_acceleration=F(frame.acceleration if acc else empty),
        angular_acceleration=F(frame.angular_acceleration if acc else empty),
        center_of_mass=kit.vec("geometry_msgs/msg/Point", c))


def segment_kinematics_from_msg(msg) -> dict:
    """exo_msgs/SegmentKinematics -> dict of arrays: t, sample_counter, names, position (S,3),
    orientation_xyzw (S,4), velocity / angular_velocity / acceleration / angular_acceleration
    (S,3) or None, com (3,). MeasurementError on inconsistent lengths."""
    names = tuple(msg.segment_names)
    out = {"t": stamp_from_msg(msg.header.stamp), "sample_counter": int(msg.sample_counter), "names": names,
           "com": _a3(msg.center_of_mass)}
    if hasattr(msg, "poses"):
        out.update(_legacy_segment_arrays(msg))
        return out
    S = len(names)
    out["position"] = _check("segments.position", arr(msg.position, 3), S)
    out["orientation_xyzw"] = _check("segments.orientation", arr(msg.orientation, 4), S)
    for key, field in (("velocity", "linear_velocity"), ("angular_velocity", "angular_velocity"),
                       ("acceleration", "linear_acceleration"), ("angular_acceleration", "angular_acceleration")):
        a = arr(getattr(msg, field), 3)
        out[key] = _check(f"segments.{field}", a, S) if len(a) else None
    if out["velocity"] is None or out["angular_velocity"] is None:
        out["velocity"] = out["angular_velocity"] = None
    if out["acceleration"] is None or out["angular_acceleration"] is None:
        out["acceleration"] = out["angular_acceleration"] = None
    return out


def _legacy_segment_arrays(msg) -> dict:
    """SegmentKinematics of the former definition (nested Pose/Twist/Accel lists)."""
    S = len(msg.poses)
    out = {"position": np.array([_a3(p.position) for p in msg.poses]).reshape(S, 3),
           "orientation_xyzw": np.array([_a4(p.orientation) for p in msg.poses]).reshape(S, 4),
           "velocity": None, "angular_velocity": None, "acceleration": None, "angular_acceleration": None}
    if S and len(msg.twists) == S:
        out["velocity"] = np.array([_a3(t.linear) for t in msg.twists])
        out["angular_velocity"] = np.array([_a3(t.angular) for t in msg.twists])
    if S and len(msg.accelerations) == S:
        out["acceleration"] = np.array([_a3(t.linear) for t in msg.accelerations])
        out["angular_acceleration"] = np.array([_a3(t.angular) for t in msg.accelerations])
    return out


# ------------------------------------------------------------------ HumanState, JointState
def human_state_to_msg(state, joint_names, base_link: str, t: float, kit: MessageKit = RCLPY):
    """`kinematics.state_tracker.HumanStateData` -> exo_msgs/HumanState."""
    F = kit.float_array
    fixed = np.ascontiguousarray  # float64[N] fields: numpy arrays for rclpy and rosbags alike
    return kit.T("exo_msgs/msg/HumanState")(
        header=kit.header(t, "world"), base_link=base_link,
        base_position=fixed(state.base_position, dtype=np.float64),
        base_orientation=fixed(state.base_orientation_xyzw, dtype=np.float64),
        base_twist=fixed(state.base_twist, dtype=np.float64),
        base_acceleration=fixed(state.base_acceleration, dtype=np.float64),
        joint_names=list(joint_names), position=F(state.position), velocity=F(state.velocity),
        acceleration=F(state.acceleration), filter_delay=float(state.filter_delay))


def human_state_from_msg(msg) -> dict:
    """exo_msgs/HumanState -> dict: t, base_link, joint_names, base_position, base_orientation_xyzw,
    base_twist (6,), base_acceleration (6,), position, velocity, acceleration (n,), filter_delay."""
    out = {"t": stamp_from_msg(msg.header.stamp), "base_link": msg.base_link, "joint_names": tuple(msg.joint_names),
           "position": arr(msg.position), "velocity": arr(msg.velocity),
           "acceleration": arr(msg.acceleration), "filter_delay": float(msg.filter_delay)}
    if hasattr(msg, "base_pose"):  # the former definition (nested Pose / Twist / Accel)
        bp = msg.base_pose
        out.update(base_position=_a3(bp.position), base_orientation_xyzw=_a4(bp.orientation),
                   base_twist=np.r_[_a3(msg.base_twist.linear), _a3(msg.base_twist.angular)],
                   base_acceleration=np.r_[_a3(msg.base_acceleration.linear), _a3(msg.base_acceleration.angular)])
    else:
        out.update(base_position=np.array(msg.base_position, dtype=float),
                   base_orientation_xyzw=np.array(msg.base_orientation, dtype=float),
                   base_twist=np.array(msg.base_twist, dtype=float),
                   base_acceleration=np.array(msg.base_acceleration, dtype=float))
    return out


def base_pose_from_msg(msg) -> tuple[np.ndarray, np.ndarray]:
    """(base position (3,), base orientation x, y, z, w (4,)) of a HumanState (either definition)."""
    if hasattr(msg, "base_pose"):
        return _a3(msg.base_pose.position), _a4(msg.base_pose.orientation)
    return np.array(msg.base_position, dtype=float), np.array(msg.base_orientation, dtype=float)


def joint_state_to_msg(joint_names, position, velocity, t: float, effort=None, kit: MessageKit = RCLPY):
    """sensor_msgs/JointState (rad, rad/s; effort N m when given)."""
    F = kit.float_array
    return kit.T("sensor_msgs/msg/JointState")(header=kit.header(t), name=list(joint_names), position=F(position),
                                               velocity=F(velocity), effort=F(() if effort is None else effort))


# ------------------------------------------------------------------ wrenches
def link_wrenches_to_msg(wrenches, source: str, t: float, frame: str | list = "link",
                         covariances=None, application_points=None, kit: MessageKit = RCLPY):
    """{link name: (6,) [f; tau]} (or a (names, (K, 6)) pair) -> exo_msgs/LinkWrenches. `frame`:
    one frame for all, or one per wrench; `covariances` (K, 6, 6) and `application_points` (K, 3)
    optional."""
    if isinstance(wrenches, dict):
        names, W = list(wrenches), np.array([np.asarray(w, dtype=float)[:6] for w in wrenches.values()]).reshape(-1, 6)
    else:
        names, W = list(wrenches[0]), np.asarray(wrenches[1], dtype=float).reshape(-1, 6)
    F, K = kit.float_array, len(names)
    return kit.T("exo_msgs/msg/LinkWrenches")(
        header=kit.header(t), source=source, link_names=names,
        frames=[frame] * K if isinstance(frame, str) else list(frame), wrenches=F(W),
        application_points=F(() if application_points is None else np.asarray(application_points, float).reshape(K, 3)),
        covariances=F(() if covariances is None else np.asarray(covariances, float).reshape(K, 36)))


def link_wrench_arrays_from_msg(msg) -> tuple[tuple[str, ...], np.ndarray, tuple[str, ...]]:
    """exo_msgs/LinkWrenches -> (link names, wrenches (K, 6) [f; tau], frames ("link"/"world"/...)).
    Also a list of the former LinkWrench messages (PaexoForces.wrenches of older bags)."""
    if isinstance(msg, (list, tuple)) or _legacy_wrench_list(msg):
        ws = msg if isinstance(msg, (list, tuple)) else msg.wrenches
        W = np.array([np.r_[_a3(w.wrench.force), _a3(w.wrench.torque)] for w in ws]).reshape(-1, 6)
        return tuple(w.link_name for w in ws), W, tuple(w.frame or "link" for w in ws)
    names = tuple(msg.link_names)
    W = _check("wrenches.wrenches", arr(msg.wrenches, 6), len(names))
    frames = tuple(f or "link" for f in msg.frames) if len(msg.frames) == len(names) else ("link",) * len(names)
    return names, W, frames


def link_wrench_covariances_from_msg(msg) -> np.ndarray | None:
    """The (K, 6, 6) covariances of a LinkWrenches, or None when it carries none."""
    if isinstance(msg, (list, tuple)) or _legacy_wrench_list(msg):
        ws = msg if isinstance(msg, (list, tuple)) else msg.wrenches
        C = np.array([np.asarray(w.covariance, dtype=float).reshape(6, 6) for w in ws])
        return C if len(C) and np.any(C) else None
    C = arr(msg.covariances)
    return C.reshape(-1, 6, 6) if len(C) else None


def _legacy_wrench_list(msg) -> bool:
    """LinkWrenches of the former definition: `wrenches` a list of LinkWrench objects."""
    ws = getattr(msg, "wrenches", None)
    return ws is not None and not isinstance(ws, (array, np.ndarray)) and len(ws) > 0 and hasattr(ws[0], "link_name")


def link_wrenches_from_msg(msg) -> dict:
    """exo_msgs/LinkWrenches -> {link name: (6,) [f; tau]}."""
    names, W, _ = link_wrench_arrays_from_msg(msg)
    return {n: W[k] for k, n in enumerate(names)}


def wrench_stamped_to_msg(wrench, frame_id: str, t: float, kit: MessageKit = RCLPY):
    V = lambda v: kit.vec("geometry_msgs/msg/Vector3", v)  # noqa: E731
    return kit.T("geometry_msgs/msg/WrenchStamped")(
        header=kit.header(t, frame_id), wrench=kit.T("geometry_msgs/msg/Wrench")(force=V(wrench[:3]), torque=V(wrench[3:6])))


# ------------------------------------------------------------------ torque estimator inputs
def contact_fields(names: tuple, W: np.ndarray, frames: tuple) -> dict:
    """The EstimatorFrame fields of the shoes' link wrenches (names, (k,6) [f; tau], frames)."""
    from exo_estimation.errors import MeasurementError
    if len(set(frames)) > 1:
        raise MeasurementError("shoes.wrenches.frame", f"mixed frames {sorted(set(frames))}")
    return dict(contact_links=names, contact_wrenches=W,
                contact_wrench_frame="mixed" if frames and frames[0] == "world" else "link")


def exo_fields(wrenches) -> dict:
    """The EstimatorFrame fields of an exoskeleton's LinkWrenches (PaexoForces.wrenches)."""
    from exo_estimation.errors import MeasurementError
    names, W, frames = link_wrench_arrays_from_msg(wrenches)
    if len(set(frames)) > 1:
        raise MeasurementError("exo.wrenches.frame", f"mixed frames {sorted(set(frames))}")
    return dict(exo_links=names, exo_wrenches=W, exo_force_frame=frames[0] if frames else "link")


def estimator_frame_from_msgs(state, imu=None, shoes=None, exo_wrenches=None):
    """Synchronized messages -> `estimation.frame.EstimatorFrame` (a missing group: None).

    `exo_wrenches`: the `wrenches` (LinkWrenches) of exo_msgs/PaexoForces, about the link
    origins. Link-wrench frames: "link" or "world" (world axes about the link origin = the case
    format's "mixed"); one frame per message is required (mixed lists raise MeasurementError).
    """
    return estimator_frame(human_state_from_msg(state), imu, shoes, exo_wrenches)


def estimator_frame(s: dict, imu=None, shoes=None, exo_wrenches=None):
    """`estimator_frame_from_msgs` with the human state as the dict of `human_state_from_msg`
    (what `exo reestimate` has, from its human_state stage, without a HumanState message)."""
    from exo_estimation.estimation.frame import EstimatorFrame

    kw = {}
    if imu is not None:
        kw["imu_links"], kw["imu_acc"] = imu_links_and_accelerations(imu)
    if shoes is not None:
        kw.update(contact_fields(*link_wrench_arrays_from_msg(shoes)))
    if exo_wrenches is not None and len(exo_wrench_names(exo_wrenches)):
        kw.update(exo_fields(exo_wrenches))
    return EstimatorFrame(base_pos=s["base_position"], base_quat_xyzw=s["base_orientation_xyzw"],
                          base_twist=s["base_twist"], base_acc=s["base_acceleration"], s=s["position"],
                          ds=s["velocity"], dds=s["acceleration"], joint_names=s["joint_names"], t=s["t"], **kw)


def feet_in_contact(msg) -> tuple[str, ...]:
    """The feet touching the ground in a contact-flag JointState (`<Foot>_<Heel|Toe|...>`, position
    > 0.5 = contact; exo import-mvnx writes MVN's footContacts so): a foot with any point in contact."""
    on = set()
    for name, v in zip(msg.name, arr(msg.position)):
        if v > 0.5:
            on.add(str(name).split("_", 1)[0])
    return tuple(sorted(on))


def exo_link_wrenches(msg):
    """The LinkWrenches of an exoskeleton message: exo_msgs/PaexoForces (paexo_injection) carries
    them in `wrenches`; exo_msgs/LinkWrenches (exo_injection, any model) is one. Any number of
    links: PAEXO loads three, PAM and the cam four, SEES five."""
    if hasattr(msg, "link_names"):
        return msg
    return msg.wrenches


def exo_wrench_names(wrenches) -> tuple[str, ...]:
    return link_wrench_arrays_from_msg(wrenches)[0]


# ------------------------------------------------------------------ torque estimator outputs
def joint_torques_to_msg(est, t: float, kit: MessageKit = RCLPY):
    """`estimation.estimator.TorqueEstimate` -> exo_msgs/JointTorques."""
    F = kit.float_array
    return kit.T("exo_msgs/msg/JointTorques")(
        header=kit.header(t), joint_names=list(est.joint_names), torque=F(est.tau),
        variance=F(est.tau_var if est.tau_var is not None else np.zeros(len(est.tau))),
        body_area=list(est.body_area), mode=est.mode, session=est.session)


def effort_to_msg(est, t: float, kit: MessageKit = RCLPY):
    """TorqueEstimate -> exo_msgs/EffortSummary (eq. 18-19 norms, eq. 17 relative errors)."""
    F = kit.float_array
    return kit.T("exo_msgs/msg/EffortSummary")(
        header=kit.header(t), whole_body=float(est.effort_whole_body), area_names=list(est.effort_area),
        area_effort=F(list(est.effort_area.values())), group_names=list(est.relative_error),
        relative_error=F(list(est.relative_error.values())))


def estimate_to_msgs(model, est, state, kit: MessageKit = RCLPY) -> tuple:
    """The torque_estimator's four outputs of one estimate, stamped like the human state it came
    from: (JointTorques, JointState of the torques with the state's joint positions/velocities in
    the model's order, LinkWrenches "estimate", EffortSummary)."""
    return tuple(iter_estimate_msgs(model, est, state, kit))


def iter_estimate_msgs(model, est, state, kit: MessageKit = RCLPY, wanted=(True, True, True, True)):
    """`estimate_to_msgs` one message at a time, the torques first: the node publishes each as it
    is built, so /joint_torques does not wait for the three others (~0.3 ms). `wanted[k]` False:
    the k-th message is not built (None is yielded in its place)."""
    t = stamp_from_msg(state.header.stamp)
    stamp = state.header.stamp  # exactly the state's (no float round trip)
    T = kit.T("builtin_interfaces/msg/Time")

    def stamped(m):
        m.header.stamp = T(sec=int(stamp.sec), nanosec=int(stamp.nanosec))
        return m
    yield stamped(joint_torques_to_msg(est, t, kit)) if wanted[0] else None
    if wanted[1]:
        names = tuple(state.joint_names)
        n = model.n_joints
        idx = model.joint_indices(names) if names else np.arange(n)
        pos, vel = np.zeros(n), np.zeros(n)
        pos[idx], vel[idx] = arr(state.position), arr(state.velocity)
        yield stamped(joint_state_to_msg(est.joint_names, pos, vel, t, effort=est.tau, kit=kit))
    else:
        yield None
    yield stamped(link_wrenches_to_msg((est.ext_wrench_links, est.ext_wrenches), "estimate", t, kit=kit)) \
        if wanted[2] else None
    yield stamped(effort_to_msg(est, t, kit)) if wanted[3] else None


# ------------------------------------------------------------------ estimator cases
def case_frame_to_msgs(hm, case: dict, f: int, sec: float):
    """Frame f of an estimator case (docs/formats/estimator-case.md) -> (HumanState, ImuFrame,
    shoe LinkWrenches, PaexoForces) stamped `sec`; PAEXO forces as wrenches in world axes about the
    link origins ([F; (R p) x F]). For tests, replays and the simulation."""
    import pinocchio as pin
    from exo_msgs.msg import ImuFrame, PaexoForces

    from exo_estimation.kinematics.state_tracker import HumanStateData

    p, q = case["base_pos"][f], case["base_quat_xyzw"][f]
    state = HumanStateData(t=sec, base_position=p, base_orientation_xyzw=q, base_twist=case["base_twist"][f],
                           base_acceleration=case["base_acc"][f], position=case["s"][f], velocity=case["ds"][f],
                           acceleration=case["dds"][f], filter_delay=0.0)
    st = human_state_to_msg(state, case["joint_names"], "Pelvis", sec)
    imu = ImuFrame()
    imu.header.stamp = st.header.stamp
    imu.sensor_names = list(case["imu_names"])
    imu.link_names = list(case["imu_links"])
    n = len(imu.link_names)
    imu.orientation = f64(np.tile([0.0, 0.0, 0.0, 1.0], n))
    imu.angular_velocity = f64(np.zeros(3 * n))
    imu.linear_acceleration = f64(case["imu_acc"][f])
    shoes = link_wrenches_to_msg((case["contact_links"], case["contact_wrenches"][f]), "shoes", sec)
    m, d = hm.model, hm.create_data()
    pin.framesForwardKinematics(m, d, hm.configuration(p, q, case["s"][f], case["joint_names"]))
    exo = {}
    for link, pt, F in zip(case.get("exo_links", ()), case.get("exo_points", ()),
                           case["exo_forces"][f] if "exo_forces" in case else ()):
        R = d.oMf[hm.link_frame_id(link)].rotation
        exo[link] = np.r_[F, np.cross(R @ pt, F)]
    px = PaexoForces()
    px.header.stamp = st.header.stamp
    px.wrenches = link_wrenches_to_msg(exo, "paexo", sec, frame="world")
    return st, imu, shoes, px

"""exo_viz's messages from its cores' results, through the message kits of `exo_estimation.convert`.

- `tf_message_to_msg(poses)`: tf2_msgs/TFMessage, one geometry_msgs/TransformStamped per edge of
  `scene.link_frames.LinkPoses` (header.frame_id = parent link or "world", child_frame_id = child
  link, stamp = the state's);
- `robot_description_to_msg(urdf_text)`: std_msgs/String;
- `marker_array_to_msg(...)`: visualization_msgs/MarkerArray: a DELETEALL first (the set of
  arrows changes from frame to frame), then namespace ``effort`` (one SPHERE per joint in its
  link frame, frame_locked, colour and diameter from `scene.effort.spheres`, the value in N m in
  `text`), ``support`` and ``external`` (ARROW markers in "world" from two points:
  `scene.forces.Arrows`), ``target`` (the game target as a flat CYLINDER of its radius facing the
  subject, and its start point as a small SPHERE).

Every builder sets every field, so the rosbags kit (`rosbags_kit(typestore)`, whose classes take
no defaults) works as well as rclpy's.
"""
from __future__ import annotations

import numpy as np

from exo_estimation.convert import RCLPY, MessageKit

DELETEALL, ADD = 3, 0
SPHERE, CYLINDER, ARROW = 2, 3, 0
SUPPORT_RGBA = (0.15, 0.45, 1.0, 0.95)   # exoskeleton support forces: blue
EXTERNAL_RGBA = (1.0, 0.0, 1.0, 0.9)     # estimated external wrenches: magenta
TARGET_RGBA = (1.0, 0.55, 0.0, 0.8)      # game target: orange
START_RGBA = (0.6, 0.6, 0.6, 0.8)


def _time(kit: MessageKit, stamp):
    return kit.T("builtin_interfaces/msg/Time")(sec=int(stamp.sec), nanosec=int(stamp.nanosec))


def tf_message_to_msg(poses, stamp=None, kit: MessageKit = RCLPY):
    """tf2_msgs/TFMessage of every edge of `poses` (stamp: a Time message, default poses.t)."""
    T = kit.T
    st = kit.stamp(poses.t) if stamp is None else _time(kit, stamp)
    V3, Q = T("geometry_msgs/msg/Vector3"), T("geometry_msgs/msg/Quaternion")
    Tf, TS, H = T("geometry_msgs/msg/Transform"), T("geometry_msgs/msg/TransformStamped"), T("std_msgs/msg/Header")
    Time = T("builtin_interfaces/msg/Time")
    out = []
    for e, tr, q in zip(poses.edges, poses.edge_translation.tolist(), poses.edge_quaternion.tolist()):
        out.append(TS(header=H(stamp=Time(sec=st.sec, nanosec=st.nanosec), frame_id=e.parent), child_frame_id=e.child,
                      transform=Tf(translation=V3(x=tr[0], y=tr[1], z=tr[2]), rotation=Q(x=q[0], y=q[1], z=q[2], w=q[3]))))
    return T("tf2_msgs/msg/TFMessage")(transforms=out)


class TfEncoder:
    """The CDR bytes of tf2_msgs/TFMessage for a fixed set of edges, written directly (what the
    node publishes: rclpy publishes bytes as they are). The frame names never change within a
    model, so a template holds them once; each message copies it and writes the stamp and the
    7 doubles (translation, quaternion x, y, z, w) of every transform at their precomputed offsets.
    XCDR1 little endian (encapsulation 00 01 00 00); alignment relative to the byte after it.
    ~0.1 ms for the 57 links, against ~6 ms to build and serialize the rclpy message objects.
    The bytes decode with the Jazzy definition to the same values as `tf_message_to_msg`
    (exo_viz/test/test_tf2_msgs.py)."""

    def __init__(self, edges):
        import struct

        self._pack_stamp, self._pack_7d = struct.Struct("<iI").pack_into, struct.Struct("<7d").pack_into
        buf = bytearray(b"\x00\x01\x00\x00")
        pos = 0

        def align(n):
            nonlocal pos
            pad = (-pos) % n
            buf.extend(b"\x00" * pad)
            pos += pad

        def put(b: bytes):
            nonlocal pos
            buf.extend(b)
            pos += len(b)

        def string(text: str):
            align(4)
            data = text.encode("utf-8") + b"\x00"
            put(len(data).to_bytes(4, "little"))
            put(data)

        put(len(edges).to_bytes(4, "little"))
        self._stamp_at, self._values_at = [], []
        for e in edges:
            align(4)
            self._stamp_at.append(4 + pos)
            put(b"\x00" * 8)
            string(e.parent)
            string(e.child)
            align(8)
            self._values_at.append(4 + pos)
            put(b"\x00" * 56)
        self._template = bytes(buf)

    def encode(self, poses, sec: int, nanosec: int) -> bytes:
        buf = bytearray(self._template)
        values = np.hstack([poses.edge_translation, poses.edge_quaternion]).tolist()
        for at, v_at, v in zip(self._stamp_at, self._values_at, values):
            self._pack_stamp(buf, at, sec, nanosec)
            self._pack_7d(buf, v_at, *v)
        return bytes(buf)


def robot_description_to_msg(urdf_text: str, kit: MessageKit = RCLPY):
    return kit.T("std_msgs/msg/String")(data=urdf_text)


def _spec(stamp, frame: str, ns: str, mid: int, mtype: int, action: int = ADD, position=(0.0, 0.0, 0.0),
          orientation=(0.0, 0.0, 0.0, 1.0), scale=(1.0, 1.0, 1.0), rgba=(1.0, 1.0, 1.0, 1.0), points=(),
          frame_locked: bool = False, text: str = "") -> dict:
    """One marker as plain values (what both the message builder and the CDR encoder take)."""
    return {"sec": int(stamp.sec), "nanosec": int(stamp.nanosec), "frame": frame, "ns": ns, "id": int(mid),
            "type": int(mtype), "action": int(action), "position": tuple(float(v) for v in position),
            "orientation": tuple(float(v) for v in orientation), "scale": tuple(float(v) for v in scale),
            "rgba": tuple(float(v) for v in rgba), "points": [tuple(float(v) for v in p) for p in points],
            "frame_locked": bool(frame_locked), "text": text}


def _marker(kit: MessageKit, m: dict):
    T = kit.T
    P, Time = T("geometry_msgs/msg/Point"), T("builtin_interfaces/msg/Time")
    empty = np.zeros(0, dtype=np.uint8) if kit is not RCLPY else []
    (px, py, pz), (qx, qy, qz, qw), (sx, sy, sz), (r, g, b, a) = m["position"], m["orientation"], m["scale"], m["rgba"]
    return T("visualization_msgs/msg/Marker")(
        header=T("std_msgs/msg/Header")(stamp=Time(sec=m["sec"], nanosec=m["nanosec"]), frame_id=m["frame"]),
        ns=m["ns"], id=m["id"], type=m["type"], action=m["action"],
        pose=T("geometry_msgs/msg/Pose")(position=P(x=px, y=py, z=pz),
                                         orientation=T("geometry_msgs/msg/Quaternion")(x=qx, y=qy, z=qz, w=qw)),
        scale=T("geometry_msgs/msg/Vector3")(x=sx, y=sy, z=sz), color=T("std_msgs/msg/ColorRGBA")(r=r, g=g, b=b, a=a),
        lifetime=T("builtin_interfaces/msg/Duration")(sec=0, nanosec=0), frame_locked=m["frame_locked"],
        points=[P(x=p[0], y=p[1], z=p[2]) for p in m["points"]], colors=[], texture_resource="",
        texture=T("sensor_msgs/msg/CompressedImage")(header=T("std_msgs/msg/Header")(
            stamp=Time(sec=0, nanosec=0), frame_id=""), format="", data=empty),
        uv_coordinates=[], text=m["text"], mesh_resource="",
        mesh_file=T("visualization_msgs/msg/MeshFile")(filename="", data=empty), mesh_use_embedded_materials=False)


def _arrows(stamp, ns: str, arrows, rgba, shaft: float = 0.02):
    return [_spec(stamp, "world", ns, k, ARROW, points=(arrows.start[k], arrows.end[k]),
                  scale=(shaft, 2.0 * shaft, 2.5 * shaft), rgba=rgba,
                  text=f"{arrows.links[k]} {np.linalg.norm(arrows.force[k]):.1f} N")
            for k in range(len(arrows))]


def marker_specs(stamp, spheres=None, support=None, external=None, target=None, spheres_stamp=None) -> list[dict]:
    """The markers of one drawing as plain values (module docstring). `stamp`: a Time message;
    `spheres`: `scene.effort.Spheres`; `support`, `external`: `scene.forces.Arrows`; `target`: a
    dict with `position` (3,), `radius` (m), `start_point` (3,) or None. `spheres_stamp`: the stamp
    of the joint torques the spheres show (default `stamp`, the human state's)."""
    ms = [_spec(stamp, "", "", 0, SPHERE, action=DELETEALL)]
    if spheres is not None:
        st = stamp if spheres_stamp is None else spheres_stamp
        for k, (name, link) in enumerate(zip(spheres.names, spheres.links)):
            d = 2.0 * float(spheres.radius[k])
            r, g, b = (float(x) for x in spheres.rgb[k])
            ms.append(_spec(st, link, "effort", k, SPHERE, scale=(d, d, d), rgba=(r, g, b, 0.9), frame_locked=True,
                            text=f"{name} {spheres.value[k]:.2f} N m"))
    if support is not None:
        ms += _arrows(stamp, "support", support, SUPPORT_RGBA)
    if external is not None:
        ms += _arrows(stamp, "external", external, EXTERNAL_RGBA)
    if target is not None:
        p, rad = target["position"], float(target["radius"])
        # the screen faces the subject: a thin disc whose axis is horizontal, towards the start point
        axis = np.asarray(target.get("start_point", p), float) - np.asarray(p, float)
        axis[2] = 0.0
        q = _quat_z_to(axis) if np.linalg.norm(axis) > 1e-6 else (0.0, 0.0, 0.0, 1.0)
        ms.append(_spec(stamp, "world", "target", 0, CYLINDER, position=p, orientation=q,
                        scale=(2 * rad, 2 * rad, 0.01), rgba=TARGET_RGBA, text=f"target {target.get('id', '')}"))
        if target.get("start_point") is not None:
            ms.append(_spec(stamp, "world", "target", 1, SPHERE, position=target["start_point"],
                            scale=(0.04, 0.04, 0.04), rgba=START_RGBA, text="start point"))
    return ms


def marker_array_to_msg(stamp, spheres=None, support=None, external=None, target=None, spheres_stamp=None,
                        kit: MessageKit = RCLPY):
    """visualization_msgs/MarkerArray of `marker_specs(...)` (same arguments)."""
    specs = marker_specs(stamp, spheres, support, external, target, spheres_stamp)
    return kit.T("visualization_msgs/msg/MarkerArray")(markers=[_marker(kit, m) for m in specs])


def marker_array_cdr(specs: list[dict]) -> bytes:
    """The CDR bytes (XCDR1 little endian) of the visualization_msgs/MarkerArray of `specs`, written
    directly: ~10x cheaper than building and serializing the rclpy objects (what the node
    publishes; decoded and compared with `marker_array_to_msg` in exo_viz/test/test_convert.py).
    Field order of the Jazzy definition: header, ns, id, type, action, pose, scale, color,
    lifetime, frame_locked, points, colors, texture_resource, texture (CompressedImage), uv_coordinates,
    text, mesh_resource, mesh_file (MeshFile), mesh_use_embedded_materials."""
    out = bytearray(b"\x00\x01\x00\x00")
    w = _CdrOut(out)
    w.u32(len(specs))
    for m in specs:
        w.i32(m["sec"]), w.u32(m["nanosec"]), w.string(m["frame"]), w.string(m["ns"])
        w.align(4)
        out += _III.pack(m["id"], m["type"], m["action"])
        w.align(8)
        out += _D10.pack(*m["position"], *m["orientation"], *m["scale"])
        out += _F4.pack(*m["rgba"])
        out += _LIFETIME_LOCKED[m["frame_locked"]]          # lifetime (0, 0), frame_locked
        w.u32(len(m["points"]))
        if m["points"]:
            w.align(8)
            for p in m["points"]:
                out += _D3.pack(*p)
        w.align(4)
        out += _AFTER_POINTS    # colors [], texture_resource "", texture (header, format, data), uv_coordinates []
        w.string(m["text"])
        w.align(4)
        out += _AFTER_TEXT      # mesh_resource "", mesh_file ("", []), mesh_use_embedded_materials
    return bytes(out)


def _const_chunk(fill) -> bytes:
    """Bytes of a field sequence written from a 4-aligned position (its padding is then fixed)."""
    buf = bytearray(b"\x00\x01\x00\x00")
    fill(_CdrOut(buf))
    return bytes(buf[4:])


class _CdrOut:
    """Appends XCDR1 little-endian primitives to a buffer that starts with the 4-byte encapsulation."""

    import struct as _s
    _I, _U, _D, _F = _s.Struct("<i"), _s.Struct("<I"), _s.Struct("<d"), _s.Struct("<f")

    def __init__(self, buf: bytearray):
        self.buf = buf

    def align(self, n: int) -> None:
        pad = (-(len(self.buf) - 4)) % n
        if pad:
            self.buf.extend(b"\x00" * pad)

    def i32(self, v: int) -> None:
        self.align(4)
        self.buf.extend(self._I.pack(v))

    def u32(self, v: int) -> None:
        self.align(4)
        self.buf.extend(self._U.pack(v))

    def u8(self, v: int) -> None:
        self.buf.append(v)

    def f64s(self, vs) -> None:
        self.align(8)
        self.buf.extend(self._s.pack(f"<{len(vs)}d", *vs))

    def f32s(self, vs) -> None:
        self.align(4)
        self.buf.extend(self._s.pack(f"<{len(vs)}f", *vs))

    def string(self, text: str) -> None:
        data = text.encode("utf-8") + b"\x00"
        self.u32(len(data))
        self.buf.extend(data)


def _quat_z_to(v) -> tuple:
    """Quaternion x, y, z, w turning +z onto the direction v."""
    v = np.asarray(v, float) / np.linalg.norm(v)
    z = np.array([0.0, 0.0, 1.0])
    c = float(z @ v)
    if c < -1 + 1e-9:
        return (1.0, 0.0, 0.0, 0.0)
    a = np.cross(z, v)
    q = np.array([a[0], a[1], a[2], 1.0 + c])
    q /= np.linalg.norm(q)
    return tuple(float(x) for x in q)


def target_from_msg(msg) -> dict:
    """exo_msgs/GameTarget -> {position, radius, start_point, id, game}."""
    p, s = msg.position, msg.start_point
    return {"position": np.array([p.x, p.y, p.z]), "radius": float(msg.radius),
            "start_point": np.array([s.x, s.y, s.z]), "id": int(msg.target_id), "game": msg.game}


PHASES = ("IDLE", "START", "REACH", "HOLD", "BREAK", "DONE")
RESULTS = ("", "HIT", "MISS", "TIMEOUT")


def status_from_msg(msg) -> dict:
    """exo_msgs/GameStatus -> {game, session, block, trial, phase (name), result (name), target_id}."""
    ph, rs = int(msg.phase), int(msg.result)
    return {"game": msg.game, "session": msg.session, "block": int(msg.block), "trial": int(msg.trial),
            "phase": PHASES[ph] if ph < len(PHASES) else str(ph), "result": RESULTS[rs] if rs < len(RESULTS) else str(rs),
            "target_id": int(msg.target_id), "trial_time": float(msg.trial_time)}


def diagnostics_from_msg(msg) -> list[dict]:
    """diagnostic_msgs/DiagnosticArray -> [{name, level (0 OK, 1 WARN, 2 ERROR, 3 STALE), message, values}]."""
    def level(v):
        return v[0] if isinstance(v, (bytes, bytearray)) else int(v)
    return [{"name": s.name, "level": level(s.level), "message": s.message,
             "values": {kv.key: kv.value for kv in s.values}} for s in msg.status]


_III, _D10, _D3, _F4 = (_CdrOut._s.Struct(f) for f in ("<3i", "<10d", "<3d", "<4f"))
# after the 4 float colour (4-aligned): lifetime int32 0, uint32 0, then the frame_locked byte
_LIFETIME_LOCKED = {False: bytes(8) + b"\x00", True: bytes(8) + b"\x01"}
_AFTER_POINTS = _const_chunk(lambda w: (w.u32(0), w.string(""), w.i32(0), w.u32(0), w.string(""), w.string(""),
                                        w.u32(0), w.u32(0)))
_AFTER_TEXT = _const_chunk(lambda w: (w.string(""), w.string(""), w.u32(0), w.u8(0)))

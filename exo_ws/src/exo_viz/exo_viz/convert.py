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


def robot_description_to_msg(urdf_text: str, kit: MessageKit = RCLPY):
    return kit.T("std_msgs/msg/String")(data=urdf_text)


def _marker(kit: MessageKit, stamp, frame: str, ns: str, mid: int, mtype: int, action: int = ADD,
            position=(0.0, 0.0, 0.0), orientation=(0.0, 0.0, 0.0, 1.0), scale=(1.0, 1.0, 1.0),
            rgba=(1.0, 1.0, 1.0, 1.0), points=(), frame_locked: bool = False, text: str = ""):
    T = kit.T
    P = T("geometry_msgs/msg/Point")
    empty = np.zeros(0, dtype=np.uint8) if kit is not RCLPY else []
    return T("visualization_msgs/msg/Marker")(
        header=T("std_msgs/msg/Header")(stamp=_time(kit, stamp), frame_id=frame), ns=ns, id=int(mid), type=int(mtype),
        action=int(action),
        pose=T("geometry_msgs/msg/Pose")(position=P(x=float(position[0]), y=float(position[1]), z=float(position[2])),
                                         orientation=T("geometry_msgs/msg/Quaternion")(
                                             x=float(orientation[0]), y=float(orientation[1]),
                                             z=float(orientation[2]), w=float(orientation[3]))),
        scale=T("geometry_msgs/msg/Vector3")(x=float(scale[0]), y=float(scale[1]), z=float(scale[2])),
        color=T("std_msgs/msg/ColorRGBA")(r=float(rgba[0]), g=float(rgba[1]), b=float(rgba[2]), a=float(rgba[3])),
        lifetime=T("builtin_interfaces/msg/Duration")(sec=0, nanosec=0), frame_locked=bool(frame_locked),
        points=[P(x=float(p[0]), y=float(p[1]), z=float(p[2])) for p in points], colors=[],
        texture_resource="",
        texture=T("sensor_msgs/msg/CompressedImage")(header=T("std_msgs/msg/Header")(
            stamp=T("builtin_interfaces/msg/Time")(sec=0, nanosec=0), frame_id=""), format="", data=empty),
        uv_coordinates=[], text=text, mesh_resource="",
        mesh_file=T("visualization_msgs/msg/MeshFile")(filename="", data=empty), mesh_use_embedded_materials=False)


def _arrows(kit, stamp, ns: str, arrows, rgba, shaft: float = 0.02):
    return [_marker(kit, stamp, "world", ns, k, ARROW, points=(arrows.start[k], arrows.end[k]),
                    scale=(shaft, 2.0 * shaft, 2.5 * shaft), rgba=rgba, text=f"{arrows.links[k]} "
                    f"{np.linalg.norm(arrows.force[k]):.1f} N")
            for k in range(len(arrows))]


def marker_array_to_msg(stamp, spheres=None, support=None, external=None, target=None, spheres_stamp=None,
                        kit: MessageKit = RCLPY):
    """visualization_msgs/MarkerArray (module docstring). `stamp`: a Time message; `spheres`:
    `scene.effort.Spheres`; `support`, `external`: `scene.forces.Arrows`; `target`: a dict with
    `position` (3,), `radius` (m), `start_point` (3,) or None. `spheres_stamp`: the stamp of the
    joint torques the spheres show (default `stamp`, the human state's)."""
    ms = [_marker(kit, stamp, "", "", 0, SPHERE, action=DELETEALL)]
    if spheres is not None:
        for k, (name, link) in enumerate(zip(spheres.names, spheres.links)):
            d = 2.0 * float(spheres.radius[k])
            r, g, b = (float(x) for x in spheres.rgb[k])
            ms.append(_marker(kit, stamp if spheres_stamp is None else spheres_stamp, link, "effort", k, SPHERE, scale=(d, d, d), rgba=(r, g, b, 0.9),
                              frame_locked=True, text=f"{name} {spheres.value[k]:.2f} N m"))
    if support is not None:
        ms += _arrows(kit, stamp, "support", support, SUPPORT_RGBA)
    if external is not None:
        ms += _arrows(kit, stamp, "external", external, EXTERNAL_RGBA)
    if target is not None:
        p, rad = target["position"], float(target["radius"])
        # the screen faces the subject: a thin disc whose axis is horizontal, towards the start point
        axis = np.asarray(target.get("start_point", p), float) - np.asarray(p, float)
        axis[2] = 0.0
        q = _quat_z_to(axis) if np.linalg.norm(axis) > 1e-6 else (0.0, 0.0, 0.0, 1.0)
        ms.append(_marker(kit, stamp, "world", "target", 0, CYLINDER, position=p, orientation=q,
                          scale=(2 * rad, 2 * rad, 0.01), rgba=TARGET_RGBA, text=f"target {target.get('id', '')}"))
        if target.get("start_point") is not None:
            ms.append(_marker(kit, stamp, "world", "target", 1, SPHERE, position=target["start_point"],
                              scale=(0.04, 0.04, 0.04), rgba=START_RGBA, text="start point"))
    return kit.T("visualization_msgs/msg/MarkerArray")(markers=ms)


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

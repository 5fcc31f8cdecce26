"""MVNX (MVN XML export) reader and writer: the same `MvnFrame`s as the network stream.

Format: docs/formats/mvnx.md (versions 3 and 4, default namespace
`http://www.xsens.com/mvn/mvnx`). The reader
- streams with `iterparse` and clears each processed frame (long recordings are large);
- looks elements up by tag name (namespace stripped), never by position;
- reads the header: subject attributes, the segment points (`pos_s` in v3, `pos_b` in v4: m, in
  the segment frame, relative to the segment origin), the joints (`connector1/2` =
  "Segment/pointLabel"), the sensors, the foot contact definitions, and the calibration frames
  (every `<frame>` whose `type` is not "normal": v3 `npose`/`tpose`, v4 `identity`/`tpose`/
  `tpose-isb`), which come before the first normal frame: `MvnxInfo` is complete when
  `iter_mvnx` returns;
- yields only `type="normal"` frames, `time` (ms) as the time code and `index` as the sample
  counter; the `ms` attribute (Unix epoch, ms) of the first one is `MvnxInfo.start_epoch_ms`
  (the recording's wall-clock start, 0 when absent);
- checks every vector length against the counts: 4S / 3S for segment data, 4N / 3N for
  sensor data (S = segments, N = sensors), 3J for joint angles (J = joints), one value per foot
  contact, 3 or 9 for centerOfMass; a mismatch raises ParseError naming the element and the frame.
Segment data: orientation (w,x,y,z -> stored xyzw), position (m), velocity (m/s), acceleration
(m/s^2), angularVelocity (rad/s), angularAcceleration (rad/s^2), world. Sensor data:
sensorOrientation, sensorFreeAcceleration (world, gravity removed, m/s^2), sensorMagneticField
(a.u.), and the sensor-frame sensorAcceleration (m/s^2, the accelerometer's specific force:
+9.81 up at rest) / sensorAngularVelocity (rad/s) of older exports. `jointAngle` (deg, Xsens'
ZXY Euler angles, one triple per header joint) and `footContacts` (0/1 per contact definition)
are kept as given (`MvnFrame.joint_angle_deg`, `foot_contacts`).

`write_mvnx(path, frames, frame_rate, info=...)` writes the same elements (used by the tests and
the fakes).
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from typing import Iterable, Iterator

import numpy as np

from exo_estimation.errors import ParseError
from exo_estimation.ingest.mvn_frame import MvnFrame
from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES, TRACKER_SEGMENTS, segment_id

NS = "http://www.xsens.com/mvn/mvnx"

_SEGMENT_ELEMENTS = {"orientation": ("orientation_xyzw", 4), "position": ("position", 3), "velocity": ("velocity", 3),
                     "acceleration": ("acceleration", 3), "angularVelocity": ("angular_velocity", 3),
                     "angularAcceleration": ("angular_acceleration", 3)}
_SENSOR_ELEMENTS = {"sensorOrientation": ("tracker_orientation_xyzw", 4),
                    "sensorFreeAcceleration": ("tracker_free_acceleration", 3),
                    "sensorMagneticField": ("tracker_magnetic_field", 3),
                    "sensorAcceleration": ("tracker_acceleration", 3),
                    "sensorAngularVelocity": ("tracker_angular_velocity", 3)}
#: the point element of a segment point: `pos_s` (v3) or `pos_b` (v4)
_POINT_ELEMENTS = ("pos_b", "pos_s")


def _tag(elem: ET.Element) -> str:
    t = elem.tag
    return t.rsplit("}", 1)[-1] if "}" in t else t


@dataclass(frozen=True)
class MvnxJoint:
    """A `<joint>` of the header: `connector1` = parent segment / point, `connector2` = child."""

    label: str
    parent: str
    parent_point: str
    child: str
    child_point: str


@dataclass
class CalibrationPose:
    """A calibration frame (`type` other than "normal"): segment poses, rows in MVN ID order."""

    name: str
    orientation_xyzw: np.ndarray   # (23, 4) segment -> world
    position: np.ndarray           # (23, 3) m, world


@dataclass
class MvnxInfo:
    """What the header (and the calibration frames before the first normal frame) says."""

    frame_rate: float
    segment_labels: tuple[str, ...]
    sensor_labels: tuple[str, ...]
    version: str = ""
    configuration: str = ""
    label: str = ""
    path: str = ""
    #: {segment: {point label: (3,) m, segment frame, from the segment origin}}
    segment_points: dict = field(default_factory=dict)
    joints: tuple[MvnxJoint, ...] = ()
    foot_contact_labels: tuple[str, ...] = ()
    #: {frame type: CalibrationPose}, in file order
    calibration: dict = field(default_factory=dict)
    #: `ms` (Unix epoch, ms) and `time` (ms) of the first normal frame (0 when absent)
    start_epoch_ms: int = 0
    start_time_ms: int = 0

    @property
    def joint_labels(self) -> tuple[str, ...]:
        return tuple(j.label for j in self.joints)


def _vector(elem: ET.Element, n: int, name: str, where: str) -> np.ndarray:
    try:
        v = np.array([float(x) for x in (elem.text or "").split()])
    except ValueError:
        raise ParseError(f"{where}: <{name}> has a non-numeric value") from None
    if v.size != n:
        raise ParseError(f"{where}: <{name}> has {v.size} values, expected {n}")
    if not np.all(np.isfinite(v)):
        raise ParseError(f"{where}: <{name}> has a NaN or infinite value")
    return v


def _wxyz_to_xyzw(q: np.ndarray, where: str, name: str) -> np.ndarray:
    n = np.linalg.norm(q, axis=1)
    if np.any(np.abs(n - 1) > 1e-3):
        raise ParseError(f"{where}: <{name}> quaternion {int(np.argmax(np.abs(n - 1)))} has norm {n.max():.4g}")
    q = q / n[:, None]
    return q[:, [1, 2, 3, 0]]


def _segment_points(segment: ET.Element, where: str) -> dict[str, np.ndarray]:
    out = {}
    for point in segment.iter():
        if _tag(point) != "point":
            continue
        label = point.get("label", "")
        for child in point:
            if _tag(child) in _POINT_ELEMENTS:
                out[label] = _vector(child, 3, _tag(child), f"{where}: point {label!r}")
                break
    return out


def _joint(elem: ET.Element, where: str) -> MvnxJoint:
    label = elem.get("label", "")
    conn = {}
    for child in elem:
        if _tag(child) in ("connector1", "connector2"):
            seg, _, point = (child.text or "").strip().partition("/")
            if seg not in SEGMENT_NAMES or not point:
                raise ParseError(f"{where}: joint {label!r} <{_tag(child)}> {child.text!r} is not 'Segment/point'")
            conn[_tag(child)] = (seg, point)
    if len(conn) != 2:
        raise ParseError(f"{where}: joint {label!r} needs <connector1> and <connector2>")
    return MvnxJoint(label, *conn["connector1"], *conn["connector2"])


def iter_mvnx(path: str) -> tuple[MvnxInfo, Iterator[MvnFrame]]:
    """(header info, iterator of the normal frames). The info (with the calibration frames) is
    complete before the first normal frame is read."""
    it = ET.iterparse(path, events=("start", "end"))
    info = MvnxInfo(0.0, (), (), path=str(path))
    seg_labels: list[str] = []
    sen_labels: list[str] = []
    joints: list[MvnxJoint] = []
    contacts: list[str] = []
    in_frames = False
    pending_calibration: list[ET.Element] = []
    try:
        for event, elem in it:
            tag = _tag(elem)
            if event == "start":
                if tag == "mvnx":
                    info.version = elem.get("version", "")
                elif tag == "subject":
                    try:
                        info.frame_rate = float(elem.get("frameRate", "0"))
                    except ValueError:
                        raise ParseError(f"{path}: subject frameRate {elem.get('frameRate')!r} is not a number") from None
                    info.configuration = elem.get("configuration", "")
                    info.label = elem.get("label", "")
                elif tag == "frames":
                    in_frames = True
                elif tag == "frame" and in_frames and elem.get("type", "normal") == "normal":
                    try:
                        info.start_epoch_ms = int(float(elem.get("ms", "0") or 0))
                        info.start_time_ms = int(float(elem.get("time", "0") or 0))
                    except ValueError:
                        pass  # the frame itself reports its bad attributes
                    break  # the data start: the header is complete
                continue
            if tag == "segment" and not in_frames:
                lab = elem.get("label", "")
                seg_labels.append(lab)
                info.segment_points[lab] = _segment_points(elem, f"{path}: segment {lab!r}")
            elif tag == "sensor" and not in_frames:
                sen_labels.append(elem.get("label", ""))
            elif tag == "joint" and not in_frames:
                joints.append(_joint(elem, path))
            elif tag == "contactDefinition":
                contacts.append(elem.get("label", ""))
            elif tag == "frame" and in_frames:
                pending_calibration.append(elem)
        else:
            if not in_frames:
                raise ParseError(f"{path}: no <frames> element")
    except ET.ParseError as exc:
        raise ParseError(f"{path}: invalid XML: {exc}") from None
    if not seg_labels:
        raise ParseError(f"{path}: no <segments>")
    for lab in seg_labels:
        if lab not in SEGMENT_NAMES:
            raise ParseError(f"{path}: segment label {lab!r} is not an MVN body segment")
    for lab in sen_labels:
        if lab not in SEGMENT_NAMES:
            raise ParseError(f"{path}: sensor label {lab!r} is not an MVN body segment")
    info.segment_labels, info.sensor_labels = tuple(seg_labels), tuple(sen_labels)
    info.joints, info.foot_contact_labels = tuple(joints), tuple(contacts)
    seg_ids = np.array([segment_id(s) for s in seg_labels])
    seg_order = np.argsort(seg_ids)
    sen_ids = np.array([segment_id(s) for s in sen_labels], dtype=int)
    sen_order = np.argsort(sen_ids)
    S, N, J = len(seg_labels), len(sen_labels), len(joints)
    for elem in pending_calibration:
        name = elem.get("type", "")
        where = f"{path}: calibration frame {name!r}"
        pose = {}
        for child in elem:
            if _tag(child) in ("orientation", "position"):
                k = 4 if _tag(child) == "orientation" else 3
                v = _vector(child, k * S, _tag(child), where).reshape(S, k)[seg_order]
                pose[_tag(child)] = _wxyz_to_xyzw(v, where, _tag(child)) if k == 4 else v
        if len(pose) != 2:
            raise ParseError(f"{where}: <orientation> and <position> are required")
        if S == len(SEGMENT_NAMES):
            info.calibration[name] = CalibrationPose(name, pose["orientation"], pose["position"])
        elem.clear()

    def frames() -> Iterator[MvnFrame]:
        try:
            for event, elem in it:
                if event != "end" or _tag(elem) != "frame":
                    continue
                if elem.get("type", "normal") != "normal":
                    elem.clear()
                    continue
                where = f"{path}: frame index {elem.get('index')}"
                try:
                    index, ms = int(elem.get("index", "")), int(float(elem.get("time", "")))
                except ValueError:
                    raise ParseError(f"{where}: frame index/time attributes are not numbers") from None
                f = MvnFrame(sample_counter=index, time_code_ms=ms, segment_ids=seg_ids[seg_order])
                for child in elem:
                    name = _tag(child)
                    if name in _SEGMENT_ELEMENTS:
                        attr, k = _SEGMENT_ELEMENTS[name]
                        v = _vector(child, k * S, name, where).reshape(S, k)[seg_order]
                        setattr(f, attr, _wxyz_to_xyzw(v, where, name) if k == 4 else v)
                    elif name in _SENSOR_ELEMENTS:
                        attr, k = _SENSOR_ELEMENTS[name]
                        v = _vector(child, k * N, name, where).reshape(N, k)[sen_order]
                        setattr(f, attr, _wxyz_to_xyzw(v, where, name) if k == 4 else v)
                    elif name == "jointAngle" and J:
                        f.joint_angle_deg = _vector(child, 3 * J, name, where).reshape(J, 3)
                    elif name == "footContacts":
                        n = len(contacts) or len((child.text or "").split())
                        f.foot_contacts = _vector(child, n, name, where)
                    elif name == "centerOfMass":
                        n = len((child.text or "").split())
                        v = _vector(child, 9 if n == 9 else 3, name, where)
                        f.com_position = v[:3]
                        if n == 9:
                            f.com_velocity, f.com_acceleration = v[3:6], v[6:9]
                if f.orientation_xyzw is None or f.position is None:
                    raise ParseError(f"{where}: <orientation> and <position> are required")
                if N and f.tracker_orientation_xyzw is not None:
                    f.tracker_segment_ids = sen_ids[sen_order]
                f.message_types = ("mvnx",)
                elem.clear()
                yield f
        except ET.ParseError as exc:
            raise ParseError(f"{path}: invalid XML: {exc}") from None

    return info, frames()


def read_mvnx(path: str) -> tuple[MvnxInfo, list[MvnFrame]]:
    info, frames = iter_mvnx(path)
    return info, list(frames)


def _text(v: np.ndarray) -> str:
    return " ".join(f"{x:.9g}" for x in np.asarray(v, dtype=float).ravel())


def write_mvnx(path: str, frames: Iterable[MvnFrame], frame_rate: float, label: str = "subject",
               segment_points: dict | None = None, joints: Iterable[MvnxJoint] = (),
               calibration: Iterable[CalibrationPose] | None = None, foot_contact_labels: Iterable[str] = (),
               version: str = "4") -> None:
    """An MVNX file of the frames: header (segments with their `points` when given, the 17
    sensors, `joints`, foot contact definitions), the calibration frames (default: one
    `identity` frame), then one `normal` frame per `MvnFrame` with every array it carries.
    `version` "3" writes `pos_s` points and negative calibration indices, "4" `pos_b` and none."""
    ET.register_namespace("", NS)
    q = lambda t: f"{{{NS}}}{t}"  # noqa: E731
    root = ET.Element(q("mvnx"), version=str(version))
    ET.SubElement(root, q("mvn"), version="2019.0.0", build="exo-graph")
    subj = ET.SubElement(root, q("subject"), label=label, frameRate=f"{frame_rate:g}", segmentCount="23",
                         configuration="FullBody", torsoColor="#ea6852", recDate="", originalFilename="",
                         userScenario="")
    segs = ET.SubElement(subj, q("segments"))
    pos_tag = "pos_s" if str(version) == "3" else "pos_b"
    for k, s in enumerate(SEGMENT_NAMES):
        seg = ET.SubElement(segs, q("segment"), label=s, id=str(k + 1))
        pts = (segment_points or {}).get(s)
        if pts:
            el = ET.SubElement(seg, q("points"))
            for plabel, v in pts.items():
                ET.SubElement(ET.SubElement(el, q("point"), label=plabel), q(pos_tag)).text = _text(v)
    sens = ET.SubElement(subj, q("sensors"))
    for s in TRACKER_SEGMENTS:
        ET.SubElement(sens, q("sensor"), label=s)
    joints = list(joints)
    if joints:
        jel = ET.SubElement(subj, q("joints"))
        for j in joints:
            e = ET.SubElement(jel, q("joint"), label=j.label)
            ET.SubElement(e, q("connector1")).text = f"{j.parent}/{j.parent_point}"
            ET.SubElement(e, q("connector2")).text = f"{j.child}/{j.child_point}"
    contacts = list(foot_contact_labels)
    if contacts:
        cel = ET.SubElement(subj, q("footContactDefinition"))
        for k, c in enumerate(contacts):
            ET.SubElement(cel, q("contactDefinition"), label=c, index=str(k))
    fr = ET.SubElement(subj, q("frames"), segmentCount="23", sensorCount=str(len(TRACKER_SEGMENTS)),
                       jointCount=str(len(joints)))
    calibration = list(calibration) if calibration is not None else [
        CalibrationPose("identity", np.tile([0.0, 0, 0, 1.0], (23, 1)), np.zeros((23, 3)))]
    for k, cal in enumerate(calibration):
        attrs = {"time": "0", "type": cal.name}
        if str(version) == "3":
            attrs["index"] = str(k - len(calibration) - 1)
        el = ET.SubElement(fr, q("frame"), **attrs)
        ET.SubElement(el, q("orientation")).text = _text(np.asarray(cal.orientation_xyzw)[:, [3, 0, 1, 2]])
        ET.SubElement(el, q("position")).text = _text(cal.position)
    tracker_ids = [segment_id(s) for s in TRACKER_SEGMENTS]
    for f in frames:
        el = ET.SubElement(fr, q("frame"), time=str(int(f.time_code_ms)), index=str(int(f.sample_counter)), type="normal")
        seg_rows = [int(np.flatnonzero(f.segment_ids == i)[0]) for i in range(1, 24)]
        for name, (attr, k) in _SEGMENT_ELEMENTS.items():
            v = getattr(f, attr)
            if v is not None:
                v = v[seg_rows]
                ET.SubElement(el, q(name)).text = _text(v[:, [3, 0, 1, 2]] if k == 4 else v)
        if f.foot_contacts is not None:
            ET.SubElement(el, q("footContacts")).text = " ".join(str(int(round(x))) for x in f.foot_contacts)
        if f.tracker_segment_ids is not None:
            rows = [int(np.flatnonzero(f.tracker_segment_ids == i)[0]) for i in tracker_ids]
            for name, (attr, k) in _SENSOR_ELEMENTS.items():
                v = getattr(f, attr)
                if v is not None:
                    v = v[rows]
                    ET.SubElement(el, q(name)).text = _text(v[:, [3, 0, 1, 2]] if k == 4 else v)
        if f.joint_angle_deg is not None and joints:
            ET.SubElement(el, q("jointAngle")).text = _text(f.joint_angle_deg)
        if f.com_position is not None:
            parts = [f.com_position] + ([f.com_velocity, f.com_acceleration] if f.com_velocity is not None else [])
            ET.SubElement(el, q("centerOfMass")).text = _text(np.concatenate(parts))
    ET.ElementTree(root).write(path, encoding="utf-8", xml_declaration=True)

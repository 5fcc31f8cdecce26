"""MVNX (MVN XML export) reader and writer: the same `MvnFrame`s as the network stream.

Format: docs/formats/mvnx.md (version 4, default namespace
`http://www.xsens.com/mvn/mvnx`). The reader
- streams with `iterparse` and clears each processed frame (long recordings are large);
- looks elements up by tag name (namespace stripped), never by position (§2.4);
- keeps only `type="normal"` frames (§2.2), `time` (ms) as the time code and `index` as the sample counter;
- checks every vector length against the counts: 4S / 3S for segment data, 4N / 3N for
  sensor data (S = segments, N = sensors), 3 or 9 for centerOfMass; a mismatch raises
  ParseError naming the element and the frame index.
Segment data: orientation (w,x,y,z -> stored xyzw), position (m), velocity (m/s), acceleration
(m/s^2), angularVelocity (rad/s), angularAcceleration (rad/s^2), world. Sensor data:
sensorOrientation, sensorFreeAcceleration (world, m/s^2), sensorMagneticField (a.u.), and the
optional sensorAcceleration / sensorAngularVelocity (sensor frame).

`write_mvnx(path, frames, frame_rate)` writes the same elements (used by the tests).
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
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


def _tag(elem: ET.Element) -> str:
    t = elem.tag
    return t.rsplit("}", 1)[-1] if "}" in t else t


@dataclass
class MvnxInfo:
    frame_rate: float
    segment_labels: tuple[str, ...]
    sensor_labels: tuple[str, ...]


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


def iter_mvnx(path: str) -> tuple[MvnxInfo, Iterator[MvnFrame]]:
    """(header info, iterator of the normal frames). The info is read before the first frame."""
    it = ET.iterparse(path, events=("start", "end"))
    seg_labels: list[str] = []
    sen_labels: list[str] = []
    rate = 0.0
    try:
        for event, elem in it:
            tag = _tag(elem)
            if event == "start" and tag == "subject":
                try:
                    rate = float(elem.get("frameRate", "0"))
                except ValueError:
                    raise ParseError(f"{path}: subject frameRate {elem.get('frameRate')!r} is not a number") from None
            elif event == "end" and tag == "segment":
                seg_labels.append(elem.get("label", ""))
            elif event == "end" and tag == "sensor":
                sen_labels.append(elem.get("label", ""))
            elif event == "start" and tag == "frames":
                break
        else:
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
    info = MvnxInfo(rate, tuple(seg_labels), tuple(sen_labels))
    seg_ids = np.array([segment_id(s) for s in seg_labels])
    seg_order = np.argsort(seg_ids)
    sen_ids = np.array([segment_id(s) for s in sen_labels], dtype=int)
    sen_order = np.argsort(sen_ids)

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
                S, N = len(seg_labels), len(sen_labels)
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


def write_mvnx(path: str, frames: Iterable[MvnFrame], frame_rate: float, label: str = "subject") -> None:
    """An MVNX v4 file of the frames (identity calibration frame first, then the normal ones)."""
    ET.register_namespace("", NS)
    q = lambda t: f"{{{NS}}}{t}"  # noqa: E731
    root = ET.Element(q("mvnx"), version="4")
    ET.SubElement(root, q("mvn"), version="2019.0.0", build="exo-graph")
    subj = ET.SubElement(root, q("subject"), label=label, frameRate=f"{frame_rate:g}", segmentCount="23",
                         configuration="FullBody", torsoColor="#ea6852", recDate="", originalFilename="",
                         userScenario="")
    segs = ET.SubElement(subj, q("segments"))
    for k, s in enumerate(SEGMENT_NAMES):
        ET.SubElement(segs, q("segment"), label=s, id=str(k + 1))
    sens = ET.SubElement(subj, q("sensors"))
    for s in TRACKER_SEGMENTS:
        ET.SubElement(sens, q("sensor"), label=s)
    fr = ET.SubElement(subj, q("frames"), segmentCount="23", sensorCount=str(len(TRACKER_SEGMENTS)), jointCount="0")
    ident = ET.SubElement(fr, q("frame"), type="identity", time="0")
    ET.SubElement(ident, q("orientation")).text = _text(np.tile([1.0, 0, 0, 0], 23))
    ET.SubElement(ident, q("position")).text = _text(np.zeros(69))
    tracker_ids = [segment_id(s) for s in TRACKER_SEGMENTS]
    for f in frames:
        el = ET.SubElement(fr, q("frame"), time=str(int(f.time_code_ms)), index=str(int(f.sample_counter)), type="normal")
        seg_rows = [int(np.flatnonzero(f.segment_ids == i)[0]) for i in range(1, 24)]
        for name, (attr, k) in _SEGMENT_ELEMENTS.items():
            v = getattr(f, attr)
            if v is not None:
                v = v[seg_rows]
                ET.SubElement(el, q(name)).text = _text(v[:, [3, 0, 1, 2]] if k == 4 else v)
        if f.tracker_segment_ids is not None:
            rows = [int(np.flatnonzero(f.tracker_segment_ids == i)[0]) for i in tracker_ids]
            for name, (attr, k) in _SENSOR_ELEMENTS.items():
                v = getattr(f, attr)
                if v is not None:
                    v = v[rows]
                    ET.SubElement(el, q(name)).text = _text(v[:, [3, 0, 1, 2]] if k == 4 else v)
        if f.com_position is not None:
            parts = [f.com_position] + ([f.com_velocity, f.com_acceleration] if f.com_velocity is not None else [])
            ET.SubElement(el, q("centerOfMass")).text = _text(np.concatenate(parts))
    ET.ElementTree(root).write(path, encoding="utf-8", xml_declaration=True)

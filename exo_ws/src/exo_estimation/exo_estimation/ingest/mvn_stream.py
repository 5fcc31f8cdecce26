"""MVN real-time network streaming (MXTP) datagrams: parse and encode.

Byte layouts: docs/formats/mvn-stream.md (big-endian, 24-byte header
`'>6sIBBIBBBBHH'`, §1.2; payload items §1.5). Supported message types:

| type | content (per item) | decoded into |
|---|---|---|
| 01 | id, pos (cm, Y-up), euler (deg, Y-up) | positions converted to m Z-up (`zup = (y.z, y.x, y.y)/100`); Euler kept raw |
| 02 | id, pos (m), quaternion w,x,y,z | positions (m), orientations **x,y,z,w** (segment -> world) |
| 21 | id, pos, vel, acc (m, m/s, m/s^2, world) | linear segment kinematics |
| 22 | id, quaternion, ang. vel, ang. acc (rad/s, rad/s^2, world) | angular segment kinematics |
| 23 | id, quaternion, free acc (world, m/s^2), [acc, gyr (sensor frame)], mag | tracker kinematics, 68- or 44-byte items |
| 24 | pos [, vel, acc] (one item, 12 or 36 bytes) | centre of mass |
| 25 | int32 length + "HH:MM:SS.mmm" | time code string |

Type 13 (scaling: segment origins in MVN's reference pose and the segment points, variable
layout) is decoded by `decode_scale` (the frame assembler handles it outside the samples). Any
other type (03, 05, 12, 20, obsolete 04/10/11, ...) is returned as `UnknownMessage` (its payload
skipped by `payload_size`) so that the caller counts it.

`parse_datagram(data)` never raises anything but `ParseError` (subclasses below) on arbitrary
bytes (fuzzed in test_ingest_mvn_fuzz.py and benchmarks/fuzz_mvn_parser.py). Quaternions whose
norm differs from 1 by at most `quat_tolerance` are normalized, others rejected
(`BadQuaternion`); NaN/Inf values are rejected (`BadValue`).

Encoders `encode_*` produce the same layouts (MVN >= 2019 header, counts in bytes 17-19 and the
payload size); `max_items` splits a sample over several datagrams with datagram counters
0, 1, ..., (k-1)|0x80 (note §1.3).
"""
from __future__ import annotations

import struct
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from exo_estimation.errors import ParseError

HEADER = struct.Struct(">6sIBBIBBBBHH")
HEADER_SIZE = HEADER.size  # 24
LAST_DATAGRAM_BIT = 0x80
MAX_DATAGRAM = 65535

#: item size in bytes per supported type (23 has two forms, 24 two forms: see note §1.4)
ITEM_SIZES = {"01": (28,), "02": (32,), "21": (40,), "22": (44,), "23": (68, 44), "24": (12, 36), "25": (16,)}
SUPPORTED_TYPES = tuple(ITEM_SIZES)


class TruncatedDatagram(ParseError):
    """Fewer bytes than the header or its payload size announce."""


class BadHeader(ParseError):
    """ID string not `MXTP<2 digits>`, or inconsistent item count / payload size."""


class BadItems(ParseError):
    """Payload size not a whole number of items of the type, or bad segment IDs / string."""


class BadQuaternion(ParseError):
    """A quaternion whose norm is outside 1 +- tolerance."""


class BadValue(ParseError):
    """A NaN or infinite number in the payload."""


@dataclass(frozen=True)
class MxtpHeader:
    """The 24-byte MXTP header (note §1.2). `time_code_ms`: ms since the recording start."""

    message_type: str
    sample_counter: int
    datagram_counter: int
    item_count: int
    time_code_ms: int
    character_id: int
    body_segment_count: int
    prop_count: int
    finger_segment_count: int
    payload_size: int

    @property
    def is_last(self) -> bool:
        return bool(self.datagram_counter & LAST_DATAGRAM_BIT)

    @property
    def part_index(self) -> int:
        return self.datagram_counter & 0x7F


@dataclass(frozen=True)
class Datagram:
    """One parsed datagram: header and the raw payload (its items, not yet decoded)."""

    header: MxtpHeader
    payload: bytes


@dataclass(frozen=True)
class UnknownMessage:
    message_type: str


@dataclass(frozen=True)
class PoseMessage:
    """Types 01/02. `orientation_xyzw` is None for 01 (Euler in `euler_deg`, order undocumented)."""

    segment_ids: np.ndarray
    position: np.ndarray
    orientation_xyzw: np.ndarray | None
    euler_deg: np.ndarray | None = None


@dataclass(frozen=True)
class LinearKinematicsMessage:
    """Type 21: origin position (m), velocity (m/s), acceleration (m/s^2), world Z-up."""

    segment_ids: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray


@dataclass(frozen=True)
class AngularKinematicsMessage:
    """Type 22: orientation (xyzw), angular velocity (rad/s), angular acceleration (rad/s^2), world."""

    segment_ids: np.ndarray
    orientation_xyzw: np.ndarray
    angular_velocity: np.ndarray
    angular_acceleration: np.ndarray


@dataclass(frozen=True)
class TrackerMessage:
    """Type 23 (per tracker): sensor orientation (sensor -> world, xyzw), free acceleration
    (world, gravity removed, m/s^2), magnetic field (sensor, a.u.); the 68-byte form also has the
    sensor-frame acceleration (m/s^2) and angular velocity (rad/s), else those are None."""

    segment_ids: np.ndarray
    orientation_xyzw: np.ndarray
    free_acceleration: np.ndarray
    acceleration: np.ndarray | None
    angular_velocity: np.ndarray | None
    magnetic_field: np.ndarray


@dataclass(frozen=True)
class CenterOfMassMessage:
    """Type 24: whole-body CoM position (m) [, velocity (m/s), acceleration (m/s^2)], world."""

    position: np.ndarray
    velocity: np.ndarray | None
    acceleration: np.ndarray | None


@dataclass(frozen=True)
class TimeCodeMessage:
    """Type 25: the MVN time code string "HH:MM:SS.mmm"."""

    text: str


Message = (PoseMessage | LinearKinematicsMessage | AngularKinematicsMessage | TrackerMessage
           | CenterOfMassMessage | TimeCodeMessage | UnknownMessage)


@dataclass(frozen=True)
class ScaleMessage:
    """Type 13 (note §1.5), merged over its datagrams: `segment_origins` {segment name: (3,) m,
    world Z-up, MVN's reference pose (every orientation identity)}; `points` {(segment id,
    point id): (point name, flags, (3,) m from the segment origin, segment frame)}."""

    segment_origins: dict
    points: dict

    def merged(self, other: "ScaleMessage") -> "ScaleMessage":
        return ScaleMessage({**self.segment_origins, **other.segment_origins}, {**self.points, **other.points})


def _string(p: bytes, off: int, what: str) -> tuple[str, int]:
    if off + 4 > len(p):
        raise BadItems(f"{what}: string length beyond the payload")
    (n,) = struct.unpack_from(">i", p, off)
    if n < 0 or off + 4 + n > len(p):
        raise BadItems(f"{what}: string length {n} beyond the payload")
    try:
        return p[off + 4:off + 4 + n].decode("utf-8"), off + 4 + n
    except UnicodeDecodeError:
        raise BadItems(f"{what}: string is not UTF-8") from None


def _floats3(p: bytes, off: int, what: str) -> tuple[np.ndarray, int]:
    if off + 12 > len(p):
        raise TruncatedDatagram(f"{what}: 3 floats beyond the payload")
    v = np.array(struct.unpack_from(">3f", p, off), dtype=float)
    if not np.all(np.isfinite(v)):
        raise BadValue(f"{what}: NaN or infinite value")
    return v, off + 12


def decode_scale(dgram: Datagram) -> ScaleMessage:
    """Type 13: `i32 S`, S x (string segment name, 3 f32 origin), then (if the payload goes on)
    `i32 P`, P x (u16 segment id, u16 point id, string name, u32 flags, 3 f32 position); strings
    are an i32 byte length + UTF-8 (note §1.1). Tolerant as the note advises: the point list may
    be absent (the first datagram carries the segments, the next ones the points) and a point
    with segment id 0xFFFF (a negative i16) ends it. Raises ParseError only."""
    p = dgram.payload
    if dgram.header.message_type != "13":
        raise BadHeader(f"type {dgram.header.message_type} is not a scaling message")
    if len(p) < 4:
        raise TruncatedDatagram("type 13: payload shorter than the segment count")
    (n_seg,) = struct.unpack_from(">i", p, 0)
    if n_seg < 0 or n_seg > 255:
        raise BadItems(f"type 13: segment count {n_seg} outside 0..255")
    off, origins = 4, {}
    for k in range(n_seg):
        name, off = _string(p, off, f"type 13 segment {k}")
        origins[name], off = _floats3(p, off, f"type 13 segment {name!r}")
    points = {}
    if off + 4 <= len(p):
        (n_pts,) = struct.unpack_from(">i", p, off)
        off += 4
        if n_pts < 0 or n_pts > 65535:
            raise BadItems(f"type 13: point count {n_pts} outside 0..65535")
        for k in range(n_pts):
            if off + 4 > len(p):
                raise TruncatedDatagram(f"type 13: point {k} beyond the payload")
            seg_id, point_id = struct.unpack_from(">HH", p, off)
            if seg_id == 0xFFFF:
                break
            name, off = _string(p, off + 4, f"type 13 point {k}")
            if off + 4 > len(p):
                raise TruncatedDatagram(f"type 13: point {name!r} flags beyond the payload")
            (flags,) = struct.unpack_from(">I", p, off)
            pos, off = _floats3(p, off + 4, f"type 13 point {name!r}")
            points[(int(seg_id), int(point_id))] = (name, int(flags), pos)
    return ScaleMessage(origins, points)


# --------------------------------------------------------------------------------- parsing
def parse_datagram(data: bytes) -> Datagram:
    """Split one datagram into header and payload (note §1.2): raises ParseError only."""
    if len(data) < HEADER_SIZE:
        raise TruncatedDatagram(f"datagram of {len(data)} bytes is shorter than the 24-byte header")
    (ident, sample, dgram, items, tc, char, nbody, nprop, nfinger, _reserved, psize) = HEADER.unpack_from(data)
    if ident[:4] != b"MXTP" or not (48 <= ident[4] <= 57 and 48 <= ident[5] <= 57):
        raise BadHeader(f"header ID string {ident!r} is not MXTP + 2 digits")
    mtype = ident[4:6].decode("ascii")
    available = len(data) - HEADER_SIZE
    if psize == 0:  # MVN <= 2018 header: no payload size (note §1.2 parser rule)
        psize = available
    elif psize > available:
        raise TruncatedDatagram(f"type {mtype}: payload_size {psize} but only {available} bytes after the header")
    header = MxtpHeader(mtype, sample, dgram, items, tc, char, nbody, nprop, nfinger, psize)
    return Datagram(header, bytes(data[HEADER_SIZE:HEADER_SIZE + psize]))


def item_size(header: MxtpHeader) -> int:
    """Bytes per item, checked against the type's allowed sizes (note §1.4)."""
    sizes = ITEM_SIZES[header.message_type]
    if header.message_type in ("24", "25"):
        if header.payload_size not in sizes:
            raise BadItems(f"type {header.message_type}: payload_size {header.payload_size} not in {sizes}")
        return header.payload_size
    if header.item_count == 0:
        if header.payload_size != 0:
            raise BadItems(f"type {header.message_type}: item_count 0 but payload_size {header.payload_size}")
        return sizes[0]
    size, rest = divmod(header.payload_size, header.item_count)
    if rest or size not in sizes:
        raise BadItems(f"type {header.message_type}: payload_size {header.payload_size} / item_count "
                       f"{header.item_count} is not an item size {sizes}")
    return size


# Speed (2026-12-17): a 240 Hz frame is 6 datagrams, decoded in the ingestion's receive thread
# (in the one-process deployment, ahead of human_state and the estimator). Each numpy call costs
# 2-5 us on this machine whatever the size of these (23, 10) arrays, so the checks below take
# as few calls as they can: array methods (not the np.all / np.any wrappers), one dtype per item
# size, and no np.errstate (5 us) around the cast (see _records).
_RECORD_DTYPES: dict[int, np.dtype] = {}
_WXYZ_TO_XYZW = np.array([1, 2, 3, 0])


def _record_dtype(n_floats: int) -> np.dtype:
    dt = _RECORD_DTYPES.get(n_floats)
    if dt is None:
        dt = _RECORD_DTYPES[n_floats] = np.dtype([("id", ">i4"), ("f", ">f4", (n_floats,))])
    return dt


def _nonfinite(raw: np.ndarray) -> np.ndarray:
    """NaN / Inf of big-endian float32 values, on their bits (exponent all ones): checked before
    the cast to float64, so that the cast never meets one (a signalling NaN would raise numpy's
    "invalid value" warning)."""
    return (raw.view(">u4") & 0x7F800000) == 0x7F800000


def _records(payload: bytes, n_items: int, n_floats: int) -> tuple[np.ndarray, np.ndarray]:
    rec = np.frombuffer(payload, dtype=_record_dtype(n_floats), count=n_items)
    ids = rec["id"].astype(np.int64)
    raw = rec["f"]
    nonfinite = _nonfinite(raw)
    if nonfinite.any():
        bad = int(np.argwhere(nonfinite)[0][0])
        raise BadValue(f"item {bad} (segment id {ids[bad]}) has a NaN or infinite value")
    vals = raw.astype(np.float64)
    if len(ids) and (ids.min() < 1 or ids.max() > 255):
        bad = int(np.argwhere((ids < 1) | (ids > 255))[0][0])
        raise BadItems(f"item {bad}: segment id {ids[bad]} outside 1..255")
    return ids, vals


def normalize_quaternions_wxyz(q_wxyz: np.ndarray, tolerance: float, what: str) -> np.ndarray:
    """Unit quaternions in **xyzw** order from w-first ones; |norm - 1| > tolerance -> BadQuaternion."""
    norms = np.sqrt((q_wxyz * q_wxyz).sum(axis=1))
    bad = np.abs(norms - 1.0) > tolerance
    if bad.any():
        k = int(np.argmax(bad))
        raise BadQuaternion(f"{what} item {k}: quaternion norm {norms[k]:.6g} differs from 1 by more than {tolerance}")
    return (q_wxyz / norms[:, None])[:, _WXYZ_TO_XYZW]


def decode_message(dgram: Datagram, quat_tolerance: float = 1e-3) -> Message:
    """Decode the payload items of one datagram (note §1.5); raises ParseError only."""
    h = dgram.header
    t = h.message_type
    if t not in ITEM_SIZES:
        return UnknownMessage(t)
    size = item_size(h)
    n = h.item_count
    p = dgram.payload
    what = f"type {t}"
    if t == "02":
        ids, v = _records(p, n, 7)
        return PoseMessage(ids, v[:, 0:3], normalize_quaternions_wxyz(v[:, 3:7], quat_tolerance, what))
    if t == "01":
        ids, v = _records(p, n, 6)
        y = v[:, 0:3] / 100.0
        return PoseMessage(ids, np.column_stack([y[:, 2], y[:, 0], y[:, 1]]), None, v[:, 3:6])
    if t == "21":
        ids, v = _records(p, n, 9)
        return LinearKinematicsMessage(ids, v[:, 0:3], v[:, 3:6], v[:, 6:9])
    if t == "22":
        ids, v = _records(p, n, 10)
        return AngularKinematicsMessage(ids, normalize_quaternions_wxyz(v[:, 0:4], quat_tolerance, what),
                                        v[:, 4:7], v[:, 7:10])
    if t == "23":
        nf = (size - 4) // 4
        ids, v = _records(p, n, nf)
        q = normalize_quaternions_wxyz(v[:, 0:4], quat_tolerance, what)
        if nf == 16:
            return TrackerMessage(ids, q, v[:, 4:7], v[:, 7:10], v[:, 10:13], v[:, 13:16])
        return TrackerMessage(ids, q, v[:, 4:7], None, None, v[:, 7:10])
    if t == "24":
        raw = np.frombuffer(p, dtype=">f4")
        if _nonfinite(raw).any():
            raise BadValue("type 24: centre of mass has a NaN or infinite value")
        v = raw.astype(np.float64)
        if len(v) == 9:
            return CenterOfMassMessage(v[0:3], v[3:6], v[6:9])
        return CenterOfMassMessage(v[0:3], None, None)
    # t == "25"
    (length,) = struct.unpack_from(">i", p)
    if length != 12:
        raise BadItems(f"type 25: time code string length {length}, expected 12")
    try:
        text = p[4:16].decode("ascii")
    except UnicodeDecodeError:
        raise BadItems("type 25: time code is not ASCII") from None
    return TimeCodeMessage(text)


def parse_time_code(text: str) -> float:
    """Seconds of day of a type-25 time code "HH:MM:SS.mmm" (note §1.5); BadItems if malformed."""
    try:
        hh, mm, rest = text.split(":")
        ss, ms = rest.split(".")
        h, m, s, f = int(hh), int(mm), int(ss), int(ms)
    except ValueError:
        raise BadItems(f"type 25: time code {text!r} is not HH:MM:SS.mmm") from None
    if not (0 <= h < 24 and 0 <= m < 60 and 0 <= s < 61 and 0 <= f < 1000):
        raise BadItems(f"type 25: time code {text!r} out of range")
    return h * 3600.0 + m * 60.0 + s + f / 1000.0


# --------------------------------------------------------------------------------- encoding
def encode_datagrams(message_type: str, sample_counter: int, time_code_ms: int, items: Sequence[bytes],
                     character_id: int = 0, body_segment_count: int = 23, prop_count: int = 0,
                     finger_segment_count: int = 0, max_items: int | None = None) -> list[bytes]:
    """Header + items of one message, split over datagrams of at most `max_items` items."""
    if len(message_type) != 2 or not message_type.isdigit():
        raise ValueError(f"message_type {message_type!r} must be 2 digits")
    step = max_items or max(len(items), 1)
    chunks = [items[i:i + step] for i in range(0, len(items), step)] or [[]]
    if len(chunks) > 128:
        raise ValueError(f"{len(chunks)} parts: at most 128 datagrams per sample")
    out = []
    for k, chunk in enumerate(chunks):
        payload = b"".join(chunk)
        counter = k | (LAST_DATAGRAM_BIT if k == len(chunks) - 1 else 0)
        n_items = len(chunk) if message_type not in ("24", "25") else 1
        out.append(HEADER.pack(b"MXTP" + message_type.encode(), sample_counter & 0xFFFFFFFF, counter,
                               n_items, time_code_ms & 0xFFFFFFFF, character_id, body_segment_count,
                               prop_count, finger_segment_count, 0, len(payload)) + payload)
    return out


def _pack_items(ids: Sequence[int], *columns: np.ndarray) -> list[bytes]:
    vals = np.column_stack([np.asarray(c, dtype=float).reshape(len(ids), -1) for c in columns])
    dt = np.dtype([("id", ">i4"), ("f", ">f4", (vals.shape[1],))])
    rec = np.empty(len(ids), dtype=dt)
    rec["id"] = ids
    rec["f"] = vals
    raw = rec.tobytes()
    size = dt.itemsize
    return [raw[i * size:(i + 1) * size] for i in range(len(ids))]


def _wxyz(q_xyzw: np.ndarray) -> np.ndarray:
    q = np.asarray(q_xyzw, dtype=float).reshape(-1, 4)
    return q[:, [3, 0, 1, 2]]


def encode_pose_quaternion(sample_counter: int, time_code_ms: int, segment_ids, position, orientation_xyzw,
                           **kw) -> list[bytes]:
    """Type 02: position (m) and orientation (xyzw in, w-first on the wire)."""
    return encode_datagrams("02", sample_counter, time_code_ms,
                            _pack_items(segment_ids, position, _wxyz(orientation_xyzw)), **kw)


def encode_pose_euler(sample_counter: int, time_code_ms: int, segment_ids, position_zup, euler_deg,
                      **kw) -> list[bytes]:
    """Type 01: Z-up position (m) converted to Y-up cm (inverse of note §1.5), Euler (deg) as given."""
    p = np.asarray(position_zup, dtype=float).reshape(-1, 3) * 100.0
    yup = np.column_stack([p[:, 1], p[:, 2], p[:, 0]])
    return encode_datagrams("01", sample_counter, time_code_ms, _pack_items(segment_ids, yup, euler_deg), **kw)


def encode_linear_kinematics(sample_counter: int, time_code_ms: int, segment_ids, position, velocity,
                             acceleration, **kw) -> list[bytes]:
    """Type 21: world position (m), velocity (m/s), acceleration (m/s^2)."""
    return encode_datagrams("21", sample_counter, time_code_ms,
                            _pack_items(segment_ids, position, velocity, acceleration), **kw)


def encode_angular_kinematics(sample_counter: int, time_code_ms: int, segment_ids, orientation_xyzw,
                              angular_velocity, angular_acceleration, **kw) -> list[bytes]:
    """Type 22: orientation (xyzw), angular velocity (rad/s), angular acceleration (rad/s^2), world."""
    return encode_datagrams("22", sample_counter, time_code_ms,
                            _pack_items(segment_ids, _wxyz(orientation_xyzw), angular_velocity,
                                        angular_acceleration), **kw)


def encode_tracker_kinematics(sample_counter: int, time_code_ms: int, segment_ids, orientation_xyzw,
                              free_acceleration, magnetic_field, acceleration=None, angular_velocity=None,
                              **kw) -> list[bytes]:
    """Type 23: 68-byte items when `acceleration` and `angular_velocity` are given, else 44-byte."""
    cols = [_wxyz(orientation_xyzw), free_acceleration]
    if acceleration is not None and angular_velocity is not None:
        cols += [acceleration, angular_velocity]
    cols.append(magnetic_field)
    return encode_datagrams("23", sample_counter, time_code_ms, _pack_items(segment_ids, *cols), **kw)


def encode_center_of_mass(sample_counter: int, time_code_ms: int, position, velocity=None, acceleration=None,
                          **kw) -> list[bytes]:
    """Type 24: 12-byte (position) or 36-byte (position, velocity, acceleration) item."""
    vals = [position] if velocity is None else [position, velocity, acceleration]
    raw = np.concatenate([np.asarray(v, dtype=float).ravel() for v in vals]).astype(">f4").tobytes()
    kw.pop("max_items", None)
    return encode_datagrams("24", sample_counter, time_code_ms, [raw], **kw)


def format_time_code(seconds: float) -> str:
    """"HH:MM:SS.mmm" of a time in seconds (modulo one day)."""
    ms_total = int(round(seconds * 1000.0)) % (24 * 3600 * 1000)
    h, rem = divmod(ms_total, 3600_000)
    m, rem = divmod(rem, 60_000)
    s, ms = divmod(rem, 1000)
    return f"{h:02d}:{m:02d}:{s:02d}.{ms:03d}"


def encode_time_code(sample_counter: int, time_code_ms: int, text: str, **kw) -> list[bytes]:
    """Type 25: int32 length 12 + "HH:MM:SS.mmm"."""
    raw = text.encode("ascii")
    if len(raw) != 12:
        raise ValueError(f"time code {text!r} must be 12 characters HH:MM:SS.mmm")
    kw.pop("max_items", None)
    return encode_datagrams("25", sample_counter, time_code_ms, [struct.pack(">i", 12) + raw], **kw)


def _string_bytes(text: str) -> bytes:
    raw = text.encode("utf-8")
    return struct.pack(">i", len(raw)) + raw


def encode_scale(sample_counter: int, time_code_ms: int, segment_origins: dict, points: Sequence[tuple],
                 points_per_datagram: int = 40, **kw) -> list[bytes]:
    """Type 13 as MVN sends it: one datagram with the segments (P = 0), then datagrams of at most
    `points_per_datagram` points (S = 0). `points`: (segment id, point id, name, flags, (3,) m)."""
    first = struct.pack(">i", len(segment_origins)) + b"".join(
        _string_bytes(n) + struct.pack(">3f", *np.asarray(v, dtype=float)) for n, v in segment_origins.items())
    out = encode_datagrams("13", sample_counter, time_code_ms, [first + struct.pack(">i", 0)], **kw)
    for i in range(0, len(points), points_per_datagram):
        chunk = points[i:i + points_per_datagram]
        body = struct.pack(">ii", 0, len(chunk)) + b"".join(
            struct.pack(">HH", sid, pid) + _string_bytes(name) + struct.pack(">I", flags)
            + struct.pack(">3f", *np.asarray(pos, dtype=float)) for sid, pid, name, flags, pos in chunk)
        out += encode_datagrams("13", sample_counter, time_code_ms, [body], **kw)
    return out

"""rosbags' CDR bytes of messages that repeat a template except for some numbers (one concept:
serializing a session's output messages without rebuilding them).

The re-estimation writes six messages per frame whose strings and sequence lengths never change
within a session (joint, link and area names, frames, mode...): only the stamp and the numbers
do. rosbags serializes every string of every message again (measured: 0.12-0.23 ms per
JointState / JointTorques / LinkWrenches with 48-49 names, 1.0 ms of the 6 messages per frame at
load ~5, the largest single cost of writing the bag). `FixedLayout` serializes the *template* once
with rosbags (`typestore.serialize`), finds where each varying field's bytes are in it by
serializing the template again with that field changed (the bytes that differ; so the offsets,
alignment and padding are rosbags' own, no CDR rule is re-implemented here), checks that filling
the slots reproduces rosbags' bytes exactly (the template's values and random ones), and then
builds each message's bytes as the template with the numbers written in: the same bytes as
`typestore.serialize` of the same message (deterministic: zeroed padding, exact length).

`LayoutError` when a field cannot be placed (a changed value moves other bytes: a string, a
sequence length): the caller serializes with rosbags instead.
"""
from __future__ import annotations

import copy
import struct

import numpy as np

from .typestore import exo_typestore

# CDR primitive -> (numpy dtype, struct format), little endian (the bags' CDR)
_DTYPES = {"float64": ("<f8", "<d"), "float32": ("<f4", "<f"), "int32": ("<i4", "<i"), "uint32": ("<u4", "<I"),
           "int64": ("<i8", "<q"), "uint64": ("<u8", "<Q"), "int16": ("<i2", "<h"), "uint16": ("<u2", "<H"),
           "int8": ("<i1", "<b"), "uint8": ("<u1", "<B")}


_STRUCT = dict(_DTYPES.values())


class LayoutError(ValueError):
    """The message cannot be written by filling a fixed template (see the module docstring)."""


def _field_type(store, msgtype: str, path: str) -> str:
    """The primitive type ('float64', 'uint32', ...) of the field (or sequence elements) at `path`."""
    from rosbags.interfaces import Nodetype

    t = msgtype
    parts = path.split(".")
    for k, name in enumerate(parts):
        fields = dict(store.fielddefs[t][1])
        if name not in fields:
            raise LayoutError(f"{msgtype}: no field {path!r}")
        kind, detail = fields[name]
        if kind == Nodetype.NAME:
            t = detail
            continue
        if k != len(parts) - 1:
            raise LayoutError(f"{msgtype}: {path!r} goes through a non-message field")
        if kind == Nodetype.BASE:
            return detail[0]
        sub = detail[0]
        if sub[0] != Nodetype.BASE:
            raise LayoutError(f"{msgtype}: {path!r} is a sequence of messages")
        return sub[1][0]
    raise LayoutError(f"{msgtype}: {path!r} is a message, not a number")


def _get(msg, path: str):
    for name in path.split("."):
        msg = getattr(msg, name)
    return msg


def _set(msg, path: str, value) -> None:
    *head, last = path.split(".")
    for name in head:
        msg = getattr(msg, name)
    setattr(msg, last, value)


class FixedLayout:
    """`encode(values)`: the rosbags CDR bytes of `template` with the fields `fields` set to
    `values` (one per entry, in order). An entry is a dotted path (``"torque"``,
    ``"header.stamp.sec"``: an array or a number) or a tuple of paths of adjacent numbers of one
    type (``("base_pose.position.x", ..., "base_acceleration.angular.z")``), given as one array."""

    def __init__(self, template, fields, typestore=None):
        self.store = typestore if typestore is not None else exo_typestore()
        self.msgtype = template.__msgtype__
        self.fields = tuple(f if isinstance(f, tuple) else (f,) for f in fields)
        self.template = self._serialize(template)
        self.slots = []  # (offset, nbytes, dtype, count, struct or None)
        for group in self.fields:
            places = [self._place(template, p) for p in group]
            dtypes = {p[2] for p in places}
            if len(dtypes) != 1:
                raise LayoutError(f"{self.msgtype}: {group} mix types {sorted(dtypes)}")
            for a, b in zip(places, places[1:]):
                if a[0] + a[1] != b[0]:
                    raise LayoutError(f"{self.msgtype}: {group} are not adjacent")
            off, dt = places[0][0], places[0][2]
            nbytes = sum(p[1] for p in places)
            count = nbytes // np.dtype(dt).itemsize
            single = len(group) == 1 and not isinstance(_get(template, group[0]), np.ndarray)
            self.slots.append((off, nbytes, dt, count, struct.Struct(_STRUCT[dt]) if single else None))
        self._check(template)

    def _serialize(self, msg) -> bytes:
        return bytes(self.store.serialize_cdr(msg, self.msgtype))

    def _place(self, template, path: str) -> tuple[int, int, str]:
        """(offset, bytes, dtype) of one field: where its bytes differ when its value changes."""
        dt = _DTYPES.get(_field_type(self.store, self.msgtype, path), (None,))[0]
        if dt is None:
            raise LayoutError(f"{self.msgtype}: {path!r} is not a number")
        value = _get(template, path)
        raw = np.ascontiguousarray(value, dtype=dt).tobytes()
        if not raw:
            raise LayoutError(f"{self.msgtype}: {path!r} is empty in the template")
        flipped = np.frombuffer(bytes(b ^ 0xFF for b in raw), dtype=dt)
        other = copy.deepcopy(template)
        _set(other, path, flipped.copy() if isinstance(value, np.ndarray) else flipped[0].item())
        b = self._serialize(other)
        if len(b) != len(self.template):
            raise LayoutError(f"{self.msgtype}: changing {path!r} changes the message length")
        diff = np.flatnonzero(np.frombuffer(b, np.uint8) != np.frombuffer(self.template, np.uint8))
        if len(diff) != len(raw) or diff[-1] - diff[0] + 1 != len(raw):
            raise LayoutError(f"{self.msgtype}: {path!r} is not one run of {len(raw)} bytes")
        return int(diff[0]), len(raw), dt

    def _check(self, template) -> None:
        """Filling the slots must give rosbags' bytes: the template's own values, random ones."""
        own = [self._values_of(template, g) for g in self.fields]
        if self.encode(own) != self.template:
            raise LayoutError(f"{self.msgtype}: the template's own values do not reproduce its bytes")
        rng = np.random.default_rng(0)
        other = copy.deepcopy(template)
        values = []
        for (off, nbytes, dt, count, _), group in zip(self.slots, self.fields):
            v = rng.normal(size=count) * 1e3 if np.dtype(dt).kind == "f" else rng.integers(0, 1 << 15, size=count)
            v = v.astype(dt)
            values.append(v if len(group) > 1 or isinstance(_get(template, group[0]), np.ndarray) else v[0].item())
            k = 0
            for p in group:  # a group's paths are numbers or fixed arrays, in byte order
                t = _get(template, p)
                size = t.size if isinstance(t, np.ndarray) else 1
                _set(other, p, v[k:k + size].copy() if isinstance(t, np.ndarray) else v[k].item())
                k += size
        if self.encode(values) != self._serialize(other):
            raise LayoutError(f"{self.msgtype}: filled slots differ from rosbags' serialization")

    @staticmethod
    def _values_of(msg, group):
        if len(group) == 1:
            return _get(msg, group[0])
        return np.concatenate([np.atleast_1d(_get(msg, p)) for p in group])

    def encode(self, values) -> bytes:
        """The message's CDR bytes (`values` as described in the class docstring; an array must
        have the template's length: LayoutError otherwise)."""
        buf = bytearray(self.template)
        for (off, nbytes, dt, count, st), v in zip(self.slots, values):
            if st is not None:
                st.pack_into(buf, off, v)
                continue
            a = np.ascontiguousarray(v, dtype=dt)
            if a.size != count:
                raise LayoutError(f"{self.msgtype}: {a.size} values for a slot of {count}")
            buf[off:off + nbytes] = a.tobytes()
        return bytes(buf)

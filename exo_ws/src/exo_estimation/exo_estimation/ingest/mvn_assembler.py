"""From a stream of MXTP datagrams to complete `MvnFrame`s (note §1.3, §1.8).

1. `Reassembler`: parts of one message (key: character, type, sample counter) stored by
   `datagram_counter & 0x7F`; complete when the part with bit 7 set and all lower indices are
   present; the items are concatenated in index order. A set is dropped (counted `incomplete`)
   when a newer sample counter of the same character and type arrives (`incomplete_splits`).
2. `FrameAssembler`: the messages of one sample (all enabled types, one datagram each per
   type) merged into an `MvnFrame`. The set of expected types is a parameter or, if empty,
   learned from the previous sample; a frame is emitted as soon as all expected types are in,
   or when the next sample starts if it has the learned set. A frame lacking an expected type, with a
   segment count other than 23 (poses), or bad segment IDs is dropped and counted, never
   half-published.
3. Sample counters are u32 and wrap: `counter_delta(new, old) = (new - old) mod 2^32`, read as
   forward when < 2^31. A forward jump > 1 between emitted frames counts the samples not
   emitted (lost on the wire or dropped as incomplete) in `gap_samples` (and one `gaps` event); a backward one is `out_of_order` and dropped. Nothing is interpolated.

`StreamStats` holds the counters published in the node's diagnostics.
"""
from __future__ import annotations

from dataclasses import dataclass, field, asdict
from typing import Iterable

import numpy as np

from exo_estimation.errors import ParseError
from exo_estimation.ingest import mvn_stream as mx
from exo_estimation.ingest.mvn_frame import MvnFrame
from exo_estimation.ingest.mvn_segments import N_SEGMENTS

WRAP = 1 << 32


def counter_delta(new: int, old: int) -> int:
    """Signed difference of two u32 sample counters, with wrap-around ((new - old) mod 2^32)."""
    d = (new - old) % WRAP
    return d if d < WRAP // 2 else d - WRAP


@dataclass
class StreamStats:
    datagrams: int = 0
    frames: int = 0
    parse_errors: int = 0          # all ParseErrors
    truncated: int = 0
    bad_quaternion: int = 0
    unknown_types: int = 0
    other_character: int = 0
    incomplete: int = 0            # frames dropped before completion (a type missing or invalid)
    incomplete_splits: int = 0     # split datagram sets abandoned (a part lost)
    wrong_segment_count: int = 0
    gaps: int = 0                  # gap events
    gap_samples: int = 0           # missing sample counters in total
    out_of_order: int = 0
    duplicates: int = 0
    last_error: str = ""
    unknown_type_ids: dict = field(default_factory=dict)

    def as_dict(self) -> dict:
        return asdict(self)


class Reassembler:
    """Datagram parts -> complete (header of the first part, concatenated payload, item count)."""

    def __init__(self, stats: StreamStats):
        self.stats = stats
        self._sets: dict[tuple[int, str], tuple[int, dict[int, mx.Datagram]]] = {}

    def push(self, dg: mx.Datagram) -> mx.Datagram | None:
        h = dg.header
        if h.datagram_counter == mx.LAST_DATAGRAM_BIT:
            self._sets.pop((h.character_id, h.message_type), None)
            return dg
        key = (h.character_id, h.message_type)
        sample, parts = self._sets.get(key, (h.sample_counter, {}))
        if sample != h.sample_counter:
            if counter_delta(h.sample_counter, sample) < 0:
                self.stats.out_of_order += 1
                return None
            self.stats.incomplete_splits += 1
            parts = {}
            sample = h.sample_counter
        parts[h.part_index] = dg
        self._sets[key] = (sample, parts)
        last = [i for i, p in parts.items() if p.header.is_last]
        if not last or any(i not in parts for i in range(last[0])):
            return None
        del self._sets[key]
        ordered = [parts[i] for i in range(last[0] + 1)]
        payload = b"".join(p.payload for p in ordered)
        items = sum(p.header.item_count for p in ordered)
        h0 = ordered[0].header
        header = mx.MxtpHeader(h0.message_type, h0.sample_counter, mx.LAST_DATAGRAM_BIT, items, h0.time_code_ms,
                               h0.character_id, h0.body_segment_count, h0.prop_count, h0.finger_segment_count,
                               len(payload))
        return mx.Datagram(header, payload)


def _order(ids: np.ndarray, what: str, body: bool = False) -> np.ndarray:
    """Indices of the items sorted by segment ID; BadItems on duplicate IDs. With `body`, only the
    body segments (IDs 1..23; props 24.. and fingers are left out, note §1.6), which must be
    exactly 1..23 (else WrongSegmentCount)."""
    rows = np.flatnonzero(ids <= N_SEGMENTS) if body else np.arange(len(ids))
    order = rows[np.argsort(ids[rows], kind="stable")]
    sorted_ids = ids[order]
    if len(sorted_ids) > 1 and np.any(np.diff(sorted_ids) == 0):
        raise mx.BadItems(f"{what}: duplicate segment ids")
    if body and not np.array_equal(sorted_ids, np.arange(1, N_SEGMENTS + 1)):
        raise WrongSegmentCount(f"{what}: body segment ids {sorted_ids.tolist()} are not 1..{N_SEGMENTS}")
    return order


class WrongSegmentCount(ParseError):
    """A body-segment message without exactly the 23 segments 1..23."""


class FrameAssembler:
    """Feed raw datagrams with `push(bytes)`; get complete `MvnFrame`s back (list, maybe empty)."""

    def __init__(self, expected_types: Iterable[str] = (), character_id: int = 0, quat_tolerance: float = 1e-3):
        self.stats = StreamStats()
        self.character_id = character_id
        self.quat_tolerance = quat_tolerance
        self.expected = set(expected_types)
        self._learn = not self.expected
        self._reasm = Reassembler(self.stats)
        self._pending: dict[str, object] = {}
        self._pending_sample: int | None = None
        self._pending_tc = 0
        self._pending_bad = False
        self._last_emitted: int | None = None

    # ------------------------------------------------------------------------------------
    def push(self, data: bytes) -> list[MvnFrame]:
        """One received datagram; never raises on bad bytes (errors are counted in `stats`)."""
        st = self.stats
        st.datagrams += 1
        try:
            dg = mx.parse_datagram(data)
        except ParseError as exc:
            self._count_error(exc)
            return []
        h = dg.header
        if h.character_id != self.character_id:
            st.other_character += 1
            return []
        if h.message_type not in mx.ITEM_SIZES:
            st.unknown_types += 1
            st.unknown_type_ids[h.message_type] = st.unknown_type_ids.get(h.message_type, 0) + 1
            return []
        out: list[MvnFrame] = []
        if self._pending_sample is not None and h.sample_counter != self._pending_sample:
            d = counter_delta(h.sample_counter, self._pending_sample)
            if d < 0:
                st.out_of_order += 1
                return []
            out += self._finish(force=True)
        if self._pending_sample is None:
            if self._last_emitted is not None:
                d = counter_delta(h.sample_counter, self._last_emitted)
                if d <= 0:
                    if d == 0:
                        st.duplicates += 1
                        if self._learn:  # the first sample may have been caught midway
                            self.expected.add(h.message_type)
                    else:
                        st.out_of_order += 1
                    return out
            self._pending_sample = h.sample_counter
            self._pending_tc = h.time_code_ms
        dg = self._reasm.push(dg)
        if dg is None:
            return out
        try:
            msg = mx.decode_message(dg, self.quat_tolerance)
        except ParseError as exc:
            self._count_error(exc)
            self._pending_bad = True
            return out
        if dg.header.message_type in self._pending:
            st.duplicates += 1
            return out
        self._pending[dg.header.message_type] = msg
        if self.expected and self.expected <= set(self._pending):
            out += self._finish(force=False)
        return out

    def flush(self) -> list[MvnFrame]:
        """Emit the pending sample if it is complete (end of a file or stream)."""
        return self._finish(force=True)

    # ------------------------------------------------------------------------------------
    def _count_error(self, exc: ParseError) -> None:
        st = self.stats
        st.parse_errors += 1
        st.last_error = str(exc)
        if isinstance(exc, mx.TruncatedDatagram):
            st.truncated += 1
        elif isinstance(exc, mx.BadQuaternion):
            st.bad_quaternion += 1
        elif isinstance(exc, WrongSegmentCount):
            st.wrong_segment_count += 1

    def _finish(self, force: bool) -> list[MvnFrame]:
        pending, sample, bad = self._pending, self._pending_sample, self._pending_bad
        self._pending, self._pending_sample, self._pending_bad = {}, None, False
        if sample is None:
            return []
        if self._learn and not bad and pending:
            if not self.expected or set(pending) >= self.expected:
                self.expected = set(pending)
        if bad or not pending or not self.expected <= set(pending):
            self.stats.incomplete += 1
            return []
        try:
            frame = build_frame(sample, self._pending_tc, pending, self.character_id)
        except ParseError as exc:
            self._count_error(exc)
            self.stats.incomplete += 1
            return []
        if self._last_emitted is not None:
            d = counter_delta(sample, self._last_emitted)
            if d > 1:
                self.stats.gaps += 1
                self.stats.gap_samples += d - 1
        self._last_emitted = sample
        self.stats.frames += 1
        return [frame]


def build_frame(sample: int, time_code_ms: int, messages: dict, character_id: int = 0) -> MvnFrame:
    """Merge decoded messages of one sample into an MvnFrame; segment arrays sorted by ID 1..23."""
    ids = np.arange(1, N_SEGMENTS + 1)
    f = MvnFrame(sample_counter=sample, time_code_ms=time_code_ms, segment_ids=ids, character_id=character_id,
                 message_types=tuple(sorted(messages)))
    pose = messages.get("02") or messages.get("01")
    if pose is not None:
        o = _order(pose.segment_ids, f"type {'02' if '02' in messages else '01'}", body=True)
        f.position = pose.position[o]
        if pose.orientation_xyzw is not None:
            f.orientation_xyzw = pose.orientation_xyzw[o]
    lin = messages.get("21")
    if lin is not None:
        o = _order(lin.segment_ids, "type 21", body=True)
        f.velocity, f.acceleration = lin.velocity[o], lin.acceleration[o]
        if f.position is None:
            f.position = lin.position[o]
    ang = messages.get("22")
    if ang is not None:
        o = _order(ang.segment_ids, "type 22", body=True)
        f.angular_velocity, f.angular_acceleration = ang.angular_velocity[o], ang.angular_acceleration[o]
        if f.orientation_xyzw is None:
            f.orientation_xyzw = ang.orientation_xyzw[o]
    trk = messages.get("23")
    if trk is not None:
        o = _order(trk.segment_ids, "type 23")
        if np.any(trk.segment_ids > N_SEGMENTS):
            raise mx.BadItems(f"type 23: tracker segment ids {trk.segment_ids.tolist()} outside 1..{N_SEGMENTS}")
        f.tracker_segment_ids = trk.segment_ids[o]
        f.tracker_orientation_xyzw = trk.orientation_xyzw[o]
        f.tracker_free_acceleration = trk.free_acceleration[o]
        f.tracker_magnetic_field = trk.magnetic_field[o]
        if trk.acceleration is not None:
            f.tracker_acceleration = trk.acceleration[o]
            f.tracker_angular_velocity = trk.angular_velocity[o]
    com = messages.get("24")
    if com is not None:
        f.com_position, f.com_velocity, f.com_acceleration = com.position, com.velocity, com.acceleration
    tc = messages.get("25")
    if tc is not None:
        mx.parse_time_code(tc.text)
        f.time_code = tc.text
    return f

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
   emitted (lost on the wire or dropped as incomplete) in `gap_samples` (and one `gaps` event); a
   backward one within the reorder window is `out_of_order` and dropped. Nothing is interpolated.
4. Streams that restart or lie (`ContinuityRule`): the counter of a datagram is compared with the
   newest counter of the current stream and the receive time since its last datagram:
   - more than `reorder_window` (16) samples **behind**: MVN restarted (it resets the counter
     when a recording starts): a new stream begins with this datagram, at once, counted once in
     `stream_restarts` (`last_stream_event` says from which counter to which); the previous
     stream's complete pending sample is emitted first;
   - **ahead** by more than the window plus what the elapsed receive time explains at twice the
     highest MVN rate (`max(rate_hz, 240)` Hz): the datagram starts a *candidate* stream, which
     never blocks the current one. If `confirm_frames` (3) complete frames follow it in sequence
     before the current stream advances by as many samples, the stream follows it
     (`counter_jumps`, the held frames are emitted); otherwise it is ignored
     (`rejected_counters`, `rejected_frames`): a forged datagram, or a stray one of an old stream.
   Before this rule, one datagram with a counter 8 s ahead made every real frame `out_of_order`
   until the real counter caught up (unbounded for an MVN restart); now a forged datagram costs
   no real frame and a restart none either.
5. Type 13 (scaling: the subject's segment origins and points, sent when MVN sets up the
   character, split at the application level over several datagrams) is decoded outside the
   sample machinery and merged into `scale` (`mvn_stream.ScaleMessage`; model/mvn_subject.py
   builds the subject's model from it).

`StreamStats` holds the counters published in the node's diagnostics.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field, asdict
from typing import Iterable

import numpy as np

from exo_estimation.errors import ParseError
from exo_estimation.ingest import mvn_stream as mx
from exo_estimation.ingest.mvn_frame import MvnFrame
from exo_estimation.ingest.mvn_segments import BODY_SEGMENT_IDS, N_SEGMENTS

WRAP = 1 << 32
#: samples a counter may be behind the stream's newest and still be a late datagram of it
REORDER_WINDOW = 16
#: frames a far-ahead counter must be followed by (in sequence) before the stream follows it
CONFIRM_FRAMES = 3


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
    stream_restarts: int = 0       # backward counter jumps beyond the reorder window: a new stream
    counter_jumps: int = 0         # far-ahead counters confirmed by the following frames: followed
    rejected_counters: int = 0     # far-ahead counters not confirmed: ignored (a forged or stray datagram)
    rejected_frames: int = 0       # samples of those counters
    scale_messages: int = 0        # type-13 (scaling) datagrams decoded
    last_stream_event: str = ""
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


@dataclass(frozen=True)
class ContinuityRule:
    """Where a datagram's sample counter puts it (module docstring, "Streams that restart or lie").

    With `d` = counter_delta(counter, newest counter of the stream) and `dt` the receive time
    since the stream's last datagram (s):
    - "same": `-window <= d <= window + max_rate_hz * dt` (late, repeated, next, or a gap the
      elapsed time can explain);
    - "restart": `d < -window` (MVN restarted: a new stream, at once);
    - "ahead": further ahead than the time can explain (a forged datagram, or the counter of a
      stream that really jumped: followed once `confirm_frames` frames continue from it)."""

    window: int = REORDER_WINDOW
    max_rate_hz: float = 480.0
    confirm_frames: int = CONFIRM_FRAMES

    def classify(self, d: int, dt: float) -> str:
        if d < -self.window:
            return "restart"
        if d <= self.window + self.max_rate_hz * max(dt, 0.0):
            return "same"
        return "ahead"


_IDENTITY: dict[int, np.ndarray] = {}


def _identity(n: int) -> np.ndarray:
    rows = _IDENTITY.get(n)
    if rows is None:
        rows = _IDENTITY[n] = np.arange(n)
        rows.setflags(write=False)
    return rows


def _order(ids: np.ndarray, what: str, body: bool = False) -> np.ndarray:
    """Indices of the items sorted by segment ID; BadItems on duplicate IDs. With `body`, only the
    body segments (IDs 1..23; props 24.. and fingers are left out, note §1.6), which must be
    exactly 1..23 (else WrongSegmentCount). Items already in order (MVN sends them so) are
    recognized by one comparison instead of a sort (2026-12-17: 4 message types x 5 numpy calls a
    frame); the indices are then 0..n-1, and indexing with them copies, as before."""
    if body:
        if len(ids) == N_SEGMENTS and (ids == BODY_SEGMENT_IDS).all():
            return _identity(N_SEGMENTS)
    elif len(ids) < 2 or (ids[1:] > ids[:-1]).all():
        return _identity(len(ids))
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


class _SampleStream:
    """One stream of consecutive sample counters: the pending sample, reassembly, the last emitted
    counter (steps 3-7 of the module docstring). `ref`/`t_ref`: the newest counter seen and the
    receive time of its latest datagram (what the continuity rule compares with)."""

    def __init__(self, owner: "FrameAssembler"):
        self.owner = owner
        self.reasm = Reassembler(owner.stats)
        self.pending: dict[str, object] = {}
        self.pending_sample: int | None = None
        self.pending_tc = 0
        self.pending_bad = False
        self.last_emitted: int | None = None
        self.ref: int | None = None
        self.t_ref = 0.0
        self.held: list[MvnFrame] = []   # a candidate stream's frames, until it is confirmed

    def see(self, counter: int, now: float) -> None:
        if self.ref is None or counter_delta(counter, self.ref) > 0:
            self.ref = counter
        self.t_ref = now

    def push(self, dg: "mx.Datagram") -> list[MvnFrame]:
        own, st = self.owner, self.owner.stats
        h = dg.header
        out: list[MvnFrame] = []
        if self.pending_sample is not None and h.sample_counter != self.pending_sample:
            d = counter_delta(h.sample_counter, self.pending_sample)
            if d < 0:
                st.out_of_order += 1
                return []
            out += self.finish(force=True)
        if self.pending_sample is None:
            if self.last_emitted is not None:
                d = counter_delta(h.sample_counter, self.last_emitted)
                if d <= 0:
                    if d == 0:
                        st.duplicates += 1
                        if own._learn:  # the first sample may have been caught midway
                            own.expected.add(h.message_type)
                    else:
                        st.out_of_order += 1
                    return out
            self.pending_sample = h.sample_counter
            self.pending_tc = h.time_code_ms
        dg = self.reasm.push(dg)
        if dg is None:
            return out
        try:
            msg = mx.decode_message(dg, own.quat_tolerance)
        except ParseError as exc:
            own._count_error(exc)
            self.pending_bad = True
            return out
        if dg.header.message_type in self.pending:
            st.duplicates += 1
            return out
        self.pending[dg.header.message_type] = msg
        if own.expected and own.expected <= set(self.pending):
            out += self.finish(force=False)
        return out

    def finish(self, force: bool) -> list[MvnFrame]:
        own = self.owner
        pending, sample, bad = self.pending, self.pending_sample, self.pending_bad
        self.pending, self.pending_sample, self.pending_bad = {}, None, False
        if sample is None:
            return []
        if own._learn and not bad and pending:
            if not own.expected or set(pending) >= own.expected:
                own.expected = set(pending)
        if bad or not pending or not own.expected <= set(pending):
            own.stats.incomplete += 1
            return []
        try:
            frame = build_frame(sample, self.pending_tc, pending, own.character_id)
        except ParseError as exc:
            own._count_error(exc)
            own.stats.incomplete += 1
            return []
        if self.last_emitted is not None:
            d = counter_delta(sample, self.last_emitted)
            if d > 1:
                own.stats.gaps += 1
                own.stats.gap_samples += d - 1
        self.last_emitted = sample
        return [frame]


class FrameAssembler:
    """Feed raw datagrams with `push(bytes)`; get complete `MvnFrame`s back (list, maybe empty).

    `rate_hz`: the MVN output rate (the continuity rule allows the counter to advance at up to
    twice max(rate_hz, 240) per second of receive time); `reorder_window` (samples): how far back
    a counter may be and still be a late datagram of the same stream; `clock`: receive time (s)
    when `push` is not given `now`."""

    def __init__(self, expected_types: Iterable[str] = (), character_id: int = 0, quat_tolerance: float = 1e-3,
                 rate_hz: float = 240.0, reorder_window: int = REORDER_WINDOW, confirm_frames: int = CONFIRM_FRAMES,
                 clock=time.monotonic):
        self.stats = StreamStats()
        self.character_id = character_id
        self.quat_tolerance = quat_tolerance
        self.expected = set(expected_types)
        self._learn = not self.expected
        self.rule = ContinuityRule(int(reorder_window), 2.0 * max(float(rate_hz), 240.0), int(confirm_frames))
        self._clock = clock
        self._cur = _SampleStream(self)
        self._cand: _SampleStream | None = None
        self._cand_since: int | None = None   # the current stream's counter when the candidate appeared
        self.scale: "mx.ScaleMessage | None" = None  # the merged type-13 message once one arrives

    # ------------------------------------------------------------------------------------
    def push(self, data: bytes, now: float | None = None) -> list[MvnFrame]:
        """One received datagram (at receive time `now`, s); never raises on bad bytes (errors are
        counted in `stats`)."""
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
        if h.message_type == "13":
            self._scale(dg)
            return []
        if h.message_type not in mx.ITEM_SIZES:
            st.unknown_types += 1
            st.unknown_type_ids[h.message_type] = st.unknown_type_ids.get(h.message_type, 0) + 1
            return []
        now = self._clock() if now is None else float(now)
        n = h.sample_counter
        out: list[MvnFrame] = []
        cur = self._cur
        kind = "same" if cur.ref is None else self.rule.classify(counter_delta(n, cur.ref), now - cur.t_ref)
        if kind == "restart":
            out += cur.finish(force=True)
            st.stream_restarts += 1
            st.last_stream_event = f"stream restarted: sample counter {cur.ref} -> {n}"
            self._drop_candidate()
            cur = self._cur = _SampleStream(self)
            kind = "same"
        if kind == "same":
            cur.see(n, now)
            out += cur.push(dg)
            if self._cand is not None and counter_delta(cur.ref, self._cand_since) >= self.rule.confirm_frames:
                self._drop_candidate()
        else:  # far ahead of the current stream: a candidate until it is confirmed
            cand = self._cand
            if cand is None or self.rule.classify(counter_delta(n, cand.ref), now - cand.t_ref) != "same":
                self._drop_candidate()
                cand = self._cand = _SampleStream(self)
                self._cand_since = cur.ref
            cand.see(n, now)
            cand.held += cand.push(dg)
            if len(cand.held) >= self.rule.confirm_frames:
                out += cur.finish(force=True)
                st.counter_jumps += 1
                st.last_stream_event = (f"sample counter jumped {counter_delta(cand.held[0].sample_counter, cur.ref)} "
                                        f"samples ahead ({cur.ref} -> {cand.held[0].sample_counter}): followed")
                out += cand.held
                cand.held = []
                self._cur, self._cand = cand, None
        st.frames += len(out)
        return out

    def flush(self) -> list[MvnFrame]:
        """Emit the pending sample if it is complete (end of a file or stream)."""
        self._drop_candidate()
        out = self._cur.finish(force=True)
        self.stats.frames += len(out)
        return out

    # ------------------------------------------------------------------------------------
    def _drop_candidate(self) -> None:
        cand, self._cand = self._cand, None
        if cand is not None:
            self.stats.rejected_counters += 1
            self.stats.rejected_frames += len(cand.held) + (1 if cand.pending_sample is not None else 0)
            self.stats.last_stream_event = (f"ignored sample counter {cand.ref}: far ahead of the stream at "
                                            f"{self._cur.ref} and not followed by {self.rule.confirm_frames} frames")

    def _scale(self, dg: "mx.Datagram") -> None:
        """Type 13 (scaling, sent once when the character is set up): merged into `scale`."""
        st = self.stats
        try:
            msg = mx.decode_scale(dg)
        except ParseError as exc:
            self._count_error(exc)
            return
        st.scale_messages += 1
        self.scale = msg if self.scale is None else self.scale.merged(msg)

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


#: the largest distance (m) of a body segment origin from the pelvis that can be metres: a body
#: that is wider is in other units (cm: a 1.7 m subject spans more than 50 "m")
MAX_BODY_SPAN_M = 20.0


def _check_metres(position: np.ndarray, what: str) -> None:
    """Decision (docs/formats/mvn-stream.md): type 02/21 positions are metres (the spec's Z-up
    formats, MVNX, the SDK, which scales only 01/03 by 1/100); a frame whose segments lie more
    than `MAX_BODY_SPAN_M` from the pelvis is rejected rather than published in the wrong unit."""
    d = position - position[0]
    span = float(np.sqrt((d * d).sum(axis=1).max()))
    if span > MAX_BODY_SPAN_M:
        raise mx.BadValue(f"{what}: a segment lies {span:.1f} m from the pelvis (> {MAX_BODY_SPAN_M:g} m): "
                          "positions are not in metres")


def build_frame(sample: int, time_code_ms: int, messages: dict, character_id: int = 0) -> MvnFrame:
    """Merge decoded messages of one sample into an MvnFrame; segment arrays sorted by ID 1..23."""
    f = MvnFrame(sample_counter=sample, time_code_ms=time_code_ms, segment_ids=BODY_SEGMENT_IDS, character_id=character_id,
                 message_types=tuple(sorted(messages)))
    pose = messages.get("02") or messages.get("01")
    if pose is not None:
        what = f"type {'02' if '02' in messages else '01'}"
        o = _order(pose.segment_ids, what, body=True)
        f.position = pose.position[o]
        _check_metres(f.position, what)
        if pose.orientation_xyzw is not None:
            f.orientation_xyzw = pose.orientation_xyzw[o]
    lin = messages.get("21")
    if lin is not None:
        o = _order(lin.segment_ids, "type 21", body=True)
        f.velocity, f.acceleration = lin.velocity[o], lin.acceleration[o]
        if f.position is None:
            f.position = lin.position[o]
            _check_metres(f.position, "type 21")
    ang = messages.get("22")
    if ang is not None:
        o = _order(ang.segment_ids, "type 22", body=True)
        f.angular_velocity, f.angular_acceleration = ang.angular_velocity[o], ang.angular_acceleration[o]
        if f.orientation_xyzw is None:
            f.orientation_xyzw = ang.orientation_xyzw[o]
    trk = messages.get("23")
    if trk is not None:
        o = _order(trk.segment_ids, "type 23")
        if trk.segment_ids.max(initial=0) > N_SEGMENTS:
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

"""The replay source of `exo view --bag`: a recorded session with play / pause / seek.

The bag's messages of the view's streams are read once (raw, `exo_bag.reader`) and indexed by
their reception time (the recorder's arrival stamps, ns, relative to the first message). A
playback clock (`Playback`: position s, playing, speed) drives the replay: `drain(model)` feeds
the model every message in (previous position, position] when playing forward by less than
`SEEK_GAP_S`, so rates and the effort history are those of the recording; after a seek (or a
jump back) the model is reset and given, per stream, the latest message at or before the new
position and the effort messages of the history window. Messages are decoded when fed (rosbags
objects: the same readers as live messages). Stale: a stream whose latest message is older than
`stale_after_s` at the playback position (a stream that stopped in the recording).
"""
from __future__ import annotations

import bisect
import threading
import time
from dataclasses import dataclass
from pathlib import Path

from exo_viz.errors import VizError

SEEK_GAP_S = 2.0


@dataclass
class Playback:
    position: float = 0.0
    playing: bool = True
    speed: float = 1.0


class BagSource:
    def __init__(self, path: str | Path, topics: dict[str, tuple[str, str]]):
        from exo_bag.errors import BagError
        from exo_bag.reader import BagReader

        try:
            self.reader = BagReader(path)
        except BagError as exc:
            raise VizError("--bag", str(exc)) from None
        self.path = Path(path)
        by_topic = {"/" + t.lstrip("/"): k for k, (t, _) in topics.items()}
        present = [t for t in by_topic if t in self.reader.topics]
        if "/human_state" not in present:
            raise VizError("--bag", f"{path} has no /human_state: nothing to draw "
                           f"(topics: {', '.join(sorted(self.reader.topics))})")
        self.index: dict[str, list] = {k: [] for k in topics}
        self.description: str | None = None
        t0 = None
        want = present + (["/robot_description"] if "/robot_description" in self.reader.topics else [])
        for m in self.reader.messages(want):
            if m.topic == "/robot_description":
                self.description = m.decode().data
                continue
            t0 = m.timestamp if t0 is None else min(t0, m.timestamp)
            self.index[by_topic[m.topic]].append(m)
        self.t0 = t0 or 0
        for k in self.index:
            self.index[k].sort(key=lambda m: m.timestamp)
        self.times = {k: [(m.timestamp - self.t0) * 1e-9 for m in v] for k, v in self.index.items()}
        self.duration = max((v[-1] for v in self.times.values() if v), default=0.0)
        self.session = self.reader.custom_data.get("session", "")
        self.subject = self.reader.custom_data.get("subject", "")
        self.playback = Playback()
        self.lock = threading.Lock()
        self._fed = None           # position up to which the model has been fed
        self._wall = time.monotonic()

    # ----------------------------------------------------------------- the playback clock
    def clock(self) -> float:
        """Advance the position by the wall time elapsed (when playing); the position (s)."""
        with self.lock:
            now = time.monotonic()
            pb = self.playback
            if pb.playing:
                pb.position = min(self.duration, pb.position + (now - self._wall) * pb.speed)
                if pb.position >= self.duration:
                    pb.playing = False
            self._wall = now
            return pb.position

    def play(self, playing: bool) -> None:
        with self.lock:
            if playing and self.playback.position >= self.duration:
                self.playback.position = 0.0
            self.playback.playing = playing
            self._wall = time.monotonic()

    def seek(self, position: float) -> None:
        with self.lock:
            self.playback.position = min(max(0.0, float(position)), self.duration)
            self._wall = time.monotonic()

    def set_speed(self, speed: float) -> None:
        with self.lock:
            self.playback.speed = float(speed)

    # ----------------------------------------------------------------- feeding the model
    def drain(self, model, position: float | None = None) -> None:
        pos = self.playback.position if position is None else position
        if self._fed is not None and 0.0 <= pos - self._fed <= SEEK_GAP_S:
            for k, ts in self.times.items():
                i0 = bisect.bisect_right(ts, self._fed)
                i1 = bisect.bisect_right(ts, pos)
                for i in range(i0, i1):
                    model.ingest(k, self.index[k][i].decode(), ts[i])
        elif self._fed is None or pos != self._fed:
            model.reset()
            for k, ts in self.times.items():
                i1 = bisect.bisect_right(ts, pos)
                if k == "effort":
                    i0 = bisect.bisect_left(ts, pos - model.history_s)
                elif k == "diagnostics":
                    i0 = bisect.bisect_left(ts, pos - 2.0)
                else:
                    i0 = max(0, i1 - 1)
                for i in range(i0, i1):
                    model.ingest(k, self.index[k][i].decode(), ts[i])
        self._fed = pos

    def close(self) -> None:
        pass

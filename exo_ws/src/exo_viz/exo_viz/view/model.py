"""What the web page shows, without the page: the latest sample of every stream, their rates and
staleness, the nodes' diagnostics and the recent effort history (ROS-free; fed by `live` or `bag`).

Streams (`STREAMS`: key -> default topic, type) are fed with `ingest(key, msg, t)`, `t` in the
source's clock (s: monotonic time live, bag time in a replay). `snapshot(now)` returns a `Snapshot`:

- per stream: messages received, rate over the last `RATE_WINDOW_S` s, age of the latest and
  `stale` (received before and nothing for more than `stale_after_s`; `waiting` = never);
- `stale_streams`: the stale streams among `WATCHED` (human_state, joint_torques, effort): the
  page's stale indicator;
- the effort: the latest EffortSummary (whole body and 5 areas, N m) and the history of the last
  `history_s` s;
- the game (target, status), the session (JointTorques.session, else GameStatus.session) and
  block, and the diagnostics (latest status per node name, with its frames / dropped / rate).
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

import numpy as np

from exo_viz.scene.subject import SubjectScene

#: key -> (default topic, message type)
STREAMS = {
    "human_state": ("human_state", "exo_msgs/msg/HumanState"),
    "joint_torques": ("joint_torques", "exo_msgs/msg/JointTorques"),
    "effort": ("effort", "exo_msgs/msg/EffortSummary"),
    "paexo": ("paexo/forces", "exo_msgs/msg/PaexoForces"),
    "exo": ("exo/wrenches", "exo_msgs/msg/LinkWrenches"),
    "external": ("estimator/wrenches", "exo_msgs/msg/LinkWrenches"),
    "target": ("game/target", "exo_msgs/msg/GameTarget"),
    "status": ("game/status", "exo_msgs/msg/GameStatus"),
    "diagnostics": ("/diagnostics", "diagnostic_msgs/msg/DiagnosticArray"),
}
WATCHED = ("human_state", "joint_torques", "effort")
RATE_WINDOW_S = 2.0
AREAS = ("torso", "left_arm", "right_arm", "left_leg", "right_leg")


@dataclass
class StreamInfo:
    key: str
    count: int = 0
    last: float | None = None
    arrivals: deque = field(default_factory=lambda: deque(maxlen=4096))

    def rate(self, now: float) -> float:
        while self.arrivals and self.arrivals[0] < now - RATE_WINDOW_S:
            self.arrivals.popleft()
        n = len(self.arrivals)
        if n < 2:
            return 0.0
        span = min(RATE_WINDOW_S, max(now - self.arrivals[0], 1e-9))
        return n / span


@dataclass
class StreamView:
    key: str
    count: int
    rate_hz: float
    age_s: float | None
    stale: bool
    waiting: bool


@dataclass
class Snapshot:
    now: float
    streams: dict
    stale_streams: tuple
    effort: dict | None
    history: tuple          # (t (H,), whole_body (H,), {area: (H,)})
    session: str
    status: dict | None
    target: dict | None
    diagnostics: dict       # node name -> {level, message, values}
    version: int            # increases with every ingested message


class ViewModel:
    """The page's data (module docstring). Not thread-safe: the sources serialize access."""

    def __init__(self, scene: SubjectScene, stale_after_s: float = 1.0, history_s: float = 20.0):
        self.scene = scene
        self.stale_after_s = float(stale_after_s)
        self.history_s = float(history_s)
        self.reset()

    def reset(self) -> None:
        s = self.scene
        s.state = s.torques = s.efforts = s.effort_summary = s.external = s.target = s.status = None
        s.support = {}
        s._poses = None
        self.streams = {k: StreamInfo(k) for k in STREAMS}
        self.history: deque = deque()
        self.diagnostics: dict = {}
        self.version = 0
        self.started: float | None = None
        self.errors = 0
        self.last_error = ""

    def arrived(self, key: str, times) -> None:
        """Count arrivals at `times` without their messages (the live source keeps only the latest
        message of a stream between two drawings)."""
        info = self.streams[key]
        for t in times:
            info.count += 1
            info.last = t
            info.arrivals.append(t)

    def ingest(self, key: str, msg, t: float, count: bool = True) -> None:
        """Take one message of stream `key` received at `t`; `count`: also count its arrival. A
        message that cannot be read is counted in `errors` (its text in `last_error`), not raised."""
        from exo_estimation.errors import ExoEstimationError

        from exo_viz.errors import VizError

        try:
            self._ingest(key, msg, t)
        except (VizError, ExoEstimationError, ValueError, IndexError) as exc:
            self.errors += 1
            self.last_error = f"{key}: {exc}"
        if count:
            self.arrived(key, (t,))
        self.version += 1

    def _ingest(self, key: str, msg, t: float) -> None:
        s = self.scene
        if key == "human_state":
            s.on_state(msg)
        elif key == "joint_torques":
            s.on_torques(msg)
        elif key == "effort":
            s.on_effort(msg)
            e = s.effort_summary
            self.history.append((t, e["whole_body"], tuple(e["areas"].get(a, np.nan) for a in AREAS)))
            while self.history and self.history[0][0] < t - self.history_s:
                self.history.popleft()
        elif key in ("paexo", "exo"):
            s.on_support(key, msg)
        elif key == "external":
            s.on_external(msg)
        elif key == "target":
            s.on_target(msg)
        elif key == "status":
            s.on_status(msg)
        elif key == "diagnostics":
            from exo_viz.convert import diagnostics_from_msg
            for d in diagnostics_from_msg(msg):
                self.diagnostics[d["name"]] = d
        else:
            raise KeyError(f"unknown stream '{key}' (known: {', '.join(STREAMS)})")

    def snapshot(self, now: float) -> Snapshot:
        if self.started is None:
            self.started = now
        views = {}
        for k, info in self.streams.items():
            age = None if info.last is None else max(0.0, now - info.last)
            views[k] = StreamView(k, info.count, info.rate(now), age,
                                  stale=age is not None and age > self.stale_after_s,
                                  waiting=info.last is None)
        stale = tuple(k for k in WATCHED if views[k].stale)
        h = list(self.history)
        hist = (np.array([x[0] for x in h]), np.array([x[1] for x in h]),
                {a: np.array([x[2][i] for x in h]) for i, a in enumerate(AREAS)})
        s = self.scene
        return Snapshot(now, views, stale, s.effort_summary, hist, s.session, s.status, s.target,
                        dict(self.diagnostics), self.version)

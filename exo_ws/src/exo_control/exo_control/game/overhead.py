"""The overhead pointing task protocol of seed 003 §III as a pure state machine.

Seed 003 §III: target always at the screen centre, diameters 23 and 46 mm; 4 starting points
equally spaced on a circle of radius H/6 around it; move the tool tip as fast as possible from
the start point to the target and stay 2 s; green if hit, red if missed (then adjust until
hit); a session (NE or WE) = 5 blocks of 24 movements, each of the 8 size x start combinations
3 times in random order, with 30 s breaks between blocks.

Feed ``OverheadGame.update(t, tip)`` with the time (s, monotonic) and the tool-tip position (m,
world; ``None`` when unknown); it returns the events of that step and keeps ``status`` /
``target``. Per trial (timeout ``trial_timeout`` s from the trial start, in any phase):

1. START: the start point is shown; the trial proceeds when the tip has been *at* it
   (horizontal distance <= ``start_tolerance`` and in contact) for ``start_dwell`` s.
2. REACH: the target is shown. *Contact* = ``|z_tip - z_screen| <= contact_tolerance``;
   *on target* = contact and horizontal distance to the centre <= diameter / 2. The first
   contact decides the colour: on target -> HIT; a contact off target after the tip has left
   the screen (lift-off) -> MISS (red; sliding on the screen from the start point is not a
   landing). Then the subject adjusts until on target.
3. HOLD: on target continuously for ``hold_time`` s (2 s) ends the trial; leaving the target
   returns to REACH and restarts the hold.
4. Trial timeout: result TIMEOUT, the session continues with the next trial.

After 24 trials: BREAK of ``break_time * time_scale`` s (``time_scale`` < 1 shortens breaks for
tests), then the next block; after 5 blocks DONE. Phases and results use the numbering of
exo_msgs/GameStatus. The trial order is drawn once per session from ``numpy`` ``default_rng(seed)``.
"""
from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import GameConfigError
from .overhead_geometry import start_points


class Phase(enum.IntEnum):
    IDLE = 0
    START = 1
    REACH = 2
    HOLD = 3
    BREAK = 4
    DONE = 5


class Result(enum.IntEnum):
    NONE = 0
    HIT = 1
    MISS = 2
    TIMEOUT = 3


class EventKind(str, enum.Enum):
    SESSION_START = "session_start"
    BLOCK_START = "block_start"
    TRIAL_START = "trial_start"
    REACH_START = "reach_start"
    FIRST_CONTACT = "first_contact"
    HOLD_START = "hold_start"
    HOLD_BROKEN = "hold_broken"
    TRIAL_END = "trial_end"
    BREAK_START = "break_start"
    BLOCK_END = "block_end"
    SESSION_END = "session_end"


@dataclass(frozen=True)
class OverheadProtocol:
    """Protocol constants (seed 003 §III defaults); lengths m, times s, angles rad."""

    target: tuple
    subject_height: float = 1.793
    diameters: tuple = (0.023, 0.046)
    n_start_points: int = 4
    repetitions: int = 3
    n_blocks: int = 5
    hold_time: float = 2.0
    break_time: float = 30.0
    time_scale: float = 1.0
    trial_timeout: float = 20.0
    contact_tolerance: float = 0.02
    start_tolerance: float = 0.03
    start_dwell: float = 0.5
    start_angle_deg: float = 45.0  # azimuth of the first start point from world +x (deg); see overhead_geometry
    seed: int = 0
    session: str = "NE"

    def __post_init__(self) -> None:
        t = np.asarray(self.target, dtype=float)
        if t.shape != (3,) or not np.all(np.isfinite(t)):
            raise GameConfigError(f"target must be 3 finite numbers (m), got {self.target!r}")
        if not self.diameters or any(not (math.isfinite(d) and d > 0) for d in self.diameters):
            raise GameConfigError(f"diameters must be > 0 m, got {self.diameters!r}")
        for name in ("hold_time", "break_time", "trial_timeout", "contact_tolerance", "start_tolerance",
                     "start_dwell", "time_scale"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0.0):
                raise GameConfigError(f"{name} must be finite and >= 0, got {v}")
        if not math.isfinite(self.start_angle_deg):
            raise GameConfigError(f"start_angle_deg must be finite, got {self.start_angle_deg}")
        if self.trial_timeout <= 0.0:
            raise GameConfigError("trial_timeout must be > 0 s")
        for name in ("n_start_points", "repetitions", "n_blocks"):
            if int(getattr(self, name)) < 1:
                raise GameConfigError(f"{name} must be >= 1, got {getattr(self, name)}")

    @property
    def start_points(self) -> np.ndarray:
        """The start points (n x 3, m) on the circle of radius H/6 around the target."""
        return start_points(self.target, self.subject_height, self.n_start_points, math.radians(self.start_angle_deg))

    @property
    def trials_per_block(self) -> int:
        return len(self.diameters) * self.n_start_points * self.repetitions


@dataclass(frozen=True)
class Trial:
    """One movement: ``size_index`` into diameters, ``start_index`` into the start points."""

    block: int
    trial: int
    target_id: int
    size_index: int
    start_index: int


def session_schedule(p: OverheadProtocol) -> tuple[tuple[Trial, ...], ...]:
    """Blocks of trials: each size x start combination ``repetitions`` times per block, shuffled
    independently per block with ``default_rng(seed)`` (reproducible)."""
    rng = np.random.default_rng(p.seed)
    combos = [(s, k) for s in range(len(p.diameters)) for k in range(p.n_start_points)] * p.repetitions
    blocks, tid = [], 0
    for b in range(1, p.n_blocks + 1):
        trials = []
        for i, j in enumerate(rng.permutation(len(combos)), start=1):
            tid += 1
            trials.append(Trial(b, i, tid, *combos[j]))
        blocks.append(tuple(trials))
    return tuple(blocks)


@dataclass(frozen=True)
class Event:
    time: float
    kind: EventKind
    block: int
    trial: int
    target_id: int
    result: Result = Result.NONE
    phase: Phase = Phase.IDLE  # phase when the event happened (trial_end: HOLD, or where it timed out)


@dataclass(frozen=True)
class Status:
    """Fields of exo_msgs/GameStatus."""

    session: str
    block: int
    trial: int
    phase: Phase
    result: Result
    target_id: int
    trial_time: float


@dataclass(frozen=True)
class Target:
    """Fields of exo_msgs/GameTarget (overhead)."""

    target_id: int
    position: np.ndarray
    radius: float
    start_point: np.ndarray
    start_index: int


@dataclass
class OverheadGame:
    """State machine of one session. ``update(t, tip)`` -> events; see the module docstring."""

    protocol: OverheadProtocol
    schedule: tuple = field(init=False)
    phase: Phase = field(init=False, default=Phase.IDLE)

    def __post_init__(self) -> None:
        self.schedule = session_schedule(self.protocol)
        self._target = np.asarray(self.protocol.target, dtype=float)
        self._starts = self.protocol.start_points
        self._b = 0           # 0-based block index
        self._i = -1          # 0-based trial index in block (-1 before the first)
        self._t_trial = self._t_phase = self._t_at_start = self._t_hold = 0.0
        self._at_start_since: float | None = None
        self._lifted = False
        self._result = Result.NONE
        self._now = 0.0

    # -- read-only views -------------------------------------------------------------------
    @property
    def current(self) -> Trial | None:
        if self.phase in (Phase.IDLE,) or self._i < 0:
            return None
        return self.schedule[self._b][self._i]

    @property
    def target(self) -> Target | None:
        tr = self.current
        if tr is None:
            return None
        return Target(tr.target_id, self._target.copy(), self.protocol.diameters[tr.size_index] / 2.0,
                      self._starts[tr.start_index].copy(), tr.start_index)

    @property
    def status(self) -> Status:
        tr = self.current
        in_trial = self.phase in (Phase.START, Phase.REACH, Phase.HOLD)
        return Status(self.protocol.session, (self._b + 1) if self.phase != Phase.IDLE else 0,
                      tr.trial if tr else 0, self.phase, self._result, tr.target_id if tr else 0,
                      (self._now - self._t_trial) if in_trial else 0.0)

    # -- geometry ----------------------------------------------------------------------------
    def _contact(self, tip: np.ndarray) -> bool:
        return abs(tip[2] - self._target[2]) <= self.protocol.contact_tolerance

    @staticmethod
    def _horizontal(a: np.ndarray, b: np.ndarray) -> float:
        return float(math.hypot(a[0] - b[0], a[1] - b[1]))

    # -- transitions ---------------------------------------------------------------------------
    def _event(self, out: list, t: float, kind: EventKind, result: Result = Result.NONE) -> None:
        tr = self.current
        out.append(Event(t, kind, self._b + 1, tr.trial if tr else 0, tr.target_id if tr else 0, result,
                         self.phase))

    def _start_trial(self, out: list, t: float) -> None:
        self._i += 1
        self.phase = Phase.START
        self._t_trial = self._t_phase = t
        self._at_start_since = None
        self._lifted = False
        self._result = Result.NONE
        self._event(out, t, EventKind.TRIAL_START)

    def _end_trial(self, out: list, t: float, result: Result) -> None:
        self._result = result
        self._event(out, t, EventKind.TRIAL_END, result)
        if self._i + 1 < len(self.schedule[self._b]):
            self._start_trial(out, t)
            return
        self._event(out, t, EventKind.BLOCK_END)
        if self._b + 1 < len(self.schedule):
            self.phase = Phase.BREAK
            self._t_phase = t
            self._event(out, t, EventKind.BREAK_START)
        else:
            self.phase = Phase.DONE
            self._event(out, t, EventKind.SESSION_END)

    def update(self, t: float, tip=None) -> list[Event]:
        """Advance to time ``t`` (s) with tool tip ``tip`` (m, world, or None). Returns events."""
        if not math.isfinite(t) or t < self._now - 1e-9:
            raise GameConfigError(f"time must be finite and non-decreasing, got {t} after {self._now}")
        p = self.protocol
        self._now = t
        out: list[Event] = []
        if tip is not None:
            tip = np.asarray(tip, dtype=float)
            if tip.shape != (3,) or not np.all(np.isfinite(tip)):
                tip = None
        if self.phase == Phase.IDLE:
            self.phase = Phase.START  # placeholder so that events carry block 1
            self._event(out, t, EventKind.SESSION_START)
            self._event(out, t, EventKind.BLOCK_START)
            self._start_trial(out, t)
            return out
        if self.phase == Phase.DONE:
            return out
        if self.phase == Phase.BREAK:
            if t - self._t_phase >= p.break_time * p.time_scale:
                self._b += 1
                self._i = -1
                self._event(out, t, EventKind.BLOCK_START)
                self._start_trial(out, t)
            return out
        if t - self._t_trial >= p.trial_timeout:
            self._end_trial(out, t, Result.TIMEOUT)
            return out
        if tip is None:
            return out
        tgt = self.target
        contact = self._contact(tip)
        if self.phase == Phase.START:
            at_start = contact and self._horizontal(tip, tgt.start_point) <= p.start_tolerance
            if not at_start:
                self._at_start_since = None
            else:
                if self._at_start_since is None:
                    self._at_start_since = t
                if t - self._at_start_since >= p.start_dwell:
                    self.phase = Phase.REACH
                    self._t_phase = t
                    self._event(out, t, EventKind.REACH_START)
            return out
        on_target = contact and self._horizontal(tip, self._target) <= tgt.radius
        if self.phase == Phase.REACH:
            if not contact:
                self._lifted = True
            if on_target:
                if self._result == Result.NONE:
                    self._result = Result.HIT
                    self._event(out, t, EventKind.FIRST_CONTACT, Result.HIT)
                self.phase = Phase.HOLD
                self._t_hold = t
                self._event(out, t, EventKind.HOLD_START)
            elif contact and self._lifted and self._result == Result.NONE:
                self._result = Result.MISS
                self._event(out, t, EventKind.FIRST_CONTACT, Result.MISS)
            return out
        # HOLD
        if not on_target:
            self.phase = Phase.REACH
            self._lifted = not contact
            self._event(out, t, EventKind.HOLD_BROKEN)
        elif t - self._t_hold >= p.hold_time:
            self._end_trial(out, t, self._result)
        return out

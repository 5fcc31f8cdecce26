"""Sender time -> receiver time for a stream stamped by its sender's clock.

Both ingestion streams carry their sender's time, never the receiver's: the shoes their `t` (s),
MVN a sample counter (or ms time code) that `imu_from_mvn.StampMapper` turns into seconds. A
sample's ROS stamp is its sender time plus the **offset** between the two clocks, estimated as the
smallest delay (receive time - sender time) seen over the last `window_s` (10 s) of receive time
(`ClockOffset`):
- a sample delayed by a start-up backlog, the scheduler or the network only ever over-estimates
  the offset, so the smallest one is the best estimate; the first sample sets it, a faster one
  lowers it (stamps may step back by that much);
- the window lets the offset follow the drift between the two clocks. A device clock runs tens
  of ppm off the PC's: at 50 ppm, one hour drifts 180 ms, 36 times the estimator's 5 ms sync
  tolerance. Anchored once at the first sample (as MVN stamps were before 2026-12-17), the suit's
  stamps and the shoes' would part by the difference of their drifts, and frames would lose
  their shoes after a couple of minutes. With a 10 s window the offset lags a 50 ppm drift by
  0.5 ms (test: +-100 ppm over an hour, stamps within 1.5 ms of the send time);
- the price: a backlog that delays every sample for longer than the window (a receiver
  saturated for > 10 s) shifts the stamps by that delay until it clears.
`ArrivalClock` (the shoes) starts over when the sender time jumps back by more than `restart_s`
(a restarted sender).
"""
from __future__ import annotations

from collections import deque

OFFSET_WINDOW_S = 10.0


class ClockOffset:
    """Receiver clock - sender clock: the smallest delay over the last `window_s` of receive time
    (a monotonic deque: O(1) amortized per sample)."""

    def __init__(self, window_s: float = OFFSET_WINDOW_S):
        if not window_s > 0:
            raise ValueError(f"window_s {window_s} must be > 0")
        self.window = float(window_s)
        self._q: deque[tuple[float, float]] = deque()  # (receive time, delay), delays increasing

    def update(self, t: float, now: float) -> float:
        """The offset after the sample of sender time `t` received at `now` (s)."""
        d = now - t
        q = self._q
        while q and q[-1][1] >= d:
            q.pop()
        q.append((now, d))
        while q[0][0] < now - self.window:
            q.popleft()
        return q[0][1]

    def reset(self) -> None:
        self._q.clear()


class ArrivalClock:
    def __init__(self, restart_s: float = 1.0, window_s: float = OFFSET_WINDOW_S):
        self.restart_s = float(restart_s)
        self._offset = ClockOffset(window_s)
        self.offset: float | None = None
        self._last: float | None = None
        self.restarts = 0

    def stamp(self, t: float, now: float) -> float:
        """Receiver time (s) of sender time `t` (s) received at `now` (s, receiver clock)."""
        if self._last is not None and t < self._last - self.restart_s:
            self._offset.reset()
            self.restarts += 1
        self.offset = self._offset.update(t, now)
        self._last = t
        return t + self.offset

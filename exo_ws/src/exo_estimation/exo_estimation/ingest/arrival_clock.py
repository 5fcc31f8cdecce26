"""Sender time -> receiver time for a stream stamped by its sender (the shoes' `t`).

`ArrivalClock.stamp(t, now)` = t + offset, where the offset is the smallest (now - t) seen so
far: the minimum-delay estimate of the offset between the two clocks (a sample delayed by a
start-up backlog, the scheduler or the network only ever over-estimates it, so the smallest one
is the best). The first sample fixes it once; a later, faster sample lowers it (stamps may step
back by that much, once); a sender time that jumps back by more than `restart_s` (a restarted
sender) starts over. Without it, a session whose first sample was processed late would carry
that delay in every stamp and never match the suit's stamps.
"""
from __future__ import annotations


class ArrivalClock:
    def __init__(self, restart_s: float = 1.0):
        self.restart_s = float(restart_s)
        self.offset: float | None = None
        self._last: float | None = None
        self.restarts = 0

    def stamp(self, t: float, now: float) -> float:
        """Receiver time (s) of sender time `t` (s) received at `now` (s, receiver clock)."""
        if self.offset is None:
            self.offset = now - t
        elif t < self._last - self.restart_s:
            self.offset = now - t
            self.restarts += 1
        elif now - t < self.offset:
            self.offset = now - t
        self._last = t
        return t + self.offset

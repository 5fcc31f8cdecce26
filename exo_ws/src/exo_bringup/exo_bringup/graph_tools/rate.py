"""Message-rate measurement: the rate of arrivals counted in a window.

rate = (n - 1) / (t_last - t_first)   [Hz]  over the n arrivals of the window (n >= 2),
i.e. the inverse of the mean inter-arrival time; None with fewer than 2 arrivals.
"""
from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class RateMeter:
    """Counts arrival times (s, any monotonic clock) and reports the window's rate."""

    count: int = 0
    first: float | None = None
    last: float | None = None
    total: int = field(default=0)

    def tick(self, t: float) -> None:
        """Record one arrival at time `t` (s)."""
        if self.first is None:
            self.first = t
        self.last = t
        self.count += 1
        self.total += 1

    def rate(self) -> float | None:
        """Arrivals per second in the current window (Hz), None with fewer than 2 arrivals."""
        if self.count < 2 or self.last is None or self.first is None or self.last <= self.first:
            return None
        return (self.count - 1) / (self.last - self.first)

    def reset(self) -> None:
        """Start a new window (the total count is kept). The last arrival opens the new window."""
        last = self.last
        self.count = 0
        self.first = self.last = None
        if last is not None:
            self.tick_window_start(last)

    def tick_window_start(self, t: float) -> None:
        """Open a window at a previous arrival `t` without counting it in the total."""
        self.first = self.last = t
        self.count = 1


#: the line a rate reporter logs (rate_listener), parsed back by `exo demo` and the tests
RATE_LINE_FORMAT = "rate {topic}: {hz:.2f} Hz ({count} msgs in {window:.2f} s, {total} total)"
RATE_LINE_PATTERN = r"rate (?P<topic>\S+): (?P<hz>[0-9.]+) Hz \((?P<count>\d+) msgs"

"""Synchronization of the estimator's sensor groups with the human state (one rule, two users).

The torque_estimator node (live, wall-clock timeouts) and the re-estimation pipeline
(``exo_bag.estimation_pipeline``: a bag, no wall clock) estimate the human state at
stamp t with, for each sensor group (IMUs, shoes, exoskeleton), the message whose stamp is
nearest t within the tolerance. `StampBuffer` keeps a group's recent messages in stamp order
(an out-of-order message is inserted in place, so "a newer message exists" means a newer stamp,
whatever the arrival order); `group_choice` is the rule both apply:

- a message within the tolerance is taken at once (``complete=False``, the live node: the first
  arrived), or only once it is known to be the nearest (``complete=True``: a newer message has
  passed t + tol, the bag ended, or its stamp is exactly t);
- no message within the tolerance while a newer one has passed t + tol, or when the caller gives
  up waiting (``give_up``: the node's stale / start-up timeout, the end of the bag): the group
  is missing from this frame (a stale message is never reused);
- otherwise: wait.
"""
from __future__ import annotations

from bisect import bisect_left

WAIT = "wait"


class StampBuffer:
    """The recent messages of one group, in stamp order (at most `maxlen`: the oldest go first)."""

    def __init__(self, maxlen: int = 400):
        self.maxlen = int(maxlen)
        self.t: list[float] = []
        self.items: list = []
        self.received = 0  # messages ever pushed (0: the group has not arrived yet)

    def push(self, t: float, item) -> None:
        if self.t and t < self.t[-1]:
            k = bisect_left(self.t, t)  # out of order: insert in place (after equal stamps)
            while k < len(self.t) and self.t[k] == t:
                k += 1
            self.t.insert(k, t)
            self.items.insert(k, item)
        else:
            self.t.append(t)
            self.items.append(item)
        self.received += 1
        if len(self.t) > self.maxlen:
            del self.t[0], self.items[0]

    def nearest_index(self, t: float, tol: float) -> int | None:
        """Index of the message with the smallest |stamp - t| <= tol (the earliest on a tie)."""
        k = bisect_left(self.t, t - tol)
        best = None
        for i in range(k, len(self.t)):
            if self.t[i] - t > tol:
                break
            if abs(self.t[i] - t) <= tol and (best is None or abs(self.t[i] - t) < abs(self.t[best] - t)):
                best = i
        return best

    def latest(self) -> float | None:
        """The newest stamp, None when empty."""
        return self.t[-1] if self.t else None

    def drop_before(self, t: float) -> None:
        k = bisect_left(self.t, t)
        if k:
            del self.t[:k], self.items[:k]


def group_choice(buf: StampBuffer, t: float, tol: float, *, complete: bool, give_up: bool):
    """The index of the message to use for the state at `t`, None (the group is missing from this
    frame) or `WAIT` (see the module docstring)."""
    i = buf.nearest_index(t, tol)
    latest = buf.latest()
    passed = latest is not None and latest > t + tol
    if i is not None:
        return i if (not complete or passed or give_up or buf.t[i] == t) else WAIT
    return None if (passed or give_up) else WAIT

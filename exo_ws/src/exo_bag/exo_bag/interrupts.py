"""Ctrl-C and SIGTERM for the commands that write a bag from their main thread (`exo reestimate`,
`exo import-mvnx`): a KeyboardInterrupt, but never in the middle of a bag write.

Python raises KeyboardInterrupt wherever the main thread is when the signal arrives. Inside
`BagWriter.write` that can be between two writes of one MCAP chunk: the bag then closes with a
truncated chunk, and the partial bag the command promises reads as corrupt (seen 2026-12-18 in
`tests/test_reestimate_signals.py`: "corrupt chunk after 721 messages (EndOfFile())", once in
four clean-clone runs). With `interrupts_between_writes()` active, `interrupt` (the handler of
both signals) raises at once outside a bag write, and inside one (`CRITICAL`, used by
BagWriter) notes it; the write raises it when it is done. A signal during `close` is noted and
not raised: the close completes (the bag is whole), and the command ends as it was ending.
"""
from __future__ import annotations

import signal
import threading
from contextlib import contextmanager


class _Guard:
    __slots__ = ("depth", "pending", "active")

    def __init__(self):
        self.depth, self.pending, self.active = 0, False, False


GUARD = _Guard()


def interrupt(signum=None, frame=None) -> None:
    """The SIGINT / SIGTERM handler: KeyboardInterrupt now, or at the end of the bag write in progress."""
    if GUARD.depth:
        GUARD.pending = True
        return
    raise KeyboardInterrupt


class _Critical:
    """``with CRITICAL:`` a bag write that an interrupt must not cut; ``with CLOSING:`` the same,
    but the interrupt is not raised at its end (see the module docstring)."""

    __slots__ = ("raise_after",)

    def __init__(self, raise_after: bool):
        self.raise_after = raise_after

    def __enter__(self) -> None:
        GUARD.depth += 1

    def __exit__(self, exc_type, exc, tb) -> bool:
        GUARD.depth -= 1
        if GUARD.pending and GUARD.depth == 0 and GUARD.active and self.raise_after and exc_type is None:
            GUARD.pending = False
            raise KeyboardInterrupt
        return False


CRITICAL = _Critical(raise_after=True)
CLOSING = _Critical(raise_after=False)


@contextmanager
def interrupts_between_writes():
    """Within: SIGINT and SIGTERM handled by `interrupt` (main thread only; elsewhere nothing
    changes), the former handlers restored after."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    prev = {s: signal.signal(s, interrupt) for s in (signal.SIGINT, signal.SIGTERM)}
    GUARD.active, GUARD.pending = True, False
    try:
        yield
    finally:
        GUARD.active, GUARD.pending = False, False
        for s, h in prev.items():
            signal.signal(s, h)

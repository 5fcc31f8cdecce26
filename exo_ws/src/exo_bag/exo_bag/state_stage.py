"""The human_state stage of `exo reestimate`, in this process or in a process of its own.

human_state is sequential within a session (the IK is warm-started from the previous frame, the
acceleration filter is causal), but it does not depend on the rest of the re-estimation: in a
process of its own it runs while this process reads, synchronizes and writes and the estimator
workers solve. The suit's messages are pushed in storage order (`push`: `estimation_pipeline.
suit_item` s, decoded by the caller, sent in batches) and their results (the `StateOut` s each message completed,
possibly none) come back in the same order (`next`), so the caller replays the sequential run's
order exactly. In this process (``own_process=False``, ``--jobs 1``) `push` computes at once.
"""
from __future__ import annotations

import queue as _queue
from collections import deque

from .estimation_pipeline import HumanStatePipeline, ReestimateError

#: the process's name in ps, top and psutil (exo_runtime.process_name)
PROCESS_NAME = "exo-human-state"


def _stage_main(params, inq, outq) -> None:  # pragma: no cover - runs in the child process
    """The child: one HumanStatePipeline; batches in, their states out, then the counters."""
    import signal

    from exo_runtime.process_name import set_process_name
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    set_process_name(PROCESS_NAME)
    try:
        pipe = HumanStatePipeline(params)
    except Exception as exc:  # noqa: BLE001 - reported to the parent
        outq.put(("error", _portable(exc)))
        return
    while True:
        batch = inq.get()
        if batch is None:
            import time
            outq.put(("summary", dict(pipe.summary(), cpu_s=time.process_time())))
            return
        try:
            outq.put(("states", [pipe.feed(kind, item) for kind, item in batch]))
        except Exception as exc:  # noqa: BLE001 - reported to the parent
            outq.put(("error", _portable(exc)))
            return


def _portable(exc: Exception):
    """The exception itself when it pickles, else its text."""
    import pickle
    try:
        pickle.loads(pickle.dumps(exc))
        return exc
    except Exception:  # noqa: BLE001
        return f"{type(exc).__name__}: {exc}"


class HumanStateStage:
    """`push(kind, item)` the suit's messages in storage order; `next(block)` the states of the
    oldest message not yet taken (a list, possibly empty; None when it is not ready and
    ``block`` is False); `finish()` the counters; `close(terminate)`."""

    def __init__(self, params, own_process: bool = False, batch: int = 64, context: str = "forkserver"):
        self.params, self.batch_size = params, max(int(batch), 1)
        self.results: deque = deque()
        self.pushed = self.taken = 0
        self._batch: list = []
        self.proc = None
        if not own_process:
            self.pipe = HumanStatePipeline(params)
            return
        from .estimator_workers import start_forkserver

        ctx = start_forkserver(context)
        self.pipe = None
        self.inq, self.outq = ctx.Queue(), ctx.Queue()
        self.proc = ctx.Process(target=_stage_main, args=(params, self.inq, self.outq), daemon=True,
                                name="reestimate-human_state")
        self.proc.start()
        # This process only reads outq: its copy of the pipe's write end is closed, so that a child
        # killed in the middle of a message (SIGKILL, the OOM killer) ends the read with EOFError
        # instead of leaving it waiting for the rest for ever (it did, 1 run in 8, 2026-12-17). The
        # Queue's write end is private (`_writer`); Python 3.12 has no public way.
        writer = getattr(self.outq, "_writer", None)
        if writer is not None:
            writer.close()

    def push(self, kind: str, item) -> None:
        self.pushed += 1
        if self.proc is None:
            self.results.append(self.pipe.feed(kind, item))
            return
        self._batch.append((kind, item))
        if len(self._batch) >= self.batch_size:
            self.flush()

    def flush(self) -> None:
        """Send the messages pushed so far (`next` with ``block`` does it too)."""
        if self._batch:
            self.inq.put(self._batch)
            self._batch = []

    @property
    def backlog(self) -> int:
        """Messages pushed whose states were not taken yet."""
        return self.pushed - self.taken

    def next(self, block: bool = True):
        if not self.results and self.proc is not None:
            if block:
                self.flush()
            self._receive(block)
        if not self.results:
            return None
        self.taken += 1
        return self.results.popleft()

    def _get(self, block: bool):
        while True:
            try:
                return self.outq.get(timeout=1.0) if block else self.outq.get_nowait()
            except _queue.Empty:
                if not block:
                    return None
                if not self.proc.is_alive():
                    raise ReestimateError(f"the human_state process stopped (exit code {self.proc.exitcode})")
            except (EOFError, OSError):  # the child ended, possibly in the middle of a message
                self.proc.join(timeout=5)
                raise ReestimateError(f"the human_state process stopped (exit code {self.proc.exitcode})") from None

    def _receive(self, block: bool) -> None:
        msg = self._get(block)
        if msg is None:
            return
        kind, payload = msg
        if kind == "states":
            self.results.extend(payload)
        elif kind == "error":
            raise payload if isinstance(payload, Exception) else ReestimateError(f"human_state: {payload}")
        else:
            raise ReestimateError(f"human_state process: unexpected {kind!r}")

    def finish(self) -> dict:
        """The assembler's counters (errors, last_error, pending, frames) once everything is taken."""
        if self.proc is None:
            return self.pipe.summary()
        self.flush()
        self.inq.put(None)
        while True:
            msg = self._get(True)
            if msg[0] == "summary":
                self.proc.join(timeout=10)
                return msg[1]
            if msg[0] == "states":
                self.results.extend(msg[1])
            else:
                raise msg[1] if isinstance(msg[1], Exception) else ReestimateError(f"human_state: {msg[1]}")

    def close(self, terminate: bool = False) -> None:
        if self.proc is not None:
            if terminate and self.proc.is_alive():
                self.proc.terminate()
            self.proc.join(timeout=10)
            for q in (self.inq, self.outq):
                q.cancel_join_thread()
                q.close()
            self.proc = None

"""The estimator stage of `exo reestimate`: synchronized frames solved in chunks, here or in
worker processes, the results emitted in the sequential order (so the bag's bytes do not depend
on the number of workers).

`EstimatorWorker.run(jobs)`: each job's frame assembled (`EstimatorJob.frame`, the node's
`convert` path), the chunk estimated in one `Estimator.estimate_batch` call (one compiled Task 2
per frame, the numpy steps once for the chunk: 0.71-0.78 ms/frame in chunks of 32 against
1.5-1.8 ms one by one, load ~8), the four outputs of each written by `frame_messages` (template
filling: ~0.03 ms against ~0.7 ms to build and serialize them). Stateless across chunks.
"""
from __future__ import annotations

from collections import deque
from typing import Mapping

from .frame_messages import EstimateMessages


class EstimatorWorker:
    """The estimator stage of one process: frames, `Estimator.estimate_batch`, outputs' bytes."""

    def __init__(self, model, est, want_var: bool, topics: Mapping):
        self.model, self.est, self.want_var, self.topics = model, est, want_var, dict(topics)
        self.messages = EstimateMessages(model, self.topics)

    @classmethod
    def build(cls, spec: Mapping) -> "EstimatorWorker":
        from exo_estimation.estimation.estimator_core import TorqueEstimatorCore

        core = TorqueEstimatorCore(spec["params"], spec["est_params"])
        core.warm_up()
        return cls(core.model, core.est, core.want_var, spec["topics"])

    def run(self, jobs) -> list:
        """Per job, in order: (outputs {topic: bytes}, degraded groups), or the error text (the
        frame is dropped)."""
        from exo_estimation.errors import ExoEstimationError

        out: list = [None] * len(jobs)
        frames, where = [], []
        for k, job in enumerate(jobs):
            try:
                frames.append(job.frame())
                where.append(k)
            except ExoEstimationError as exc:
                out[k] = str(exc)
        for k, r in zip(where, self.est.estimate_batch(frames, want_var=self.want_var)):
            if isinstance(r, Exception):
                out[k] = str(r)
                continue
            st = jobs[k].state
            out[k] = (self.messages.encode(r, st.sec, st.nsec, st.names, st.position, st.velocity), tuple(r.degraded))
        return out


def start_forkserver(context: str = "forkserver"):
    """The multiprocessing context of the re-estimation's processes (one BLAS thread each). For
    'forkserver' its server is started now, unless one runs already, preloading
    `exo_bag.process_preload` (imports and the Numba kernels, once for all the workers and the
    human_state process) while the caller goes on opening the bag."""
    import multiprocessing as mp
    import os

    for k in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(k, "1")  # one core per process (inherited by the server)
    ctx = mp.get_context(context)
    if context == "forkserver":
        from multiprocessing import forkserver
        ctx.set_forkserver_preload(["exo_bag.process_preload"])
        forkserver.ensure_running()
    return ctx


_WORKER: EstimatorWorker | None = None
_WORKER_ERROR = ""


#: a worker's name in ps, top and psutil (exo_runtime.process_name)
PROCESS_NAME = "exo-estimator"


def _worker_init(spec: Mapping) -> None:
    """Worker initializer: one Estimator per worker, built once; Ctrl-C is the parent's to handle.
    A failure is kept and raised by the first task (an initializer that raises would make the
    pool restart workers forever)."""
    import signal

    from exo_runtime.process_name import set_process_name
    global _WORKER, _WORKER_ERROR
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    set_process_name(PROCESS_NAME)
    try:
        _WORKER = EstimatorWorker.build(spec)
    except Exception as exc:  # noqa: BLE001 - reported to the parent by _worker_run
        _WORKER_ERROR = f"{type(exc).__name__}: {exc}"


def _worker_run(jobs: list) -> list:
    if _WORKER is None:
        raise RuntimeError(f"reestimate worker could not build its estimator: {_WORKER_ERROR}")
    return _WORKER.run(jobs)


class EstimatorDispatcher:
    """Solves `EstimatorJob` s in chunks of `chunk`. ``jobs=1``: in this process, as they come.
    ``jobs=N>1``: ``N`` worker processes (multiprocessing 'forkserver' context, each with its own
    Estimator built once); this process keeps the sequential stages (reading, synchronization,
    writing) and never solves a chunk itself (on 2 cores, 2 workers + this one measured 9.2x real
    time where 1 worker + this one solving when the worker lagged gave 7.5x). At most ``3 N``
    chunks are in flight; beyond that this process waits for the oldest (bounded memory). The
    other bag writes go through :meth:`write` and are kept in sequence with the jobs, so the
    output bag is written in exactly the order of the sequential path (``jobs=1``), whatever the
    workers' timing: same bytes."""

    def __init__(self, pipeline, emit, write, jobs: int = 1, chunk: int = 48, context: str = "forkserver"):
        self.pipeline, self.emit, self.raw_write, self.chunk_size = pipeline, emit, write, max(int(chunk), 1)
        core = pipeline.core
        self.local = None
        self.workers = int(jobs) if int(jobs) > 1 else 0
        self.pool = None
        if self.workers:
            # concurrent.futures, not multiprocessing.Pool: a worker killed from outside (a SIGTERM
            # to the process group, the OOM killer) breaks the executor (BrokenProcessPool, named
            # below) where a Pool loses the task and waits for it forever, and where its
            # terminate() blocks on a queue lock the dead worker held (2026-12-17: `kill -TERM
            # -<pgid>` left `exo reestimate --jobs 2` hanging, its partial bag never closed)
            from concurrent.futures import ProcessPoolExecutor
            self.pool = ProcessPoolExecutor(self.workers, mp_context=start_forkserver(context),
                                            initializer=_worker_init, initargs=(pipeline.worker_spec(),))
        else:
            self.local = EstimatorWorker(core.model, core.est, core.want_var, pipeline.topics)
        self.items: list = []  # (None, job, ts) or (topic, ts, data), in the sequential order
        self.n_jobs = 0
        self.queue: deque = deque()  # (items, AsyncResult | list of results)
        self.in_pool = 0
        self.local_chunks = self.pool_chunks = 0

    def submit(self, job, ts: int) -> None:
        self.items.append((None, job, ts))
        self.n_jobs += 1
        if self.n_jobs >= self.chunk_size:
            self._flush_chunk()

    def write(self, topic: str, ts: int, data) -> None:
        if self.items or self.queue:
            self.items.append((topic, ts, data))
        else:
            self.raw_write(topic, ts, data)

    def poll(self) -> None:
        """Emit the chunks that are done (call now and then: keeps the bag growing)."""
        self._drain(block=False)

    def _flush_chunk(self) -> None:
        if not self.items:
            return
        items, self.items, self.n_jobs = self.items, [], 0
        jobs = [it[1] for it in items if it[0] is None]
        if not jobs:
            res: object = []
        elif self.pool is not None:
            from concurrent.futures.process import BrokenProcessPool
            try:
                res = self.pool.submit(_worker_run, jobs)
            except BrokenProcessPool:  # a worker already died: the pool takes no more tasks
                raise _worker_died() from None
            self.in_pool += 1
            self.pool_chunks += 1
        else:
            res = self.local.run(jobs)
            self.local_chunks += 1
        self.queue.append((items, res))
        self._drain(block=False)
        while self.in_pool > 3 * self.workers:  # back-pressure: wait for the oldest chunk
            self._drain_one()

    def _drain(self, block: bool) -> None:
        """Emit the finished chunks at the head of the queue (all of them with ``block``)."""
        while self.queue:
            res = self.queue[0][1]
            if not (block or isinstance(res, list) or res.done()):
                return
            self._drain_one()

    def _drain_one(self) -> None:
        """Emit the oldest chunk, waiting for its worker if needed."""
        items, res = self.queue.popleft()
        if not isinstance(res, list):
            res = self._result(res)
            self.in_pool -= 1
        results = iter(res)
        for it in items:
            if it[0] is None:
                out = self.pipeline.collect(it[1], next(results))
                if out is not None:
                    self.emit(out, it[2])
            else:
                self.raw_write(*it)

    def _result(self, fut):
        """The chunk's results, waiting for its worker; the named error when a worker died. A
        worker killed in the middle of sending its results leaves the pool's manager thread
        waiting for the rest of that message for ever (this process holds the other end of the
        pipe), so the future would never complete: while it is not done, the workers' liveness
        is checked every second (2026-12-17: 4 hangs in 10 kills of the two workers before)."""
        from concurrent.futures import TimeoutError as FutureTimeout
        from concurrent.futures.process import BrokenProcessPool
        while True:
            try:
                return fut.result(timeout=1.0)
            except BrokenProcessPool:
                raise _worker_died() from None
            except FutureTimeout:
                procs = list((getattr(self.pool, "_processes", None) or {}).values())
                if any(not p.is_alive() for p in procs):
                    raise _worker_died() from None

    def finish(self) -> None:
        """Solve what is left and emit everything, in order."""
        self._flush_chunk()
        self._drain(block=True)
        self.close()

    def close(self, terminate: bool = False) -> None:
        """Stop the workers: after `finish`, or (``terminate``) at once, the queued chunks
        cancelled and the running ones killed."""
        if self.pool is None:
            return
        pool, self.pool = self.pool, None
        if not terminate:
            pool.shutdown(wait=True)
            return
        _kill_pool(pool)


def _worker_died():
    from .estimation_pipeline import ReestimateError
    return ReestimateError("an estimator worker process ended abruptly (killed?): the re-estimation stops; the "
                           "bag written so far is kept")


def _kill_pool(pool, limit_s: float = 5.0) -> None:
    """Stop a ProcessPoolExecutor whose results are not wanted, even when its workers were killed
    from outside mid-message. Its manager thread may then wait forever for the rest of a result, and
    its feeder thread may wait forever to write a task to the dead workers: this process holds the
    other end of both pipes, so they never see EOF. With the workers killed, those ends are closed
    here, so both threads fail and end (private attributes: Python 3.12 has no public way; 3.14's
    terminate_workers() kills but does not unblock). The shutdown gets `limit_s`, then is left to
    the daemon thread."""
    import threading

    for proc in list((getattr(pool, "_processes", None) or {}).values()):
        try:
            proc.kill()
        except Exception:  # noqa: BLE001 - already gone
            pass
    for queue, end in ((getattr(pool, "_result_queue", None), "_writer"), (getattr(pool, "_call_queue", None), "_reader")):
        conn = getattr(queue, end, None)
        if conn is not None:
            try:
                conn.close()
            except OSError:
                pass
    call_queue = getattr(pool, "_call_queue", None)
    if call_queue is not None:
        call_queue.cancel_join_thread()  # its feeder must not be joined at exit
    t = threading.Thread(target=pool.shutdown, kwargs={"wait": True, "cancel_futures": True}, daemon=True)
    t.start()
    t.join(limit_s)

"""The human_state and torque_estimator cores driven by a bag, for `exo reestimate`.

The live nodes and this module run the same objects: `kinematics.state_assembler.HumanStateAssembler`
(pairing, IK, rates, accelerations) with `HumanStateParams`, and
`estimation.estimator_core.TorqueEstimatorCore` (synchronization, estimation, counters) with
`TorqueEstimatorParams` + `EstimatorParams`; the messages are the bag's, decoded by rosbags
with the bag's own definitions and read by `exo_estimation.convert` (the one message path of the
nodes); the outputs are the nodes' messages, built by the same functions with rosbags classes and
serialized by rosbags (deterministic bytes).

Synchronization (seed 003 §II-D): the rule of `estimation.frame_sync`. Offline, two differences
from the live node, both because a bag has no wall clock:
1. ``stale_timeout_s`` (wall time) never fires while messages come; at the end of the bag the
   frames still waiting are estimated with the groups that never came marked missing (what the
   stale timeout does live);
2. with ``complete=True`` (default for `exo reestimate`) a group without an exact-stamp message is
   decided only once a message past ``t + tol`` is seen, so the nearest message is the nearest of
   all of them; the live node decides on the first message within the tolerance that has
   *arrived* (arrival order depends on DDS timing, not reproducible). Both give the same choice
   when the groups share the state's stamps (the simulated suit, xsens_ingest + insole_ingest at
   the suit rate). ``complete=False`` is the node's greedy rule on the bag's storage order.
tests/test_reestimate_graph.py checks the two paths against each other on a live recording.

Estimation jobs (`EstimatorJob`: the assembled `EstimatorFrame`, the state's stamp, the missing
groups) are independent given their synchronized inputs: `EstimatorDispatcher` solves them here
or in worker processes, and `EstimatorWorker.solve` (the same code in both) returns the four
serialized outputs, so the output bag is byte-identical for any number of workers.
"""
from __future__ import annotations

from types import SimpleNamespace
from typing import Mapping

import numpy as np
from exo_estimation import convert

from .errors import BagError


class ReestimateError(BagError):
    """A bag cannot be re-estimated (missing topic, bad parameter file...)."""


def _serialize(msg) -> bytes:
    from .typestore import serialize

    return serialize(msg)


def _kit():
    from .typestore import bag_kit

    return bag_kit()


# ============================================================================ human_state
class HumanStatePipeline:
    """The human_state node without rclpy: feed decoded messages with :meth:`on_imu` /
    :meth:`on_segments`; each returns the frames completed by that message as
    ``(t, HumanState message, JointState message)``."""

    def __init__(self, params=None):
        from exo_estimation.kinematics.state_assembler import HumanStateAssembler, HumanStateParams

        self.params = params or HumanStateParams()
        self.asm = HumanStateAssembler.from_params(self.params)
        self.model, self.tracker, self.urdf = self.asm.model, self.asm.tracker, self.asm.urdf
        p = self.params
        self.topics = {"segments_topic": p.segments_topic, "imu_topic": p.imu_topic,
                       "state_topic": p.state_topic, "joint_states_topic": p.joint_states_topic}

    def on_imu(self, msg) -> list:
        """An ImuFrame (any message object); the states it completed as (t, HumanState,
        JointState) rosbags messages of `typestore.bag_kit()` (serialize with `typestore.serialize`)."""
        from exo_estimation.errors import ExoEstimationError

        if not self.asm.use_gyros:
            return []
        try:
            _, data = convert.imu_frame_from_msg(msg)
        except (ExoEstimationError, AttributeError, ValueError) as exc:
            self.asm.decode_error("xsens/imu_frame", exc)
            return []
        return self._messages(self.asm.add_imu(data))

    def on_segments(self, msg) -> list:
        from exo_estimation.errors import ExoEstimationError

        try:
            seg = convert.segment_kinematics_from_msg(msg)
        except (ExoEstimationError, AttributeError, ValueError) as exc:
            self.asm.decode_error("xsens/segments", exc)
            return []
        return self._messages(self.asm.add_segments(seg))

    def _messages(self, states) -> list:
        names, base, kit = self.model.joint_names, self.model.base_link, _kit()
        return [(seg["t"], convert.human_state_to_msg(st, names, base, seg["t"], kit),
                 convert.joint_state_to_msg(names, st.position, st.velocity, seg["t"], kit=kit)) for seg, st in states]

    @property
    def errors(self) -> int:
        return self.asm.errors

    @property
    def last_error(self) -> str:
        return self.asm.last_error

    @property
    def frames(self) -> int:
        return self.asm.frames

    @property
    def pending(self) -> int:
        """Segment frames still waiting for their ImuFrame (the node would keep them waiting too)."""
        return self.asm.pending


# ============================================================================ torque_estimator
class EstimatorJob:
    """One synchronized frame: the assembled EstimatorFrame (or the error that prevented it),
    the state's stamp (sec, nanosec) and the groups missing from it. Picklable."""

    __slots__ = ("t", "sec", "nsec", "frame", "missing")

    def __init__(self, t: float, sec: int, nsec: int, frame, missing: tuple = ()):
        self.t, self.sec, self.nsec, self.frame, self.missing = t, sec, nsec, frame, missing

    def __getstate__(self):
        return (self.t, self.sec, self.nsec, self.frame, self.missing)

    def __setstate__(self, s):
        self.t, self.sec, self.nsec, self.frame, self.missing = s


class EstimatorPipeline:
    """The torque_estimator node without rclpy: :meth:`on_state` (a HumanState message) and
    :meth:`on_group` (``"imu"``, ``"shoes"``, ``"exo"`` messages) return the :class:`EstimatorJob`
    s they completed; :meth:`finish` releases what still waits at the end of the bag;
    :meth:`collect` counts a solved job (in stamp order) and returns its outputs."""

    def __init__(self, params=None, est_params=None, *, complete: bool = True):
        from exo_estimation.estimation.estimator_core import TorqueEstimatorCore, TorqueEstimatorParams
        from exo_estimation.estimation.params import EstimatorParams

        self.params = params or TorqueEstimatorParams()
        self.core = TorqueEstimatorCore(self.params, est_params or EstimatorParams())
        self.model, self.mode, self.session = self.core.model, self.core.mode, self.core.session
        self.complete = complete
        p = self.params
        self.topics = {"state_topic": p.state_topic, "imu_topic": p.imu_topic, "shoes_topic": p.shoes_topic,
                       "paexo_topic": p.paexo_topic, "torques_topic": p.torques_topic,
                       "torque_states_topic": p.torque_states_topic, "wrenches_topic": p.wrenches_topic,
                       "effort_topic": p.effort_topic}

    # the counters are the core's
    dropped = property(lambda self: self.core.dropped)
    degraded = property(lambda self: self.core.degraded)
    frames = property(lambda self: self.core.frames)
    missing_counts = property(lambda self: self.core.missing_counts)
    last_error = property(lambda self: self.core.last_error)

    def on_state(self, state) -> list:
        self.core.add_state(state)
        return self._jobs(self.core.ready(complete=self.complete))

    def on_group(self, name: str, msg) -> list:
        if name not in self.core.groups:
            return []
        self.core.add_group(name, msg)
        return self._jobs(self.core.ready(complete=self.complete))

    def finish(self) -> list:
        """End of the bag: the waiting frames go with what they have (the live stale timeout)."""
        return self._jobs(self.core.ready(complete=self.complete, end=True))

    def _jobs(self, ready) -> list:
        from exo_estimation.errors import ExoEstimationError

        out = []
        for r in ready:
            st = r.state.header.stamp
            try:
                frame = self.core.frame(r)
            except ExoEstimationError as exc:
                frame = str(exc)  # counted as dropped, in order, by collect
            out.append(EstimatorJob(r.t, int(st.sec), int(st.nanosec), frame, tuple(r.missing)))
        return out

    def worker_spec(self) -> dict:
        """What a worker process needs to build the same estimator (picklable)."""
        return {"params": self.params, "est_params": self.core.est_params, "topics": dict(self.topics)}

    def collect(self, job: EstimatorJob, result) -> dict | None:
        """Count one solved job (in stamp order) and return its serialized outputs (None: dropped)."""
        if isinstance(result, str):
            self.core.dropped += 1
            self.core.last_error = f"frame t={job.t:.6f}: {result}"
            return None
        outputs, degraded = result
        self.core.count(job.missing, degraded)
        return outputs


class EstimatorWorker:
    """The estimator stage of one process: `Estimator.estimate` + the four outputs serialized.
    Stateless across frames, so jobs may be solved in any process; :meth:`run` keeps their order."""

    def __init__(self, model, est, want_var: bool, topics: Mapping):
        self.model, self.est, self.want_var, self.topics = model, est, want_var, dict(topics)

    @classmethod
    def build(cls, spec: Mapping) -> "EstimatorWorker":
        from exo_estimation.estimation.estimator_core import TorqueEstimatorCore

        core = TorqueEstimatorCore(spec["params"], spec["est_params"])
        core.warm_up()
        return cls(core.model, core.est, core.want_var, spec["topics"])

    def solve(self, job: EstimatorJob):
        """(outputs {topic: bytes}, degraded groups) or the error text (frame dropped)."""
        from exo_estimation.errors import ExoEstimationError

        if isinstance(job.frame, str):
            return job.frame
        f = job.frame
        try:
            r = self.est.estimate(f, want_var=self.want_var)
        except ExoEstimationError as exc:
            return str(exc)
        state = SimpleNamespace(header=SimpleNamespace(stamp=SimpleNamespace(sec=job.sec, nanosec=job.nsec)),
                                joint_names=f.joint_names, position=np.asarray(f.s), velocity=np.asarray(f.ds))
        T = self.topics
        tau, js, w, eff = convert.estimate_to_msgs(self.model, r, state, _kit())
        return ({T["torques_topic"]: _serialize(tau), T["torque_states_topic"]: _serialize(js),
                 T["wrenches_topic"]: _serialize(w), T["effort_topic"]: _serialize(eff)}, tuple(r.degraded))

    def run(self, jobs) -> list:
        return [self.solve(j) for j in jobs]


_WORKER: EstimatorWorker | None = None
_WORKER_ERROR = ""


def _worker_init(spec: Mapping) -> None:
    """Pool initializer: one Estimator per worker, built once; Ctrl-C is the parent's to handle.
    A failure is kept and raised by the first task (an initializer that raises would make the
    pool restart workers forever)."""
    import signal
    global _WORKER, _WORKER_ERROR
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        _WORKER = EstimatorWorker.build(spec)
    except Exception as exc:  # noqa: BLE001 - reported to the parent by _worker_run
        _WORKER_ERROR = f"{type(exc).__name__}: {exc}"


def _worker_run(jobs: list) -> list:
    if _WORKER is None:
        raise RuntimeError(f"reestimate worker could not build its estimator: {_WORKER_ERROR}")
    return _WORKER.run(jobs)


class EstimatorDispatcher:
    """Solves :class:`EstimatorJob` s in chunks. ``jobs=1``: in this process, as they come.
    ``jobs=N>1``: ``N`` worker processes (multiprocessing 'forkserver' context, each with its own
    Estimator built once); this process keeps the sequential stages (reading, human_state,
    synchronization, writing) and never solves a chunk itself (on 2 cores, 2 workers + this one
    measured 9.2x real time where 1 worker + this one solving when the worker lagged gave 7.5x).
    At most ``3 N`` chunks are in flight; beyond that this process waits for the oldest (bounded
    memory). The other bag writes go through :meth:`write` and are kept in sequence with the
    jobs, so the output bag is written in exactly the order of the sequential path (``jobs=1``),
    whatever the workers' timing: same bytes."""

    def __init__(self, pipeline: EstimatorPipeline, emit, write, jobs: int = 1, chunk: int = 48,
                 context: str = "forkserver"):
        from collections import deque

        self.pipeline, self.emit, self.raw_write, self.chunk_size = pipeline, emit, write, max(int(chunk), 1)
        core = pipeline.core
        self.local = EstimatorWorker(core.model, core.est, core.want_var, pipeline.topics)
        self.workers = int(jobs) if int(jobs) > 1 else 0
        self.pool = None
        if self.workers:
            import multiprocessing as mp
            import os
            for k in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
                os.environ.setdefault(k, "1")  # one core per process
            self.pool = mp.get_context(context).Pool(self.workers, _worker_init, (pipeline.worker_spec(),))
        self.items: list = []  # (None, job, ts) or (topic, ts, data), in the sequential order
        self.n_jobs = 0
        self.queue: deque = deque()  # (items, AsyncResult | list of results)
        self.in_pool = 0
        self.local_chunks = self.pool_chunks = 0

    def submit(self, job: EstimatorJob, ts: int) -> None:
        self.items.append((None, job, ts))
        self.n_jobs += 1
        if self.n_jobs >= self.chunk_size:
            self._flush_chunk()

    def write(self, topic: str, ts: int, data) -> None:
        if self.items or self.queue:
            self.items.append((topic, ts, data))
        else:
            self.raw_write(topic, ts, data)

    def _flush_chunk(self) -> None:
        if not self.items:
            return
        items, self.items, self.n_jobs = self.items, [], 0
        jobs = [it[1] for it in items if it[0] is None]
        if not jobs:
            res: object = []
        elif self.pool is not None:
            res = self.pool.apply_async(_worker_run, (jobs,))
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
            if not (block or isinstance(res, list) or res.ready()):
                return
            self._drain_one()

    def _drain_one(self) -> None:
        """Emit the oldest chunk, waiting for its worker if needed."""
        items, res = self.queue.popleft()
        if not isinstance(res, list):
            res = res.get()
            self.in_pool -= 1
        results = iter(res)
        for it in items:
            if it[0] is None:
                out = self.pipeline.collect(it[1], next(results))
                if out is not None:
                    self.emit(out, it[2])
            else:
                self.raw_write(*it)

    def finish(self) -> None:
        """Solve what is left and emit everything, in order."""
        self._flush_chunk()
        self._drain(block=True)
        self.close()

    def close(self, terminate: bool = False) -> None:
        if self.pool is not None:
            if terminate:
                self.pool.terminate()
            else:
                self.pool.close()
            self.pool.join()
            self.pool = None

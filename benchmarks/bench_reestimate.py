"""Benchmark: `exo reestimate` on a 12-minute 60 Hz session (43 200 frames), before and after.

Generates the session bag once (the simulated subject, ``exo_sim_bridge.sim.bag_export.write_simulated_bag``:
``--block`` seconds simulated, then repeated with shifted stamps and sample counters). Then, in
the same run and interleaved so that the load of the shared machine hits all of them alike
(``--rounds`` rounds, each: before jobs=1, after jobs=1, before jobs=N, after jobs=N; the odd rounds
after first), each run a fresh process, after an untimed run of each variant on the first 2 s (every
Numba kernel of that code compiled into its cache):

- **before**: the code of ``--before`` (default: the commit this work started from), extracted
  with ``git archive`` into the bench directory and run as a subprocess of this script with that
  tree first on ``PYTHONPATH`` (its Numba kernels compiled before the timed run);
- **after**: this tree's `exo reestimate`, run the same way (a subprocess of this script).

Each run is the whole command (read, human_state, synchronization, estimator, serialization, MCAP
write, worker start-up); printed: wall time, frames/s, real-time factor (target >= 30x, aim 60x)
and the ratio to the baseline, the estimator core alone in this process (``Estimator.estimate``
frame by frame on the session's own frames, ``--base-frames`` of them, scaled to the session; the
node's per-frame path), with the load average at the start and end of each run.

Per stage (``--stage-minutes`` of the session, ``--jobs 1`` so that every stage runs in one
process, before and after): the CPU time of each stage's functions (self time: nested stages
excluded), as frames/s of that stage alone: read (MCAP records), decode (rosbags + conversion to
the cores' arrays), human_state (pairing, IK, rates, accelerations), synchronization + frame
assembly, estimator, output (message build + serialization + MCAP write).

Checks: the after bags of jobs=1 and jobs=N hold the same bytes; before vs after: same messages in
the same order, human_state/joint_states bytes equal, the estimator's torques within 1e-9 N m.
``--minutes 3`` for a shorter run; ``--no-before``, ``--no-sequential`` to skip runs; ``--suit-only``:
the session without its shoes (ground contacts detected from the feet's motion; until they were
detected in the sequential stage, 2026-12-17, that forced ``--jobs 1``).
Single-threaded BLAS in every process.
"""
from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import json  # noqa: E402
import shutil  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from collections import defaultdict  # noqa: E402
from pathlib import Path  # noqa: E402

from process_tree_cpu import TreeCpu, describe  # noqa: E402  (this folder, first on sys.path)

PARAMS = "human_state:\n  ros__parameters:\n    rate_hz: 60.0\n"
# --suit-only: no shoes, the feet's wrenches from the centroidal equations and the contacts detected
# from the feet's motion (the left hand's support then unmeasured and ignored)
SUIT_PARAMS = "torque_estimator:\n  ros__parameters:\n    ground_contacts: estimated\n    unknown_wrench_links: []\n"
# The before code runs on this build's interfaces: the first commit with today's messages (flat
# HumanState, a700a31). 8960408, where the batched / multi-process re-estimation started, wrote
# the former nested HumanState and fails on them (found 2026-12-17).
BEFORE = "a700a31"
PURE_PACKAGES = ("exo_bag", "exo_estimation", "exo_runtime")  # the code `exo reestimate` runs
STAGES = ("read", "decode", "human_state", "sync+frame", "estimator", "output")


# ---------------------------------------------------------------------------- stage clock
class StageClock:
    """CPU time (this thread) per stage of the wrapped functions, self time only (a wrapped
    function called inside another counts for its own stage, not the caller's)."""

    def __init__(self):
        self.t: dict = defaultdict(float)
        self._stack: list = []

    def _enter(self):
        self._stack.append(0.0)
        return time.thread_time()

    def _leave(self, stage, t0):
        dt = time.thread_time() - t0
        self.t[stage] += dt - self._stack.pop()
        if self._stack:
            self._stack[-1] += dt

    def wrap(self, owner, name: str, stage: str) -> None:
        f = getattr(owner, name, None)
        if f is None:
            return
        clock = self

        def timed(*a, **k):
            t0 = clock._enter()
            try:
                return f(*a, **k)
            finally:
                clock._leave(stage, t0)
        setattr(owner, name, timed)

    def wrap_generator(self, owner, name: str, stage: str) -> None:
        f = getattr(owner, name)
        clock = self

        def timed(*a, **k):
            it = f(*a, **k)
            while True:
                t0 = clock._enter()
                try:
                    m = next(it)
                except StopIteration:
                    return
                finally:
                    clock._leave(stage, t0)
                yield m
        setattr(owner, name, timed)


def instrument(clock: StageClock) -> None:
    """Wrap the stage functions of whichever version of the code is imported."""
    from exo_bag import reestimate as re_mod
    from exo_bag import typestore
    from exo_bag.estimation_pipeline import EstimatorPipeline, HumanStatePipeline
    from exo_bag.reader import BagReader
    from exo_bag.writer import BagWriter
    from exo_estimation import convert
    from exo_estimation.estimation.estimator import Estimator

    clock.wrap_generator(BagReader, "messages", "read")
    clock.wrap(BagReader, "decode", "decode")
    for name in ("on_state", "on_group", "finish"):
        clock.wrap(EstimatorPipeline, name, "sync+frame")
    clock.wrap(BagWriter, "write", "output")
    if hasattr(HumanStatePipeline, "feed"):  # after: arrays from the reader's process, batches
        from exo_bag.estimation_pipeline import EstimatorJob
        from exo_bag.frame_messages import EstimateMessages, StateMessages
        clock.wrap(re_mod, "suit_item", "decode")
        clock.wrap(re_mod, "group_item", "decode")
        clock.wrap(HumanStatePipeline, "feed", "human_state")
        clock.wrap(EstimatorJob, "frame", "sync+frame")
        clock.wrap(Estimator, "estimate_batch", "estimator")
        clock.wrap(StateMessages, "encode", "output")
        clock.wrap(EstimateMessages, "encode", "output")
    else:  # before: messages decoded and built per frame
        clock.wrap(convert, "imu_frame_from_msg", "decode")
        clock.wrap(convert, "segment_kinematics_from_msg", "decode")
        clock.wrap(HumanStatePipeline, "on_imu", "human_state")
        clock.wrap(HumanStatePipeline, "on_segments", "human_state")
        clock.wrap(HumanStatePipeline, "_messages", "output")
        clock.wrap(Estimator, "estimate", "estimator")
        clock.wrap(convert, "estimate_to_msgs", "output")
        clock.wrap(typestore, "serialize", "output")


# ---------------------------------------------------------------------------- runs
def run_once(bag, out, params, mode, jobs) -> dict:
    """One `exo reestimate` of this process's code; the summary plus load averages."""
    from exo_bag.reestimate import reestimate
    shutil.rmtree(out, ignore_errors=True)
    load0 = os.getloadavg()[0]
    s = reestimate(bag, out, params_file=str(params), mode=mode, jobs=jobs, progress_stream=None)
    return {"wall_s": s["wall_s"], "states": s["states"], "estimates": s["estimates"], "dropped": s["dropped"],
            "degraded": s["degraded"], "load0": load0, "load1": os.getloadavg()[0]}


def stages_once(bag, out, params, mode) -> dict:
    """A jobs=1 run with the stage clock: CPU s per stage, total CPU s, frames."""
    from exo_bag.reestimate import reestimate  # imported before the clock starts
    clock = StageClock()
    instrument(clock)
    shutil.rmtree(out, ignore_errors=True)
    c0 = time.thread_time()
    s = reestimate(bag, out, params_file=str(params), mode=mode, jobs=1, progress_stream=None)
    total = time.thread_time() - c0
    return {"stages": dict(clock.t), "total": total, "frames": s["states"], "wall_s": s["wall_s"]}


def child(args) -> int:
    """``--child run|stages``: one run of whichever code is first on the path, as JSON on stdout."""
    import exo_bag
    if args.child == "run":
        res = run_once(args.bag, args.out, args.params, args.mode, args.jobs)
    else:
        res = stages_once(args.bag, args.out, args.params, args.mode)
    res["code"] = exo_bag.__file__
    print("RESULT " + json.dumps(res), flush=True)
    return 0


class CodeTree:
    """The code of a commit extracted under `root` (`commit`), or this tree (``commit=None``), run
    as subprocesses of this script: each run a fresh process, as a user runs the command (its
    imports, forkserver and workers started anew; measured in-process, the later runs of this
    tree reused the first run's forkserver, ~2 s of CPU a run that the before code paid)."""

    def __init__(self, root: Path, commit: str | None):
        self.commit = commit or "this tree"
        if commit is None:
            import exo_bag
            self.src, self.env = Path(exo_bag.__file__).resolve().parent, dict(os.environ)
            return
        from baseline_code import extract, pythonpath_env
        self.src = extract(commit, root)
        self.env = pythonpath_env(dict(os.environ), self.src, PURE_PACKAGES)

    def __call__(self, what: str, **kw) -> dict:
        cmd = [sys.executable, __file__, "--child", what]
        for k, v in kw.items():
            cmd += [f"--{k}", str(v)]
        p = subprocess.run(cmd, env=self.env, capture_output=True, text=True)
        lines = [ln for ln in p.stdout.splitlines() if ln.startswith("RESULT ")]
        if p.returncode or not lines:
            raise RuntimeError(f"{self.commit} {what} failed:\n{p.stdout[-2000:]}\n{p.stderr[-4000:]}")
        res = json.loads(lines[-1][7:])
        if str(self.src) not in str(Path(res["code"]).resolve()):
            raise RuntimeError(f"the {self.commit} run imported {res['code']}, not {self.src}")
        return res


# ---------------------------------------------------------------------------- inputs, checks
def copy_bag(bag, out, *, seconds: float | None = None, without: str = "") -> Path:
    """`bag` copied message by message: its first `seconds` (by log time) only, and/or without the
    topic `without` (kept when `out` exists)."""
    from exo_bag.reader import BagReader
    from exo_bag.writer import BagWriter
    out = Path(out)
    if out.exists():
        return out
    rd = BagReader(bag)
    topics = [t for t in rd.topics if t != without]
    t_end = None
    with BagWriter(out, custom_data=rd.custom_data) as w:
        for t in topics:
            w.add_topic(t, rd.topics[t])
        for m in rd.messages(topics):
            if seconds is not None:
                t_end = m.timestamp + int(seconds * 1e9) if t_end is None else t_end
                if m.timestamp >= t_end:
                    break
            w.write(m.topic, m.timestamp, m.data)
    return out


def estimator_frames(bag, out, n):
    """The estimator frames of the first n states (the output bag's human_state + the input's groups)."""
    from exo_bag.reader import BagReader
    from exo_estimation import convert
    rd = BagReader(bag)
    groups: dict = {"imu": {}} | ({"shoes": {}} if "/shoes/wrenches" in rd.topics else {})
    for m in rd.messages(["xsens/imu_frame"] + (["shoes/wrenches"] if "shoes" in groups else [])):
        g = groups["imu" if m.topic.endswith("imu_frame") else "shoes"]
        g[m.timestamp] = m
        if all(len(g) > n + 10 for g in groups.values()):
            break
    frames = []
    for m in BagReader(out).messages(["human_state"]):
        if len(frames) >= n:
            break
        st = m.decode()
        ts = st.header.stamp.sec * 10**9 + st.header.stamp.nanosec
        pick = {k: g[min(g, key=lambda x: abs(x - ts))].decode() for k, g in groups.items()}
        frames.append(convert.estimator_frame_from_msgs(st, pick["imu"], pick.get("shoes"), None))
    return frames


def same_bytes(a, b) -> bool:
    from exo_bag.reader import BagReader
    ia, ib = BagReader(a).messages(), BagReader(b).messages()
    for x, y in zip(ia, ib):
        if (x.topic, x.timestamp, bytes(x.data)) != (y.topic, y.timestamp, bytes(y.data)):
            return False
    return next(ia, None) is None and next(ib, None) is None


def compare_before_after(before, after) -> str:
    """Same messages in the same order; state bytes equal (else the largest difference of the
    states' numbers: a change of rounding, e.g. the compiled normal-equation solves of
    human_state, 2026-12-17); torques' largest difference."""
    import numpy as np

    from exo_bag.reader import BagReader
    A, B = BagReader(before).messages(), BagReader(after).messages()
    n = diff_state = 0
    worst = worst_state = 0.0
    for x, y in zip(A, B):
        n += 1
        if (x.topic, x.timestamp) != (y.topic, y.timestamp):
            return f"message {n}: {x.topic}@{x.timestamp} before, {y.topic}@{y.timestamp} after"
        if x.topic in ("/human_state", "/joint_states"):
            if bytes(x.data) != bytes(y.data):
                diff_state += 1
                mx, my = x.decode(), y.decode()
                for f in ("position", "velocity", "acceleration", "base_twist", "base_acceleration"):
                    if hasattr(mx, f):
                        worst_state = max(worst_state, float(np.max(np.abs(np.asarray(getattr(mx, f), dtype=float)
                                                                           - np.asarray(getattr(my, f), dtype=float)),
                                                                    initial=0.0)))
        elif x.topic == "/joint_torques":
            worst = max(worst, float(np.max(np.abs(np.asarray(x.decode().torque) - np.asarray(y.decode().torque)))))
    rest = next(A, None) is not None or next(B, None) is not None
    return (f"{n} messages in the same order{' (but different counts!)' if rest else ''}; human_state/joint_states "
            f"bytes {'equal' if not diff_state else f'different in {diff_state} (numbers within {worst_state:.2e})'}; max |tau_before - tau_after| "
            f"{worst:.2e} N m ({'<=' if worst <= 1e-9 else '>'} 1e-9)")


# ---------------------------------------------------------------------------- main
def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--minutes", type=float, default=12.0)
    ap.add_argument("--block", type=float, default=60.0, help="seconds simulated before repeating")
    ap.add_argument("--mode", default="sot")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="processes of the parallel run")
    ap.add_argument("--rounds", type=int, default=1, help="interleaved rounds")
    ap.add_argument("--no-sequential", action="store_true", help="skip the jobs=1 runs")
    ap.add_argument("--no-before", action="store_true", help="skip the runs of the before code")
    ap.add_argument("--before", default=BEFORE, help="commit of the before code")
    ap.add_argument("--stage-minutes", type=float, default=2.0, help="session prefix of the per-stage runs (0: none)")
    ap.add_argument("--base-frames", type=int, default=1800, help="frames of the core-alone baseline")
    ap.add_argument("--keep", default="", help="directory to keep the bags in")
    ap.add_argument("--suit-only", action="store_true",
                    help="the session without its shoes: ground contacts detected from the feet's motion")
    ap.add_argument("--child", default="", help=argparse.SUPPRESS)
    ap.add_argument("--bag", default="", help=argparse.SUPPRESS)
    ap.add_argument("--out", default="", help=argparse.SUPPRESS)
    ap.add_argument("--params", default="", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        return child(args)
    from exo_bag.estimation_pipeline import EstimatorPipeline
    from exo_estimation.estimation.estimator_core import TorqueEstimatorParams
    from exo_sim_bridge.sim.bag_export import write_simulated_bag

    root = Path(args.keep or tempfile.mkdtemp(prefix="bench_reest_"))
    root.mkdir(parents=True, exist_ok=True)
    params = root / "params.yaml"
    params.write_text(PARAMS + (SUIT_PARAMS if args.suit_only else ""))
    bag = root / f"session_{args.minutes:g}min"
    if not bag.exists():
        t0 = time.perf_counter()
        n = write_simulated_bag(bag, args.minutes * 60.0, repeat_after=min(args.block, args.minutes * 60.0))
        print(f"generated {bag} ({n} frames) in {time.perf_counter() - t0:.1f} s", flush=True)
    if args.suit_only:
        bag = copy_bag(bag, root / f"session_{args.minutes:g}min_suit_only", without="/shoes/wrenches")
    trees = {"after": CodeTree(root, None)}
    if not args.no_before:
        trees["before"] = CodeTree(root, args.before)
        print(f"before: commit {args.before}, extracted to {trees['before'].src}", flush=True)
    before = trees.get("before")
    variants = ([] if args.no_sequential else [1]) + [args.jobs]
    # each tree's whole command once on the first 2 s, not timed: every Numba kernel it uses compiled
    # into its cache (until 2026-12-17 the before tree warmed task2_kernels alone: its first timed run
    # then compiled the other modules in every process, 32 s for a 1-minute session against 5 s)
    warm_bag = copy_bag(bag, root / "session_2s_prefix", seconds=2.0)
    for who, tree in trees.items():
        for j in variants:
            tree("run", bag=warm_bag, out=root / f"warm_{who}_j{j}", params=params, mode=args.mode, jobs=j)
            shutil.rmtree(root / f"warm_{who}_j{j}", ignore_errors=True)
    from exo_estimation.estimation.params import EstimatorParams
    est_params = EstimatorParams(ground_contacts="estimated", unknown_wrench_links=()) if args.suit_only else None
    core = EstimatorPipeline(TorqueEstimatorParams(session="NE", mode=args.mode), est_params).core
    core.warm_up()
    runs: dict = defaultdict(list)
    outs: dict = {}
    frames = None
    n_states = 0
    for rnd in range(args.rounds):
        for j in variants:
            order = (["before"] if before else []) + ["after"]
            # alternate which variant goes first, round by round (a cold page cache, a neighbour's load)
            for who in (order if rnd % 2 == 0 else order[::-1]):
                out = root / f"out_{who}_j{j}_r{rnd}"
                kw = dict(bag=bag, out=out, params=params, mode=args.mode, jobs=j)
                with TreeCpu() as tc:
                    r = trees[who]("run", **kw)
                n_states = r["states"]
                r["cpu"] = tc.report()
                runs[(who, j)].append(r)
                print(f"round {rnd} {who:6s} jobs={j}: {r['wall_s']:.1f} s, {r['states'] / r['wall_s']:.0f} frames/s, "
                      f"{r['estimates']} estimates, {r['dropped']} dropped, {r['degraded']} degraded; load "
                      f"{r['load0']:.2f} -> {r['load1']:.2f}\n    CPU: {describe(r['cpu'], n_states)}", flush=True)
                if rnd == 0:
                    outs[(who, j)] = out
                else:
                    shutil.rmtree(out, ignore_errors=True)
            if frames is None:
                frames = estimator_frames(bag, outs[("after", j)], min(n_states, args.base_frames))
            t0 = time.perf_counter()  # baseline right after: the estimator core alone, this process
            for f in frames:
                core.est.estimate(f, want_var=True)
            runs[("base", 0)].append({"wall_s": (time.perf_counter() - t0) / max(len(frames), 1) * n_states,
                                      "load0": os.getloadavg()[0], "load1": os.getloadavg()[0]})
    stages = {}
    if args.stage_minutes > 0:
        short = copy_bag(bag, root / f"session_{args.stage_minutes:g}min_prefix", seconds=args.stage_minutes * 60.0)
        for who in (["before"] if before else []) + ["after"]:
            kw = dict(bag=short, out=root / f"stages_{who}", params=params, mode=args.mode)
            stages[who] = trees[who]("stages", **kw)  # both in a fresh process, as the runs

    duration = n_states / 60.0
    base = statistics.median(r["wall_s"] for r in runs[("base", 0)])
    print(f"\n== exo reestimate, {n_states} frames ({duration / 60:.1f} min at 60 Hz), mode {args.mode}, "
          f"{os.cpu_count()} cores, rounds {args.rounds}, before = {args.before if before else '-'}")
    # median and best (the least disturbed run: the shared machine only ever adds time)
    print(f"{'run':24s} {'wall s':>8s} {'frames/s':>9s} {'RT factor':>10s} {'/ baseline':>11s} {'best s':>7s} "
          f"{'best RT':>8s}  runs s; load (start -> end)")
    for (who, j), rs in runs.items():
        w = statistics.median(r["wall_s"] for r in rs)
        best = min(r["wall_s"] for r in rs)
        label = "baseline (core alone)" if who == "base" else f"{who} jobs={j}"
        loads = ", ".join(f"{r['wall_s']:.1f} ({r['load0']:.1f}->{r['load1']:.1f})" for r in rs)
        print(f"{label:24s} {w:8.1f} {n_states / w:9.0f} {duration / w:9.1f}x {w / base:10.2f} {best:7.1f} "
              f"{duration / best:7.1f}x  {loads}")
    for j in variants:
        if ("before", j) in runs:
            b = statistics.median(r["wall_s"] for r in runs[("before", j)])
            a = statistics.median(r["wall_s"] for r in runs[("after", j)])
            bb = min(r["wall_s"] for r in runs[("before", j)])
            ab = min(r["wall_s"] for r in runs[("after", j)])
            print(f"after / before, jobs={j}: median {a / b:.3f} (speed-up {b / a:.2f}x), best {ab / bb:.3f} "
                  f"(speed-up {bb / ab:.2f}x)")
    for (who, j), rs in runs.items():
        if who != "base":
            cpu = statistics.median(r["cpu"]["total"] for r in rs)
            print(f"CPU of all its processes, {who} jobs={j}: median {cpu:.1f} s, {1e3 * cpu / max(n_states, 1):.2f} ms a "
                  f"frame (start-up included: the interpreter's imports, the forkserver, each worker's model)")
    if stages:
        print(f"\nper stage (jobs=1, {args.stage_minutes:g} min prefix; CPU time of the stage's functions, as frames/s "
              "of that stage alone; other = the rest of the process's CPU)")
        whos = list(stages)
        print(f"{'stage':14s}" + "".join(f" {w + ' fr/s':>13s} {w + ' ms/fr':>13s}" for w in whos))
        for st in STAGES + ("other", "total"):
            row = f"{st:14s}"
            for w in whos:
                d = stages[w]
                sec = d["total"] - sum(d["stages"].values()) if st == "other" else (
                    d["total"] if st == "total" else d["stages"].get(st, 0.0))
                row += f" {d['frames'] / max(sec, 1e-9):13.0f} {sec / d['frames'] * 1e3:13.3f}"
            print(row)
    if ("after", 1) in outs and ("after", args.jobs) in outs and args.jobs != 1:
        print(f"\nafter: jobs=1 and jobs={args.jobs} bags byte-identical: "
              f"{same_bytes(outs[('after', 1)], outs[('after', args.jobs)])}")
    if ("before", args.jobs) in outs:
        print(f"before vs after (jobs={args.jobs}): {compare_before_after(outs[('before', args.jobs)], outs[('after', args.jobs)])}")
    print(f"target >= 30x real time, aim 60x; bags in {root}; load average now {os.getloadavg()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

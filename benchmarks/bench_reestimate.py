"""Benchmark: `exo reestimate` on a 12-minute 60 Hz session (43 200 frames).

Generates the session bag once (the simulated subject, ``exo_sim_bridge.sim.bag_export.write_simulated_bag``:
``--block`` seconds simulated, then repeated with shifted stamps and sample counters). Then, in
the same process run and interleaved so that the load of the shared machine hits all of them alike
(``--rounds`` rounds, each: baseline, jobs=1, jobs=N):
- baseline: the estimator core alone (``Estimator.estimate`` on the re-estimation's own frames,
  assembled beforehand from the input bag + a first run's human_state, no I/O timed), on
  ``--base-frames`` frames (its time per frame is stationary), scaled to the session;
- `exo reestimate` sequential (``jobs=1``) and parallel (``jobs=N``, default os.cpu_count()): read,
  IK + filters, synchronization, estimator, serialization, MCAP write (the whole command).
Prints per run the wall time, frames/s, real-time factor (target >= 10x, aim 30x) and the ratio
to the baseline (reestimate wall / core-alone time on the same number of frames; < 1 = faster than
the core alone on one core), then the medians. Also checks that the jobs=1 and jobs=N bags hold the
same bytes. ``--minutes 3`` for a shorter run. Single-threaded BLAS in every process.
"""
from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import shutil  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

PARAMS = "human_state:\n  ros__parameters:\n    rate_hz: 60.0\n"


def _frames(bag, out, n):
    """The estimator frames of the first n states (from the output bag's human_state)."""
    from exo_msgs.msg import HumanState, ImuFrame, LinkWrenches
    from rclpy.serialization import deserialize_message

    from exo_estimation import convert
    from exo_bag.reader import BagReader
    imu, shoes = {}, {}
    for m in BagReader(bag).messages(["xsens/imu_frame", "shoes/wrenches"]):
        if len(imu) > n + 10 and len(shoes) > n + 10:
            break
        (imu if m.topic.endswith("imu_frame") else shoes)[m.timestamp] = m.data
    frames = []
    for m in BagReader(out).messages(["human_state"]):
        if len(frames) >= n:
            break
        st = deserialize_message(m.data, HumanState)
        ts = st.header.stamp.sec * 10**9 + st.header.stamp.nanosec
        ts = min(imu, key=lambda k: abs(k - ts)) if ts not in imu else ts
        frames.append(convert.estimator_frame_from_msgs(st, deserialize_message(imu[ts], ImuFrame),
                                                        deserialize_message(shoes[ts], LinkWrenches), None))
    return frames


def _same_bytes(a, b) -> bool:
    from exo_bag.reader import BagReader
    ia, ib = BagReader(a).messages(), BagReader(b).messages()
    for x, y in zip(ia, ib):
        if (x.topic, x.timestamp, bytes(x.data)) != (y.topic, y.timestamp, bytes(y.data)):
            return False
    return next(ia, None) is None and next(ib, None) is None


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--minutes", type=float, default=12.0)
    ap.add_argument("--block", type=float, default=60.0, help="seconds simulated before repeating")
    ap.add_argument("--mode", default="sot")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="processes of the parallel run")
    ap.add_argument("--rounds", type=int, default=1, help="interleaved rounds (baseline, jobs=1, jobs=N)")
    ap.add_argument("--no-sequential", action="store_true", help="skip the jobs=1 runs")
    ap.add_argument("--base-frames", type=int, default=3600, help="frames of the core-alone baseline")
    ap.add_argument("--keep", default="", help="directory to keep the bags in")
    args = ap.parse_args(argv)
    from exo_bag.estimation_pipeline import EstimatorPipeline
    from exo_bag.reestimate import reestimate
    from exo_sim_bridge.sim.bag_export import write_simulated_bag

    root = Path(args.keep or tempfile.mkdtemp(prefix="bench_reest_"))
    root.mkdir(parents=True, exist_ok=True)
    (root / "params.yaml").write_text(PARAMS)
    bag = root / f"session_{args.minutes:g}min"
    if not bag.exists():
        t0 = time.perf_counter()
        n = write_simulated_bag(bag, args.minutes * 60.0, repeat_after=min(args.block, args.minutes * 60.0))
        print(f"generated {bag} ({n} frames) in {time.perf_counter() - t0:.1f} s", flush=True)
    est = EstimatorPipeline({}, mode=args.mode, session="NE")
    frames = None
    runs: dict[str, list] = {"base": [], "jobs=1": [], f"jobs={args.jobs}": []}
    outs: dict[str, Path] = {}
    n_states = 0
    variants = ([] if args.no_sequential else [1]) + [args.jobs]
    for rnd in range(args.rounds):
        for j in variants:
            out = root / f"out_j{j}_r{rnd}"
            shutil.rmtree(out, ignore_errors=True)
            s = reestimate(bag, out, params_file=str(root / "params.yaml"), mode=args.mode, jobs=j,
                           progress_stream=sys.stderr)
            n_states = s["states"]
            runs[f"jobs={j}"].append(s["wall_s"])
            print(f"round {rnd} jobs={j}: {s['wall_s']:.1f} s, {s['estimates']} estimates, {s['dropped']} dropped, "
                  f"{s['degraded']} degraded", flush=True)
            if rnd == 0:
                outs[f"jobs={j}"] = out
            else:
                shutil.rmtree(out, ignore_errors=True)
            if frames is None:
                frames = _frames(bag, out, min(n_states, args.base_frames))
            # baseline right after each run: the estimator core alone, this process, one core
            t0 = time.perf_counter()
            for f in frames:
                est.est.estimate(f, want_var=True)
            runs["base"].append((time.perf_counter() - t0) / max(len(frames), 1) * n_states)
    duration = n_states / 60.0
    base = statistics.median(runs["base"])
    print(f"\n== exo reestimate, {n_states} frames ({duration / 60:.1f} min at 60 Hz), mode {args.mode}, "
          f"{os.cpu_count()} cores, rounds {args.rounds}, load average {os.getloadavg()[0]:.2f}")
    print(f"{'run':22s} {'wall s':>8s} {'frames/s':>9s} {'ms/frame':>9s} {'RT factor':>10s} {'/ baseline':>11s}")
    for name, walls in runs.items():
        if not walls:
            continue
        w = statistics.median(walls)
        label = "baseline (core alone)" if name == "base" else f"reestimate {name}"
        print(f"{label:22s} {w:8.1f} {n_states / w:9.0f} {w / n_states * 1e3:9.3f} {duration / w:9.1f}x "
              f"{w / base:10.2f}   (runs: {', '.join(f'{x:.1f}' for x in walls)})")
    if len(outs) == 2:
        print(f"jobs=1 and jobs={args.jobs} bags byte-identical: {_same_bytes(*outs.values())}")
    print(f"target >= 10x real time, aim 30x; bags in {root}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

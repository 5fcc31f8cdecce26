"""Benchmark: `exo reestimate` on a 12-minute 60 Hz session (43 200 frames), issue 7.

Generates the session bag once (the simulated subject, ``bag.reestimate.write_simulated_bag``:
``--block`` seconds simulated, then repeated with shifted stamps and sample counters), then times
in the same process
- baseline: the estimator core alone (``Estimator.estimate`` on the re-estimation's own frames,
  re-read from the output bag's human_state + the input's ImuFrame/shoes, no I/O timed);
- `exo reestimate` (read, IK + filters, synchronization, estimator, conversions, MCAP write).
Prints wall times, frames/s, the real-time factor (target >= 10x, aim 30x) and the ratio to the
baseline. ``--minutes 2`` for a quick run. Single-threaded BLAS (as bench_estimator).
"""
from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

PARAMS = "human_state:\n  ros__parameters:\n    rate_hz: 60.0\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--minutes", type=float, default=12.0)
    ap.add_argument("--block", type=float, default=60.0, help="seconds simulated before repeating")
    ap.add_argument("--mode", default="sot")
    ap.add_argument("--keep", default="", help="directory to keep the bags in")
    args = ap.parse_args(argv)
    from exo_sim_bridge.bag.reestimate import reestimate, write_simulated_bag

    root = Path(args.keep or tempfile.mkdtemp(prefix="bench_reest_"))
    root.mkdir(parents=True, exist_ok=True)
    (root / "params.yaml").write_text(PARAMS)
    bag = root / f"session_{args.minutes:g}min"
    if not bag.exists():
        t0 = time.perf_counter()
        n = write_simulated_bag(bag, args.minutes * 60.0, repeat_after=min(args.block, args.minutes * 60.0))
        print(f"generated {bag} ({n} frames) in {time.perf_counter() - t0:.1f} s", flush=True)
    out = root / f"out_{time.strftime('%H%M%S')}"
    s = reestimate(bag, out, params_file=str(root / "params.yaml"), mode=args.mode, progress_stream=sys.stderr)
    duration = s["states"] / 60.0
    wall = s["wall_s"]

    # baseline: the estimator core alone on the same frames (frames assembled beforehand)
    from exo_estimation.nodes import convert
    from exo_sim_bridge.bag.estimation_pipeline import EstimatorPipeline
    from exo_sim_bridge.bag.reader import BagReader
    est = EstimatorPipeline({}, mode=args.mode, session="NE")
    from exo_msgs.msg import HumanState, ImuFrame, LinkWrenches
    from rclpy.serialization import deserialize_message
    imu, shoes = {}, {}
    for m in BagReader(bag).messages(["xsens/imu_frame", "shoes/wrenches"]):
        if m.topic.endswith("imu_frame"):
            imu[m.timestamp] = m.data
        else:
            shoes[m.timestamp] = m.data
    frames = []
    n_base = min(s["states"], 3600)  # the core's time per frame is stationary: 1 minute of frames
    for m in BagReader(out).messages(["human_state"]):
        if len(frames) >= n_base:
            break
        st = deserialize_message(m.data, HumanState)
        ts = st.header.stamp.sec * 10**9 + st.header.stamp.nanosec
        ts = min(imu, key=lambda k: abs(k - ts)) if ts not in imu else ts
        frames.append(convert.estimator_frame_from_msgs(st, deserialize_message(imu[ts], ImuFrame),
                                                        deserialize_message(shoes[ts], LinkWrenches), None))
    t0 = time.perf_counter()
    for f in frames:
        est.est.estimate(f, want_var=True)
    base = (time.perf_counter() - t0) / max(len(frames), 1)
    per = wall / max(s["states"], 1)
    print(f"\n== exo reestimate, {s['states']} frames ({duration / 60:.1f} min at 60 Hz), mode {args.mode}")
    print(f"reestimate wall time       : {wall:8.1f} s   {s['states'] / wall:7.0f} frames/s   "
          f"{per * 1e3:6.3f} ms/frame   real-time factor {duration / wall:5.1f}x (target 10x, aim 30x)")
    print(f"baseline estimator core    : {base * s['states']:8.1f} s   {1 / base:7.0f} frames/s   "
          f"{base * 1e3:6.3f} ms/frame   real-time factor {1 / 60 / base:5.1f}x ({len(frames)} frames)")
    print(f"ratio reestimate / core    : {per / base:5.2f} (overhead: IK, filters, sync, conversions, bag I/O)")
    print(f"estimates {s['estimates']}, dropped {s['dropped']}, degraded {s['degraded']}; bags in {root}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

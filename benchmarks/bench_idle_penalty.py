"""Benchmark: how much slower the graph's per-frame work runs after the CPU was idle.

    python benchmarks/bench_idle_penalty.py [--frames 300]

A live node sleeps between samples: 16.7 ms at 60 Hz, 1 ms for the shoes at 1 kHz. This benchmark
times the same work in three ways, in the same process:
- back to back (the baseline);
- after a sleep of 0.5, 1, 2, 4 and 16 ms (the live pattern);
- after 16 ms of spinning in a loop (the CPU stays busy but does not run the work itself).
The work is: the estimator on one frame (`Estimator.estimate`, the node's default configuration),
human_state's tracker update on one frame, and the building of one shoes LinkWrenches message
(`convert.link_wrenches_to_msg`, the 250 Hz message of insole_ingest). Each figure is printed
with its ratio to the baseline.

**Why it matters.** The live latency (bench_latency) is well above the compute measured by
bench_estimator and bench_ik in loops.
- Measured here (2026-12-17, this 2-core virtual machine): after a sleep of 2 ms or more, the
  same work takes 2-5 times longer than back to back.
- Spinning does not help: the work is slow again when it runs after the spin.
- Running the work itself beforehand does help.
- So the penalty comes from the caches. While the virtual CPU is halted, the host runs other
  work on the same core, and the process comes back to cold caches.
- A lab PC that is not a shared virtual machine shows a much smaller ratio.
- Run this benchmark on the target machine to read its latency figures.
"""
from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse  # noqa: E402
import itertools  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

GAPS_S = (0.0005, 0.001, 0.002, 0.004, 0.016)


def _spin(seconds: float) -> None:
    end = time.perf_counter() + seconds
    while time.perf_counter() < end:
        pass


def timed(work, n: int, before=None) -> float:
    """Median seconds of `work()` over n calls, each after `before()` (None: back to back)."""
    out = []
    for k in range(n):
        if before is not None:
            before()
        t0 = time.perf_counter()
        work(k)
        out.append(time.perf_counter() - t0)
    return float(np.median(out))


def workloads(n_frames: int) -> dict:
    from exo_estimation import convert
    from exo_estimation.estimation.batch import estimator_for_case
    from exo_estimation.estimation.case_generator import generate_case
    from exo_estimation.estimation.case_io import case_frames
    from exo_estimation.estimation.params import EstimatorParams
    from exo_estimation.ingest import fake_mvn
    from exo_estimation.ingest.mvn_segments import SEGMENT_NAMES
    from exo_estimation.kinematics.state_tracker import HumanStateTracker
    from exo_estimation.model.human_model import HumanModel

    hm = HumanModel.from_urdf("exoSubject01")
    case = generate_case(hm, n_frames=n_frames, left_hand_support=False)
    est = estimator_for_case(case, EstimatorParams(), "sot", None)
    frames = list(case_frames(case))
    # the tracker's input: the MVN segment kinematics of the same motion (position, orientation,
    # velocities, accelerations of the 23 segments), as xsens_ingest delivers them
    mvn = []
    for f in frames:
        q = np.concatenate([f.base_pos, f.base_quat_xyzw, f.s])
        v = np.concatenate([f.base_twist, f.ds])
        a = np.concatenate([f.base_acc, f.dds])
        m = fake_mvn.frame_from_model(hm, q, v, a)
        mvn.append((m.position, m.orientation_xyzw, m.velocity[0], dict(zip(SEGMENT_NAMES, m.angular_velocity)),
                    m.acceleration[0], m.angular_acceleration))
    tracker = HumanStateTracker(hm, SEGMENT_NAMES, 60.0)
    calls = itertools.count()  # the tracker's time must increase from call to call
    feet = {"LeftFoot": np.arange(6.0), "RightFoot": np.arange(6.0) + 1}
    return {
        "estimator, one frame": lambda k: est.estimate(frames[k % len(frames)]),
        "human_state tracker, one frame": lambda k: tracker.update(next(calls) / 60.0, *mvn[k % len(mvn)]),
        "shoes LinkWrenches message": lambda k: convert.link_wrenches_to_msg(feet, "shoes", 1.0 + k / 250.0),
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=300, help="calls per variant")
    args = ap.parse_args(argv)
    print(f"load average at start: {os.getloadavg()}", flush=True)
    work = workloads(args.frames)
    for name, fn in work.items():
        for k in range(30):  # warm: kernels compiled, caches filled
            fn(k)
        base = timed(fn, args.frames)
        print(f"\n{name}: back to back {base * 1e3:.3f} ms (baseline)")
        for gap in GAPS_S:
            t = timed(fn, args.frames, lambda g=gap: time.sleep(g))
            print(f"  after {gap * 1e3:5.1f} ms of sleep   {t * 1e3:7.3f} ms   x{t / base:5.2f}")
        t = timed(fn, max(args.frames // 3, 30), lambda: _spin(0.016))
        print(f"  after  16.0 ms of spinning {t * 1e3:7.3f} ms   x{t / base:5.2f}")
    print(f"\nload average at end: {os.getloadavg()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

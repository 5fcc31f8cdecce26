"""Benchmark: human_state's per-frame work, the normal-equation solves compiled vs numpy, same run.

Run: python benchmarks/bench_tracker.py [--seconds 30] [--rounds 3]

The simulated 60 Hz session (`exo_sim_bridge.sim.bag_export.write_simulated_bag`, `--seconds`
of it) is decoded once; then, alternated `--rounds` times so that a drift of the machine's
speed biases neither, a fresh `HumanStatePipeline` (what `exo reestimate` and the human_state
node run: pairing, IK, joint rates from the gyros and segment rates, accelerations from the
segments) takes every suit message:

- **numpy**: the velocity and acceleration solves' normal equations formed with numpy and solved
  by LAPACK's LU (the solvers' `use_compiled(False)`, the code before `normal_kernels`);
- **compiled**: `normal_kernels.masked_normal_solve` (one Numba kernel, Cholesky).

Printed: ms per frame of the whole pipeline and of the two solves (mean over the frames, the
first 60 frames left out), the ratio numpy / compiled, and the largest difference between the
two runs' joint velocities and accelerations (rad/s, rad/s^2; rounding only).
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np


def load(seconds: float):
    from exo_bag.estimation_pipeline import Names, suit_item
    from exo_bag.reader import BagReader
    from exo_sim_bridge.sim.bag_export import write_simulated_bag

    bag = Path(tempfile.mkdtemp(prefix="bench-tracker-")) / "session"
    write_simulated_bag(bag, seconds, repeat_after=seconds)
    reader, names, items = BagReader(bag), Names(), []
    for m in reader.messages(["/xsens/segments", "/xsens/imu_frame"]):
        kind = "segments" if m.topic == "/xsens/segments" else "imu"
        items.append((kind, suit_item(reader.decode(m), kind, names)))
    return items


def run(items, compiled: bool, skip: int = 60) -> dict:
    from exo_bag.estimation_pipeline import HumanStatePipeline
    from exo_estimation.kinematics.state_assembler import HumanStateParams

    pipe = HumanStatePipeline(HumanStateParams(rate_hz=60.0))
    tracker = pipe.tracker
    tracker.vel.use_compiled(compiled)  # for the link sets built later too
    tracker.acc.use_compiled(compiled)
    solves = [0.0]

    def timed(f):
        def g(*a, **k):
            t0 = time.perf_counter()
            out = f(*a, **k)
            solves[0] += time.perf_counter() - t0
            return out
        return g
    tracker.vel.solve, tracker.acc.solve = timed(tracker.vel.solve), timed(tracker.acc.solve)
    states, total, frames = [], 0.0, 0
    for kind, item in items:
        t0 = time.perf_counter()
        out = pipe.feed(kind, item)
        dt = time.perf_counter() - t0
        if frames >= skip:
            total += dt
        else:  # warming up: neither clock counts yet
            solves[0] = 0.0
        for st in out:
            states.append(np.concatenate([st.velocity, st.acceleration]))
        frames += len(out)
    n = frames - skip
    return {"ms": 1e3 * total / n, "solves_ms": 1e3 * solves[0] / n, "frames": n, "states": np.array(states)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=30.0, help="seconds of the simulated 60 Hz session")
    ap.add_argument("--rounds", type=int, default=3)
    args = ap.parse_args(argv)
    from exo_estimation.kinematics import normal_kernels
    if not normal_kernels.available():
        print("Numba is not in use (EXO_NO_NUMBA?): nothing to compare", file=sys.stderr)
        return 1
    print(f"load average {os.getloadavg()}; decoding {args.seconds:g} s of the simulated session ...", flush=True)
    items = load(args.seconds)
    res: dict = {"numpy": [], "compiled": []}
    for r in range(args.rounds):
        for variant in ("numpy", "compiled"):
            out = run(items, variant == "compiled")
            res[variant].append(out)
            print(f"round {r + 1} {variant:<9} {out['ms']:.3f} ms a frame (the two solves {out['solves_ms']:.3f} ms), "
                  f"{out['frames']} frames", flush=True)
    med = {v: float(np.median([o["ms"] for o in res[v]])) for v in res}
    sol = {v: float(np.median([o["solves_ms"] for o in res[v]])) for v in res}
    diff = float(np.abs(res["numpy"][0]["states"] - res["compiled"][0]["states"]).max())
    print(f"median: numpy {med['numpy']:.3f} ms a frame (solves {sol['numpy']:.3f}), compiled {med['compiled']:.3f} "
          f"(solves {sol['compiled']:.3f}); ratio numpy / compiled {med['numpy'] / med['compiled']:.2f} "
          f"(solves {sol['numpy'] / sol['compiled']:.2f})")
    print(f"largest difference of the joint velocities and accelerations between the two: {diff:.3g}")
    print(f"load average {os.getloadavg()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""Benchmark: `exo study` wall time and sessions per minute with 1 and 2 Dask workers, and the
extrapolation to the full 12-subject study and to 100 subjects on a cluster.

A full session (5 blocks x 24 trials, ~30 000 frames at 60 Hz) takes tens of minutes on one
core, so the default run is a small study measured with 1 then 2 workers of an embedded
LocalCluster (fresh cache each time, the same tasks): ``--subjects 2 --blocks 1 --trials 2`` with
NE + ``--devices`` (paexo). Printed per run: wall time, the time until the cluster is ready,
sessions per minute and the per-session costs from the sessions' own timings (set-up s, ms per
frame per stage: simulation, messages, human_state, estimation). The ratio: sessions/min with 2
workers over 1 worker (2 = perfect scaling on this machine's 2 cores; the machine is shared, so
both runs see the same load only roughly).

Extrapolation from the measured per-frame and set-up costs: a full session's frames
(frames per trial x 24 x 5), the 12-subject study with the four devices (12 x 5 sessions) on 1
and 2 workers, and a 100-subject study on a cluster of ``--cluster-workers`` single-core workers
(sessions are independent tasks: wall = ceil(sessions / workers) x per-session time).
``--subjects 12`` (and the protocol defaults) measures the real thing instead.
"""
from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import math  # noqa: E402
import shutil  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402


def run(workers: int, args, out: Path) -> dict:
    from exo_sim_bridge.study.runner import build_tasks, run_study
    from exo_sim_bridge.study.session import Condition, Protocol
    from exo_sim_bridge.study.subjects import sample_subjects

    protocol = Protocol(blocks=args.blocks, trials=args.trials)
    conds = [Condition.parse("NE")] + [Condition.parse(d) for d in args.devices.split(",")]
    tasks = build_tasks(sample_subjects(args.subjects, 0), conds, protocol)
    shutil.rmtree(out, ignore_errors=True)
    t0 = time.perf_counter()
    results, summary = run_study(tasks, out, workers=workers, force=True, log=lambda m: print("   ", m, flush=True))
    wall = time.perf_counter() - t0
    frames = sum(r["frames"] for r in results)
    stage = {k: sum(r["timing"][k] for r in results) / frames * 1e3
             for k in ("simulation", "messages", "human_state", "estimation")}
    return {"workers": workers, "wall": wall, "startup": summary.get("startup_s", 0.0), "sessions": len(results),
            "per_min": len(results) / wall * 60.0, "frames": frames, "frames_per_trial": frames / len(results) /
            (args.blocks * args.trials), "setup": statistics.mean(r["timing"]["setup"] for r in results),
            "ms_per_frame": stage, "session_s": [r["timing"]["total"] for r in results]}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--subjects", type=int, default=2)
    ap.add_argument("--blocks", type=int, default=1)
    ap.add_argument("--trials", type=int, default=2)
    ap.add_argument("--devices", default="paexo")
    ap.add_argument("--cluster-workers", type=int, default=64)
    args = ap.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="bench_study_"))
    try:
        runs = []
        for w in (1, 2):
            print(f"== {w} worker(s)", flush=True)
            r = run(w, args, tmp / f"w{w}")
            runs.append(r)
            st = ", ".join(f"{k} {v:.1f}" for k, v in r["ms_per_frame"].items())
            print(f"{w} worker(s): {r['sessions']} sessions, {r['frames']} frames, wall {r['wall']:.1f} s "
                  f"(cluster ready after {r['startup']:.1f} s), {r['per_min']:.2f} sessions/min; per session: "
                  f"set-up {r['setup']:.1f} s, ms/frame: {st}", flush=True)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    one, two = runs
    print(f"ratio sessions/min 2 workers / 1 worker: {two['per_min'] / one['per_min']:.2f} (2.00 = linear)")
    # extrapolation from the 1-worker per-frame costs (the 2-worker ones include the contention)
    fpt = statistics.mean(r["frames_per_trial"] for r in runs)
    ne_ms = sum(one["ms_per_frame"].values())
    full_frames = fpt * 24 * 5
    n_cond = 1 + len(args.devices.split(","))
    session_s = one["setup"] + full_frames * ne_ms / 1e3
    print(f"full session (5 x 24 trials, ~{full_frames:.0f} frames at {fpt:.0f} frames/trial): ~{session_s / 60:.1f} min "
          f"on one core at the measured {ne_ms:.1f} ms/frame")
    n12 = 12 * 5  # NE + paexo, pam, sees, cam
    # with 2 workers a session takes longer (two sessions share the machine): the measured factor
    contention = statistics.mean(two["session_s"]) / statistics.mean(one["session_s"])
    for w in (1, 2):
        wall = math.ceil(n12 / w) * session_s * (contention if w == 2 else 1.0)
        print(f"exo study --subjects 12 (60 sessions) on {w} worker(s): ~{wall / 3600:.1f} h "
              f"({60 / (wall / 60):.2f} sessions/min), extrapolated"
              + (f"; per-session slow-down with 2 workers {contention:.2f}x" if w == 2 else ""))
    cw = args.cluster_workers
    wall100 = math.ceil(100 * 5 / cw) * session_s
    print(f"100 subjects x 5 sessions on a {cw}-worker cluster: ~{wall100 / 3600:.1f} h "
          f"({100 * 5 * session_s / 3600:.0f} core-hours; the {n_cond}-condition runs here measured "
          f"{one['ms_per_frame']['simulation']:.1f} ms/frame simulation, "
          f"{one['ms_per_frame']['human_state']:.1f} human_state, {one['ms_per_frame']['estimation']:.1f} estimation)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

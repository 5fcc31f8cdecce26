"""Benchmark: does watching the subject slow the graph? Estimator latency without and with the view.

The simulated overhead session (the `overhead_ne` profile as `exo demo` runs it: sim_human
(direct topics, 60 Hz) -> human_state -> torque_estimator, game_targets, bag_recorder), in one
run, alternating (`--repeats` times each):

- **without** the view: the profile without human_viz, no `exo view`;
- **server**: human_viz in the graph (/tf at 30 Hz and markers at 20 Hz, both drawn right after a
  frame's torques, recorded too) and `exo view` serving the page (its ROS subscriptions and
  drawing loop running) but no browser: what the graph's machine pays when the page is watched
  from another computer;
- **browser**: the same with a headless Chromium (Debian's /usr/bin/chromium driven by
  playwright, software WebGL: this machine has no GPU) showing the page on the same 2 cores for
  the whole session: the worst case, a lab PC without a graphics card;
- **server_on_state** (on request, ``--variants without,server,server_on_state``): as server, but
  human_viz draws /tf on each state's arrival (``draw_after: state``, what it did before it waited
  for the torques).

From each bag (the recorder's arrival times of messages with the same header stamp, as
bench_latency.py): imu_frame -> human_state, human_state -> joint_torques and end to end
(imu_frame -> joint_torques), median / p99 / max, and the frames without an estimate. Printed:
each run with the CPU used by the graph's nodes (human_viz included), by `exo view` and by the
browser (% of one core over the session), then per variant the mean over its repeats and the
ratio and difference against "without". The noise is the spread between repeats of the same
variant: a difference no larger than that spread is within the noise.
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_latency import analyse  # noqa: E402
from view_session import View  # noqa: E402

RATE = 60.0


def _profile(tmp: Path, with_view: bool, viz_overrides: dict | None = None) -> Path:
    """overhead_ne with absolute params paths; without human_viz for the baseline; `viz_overrides`:
    human_viz parameters of the variant."""
    from exo_bringup.graph_tools.profile import find_profile

    src = find_profile("overhead_ne")
    data = yaml.safe_load(src.read_text(encoding="utf-8"))
    nodes = []
    for n in data["nodes"]:
        if n["name"] == "human_viz" and not with_view:
            continue
        n["parameters"] = [str((src.parent / p).resolve()) if isinstance(p, str) else p for p in n.get("parameters", [])]
        if n["name"] == "human_viz" and viz_overrides:
            n["parameters"].append(dict(viz_overrides))
        nodes.append(n)
    data["nodes"] = nodes
    tag = "view" if with_view else "noview"
    tag += "".join(f"_{k}-{v}" for k, v in (viz_overrides or {}).items())
    out = tmp / f"overhead_ne_{tag}.yaml"
    out.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return out


class CpuSampler:
    """CPU seconds of this worktree's node processes, of `exo view` and of the browser, sampled
    every 0.5 s while the session runs (a process's last sample counts once it has ended)."""

    GROUPS = ("graph", "human_viz", "exo view", "browser")

    def __init__(self):
        import threading

        self.install = str(Path(__file__).resolve().parents[1] / "exo_ws" / "install")
        self.seen: dict[int, tuple[str, float]] = {}
        self._stop = threading.Event()
        self._th = threading.Thread(target=self._run, daemon=True)
        self._th.start()

    def _group(self, p) -> str | None:
        cmd = " ".join(p.cmdline())
        if "exo_bringup.cli view" in cmd:
            return "exo view"
        if self.install in cmd and "exo_bringup.cli" not in cmd:
            return "human_viz" if "/human_viz" in cmd else "graph"
        if "chromium" in cmd.split(" ")[0] and os.getpid() in [a.pid for a in p.parents()]:
            return "browser"
        return None

    def _run(self) -> None:
        import psutil
        while not self._stop.is_set():
            for p in psutil.process_iter():
                try:
                    g = self._group(p)
                    if g:
                        t = p.cpu_times()
                        self.seen[p.pid] = (g, t.user + t.system)
                except (psutil.Error, OSError):
                    pass
            self._stop.wait(0.5)

    def stop(self) -> dict:
        self._stop.set()
        self._th.join()
        out = dict.fromkeys(self.GROUPS, 0.0)
        for g, t in self.seen.values():
            out[g] += t
        return out


VARIANTS = ("without", "server", "browser", "server_on_state")
# human_viz parameters of a variant: server_on_state draws /tf on each state's arrival (draw_after:
# state), as before human_viz waited for the torques (the A/B of that change, in one run)
VIZ_OVERRIDES = {"server_on_state": {"draw_after": "state"}}


def run_one(tmp: Path, k: int, variant: str, duration: float, env: dict) -> dict:
    import psutil

    from exo_bringup import demo

    d = tmp / f"run{k}_{variant}"
    d.mkdir(parents=True)
    with_view = variant != "without"
    view = View(env, browser=variant == "browser") if with_view else None
    profile = _profile(tmp, with_view, VIZ_OVERRIDES.get(variant))
    sampler = CpuSampler()
    t0 = time.monotonic()
    load0 = os.getloadavg()[0]
    cpu0 = psutil.cpu_times()
    try:
        bag = demo.run_session("NE", profile, d, duration, env, progress=lambda *_: None,
                               wall_limit=60.0 + 4 * duration)
    finally:
        cpu1 = psutil.cpu_times()
        seen = view.close() if view is not None else ""
        cpu = sampler.stop()
    wall = time.monotonic() - t0
    busy = (cpu1.user + cpu1.system - cpu0.user - cpu0.system) / max(1e-9, wall * psutil.cpu_count())
    res = analyse(bag, RATE, int(round(duration * RATE)))
    # frames of the session that got no estimate (sent = what sim_human streamed: the imu frames)
    res["drops"] = res["imu"] - res["matched"]
    return res | {"variant": variant, "seen": seen, "load": load0, "machine_busy": busy, "wall": wall,
                  "cpu_pct": {g: 100.0 * v / wall for g, v in cpu.items()}}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=20.0, help="simulated s per session (default 20)")
    ap.add_argument("--repeats", type=int, default=2, help="runs of each variant, alternated (default 2)")
    ap.add_argument("--variants", default="without,server,browser", help=f"among {', '.join(VARIANTS)}")
    args = ap.parse_args(argv)
    variants = [v.strip() for v in args.variants.split(",") if v.strip()]
    if "without" not in variants or set(variants) - set(VARIANTS):
        ap.error(f"--variants: a list of {', '.join(VARIANTS)} including 'without'")
    import tempfile

    from exo_runtime.domain import reserve_domain_id

    env = dict(os.environ)
    env["ROS_DOMAIN_ID"] = str(reserve_domain_id())
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    tmp = Path(tempfile.mkdtemp(prefix="bench-view-latency-"))
    print(f"load average at start: {os.getloadavg()}; ROS_DOMAIN_ID {env['ROS_DOMAIN_ID']}; {tmp}", flush=True)
    results = []
    for k in range(args.repeats):
        for variant in variants:
            print(f"== run {k + 1}/{args.repeats}, view: {variant}, {args.duration:g} s simulated ...", flush=True)
            r = run_one(tmp, k, variant, args.duration, env)
            results.append(r)
            for name, (med, p99, mx) in r["stats"].items():
                print(f"   {name:<15} median {med:6.2f} ms  p99 {p99:7.2f} ms  max {mx:7.2f} ms")
            print(f"   imu frames {r['imu']}, estimates matched {r['matched']}, without estimate {r['drops']}; "
                  f"load {r['load']:.1f}, machine busy {100 * r['machine_busy']:.0f} %; wall {r['wall']:.0f} s; "
                  f"CPU (% of a core) "
                  + ", ".join(f"{g} {v:.0f}" for g, v in r["cpu_pct"].items())
                  + (f"; the page showed {r['seen']} N m" if r["seen"] else ""), flush=True)
    print(f"\nload average at end: {os.getloadavg()}")
    print(f"{'view':<8} {'e2e median ms (runs)':>30} {'e2e p99 ms (runs)':>30} {'no estimate':>12} "
          f"{'CPU % of a core: graph / human_viz / exo view / browser':>58}")
    summary = {}
    for v in variants:
        rs = [r for r in results if r["variant"] == v]
        med = np.array([r["stats"]["end to end"][0] for r in rs])
        p99 = np.array([r["stats"]["end to end"][1] for r in rs])
        summary[v] = (med, p99)
        cpu = {g: np.mean([r["cpu_pct"][g] for r in rs]) for g in CpuSampler.GROUPS}
        print(f"{v:<8} {med.mean():>8.2f} ({' '.join(f'{x:.2f}' for x in med):>19}) "
              f"{p99.mean():>8.2f} ({' '.join(f'{x:.1f}' for x in p99):>19}) {sum(r['drops'] for r in rs):>12d} "
              f"{cpu['graph']:>34.0f} / {cpu['human_viz']:.0f} / {cpu['exo view']:.0f} / {cpu['browser']:.0f}")
    m0, p0 = summary["without"]
    noise_med = np.ptp(m0) if len(m0) > 1 else float("nan")
    noise_p99 = np.ptp(p0) if len(p0) > 1 else float("nan")
    for v in variants[1:]:
        m1, p1 = summary[v]
        print(f"{v} vs without: median {m1.mean() - m0.mean():+.2f} ms (x{m1.mean() / m0.mean():.3f}), "
              f"p99 {p1.mean() - p0.mean():+.2f} ms (x{p1.mean() / p0.mean():.3f}); noise (spread of the "
              f"'without' repeats): median {noise_med:.2f} ms, p99 {noise_p99:.2f} ms")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

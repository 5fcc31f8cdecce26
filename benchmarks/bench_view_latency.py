"""Benchmark: does watching the subject slow the graph? Estimator latency without and with the view.

The simulated overhead session (the `overhead_ne` profile as `exo demo` runs it: sim_human
(direct topics, 60 Hz) -> human_state -> torque_estimator, game_targets, bag_recorder), in one
run, alternating (`--repeats` times each):

- **without** the view: the profile without human_viz, no `exo view`;
- **with** the view: human_viz in the graph (/tf every state, markers at 30 Hz, recorded too) and
  `exo view` on a free port with a headless Chromium (Debian's /usr/bin/chromium driven by
  playwright) showing the page for the whole session.

From each bag (the recorder's arrival times of messages with the same header stamp, as
bench_latency.py): imu_frame -> human_state, human_state -> joint_torques and end to end
(imu_frame -> joint_torques), median / p99 / max, and the frames without an estimate. Printed:
each run, then per variant the mean over its repeats with the spread, and the with/without ratio
of the end-to-end median and p99. The noise is the spread between repeats of the same variant:
the difference with - without is "within the noise" when it is no larger than that spread.
"""
from __future__ import annotations

import argparse
import os
import socket
import sys
import time
from pathlib import Path

import numpy as np
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_latency import CHROMIUM_ARGS, analyse  # noqa: E402

RATE = 60.0


def _profile(tmp: Path, with_view: bool) -> Path:
    """overhead_ne with absolute params paths; without human_viz for the baseline."""
    from exo_bringup.graph_tools.profile import find_profile

    src = find_profile("overhead_ne")
    data = yaml.safe_load(src.read_text(encoding="utf-8"))
    nodes = []
    for n in data["nodes"]:
        if n["name"] == "human_viz" and not with_view:
            continue
        n["parameters"] = [str((src.parent / p).resolve()) if isinstance(p, str) else p for p in n.get("parameters", [])]
        nodes.append(n)
    data["nodes"] = nodes
    out = tmp / f"overhead_ne_{'view' if with_view else 'noview'}.yaml"
    out.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return out


class View:
    """`exo view` on a free port and a headless Chromium showing the page."""

    def __init__(self, env: dict):
        import subprocess
        import threading

        from playwright.sync_api import sync_playwright

        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            self.port = s.getsockname()[1]
        self.proc = subprocess.Popen([sys.executable, "-m", "exo_bringup.cli", "view", "--port", str(self.port)],
                                     env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                     start_new_session=True)
        for line in self.proc.stdout:
            if "open http://" in line:
                break
        threading.Thread(target=lambda: [None for _ in self.proc.stdout], daemon=True).start()
        self.pw = sync_playwright().start()
        self.browser = self.pw.chromium.launch(executable_path="/usr/bin/chromium", headless=True, args=CHROMIUM_ARGS)
        self.page = self.browser.new_page(viewport={"width": 1100, "height": 760})
        self.page.goto(f"http://127.0.0.1:{self.port}/")
        self.page.wait_for_selector("#exo-stale", timeout=60000)

    def close(self) -> str:
        import signal
        seen = self.page.inner_text("#exo-effort-whole_body")
        self.browser.close()
        self.pw.stop()
        os.killpg(self.proc.pid, signal.SIGINT)
        self.proc.wait(timeout=30)
        return seen


def run_one(tmp: Path, k: int, with_view: bool, duration: float, env: dict) -> dict:
    import psutil

    from exo_bringup import demo

    d = tmp / f"run{k}_{'view' if with_view else 'noview'}"
    d.mkdir(parents=True)
    view = View(env) if with_view else None
    t0 = time.monotonic()
    load0 = os.getloadavg()[0]
    cpu0 = psutil.cpu_times()
    bag = demo.run_session("NE", _profile(tmp, with_view), d, duration, env, progress=lambda *_: None,
                           wall_limit=60.0 + 4 * duration)
    cpu1 = psutil.cpu_times()
    seen = view.close() if view is not None else ""
    busy = (cpu1.user + cpu1.system - cpu0.user - cpu0.system) / max(1e-9, (time.monotonic() - t0) * psutil.cpu_count())
    res = analyse(bag, RATE, int(round(duration * RATE)))
    # frames of the session that got no estimate (sent = what sim_human streamed: the imu frames)
    res["drops"] = res["imu"] - res["matched"]
    return res | {"view": with_view, "seen": seen, "load": load0, "machine_busy": busy}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=20.0, help="simulated s per session (default 20)")
    ap.add_argument("--repeats", type=int, default=2, help="runs of each variant, alternated (default 2)")
    args = ap.parse_args(argv)
    import tempfile

    from exo_runtime.domain import reserve_domain_id

    env = dict(os.environ)
    env["ROS_DOMAIN_ID"] = str(reserve_domain_id())
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    tmp = Path(tempfile.mkdtemp(prefix="bench-view-latency-"))
    print(f"load average at start: {os.getloadavg()}; ROS_DOMAIN_ID {env['ROS_DOMAIN_ID']}; {tmp}", flush=True)
    results = []
    for k in range(args.repeats):
        for with_view in (False, True):
            print(f"== run {k + 1}/{args.repeats} {'WITH' if with_view else 'without'} the view, "
                  f"{args.duration:g} s simulated ...", flush=True)
            r = run_one(tmp, k, with_view, args.duration, env)
            results.append(r)
            for name, (med, p99, mx) in r["stats"].items():
                print(f"   {name:<15} median {med:6.2f} ms  p99 {p99:7.2f} ms  max {mx:7.2f} ms")
            print(f"   imu frames {r['imu']}, estimates matched {r['matched']}, without estimate {r['drops']}; "
                  f"load {r['load']:.1f}, machine busy {100 * r['machine_busy']:.0f} %"
                  + (f"; the page showed {r['seen']} N m" if with_view else ""), flush=True)
    print(f"\nload average at end: {os.getloadavg()}")
    print(f"{'view':<8} {'e2e median ms':>22} {'e2e p99 ms':>22} {'state->torques median':>22} {'no estimate':>12}")
    summary = {}
    for v in (False, True):
        rs = [r for r in results if r["view"] == v]
        med = np.array([r["stats"]["end to end"][0] for r in rs])
        p99 = np.array([r["stats"]["end to end"][1] for r in rs])
        st = np.array([r["stats"]["state->torques"][0] for r in rs])
        summary[v] = (med, p99)
        print(f"{'with' if v else 'without':<8} {med.mean():>8.2f} (runs {' '.join(f'{x:.2f}' for x in med)})"
              f" {p99.mean():>8.2f} (runs {' '.join(f'{x:.2f}' for x in p99)})"
              f" {st.mean():>10.2f} {sum(r['drops'] for r in rs):>12d}")
    (m0, p0), (m1, p1) = summary[False], summary[True]
    noise_med = max(np.ptp(m0), np.ptp(m1)) if len(m0) > 1 else float("nan")
    noise_p99 = max(np.ptp(p0), np.ptp(p1)) if len(p0) > 1 else float("nan")
    print(f"ratio with/without: median {m1.mean() / m0.mean():.3f}, p99 {p1.mean() / p0.mean():.3f}")
    print(f"difference with - without: median {m1.mean() - m0.mean():+.2f} ms (noise: spread between repeats "
          f"{noise_med:.2f} ms), p99 {p1.mean() - p0.mean():+.2f} ms (noise {noise_p99:.2f} ms)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

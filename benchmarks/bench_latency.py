"""Benchmark: sensor-to-torque latency of the live graph, one process per node vs one process.

For each suit rate (`--rates`, default 60 and 240 Hz) and deployment, in the same run:

- the graph of a lab session with the real ingestion path: `fake_mvn_sender` (MVN datagrams of
  the model's motion, UDP) -> xsens_ingest -> human_state -> torque_estimator, shoes from
  `fake_shoe_sender` (1 kHz lines, UDP) -> insole_ingest (decimated to 250 Hz), and bag_recorder
  taking /xsens/imu_frame, /human_state, /joint_torques;
- deployments: `separate` (one process per node, the default) and `one_process` (the profile's
  `one_process:` list: ingestion, human_state and torque_estimator in one process, direct hand-off);
  `suit_process` (on request): the suit's chain in one process, insole_ingest a process of its own;
- executors (`--executors`, default `events`): every node process's rclpy executor
  (``EXO_EXECUTOR``: `events`, rclpy's EventsExecutor, the default; `single`, the
  SingleThreadedExecutor), so that both can be compared in the same run;
- `--before COMMIT`: every variant also runs with the node code of that commit (its Python
  packages extracted with `git archive` and put first on the nodes' PYTHONPATH, its Numba kernels
  compiled into its own cache before the runs; the interfaces are this build's), so that a change
  is measured against its baseline in the same run;
- the variants of one repeat run in turn (deployment, view, executor, code), repeats after
  each other, so that a drift of the machine's speed during the run biases none of them;
- `--pin no,yes`: also with the profile's ``cpu_affinity``: the one process (separate: xsens_ingest,
  human_state and torque_estimator) on the last CPU, the recorder (and insole_ingest, human_viz),
  the senders, the view's server and browser and this script on the others (suit_process: the
  composed suit chain on the last CPU, insole_ingest's process with the others);
- the senders start once the graph is up; they stream for `--seconds` (>= 60 for the record);
- `--estimate-rate HZ`: human_state's `decimation` set to suit rate / HZ (e.g. 240 Hz estimated at
  60 Hz: every 4th suit frame becomes a state and torques; the suit stream is still ingested and
  recorded whole). The drops then count the frames meant to be estimated, and the suit frames
  missing from the bag are counted apart.

From the bag (recorder arrival times of messages with the same header stamp): per-hop latency
(imu_frame -> human_state -> joint_torques) and end to end (imu_frame -> joint_torques),
median / p99 / max, in the first 3 s and after; and **sensor -> torques**: the recorder's
arrival of /joint_torques minus its stamp. The stamp is the MVN sample's send time on this
machine's clock (xsens_ingest's `StampMapper`: sender time + the smallest receive delay), so
this one also counts the time a datagram waits in the ingestion's socket; **at publication**:
the same, measured by torque_estimator itself when it hands the torques to the publisher (its
closing line, `exo_runtime.latency`), so without the recorder's share. The imu_frame-based
figures cannot: a saturated ingestion publishes /xsens/imu_frame late, and the late part is
invisible to them (2026-12-17, one_process at 60 Hz on a slow day: end to end p99 27 ms, while
the torques arrived up to 2.4 s after their sample was sent); drops (frames sent by the suit that miss a
state or an estimate); CPU per process (psutil, user + system over the run). The baseline is the
separate deployment at the same rate: the one-process p99 is printed as a ratio against it.
Targets: end-to-end p99 <= 5 ms at 60 Hz, 240 Hz sustained with 0 drops, first 3 s no worse
than the rest.

`--with-view`: each configuration runs twice in the same run (`--repeats` times each, alternated):
without and with the subject's view, i.e. human_viz in the graph (subscribing /human_state,
/joint_torques, ..., publishing /tf and the markers, recorded too) plus `exo view` on a free
port with a headless Chromium (Debian's /usr/bin/chromium driven by playwright) showing the page
for the whole stream. The "with view" p99 is printed as a ratio against "without view", and the
spread between repeats of the same variant tells the noise. `--view-rates 20,10,5`: the view at
each of these drawing rates (`exo view --rate`) as variants of their own; `--view-args '--max-fps
3'`: more options of `exo view`.
"""
from __future__ import annotations

import argparse
import os
import socket
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np
import yaml

TOPICS = ("/xsens/imu_frame", "/human_state", "/joint_torques")
CHAIN = ("xsens_ingest", "insole_ingest", "human_state", "torque_estimator")
NODE_PACKAGES = ("exo_estimation", "exo_runtime", "exo_bringup", "exo_bag", "exo_viz")  # what the graph runs


def before_env(env: dict, commit: str, root: Path) -> dict:
    """`env` with the Python packages of `commit` first on PYTHONPATH (extracted under `root`);
    checks that a child process imports them."""
    from baseline_code import extract, pythonpath_env, warm_kernels
    src = extract(commit, root)
    out = pythonpath_env(env, src, NODE_PACKAGES)
    warm_kernels(out)  # its nodes then start as this build's do, from a filled Numba cache
    got = subprocess.run([sys.executable, "-c", "import exo_estimation; print(exo_estimation.__file__)"], env=out,
                         capture_output=True, text=True).stdout.strip()
    if not got.startswith(str(src)):
        raise RuntimeError(f"the before code of {commit} is not what the nodes import ({got})")
    return out
SHOES_LEAD_S = 1.0


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def split_cpus() -> tuple[set, set]:
    """(the last CPU, the others): the one process's and everything else's with --pin."""
    have = set(os.sched_getaffinity(0))
    return {max(have)}, have - {max(have)}


def profile(tmp: Path, rate: float, deployment: str, mvn_port: int, shoe_port: int, bag: Path,
            with_view: bool = False, pin: bool = False, decimation: int = 1) -> Path:
    urdf = "exoSubject01"
    params = {
        "xsens_ingest": {"port": mvn_port, "mvn_rate_hz": rate},
        "insole_ingest": {"port": shoe_port, "input_rate_hz": 1000.0, "decimation": 4, "urdf_path": urdf},
        "human_state": {"urdf_path": urdf, "rate_hz": rate, "decimation": decimation},
        # two independent streams, each stamped on arrival: their stamps may be a few ms apart
        "torque_estimator": {"urdf_path": urdf, "session": "NE", "sync_tolerance_s": 0.02},
        "bag_recorder": {"bag_path": str(bag), "topics": [*TOPICS, "/shoes/wrenches"], "discovery_period": 0.2},
    }
    pf = tmp / "params.yaml"
    pf.write_text(yaml.safe_dump({k: {"ros__parameters": v} for k, v in params.items()}))
    nodes = [{"package": "exo_estimation", "executable": n, "name": n, "parameters": [str(pf)]} for n in CHAIN]
    if with_view:
        params["human_viz"] = {"urdf_path": urdf}
        params["bag_recorder"]["topics"] += ["/tf", "/viz/markers", "/robot_description"]
        pf.write_text(yaml.safe_dump({k: {"ros__parameters": v} for k, v in params.items()}))
        nodes.append({"package": "exo_viz", "executable": "human_viz", "name": "human_viz", "parameters": [str(pf)]})
    nodes.append({"package": "exo_bag", "executable": "bag_recorder", "name": "bag_recorder", "parameters": [str(pf)]})
    data = {"env": {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1"}, "nodes": nodes}
    if deployment == "one_process":
        data["one_process"] = list(CHAIN)
    elif deployment == "suit_process":
        data["one_process"] = [n for n in CHAIN if n != "insole_ingest"]
    if pin:
        chain, rest = split_cpus()
        if deployment == "separate":  # the suit's chain on one CPU, the shoes and the recorder on the other
            data["cpu_affinity"] = {n: sorted(chain) for n in CHAIN if n != "insole_ingest"} | {"others": sorted(rest)}
        else:
            data["cpu_affinity"] = {"one_process": sorted(chain), "others": sorted(rest)}
    path = tmp / f"latency_{deployment}_{rate:g}{'_view' if with_view else ''}{'_pinned' if pin else ''}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def _cpu(procs) -> dict:
    out = {}
    for p in procs:
        try:
            t = p.cpu_times()
            out[p.pid] = (" ".join(p.cmdline()[:2]), t.user + t.system)
        except Exception:  # noqa: BLE001 - a process that ended
            pass
    return out


def pin_process(pid: int, cpus: set) -> None:
    """Every thread of process `pid` on `cpus` (sched_setaffinity is per thread; threads created
    later inherit their creator's set)."""
    for tid in os.listdir(f"/proc/{pid}/task"):
        try:
            os.sched_setaffinity(int(tid), cpus)
        except OSError:  # a thread that ended
            pass


def run_one(rate: float, deployment: str, seconds: float, env: dict, with_view: bool = False,
            pin: bool = False, decimation: int = 1, view_args: tuple = ()) -> dict:
    import psutil

    tmp = Path(tempfile.mkdtemp(prefix=f"bench-latency-{deployment}-"))
    mvn_port, shoe_port = _free_port(), _free_port()
    bag = tmp / "bag"
    prof = profile(tmp, rate, deployment, mvn_port, shoe_port, bag, with_view, pin, decimation)
    launch = subprocess.Popen([sys.executable, "-m", "exo_bringup.cli", "launch", str(prof), "--timeout", "10"],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
                              start_new_session=True)
    log = []
    import threading

    def reader():
        for line in launch.stdout:
            log.append(line.rstrip())
    th = threading.Thread(target=reader, daemon=True)
    th.start()
    deadline = time.monotonic() + 90
    # ready: every estimator has warmed up and the recorder has subscribed (it logs its topics)
    while time.monotonic() < deadline:
        text = "\n".join(log)
        if (text.count("warmed up") >= 2 and text.count("listening on UDP") >= 2 and "recording /joint_torques" in text
                and "recording /xsens/imu_frame" in text):
            break
        if launch.poll() is not None:
            raise RuntimeError("graph failed:\n" + "\n".join(log[-30:]))
        time.sleep(0.2)
    from view_session import View, browser_cpu_s

    chain_cpu, rest_cpus = split_cpus()
    if pin:  # the graph's processes by the profile (cpu_affinity); the senders, the view's server and
        # browser (started from this script: they inherit it) and this script here
        pin_process(os.getpid(), rest_cpus)
    view = (View(env, rate_hz=None if with_view is True else float(with_view), extra=view_args)
            if with_view else None)
    time.sleep(3.0)  # DDS endpoints matched (recorder <-> publishers)
    parent = psutil.Process(launch.pid)
    kids = parent.children(recursive=True)
    cpu0 = _cpu(kids)
    browser0 = browser_cpu_s() if view is not None else 0.0
    # the shoes first: their sender takes ~3 s to start (its imports) against ~1 s for the suit's,
    # and until the first shoe sample every state waits for the shoes (startup_timeout_s) and is then
    # rejected (feet and LeftHand unmeasured): a sender artefact, not the graph's start-up transient.
    # The suit starts once the shoe stream has flowed for SHOES_LEAD_S.
    shoes = subprocess.Popen(["fake_shoe_sender", "--port", str(shoe_port), "--rate", "1000",
                              "--duration", str(seconds + SHOES_LEAD_S + 2.0)], env=env,
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if pin:
        pin_process(shoes.pid, rest_cpus)
    first = shoes.stdout.readline()
    if "streaming" not in first:
        raise RuntimeError(f"fake_shoe_sender did not start: {first}")
    time.sleep(SHOES_LEAD_S)
    senders = [subprocess.Popen(["fake_mvn_sender", "--port", str(mvn_port), "--rate", str(rate),
                                 "--duration", str(seconds)], env=env,
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True), shoes]
    if pin:
        pin_process(senders[0].pid, rest_cpus)
    for s in senders:
        s.wait(timeout=seconds + 60)
    time.sleep(1.5)
    cpu1 = _cpu(kids)
    view_seen = ""
    browser = browser_cpu_s() - browser0 if view is not None else 0.0
    if view is not None:
        view_seen = view.seen()
        view_cpu = _cpu([psutil.Process(view.proc.pid)])
        view.close()
    import signal
    os.killpg(launch.pid, signal.SIGINT)
    launch.wait(timeout=60)
    th.join(timeout=5)
    if pin:
        os.sched_setaffinity(0, chain_cpu | rest_cpus)
    wall = seconds
    cpu = {cpu1[p][0]: 100.0 * (cpu1[p][1] - cpu0.get(p, (None, cpu1[p][1]))[1]) / wall for p in cpu1}
    sent = int(round(seconds * rate))
    try:
        res = analyse(bag, rate, sent, decimation)
    except RuntimeError:
        print("\n".join(line for line in log[-60:] if "recording /" not in line), file=sys.stderr)
        raise
    res["at_publication"] = at_publication(log)
    if view is not None:
        cpu["exo view (total over the run, s)"] = next(iter(view_cpu.values()), ("", 0.0))[1]
        cpu["the browser (Chromium, all its processes)"] = 100.0 * browser / wall
    return res | {"cpu": cpu, "deployment": deployment, "rate": rate, "log": log, "view": with_view,
                  "view_seen": view_seen}


def analyse(bag: Path, rate: float, sent: int, decimation: int = 1) -> dict:
    from exo_bag.reader import BagReader

    arrival = {t: {} for t in TOPICS}
    for m in BagReader(bag).messages(list(TOPICS)):
        st = m.decode().header.stamp
        arrival[m.topic][st.sec * 10**9 + st.nanosec] = m.timestamp
    imu, hs, tau = (arrival[t] for t in TOPICS)
    stamps = sorted(set(imu) & set(tau))
    if not stamps:
        raise RuntimeError(f"{bag}: no joint_torques matching an imu_frame stamp")
    t0 = stamps[0]
    lat = {"imu->state": [], "state->torques": [], "end to end": [], "sensor->torques": []}
    early = []
    for s in stamps:
        e = (tau[s] - imu[s]) * 1e-6
        lat["end to end"].append(e)
        lat["sensor->torques"].append((tau[s] - s) * 1e-6)
        early.append(s - t0 < 3e9)
        if s in hs:
            lat["imu->state"].append((hs[s] - imu[s]) * 1e-6)
            lat["state->torques"].append((tau[s] - hs[s]) * 1e-6)
    e2e, early = np.array(lat["end to end"]), np.array(early)
    stats = {k: _stats(np.array(v)) for k, v in lat.items()}
    return {"stats": stats, "first3": _stats(e2e[early]), "rest": _stats(e2e[~early]), "sent": sent,
            "imu": len(imu), "states": len(hs), "torques": len(tau), "matched": len(stamps),
            "expected": -(-sent // decimation), "drops": -(-sent // decimation) - len(stamps),
            "suit_lost": sent - len(imu), "decimation": decimation}


def at_publication(log: list[str]) -> tuple:
    """(median, p99, max) ms of sensor -> torques as torque_estimator measured it when publishing
    (its closing line; exo_runtime.latency): without the hop to the recorder and the recorder's
    own scheduling. NaN when the line is missing."""
    import re

    for line in log:
        m = re.search(r"sensor -> torques at publication median ([0-9.na]+) p99 ([0-9.na]+) max ([0-9.na]+) ms", line)
        if m:
            return tuple(float(x) for x in m.groups())
    return (float("nan"),) * 3


def _stats(a: np.ndarray) -> tuple:
    if len(a) == 0:
        return (float("nan"),) * 3
    return float(np.median(a)), float(np.percentile(a, 99)), float(a.max())


def _view_label(v, long: bool = False, va: str = "") -> str:
    """A view variant's label: False (none), True (exo view's own rate), a rate in Hz; its options."""
    if not v:
        return "without view" if long else "no"
    rate = "" if v is True else f"{v:g}Hz"
    opts = f" [{va}]" if va else ""
    return f"with view{' at ' + rate if rate else ''}{opts}" if long else (rate or "yes") + opts


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--rates", default="60,240")
    ap.add_argument("--deployments", default="separate,one_process")
    ap.add_argument("--with-view", action="store_true",
                    help="run every configuration without and with the view (human_viz + exo view + a browser)")
    ap.add_argument("--view-rates", default="",
                    help="with --with-view: the view's drawing rates to compare (exo view --rate), e.g. 20,10; "
                         "default: exo view's own")
    ap.add_argument("--view-args", default="",
                    help="with --with-view: more `exo view` options, e.g. '--max-fps 5'; alternatives separated by "
                         "'|' are variants of their own, e.g. '|--pixel-ratio 0.5' (without, then with)")
    ap.add_argument("--repeats", type=int, default=1, help="runs of each variant (alternated), for the noise")
    ap.add_argument("--executors", default="events", help="node executors to compare: events,single")
    ap.add_argument("--before", default="", help="also run every variant with the node code of this commit")
    ap.add_argument("--estimate-rate", type=float, default=0.0,
                    help="estimate at this rate (human_state decimation = suit rate / this); 0: every frame")
    ap.add_argument("--pin", default="no", help="no,yes: also (or only) run with the one process on the last "
                    "CPU (profile cpu_affinity; separate: the suit's chain) and every other process, senders "
                    "included, on the others")
    args = ap.parse_args(argv)
    pins = [x.strip() == "yes" for x in args.pin.split(",")]
    env = dict(os.environ)
    env.setdefault("ROS_DOMAIN_ID", str(150 + os.getpid() % 50))
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    rates = [float(r) for r in args.rates.split(",")]
    deps = [d.strip() for d in args.deployments.split(",")]
    results = []
    print(f"load average at start: {os.getloadavg()}", flush=True)
    view_rates = [float(x) for x in args.view_rates.split(",") if x.strip()]
    # a variant: (False, "") (no view), or (True: the view at exo view's own rate, or its rate in Hz;
    # the `exo view` options of that variant)
    view_arg_sets = [a.strip() for a in args.view_args.split("|")] if args.view_args else [""]
    variants = [(False, "")] + ([(v, va) for v in (view_rates or [True]) for va in view_arg_sets]
                                if args.with_view else [])
    executors = [e.strip() for e in args.executors.split(",")]
    # every variant once per repeat, in turn: a machine whose speed drifts during the run
    # biases no variant
    codes = {"": env}
    if args.before:
        codes = {f"before {args.before}": before_env(env, args.before, Path(tempfile.gettempdir()) / "bench-latency"),
                 "": env}
    runs = [(rate, dep, v, ex, code, pin) for rate in rates for _ in range(args.repeats) for dep in deps
            for v in variants for ex in executors for code in codes for pin in pins]
    for rate, dep, (v, va), ex, code, pin in runs:
        if True:
            print(f"== {dep} at {rate:g} Hz for {args.seconds:g} s, {ex} executor{' WITH the view' if v else ''}"
                  f"{f' at {v:g} Hz' if v is not True and v else ''}{f' ({va})' if va else ''}"
                  f"{f', code {code}' if code else ''}{', pinned' if pin else ''} ...", flush=True)
            dec = max(1, int(round(rate / args.estimate_rate))) if args.estimate_rate > 0 else 1
            r = run_one(rate, dep, args.seconds, dict(codes[code], EXO_EXECUTOR=ex), with_view=v, pin=pin,
                        decimation=dec, view_args=tuple(va.split()))
            r["executor"] = ex + (f" ({code})" if code else "") + (" pinned" if pin else "")
            r["view_args"] = va
            results.append(r)
            if v:
                print(f"   the page showed whole-body effort {r['view_seen']} N m at the end")
            s = r["stats"]
            print(f"   frames sent {r['sent']}, imu_frame {r['imu']} (suit frames not recorded {r['suit_lost']}), "
                  f"human_state {r['states']}, joint_torques {r['torques']}, matched {r['matched']} of "
                  f"{r['expected']} to estimate (decimation {r['decimation']}): drops {r['drops']}")
            for k, (med, p99, mx) in list(s.items()) + [("at publication", r["at_publication"])]:
                print(f"   {k:<15} median {med:6.2f} ms  p99 {p99:6.2f} ms  max {mx:7.2f} ms")
            print(f"   end to end first 3 s: median {r['first3'][0]:.2f} p99 {r['first3'][1]:.2f} max {r['first3'][2]:.2f} ms;"
                  f" after: median {r['rest'][0]:.2f} p99 {r['rest'][1]:.2f} max {r['rest'][2]:.2f} ms")
            for name, pct in sorted(r["cpu"].items(), key=lambda kv: -kv[1]):
                print(f"   CPU {pct:5.1f} %  {name}")
    print(f"\nload average at end: {os.getloadavg()}")
    print(f"{'rate':>5} {'deployment':<12} {'exec':<22} {'view':<5} {'e2e median':>10} {'p99':>7} {'max':>8} "
          f"{'first3 p99':>10} {'drops':>6} {'ratio p99 vs separate':>22} {'ratio p99 vs no view':>21} "
          f"{'sensor->torques p99':>20} {'at publication p99':>19}")

    def same(a, b, *keys):
        return all(a[k] == b[k] for k in ("rate", "executor", *keys))
    for r in results:
        base = next((b for b in results if same(r, b) and b["deployment"] == "separate" and not b["view"]), None)
        nov = [b for b in results if same(r, b, "deployment") and not b["view"]]
        ratio = r["stats"]["end to end"][1] / base["stats"]["end to end"][1] if base else float("nan")
        ratio_v = (r["stats"]["end to end"][1] / np.mean([b["stats"]["end to end"][1] for b in nov])
                   if nov else float("nan"))
        med, p99, mx = r["stats"]["end to end"]
        print(f"{r['rate']:>5g} {r['deployment']:<12} {r['executor']:<22} {_view_label(r['view'], va=r['view_args']):<5} "
              f"{med:>10.2f} {p99:>7.2f} {mx:>8.2f} {r['first3'][1]:>10.2f} {r['drops']:>6d} {ratio:>22.3f} "
              f"{ratio_v:>21.3f} {r['stats']['sensor->torques'][1]:>20.2f} {r['at_publication'][1]:>19.2f}")
    if args.with_view or args.repeats > 1:
        for rate in rates:
            for dep in deps:
                for (v, va), ex in (((v, va), ex + (f" ({c})" if c else "") + (" pinned" if pin else ""))
                                    for v, va in variants for ex in executors for c in codes for pin in pins):
                    rs = [r for r in results if r["rate"] == rate and r["deployment"] == dep and r["view"] == v
                          and r["view_args"] == va and r["executor"] == ex]
                    med = [r["stats"]["end to end"][0] for r in rs]
                    p99 = [r["stats"]["end to end"][1] for r in rs]
                    s2t = [r["stats"]["sensor->torques"][1] for r in rs]
                    pub = [r["at_publication"][1] for r in rs]
                    print(f"{rate:g} Hz {dep} {ex} {_view_label(v, long=True, va=va)}: e2e median "
                          f"{np.mean(med):.2f} ms (runs {', '.join(f'{x:.2f}' for x in med)}), p99 {np.mean(p99):.2f} "
                          f"ms (runs {', '.join(f'{x:.2f}' for x in p99)}), sensor->torques p99 runs "
                          f"{', '.join(f'{x:.2f}' for x in s2t)} ms, at publication p99 runs "
                          f"{', '.join(f'{x:.2f}' for x in pub)} ms, drops {', '.join(str(r['drops']) for r in rs)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""`exo demo`: the simulated overhead session end to end, NE then WE.

    exo demo [--duration S] [--out DIR] [--sessions NE,WE] [--domain-id N]
    exo demo --dataflow [--duration S]      # the synthetic IMU data-flow check (profile demo_dataflow)

Each session runs its profile (``overhead_ne.yaml``, ``overhead_we.yaml`` of exo_bringup's profiles:
sim_human -> human_state -> [paexo_injection ->] torque_estimator, bag_recorder) through the
launcher as a subprocess (``exo launch DIR/<S>/profile.yaml``; the run profile is the session's
profile with absolute params paths and the demo's overrides: sim_human ``duration``, the bag
path ``DIR/<S>/bag``). The session is stopped (SIGINT) once sim_human reports its ``duration``
of simulated time done (the simulation may run slower than the wall clock on a loaded machine:
its clock is its own), or after a wall-time limit. A node that dies ends the demo with exit
code 1 and its name. Then each bag is evaluated (``exo_bringup.demo_eval``: torque RMSE vs
the MuJoCo truth per body area, rates, dropped frames), NE vs WE compared (per-area effort and
its reduction in %, the right-shoulder flexion torque during the holds vs the injected PAEXO
support), ``exo analyze`` writes its report into ``DIR/report``, and everything printed is also
written to ``DIR/summary.txt`` and ``DIR/summary.json``. The graph runs on ``--domain-id``
(default: ``ROS_DOMAIN_ID`` if set, else a free-ish id from the process id) so that another
graph on the machine cannot mix into the session.
"""
from __future__ import annotations

import argparse
import datetime
import json
import os
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import yaml

from exo_estimation.model.resolve import DEFAULT_SUBJECT

PROFILE = "demo_dataflow"  # installed profiles of exo_bringup (graph_tools.profile.find_profile)
SESSION_PROFILES = {"NE": "overhead_ne", "WE": "overhead_we"}
URDF = DEFAULT_SUBJECT  # the subject of the overhead profiles (exo_description)
STARTUP_S = 30.0  # wall s allowed for the nodes to come up, on top of the simulated duration


def _dataflow(duration: float, profile: Path | str = PROFILE) -> int:
    """The former demo: run the data-flow profile and print the rates seen."""
    import statistics

    from .graph_tools.errors import GraphToolError
    from .graph_tools.launcher import launch
    from .graph_tools.rate import RATE_LINE_PATTERN
    pattern = re.compile(RATE_LINE_PATTERN)
    rates: dict[str, list[float]] = {}

    def on_line(node: str, line: str) -> None:
        m = pattern.search(line)
        if m:
            rates.setdefault(f"{m['topic']} (seen by {node})", []).append(float(m["hz"]))

    try:
        result = launch(profile, duration=duration, on_line=on_line)
    except GraphToolError as exc:
        print(f"exo demo: error: {exc}", file=sys.stderr)
        return 2
    print("\nexo demo: rates seen")
    for topic, values in rates.items():
        print(f"  {topic}: median {statistics.median(values):.2f} Hz over {len(values)} reports"
              f" (min {min(values):.2f}, max {max(values):.2f})")
    if not rates:
        print("  none: no data flowed", file=sys.stderr)
        return 1
    return result.exit_code


# ----------------------------------------------------------------------------- sessions
#: the nodes of the overhead profiles that `--one-process` runs together (upstream first)
ONE_PROCESS = ("sim_human", "human_state", "paexo_injection", "torque_estimator")


def run_profile(profile: Path | str, session_dir: Path, duration: float, one_process: bool = False,
                extra: dict | None = None) -> Path:
    """Write the run profile of a session (absolute params, the demo's overrides); its path.
    `one_process`: the estimation chain in one process (the profile's `one_process:` list);
    `extra`: more inline parameters per node name ({node: {param: value}})."""
    from .graph_tools.profile import find_profile

    profile = find_profile(profile)
    data = yaml.safe_load(profile.read_text(encoding="utf-8"))
    if one_process:
        present = {n["name"] for n in data["nodes"]}
        data["one_process"] = [n for n in ONE_PROCESS if n in present]
    bag = session_dir / "bag"
    overrides = {"sim_human": {"duration": float(duration)},
                 "bag_recorder": {"bag_path": str(bag), "profile": profile.name}}
    present = {n["name"] for n in data["nodes"]}
    for node, values in (extra or {}).items():
        if node in present:
            overrides[node] = {**overrides.get(node, {}), **values}
    for node in data["nodes"]:
        params = [str((profile.parent / p).resolve()) if isinstance(p, str) else p
                  for p in node.get("parameters", [])]
        if node["name"] in overrides:
            params.append(overrides[node["name"]])
        node["parameters"] = params
        if node["name"] == "sim_human":
            node["required"] = False  # it ends by itself (exit 0) once its duration is done
    out = session_dir / "profile.yaml"
    out.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    return out


class SessionError(RuntimeError):
    pass


def run_session(name: str, profile: Path | str, session_dir: Path, duration: float, env: dict,
                progress=print, wall_limit: float | None = None, one_process: bool = False,
                extra: dict | None = None) -> Path:
    """Run one session through ``exo launch``; the bag path. Raises SessionError (naming the node)."""
    session_dir.mkdir(parents=True, exist_ok=True)
    run = run_profile(profile, session_dir, duration, one_process, extra)
    wall_limit = wall_limit if wall_limit is not None else STARTUP_S + 3.0 * duration
    log = open(session_dir / "launch.log", "w", encoding="utf-8")
    cmd = [sys.executable, "-m", "exo_bringup.cli", "launch", str(run), "--timeout", "8"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
                            start_new_session=True)
    state = {"done": None, "failed": None, "sim_t": 0.0, "started": None}
    t0 = time.monotonic()

    def reader():
        for line in proc.stdout:
            log.write(line)
            log.flush()
            if "FAILED" in line or "died unexpectedly" in line:
                state["failed"] = line.strip()
            label = line.split("]", 1)[0]  # "[sim_human" or "[sim_human+human_state+..." (one process)
            if "sim_human" in label and "target (screen centre)" in line:
                state["started"] = time.monotonic()
                progress(f"  {name}: simulation started after {state['started'] - t0:.1f} s")
            if "sim_human" in label and "duration" in line and "reached" in line:
                state["done"] = time.monotonic()
            if "Traceback" in line or " ERROR" in line or "[ERROR]" in line:
                progress(f"  {name}: {line.rstrip()}")

    th = threading.Thread(target=reader, daemon=True)
    th.start()
    last = t0
    try:
        while proc.poll() is None:
            now = time.monotonic()
            if state["done"] is not None and now - state["done"] > 1.5:
                break
            if now - t0 > wall_limit:
                progress(f"  {name}: wall-time limit {wall_limit:.0f} s reached, stopping")
                break
            if now - last >= 5.0:
                last = now
                progress(f"  {name}: running {now - t0:.0f} s")
            time.sleep(0.1)
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
        rc = proc.wait(timeout=30)
    except BaseException:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGTERM)
            proc.wait(timeout=15)
        raise
    th.join(timeout=5)
    log.close()
    if rc != 0 and state["failed"] and "did not stop" in state["failed"] and (session_dir / "bag" / "metadata.yaml").exists():
        # a node slow to stop on SIGINT after the session's data are in (the bag is closed): warn only
        progress(f"  {name}: warning: {state['failed']}")
        rc = 0
    if rc != 0:
        detail = state["failed"] or f"exo launch exited with code {rc}"
        m = re.search(r"node '([^']+)'", detail)
        who = f"node '{m.group(1)}'" if m else "the graph"
        raise SessionError(f"session {name}: {who} failed: {detail} (log: {session_dir / 'launch.log'})")
    if state["done"] is None:
        progress(f"  {name}: note: sim_human did not report its duration done (stopped by the wall-time limit)")
    progress(f"  {name}: stopped after {time.monotonic() - t0:.1f} s")
    return session_dir / "bag"


# ----------------------------------------------------------------------------- main
def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="exo demo", description=__doc__.splitlines()[0])
    p.add_argument("--duration", type=float, default=None, metavar="S",
                   help="simulated s per session (default 20; --dataflow: wall s, default 5)")
    p.add_argument("--out", type=Path, default=None, metavar="DIR", help="output folder (default out/demo-<timestamp>)")
    p.add_argument("--sessions", default="NE,WE", help="sessions to run, in order (default NE,WE)")
    p.add_argument("--domain-id", type=int, default=None, help="ROS_DOMAIN_ID of the demo graph")
    p.add_argument("--dataflow", action="store_true", help="run the synthetic IMU data-flow check instead")
    p.add_argument("--one-process", action="store_true",
                   help="run sim_human, human_state, paexo_injection and torque_estimator in one process "
                        "(direct hand-off, lowest latency); default: one process per node")
    p.add_argument("--profile", default=PROFILE, help=argparse.SUPPRESS)
    return p


def main(argv: list[str]) -> int:
    args = _parser().parse_args(argv)
    if args.dataflow:
        return _dataflow(args.duration if args.duration is not None else 5.0, args.profile)
    duration = args.duration if args.duration is not None else 20.0
    sessions = [s.strip().upper() for s in args.sessions.split(",") if s.strip()]
    bad = [s for s in sessions if s not in SESSION_PROFILES]
    if bad or not sessions:
        print(f"exo demo: error: --sessions: unknown session(s) {bad or sessions} (use NE, WE)", file=sys.stderr)
        return 2
    if duration <= 0:
        print("exo demo: error: --duration must be > 0", file=sys.stderr)
        return 2
    out = args.out or Path("out") / f"demo-{datetime.datetime.now().strftime('%Y%m%d-%H%M%S')}"
    out = out.resolve()
    if out.exists() and any(out.iterdir()):
        print(f"exo demo: error: --out {out} exists and is not empty", file=sys.stderr)
        return 2
    out.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ)
    domain = args.domain_id if args.domain_id is not None else int(env.get("ROS_DOMAIN_ID") or 100 + os.getpid() % 100)
    env["ROS_DOMAIN_ID"] = str(domain)
    lines: list[str] = []

    def say(text: str = "") -> None:
        print(text, flush=True)
        lines.append(text)

    t_start = time.monotonic()
    say(f"exo demo: simulated overhead session(s) {', '.join(sessions)}, {duration:g} s each, "
        f"subject {URDF}, ROS_DOMAIN_ID {domain}, output {out}")
    say(f"exo demo: watch it live: in another shell, source tools/env.sh && exo view --domain-id {domain}, "
        f"then open http://127.0.0.1:8080/")
    bags = {}
    for name in sessions:
        say(f"== {name}: exo launch {SESSION_PROFILES[name]}")
        # WE after NE: human_viz's spheres show the change against the NE session (seed 003 Fig. 11)
        extra = ({"human_viz": {"sphere_mode": "change", "reference_bag": str(bags["NE"])}}
                 if name == "WE" and "NE" in bags else None)
        try:
            bags[name] = run_session(name, SESSION_PROFILES[name], out / name, duration, env, progress=say,
                                     one_process=args.one_process, extra=extra)
        except SessionError as exc:
            say(f"exo demo: error: {exc}")
            (out / "summary.txt").write_text("\n".join(lines) + "\n", encoding="utf-8")
            return 1
    from . import demo_eval as de
    say("")
    summary: dict = {"out": str(out), "duration_s": duration, "sessions": {}, "domain_id": domain}
    loaded = {}
    for name, bag in bags.items():
        try:
            loaded[name] = de.load_session(bag, name)
        except Exception as exc:  # a bag that cannot be read: name it
            say(f"exo demo: error: session {name}: cannot read bag {bag}: {exc}")
            return 1
        ev = de.evaluate_session(loaded[name])
        summary["sessions"][name] = ev
        for line in de.format_session(ev):
            say(line)
    if "NE" in loaded and "WE" in loaded:
        say("")
        cmp = de.compare_sessions(loaded["NE"], loaded["WE"], URDF)
        summary["comparison"] = cmp
        for line in de.format_comparison(cmp):
            say(line)
    say("")
    report_dir = out / "report"
    say(f"exo analyze {' '.join(str(b) for b in bags.values())} --out {report_dir}")
    from exo_bag.analysis.report import main as analyze_main
    rc = analyze_main([*map(str, bags.values()), "--out", str(report_dir)])
    report = report_dir / "report.html"
    summary["report"] = str(report) if report.exists() else None
    if rc != 0:
        say(f"exo demo: warning: exo analyze exited with code {rc}")
    summary["wall_time_s"] = round(time.monotonic() - t_start, 1)
    say(f"exo demo: done in {summary['wall_time_s']:.0f} s; outputs in {out}")
    if report.exists():
        say(f"exo demo: report {report}")
    for name, bag in bags.items():
        say(f"exo demo: replay {name} in the browser: exo view --bag {bag}"
            + (f" --reference {bags['NE']}" if name == "WE" and "NE" in bags else ""))
    (out / "summary.txt").write_text("\n".join(lines) + "\n", encoding="utf-8")
    (out / "summary.json").write_text(json.dumps(summary, indent=2, default=float) + "\n", encoding="utf-8")
    return 0 if rc == 0 else 1

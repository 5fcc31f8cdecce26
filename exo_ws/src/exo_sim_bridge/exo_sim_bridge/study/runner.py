"""``exo study``: the virtual multi-subject NE/WE study of seed 003 §V on Dask.

    exo study --out DIR [--subjects 12] [--seed 0] [--devices paexo,pam,sees,cam]
              [--condition DEVICE[:key=value,...] ...] [--hypothesis]
              [--blocks 5] [--trials 24] [--break-time 30] [--rate 60]
              [--workers N | --scheduler ADDRESS]

Subjects drawn from seed 003's participants (``subjects``), each model generated; per subject one
NE session and one WE session per device, the full protocol (5 blocks x 24 trials, 30 s breaks)
by default, default sensor noise, estimated through the live graph's cores (``session``).
Sessions are Dask tasks: on an embedded ``LocalCluster`` (``--workers``, default the cores, one
thread each) or an existing cluster (``--scheduler tcp://host:8786``; the workers need this
workspace's environment; the subject models travel with the tasks, results come back to this
process, so no shared disk is needed). A line per finished session on stderr (frames, wall time,
sessions per minute). **Resumable**: each session's result is cached in
``DIR/sessions/<key>.json`` (key = subject, device, digest of everything it depends on); a rerun
computes only the missing ones (``--force`` recomputes). Output in DIR: ``report.html`` (Table I
per device with estimate and truth side by side, Fig. 7 and 9-11 bars, the two-way RM ANOVA, the
device comparison per body area, the physics bound), the CSV tables, ``timings.json``.

``--condition`` adds WE conditions: ``paexo:est.belt_couple=false`` (the estimator models PAEXO
with seed 003's pure forces while the subject wears the real device), ``sim.`` for the worn device
only, a bare key for both. ``--hypothesis`` adds the Table I hypothesis set (``HYPOTHESIS``).
Exit codes: 0 ok, 2 bad arguments, 1 a session failed.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

DEVICES = ("paexo", "pam", "sees", "cam")
#: seed 003's modelling assumptions, one at a time and together, with the real device worn:
#: pure forces (no belt couple), the device weight ignored, the support level over-stated
#: (the manufacturer's tables at a higher setting than worn), and the support level itself varied.
HYPOTHESIS = ("paexo:est.belt_couple=false", "paexo:est.device_mass=0", "paexo:est.support_level=2",
              "paexo:est.belt_couple=false,est.device_mass=0",
              "paexo:est.belt_couple=false,est.device_mass=0,est.support_level=2",
              "paexo:support_level=0.5", "paexo:support_level=2")


def build_tasks(subjects, conditions, protocol):
    """One task per (subject, worn device): the conditions sharing that simulation."""
    from .session import SessionTask

    groups: dict = {}
    for c in conditions:
        groups.setdefault(c.worn, []).append(c)
    tasks = []
    for s in subjects:
        urdf = s.urdf()
        for conds in groups.values():
            tasks.append(SessionTask(s, urdf, tuple(conds), protocol))
    return tasks


def _client(scheduler: str | None, workers: int):
    """(dask Client, LocalCluster or None): an existing scheduler, or an embedded local cluster of
    `workers` single-threaded worker processes."""
    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
        os.environ.setdefault(var, "1")  # one core per session (inherited by the worker processes)
    from distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler, timeout="30s"), None
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                           memory_limit=0, silence_logs=40)
    return Client(cluster), cluster


def run_study(tasks, cache: Path, *, scheduler: str | None = None, workers: int = 1, force: bool = False,
              log=print) -> tuple[list, dict]:
    """Run (or load) every task; returns (results, timing summary)."""
    from distributed import as_completed

    from .session import run_task

    cache.mkdir(parents=True, exist_ok=True)
    results, todo = {}, []
    for t in tasks:
        f = cache / f"{t.key}.json"
        if f.exists() and not force:
            results[t.key] = json.loads(f.read_text("utf8"))
        else:
            todo.append(t)
    log(f"exo study: {len(tasks)} sessions, {len(results)} cached, {len(todo)} to run")
    t0 = time.perf_counter()
    summary = {"sessions": len(tasks), "cached": len(results), "computed": 0, "workers": 0, "wall_s": 0.0,
               "session_s": [], "frames": []}
    if todo:
        client, cluster = _client(scheduler, workers)
        try:
            summary["workers"] = len(client.scheduler_info().get("workers", {})) or workers
            t_ready = time.perf_counter()
            futures = {client.submit(run_task, t, key=f"session-{t.key}", pure=False): t for t in todo}
            for k, fut in enumerate(as_completed(futures), 1):
                t = futures[fut]
                r = fut.result()  # a failed session raises here
                tmp = cache / f".{t.key}.json.tmp"
                tmp.write_text(json.dumps(r), "utf8")
                tmp.replace(cache / f"{t.key}.json")
                results[t.key] = r
                el = time.perf_counter() - t_ready
                summary["session_s"].append(r["timing"]["total"])
                summary["frames"].append(r["frames"])
                log(f"[{k}/{len(todo)}] {t.subject.sid} {r['worn']} ({', '.join(c.label for c in t.conditions)}): "
                    f"{r['frames']} frames in {r['timing']['total']:.1f} s; {k / el * 60:.2f} sessions/min")
            summary["computed"] = len(todo)
            summary["startup_s"] = t_ready - t0
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    summary["wall_s"] = time.perf_counter() - t0
    return [results[t.key] for t in tasks], summary


def main(argv: list[str] | None = None) -> int:
    from .session import Condition, Protocol
    from .subjects import sample_subjects

    ap = argparse.ArgumentParser(prog="exo study", description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="output directory (sessions/ cache inside)")
    ap.add_argument("--subjects", type=int, default=12)
    ap.add_argument("--seed", type=int, default=0, help="subjects' draw and their sessions' seeds")
    ap.add_argument("--devices", default=",".join(DEVICES), help="comma-separated: paexo, pam, sees, cam ('' = none)")
    ap.add_argument("--condition", action="append", default=[], help="extra WE condition DEVICE[:key=value,...]")
    ap.add_argument("--hypothesis", action="store_true", help="add the Table I hypothesis conditions")
    ap.add_argument("--blocks", type=int, default=5)
    ap.add_argument("--trials", type=int, default=24, help="trials per block (at most 24)")
    ap.add_argument("--break-time", type=float, default=30.0, help="s between blocks")
    ap.add_argument("--rate", type=float, default=60.0, help="suit rate, Hz")
    ap.add_argument("--no-noise", action="store_true")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="local cluster worker processes")
    ap.add_argument("--scheduler", default=None, help="address of an existing Dask scheduler")
    ap.add_argument("--force", action="store_true", help="recompute cached sessions")
    args = ap.parse_args(argv)

    def log(msg: str) -> None:
        print(msg, file=sys.stderr, flush=True)

    try:
        protocol = Protocol(blocks=args.blocks, trials=args.trials, break_time=args.break_time, rate=args.rate,
                            noise=not args.no_noise)
        subjects = sample_subjects(args.subjects, args.seed)
        specs = [d for d in args.devices.split(",") if d.strip()] + list(args.condition)
        specs += list(HYPOTHESIS) if args.hypothesis else []
        conditions = [Condition.parse("NE")]
        for spec in specs:
            c = Condition.parse(spec)
            if c.label not in {x.label for x in conditions}:
                conditions.append(c)
        if args.workers < 1:
            raise ValueError(f"workers: must be >= 1, got {args.workers}")
    except Exception as exc:  # noqa: BLE001 - every bad argument is reported the same way
        print(f"exo study: {exc}", file=sys.stderr)
        return 2
    if len(conditions) < 2:
        print("exo study: no WE condition (give --devices or --condition)", file=sys.stderr)
        return 2
    out = Path(args.out)
    tasks = build_tasks(subjects, conditions, protocol)
    try:
        results, summary = run_study(tasks, out / "sessions", scheduler=args.scheduler, workers=args.workers,
                                     force=args.force, log=log)
    except Exception as exc:  # noqa: BLE001 - a session's error, reported with its type
        print(f"exo study: a session failed: {type(exc).__name__}: {exc}", file=sys.stderr)
        return 1
    from .analysis import analyze, table_one_side_by_side

    res = analyze(results, out, [c.label for c in conditions[1:]])
    (out / "timings.json").write_text(json.dumps(summary, indent=1), "utf8")
    for label, tabs in res["tables"].items():
        print(f"Table I, {label} (whole-body effort N m, reduction %):")
        print(table_one_side_by_side(tabs).to_string(index=False, float_format=lambda v: f"{v:.2f}"))
    print("device comparison (reduction % over all blocks):")
    print(res["comparison"].to_string(index=False, float_format=lambda v: f"{v:.1f}"))
    print(f"sessions: {summary['computed']} computed, {summary['cached']} cached, wall {summary['wall_s']:.1f} s")
    print(f"report: {res['report']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

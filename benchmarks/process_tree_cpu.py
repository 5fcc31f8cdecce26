"""CPU time of this process and of every process below it over a stretch of a benchmark (psutil).

`exo reestimate --jobs N` spreads its work over this process (or a subprocess running another
tree), a multiprocessing forkserver and the processes it forks (human_state, the estimator
workers); on 2 cores the command's wall time is bounded by the sum of their CPU times over 2.
`TreeCpu` polls the tree (every `period` s: processes that live between two polls are missed,
which the re-estimation's processes never do) and reports each process's CPU seconds used in the
stretch, the ones that existed before it counted from their CPU time at its start.
"""
from __future__ import annotations

import threading

import psutil


class TreeCpu:
    """``with TreeCpu() as tc: ...`` then `tc.report()`: {"self": s, "processes": [(label, s)],
    "total": s}; label: a named worker's name without its "exo-" ("human-state", "estimator"),
    "forkserver", "resource_tracker", "forked" (another forkserver's child), "subprocess" (another
    child) — most CPU first."""

    def __init__(self, period: float = 0.1):
        self.period = period
        self.me = psutil.Process()
        self._stop = threading.Event()
        self.base: dict = {}
        self.last: dict = {}   # pid -> (label, cpu s)

    @staticmethod
    def _cpu(p: psutil.Process) -> float:
        t = p.cpu_times()
        return t.user + t.system

    def _label(self, p: psutil.Process, forkservers: set) -> str:
        try:
            cmd = " ".join(p.cmdline())
            ppid = p.ppid()
        except psutil.Error:
            return "gone"
        try:
            name = p.name()  # the re-estimation's workers name themselves (exo_runtime.process_name)
        except psutil.Error:
            name = ""
        if name.startswith("exo-"):
            return name[len("exo-"):]
        if "resource_tracker" in cmd:
            return "resource_tracker"
        if ppid in forkservers:
            return "forked"
        if "forkserver" in cmd:
            forkservers.add(p.pid)
            return "forkserver"
        return "subprocess"

    def _poll(self, first: bool = False) -> None:
        forkservers: set = set()
        try:
            kids = sorted(self.me.children(recursive=True), key=lambda p: p.pid)
        except psutil.Error:
            return
        for p in kids:
            try:
                c = self._cpu(p)
            except psutil.Error:
                continue
            if first:
                self.base[p.pid] = c
            label = self.last.get(p.pid, (None,))[0] or self._label(p, forkservers)
            if label == "forkserver":
                forkservers.add(p.pid)
            self.last[p.pid] = (label, c)

    def _run(self) -> None:
        while not self._stop.wait(self.period):
            self._poll()

    def __enter__(self) -> "TreeCpu":
        self.self0 = self._cpu(self.me)
        self._poll(first=True)
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join()
        self._poll()
        self.self_s = self._cpu(self.me) - self.self0

    def report(self) -> dict:
        procs = sorted(((label, c - self.base.get(pid, 0.0)) for pid, (label, c) in self.last.items()),
                       key=lambda x: -x[1])
        procs = [(label, c) for label, c in procs if c > 0.005]
        return {"self": self.self_s, "processes": procs, "total": self.self_s + sum(c for _, c in procs)}


def describe(rep: dict, frames: int) -> str:
    """'this process 27.1 s, forked 23.4, forked 14.0, ...; total 80.5 s, 1.86 ms a frame'."""
    parts = [f"this process {rep['self']:.1f} s"] + [f"{label} {c:.1f}" for label, c in rep["processes"]]
    return f"{', '.join(parts)}; total {rep['total']:.1f} s, {1e3 * rep['total'] / max(frames, 1):.2f} ms a frame"

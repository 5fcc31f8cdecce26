"""Running the processes of a launch plan: output prefixing, signal forwarding, stop timeout.

Each node runs in its own process group (so a terminal's Ctrl-C reaches only the supervisor,
which forwards it); every output line (stdout and stderr merged) is printed as ``[name] line``.
Lifecycle rules:

- a node exiting with a non-zero code before a stop was asked died unexpectedly: if it is
  ``required`` everything is stopped at once; either way the launch ends non-zero naming it;
- a ``required`` node ending by itself with code 0 also stops everything (non-zero: the graph
  lost a node it needs); a node with ``required: false`` may end with 0 on its own (a finite
  player) and the others keep running;
- ``respawn`` nodes are restarted ``respawn_delay`` s after they end;
- if the supervisor itself is killed (SIGKILL), Linux sends each node SIGTERM
  (``PR_SET_PDEATHSIG``), so no node outlives its launcher;
- on stop (SIGINT/SIGTERM to the supervisor, or the end of ``duration``) the signal is sent to
  every running node's process group; nodes still alive after ``stop_timeout`` s are sent
  SIGUSR1 first (a node run by ``exo_runtime.run_node`` then prints where it is stuck: every
  thread's stack), then SIGKILLed ``STACK_DUMP_WAIT_S`` later (and reported). A node ending with 0,
  or killed by the forwarded signal, stopped cleanly.
"""
from __future__ import annotations

import ctypes
import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TextIO

from .launch_plan import ProcessPlan

LineCallback = Callable[[str, str], None]
STACK_DUMP_WAIT_S = 0.5  # between SIGUSR1 (print your stacks) and SIGKILL to a node that did not stop


def describe_exit(code: int) -> str:
    """'exit code 3' or 'signal SIGSEGV' for a Popen return code."""
    if code < 0:
        try:
            return f"signal {signal.Signals(-code).name}"
        except ValueError:
            return f"signal {-code}"
    return f"exit code {code}"


def clean_stop_code(code: int, sig: int) -> bool:
    """True when `code` is a clean reaction to the forwarded signal `sig` (0, -sig or 128+sig)."""
    return code in (0, -sig, 128 + sig)


@dataclass
class LaunchResult:
    """How a launch ended: exit code (0 = clean), the failures (each naming its node), codes."""

    exit_code: int
    failures: list[str] = field(default_factory=list)
    return_codes: dict[str, int | None] = field(default_factory=dict)
    stop_seconds: float | None = None


class _Child:
    def __init__(self, plan: ProcessPlan):
        self.plan = plan
        self.proc: subprocess.Popen | None = None
        self.reader: threading.Thread | None = None
        self.respawn_at: float | None = None
        self.returncode: int | None = None
        self.pgid: int | None = None
        self.starts = 0


class Supervisor:
    """Start, watch and stop the processes of a plan (see the module docstring for the rules)."""

    def __init__(
        self,
        plans: list[ProcessPlan],
        stop_timeout: float = 5.0,
        out: TextIO | None = None,
        on_line: LineCallback | None = None,
        label: str = "exo launch",
    ):
        """`on_line(name, line)` is called for every output line (nodes' and the supervisor's
        own, whose name is `label`), from reader threads: keep it short and thread-safe."""
        self._children = [_Child(p) for p in plans]
        self._stop_timeout = stop_timeout
        self._out = out if out is not None else sys.stdout
        self._on_line = on_line
        self._label = label
        self._lock = threading.Lock()
        self._wake = threading.Event()
        self._stop_signal: int | None = None

    # -- control ------------------------------------------------------------------------
    def request_stop(self, sig: int = signal.SIGINT) -> None:
        """Ask the run loop to stop all nodes with `sig` (safe from a signal handler)."""
        if self._stop_signal is None:
            self._stop_signal = sig
        self._wake.set()

    def install_signal_handlers(self) -> None:
        """Forward SIGINT and SIGTERM received by this process to the nodes (main thread only).

        The handler only records the signal: it must not take a lock. A Python handler runs in
        the main thread between two bytecodes, possibly while that thread holds the run loop's
        ``Event`` lock (inside ``wait``/``clear``); ``Event.set`` from the handler would then
        deadlock on the non-reentrant lock, and the launcher would ignore Ctrl-C (seen in CI:
        the launch had to be SIGKILLed). The run loop polls the flag every 50 ms.
        """
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, self._on_signal)

    def _on_signal(self, sig: int, _frame) -> None:
        if self._stop_signal is None:
            self._stop_signal = sig

    def log(self, text: str) -> None:
        """Print a supervisor message, prefixed with the supervisor's label."""
        self._emit(self._label, text)

    # -- run ------------------------------------------------------------------------------
    def run(self, duration: float | None = None) -> LaunchResult:
        """Start every node, watch them until a stop (signal, `duration` s, failure), stop them all."""
        failures: list[str] = []
        t0 = time.monotonic()
        try:
            for child in self._children:
                try:
                    self._start(child)
                except OSError as exc:
                    failures.append(f"node '{child.plan.name}' could not start: {exc}")
                    self.request_stop(signal.SIGINT)
                    break
            while self._stop_signal is None:
                if duration is not None and time.monotonic() - t0 >= duration:
                    self.request_stop(signal.SIGINT)
                    break
                fatal = self._poll(failures)
                if fatal:
                    self.request_stop(signal.SIGINT)
                    break
                if all(c.proc is None and c.respawn_at is None for c in self._children):
                    break  # everything ended by itself
                self._wake.wait(0.05)
                self._wake.clear()
            stop_seconds = self._stop_all(self._stop_signal or signal.SIGINT, failures)
        finally:
            self._kill_leftovers()
        codes = {c.plan.name: c.returncode for c in self._children}
        for text in failures:
            self.log(f"FAILED: {text}")
        return LaunchResult(1 if failures else 0, failures, codes, stop_seconds)

    def _start(self, child: _Child) -> None:
        plan = child.plan
        child.proc = subprocess.Popen(
            list(plan.argv),
            env=dict(plan.env),
            stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            start_new_session=True,
            preexec_fn=_child_setup(plan.cpus),
        )
        child.pgid = child.proc.pid
        child.starts += 1
        child.returncode = None
        child.respawn_at = None
        child.reader = threading.Thread(target=self._pump, args=(child.plan.name, child.proc), daemon=True)
        child.reader.start()
        on = f", CPUs {','.join(map(str, plan.cpus))}" if plan.cpus is not None else ""
        self.log(f"started '{plan.name}' (pid {child.proc.pid}{on})")

    def _pump(self, name: str, proc: subprocess.Popen) -> None:
        assert proc.stdout is not None
        for raw in iter(proc.stdout.readline, b""):
            self._emit(name, raw.decode("utf-8", errors="replace").rstrip("\r\n"))
        proc.stdout.close()
        self._wake.set()

    def _emit(self, name: str, line: str) -> None:
        with self._lock:
            try:
                self._out.write(f"[{name}] {line}\n")
                self._out.flush()
            except (BrokenPipeError, ValueError):
                pass  # our stdout is gone (`exo launch ... | head`): keep draining the node's pipe
        if self._on_line is not None:
            self._on_line(name, line)

    def _reap(self, child: _Child) -> int | None:
        assert child.proc is not None
        code = child.proc.poll()
        if code is None:
            return None
        if child.reader is not None:
            child.reader.join(timeout=1.0)  # its last lines come before the verdict
        child.returncode = code
        child.proc = None
        return code

    def _poll(self, failures: list[str]) -> bool:
        """Handle nodes that ended by themselves; True when the launch must stop."""
        now = time.monotonic()
        fatal = False
        for child in self._children:
            plan = child.plan
            if child.proc is None:
                if child.respawn_at is not None and now >= child.respawn_at:
                    self._start(child)
                continue
            code = self._reap(child)
            if code is None:
                continue
            if plan.respawn:
                self.log(f"'{plan.name}' ended ({describe_exit(code)}); respawning in {plan.respawn_delay:g} s")
                child.respawn_at = now + plan.respawn_delay
            elif code != 0:
                failures.append(f"node '{plan.name}' died unexpectedly ({describe_exit(code)})")
                fatal = fatal or plan.required
            elif plan.required:
                failures.append(f"required node '{plan.name}' ended on its own (exit code 0)")
                fatal = True
            else:
                self.log(f"'{plan.name}' finished (exit code 0)")
        return fatal

    def _stop_all(self, sig: int, failures: list[str]) -> float:
        t0 = time.monotonic()
        stopping = [c for c in self._children if c.proc is not None]
        for child in self._children:
            child.respawn_at = None
        if stopping:
            self.log(f"stopping {len(stopping)} node(s) with {signal.Signals(sig).name}")
        for child in stopping:
            _signal_group(child.proc, sig)
        deadline = t0 + self._stop_timeout
        while stopping and time.monotonic() < deadline:
            for child in list(stopping):
                code = self._reap(child)
                if code is not None:
                    stopping.remove(child)
                    if not clean_stop_code(code, sig):
                        failures.append(f"node '{child.plan.name}' failed while stopping ({describe_exit(code)})")
            time.sleep(0.02)
        if stopping:  # ask them where they are stuck (run_node: every thread's stack on stderr)
            for child in stopping:
                _signal_group(child.proc, signal.SIGUSR1)
            time.sleep(STACK_DUMP_WAIT_S)
        for child in stopping:
            _signal_group(child.proc, signal.SIGKILL)
            child.proc.wait()
            self._reap(child)
            failures.append(f"node '{child.plan.name}' did not stop within {self._stop_timeout:g} s (killed)")
        return time.monotonic() - t0

    def _kill_leftovers(self) -> None:
        """SIGKILL every process group started (also the grandchildren of nodes that ended)."""
        for child in self._children:
            if child.pgid is not None:
                try:
                    os.killpg(child.pgid, signal.SIGKILL)
                except (ProcessLookupError, PermissionError):
                    pass
            if child.proc is not None:
                child.proc.wait()


def _child_setup(cpus):
    """The child's set-up before exec: die with the parent, and run on `cpus` (None: any)."""
    if cpus is None:
        return _die_with_parent

    def setup() -> None:
        _die_with_parent()
        os.sched_setaffinity(0, cpus)  # before exec: every thread of the node inherits it
    return setup


def _die_with_parent() -> None:
    """In the child before exec: get SIGTERM when the supervisor dies (Linux prctl PR_SET_PDEATHSIG)."""
    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGTERM), 0, 0, 0)  # 1 = PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def _signal_group(proc: subprocess.Popen | None, sig: int) -> None:
    if proc is None:
        return
    try:
        os.killpg(proc.pid, sig)
    except (ProcessLookupError, PermissionError):
        pass

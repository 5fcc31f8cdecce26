"""Helpers for cross-process (graph) tests: start nodes / `exo launch` as subprocesses, watch them.

Every process inherits the test's environment, so it runs on the session's ROS domain id (set
by the top ``conftest.py``) and never cross-talks with another test session. Processes run in
their own process group; whatever a test leaves running is stopped by :class:`GraphSession`
(or the ``graph`` fixture) at the end: SIGINT first (an `exo launch` then stops its nodes), SIGKILL
after a grace period.

Typical use::

    from graph_helpers import graph, executable, exo_command   # `graph` is a pytest fixture

    @pytest.mark.graph
    def test_something(graph):
        pub = graph.start([executable("exo_bringup", "fake_imu_publisher"),
                           "--ros-args", "-p", "rate_hz:=20.0"], name="pub")
        pub.wait_for_line(r"publishing 17 IMUs", timeout=10)
        echo = graph.start(exo_command("echo", "/imu/frame", "--count", "1"), name="echo")
        assert echo.wait(timeout=15) == 0
        assert "sample_counter" in echo.output
        assert pub.stop() == 0            # SIGINT, then the exit code (kills after a timeout)

Only the standard library and pytest are used; `exo_bringup.graph_tools.executables`
finds executables the same way `exo launch` does.
"""
from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path

import pytest

from exo_bringup.graph_tools.executables import find_executable, search_prefixes

REPO = Path(__file__).resolve().parents[1]
PROFILES = REPO / "exo_ws" / "src" / "exo_bringup" / "profiles"  # the sources of the installed profiles


def executable(package: str, name: str) -> str:
    """Absolute path of `<prefix>/lib/<package>/<name>` from the sourced install trees."""
    return str(find_executable(package, name, search_prefixes()))


def human_state_msg(model, q, stamp_sec: int):
    """An exo_msgs/HumanState of the Pinocchio configuration `q` of `model` (free-flyer base),
    at rest, stamped `stamp_sec`: the input of the exoskeleton nodes' tests."""
    from exo_msgs.msg import HumanState

    msg = HumanState()
    msg.header.stamp.sec = stamp_sec
    msg.header.frame_id = "world"
    msg.base_link = "Pelvis"
    msg.base_position = [float(v) for v in q[:3]]
    msg.base_orientation = [float(v) for v in q[3:7]]
    msg.joint_names = [model.names[i] for i in range(2, model.njoints)]
    msg.position = [float(q[model.joints[i].idx_q]) for i in range(2, model.njoints)]
    msg.velocity = [0.0] * len(msg.position)
    msg.acceleration = [0.0] * len(msg.position)
    return msg


def exo_command(*args: str) -> list[str]:
    """argv running `exo ARGS...` (the installed console script, else `python -m ...cli`)."""
    try:
        return [executable("exo_bringup", "exo"), *args]
    except Exception:
        return [sys.executable, "-m", "exo_bringup.cli", *args]


def python_command(script: str | Path, *args: str) -> list[str]:
    """argv running a Python script with the test's interpreter (the venv python)."""
    return [sys.executable, str(script), *args]


def stop_process(proc: subprocess.Popen, timeout: float = 10.0) -> int:
    """SIGTERM a plain `subprocess.Popen` node, wait (SIGKILL after `timeout` s); its exit code."""
    proc.terminate()
    try:
        proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
    return proc.returncode


class GraphProcess:
    """A subprocess whose merged stdout/stderr is captured line by line in the background."""

    def __init__(
        self,
        argv: Sequence[str],
        name: str | None = None,
        env: Mapping[str, str] | None = None,
        cwd: str | Path | None = None,
        echo: bool = False,
    ):
        self.name = name or Path(argv[0]).name
        self.argv = list(argv)
        full_env = dict(os.environ)
        full_env.setdefault("PYTHONUNBUFFERED", "1")
        full_env.setdefault("RCUTILS_COLORIZED_OUTPUT", "0")
        full_env.update(env or {})
        self._lines: list[str] = []
        self._cond = threading.Condition()
        self._echo = echo
        self.stop_seconds: float | None = None
        self.proc = subprocess.Popen(
            self.argv,
            env=full_env,
            cwd=str(cwd) if cwd else None,
            stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        self._reader = threading.Thread(target=self._pump, daemon=True)
        self._reader.start()

    def _pump(self) -> None:
        assert self.proc.stdout is not None
        for raw in iter(self.proc.stdout.readline, b""):
            line = raw.decode("utf-8", errors="replace").rstrip("\r\n")
            if self._echo:
                print(f"<{self.name}> {line}", file=sys.stderr)
            with self._cond:
                self._lines.append(line)
                self._cond.notify_all()
        self.proc.stdout.close()
        with self._cond:
            self._cond.notify_all()

    # -- output ---------------------------------------------------------------------------
    @property
    def lines(self) -> list[str]:
        """The lines captured so far."""
        with self._cond:
            return list(self._lines)

    @property
    def output(self) -> str:
        """The output captured so far, one string."""
        return "\n".join(self.lines)

    def tail(self, n: int = 40) -> str:
        """The last `n` lines (for assertion messages)."""
        return "\n".join(self.lines[-n:])

    def wait_for_line(self, pattern: str, timeout: float = 10.0, start: int = 0) -> re.Match:
        """The first match of the regex `pattern` in a captured line (from line index `start`).

        Raises AssertionError (with the output tail) on timeout or if the process ends first.
        """
        regex = re.compile(pattern)
        deadline = time.monotonic() + timeout
        index = start
        with self._cond:
            while True:
                while index < len(self._lines):
                    m = regex.search(self._lines[index])
                    index += 1
                    if m:
                        return m
                alive = self.proc.poll() is None or self._reader.is_alive()
                remaining = deadline - time.monotonic()
                if not alive or remaining <= 0:
                    why = "timed out" if alive else f"ended ({self.proc.returncode})"
                    raise AssertionError(
                        f"{self.name}: no line matching {pattern!r} ({why} after "
                        f"{timeout - max(remaining, 0):.1f} s); output:\n{self.tail()}"
                    )
                self._cond.wait(min(remaining, 0.2))

    def matches(self, pattern: str) -> list[re.Match]:
        """Every match of `pattern` in the lines captured so far."""
        regex = re.compile(pattern)
        return [m for m in (regex.search(line) for line in self.lines) if m]

    # -- lifecycle ------------------------------------------------------------------------
    def wait(self, timeout: float = 10.0) -> int:
        """Wait for the process to end by itself; its exit code (AssertionError on timeout)."""
        try:
            code = self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            raise AssertionError(f"{self.name} still running after {timeout} s; output:\n{self.tail()}") from None
        self._reader.join(timeout=2.0)
        return code

    def send_signal(self, sig: int = signal.SIGINT) -> None:
        """Send `sig` to the process's group."""
        try:
            os.killpg(self.proc.pid, sig)
        except ProcessLookupError:
            pass

    def stop(self, sig: int = signal.SIGINT, timeout: float = 10.0) -> int:
        """Send `sig`, wait up to `timeout` s (then SIGKILL), return the exit code.

        ``stop_seconds`` records how long the process took to end after the signal.
        """
        t0 = time.monotonic()
        if self.proc.poll() is None:
            self.send_signal(sig)
            try:
                self.proc.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                self.kill()
        self.stop_seconds = time.monotonic() - t0
        self._reader.join(timeout=2.0)
        return self.proc.returncode

    def kill(self) -> None:
        """SIGKILL the process group (also its leftovers) and reap the process."""
        try:
            os.killpg(self.proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.proc.wait()

    @property
    def running(self) -> bool:
        return self.proc.poll() is None


class GraphSession:
    """Starts processes and kills whatever is left of them when closed (a context manager)."""

    def __init__(self, echo: bool = False):
        self._procs: list[GraphProcess] = []
        self._echo = echo

    def start(self, argv: Sequence[str], name: str | None = None,
              env: Mapping[str, str] | None = None, cwd: str | Path | None = None) -> GraphProcess:
        """Start `argv` as a :class:`GraphProcess` owned by this session."""
        proc = GraphProcess(argv, name=name, env=env, cwd=cwd, echo=self._echo)
        self._procs.append(proc)
        return proc

    def close(self, grace: float = 5.0) -> None:
        """SIGINT what still runs (so a launcher stops its nodes), SIGKILL it after `grace` s."""
        running = [p for p in self._procs if p.running]
        for proc in running:
            proc.send_signal(signal.SIGINT)
        deadline = time.monotonic() + grace
        for proc in running:
            try:
                proc.proc.wait(timeout=max(0.0, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                pass
        for proc in self._procs:
            proc.kill()

    def __enter__(self) -> GraphSession:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


@pytest.fixture
def graph() -> Iterator[GraphSession]:
    """A :class:`GraphSession` for one test; leftovers are killed at teardown."""
    with GraphSession(echo=bool(os.environ.get("EXO_TEST_ECHO"))) as session:
        yield session


@pytest.fixture(scope="module")
def module_graph() -> Iterator[GraphSession]:
    """A :class:`GraphSession` shared by the tests of one module (processes started once)."""
    with GraphSession(echo=bool(os.environ.get("EXO_TEST_ECHO"))) as session:
        yield session

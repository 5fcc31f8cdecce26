"""`exo reestimate --jobs 2` stopped from outside, as a job scheduler or the OOM killer would:
the command ends in seconds, with the bag written so far closed, readable and named.

- SIGTERM to the whole process group (`timeout`, `kill -TERM -<pgid>`, SLURM, systemd): the
  workers die at any point, possibly in the middle of a message. Before the fix it hung for ever in
  the pool's shutdown, and its bag was never closed (2026-12-17).
- Workers killed (SIGKILL; all three, or the two estimator workers): the command says which process
  ended, and stops with exit code 2.
"""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import psutil
import pytest

from exo_bag.reader import BagReader
from reestimate_inputs import simulated_input

SECONDS = 30.0


@pytest.fixture(scope="module")
def long_bag(tmp_path_factory):
    d = tmp_path_factory.mktemp("reest_signals")
    simulated_input(d, SECONDS, seed=5)
    return d


def _start(d: Path, out: Path) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "exo_bag.reestimate", str(d / "in"), "--out", str(out),
                             "--params", str(d / "p.yaml"), "--jobs", "2", "--quiet"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)


def _wait_for_output(out: Path, proc: subprocess.Popen, min_bytes: int = 300_000, timeout: float = 60.0) -> None:
    """Until the bag being written (a temporary directory next to `out`) holds `min_bytes`."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        assert proc.poll() is None, proc.communicate()
        files = list(out.parent.glob(f".{out.name}.*/{out.name}/*.mcap"))
        if files and files[0].stat().st_size >= min_bytes:
            return
        time.sleep(0.1)
    raise AssertionError("the re-estimation wrote nothing in time")


def _workers(proc: subprocess.Popen) -> list:
    """The forkserver's children: the estimator workers and the human_state process."""
    kids = psutil.Process(proc.pid).children(recursive=True)
    return [k for k in kids if "forkserver" in " ".join(k.cmdline()) and k.ppid() != proc.pid]


def _check_partial(out: Path, err: str) -> None:
    part = out.with_name(out.name + ".partial")
    assert not out.exists()
    assert "partial bag" in err and str(part) in err, err
    reader = BagReader(part)
    counts = {t: sum(1 for _ in reader.messages(topics=[t])) for t in ("/joint_torques", "/human_state")}
    assert counts["/joint_torques"] > 0 and counts["/human_state"] >= counts["/joint_torques"], counts
    assert not list(out.parent.glob(f".{out.name}.*"))  # no temporary directory left


def test_sigterm_to_the_process_group_ends_the_run_with_its_partial_bag(long_bag, tmp_path):
    out = tmp_path / "o"
    proc = _start(long_bag, out)
    try:
        _wait_for_output(out, proc)
        assert _workers(proc), "no worker processes"
        os.killpg(proc.pid, signal.SIGTERM)
        _, err = proc.communicate(timeout=20)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 130, err
    assert "interrupted" in err
    _check_partial(out, err)


def _kill_workers(d: Path, out: Path, skip_first: bool) -> tuple[int, str, int]:
    """Start a run, kill its worker processes once it writes (all three, or with `skip_first` the
    two estimator workers: the human_state process is spawned first); its exit code, stderr and
    how many were killed."""
    proc = _start(d, out)
    try:
        _wait_for_output(out, proc)
        victims = sorted(_workers(proc), key=lambda p: p.pid)[1 if skip_first else 0:]
        for v in victims:
            v.kill()
        _, err = proc.communicate(timeout=20)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    return proc.returncode, err, len(victims)


def test_a_killed_worker_is_named_and_stops_the_run_with_its_partial_bag(long_bag, tmp_path):
    out = tmp_path / "o"
    code, err, killed = _kill_workers(long_bag, out, skip_first=False)
    assert killed == 3  # 2 estimator workers + human_state
    assert code == 2, err
    assert ("estimator worker process ended abruptly" in err) or ("human_state process stopped" in err), err
    _check_partial(out, err)


def test_killed_estimator_workers_are_named_and_stop_the_run(long_bag, tmp_path):
    """Only the two estimator workers killed (the human_state process is spawned first): the command
    names them and stops with its partial bag. Before the fix, 4 runs in 10 waited for ever (a worker
    killed while sending its results leaves the pool's manager thread waiting for the rest) and 4
    ended with BrokenProcessPool's traceback, exit code 1 (a chunk submitted to the broken pool);
    two runs here, to catch either."""
    for k in range(2):
        out = tmp_path / f"o{k}"
        code, err, killed = _kill_workers(long_bag, out, skip_first=True)
        assert killed == 2
        assert code == 2, err
        assert "estimator worker process ended abruptly" in err and "Traceback" not in err, err
        _check_partial(out, err)

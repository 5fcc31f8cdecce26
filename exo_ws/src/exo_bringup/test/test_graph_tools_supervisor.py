"""The process supervisor's lifecycle rules, on tiny Python processes (no ROS; ~2 s in all)."""
import io
import os
import signal
import sys
import threading
import time

from exo_bringup.graph_tools.launch_plan import ProcessPlan
from exo_bringup.graph_tools.supervisor import Supervisor, describe_exit

SLEEPER = "import time\nprint('up', flush=True)\nwhile True: time.sleep(0.05)"
STUBBORN = "import signal, time\nsignal.signal(signal.SIGINT, signal.SIG_IGN)\nprint('up', flush=True)\ntime.sleep(60)"
# the same, with the stack dump on SIGUSR1 that every node run by exo_runtime.run_node has
STUCK_NODE = ("import signal, sys, time\nfrom exo_runtime.node_runner import enable_stack_dumps\nenable_stack_dumps()\n"
              "signal.signal(signal.SIGINT, signal.SIG_IGN)\nprint('up', flush=True)\n\ndef stuck_here():\n"
              "    time.sleep(60)\n\nstuck_here()")


def plan(name, code, **kw):
    return ProcessPlan(name=name, argv=(sys.executable, "-c", code), env=dict(os.environ), extra_env={}, **kw)


def run(plans, stop_on=(), **kw):
    """Run `plans`; stop (SIGINT) once each (name, text, n) of `stop_on` was seen in n output lines.

    Stopping on output rather than after a fixed time keeps the tests free of start-up races
    (a Python process interrupted while still importing exits with code 1) on a loaded machine.
    """
    out = io.StringIO()
    seen = {key: 0 for key in stop_on}

    def on_line(name, line):
        for key in seen:
            if key[0] == name and key[1] in line:
                seen[key] += 1
        if seen and all(seen[key] >= key[2] for key in seen):
            sup.request_stop(signal.SIGINT)

    sup = Supervisor(plans, out=out, stop_timeout=kw.pop("stop_timeout", 2.0), on_line=on_line)
    result = sup.run(**kw)
    return result, out.getvalue().splitlines()


def test_lines_are_prefixed_and_a_duration_stop_is_clean():
    result, lines = run([plan("alpha", SLEEPER), plan("beta", SLEEPER)],
                         stop_on=[("alpha", "up", 1), ("beta", "up", 1)], duration=30)
    assert result.exit_code == 0, lines
    assert "[alpha] up" in lines and "[beta] up" in lines
    # an uncaught KeyboardInterrupt ends Python with -SIGINT (or 130): a clean reaction to SIGINT
    assert all(code in (0, -signal.SIGINT, 130) for code in result.return_codes.values())


def test_required_crash_stops_all_and_names_the_node():
    t0 = time.monotonic()
    crash = "import time, sys\ntime.sleep(1.0)\nprint('boom', flush=True)\nsys.exit(3)"
    result, lines = run([plan("steady", SLEEPER), plan("crasher", crash)], duration=20)
    assert time.monotonic() - t0 < 5
    assert result.exit_code == 1
    assert result.failures == ["node 'crasher' died unexpectedly (exit code 3)"]
    assert "[crasher] boom" in lines and "[exo launch] FAILED: node 'crasher' died unexpectedly (exit code 3)" in lines
    assert result.return_codes["steady"] is not None


def test_optional_node_may_finish_and_others_keep_running():
    result, lines = run([plan("steady", SLEEPER), plan("player", "print('done')", required=False)],
                         stop_on=[("steady", "up", 1), ("exo launch", "'player' finished", 1)], duration=30)
    assert result.exit_code == 0, lines
    assert "[exo launch] 'player' finished (exit code 0)" in lines and result.return_codes["player"] == 0


def test_required_node_ending_with_zero_is_a_failure():
    result, _ = run([plan("steady", SLEEPER), plan("oneshot", "import time; time.sleep(1.0)")], duration=10)
    assert result.failures == ["required node 'oneshot' ended on its own (exit code 0)"]


def test_node_ignoring_sigint_is_killed_after_the_timeout():
    result, lines = run([plan("stubborn", STUBBORN)], stop_on=[("stubborn", "up", 1)], duration=30, stop_timeout=0.5)
    assert result.failures == ["node 'stubborn' did not stop within 0.5 s (killed)"]
    assert result.return_codes["stubborn"] == -signal.SIGUSR1  # a plain process dies of the stack request
    assert 0.5 <= result.stop_seconds < 2.0


def test_a_stuck_node_prints_where_it_is_before_it_is_killed():
    result, lines = run([plan("stuck", STUCK_NODE)], stop_on=[("stuck", "up", 1)], duration=30, stop_timeout=0.5)
    assert result.failures == ["node 'stuck' did not stop within 0.5 s (killed)"]
    assert result.return_codes["stuck"] == -signal.SIGKILL
    assert any(line.startswith("[stuck]") and "in stuck_here" in line for line in lines), lines


def test_respawn_restarts_a_node():
    result, lines = run([plan("steady", SLEEPER), plan("flaky", "print('hi')", required=False,
                                                       respawn=True, respawn_delay=0.1)],
                        stop_on=[("steady", "up", 1), ("flaky", "hi", 3)], duration=30)
    assert result.exit_code == 0, result.failures
    assert lines.count("[flaky] hi") == 3
    assert lines.count("[exo launch] 'flaky' ended (exit code 0); respawning in 0.1 s") >= 2


def test_request_stop_from_another_thread_forwards_sigterm():
    out = io.StringIO()
    up = threading.Event()
    sup = Supervisor([plan("steady", SLEEPER)], out=out, stop_timeout=2.0, on_line=lambda *_: up.set())
    threading.Thread(target=lambda: up.wait(20) and sup.request_stop(signal.SIGTERM)).start()
    result = sup.run(duration=20)
    assert result.exit_code == 0 and result.return_codes["steady"] == -signal.SIGTERM
    assert "[exo launch] stopping 1 node(s) with SIGTERM" in out.getvalue()


def test_describe_exit():
    assert describe_exit(3) == "exit code 3" and describe_exit(-11) == "signal SIGSEGV"


def test_signal_handler_takes_no_lock_so_ctrl_c_cannot_deadlock():
    """The CI failure: SIGINT landing while the run loop's main thread held its Event lock
    (inside wait/clear) deadlocked the handler's Event.set; the launcher ignored Ctrl-C.
    Here the lock is held by this thread and the handler runs in another: it must return."""
    sup = Supervisor([plan("a", SLEEPER)], out=io.StringIO())
    previous = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        sup.install_signal_handlers()
        handler = signal.getsignal(signal.SIGINT)
    finally:
        for s, h in previous.items():
            signal.signal(s, h)
    with sup._wake._cond:  # what the main thread holds inside Event.wait / Event.clear
        t = threading.Thread(target=handler, args=(signal.SIGTERM, None), daemon=True)
        t.start()
        t.join(timeout=1.0)
        blocked = t.is_alive()
    assert not blocked, "the signal handler waited for the run loop's lock"
    result = sup.run()  # the recorded signal stops the run as soon as it starts
    assert result.exit_code == 0


def test_a_process_runs_on_its_cpus():
    """ProcessPlan.cpus (profile cpu_affinity): the child and the threads it starts keep to them.
    The children report and end by themselves (optional one-shots), so that no stop by signal is
    involved: in two full test runs on the loaded machine both children of a SIGINT-stopped variant
    of this test outlived the 2 s stop timeout (never when run alone)."""
    cpu = max(os.sched_getaffinity(0))
    code = ("import os, threading\nseen = []\nt = threading.Thread(target=lambda: seen.append(sorted("
            "os.sched_getaffinity(0))))\nt.start(); t.join()\nprint('cpus', sorted(os.sched_getaffinity(0)), seen[0], "
            "flush=True)")
    result, lines = run([plan("pinned", code, cpus=(cpu,), required=False), plan("free", code, required=False)],
                        stop_on=[("exo launch", "'pinned' finished", 1), ("exo launch", "'free' finished", 1)],
                        duration=30)
    assert result.exit_code == 0, lines
    assert f"[pinned] cpus [{cpu}] [{cpu}]" in lines, lines
    every = sorted(os.sched_getaffinity(0))
    assert f"[free] cpus {every} {every}" in lines, lines
    assert any("started 'pinned'" in line and f"CPUs {cpu}" in line for line in lines), lines

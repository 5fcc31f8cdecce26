"""The process supervisor's lifecycle rules, on tiny Python processes (no ROS; ~2 s in all)."""
import io
import os
import signal
import sys
import threading
import time

from exo_sim_bridge.graph_tools.launch_plan import ProcessPlan
from exo_sim_bridge.graph_tools.supervisor import Supervisor, describe_exit

SLEEPER = "import time\nprint('up', flush=True)\nwhile True: time.sleep(0.05)"
STUBBORN = "import signal, time\nsignal.signal(signal.SIGINT, signal.SIG_IGN)\nprint('up', flush=True)\ntime.sleep(60)"


def plan(name, code, **kw):
    return ProcessPlan(name=name, argv=(sys.executable, "-c", code), env=dict(os.environ), extra_env={}, **kw)


def run(plans, **kw):
    out = io.StringIO()
    result = Supervisor(plans, out=out, stop_timeout=kw.pop("stop_timeout", 2.0)).run(**kw)
    return result, out.getvalue().splitlines()


def test_lines_are_prefixed_and_a_duration_stop_is_clean():
    result, lines = run([plan("alpha", SLEEPER), plan("beta", SLEEPER)], duration=0.5)
    assert result.exit_code == 0, lines
    assert "[alpha] up" in lines and "[beta] up" in lines
    # an uncaught KeyboardInterrupt ends Python with -SIGINT (or 130): a clean reaction to SIGINT
    assert all(code in (0, -signal.SIGINT, 130) for code in result.return_codes.values())


def test_required_crash_stops_all_and_names_the_node():
    t0 = time.monotonic()
    crash = "import time, sys\ntime.sleep(0.3)\nprint('boom', flush=True)\nsys.exit(3)"
    result, lines = run([plan("steady", SLEEPER), plan("crasher", crash)], duration=20)
    assert time.monotonic() - t0 < 5
    assert result.exit_code == 1
    assert result.failures == ["node 'crasher' died unexpectedly (exit code 3)"]
    assert "[crasher] boom" in lines and "[exo launch] FAILED: node 'crasher' died unexpectedly (exit code 3)" in lines
    assert result.return_codes["steady"] is not None


def test_optional_node_may_finish_and_others_keep_running():
    result, lines = run([plan("steady", SLEEPER), plan("player", "import time; time.sleep(0.3); print('done')", required=False)], duration=0.6)
    assert result.exit_code == 0, lines
    assert "[exo launch] 'player' finished (exit code 0)" in lines


def test_required_node_ending_with_zero_is_a_failure():
    result, _ = run([plan("steady", SLEEPER), plan("oneshot", "import time; time.sleep(0.3)")], duration=10)
    assert result.failures == ["required node 'oneshot' ended on its own (exit code 0)"]


def test_node_ignoring_sigint_is_killed_after_the_timeout():
    result, lines = run([plan("stubborn", STUBBORN)], duration=0.5, stop_timeout=0.5)
    assert result.failures == ["node 'stubborn' did not stop within 0.5 s (killed)"]
    assert result.return_codes["stubborn"] == -signal.SIGKILL
    assert 0.5 <= result.stop_seconds < 1.5


def test_respawn_restarts_a_node():
    result, lines = run([plan("steady", SLEEPER), plan("flaky", "print('hi')", required=False,
                                                       respawn=True, respawn_delay=0.1)], duration=0.8)
    assert result.exit_code == 0
    assert lines.count("[flaky] hi") >= 2


def test_request_stop_from_another_thread_forwards_sigterm():
    out = io.StringIO()
    sup = Supervisor([plan("steady", SLEEPER)], out=out, stop_timeout=2.0)
    threading.Timer(0.4, sup.request_stop, args=(signal.SIGTERM,)).start()
    result = sup.run(duration=20)
    assert result.exit_code == 0 and result.return_codes["steady"] == -signal.SIGTERM
    assert "[exo launch] stopping 1 node(s) with SIGTERM" in out.getvalue()


def test_describe_exit():
    assert describe_exit(3) == "exit code 3" and describe_exit(-11) == "signal SIGSEGV"

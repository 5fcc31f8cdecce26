"""run_node stops within bounds: a teardown that blocks cannot keep a stopped node alive."""
import subprocess
import sys
import textwrap
import time

from exo_runtime.node_runner import TEARDOWN_LIMIT_S

BLOCKED_TEARDOWN = textwrap.dedent("""
    import sys, time
    from rclpy.node import Node
    from exo_runtime.node_runner import run_node

    class Blocked(Node):
        def __init__(self):
            super().__init__("blocked_teardown")

        def destroy_node(self):
            time.sleep(60)  # a middleware teardown that never returns

    def closed(node):
        print("closed: report written", flush=True)

    sys.exit(run_node(Blocked, "blocked_teardown", [], on_close=closed, finished=lambda node: True,
                      exit_code=lambda node: 0))
""")


def test_a_blocked_teardown_ends_the_process_after_the_limit_with_the_report_written():
    t0 = time.monotonic()
    proc = subprocess.run([sys.executable, "-c", BLOCKED_TEARDOWN], capture_output=True, text=True, timeout=30)
    took = time.monotonic() - t0
    assert proc.returncode == 0, proc.stderr
    assert "closed: report written" in proc.stdout
    assert "teardown blocked" in proc.stderr and "in destroy_node" in proc.stderr, proc.stderr
    assert TEARDOWN_LIMIT_S <= took < TEARDOWN_LIMIT_S + 10.0


def test_a_finished_node_exits_with_its_code():
    code = BLOCKED_TEARDOWN.replace("time.sleep(60)", "super().destroy_node()").replace(
        "exit_code=lambda node: 0", "exit_code=lambda node: 3")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=30)
    assert proc.returncode == 3, proc.stderr
    assert "teardown blocked" not in proc.stderr


def test_the_default_executor_is_the_events_executor_and_the_environment_can_choose(monkeypatch):
    import pytest
    import rclpy
    from rclpy.executors import SingleThreadedExecutor

    from exo_runtime.node_runner import default_executor

    rclpy.init()
    try:
        monkeypatch.delenv("EXO_EXECUTOR", raising=False)
        assert type(default_executor()).__name__ == "EventsExecutor"
        monkeypatch.setenv("EXO_EXECUTOR", "single")
        assert isinstance(default_executor(), SingleThreadedExecutor)
        assert type(default_executor("events")).__name__ == "EventsExecutor"  # the argument wins
        monkeypatch.setenv("EXO_EXECUTOR", "multi")
        with pytest.raises(ValueError, match="EXO_EXECUTOR"):
            default_executor()
    finally:
        rclpy.try_shutdown()


EVENTS_TIMER_NODE = textwrap.dedent("""
    import sys
    from rclpy.node import Node
    from exo_runtime.node_runner import run_node

    class Ticks(Node):
        def __init__(self):
            super().__init__("ticks")
            self.n = 0
            self.create_timer(0.01, self.tick)

        def tick(self):
            self.n += 1

    def closed(node):
        print(f"ticks {node.n}", flush=True)

    sys.exit(run_node(Ticks, "ticks", [], on_close=closed, finished=lambda node: node.n >= 20))
""")


def test_a_node_under_the_events_executor_runs_its_timers_and_finishes():
    proc = subprocess.run([sys.executable, "-c", EVENTS_TIMER_NODE], capture_output=True, text=True, timeout=30,
                          env={**__import__("os").environ, "EXO_EXECUTOR": "events"})
    assert proc.returncode == 0, proc.stderr
    assert int(proc.stdout.split("ticks ")[1]) >= 20


STOPPED_RIGHT_AFTER_START = textwrap.dedent("""
    import sys
    import rclpy
    from rclpy.node import Node
    from exo_runtime.node_runner import run_node

    class Started(Node):
        def __init__(self):
            super().__init__("stopped_right_after_start")
            print("ready", flush=True)
            # what a SIGINT landing after the node's start does (rclpy's handler shuts the context
            # down); a signal sent from here would raise KeyboardInterrupt inside the start instead
            rclpy.shutdown()

    def closed(node):
        print("closed", flush=True)

    sys.exit(run_node(Started, "stopped_right_after_start", [], on_close=closed))
""")


def test_a_stop_signal_between_the_start_and_the_first_spin_is_a_clean_stop():
    # the race of tests/msg_roundtrip_peer.py in a clean-clone run (rclpy.spin then raised RCLError
    # "the given context is not valid" while creating its executor: exit code 1)
    import os
    for kind in ("single", "events"):
        proc = subprocess.run([sys.executable, "-c", STOPPED_RIGHT_AFTER_START], capture_output=True, text=True,
                              timeout=30, env={**os.environ, "EXO_EXECUTOR": kind})
        assert proc.returncode == 0, (kind, proc.stderr)
        assert proc.stdout.split() == ["ready", "closed"], (kind, proc.stdout)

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

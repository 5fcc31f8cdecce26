"""`exo launch` end to end: real nodes as processes on the session's ROS domain."""
from __future__ import annotations

import os
import signal
import statistics
import time
from pathlib import Path

import pytest
import yaml

from graph_helpers import PROFILES, exo_command, graph  # noqa: F401  (graph is a fixture)

from exo_bringup.graph_tools.rate import RATE_LINE_PATTERN


def write_profile(tmp_path: Path, nodes: list[dict], name: str = "profile.yaml") -> Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump({"nodes": nodes}))
    return path


@pytest.mark.graph
def test_two_nodes_with_a_params_file_exchange_data_and_stop_on_sigint(graph, tmp_path):  # noqa: F811
    """The publisher's rate comes from the params file (25 Hz, not its 50 Hz default)."""
    rate_hz = 25.0
    (tmp_path / "params.yaml").write_text(yaml.safe_dump({
        "talker": {"ros__parameters": {"rate_hz": rate_hz}},
        "listener": {"ros__parameters": {"topic": "/t/imu/frame", "report_period_s": 1.0}},
    }))
    profile = write_profile(tmp_path, [
        {"package": "exo_bringup", "executable": "fake_imu_publisher", "name": "talker",
         "parameters": ["params.yaml"], "remappings": [{"from": "imu/frame", "to": "/t/imu/frame"}]},
        {"package": "exo_bringup", "executable": "rate_listener", "name": "listener",
         "parameters": ["params.yaml"]},
    ])
    launch = graph.start(exo_command("launch", str(profile)), name="exo launch")
    launch.wait_for_line(r"^\[talker\] .*publishing 17 IMUs on /t/imu/frame at 25 Hz", timeout=20)
    launch.wait_for_line(r"^\[listener\] .*listening to /t/imu/frame", timeout=20)
    first = launch.wait_for_line(r"^\[listener\] .*" + RATE_LINE_PATTERN, timeout=20)
    start = len(launch.lines)
    for _ in range(3):  # three full 1 s windows after the first (partial) one
        launch.wait_for_line(r"^\[listener\] .*" + RATE_LINE_PATTERN, timeout=10, start=start)
        start = len(launch.lines)
    rates = [float(m["hz"]) for m in launch.matches(RATE_LINE_PATTERN)][1:]
    assert first["topic"] == "/t/imu/frame"
    # 20 %: the 2 shared cores of this machine starve 50 Hz Python timers by ~10 % under load
    assert abs(statistics.median(rates) - rate_hz) < 0.2 * rate_hz, rates
    code = launch.stop(signal.SIGINT, timeout=10)
    assert code == 0, launch.tail()
    assert launch.stop_seconds < 5.0
    assert "[exo launch] stopping 2 node(s) with SIGINT" in launch.lines
    assert "FAILED" not in launch.output


@pytest.mark.graph
def test_crashing_node_makes_launch_fail_naming_it(graph, tmp_path):  # noqa: F811
    profile = write_profile(tmp_path, [
        {"package": "exo_bringup", "executable": "fake_imu_publisher", "name": "doomed_imu",
         "parameters": [{"rate_hz": 20.0, "crash_after_s": 2.0}]},
        {"package": "exo_bringup", "executable": "rate_listener", "name": "survivor"},
    ])
    launch = graph.start(exo_command("launch", str(profile)), name="exo launch")
    code = launch.wait(timeout=30)
    assert code == 1, launch.tail()
    assert "[doomed_imu] " in launch.output and "InjectedCrash" in launch.output
    assert any(line.startswith("[exo launch] FAILED: node 'doomed_imu' died unexpectedly (exit code 1)")
               for line in launch.lines), launch.tail()
    # the survivor was stopped by the launcher (not killed, not reported as failed)
    assert "[exo launch] stopping 1 node(s) with SIGINT" in launch.lines, launch.tail()
    assert not any("FAILED: node 'survivor'" in line for line in launch.lines), launch.tail()


@pytest.mark.graph
def test_crashing_script_from_an_install_prefix(graph, tmp_path):  # noqa: F811
    exe = tmp_path / "prefix" / "lib" / "crashpkg" / "crasher"
    exe.parent.mkdir(parents=True)
    exe.write_text("#!/bin/sh\necho \"crasher args: $*\"\nsleep 2\nexit 7\n")
    exe.chmod(0o755)
    profile = write_profile(tmp_path, [
        {"package": "exo_bringup", "executable": "rate_listener", "name": "listener"},
        {"package": "crashpkg", "executable": "crasher", "name": "crasher", "remappings": [{"from": "a", "to": "b"}]},
    ])
    env = {"AMENT_PREFIX_PATH": f"{tmp_path / 'prefix'}:{os.environ['AMENT_PREFIX_PATH']}"}
    launch = graph.start(exo_command("launch", str(profile), "--timeout", "3"), name="exo launch", env=env)
    code = launch.wait(timeout=30)
    assert code == 1, launch.tail()
    assert "[crasher] crasher args: --ros-args -r __node:=crasher -r a:=b" in launch.lines
    assert "[exo launch] FAILED: node 'crasher' died unexpectedly (exit code 7)" in launch.lines
    assert not any("FAILED: node 'listener'" in line for line in launch.lines), launch.tail()


@pytest.mark.graph
@pytest.mark.parametrize("node, expected", [
    ({"package": "exo_bringup", "executable": "no_such_node", "name": "ghost"},
     "executable 'no_such_node' not found in package 'exo_bringup'"),
    ({"package": "exo_bringup", "executable": "rate_listener", "name": "l", "parameters": ["params/missing.yaml"]},
     "nodes[1].parameters[0]: params file"),
])
def test_bad_profile_fails_at_once_through_the_cli(graph, tmp_path, node, expected):  # noqa: F811
    profile = write_profile(tmp_path, [
        {"package": "exo_bringup", "executable": "fake_imu_publisher", "name": "fine"}, node])
    t0 = time.monotonic()
    launch = graph.start(exo_command("launch", str(profile)), name="exo launch")
    assert launch.wait(timeout=15) == 2
    assert time.monotonic() - t0 < 10
    assert expected in launch.output, launch.output
    assert "started" not in launch.output  # nothing was started


def test_dry_run_prints_the_command_lines(graph, tmp_path):  # noqa: F811
    launch = graph.start(exo_command("launch", str(PROFILES / "demo_dataflow.yaml"), "--dry-run"), name="dry")
    assert launch.wait(timeout=15) == 0
    params = PROFILES / "params" / "demo_dataflow.yaml"
    assert any(line.startswith("[fake_imu] ") and line.endswith(
        f"/lib/exo_bringup/fake_imu_publisher --ros-args -r __node:=fake_imu --params-file {params}"
        " -r imu/frame:=/demo/imu/frame") for line in launch.lines), launch.output


@pytest.mark.graph
def test_exo_demo_reports_the_rate_and_exits_zero(graph):  # noqa: F811
    demo = graph.start(exo_command("demo", "--dataflow", "--duration", "4"), name="exo demo")
    assert demo.wait(timeout=30) == 0, demo.tail()
    m = demo.wait_for_line(r"^  /demo/imu/frame \(seen by rate_listener\): median (?P<hz>[0-9.]+) Hz", timeout=1)
    assert abs(float(m["hz"]) - 50.0) < 10.0, demo.tail()  # demo_dataflow's params file: 50 Hz


@pytest.mark.graph
def test_bad_parameter_value_fails_the_launch_with_a_clear_line(graph, tmp_path):  # noqa: F811
    profile = write_profile(tmp_path, [
        {"package": "exo_bringup", "executable": "fake_imu_publisher", "name": "bad_rate",
         "parameters": [{"rate_hz": -1.0}]}])
    launch = graph.start(exo_command("launch", str(profile)), name="exo launch")
    assert launch.wait(timeout=30) == 1, launch.tail()
    assert "[bad_rate] fake_imu_publisher: error: parameter rate_hz must be > 0 Hz, got -1.0" in launch.lines, launch.tail()
    assert "[exo launch] FAILED: node 'bad_rate' died unexpectedly (exit code 2)" in launch.lines


@pytest.mark.graph
def test_sigterm_is_forwarded_and_stops_cleanly(graph):  # noqa: F811
    launch = graph.start(exo_command("launch", str(PROFILES / "demo_dataflow.yaml")), name="exo launch")
    launch.wait_for_line(r"^\[rate_listener\] .*" + RATE_LINE_PATTERN, timeout=20)
    assert launch.stop(signal.SIGTERM, timeout=10) == 0, launch.tail()
    assert launch.stop_seconds < 5.0
    assert "[exo launch] stopping 2 node(s) with SIGTERM" in launch.lines

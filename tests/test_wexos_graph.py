"""Cross-process: sim_wexos + wexos_assistance + flight_game; commands flow, the game advances."""
import os
import shutil
import subprocess
import time

import pytest

PARAMS = os.path.join(os.path.dirname(__file__), "..", "exo_ws", "src", "exo_bringup", "profiles", "params")
PARAM_FILES = ["wexos_sim.yaml", "wexos_assistance.yaml", "wexos_flight_game.yaml"]
NODES = [("exo_sim_bridge", "sim_wexos"), ("exo_control", "wexos_assistance"), ("exo_control", "flight_game")]


def _exe(pkg, name):
    found = shutil.which(name)
    if found:
        return found
    for prefix in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep):
        cand = os.path.join(prefix, "lib", pkg, name)
        if os.path.exists(cand):
            return cand
    pytest.skip(f"console script {name} not installed")


@pytest.mark.graph
@pytest.mark.timeout(60)
def test_wexos_graph_commands_flow_and_game_advances():
    import rclpy
    from exo_msgs.msg import GameStatus, WexosCommand
    procs = [subprocess.Popen([_exe(p, n), "--ros-args", "--params-file", os.path.join(PARAMS, f)]
                              + (["-p", "hit_radius:=15.0"] if n == "flight_game" else []), env=os.environ.copy(),
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
             for (p, n), f in zip(NODES, PARAM_FILES)]
    rclpy.init()
    node = rclpy.create_node("wexos_graph_probe")
    cmds, status = [], []
    node.create_subscription(WexosCommand, "wexos/command", cmds.append, 50)
    node.create_subscription(GameStatus, "game/status", status.append, 50)
    try:
        t0 = time.time()
        while time.time() - t0 < 30:
            rclpy.spin_once(node, timeout_sec=0.1)
            if status and max(s.target_id for s in status) >= 2 and len(cmds) > 50:
                break
        for p in procs:
            assert p.poll() is None, p.stderr.read().decode()[-2000:]
    finally:
        node.destroy_node()
        rclpy.shutdown()
        for p in procs:
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
    assert len(cmds) > 50, f"only {len(cmds)} commands"
    assert all(c.mode == WexosCommand.MODE_ASSIST for c in cmds)
    assert any(abs(c.assistive_torque[0]) > 0 for c in cmds)
    assert max(abs(c.joint_torque[0]) for c in cmds) <= 6.38 + 1e-9
    assert status and status[-1].game == "flight"
    assert max(s.target_id for s in status) >= 2, "no target reached in 30 s"

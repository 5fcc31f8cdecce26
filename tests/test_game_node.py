"""Cross-process test of the game_targets node (seed 003 §III): target and status vs the core."""
import os
import subprocess
import time

import numpy as np
import pytest
from graph_helpers import stop_process
from exo_estimation.model.resolve import project_urdf

URDF = str(project_urdf("exoSubject02"))

pytestmark = pytest.mark.graph


def _executable(name):
    """The installed console script (install/exo_control/lib/exo_control/<name>), as `ros2 run`."""
    from exo_bringup.graph_tools.executables import find_executable, search_prefixes

    return str(find_executable("exo_control", name, search_prefixes()))


def test_game_targets_node_calibrates_publishes_and_times_out():
    import pinocchio as pin
    import rclpy
    from exo_msgs.msg import GameStatus, GameTarget, HumanState
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data

    from exo_control.game import overhead_geometry as G
    from exo_control.game.overhead import OverheadGame, OverheadProtocol, Phase, Result

    model = pin.buildModelFromUrdf(URDF, pin.JointModelFreeFlyer())
    base = (0.2, -0.1, 1.0)
    q = G.calibration_configuration(model, base)  # tool tip exactly at the screen centre
    centre = G.screen_center(model, G.tool_offset(0.3), base)
    expected = OverheadGame(OverheadProtocol(target=tuple(centre), subject_height=1.75, seed=5, session="WE",
                                            start_angle_deg=30.0))

    proc = subprocess.Popen(
        [_executable("game_targets"), "--ros-args", "-p", f"urdf_path:={URDF}", "-p", "session:=WE",
         "-p", "seed:=5", "-p", "subject_height:=1.75", "-p", "start_angle_deg:=30.0", "-p", "tool_length:=0.3", "-p", "trial_timeout:=1.0"],
        env=os.environ.copy(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    rclpy.init()
    node = rclpy.create_node("test_game_node")
    targets, statuses = [], []
    try:
        qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
        node.create_subscription(GameTarget, "game/target", targets.append, qos)
        node.create_subscription(GameStatus, "game/status", statuses.append, 10)
        pub = node.create_publisher(HumanState, "human_state", qos_profile_sensor_data)
        msg = HumanState()
        msg.base_position = [float(v) for v in base]
        msg.base_orientation = [0.0, 0.0, 0.0, 1.0]
        msg.joint_names = [model.names[i] for i in range(2, model.njoints)]
        msg.position = [float(q[model.joints[i].idx_q]) for i in range(2, model.njoints)]
        deadline = time.monotonic() + 20.0
        while time.monotonic() < deadline and len(targets) < 2:
            pub.publish(msg)
            rclpy.spin_once(node, timeout_sec=0.05)
            assert proc.poll() is None, proc.stdout.read()
        assert len(targets) >= 2, f"targets received: {len(targets)}"
        end = time.monotonic() + 0.5
        while time.monotonic() < end:  # let the statuses of trial 2 arrive
            pub.publish(msg)
            rclpy.spin_once(node, timeout_sec=0.05)
        sched = expected.schedule[0]
        for got, trial in zip(targets[:2], sched[:2]):
            assert got.game == "overhead" and got.target_id == trial.target_id
            np.testing.assert_allclose([got.position.x, got.position.y, got.position.z], centre, atol=1e-9)
            assert got.radius == pytest.approx((0.023, 0.046)[trial.size_index] / 2)
            assert got.start_index == trial.start_index
            sp = np.array([got.start_point.x, got.start_point.y, got.start_point.z])
            np.testing.assert_allclose(sp, expected.protocol.start_points[trial.start_index], atol=1e-9)
            assert np.hypot(*(sp - centre)[:2]) == pytest.approx(1.75 / 6, abs=1e-9)
        assert Phase.START == GameStatus.PHASE_START and Result.TIMEOUT == GameStatus.RESULT_TIMEOUT
        first = [s for s in statuses if s.target_id == 1]
        assert first and all(s.session == "WE" and s.block == 1 and s.trial == 1 for s in first)
        # the tip stays at the centre (never at the start point): trial 1 times out, session goes on
        ends = [s for s in statuses if s.trial == 1 and s.result == GameStatus.RESULT_TIMEOUT]
        assert ends and ends[0].phase == GameStatus.PHASE_START
        assert any(s.trial == 2 and s.phase == GameStatus.PHASE_START for s in statuses)
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        stop_process(proc)
    assert proc.returncode in (0, -15), f"node exit code {proc.returncode}"

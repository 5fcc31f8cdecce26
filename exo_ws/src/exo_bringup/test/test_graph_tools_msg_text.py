"""Message -> YAML text (graph_tools.msg_text), against hand-written expected text and values."""
import math

import yaml
from exo_msgs.msg import GameTarget, ImuFrame
from sensor_msgs.msg import Imu

from exo_bringup.graph_tools.msg_text import message_to_text
from exo_bringup.graph_tools.msg_types import import_message, parse_type_name, type_name_of


def test_exact_text_of_a_small_message():
    msg = GameTarget(game='over"head', target_id=7, radius=0.25)
    msg.header.stamp.sec = 3
    msg.header.frame_id = "world"
    msg.position.x = -1.5
    assert message_to_text(msg) == "\n".join([
        "header:", "  stamp:", "    sec: 3", "    nanosec: 0", '  frame_id: "world"',
        'game: "over\\"head"', "target_id: 7",
        "position:", "  x: -1.5", "  y: 0.0", "  z: 0.0",
        "radius: 0.25",
        "start_point:", "  x: 0.0", "  y: 0.0", "  z: 0.0",
        "start_index: 0",
    ])


def test_full_text_is_yaml_with_every_value():
    from sensor_msgs.msg import Imu

    msg = Imu()
    msg.header.frame_id = "RightUpperArm_imu"
    msg.linear_acceleration.z = 1.0 / 3.0
    msg.orientation_covariance[0] = float("nan")
    msg.orientation_covariance[8] = float("-inf")
    msg.orientation_covariance[4] = 1e-300
    back = yaml.safe_load(message_to_text(msg, full=True))
    assert back["header"]["frame_id"] == "RightUpperArm_imu"
    assert back["linear_acceleration"] == {"x": 0.0, "y": 0.0, "z": 1.0 / 3.0}
    cov = back["orientation_covariance"]
    assert len(cov) == 9 and math.isnan(cov[0]) and cov[8] == -math.inf and cov[4] == 1e-300


def test_sequences_are_shortened_unless_full():
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus

    msg = ImuFrame(sensor_names=[f"s{i}" for i in range(17)], orientation=[0.0, 0.0, 0.0, 1.0] * 17)
    text = message_to_text(msg, max_items=2)
    assert 'sensor_names: ["s0", "s1", \'...\']  # 17 items' in text.splitlines()
    assert any(line.startswith("orientation: [0.0, 0.0, '...']") and "# 68 items" in line for line in text.splitlines())
    full = yaml.safe_load(message_to_text(msg, full=True))
    assert full["sensor_names"] == [f"s{i}" for i in range(17)] and len(full["orientation"]) == 68
    assert full["link_names"] == []
    arr = DiagnosticArray(status=[DiagnosticStatus(name=f"n{k}", level=b"\x01") for k in range(3)])
    text = message_to_text(arr, max_items=2)
    assert "- '...'  # 3 items" in text.splitlines() and text.count("- level:") == 2
    full = yaml.safe_load(message_to_text(arr, full=True))
    assert [st["name"] for st in full["status"]] == ["n0", "n1", "n2"]


def test_type_names():
    assert parse_type_name("exo_msgs/msg/ImuFrame") == ("exo_msgs", "ImuFrame")
    assert import_message("sensor_msgs/Imu") is Imu
    assert type_name_of(ImuFrame()) == "exo_msgs/msg/ImuFrame"

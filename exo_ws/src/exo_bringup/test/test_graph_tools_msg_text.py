"""Message -> YAML text (graph_tools.msg_text), against hand-written expected text and values."""
import math

import yaml
from exo_msgs.msg import GameTarget, ImuFrame, LinkWrench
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
    msg = LinkWrench(link_name="RightUpperArm", frame="link")
    msg.wrench.force.z = 1.0 / 3.0
    msg.covariance[0] = float("nan")
    msg.covariance[35] = float("-inf")
    msg.covariance[7] = 1e-300
    back = yaml.safe_load(message_to_text(msg, full=True))
    assert back["link_name"] == "RightUpperArm"
    assert back["wrench"]["force"] == {"x": 0.0, "y": 0.0, "z": 1.0 / 3.0}
    assert len(back["covariance"]) == 36 and math.isnan(back["covariance"][0])
    assert back["covariance"][35] == -math.inf and back["covariance"][7] == 1e-300


def test_sequences_are_shortened_unless_full():
    msg = ImuFrame(sensor_names=[f"s{i}" for i in range(17)], imus=[Imu() for _ in range(3)])
    text = message_to_text(msg, max_items=2)
    assert 'sensor_names: ["s0", "s1", \'...\']  # 17 items' in text.splitlines()
    assert "- '...'  # 3 items" in text.splitlines()
    assert text.count("- header:") == 2
    full = yaml.safe_load(message_to_text(msg, full=True))
    assert full["sensor_names"] == [f"s{i}" for i in range(17)] and len(full["imus"]) == 3
    assert full["imus"][2]["orientation"] == {"x": 0.0, "y": 0.0, "z": 0.0, "w": 1.0}
    assert full["link_names"] == []


def test_type_names():
    assert parse_type_name("exo_msgs/msg/ImuFrame") == ("exo_msgs", "ImuFrame")
    assert import_message("sensor_msgs/Imu") is Imu
    assert type_name_of(ImuFrame()) == "exo_msgs/msg/ImuFrame"

"""`exo topics` and `exo echo` against a running fake IMU publisher."""
from __future__ import annotations

import re

import pytest
import yaml

from graph_helpers import GraphSession, exo_command, executable

from exo_bringup.graph_tools.synthetic_imu import SUIT_LINKS

RATE_HZ = 20.0


@pytest.fixture(scope="module")
def publisher():
    """A fake IMU publisher at rest (no motion: exact readings) on /echo_test/imu/frame."""
    with GraphSession() as session:
        pub = session.start([
            executable("exo_bringup", "fake_imu_publisher"), "--ros-args", "-r", "__node:=still_imu",
            "-p", f"rate_hz:={RATE_HZ}", "-p", "yaw_amplitude_rad:=0.0", "-p", "bob_amplitude_m:=0.0",
            "-r", "imu/frame:=/echo_test/imu/frame",
        ], name="pub")
        pub.wait_for_line(r"publishing 17 IMUs on /echo_test/imu/frame", timeout=20)
        yield pub
        assert pub.stop() == 0, pub.tail()


@pytest.mark.graph
def test_topics_lists_type_and_rate(publisher):
    with GraphSession() as session:
        topics = session.start(exo_command("topics", "--duration", "3", "--discovery", "1.5"), name="topics")
        assert topics.wait(timeout=20) == 0, topics.tail()
    row = [line for line in topics.lines if line.startswith("/echo_test/imu/frame ")]
    assert row, topics.output
    m = re.match(r"^/echo_test/imu/frame\s+exo_msgs/msg/ImuFrame\s+1\s+([0-9.]+) Hz$", row[0])
    assert m, row[0]
    assert abs(float(m.group(1)) - RATE_HZ) < 0.15 * RATE_HZ
    assert topics.lines[0].split() == ["TOPIC", "TYPE", "PUBS", "RATE"]


@pytest.mark.graph
def test_echo_prints_count_messages_as_yaml(publisher):
    with GraphSession() as session:
        echo = session.start(exo_command("echo", "echo_test/imu/frame", "--count", "2", "--full"), name="echo")
        assert echo.wait(timeout=20) == 0, echo.tail()
    docs = [d for d in echo.output.split("\n---") if d.strip()]
    assert len(docs) == 2, echo.output[-2000:]
    frames = [yaml.safe_load(d) for d in docs]
    assert frames[1]["sample_counter"] == frames[0]["sample_counter"] + 1
    for frame in frames:
        assert frame["link_names"] == list(SUIT_LINKS)
        assert frame["sensor_names"] == [f"{link}_imu" for link in SUIT_LINKS]
        assert frame["linear_acceleration"] == [0.0, 0.0, 9.81] * 17  # at rest: +g up
        assert frame["orientation"] == [0.0, 0.0, 0.0, 1.0] * 17
        assert frame["angular_velocity"] == [0.0] * 51


@pytest.mark.graph
def test_echo_shortens_arrays_by_default(publisher):
    with GraphSession() as session:
        echo = session.start(exo_command("echo", "/echo_test/imu/frame", "--count", "1", "--max-items", "3"), name="echo")
        assert echo.wait(timeout=20) == 0, echo.tail()
    assert 'link_names: ["Pelvis", "T8", "Head", \'...\']  # 17 items' in echo.lines, echo.output[:2000]


@pytest.mark.graph
def test_echo_unknown_topic_fails_with_a_clear_message():
    with GraphSession() as session:
        echo = session.start(exo_command("echo", "/no/such/topic", "--timeout", "1"), name="echo")
        assert echo.wait(timeout=20) == 1
    assert "exo echo: error: topic '/no/such/topic' has no publisher in the ROS graph after 1 s" in echo.output

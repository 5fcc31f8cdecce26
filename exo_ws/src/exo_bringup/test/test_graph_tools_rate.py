"""Rate measurement (graph_tools.rate) on exact arrival times."""
import re

from exo_bringup.graph_tools.rate import RATE_LINE_FORMAT, RATE_LINE_PATTERN, RateMeter


def test_rate_of_regular_arrivals_and_window_continuity():
    meter = RateMeter()
    assert meter.rate() is None
    meter.tick(0.0)
    assert meter.rate() is None  # one arrival has no rate
    for k in range(1, 51):
        meter.tick(k * 0.02)
    assert abs(meter.rate() - 50.0) < 1e-9
    meter.reset()
    for k in range(51, 61):  # 10 arrivals at 0.05 s spacing after the window's last arrival
        meter.tick(1.0 + (k - 50) * 0.05)
    assert abs(meter.rate() - 20.0) < 1e-9
    assert meter.total == 61


def test_rate_line_round_trip():
    line = RATE_LINE_FORMAT.format(topic="/demo/imu/frame", hz=49.987, count=50, window=1.0, total=250)
    m = re.search(RATE_LINE_PATTERN, "[rate_listener] [INFO] [1.0] [rate_listener]: " + line)
    assert m["topic"] == "/demo/imu/frame" and float(m["hz"]) == 49.99 and int(m["count"]) == 50

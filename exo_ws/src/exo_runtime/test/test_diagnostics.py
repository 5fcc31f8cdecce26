"""exo_runtime.diagnostics: the node's status message, checked field by field and through rclpy's
own serialization (a round trip of the bytes a subscriber gets)."""
import pytest
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from exo_runtime.diagnostics import OK, WARN, diagnostic_array


def test_status_fields_and_values_in_order():
    arr = diagnostic_array(Time(sec=12, nanosec=5), "xsens_ingest", "xsens_mvn", WARN, "receiving",
                           [("frames", 3), ("rate_hz", f"{59.996:.2f}"), ("last_error", "")])
    assert (arr.header.stamp.sec, arr.header.stamp.nanosec) == (12, 5)
    (st,) = arr.status
    assert (st.name, st.hardware_id, st.level, st.message) == ("xsens_ingest", "xsens_mvn", DiagnosticStatus.WARN,
                                                              "receiving")
    assert [(kv.key, kv.value) for kv in st.values] == [("frames", "3"), ("rate_hz", "60.00"), ("last_error", "")]


def test_mapping_values_and_round_trip():
    from rclpy.serialization import deserialize_message, serialize_message

    arr = diagnostic_array(Time(), "flight_game", "flight_simulator", OK, "running", {"target": 2, "hits": 0})
    back = deserialize_message(serialize_message(arr), DiagnosticArray)
    assert back == arr
    assert [(kv.key, kv.value) for kv in back.status[0].values] == [("target", "2"), ("hits", "0")]


def test_unknown_level_is_refused():
    with pytest.raises(ValueError, match="not a DiagnosticStatus level"):
        diagnostic_array(Time(), "n", "h", b"\x07", "m")

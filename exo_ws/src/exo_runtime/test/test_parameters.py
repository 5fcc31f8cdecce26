"""The parameter schema (exo_runtime.parameters): one dataclass per node gives the defaults, the
checks, the ROS 2 YAML reading and the rclpy declarations with descriptors."""
from dataclasses import dataclass

import pytest

from exo_runtime.parameters import ParameterError, ParamsBase, from_mapping, from_ros_yaml, param, specs, yaml_section


@dataclass(frozen=True)
class Demo(ParamsBase):
    rate_hz: float = param(60.0, "sample rate", unit="Hz", low=1.0, high=1000.0)
    window: int = param(5, "filter window", low=3, high=99)
    mode: str = param("sot", "estimator mode", choices=("sot", "task2"))
    gains: tuple[float, ...] = param((1.0, 2.0), "gains", unit="N m", low=0.0)
    links: tuple[str, ...] = param((), "links", kind="str[]")
    flag: bool = param(True, "a flag")


@dataclass(frozen=True)
class Other(ParamsBase):
    topic: str = param("a/b", "a topic")


def test_defaults_types_and_specs():
    d = Demo()
    assert d.rate_hz == 60.0 and d.window == 5 and d.gains == (1.0, 2.0) and d.links == ()
    assert [n for n, _, _ in specs(Demo)] == ["rate_hz", "window", "mode", "gains", "links", "flag"]
    assert Demo(rate_hz=100).rate_hz == 100.0 and isinstance(Demo(rate_hz=100).rate_hz, float)  # int -> float
    assert Demo(links=["x", "y"]).links == ("x", "y")


@pytest.mark.parametrize("kw, name, text", [
    ({"rate_hz": 0.5}, "rate_hz", "outside"), ({"window": 2.5}, "window", "expected int"),
    ({"mode": "magic"}, "mode", "not one of"), ({"gains": [1.0, -1.0]}, "gains", "outside"),
    ({"flag": 1}, "flag", "expected bool"), ({"rate_hz": float("nan")}, "rate_hz", "finite"),
    ({"gains": "1.0"}, "gains", r"expected float\[\]")])
def test_bad_values_name_the_parameter(kw, name, text):
    with pytest.raises(ParameterError, match=text) as ei:
        Demo(**kw)
    assert ei.value.name == name and f"'{name}'" in str(ei.value)


def test_mapping_and_ros_yaml(tmp_path):
    with pytest.raises(ParameterError, match="known: .*rate_hz") as ei:
        from_mapping(Demo, {"rate_hz_": 3.0})
    assert ei.value.name == "rate_hz_"
    p = tmp_path / "p.yaml"
    p.write_text("/**:\n  ros__parameters:\n    rate_hz: 120\n    topic: x/y\n"
                 "node:\n  ros__parameters:\n    window: 7\n    mode: task2\n"
                 "other_node:\n  ros__parameters:\n    window: 9\n")
    d, o = from_ros_yaml(p, "node", Demo, Other)
    assert (d.rate_hz, d.window, d.mode, o.topic) == (120.0, 7, "task2", "x/y")
    assert from_ros_yaml(None, "node", Demo) == Demo()
    p.write_text("node:\n  ros__parameters:\n    windw: 7\n")
    with pytest.raises(ParameterError, match="windw"):
        from_ros_yaml(p, "node", Demo, Other)
    p.write_text("node: [1, 2]\n")
    with pytest.raises(ParameterError, match="ros__parameters"):
        from_ros_yaml(p, "node", Demo)
    assert yaml_section("n", Demo(), Other())["n"]["ros__parameters"]["topic"] == "a/b"


def test_declared_on_a_node_with_descriptors():
    rclpy = pytest.importorskip("rclpy")
    from exo_runtime.parameters import declare

    rclpy.init(args=["--ros-args", "-p", "rate_hz:=240", "-p", "links:=[a, b]"])
    try:
        node = rclpy.create_node("schema_test")
        d, o = declare(node, Demo, Other)
        assert d.rate_hz == 240.0 and d.links == ("a", "b") and o.topic == "a/b"
        desc = node.describe_parameter("rate_hz")
        assert "sample rate [Hz]" in desc.description
        assert desc.floating_point_range[0].from_value == 1.0 and desc.floating_point_range[0].to_value == 1000.0
        assert node.describe_parameter("window").integer_range[0].to_value == 99
        assert "sot, task2" in node.describe_parameter("mode").additional_constraints
        node.destroy_node()
    finally:
        rclpy.try_shutdown()
    rclpy.init(args=["--ros-args", "-p", "rate_hz:=5000.0"])
    try:
        node = rclpy.create_node("schema_test2")
        with pytest.raises(ParameterError, match="rate_hz"):
            declare(node, Demo)
        node.destroy_node()
    finally:
        rclpy.try_shutdown()

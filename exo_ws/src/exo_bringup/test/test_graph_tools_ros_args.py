"""Command-line building (ros_args, launch_plan) and executable lookup, without starting processes."""
import os
from pathlib import Path

import pytest
import yaml

from exo_bringup.graph_tools.errors import ExecutableNotFound
from exo_bringup.graph_tools.executables import find_executable, search_prefixes
from exo_bringup.graph_tools.launch_plan import build_plan
from exo_bringup.graph_tools.profile import InlineParams, NodeSpec, ParamsFile, Profile
from exo_bringup.graph_tools.ros_args import command_line, params_files, params_yaml_text


def make_prefix(root: Path, package: str, names: dict[str, bool]) -> Path:
    d = root / "lib" / package
    d.mkdir(parents=True)
    for name, executable in names.items():
        f = d / name
        f.write_text("#!/bin/sh\nexit 0\n")
        f.chmod(0o755 if executable else 0o644)
    return root


def test_command_line_order_params_overrides_remappings(tmp_path):
    spec = NodeSpec(
        package="pkg", executable="exe", name="talker", namespace="/demo",
        parameters=(ParamsFile(Path("/p/a.yaml")), InlineParams({"rate_hz": 20.0}), ParamsFile(Path("/p/b.yaml"))),
        remappings=(("imu/frame", "/x/imu"), ("out", "in")), arguments=("--flag",),
    )
    files = params_files(spec, tmp_path)
    argv = command_line(Path("/bin/exe"), spec, files)
    override = tmp_path / "demo__talker.overrides1.yaml"
    assert argv == [
        "/bin/exe", "--flag", "--ros-args", "-r", "__node:=talker", "-r", "__ns:=/demo",
        "--params-file", "/p/a.yaml", "--params-file", str(override), "--params-file", "/p/b.yaml",
        "-r", "imu/frame:=/x/imu", "-r", "out:=in",
    ]
    assert yaml.safe_load(override.read_text()) == {"/demo/talker": {"ros__parameters": {"rate_hz": 20.0}}}


def test_override_yaml_keeps_types_and_nesting():
    spec = NodeSpec(package="p", executable="e", name="n")
    values = {"i": 3, "f": 3.0, "s": "3", "b": False, "l": [1.5, 2.5], "ns": {"deep": "x"}}
    assert yaml.safe_load(params_yaml_text(spec, values)) == {"/n": {"ros__parameters": values}}
    loaded = yaml.safe_load(params_yaml_text(spec, values))["/n"]["ros__parameters"]
    assert type(loaded["f"]) is float and type(loaded["i"]) is int and type(loaded["s"]) is str


def test_find_executable_in_prefixes(tmp_path):
    a = make_prefix(tmp_path / "a", "pkg", {"tool": False})
    b = make_prefix(tmp_path / "b", "pkg", {"tool": True, "other": True})
    assert find_executable("pkg", "tool", [a, b]) == b / "lib" / "pkg" / "tool"  # a's is not executable
    with pytest.raises(ExecutableNotFound, match=r"executable 'nope' not found in package 'pkg' \(has: other, tool\)"):
        find_executable("pkg", "nope", [a, b])
    with pytest.raises(ExecutableNotFound, match=r"package 'ghost' not found in the install trees: .*a, .*b"):
        find_executable("ghost", "tool", [a, b])


def test_colcon_prefix_path_isolated_layout(tmp_path):
    make_prefix(tmp_path / "install" / "pkg", "pkg", {"tool": True})
    prefixes = search_prefixes({"AMENT_PREFIX_PATH": "", "COLCON_PREFIX_PATH": str(tmp_path / "install")})
    assert find_executable("pkg", "tool", prefixes) == tmp_path / "install" / "pkg" / "lib" / "pkg" / "tool"


def test_search_prefixes_order_and_dedup():
    env = {"AMENT_PREFIX_PATH": os.pathsep.join(["/x", "/y"]), "COLCON_PREFIX_PATH": os.pathsep.join(["/y", "/z"])}
    assert search_prefixes(env) == [Path("/x"), Path("/y"), Path("/z")]


def test_plan_fails_on_unknown_executable_before_writing_overrides(tmp_path):
    prefix = make_prefix(tmp_path / "pre", "pkg", {"good": True})
    nodes = (NodeSpec(package="pkg", executable="good", name="a", parameters=(InlineParams({"k": 1}),)),
             NodeSpec(package="pkg", executable="missing", name="b"))
    out = tmp_path / "overrides"
    out.mkdir()
    with pytest.raises(ExecutableNotFound, match="executable 'missing' not found in package 'pkg'"):
        build_plan(Profile(tmp_path / "p.yaml", nodes), [prefix], out, base_env={})
    assert list(out.iterdir()) == []


def test_plan_environment_and_shell_line(tmp_path):
    prefix = make_prefix(tmp_path / "pre", "pkg", {"good": True})
    profile = Profile(tmp_path / "p.yaml", (NodeSpec(package="pkg", executable="good", name="a", env={"B": "2"}),),
                      env={"A": "1", "B": "1"})
    (plan,) = build_plan(profile, [prefix], tmp_path, base_env={"PATH": "/bin", "A": "0"})
    assert plan.env["A"] == "1" and plan.env["B"] == "2" and plan.env["PATH"] == "/bin"
    assert plan.env["PYTHONUNBUFFERED"] == "1"
    assert plan.shell_line() == f"A=1 B=2 {prefix}/lib/pkg/good --ros-args -r __node:=a"

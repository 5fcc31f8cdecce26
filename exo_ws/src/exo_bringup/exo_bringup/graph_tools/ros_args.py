"""Building a node's command line: ``<exe> [arguments] --ros-args -r __node:=NAME ...``.

The ROS 2 command-line arguments (design article "ROS command line arguments"):
``-r __node:=NAME`` renames the node, ``-r __ns:=/NS`` sets its namespace,
``--params-file FILE`` loads a params YAML (later files override earlier ones),
``-r FROM:=TO`` remaps a topic/service name. Inline overrides of a profile are written to a
standard params YAML (``/ns/name: {ros__parameters: {...}}``) so their types are exact and their
order among the profile's files is kept.
"""
from __future__ import annotations

from pathlib import Path

import yaml

from .profile import InlineParams, NodeSpec, ParamsFile


def params_yaml_text(node: NodeSpec, values: dict) -> str:
    """A ROS 2 params YAML setting `values` (nested dicts = nested parameter names) for `node`."""
    return yaml.safe_dump({node.fully_qualified_name: {"ros__parameters": values}}, sort_keys=False)


def params_files(node: NodeSpec, override_dir: Path) -> list[Path]:
    """The params files of `node` in profile order; inline overrides are written to `override_dir`."""
    files: list[Path] = []
    for i, entry in enumerate(node.parameters):
        if isinstance(entry, ParamsFile):
            files.append(entry.path)
        elif isinstance(entry, InlineParams):
            stem = node.fully_qualified_name.strip("/").replace("/", "__")
            path = override_dir / f"{stem}.overrides{i}.yaml"
            path.write_text(params_yaml_text(node, entry.values))
            files.append(path)
    return files


def ros_arguments(node: NodeSpec, files: list[Path]) -> list[str]:
    """The ``--ros-args ...`` part of the command line of `node`."""
    args = ["--ros-args", "-r", f"__node:={node.name}"]
    if node.namespace:
        args += ["-r", f"__ns:={node.namespace}"]
    for f in files:
        args += ["--params-file", str(f)]
    for src, dst in node.remappings:
        args += ["-r", f"{src}:={dst}"]
    return args


def command_line(executable: Path, node: NodeSpec, files: list[Path]) -> list[str]:
    """The full argv: executable, the node's extra arguments, then its ``--ros-args``."""
    return [str(executable), *node.arguments, *ros_arguments(node, files)]

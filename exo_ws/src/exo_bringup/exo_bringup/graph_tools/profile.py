"""The launch profile: a YAML list of nodes, validated before anything is started.

The format mirrors the arguments of ROS 2's ``launch_ros.actions.Node(...)`` (``package``,
``executable``, ``name``, ``namespace``, ``parameters``, ``remappings``, ``respawn``,
``respawn_delay``, ``arguments``) plus ``env`` and ``required``; parameter files are standard
ROS 2 params YAML (``<node>: {ros__parameters: {...}}``)::

    env:                                   # optional, for every node
      RCUTILS_LOGGING_USE_STDOUT: "1"
    nodes:
      - package: exo_bringup               # required
        executable: fake_imu_publisher     # required: <prefix>/lib/<package>/<executable>
        name: fake_imu                     # required: the node name (-r __node:=fake_imu)
        namespace: /demo                   # optional (-r __ns:=/demo)
        parameters:                        # optional, applied in order (later wins)
          - params/demo_dataflow.yaml      #   a params file, relative to the profile
          - {rate_hz: 50.0}                #   inline overrides (written to a params file)
        remappings:                        # optional: a list of {from, to} (or a from: to map)
          - {from: imu/frame, to: /demo/imu/frame}
        env: {ROS_LOG_DIR: /tmp/log}       # optional, added to this node's environment
        arguments: []                      # optional, before --ros-args
        respawn: false                     # optional: restart when it exits on its own
        respawn_delay: 1.0                 # optional, s
        required: true                     # optional (default true): if it ends, stop all

Errors are :class:`ProfileError` / :class:`ParamsFileError` naming the file and the field
(``demo.yaml: nodes[1].parameters[0]: params file 'x.yaml' does not exist``).

Deployment: ``one_process: [sim_human, human_state, torque_estimator]`` (optional) runs those
nodes of the profile in one process (the ``compose`` executable of exo_bringup: one executor, the
messages between them handed over as objects, no serialization); the others stay processes of
their own. Composed nodes keep their profile names, parameter files and remappings; namespaces,
``arguments`` and ``respawn`` are not supported for them.

CPUs (optional): ``cpu_affinity: {one_process: [1], others: [0]}`` keeps each named process's
threads on those CPUs (Linux ``sched_setaffinity``, set in the child before it starts): a node
name, ``one_process`` (the composed process) or ``others`` (every process not named). On the
2-core test machine, the one process alone on one CPU and the rest (recorder, senders) on the
other used less CPU for the same work and had a lower sensor-to-torque p99 in every pair
measured at 60 Hz (docs/graph.md, "A CPU of its own"). A CPU the machine does not have is an
error naming it.

The project's profiles are installed in exo_bringup's share folder (`profiles_dir()`, found
through the ament index); `find_profile` takes a path or the name of one of them
(``exo launch overhead_ne``).
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Union

import yaml

from .errors import ParamsFileError, ProfileError

_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_NAMESPACE = re.compile(r"^(/[A-Za-z_][A-Za-z0-9_]*)*/?$")
_TOPIC = re.compile(r"^[~/A-Za-z_][A-Za-z0-9_/{}~]*$")

NODE_KEYS = {
    "package", "executable", "name", "namespace", "parameters", "remappings", "env",
    "arguments", "respawn", "respawn_delay", "required",
}
PROFILE_KEYS = {"nodes", "env", "one_process", "cpu_affinity"}

ParamValue = Union[bool, int, float, str, list, dict]


def profiles_dir() -> Path:
    """`share/exo_bringup/profiles` of the installed workspace (ament index)."""
    from ament_index_python.packages import PackageNotFoundError, get_package_share_directory

    try:
        return Path(get_package_share_directory("exo_bringup")) / "profiles"
    except PackageNotFoundError:
        raise ProfileError("package exo_bringup is not in the ament index: build the workspace "
                           "and `source tools/env.sh`") from None


def find_profile(value: str | Path) -> Path:
    """A profile path: `value` if it is a file, else the installed profile of that name
    (`overhead_ne` or `overhead_ne.yaml`). ProfileError naming the installed ones otherwise."""
    path = Path(value)
    if path.is_file():
        return path
    if len(path.parts) == 1:
        folder = profiles_dir()
        for cand in (folder / path.name, folder / f"{path.name}.yaml"):
            if cand.is_file():
                return cand
        known = ", ".join(sorted(p.stem for p in folder.glob("*.yaml")))
        raise ProfileError(f"profile '{value}': no such file, nor an installed profile ({known})")
    raise ProfileError(f"profile '{value}': no such file")


@dataclass(frozen=True)
class ParamsFile:
    """A ROS 2 params YAML file given in the profile (absolute path after loading)."""

    path: Path


@dataclass(frozen=True)
class InlineParams:
    """Inline parameter overrides of one profile entry (nested dicts = nested names)."""

    values: dict[str, Any]


@dataclass(frozen=True)
class NodeSpec:
    """One node of a profile, validated: what to start and how."""

    package: str
    executable: str
    name: str
    namespace: str = ""
    parameters: tuple[Union[ParamsFile, InlineParams], ...] = ()
    remappings: tuple[tuple[str, str], ...] = ()
    env: dict[str, str] = field(default_factory=dict)
    arguments: tuple[str, ...] = ()
    respawn: bool = False
    respawn_delay: float = 1.0
    required: bool = True

    @property
    def fully_qualified_name(self) -> str:
        """`/namespace/name` (the key a params file may use for this node)."""
        ns = self.namespace.rstrip("/")
        return f"{ns}/{self.name}" if ns else f"/{self.name}"


@dataclass(frozen=True)
class Profile:
    """A validated launch profile."""

    source: Path
    nodes: tuple[NodeSpec, ...]
    env: dict[str, str] = field(default_factory=dict)
    one_process: tuple[str, ...] = ()  # names of the nodes run together by `compose` (in this order)
    cpu_affinity: dict[str, tuple[int, ...]] = field(default_factory=dict)  # process -> CPUs (see above)

    def cpus_of(self, process: str) -> tuple[int, ...] | None:
        """The CPUs of a node's process (its name, or "one_process"), None = not restricted."""
        return self.cpu_affinity.get(process, self.cpu_affinity.get("others"))


def load_profile(path: str | Path) -> Profile:
    """Read and validate a profile YAML file (params files must exist and be ROS 2 params YAML).

    Raises :class:`ProfileError` (or :class:`ParamsFileError`) naming the file and field.
    """
    path = Path(path)
    if not path.is_file():
        raise ProfileError(f"profile '{path}' does not exist")
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise ProfileError(f"{path}: not valid YAML: {exc}") from exc
    return parse_profile(data, source=path.resolve())


def parse_profile(data: Any, source: Path) -> Profile:
    """Validate the parsed YAML `data` of a profile; relative paths are relative to `source`'s folder."""
    where = str(source)
    if not isinstance(data, dict):
        raise ProfileError(f"{where}: a profile is a mapping with a 'nodes' list")
    _no_unknown_keys(data, PROFILE_KEYS, where, "")
    env = _parse_env(data.get("env", {}), where, "env")
    nodes_data = data.get("nodes")
    if not isinstance(nodes_data, list) or not nodes_data:
        raise ProfileError(f"{where}: 'nodes' must be a non-empty list")
    nodes = tuple(
        _parse_node(item, source.parent, where, f"nodes[{i}]") for i, item in enumerate(nodes_data)
    )
    seen: dict[str, str] = {}
    for i, node in enumerate(nodes):
        fq = node.fully_qualified_name
        if fq in seen:
            raise ProfileError(f"{where}: nodes[{i}].name: node '{fq}' is also {seen[fq]}")
        seen[fq] = f"nodes[{i}]"
    one = data.get("one_process", []) or []
    if not isinstance(one, list) or not all(isinstance(n, str) for n in one):
        raise ProfileError(f"{where}: one_process: a list of node names of the profile")
    names = {n.name: n for n in nodes}
    for k, name in enumerate(one):
        if name not in names:
            raise ProfileError(f"{where}: one_process[{k}]: '{name}' is not a node of the profile "
                               f"({', '.join(names)})")
        if names[name].namespace or names[name].arguments or names[name].respawn:
            raise ProfileError(f"{where}: one_process[{k}]: '{name}' has a namespace, arguments or respawn: "
                               "not supported in one process")
    if len(set(one)) != len(one):
        raise ProfileError(f"{where}: one_process: a node is listed twice")
    cpus = _parse_cpu_affinity(data.get("cpu_affinity", {}), set(names) - set(one), bool(one), where)
    return Profile(source=source, nodes=nodes, env=env, one_process=tuple(one), cpu_affinity=cpus)


def _parse_cpu_affinity(data: Any, processes: set, composed: bool, where: str) -> dict:
    """``cpu_affinity``: {process: [cpu, ...]} with processes the profile runs and CPUs this
    machine has."""
    if not isinstance(data, dict):
        raise ProfileError(f"{where}: cpu_affinity: a mapping of process name -> list of CPU numbers")
    import os

    have = sorted(os.sched_getaffinity(0))
    known = processes | {"others"} | ({"one_process"} if composed else set())
    out = {}
    for name, cpus in data.items():
        at = f"cpu_affinity.{name}"
        if name not in known:
            raise ProfileError(f"{where}: {at}: not a process of the profile ({', '.join(sorted(known))})")
        if not isinstance(cpus, list) or not cpus or not all(isinstance(c, int) and not isinstance(c, bool)
                                                              for c in cpus):
            raise ProfileError(f"{where}: {at}: a non-empty list of CPU numbers, got {cpus!r}")
        missing = [c for c in cpus if c not in have]
        if missing:
            raise ProfileError(f"{where}: {at}: CPU {', '.join(map(str, missing))} not available here "
                               f"(this machine: {', '.join(map(str, have))})")
        out[str(name)] = tuple(sorted(set(cpus)))
    return out


def _parse_node(item: Any, base: Path, where: str, at: str) -> NodeSpec:
    if not isinstance(item, dict):
        raise ProfileError(f"{where}: {at}: a node entry is a mapping (package, executable, name, ...)")
    _no_unknown_keys(item, NODE_KEYS, where, at)
    for key in ("package", "executable", "name"):
        if key not in item:
            raise ProfileError(f"{where}: {at}: missing required key '{key}'")
    package = _string(item["package"], where, f"{at}.package")
    executable = _string(item["executable"], where, f"{at}.executable")
    if "/" in executable:
        raise ProfileError(f"{where}: {at}.executable: '{executable}' must be a bare name, not a path")
    name = _string(item["name"], where, f"{at}.name")
    if not _NAME.match(name):
        raise ProfileError(f"{where}: {at}.name: '{name}' is not a valid ROS node name")
    namespace = item.get("namespace", "") or ""
    namespace = _string(namespace, where, f"{at}.namespace") if namespace else ""
    if namespace:
        if not namespace.startswith("/"):
            namespace = "/" + namespace
        if not _NAMESPACE.match(namespace):
            raise ProfileError(f"{where}: {at}.namespace: '{namespace}' is not a valid ROS namespace")
    spec = NodeSpec(
        package=package,
        executable=executable,
        name=name,
        namespace=namespace,
        remappings=_parse_remappings(item.get("remappings", []), where, f"{at}.remappings"),
        env=_parse_env(item.get("env", {}), where, f"{at}.env"),
        arguments=tuple(
            _string(a, where, f"{at}.arguments[{j}]", allow_number=True)
            for j, a in enumerate(_list(item.get("arguments", []), where, f"{at}.arguments"))
        ),
        respawn=_bool(item.get("respawn", False), where, f"{at}.respawn"),
        respawn_delay=_nonnegative(item.get("respawn_delay", 1.0), where, f"{at}.respawn_delay"),
        required=_bool(item.get("required", True), where, f"{at}.required"),
    )
    if spec.respawn and spec.required:
        raise ProfileError(
            f"{where}: {at}: 'respawn: true' needs 'required: false' (a respawned node never ends the launch)"
        )
    params = []
    for j, p in enumerate(_list(item.get("parameters", []), where, f"{at}.parameters")):
        pat = f"{at}.parameters[{j}]"
        if isinstance(p, str):
            ppath = (base / p).resolve() if not Path(p).is_absolute() else Path(p)
            check_params_file(ppath, spec, f"{where}: {pat}")
            params.append(ParamsFile(ppath))
        elif isinstance(p, dict):
            if not p:
                raise ProfileError(f"{where}: {pat}: empty inline parameters")
            _check_param_values(p, where, pat)
            params.append(InlineParams(dict(p)))
        else:
            raise ProfileError(
                f"{where}: {pat}: a parameters entry is a params-file path or a mapping of overrides"
            )
    return replace(spec, parameters=tuple(params))


def check_params_file(path: Path, node: NodeSpec, where: str) -> None:
    """Check `path` is a ROS 2 params YAML with a section for `node` (its name, fq name or a wildcard).

    Raises :class:`ParamsFileError` naming the file.
    """
    if not path.is_file():
        raise ParamsFileError(f"{where}: params file '{path}' does not exist")
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise ParamsFileError(f"{where}: params file '{path}' is not valid YAML: {exc}") from exc
    if not isinstance(data, dict) or not data:
        raise ParamsFileError(f"{where}: params file '{path}' must map node names to 'ros__parameters'")
    for key, section in data.items():
        if not isinstance(section, dict) or not isinstance(section.get("ros__parameters"), dict):
            raise ParamsFileError(
                f"{where}: params file '{path}': section '{key}' has no 'ros__parameters' mapping"
            )
    if not any(_key_matches(str(k), node) for k in data):
        raise ParamsFileError(
            f"{where}: params file '{path}' has no section for node '{node.fully_qualified_name}'"
            f" (sections: {', '.join(map(str, data))}; use '{node.name}:' or '/**:')"
        )


def _key_matches(key: str, node: NodeSpec) -> bool:
    if "*" in key:
        return True  # wildcard sections (/**, /demo/*, ...) are resolved by rcl itself
    key = key.strip("/")
    return key in (node.name, node.fully_qualified_name.strip("/"))


def _check_param_values(values: dict, where: str, at: str) -> None:
    for key, value in values.items():
        if not isinstance(key, str) or not key:
            raise ProfileError(f"{where}: {at}: parameter name {key!r} must be a non-empty string")
        kat = f"{at}.{key}"
        if isinstance(value, dict):
            if not value:
                raise ProfileError(f"{where}: {kat}: empty mapping (no parameter)")
            _check_param_values(value, where, kat)
        elif isinstance(value, list):
            if not value:
                raise ProfileError(f"{where}: {kat}: an empty list has no ROS parameter type")
            kinds = {_scalar_kind(v, where, kat) for v in value}
            if len(kinds) > 1 and kinds != {"int", "float"}:
                raise ProfileError(f"{where}: {kat}: a ROS array parameter needs one element type, got {sorted(kinds)}")
        elif value is None:
            raise ProfileError(f"{where}: {kat}: no value (null)")
        else:
            _scalar_kind(value, where, kat)


def _scalar_kind(value: Any, where: str, at: str) -> str:
    if isinstance(value, bool):
        return "bool"
    if isinstance(value, int):
        return "int"
    if isinstance(value, float):
        return "float"
    if isinstance(value, str):
        return "str"
    raise ProfileError(f"{where}: {at}: {value!r} is not a ROS parameter value (bool, int, float, string)")


def _parse_remappings(value: Any, where: str, at: str) -> tuple[tuple[str, str], ...]:
    pairs: list[tuple[Any, Any]] = []
    if isinstance(value, dict):
        pairs = list(value.items())
    elif isinstance(value, list):
        for j, entry in enumerate(value):
            if not isinstance(entry, dict) or set(entry) != {"from", "to"}:
                raise ProfileError(f"{where}: {at}[{j}]: a remapping is {{from: NAME, to: NAME}}")
            pairs.append((entry["from"], entry["to"]))
    else:
        raise ProfileError(f"{where}: {at}: a list of {{from, to}} or a mapping from: to")
    out = []
    for j, (src, dst) in enumerate(pairs):
        src = _string(src, where, f"{at}[{j}].from")
        dst = _string(dst, where, f"{at}[{j}].to")
        for name, role in ((src, "from"), (dst, "to")):
            if not _TOPIC.match(name):
                raise ProfileError(f"{where}: {at}[{j}].{role}: '{name}' is not a valid ROS name")
        out.append((src, dst))
    return tuple(out)


def _parse_env(value: Any, where: str, at: str) -> dict[str, str]:
    if not isinstance(value, dict):
        raise ProfileError(f"{where}: {at}: a mapping NAME: value")
    out = {}
    for k, v in value.items():
        if not isinstance(k, str) or not re.match(r"^[A-Za-z_][A-Za-z0-9_]*$", k):
            raise ProfileError(f"{where}: {at}: {k!r} is not an environment variable name")
        if isinstance(v, (dict, list)) or v is None:
            raise ProfileError(f"{where}: {at}.{k}: the value must be a string or a number")
        out[k] = str(v).lower() if isinstance(v, bool) else str(v)
    return out


def _no_unknown_keys(data: dict, allowed: set[str], where: str, at: str) -> None:
    unknown = sorted(set(map(str, data)) - allowed)
    if unknown:
        prefix = f"{at}." if at else ""
        raise ProfileError(
            f"{where}: {prefix}{unknown[0]}: unknown key (allowed: {', '.join(sorted(allowed))})"
        )


def _string(value: Any, where: str, at: str, allow_number: bool = False) -> str:
    if allow_number and isinstance(value, (int, float)) and not isinstance(value, bool):
        return str(value)
    if not isinstance(value, str) or not value:
        raise ProfileError(f"{where}: {at}: expected a non-empty string, got {value!r}")
    return value


def _list(value: Any, where: str, at: str) -> list:
    if not isinstance(value, list):
        raise ProfileError(f"{where}: {at}: expected a list, got {value!r}")
    return value


def _bool(value: Any, where: str, at: str) -> bool:
    if not isinstance(value, bool):
        raise ProfileError(f"{where}: {at}: expected true or false, got {value!r}")
    return value


def _nonnegative(value: Any, where: str, at: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or value < 0:
        raise ProfileError(f"{where}: {at}: expected a number >= 0, got {value!r}")
    return float(value)

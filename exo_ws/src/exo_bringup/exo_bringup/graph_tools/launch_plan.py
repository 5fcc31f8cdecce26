"""From a validated profile to the exact processes to start (nothing is started here).

Every executable is resolved and every override file written before the first process starts,
so a profile naming an unknown executable fails at once, naming it.
"""
from __future__ import annotations

import os
import shlex
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from .executables import find_executable
from .profile import NodeSpec, Profile
from .ros_args import command_line, params_files

#: defaults added to every node's environment (line-wise, uncoloured output through the pipe)
OUTPUT_ENV = {"PYTHONUNBUFFERED": "1", "RCUTILS_COLORIZED_OUTPUT": "0"}


@dataclass(frozen=True)
class ProcessPlan:
    """One process to start: its label, argv, full environment and lifecycle flags."""

    name: str
    argv: tuple[str, ...]
    env: Mapping[str, str]
    extra_env: Mapping[str, str]
    required: bool = True
    respawn: bool = False
    respawn_delay: float = 1.0
    cpus: tuple[int, ...] | None = None  # CPU affinity of the process (profile cpu_affinity), None = any

    def shell_line(self) -> str:
        """The command as one shell line, with the profile's env additions in front."""
        env = " ".join(f"{k}={shlex.quote(v)}" for k, v in self.extra_env.items())
        cmd = shlex.join(self.argv)
        return f"{env} {cmd}" if env else cmd


def build_plan(
    profile: Profile,
    prefixes: list[Path],
    override_dir: Path,
    base_env: Mapping[str, str] | None = None,
) -> list[ProcessPlan]:
    """Resolve each node's executable (raises ExecutableNotFound) and build its process plan."""
    base = dict(os.environ if base_env is None else base_env)
    executables = [find_executable(n.package, n.executable, prefixes) for n in profile.nodes]
    plans = []
    composed = [n for n in profile.nodes if n.name in profile.one_process]
    for node, exe in zip(profile.nodes, executables):
        if node in composed:
            if node is composed[0]:
                plans.append(_composed_plan(composed, profile, override_dir, base, prefixes))
            continue
        plans.append(_plan(node, exe, profile, override_dir, base))
    return plans


def _composed_plan(nodes: list[NodeSpec], profile: Profile, override_dir: Path, base: dict,
                   prefixes: list[Path]) -> ProcessPlan:
    """One `compose` process for the profile's `one_process` nodes (in the list's order)."""
    from exo_bringup.nodes.compose import component

    from .errors import ProfileError

    order = {name: k for k, name in enumerate(profile.one_process)}
    nodes = sorted(nodes, key=lambda n: order[n.name])
    exe = find_executable("exo_bringup", "compose", prefixes)
    argv = [str(exe)]
    ros = ["--ros-args"]
    extra = dict(profile.env)
    for node in nodes:
        try:
            comp = component(node.package, node.executable)
        except ValueError as exc:
            raise ProfileError(f"{profile.source}: one_process: {exc}") from None
        argv.append(f"{node.package}/{node.executable}")
        if node.name != comp.default_name:
            ros += ["-r", f"{comp.default_name}:__node:={node.name}"]
        for f in params_files(node, override_dir):
            ros += ["--params-file", str(f)]
        for src, dst in node.remappings:
            ros += ["-r", f"{comp.default_name}:{src}:={dst}"]
        extra.update(node.env)
    env = {**OUTPUT_ENV, **base, **extra}
    return ProcessPlan(name="+".join(n.name for n in nodes), argv=tuple(argv + ros), env=env, extra_env=extra,
                       required=any(n.required for n in nodes), cpus=profile.cpus_of("one_process"))


def _plan(node: NodeSpec, exe: Path, profile: Profile, override_dir: Path, base: dict) -> ProcessPlan:
    extra = {**profile.env, **node.env}
    env = {**OUTPUT_ENV, **base, **extra}
    argv = command_line(exe, node, params_files(node, override_dir))
    return ProcessPlan(
        name=node.name if not node.namespace else node.fully_qualified_name.lstrip("/"),
        argv=tuple(argv),
        env=env,
        extra_env=extra,
        required=node.required,
        respawn=node.respawn,
        respawn_delay=node.respawn_delay,
        cpus=profile.cpus_of(node.name),
    )

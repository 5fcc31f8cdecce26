"""`exo launch PROFILE.yaml`: start the nodes of a profile as processes (ROS 2 `ros2 launch` stand-in).

Usage::

    exo launch PROFILE.yaml [--timeout S] [--duration S] [--dry-run]

The profile format is documented in :mod:`exo_bringup.graph_tools.profile` and
``profiles/README.md``. Everything is validated first (profile keys, params files, every
executable resolved in ``AMENT_PREFIX_PATH`` / ``COLCON_PREFIX_PATH``): a bad profile fails
before any process starts, exit code 2, the message naming the field/file/executable.
Then each node runs as ``<exe> --ros-args -r __node:=NAME [-r __ns:=NS] --params-file F ...
-r FROM:=TO`` in its own process group, its lines prefixed ``[NAME]``. SIGINT/SIGTERM are
forwarded; nodes still running ``--timeout`` s (default 5) later are killed.
Exit code 0 on a clean stop; 1 if a node died unexpectedly (the message names it).
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

from .errors import GraphToolError
from .executables import search_prefixes
from .launch_plan import ProcessPlan, build_plan
from .profile import find_profile, load_profile
from .supervisor import LaunchResult, LineCallback, Supervisor


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="exo launch", description="start the nodes of a profile YAML")
    p.add_argument("profile", help="profile YAML, or the name of an installed profile (overhead_ne)")
    p.add_argument("--timeout", type=float, default=5.0, metavar="S",
                   help="s to wait for the nodes to stop after SIGINT/SIGTERM before SIGKILL (default 5)")
    p.add_argument("--duration", type=float, default=None, metavar="S",
                   help="stop everything (as with SIGINT) after S s")
    p.add_argument("--dry-run", action="store_true", help="validate and print the command lines only")
    return p


def prepare(profile_path: Path, override_dir: Path) -> list[ProcessPlan]:
    """Validate the profile and resolve it into process plans (raises a GraphToolError)."""
    profile = load_profile(find_profile(profile_path))
    return build_plan(profile, search_prefixes(), override_dir)


def launch(
    profile_path: Path,
    stop_timeout: float = 5.0,
    duration: float | None = None,
    on_line: LineCallback | None = None,
    handle_signals: bool = True,
) -> LaunchResult:
    """Validate, then run the profile until a signal, `duration` s or a node failure.

    Raises a :class:`GraphToolError` (before any process starts) on bad input.
    """
    with tempfile.TemporaryDirectory(prefix="exo-launch-") as tmp:
        plans = prepare(profile_path, Path(tmp))
        supervisor = Supervisor(plans, stop_timeout=stop_timeout, on_line=on_line)
        if handle_signals:
            supervisor.install_signal_handlers()
        return supervisor.run(duration=duration)


def main(argv: list[str]) -> int:
    args = _parser().parse_args(argv)
    if args.timeout <= 0:
        print("exo launch: error: --timeout must be > 0", file=sys.stderr)
        return 2
    try:
        if args.dry_run:
            with tempfile.TemporaryDirectory(prefix="exo-launch-") as tmp:
                for plan in prepare(args.profile, Path(tmp)):
                    print(f"[{plan.name}] {plan.shell_line()}")
                    for override in sorted(Path(tmp).glob("*.yaml")):
                        if str(override) in plan.argv:  # inline overrides: show what the file holds
                            text = override.read_text().rstrip().replace("\n", "\n#   ")
                            print(f"#   {override.name} (temporary):\n#   {text}")
            return 0
        result = launch(args.profile, stop_timeout=args.timeout, duration=args.duration)
    except GraphToolError as exc:
        print(f"exo launch: error: {exc}", file=sys.stderr)
        return 2
    return result.exit_code

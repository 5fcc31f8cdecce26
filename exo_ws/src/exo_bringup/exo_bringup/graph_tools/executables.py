"""Finding a node's executable in the install trees, as `ros2 run` does.

An ament_python / ament_cmake package installs its executables in
``<prefix>/lib/<package>/<executable>``. The prefixes searched, in order: every entry of
``AMENT_PREFIX_PATH`` (package prefixes, e.g. ``install/exo_bringup``), then every entry
of ``COLCON_PREFIX_PATH`` both as a merged prefix and as an isolated install
(``<entry>/<package>/lib/<package>``).
"""
from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path

from .errors import ExecutableNotFound


def search_prefixes(env: Mapping[str, str] | None = None) -> list[Path]:
    """The package prefixes named by AMENT_PREFIX_PATH, then COLCON_PREFIX_PATH (in that order)."""
    env = os.environ if env is None else env
    out: list[Path] = []
    for var in ("AMENT_PREFIX_PATH", "COLCON_PREFIX_PATH"):
        for entry in env.get(var, "").split(os.pathsep):
            if entry and Path(entry) not in out:
                out.append(Path(entry))
    return out


def _candidate_dirs(package: str, prefixes: list[Path]) -> list[Path]:
    dirs: list[Path] = []
    for prefix in prefixes:
        for d in (prefix / "lib" / package, prefix / package / "lib" / package):
            if d not in dirs:
                dirs.append(d)
    return dirs


def find_executable(package: str, executable: str, prefixes: list[Path]) -> Path:
    """Path of `<prefix>/lib/<package>/<executable>` (first match, must be an executable file).

    Raises :class:`ExecutableNotFound` saying whether the package or only the executable is
    missing, and listing the package's executables when it exists.
    """
    found_dirs = [d for d in _candidate_dirs(package, prefixes) if d.is_dir()]
    for d in found_dirs:
        exe = d / executable
        if exe.is_file() and os.access(exe, os.X_OK):
            return exe
    if not found_dirs:
        searched = ", ".join(str(p) for p in prefixes) or "(AMENT_PREFIX_PATH and COLCON_PREFIX_PATH are empty)"
        raise ExecutableNotFound(f"package '{package}' not found in the install trees: {searched}")
    available = sorted(
        {f.name for d in found_dirs for f in d.iterdir() if f.is_file() and os.access(f, os.X_OK)}
    )
    raise ExecutableNotFound(
        f"executable '{executable}' not found in package '{package}'"
        f" (has: {', '.join(available) or 'no executables'})"
    )

"""Where the IIT reference human models are, and how a `urdf` setting is resolved.

The eight reference URDFs (`humanSubject01_48dof.urdf` ... `08`) live in the project's shared
folder, `shared/reference/human-gazebo/`, which sits beside the repository clone (CI lays it there)
and is not part of the repository. Its location is, in this order: the `EXO_SHARED` environment
variable; the first `shared/` folder holding `reference/human-gazebo` found beside this file or
beside one of its parent folders (so `<clone>/../shared` is found wherever the clone is).

A `urdf` setting (node parameter, case file, command-line option) may be a path (absolute, or
relative to the current folder), a reference file name (`humanSubject01_48dof.urdf`) or a short
subject name (`humanSubject01`): `resolve_urdf` turns all three into an existing path, or raises
`ModelError` naming the value and the folders searched.
"""
from __future__ import annotations

import os
from functools import lru_cache
from pathlib import Path

from exo_estimation.errors import ModelError

REFERENCE_SUBDIR = Path("reference") / "human-gazebo"


@lru_cache(maxsize=1)
def shared_dir() -> Path | None:
    """The shared folder (holding reference/human-gazebo), or None if it cannot be found."""
    env = os.environ.get("EXO_SHARED")
    if env:
        return Path(env)
    for parent in Path(__file__).resolve().parents:
        candidate = parent / "shared"
        if (candidate / REFERENCE_SUBDIR).is_dir():
            return candidate
    return None


def reference_dir() -> Path:
    """The folder of the eight IIT reference URDFs; ModelError if it is missing."""
    shared = shared_dir()
    if shared is None or not (shared / REFERENCE_SUBDIR).is_dir():
        raise ModelError("reference models not found: set EXO_SHARED to the folder holding "
                         "reference/human-gazebo (normally the shared/ folder beside the clone)")
    return shared / REFERENCE_SUBDIR


def reference_urdf(subject: int = 1) -> Path:
    """Path of reference subject `subject` (1..8): `humanSubjectNN_48dof.urdf`."""
    if not 1 <= int(subject) <= 8:
        raise ModelError(f"reference subject must be 1..8, got {subject}")
    return reference_dir() / f"humanSubject{int(subject):02d}_48dof.urdf"


def reference_urdfs() -> list[Path]:
    return [reference_urdf(i) for i in range(1, 9)]


def resolve_urdf(value: str | os.PathLike) -> Path:
    """An existing URDF path from a path, a reference file name or a subject name."""
    text = os.path.expanduser(os.path.expandvars(os.fspath(value)))
    if not text:
        raise ModelError("urdf: empty value")
    path = Path(text)
    if path.is_file():
        return path
    searched = []
    if len(path.parts) == 1:  # a bare name: look it up among the reference models
        try:
            ref = reference_dir()
        except ModelError:
            ref = None
        if ref is not None:
            names = [text] if text.endswith(".urdf") else [f"{text}_48dof.urdf", f"{text}.urdf"]
            for name in names:
                if (ref / name).is_file():
                    return ref / name
            searched.append(str(ref))
    where = f" (also searched {', '.join(searched)})" if searched else ""
    raise ModelError(f"urdf: file '{value}' not found{where}")

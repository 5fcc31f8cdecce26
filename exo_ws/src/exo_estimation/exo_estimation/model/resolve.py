"""How a `urdf` setting (node parameter, case file, command-line option) becomes a URDF file.

Accepted values, tried in this order:

1. a path to an existing file (absolute, or relative to the current folder; `~` and `$VARS`
   expanded);
2. a `package://<package>/<path>` URI: `<path>` in the package's share folder, found through
   the ament index (`AMENT_PREFIX_PATH`, set by `source tools/env.sh`), as ROS tools resolve it;
3. a bare name (`exoSubject01`, `exoSubject01.urdf`): one of the project's own subjects,
   shipped in `exo_description/urdf/` (`project_subjects()`);
4. a bare name of a third-party model (`humanSubject01`, `humanSubject01_48dof.urdf`): looked up
   in the models folder, which is the `models_dir` argument (the nodes' `models_dir` parameter)
   when given, else `$EXO_HUMAN_MODELS`, else the IIT models of the optional data
   (`exo_estimation.optional_data`).

Anything else raises `ModelError` naming the value, what was searched and what to set.
"""
from __future__ import annotations

import os
from pathlib import Path

from exo_estimation import optional_data
from exo_estimation.errors import ModelError

DESCRIPTION_PACKAGE = "exo_description"
#: The project's default subject (the demo, the profiles, fake_mvn_sender and most tests): the
#: generated model with the height and mass of IIT's humanSubject01 (1.68 m, 62.2 kg).
DEFAULT_SUBJECT = "exoSubject01"


def package_share(package: str) -> Path:
    """The share folder of an installed ROS package (ament index); ModelError if absent."""
    try:
        from ament_index_python.packages import PackageNotFoundError, get_package_share_directory
    except ImportError as exc:  # pragma: no cover - ament_index_python comes with rclpy
        raise ModelError(f"cannot look up package '{package}': ament_index_python is missing ({exc})") from None
    try:
        return Path(get_package_share_directory(package))
    except (PackageNotFoundError, KeyError, ValueError, LookupError):
        raise ModelError(f"package '{package}' is not in the ament index (AMENT_PREFIX_PATH="
                         f"{os.environ.get('AMENT_PREFIX_PATH', '')!r}): build the workspace and "
                         f"`source tools/env.sh`") from None


def description_dir() -> Path:
    """`share/exo_description/urdf`: the project's subjects."""
    return package_share(DESCRIPTION_PACKAGE) / "urdf"


def project_subjects() -> list[str]:
    """Names of the project's own subjects (`exoSubject01` ... `exoSubject08`, `exoSubjectMean`)."""
    return sorted(p.stem for p in description_dir().glob("*.urdf"))


def project_urdf(name: str = DEFAULT_SUBJECT) -> Path:
    """Path of one of the project's subjects; ModelError naming the known ones otherwise."""
    stem = name[:-5] if name.endswith(".urdf") else name
    path = description_dir() / f"{stem}.urdf"
    if not path.is_file():
        raise ModelError(f"urdf: '{name}' is not one of the project's subjects ({', '.join(project_subjects())})")
    return path


def package_file(value: str, what: str = "urdf") -> Path:
    """The file of a `package://<package>/<path>` URI (ament index); other values unchanged
    (as a Path). ModelError naming `what` when the package or the file is missing."""
    if not value.startswith("package://"):
        return Path(value)
    rest = value[len("package://"):]
    package, _, rel = rest.partition("/")
    if not package or not rel:
        raise ModelError(f"{what}: '{value}' is not of the form package://<package>/<path>")
    path = package_share(package) / rel
    if not path.is_file():
        raise ModelError(f"{what}: '{value}': no file {path}")
    return path


def models_folder(models_dir: str | os.PathLike | None = None) -> Path | None:
    """The folder third-party model names resolve in (see the module docstring), or None."""
    if models_dir:
        return Path(os.path.expanduser(os.fspath(models_dir)))
    return optional_data.human_models_dir()


def resolve_urdf(value: str | os.PathLike, models_dir: str | os.PathLike | None = None) -> Path:
    """An existing URDF path from a path, a `package://` URI or a subject name."""
    text = os.path.expanduser(os.path.expandvars(os.fspath(value)))
    if not text:
        raise ModelError("urdf: empty value")
    if text.startswith("package://"):
        return package_file(text)
    path = Path(text)
    if path.is_file():
        return path
    if len(path.parts) != 1:
        raise ModelError(f"urdf: file '{value}' not found")
    stem = text[:-5] if text.endswith(".urdf") else text
    try:
        own = description_dir()
    except ModelError:
        own = None
    if own is not None and (own / f"{stem}.urdf").is_file():
        return own / f"{stem}.urdf"
    folder = models_folder(models_dir)
    if folder is not None:
        for name in (f"{stem}.urdf", f"{stem}_48dof.urdf"):
            if (folder / name).is_file():
                return folder / name
    known = ", ".join(project_subjects()) if own is not None else "exo_description is not installed"
    where = (f"not in the models folder {folder}" if folder is not None else
             f"and no models folder is set: set the node's `models_dir` parameter or "
             f"{optional_data.HUMAN_MODELS_ENV} to the folder holding it (or {optional_data.DATA_DIR_ENV} "
             f"to the optional-data folder with reference/human-gazebo)")
    raise ModelError(f"urdf: '{value}' is not a file, not one of the project's subjects ({known}), {where}")

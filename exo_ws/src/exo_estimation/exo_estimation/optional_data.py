"""Where the optional third-party data is: one variable, `EXO_DATA_DIR`.

The product runs without any of it. When present, it adds conformance data that other software
wrote, which the tests use read-only and in place:

- `reference/human-gazebo/`: IIT's eight 48-DoF human URDFs (`humanSubject01_48dof.urdf` ...);
- `realdata/`: real Xsens MVN exports and rosbag2 bags written by `ros2 bag`, rosbags and the
  MCAP reference writer.

`data_dir()` is `$EXO_DATA_DIR` when set (an empty or missing folder then means "no optional
data": that is how CI hides it), else the first folder named `shared` beside the repository
clone (found by walking up from this file; a clone at `<dir>/main` finds `<dir>/shared`).
`human_models_dir()` is the folder where `humanSubjectNN` names resolve: `$EXO_HUMAN_MODELS`
when set, else `data_dir()/reference/human-gazebo`. Nodes take the same folder as their
`models_dir` parameter (see `exo_estimation.model.resolve`).

This module is the only place of the project that names the `shared` folder.
"""
from __future__ import annotations

import os
from pathlib import Path

DATA_DIR_ENV = "EXO_DATA_DIR"
HUMAN_MODELS_ENV = "EXO_HUMAN_MODELS"
_DEFAULT_NAME = "shared"  # the folder beside the clone that CI and the lab machines lay out
HUMAN_GAZEBO = Path("reference") / "human-gazebo"
REALDATA = Path("realdata")


def data_dir() -> Path | None:
    """The optional-data folder, or None when there is none."""
    env = os.environ.get(DATA_DIR_ENV)
    if env is not None:
        path = Path(os.path.expanduser(env))
        return path if env and path.is_dir() else None
    for parent in Path(__file__).resolve().parents:
        candidate = parent / _DEFAULT_NAME
        if (candidate / HUMAN_GAZEBO).is_dir() or (candidate / REALDATA).is_dir():
            return candidate
    return None


def human_models_dir() -> Path | None:
    """The folder of third-party human URDFs (`humanSubjectNN_48dof.urdf`), or None."""
    env = os.environ.get(HUMAN_MODELS_ENV)
    if env:
        path = Path(os.path.expanduser(env))
        return path if path.is_dir() else None
    base = data_dir()
    if base is None or not (base / HUMAN_GAZEBO).is_dir():
        return None
    return base / HUMAN_GAZEBO


def realdata_dir() -> Path | None:
    """The folder of real files written by other software (`xsens/`, `bags/`), or None."""
    base = data_dir()
    if base is None or not (base / REALDATA).is_dir():
        return None
    return base / REALDATA


def absent_reason(what: str) -> str:
    """One line naming what is missing and the variable to set (for skips and errors)."""
    return (f"{what} not found: set {DATA_DIR_ENV} to the optional-data folder "
            f"(default: the '{_DEFAULT_NAME}' folder beside the clone)")

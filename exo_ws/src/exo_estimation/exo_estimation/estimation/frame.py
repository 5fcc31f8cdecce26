"""One frame of estimator input (seed 003 eq. 11-12) and its validation.

Units and frames (docs/conventions.md): base pose in the world, quaternion [x, y, z, w]; base
twist [v; omega] and its derivative in base coordinates (Pinocchio LOCAL); joint arrays in the
order of `joint_names` (model order when None); `imu_acc` proper accelerations (m/s^2) in each
sensor frame, `imu_links` naming the link (or IMU name) of each row; `contact_wrenches` (c,6)
[N; N m] about the link origin in link axes (`contact_wrench_frame="link"`) or world axes
(`"mixed"`); `exo_forces` (e,3) pure forces in N at `exo_points` (e,3, link frame, m), in link or
world axes (`exo_force_frame`); alternatively `exo_wrenches` (e,6) about the link origins (as
exo_msgs/PaexoForces.wrenches), which then replace `exo_forces`/`exo_points`. Every bad value raises MeasurementError naming the field.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from exo_estimation.errors import MeasurementError


@dataclass
class EstimatorFrame:
    base_pos: np.ndarray
    base_quat_xyzw: np.ndarray
    base_twist: np.ndarray
    s: np.ndarray
    ds: np.ndarray
    dds: np.ndarray
    base_acc: np.ndarray | None = None
    joint_names: Sequence[str] | None = None
    imu_links: Sequence[str] = ()
    imu_acc: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    contact_links: Sequence[str] = ()
    contact_wrenches: np.ndarray = field(default_factory=lambda: np.zeros((0, 6)))
    contact_wrench_frame: str = "link"
    exo_links: Sequence[str] = ()
    exo_points: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    exo_forces: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    exo_force_frame: str = "link"
    exo_wrenches: np.ndarray | None = None
    foot_contacts: Sequence[str] | None = None  # feet touching the ground (a recording's flags); None: detect
    t: float = 0.0


def checked(field_name: str, value, shape: tuple) -> np.ndarray:
    """`value` as a float array of `shape` (-1 = any), finite; else MeasurementError(field_name)."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise MeasurementError(field_name, f"not numeric: {exc}") from None
    if arr.ndim != len(shape) or any(s != -1 and s != a for s, a in zip(shape, arr.shape)):
        raise MeasurementError(field_name, f"expected shape {tuple('*' if s == -1 else s for s in shape)}, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        bad = np.argwhere(~np.isfinite(arr))[0]
        raise MeasurementError(field_name, f"non-finite value at index {tuple(int(i) for i in bad)}")
    return arr


def validate(frame: EstimatorFrame, n_joints: int) -> dict:
    """Checked arrays of `frame` (a dict of numpy arrays); raises MeasurementError naming the field."""
    fast = _fast_validate(frame, n_joints)
    if fast is not None:
        return fast
    return _validate(frame, n_joints)


_FIELDS = ("base_pos", "base_quat_xyzw", "base_twist", "s", "ds", "dds", "imu_acc", "contact_wrenches")


def _fast_validate(frame: EstimatorFrame, n_joints: int) -> dict | None:
    """The common case (float arrays of the right shapes, all finite) with one finiteness test;
    None when anything is off, so that `_validate` finds and names the field."""
    n = n_joints if frame.joint_names is None else len(frame.joint_names)
    shapes = ((3,), (4,), (6,), (n,), (n,), (n,), (len(frame.imu_links), 3), (len(frame.contact_links), 6))
    out = {}
    for name, shape in zip(_FIELDS, shapes):
        v = getattr(frame, name)
        if not isinstance(v, np.ndarray) or v.dtype != np.float64 or v.shape != shape:
            return None
        out[name] = v
    extra = []
    if frame.base_acc is not None:
        v = frame.base_acc
        if not isinstance(v, np.ndarray) or v.dtype != np.float64 or v.shape != (6,):
            return None
        extra.append(v)
    out["base_acc"] = frame.base_acc
    e = len(frame.exo_links)
    if frame.exo_wrenches is not None:
        pairs = (("exo_wrenches", (e, 6)),)
        out["exo_forces"] = None
    else:
        pairs = (("exo_forces", (e, 3)), ("exo_points", (e, 3)))
    for name, shape in pairs:
        v = getattr(frame, name)
        if not isinstance(v, np.ndarray) or v.dtype != np.float64 or v.shape != shape:
            return None
        out[name] = v
    if len(set(frame.exo_links)) != e:
        return None
    if frame.contact_wrench_frame not in ("link", "mixed") or frame.exo_force_frame not in ("link", "world"):
        return None
    if not np.isfinite(np.concatenate([a.ravel() for a in out.values() if a is not None] + extra)).all():
        return None
    if abs(np.sqrt(np.sum(out["base_quat_xyzw"] ** 2)) - 1.0) > 1e-3:
        return None
    if len(set(frame.imu_links)) != len(frame.imu_links) or len(set(frame.contact_links)) != len(frame.contact_links):
        return None
    return out


def _validate(frame: EstimatorFrame, n_joints: int) -> dict:
    n = n_joints if frame.joint_names is None else len(frame.joint_names)
    out = {
        "base_pos": checked("base_pos", frame.base_pos, (3,)),
        "base_quat_xyzw": checked("base_quat_xyzw", frame.base_quat_xyzw, (4,)),
        "base_twist": checked("base_twist", frame.base_twist, (6,)),
        "s": checked("s", frame.s, (n,)),
        "ds": checked("ds", frame.ds, (n,)),
        "dds": checked("dds", frame.dds, (n,)),
        "base_acc": None if frame.base_acc is None else checked("base_acc", frame.base_acc, (6,)),
    }
    qn = np.linalg.norm(out["base_quat_xyzw"])
    if abs(qn - 1.0) > 1e-3:
        raise MeasurementError("base_quat_xyzw", f"not a unit quaternion (norm {qn:.6g})")
    k = len(frame.imu_links)
    out["imu_acc"] = checked("imu_acc", frame.imu_acc, (k, 3))
    c = len(frame.contact_links)
    out["contact_wrenches"] = checked("contact_wrenches", frame.contact_wrenches, (c, 6))
    e = len(frame.exo_links)
    if frame.exo_wrenches is not None:
        out["exo_wrenches"] = checked("exo_wrenches", frame.exo_wrenches, (e, 6))
        out["exo_forces"] = None
    else:
        out["exo_forces"] = checked("exo_forces", frame.exo_forces, (e, 3))
        out["exo_points"] = checked("exo_points", frame.exo_points, (e, 3))
    if frame.contact_wrench_frame not in ("link", "mixed"):
        raise MeasurementError("contact_wrench_frame", f"must be 'link' or 'mixed', got {frame.contact_wrench_frame!r}")
    if frame.exo_force_frame not in ("link", "world"):
        raise MeasurementError("exo_force_frame", f"must be 'link' or 'world', got {frame.exo_force_frame!r}")
    for name, links in (("imu_links", frame.imu_links), ("contact_links", frame.contact_links),
                        ("exo_links", frame.exo_links)):
        if len(set(links)) != len(links):
            raise MeasurementError(name, f"duplicate names in {list(links)}")
    return out

"""Read / write the estimator case and result NPZ files (docs/formats/estimator-case.md).

`read_case(path)` returns a dict of validated arrays (every problem raises `CaseFormatError`
naming the key); `case_frames(case)` yields one `EstimatorFrame` per time step;
`case_payloads(case)` the known payloads; `write_result` / `read_result` the result file.
Strings are stored as numpy unicode arrays (no pickles: files load with allow_pickle=False).

Optional key ``exo_moments`` (T, e, 3; N m, link axes, only with ``exo_links`` and
``exo_force_frame = "link"``): a moment on each exo link in addition to its force (e.g. PAEXO's
belt couple on Pelvis). When present the frames carry ``exo_wrenches`` (e, 6) =
``[f; p x f + m]`` about the link origins (link axes), which replace ``exo_forces``/``exo_points``.
"""
from __future__ import annotations

import os
from typing import Iterator

import numpy as np

from exo_estimation.errors import CaseFormatError
from exo_estimation.estimation.frame import EstimatorFrame
from exo_estimation.estimation.params import Payload

REQUIRED = ("urdf", "base_link", "gravity", "t", "joint_names", "base_pos", "base_quat_xyzw",
            "base_twist", "s", "ds", "imu_links", "imu_acc", "contact_links", "contact_wrenches",
            "contact_wrench_frame")
RESULT_KEYS = ("joint_names", "tau", "tau_var", "ext_wrench_links", "ext_wrenches", "solve_time_s")


def write_case(path: str, case: dict) -> None:
    np.savez(path, **{k: np.asarray(v) for k, v in case.items()})


def _str(z, key) -> str:
    v = z[key]
    if v.ndim != 0 or v.dtype.kind not in "US":
        raise CaseFormatError(key, f"expected a string, got {v.dtype} of shape {v.shape}")
    return str(v)


def _strs(z, key, n=None) -> tuple[str, ...]:
    v = z[key]
    if v.ndim != 1 or (v.dtype.kind not in "US" and v.size):
        raise CaseFormatError(key, f"expected a 1-D array of strings, got {v.dtype} of shape {v.shape}")
    if n is not None and len(v) != n:
        raise CaseFormatError(key, f"expected {n} names, got {len(v)}")
    return tuple(str(x) for x in v)


def _num(z, key, shape) -> np.ndarray:
    v = z[key]
    if v.dtype.kind not in "fiu":
        raise CaseFormatError(key, f"expected numbers, got dtype {v.dtype}")
    if v.ndim != len(shape) or any(s is not None and s != a for s, a in zip(shape, v.shape)):
        want = tuple("*" if s is None else s for s in shape)
        raise CaseFormatError(key, f"expected shape {want}, got {v.shape}")
    v = v.astype(float)
    if not np.all(np.isfinite(v)):
        idx = tuple(int(i) for i in np.argwhere(~np.isfinite(v))[0])
        raise CaseFormatError(key, f"non-finite value at index {idx}")
    return v


def read_case(path: str) -> dict:
    """The validated case. `urdf` is resolved relative to the case file's folder."""
    try:
        z = np.load(path, allow_pickle=False)
    except (OSError, ValueError) as exc:
        raise CaseFormatError("file", f"cannot read case '{path}': {exc}") from None
    with z:
        keys = set(z.files)
        for k in REQUIRED:
            if k not in keys:
                raise CaseFormatError(k, "missing required key")
        c: dict = {}
        urdf = _str(z, "urdf")
        # a relative path is relative to the case file when that file exists; anything else (a
        # subject name, a package:// URI) is kept for model.resolve.resolve_urdf
        beside = os.path.join(os.path.dirname(os.path.abspath(path)), urdf)
        if not os.path.isabs(urdf) and not urdf.startswith("package://") and os.path.isfile(beside):
            urdf = beside
        c["urdf"] = urdf
        c["base_link"] = _str(z, "base_link")
        c["gravity"] = _num(z, "gravity", (3,))
        t = _num(z, "t", (None,))
        T = len(t)
        c["t"] = t
        names = _strs(z, "joint_names")
        n = len(names)
        c["joint_names"] = names
        c["base_pos"] = _num(z, "base_pos", (T, 3))
        c["base_quat_xyzw"] = _num(z, "base_quat_xyzw", (T, 4))
        norms = np.linalg.norm(c["base_quat_xyzw"], axis=1)
        if np.any(np.abs(norms - 1) > 1e-3):
            raise CaseFormatError("base_quat_xyzw", f"not a unit quaternion at frame {int(np.argmax(np.abs(norms - 1)))}")
        c["base_twist"] = _num(z, "base_twist", (T, 6))
        c["base_acc"] = _num(z, "base_acc", (T, 6)) if "base_acc" in keys else None
        c["s"] = _num(z, "s", (T, n))
        c["ds"] = _num(z, "ds", (T, n))
        c["dds"] = _num(z, "dds", (T, n)) if "dds" in keys else None
        c["imu_links"] = _strs(z, "imu_links")
        k = len(c["imu_links"])
        c["imu_names"] = _strs(z, "imu_names", k) if "imu_names" in keys else c["imu_links"]
        c["imu_link_H_sensor"] = (_num(z, "imu_link_H_sensor", (k, 4, 4)) if "imu_link_H_sensor" in keys
                                  else np.tile(np.eye(4), (k, 1, 1)))
        c["imu_acc"] = _num(z, "imu_acc", (T, k, 3))
        c["imu_gyro"] = _num(z, "imu_gyro", (T, k, 3)) if "imu_gyro" in keys else None
        c["contact_links"] = _strs(z, "contact_links")
        nc = len(c["contact_links"])
        c["contact_wrenches"] = _num(z, "contact_wrenches", (T, nc, 6))
        c["contact_wrench_frame"] = _str(z, "contact_wrench_frame")
        if c["contact_wrench_frame"] not in ("link", "mixed"):
            raise CaseFormatError("contact_wrench_frame", f"must be 'link' or 'mixed', got {c['contact_wrench_frame']!r}")
        if "exo_links" in keys:
            c["exo_links"] = _strs(z, "exo_links")
            e = len(c["exo_links"])
            for key in ("exo_points", "exo_forces", "exo_force_frame"):
                if key not in keys:
                    raise CaseFormatError(key, "required when exo_links is present")
            c["exo_points"] = _num(z, "exo_points", (e, 3))
            c["exo_forces"] = _num(z, "exo_forces", (T, e, 3))
            c["exo_force_frame"] = _str(z, "exo_force_frame")
            if c["exo_force_frame"] not in ("link", "world"):
                raise CaseFormatError("exo_force_frame", f"must be 'link' or 'world', got {c['exo_force_frame']!r}")
            if "exo_moments" in keys:
                if c["exo_force_frame"] != "link":
                    raise CaseFormatError("exo_moments", "requires exo_force_frame 'link'")
                c["exo_moments"] = _num(z, "exo_moments", (T, e, 3))
        else:
            c["exo_links"] = ()
        if "payload_links" in keys:
            c["payload_links"] = _strs(z, "payload_links")
            p = len(c["payload_links"])
            for key in ("payload_masses", "payload_points"):
                if key not in keys:
                    raise CaseFormatError(key, "required when payload_links is present")
            c["payload_masses"] = _num(z, "payload_masses", (p,))
            c["payload_points"] = _num(z, "payload_points", (p, 3))
        else:
            c["payload_links"] = ()
        if "tau_true" in keys:
            c["tau_true"] = _num(z, "tau_true", (T, n))
        if "hand_wrench_links" in keys:
            c["hand_wrench_links"] = _strs(z, "hand_wrench_links")
            h = len(c["hand_wrench_links"])
            c["hand_wrenches_true"] = _num(z, "hand_wrenches_true", (T, h, 6))
            if "hand_points" in keys:
                c["hand_points"] = _num(z, "hand_points", (h, 3))
        for key in ("contact_wrenches_true", "exo_forces_true"):
            if key in keys:
                c[key] = z[key].astype(float)
    return c


def case_payloads(case: dict) -> tuple[Payload, ...]:
    return tuple(Payload(link, float(m), tuple(float(x) for x in p))
                 for link, m, p in zip(case["payload_links"], case.get("payload_masses", ()),
                                       case.get("payload_points", ())))


def base_acceleration(case: dict) -> np.ndarray:
    """`base_acc`, or (when absent) the central finite difference of `base_twist` over `t`."""
    if case["base_acc"] is not None:
        return case["base_acc"]
    if len(case["t"]) < 2:
        raise CaseFormatError("base_acc", "absent and cannot be differentiated from a single frame")
    return np.gradient(case["base_twist"], case["t"], axis=0)


def joint_acceleration(case: dict) -> np.ndarray:
    if case["dds"] is not None:
        return case["dds"]
    if len(case["t"]) < 2:
        raise CaseFormatError("dds", "absent and cannot be differentiated from a single frame")
    return np.gradient(case["ds"], case["t"], axis=0)


def case_frames(case: dict) -> Iterator[EstimatorFrame]:
    base_acc = base_acceleration(case)
    dds = joint_acceleration(case)
    exo = len(case["exo_links"]) > 0
    exo_w = None
    if exo and case.get("exo_moments") is not None:
        f_exo = case["exo_forces"]
        exo_w = np.concatenate([f_exo, np.cross(case["exo_points"][None], f_exo) + case["exo_moments"]], axis=2)
    for f in range(len(case["t"])):
        yield EstimatorFrame(
            base_pos=case["base_pos"][f], base_quat_xyzw=case["base_quat_xyzw"][f],
            base_twist=case["base_twist"][f], base_acc=base_acc[f], s=case["s"][f], ds=case["ds"][f],
            dds=dds[f], joint_names=case["joint_names"], imu_links=case["imu_links"],
            imu_acc=case["imu_acc"][f], contact_links=case["contact_links"],
            contact_wrenches=case["contact_wrenches"][f], contact_wrench_frame=case["contact_wrench_frame"],
            exo_links=case["exo_links"] if exo else (), exo_points=case["exo_points"] if exo else np.zeros((0, 3)),
            exo_forces=case["exo_forces"][f] if exo else np.zeros((0, 3)),
            exo_force_frame=case.get("exo_force_frame", "link"),
            exo_wrenches=None if exo_w is None else np.ascontiguousarray(exo_w[f]), t=float(case["t"][f]))


def write_result(path: str, result: dict) -> None:
    for k in RESULT_KEYS:
        if k not in result:
            raise CaseFormatError(k, "missing result key")
    np.savez(path, **{k: np.asarray(v) for k, v in result.items()})


def read_result(path: str) -> dict:
    try:
        z = np.load(path, allow_pickle=False)
    except (OSError, ValueError) as exc:
        raise CaseFormatError("file", f"cannot read result '{path}': {exc}") from None
    with z:
        for k in RESULT_KEYS:
            if k not in z.files:
                raise CaseFormatError(k, "missing result key")
        names = _strs(z, "joint_names")
        tau = z["tau"].astype(float)
        T = tau.shape[0] if tau.ndim == 2 else -1
        if tau.ndim != 2 or tau.shape[1] != len(names):
            raise CaseFormatError("tau", f"expected shape (T, {len(names)}), got {tau.shape}")
        out = {"joint_names": names, "tau": tau, "tau_var": _num(z, "tau_var", (T, len(names))),
               "ext_wrench_links": _strs(z, "ext_wrench_links")}
        out["ext_wrenches"] = _num(z, "ext_wrenches", (T, len(out["ext_wrench_links"]), 6))
        out["solve_time_s"] = _num(z, "solve_time_s", (T,))
        for k in z.files:
            if k not in out:
                out[k] = z[k]
    return out

"""Link poses of the human model needed by PAEXO (and the overhead game), with Pinocchio.

The model is a 48-DoF IIT-named human URDF with a free-flyer base at ``Pelvis`` (Pinocchio
order ``q = [p_base (m), quat_base [x, y, z, w], s (rad)]``), given as a ``pin.Model`` or as an
``exo_estimation`` ``HumanModel`` (anything with a ``model: pin.Model`` attribute).
"""
from __future__ import annotations

import math
from typing import Iterable, Sequence

import numpy as np
import pinocchio as pin

from ..errors import ControlModelError, StateError

SHOULDER_JOINTS = {
    "right": ("jRightShoulder_rotx", "jRightShoulder_roty", "jRightShoulder_rotz"),
    "left": ("jLeftShoulder_rotx", "jLeftShoulder_roty", "jLeftShoulder_rotz"),
}
PAEXO_LINKS = ("RightUpperArm", "LeftUpperArm", "Pelvis")


def as_pin_model(model) -> pin.Model:
    """The ``pin.Model`` of a ``pin.Model`` or of a HumanModel-like object (``.model``)."""
    m = getattr(model, "model", model)
    if not isinstance(m, pin.Model):
        raise ControlModelError(f"expected a pinocchio Model or a HumanModel, got {type(model).__name__}")
    if m.njoints < 2 or m.joints[1].shortname() != "JointModelFreeFlyer":
        raise ControlModelError("the model must have a free-flyer root joint (floating base)")
    return m


def link_frame_id(model: pin.Model, link: str) -> int:
    """Frame id of URDF link ``link`` (a BODY frame); ControlModelError if absent."""
    if not model.existBodyName(link):
        raise ControlModelError(f"the model has no link {link!r}")
    return model.getBodyId(link)


def required_joints(model, links: Iterable[str]) -> tuple[str, ...]:
    """Names of the 1-DoF joints (model order) between the base and any of ``links``."""
    m = as_pin_model(model)
    ids: set[int] = set()
    for link in links:
        ids.update(j for j in m.supports[m.frames[link_frame_id(m, link)].parentJoint] if j > 1)
    return tuple(m.names[j] for j in sorted(ids))


def configuration_from_state(model, joint_names: Sequence[str], positions: Sequence[float],
                             base_position: Sequence[float], base_quat_xyzw: Sequence[float],
                             required: Iterable[str] = ()) -> np.ndarray:
    """Pinocchio q from a human state (fields as exo_msgs/HumanState).

    Every joint in ``required`` must be listed and finite (StateError naming it); joints of the
    model that are not listed and not required are set to 0 rad. Unknown names are ignored.
    """
    m = as_pin_model(model)
    if len(joint_names) != len(positions):
        raise StateError("position", f"{len(positions)} positions for {len(joint_names)} joint_names")
    p = np.asarray(base_position, dtype=float)
    quat = np.asarray(base_quat_xyzw, dtype=float)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise StateError("base_position", f"not 3 finite numbers: {p.tolist()}")
    if quat.shape != (4,) or not np.all(np.isfinite(quat)):
        raise StateError("base_orientation", f"not 4 finite numbers: {quat.tolist()}")
    n = float(np.linalg.norm(quat))
    if abs(n - 1.0) > 1e-3:
        raise StateError("base_orientation", f"quaternion norm {n:.6f} is not 1")
    q = pin.neutral(m)
    q[:3] = p
    q[3:7] = quat / n
    given: dict[str, float] = {}
    for name, value in zip(joint_names, positions):
        if m.existJointName(name):
            given[name] = float(value)
    for name in required:
        if name not in given:
            raise StateError(f"joint_names[{name}]", "missing from the human state")
        if not math.isfinite(given[name]):
            raise StateError(f"position[{name}]", f"not finite ({given[name]})")
    for name, value in given.items():
        if not math.isfinite(value):
            continue  # not required: left at 0; the links we need do not depend on it
        jid = m.getJointId(name)
        if m.joints[jid].nq == 1:
            q[m.joints[jid].idx_q] = value
    return q


def shoulder_angles(model, q: np.ndarray, side: str) -> np.ndarray:
    """URDF shoulder angles ``u = [rotx, roty, rotz]`` (rad) of ``side`` read from q."""
    m = as_pin_model(model)
    out = np.empty(3)
    for i, name in enumerate(SHOULDER_JOINTS[side]):
        if not m.existJointName(name):
            raise ControlModelError(f"the model has no joint {name!r}")
        out[i] = q[m.joints[m.getJointId(name)].idx_q]
    return out


def link_placements(model, data: pin.Data, q: np.ndarray, links: Iterable[str] = PAEXO_LINKS) -> dict:
    """World placements (pin.SE3 copies) of ``links`` at configuration q (forward kinematics)."""
    m = as_pin_model(model)
    q = np.asarray(q, dtype=float)
    if q.shape != (m.nq,) or not np.all(np.isfinite(q)):
        raise StateError("q", f"expected {m.nq} finite values, got shape {q.shape}")
    pin.forwardKinematics(m, data, q)
    out = {}
    for link in links:
        fid = link_frame_id(m, link)
        out[link] = pin.SE3(pin.updateFramePlacement(m, data, fid))
    return out


def paexo_link_placements(model, data: pin.Data, q: np.ndarray) -> dict:
    """World placements of ``RightUpperArm``, ``LeftUpperArm`` and ``Pelvis`` at q."""
    return link_placements(model, data, q, PAEXO_LINKS)

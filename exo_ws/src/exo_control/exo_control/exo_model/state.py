"""The human state an exoskeleton model reads, and its forward kinematics (Pinocchio).

``HumanState`` carries the fields of ``exo_msgs/HumanState`` that a support model needs: the
floating-base pose (world, m; quaternion ``[x, y, z, w]``) and the 1-DoF joint positions (rad)
and, optionally, velocities (rad/s) of the 48-DoF IIT-named model, by name (any order, any
subset: a joint the model needs and the state lacks is a ``StateError`` naming it).

``HumanKinematics`` binds a Pinocchio model (free-flyer root at ``Pelvis``; ``q = [p, quat_xyzw,
s]``, docs/models/human-model.md) and one ``pin.Data`` workspace: ``update(q, v)`` runs the
forward kinematics once, then ``placement(link)`` (world ``pin.SE3`` of a URDF link frame),
``shoulder_angles(side)`` (URDF ``[rotx, roty, rotz]`` of ``jSideShoulder``, seed 003 eq. 13) and
``joint_angle(name)`` read it. One instance per thread (the workspace is mutable).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable

import numpy as np
import pinocchio as pin

from ..errors import ControlModelError, StateError
from ..paexo import kinematics as K


@dataclass(frozen=True)
class HumanState:
    """Base pose + joint positions (rad) [+ velocities (rad/s)] by joint name, at time ``t`` (s)."""

    joint_names: tuple
    positions: np.ndarray
    base_position: np.ndarray = field(default_factory=lambda: np.zeros(3))
    base_quat_xyzw: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 0.0, 1.0]))
    velocities: np.ndarray | None = None
    t: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "joint_names", tuple(self.joint_names))
        object.__setattr__(self, "positions", np.asarray(self.positions, dtype=float).ravel())
        object.__setattr__(self, "base_position", np.asarray(self.base_position, dtype=float).ravel())
        object.__setattr__(self, "base_quat_xyzw", np.asarray(self.base_quat_xyzw, dtype=float).ravel())
        if len(self.joint_names) != self.positions.size:
            raise StateError("position", f"{self.positions.size} positions for {len(self.joint_names)} joint_names")
        if self.velocities is not None:
            v = np.asarray(self.velocities, dtype=float).ravel()
            if v.size != self.positions.size:
                raise StateError("velocity", f"{v.size} velocities for {len(self.joint_names)} joint_names")
            object.__setattr__(self, "velocities", v)

    @classmethod
    def from_configuration(cls, model, q, v=None, t: float = 0.0) -> "HumanState":
        """The state of a Pinocchio configuration ``q`` (and velocity ``v``, base part ignored)."""
        m = K.as_pin_model(model)
        q = np.asarray(q, dtype=float)
        if q.shape != (m.nq,):
            raise StateError("q", f"expected {m.nq} values, got shape {q.shape}")
        names = tuple(m.names[j] for j in range(2, m.njoints))
        pos = np.array([q[m.joints[j].idx_q] for j in range(2, m.njoints)])
        vel = None
        if v is not None:
            v = np.asarray(v, dtype=float)
            vel = np.array([v[m.joints[j].idx_v] for j in range(2, m.njoints)])
        return cls(names, pos, q[:3].copy(), q[3:7].copy(), vel, t)


class HumanKinematics:
    """Forward kinematics of one human model for the exoskeleton models (see module docstring)."""

    def __init__(self, model, links: Iterable[str] = ()):
        self.model = K.as_pin_model(model)
        self.data = self.model.createData()
        self.links = tuple(dict.fromkeys(links))
        for link in self.links:
            K.link_frame_id(self.model, link)
        self.required_joints = K.required_joints(self.model, self.links) if self.links else ()
        self.q = pin.neutral(self.model)
        self.v: np.ndarray | None = None
        self._placements: dict[str, pin.SE3] = {}

    def configuration(self, state: HumanState) -> np.ndarray:
        """Pinocchio q of a ``HumanState`` (joints the links need must be present and finite)."""
        return K.configuration_from_state(self.model, list(state.joint_names), list(state.positions),
                                          state.base_position, state.base_quat_xyzw, self.required_joints)

    def velocity(self, state: HumanState) -> np.ndarray | None:
        """Pinocchio v of a state's joint velocities (base twist 0), or None without velocities."""
        if state.velocities is None:
            return None
        v = np.zeros(self.model.nv)
        for name, value in zip(state.joint_names, state.velocities):
            if self.model.existJointName(name):
                j = self.model.joints[self.model.getJointId(name)]
                if j.nv == 1:
                    v[j.idx_v] = value
        return v

    def update(self, q, v=None) -> "HumanKinematics":
        """Forward kinematics at q (and keep v); returns self."""
        q = np.asarray(q, dtype=float)
        if q.shape != (self.model.nq,) or not np.all(np.isfinite(q)):
            raise StateError("q", f"expected {self.model.nq} finite values, got shape {q.shape}")
        self.q = q
        self.v = None if v is None else np.asarray(v, dtype=float)
        pin.forwardKinematics(self.model, self.data, q)
        self._placements = {}
        return self

    def placement(self, link: str) -> pin.SE3:
        """World placement of URDF link ``link`` at the last ``update``."""
        X = self._placements.get(link)
        if X is None:
            X = pin.SE3(pin.updateFramePlacement(self.model, self.data, K.link_frame_id(self.model, link)))
            self._placements[link] = X
        return X

    def point_world(self, link: str, point) -> np.ndarray:
        """World position (m) of a point given in the frame of ``link`` (m)."""
        X = self.placement(link)
        return X.translation + X.rotation @ np.asarray(point, dtype=float)

    def shoulder_angles(self, side: str) -> np.ndarray:
        """URDF shoulder angles ``[rotx, roty, rotz]`` (rad) of ``side`` (seed 003 eq. 13)."""
        return K.shoulder_angles(self.model, self.q, side)

    def joint_angle(self, name: str) -> float:
        """Position (rad) of the 1-DoF joint ``name``."""
        if not self.model.existJointName(name):
            raise ControlModelError(f"the model has no joint {name!r}")
        return float(self.q[self.model.joints[self.model.getJointId(name)].idx_q])

    def joint_axis_world(self, name: str) -> np.ndarray:
        """World direction of the axis of the 1-DoF revolute joint ``name``."""
        if not self.model.existJointName(name):
            raise ControlModelError(f"the model has no joint {name!r}")
        jid = self.model.getJointId(name)
        axis = _revolute_axis(self.model.joints[jid].shortname())
        return self.data.oMi[jid].rotation @ axis


def _revolute_axis(short: str) -> np.ndarray:
    for suffix, axis in (("RX", (1.0, 0.0, 0.0)), ("RY", (0.0, 1.0, 0.0)), ("RZ", (0.0, 0.0, 1.0))):
        if short.endswith(suffix):
            return np.array(axis)
    raise ControlModelError(f"joint type {short} is not a revolute joint about a frame axis")


"""Per-joint effort spheres (seed 003 Fig. 11: "the color of the spheres represents the change in
the joint effort ..., ranging from red (i.e., high effort) to green (i.e., low effort)").

Joints: the model's 48 DoFs are grouped into its anatomical joints by name (`jRightShoulder_rotx`,
`_roty`, `_rotz` -> `jRightShoulder`; 22 joints in the IIT models). One sphere per joint, at the
origin of the child link of the joint's last DoF (the joint centre: the dummy links of a
multi-DoF joint have zero offset).

Effort of joint J in one frame: e_J = ||tau[J]||_2 over its DoFs (N m): the norm of seed 003
eq. 18-19 applied to the DoFs of one joint, so a 1-DoF joint shows |tau|.

Two modes (`SphereStyle.mode`):

- ``effort``: c = clip(e_J / effort_full_scale, 0, 1);
- ``change`` (WE sessions): the change against NE, d_J = e_J - e_J^NE, with e_J^NE the NE
  session's mean effort of the same joint in the same block (`NeReference`);
  c = clip((d_J / change_full_scale + 1) / 2, 0, 1): a reduction tends to green, an increase to
  red, no change is yellow.

Colour of c in [0, 1]: green (0, 1, 0) -> yellow (1, 1, 0) -> red (1, 0, 0), r = min(1, 2c),
g = min(1, 2 (1 - c)), b = 0. Radius: r_min + (r_max - r_min) s, with s = c in effort mode and
s = |2c - 1| (the size of the change) in change mode.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

from exo_runtime.parameters import ParameterError

_DOF_SUFFIX = re.compile(r"_rot[xyz]$")
MODES = ("effort", "change")


@dataclass(frozen=True)
class JointGroup:
    """An anatomical joint: its name, DoF names, the link its sphere sits on, the body area."""

    name: str
    dofs: tuple[str, ...]
    link: str
    area: str


def anatomical_name(dof: str) -> str:
    return _DOF_SUFFIX.sub("", dof)


def joint_groups(human_model) -> tuple[JointGroup, ...]:
    """The anatomical joints of a HumanModel (URDF order of their first DoF)."""
    from exo_viz.scene.link_frames import urdf_edges

    child = {e.joint: e.child for e in urdf_edges(human_model.urdf_text, human_model.base_link)}
    groups: dict[str, list[str]] = {}
    for dof in human_model.joint_names:
        groups.setdefault(anatomical_name(dof), []).append(dof)
    return tuple(JointGroup(name, tuple(dofs), child[dofs[-1]], human_model.body_area[dofs[0]])
                 for name, dofs in groups.items())


class EffortMap:
    """Maps joint-torque vectors (any joint order, by name) to per-joint efforts."""

    def __init__(self, groups: tuple[JointGroup, ...]):
        self.groups = groups
        self.names = tuple(g.name for g in groups)
        self._cache: dict[tuple, list[np.ndarray]] = {}

    def efforts(self, joint_names, torque) -> np.ndarray:
        """(G,) e_J = ||tau[J]|| (N m); DoFs absent from `joint_names` count as 0."""
        key = tuple(joint_names)
        idx = self._cache.get(key)
        if idx is None:
            pos = {n: k for k, n in enumerate(key)}
            idx = self._cache[key] = [np.array([pos[d] for d in g.dofs if d in pos], dtype=int) for g in self.groups]
        tau = np.asarray(torque, dtype=float)
        if len(tau) != len(key):
            from exo_viz.errors import StateError
            raise StateError("joint_torques.torque", f"{len(tau)} torques for {len(key)} joint_names")
        return np.array([float(np.linalg.norm(tau[i])) if len(i) else 0.0 for i in idx])


@dataclass(frozen=True)
class SphereStyle:
    """How efforts become spheres (module docstring). Full scales in N m, radii in m."""

    mode: str = "effort"
    effort_full_scale: float = 30.0
    change_full_scale: float = 10.0
    radius_min: float = 0.03
    radius_max: float = 0.08
    alpha: float = 0.9

    def __post_init__(self):
        if self.mode not in MODES:
            raise ParameterError("sphere_mode", f"{self.mode!r} is not one of {', '.join(MODES)}")
        for name in ("effort_full_scale", "change_full_scale"):
            if not getattr(self, name) > 0:
                raise ParameterError(name, f"must be > 0 N m, got {getattr(self, name)}")
        if not 0 < self.radius_min <= self.radius_max:
            raise ParameterError("sphere_radius", f"need 0 < min <= max, got {self.radius_min}, {self.radius_max}")


def green_to_red(c) -> np.ndarray:
    """(..., 3) RGB in [0, 1] of c in [0, 1]: green -> yellow -> red."""
    c = np.clip(np.asarray(c, dtype=float), 0.0, 1.0)
    return np.stack([np.minimum(1.0, 2.0 * c), np.minimum(1.0, 2.0 * (1.0 - c)), np.zeros_like(c)], axis=-1)


@dataclass(frozen=True)
class Spheres:
    """One frame's spheres: per joint the value shown (effort or change, N m), c, RGB, radius."""

    names: tuple[str, ...]
    links: tuple[str, ...]
    value: np.ndarray
    level: np.ndarray
    rgb: np.ndarray
    radius: np.ndarray
    mode: str


def spheres(groups: tuple[JointGroup, ...], efforts: np.ndarray, style: SphereStyle,
            reference: np.ndarray | None = None) -> Spheres:
    """The spheres of per-joint `efforts` (N m); `reference` (G,) NE efforts for the change mode."""
    e = np.asarray(efforts, dtype=float)
    if style.mode == "change":
        if reference is None:
            raise ParameterError("reference_bag", "the change mode needs the NE reference efforts")
        value = e - np.asarray(reference, dtype=float)
        c = np.clip((value / style.change_full_scale + 1.0) / 2.0, 0.0, 1.0)
        size = np.abs(2.0 * c - 1.0)
    else:
        value = e
        c = np.clip(e / style.effort_full_scale, 0.0, 1.0)
        size = c
    radius = style.radius_min + (style.radius_max - style.radius_min) * size
    return Spheres(tuple(g.name for g in groups), tuple(g.link for g in groups), value, c, green_to_red(c),
                   radius, style.mode)

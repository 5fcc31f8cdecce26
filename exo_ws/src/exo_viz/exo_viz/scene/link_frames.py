"""Every link's transform from a human state: Pinocchio forward kinematics of the estimator's model.

The model is `exo_estimation.model.HumanModel` (the URDF in use, free flyer at the base link), so
the frames drawn are exactly those the estimator computes with. For a state (base position p,
base orientation x, y, z, w, joint positions s by name) `LinkTree.compute` runs
`pin.framesForwardKinematics` on q = [p, quat, s] and returns:

- the world placement `world_H_link` of every URDF link (the model's BODY frames);
- the URDF tree as transforms: one edge `world -> base link` (the base pose) and one edge
  `parent link -> child link` per URDF joint, `parent_H_child = world_H_parent^-1 world_H_child`
  (what robot_state_publisher publishes on /tf, here for the floating base too). Composing the
  edges from `world` gives back `world_H_link` to rounding (tested to 1e-9).

Rotations are also given as unit quaternions x, y, z, w (docs/conventions.md), with w >= 0.
"""
from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from exo_viz.errors import StateError

WORLD_FRAME = "world"


@dataclass(frozen=True)
class Edge:
    """One URDF joint (or the floating base): `parent` link -> `child` link."""

    joint: str
    parent: str
    child: str
    kind: str  # URDF joint type, "floating" for world -> base


@dataclass
class LinkPoses:
    """The result of one forward-kinematics call.

    `links`: link names (model BODY frames, URDF order); `position` (L, 3) m and `rotation`
    (L, 3, 3) of each link frame in the world; `edges` and, per edge, `edge_translation` (E, 3)
    and `edge_quaternion` (E, 4) x, y, z, w of the child in the parent frame. `t` is the state's
    stamp (s)."""

    t: float
    links: tuple[str, ...]
    position: np.ndarray
    rotation: np.ndarray
    edges: tuple[Edge, ...]
    edge_translation: np.ndarray
    edge_quaternion: np.ndarray

    def index(self, link: str) -> int:
        return self.links.index(link)

    def world_H(self, link: str) -> pin.SE3:
        k = self.index(link)
        return pin.SE3(self.rotation[k], self.position[k])


def quaternion_xyzw(R: np.ndarray) -> np.ndarray:
    """Unit quaternion x, y, z, w (w >= 0) of a rotation matrix."""
    q = np.array(pin.Quaternion(np.asarray(R, dtype=float)).coeffs(), dtype=float)  # x, y, z, w
    q /= np.linalg.norm(q)
    return -q if q[3] < 0 else q


def quaternions_xyzw(R: np.ndarray) -> np.ndarray:
    """(K, 4) unit quaternions x, y, z, w (w >= 0) of (K, 3, 3) rotation matrices (vectorized;
    per matrix the largest of |w|, |x|, |y|, |z| is taken from the diagonal, the others from the
    off-diagonal terms: no cancellation near 180 degrees)."""
    R = np.asarray(R, dtype=float).reshape(-1, 3, 3)
    m00, m11, m22 = R[:, 0, 0], R[:, 1, 1], R[:, 2, 2]
    sq = np.stack([1 + m00 + m11 + m22, 1 + m00 - m11 - m22, 1 - m00 + m11 - m22, 1 - m00 - m11 + m22], axis=1) / 4
    k = np.argmax(sq, axis=1)
    big = np.sqrt(np.maximum(sq[np.arange(len(R)), k], 1e-300))
    d = 4.0 * big
    a, b, c = R[:, 2, 1] - R[:, 1, 2], R[:, 0, 2] - R[:, 2, 0], R[:, 1, 0] - R[:, 0, 1]
    e, f, g = R[:, 0, 1] + R[:, 1, 0], R[:, 0, 2] + R[:, 2, 0], R[:, 1, 2] + R[:, 2, 1]
    q = np.empty((len(R), 4))  # x, y, z, w
    cases = (
        np.stack([a / d, b / d, c / d, big], axis=1),      # w largest
        np.stack([big, e / d, f / d, a / d], axis=1),      # x largest
        np.stack([e / d, big, g / d, b / d], axis=1),      # y largest
        np.stack([f / d, g / d, big, c / d], axis=1),      # z largest
    )
    for j in range(4):
        q[k == j] = cases[j][k == j]
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    q[q[:, 3] < 0] *= -1.0
    return q


def urdf_edges(urdf_text: str, base_link: str) -> tuple[Edge, ...]:
    """The URDF's joints as edges (document order), after `world -> base_link`."""
    root = ET.fromstring(urdf_text)
    edges = [Edge("base", WORLD_FRAME, base_link, "floating")]
    for j in root.findall("joint"):
        parent, child = j.find("parent"), j.find("child")
        if parent is None or child is None:
            raise StateError(f"urdf joint {j.get('name')}", "has no parent or child link")
        edges.append(Edge(j.get("name", ""), parent.get("link", ""), child.get("link", ""), j.get("type", "")))
    return tuple(edges)


class LinkTree:
    """Forward kinematics of one HumanModel into link placements and tf edges."""

    def __init__(self, human_model):
        self.hm = human_model
        self.model = human_model.model
        self.data = human_model.create_data()
        self.edges = urdf_edges(human_model.urdf_text, human_model.base_link)
        self.links = tuple(human_model.link_names)
        missing = sorted({e.child for e in self.edges} - set(self.links))
        if missing:
            raise StateError("urdf", f"links {missing[:3]} of the URDF joints are not frames of the model")
        self._fid = np.array([human_model.link_frame_id(n) for n in self.links], dtype=int)
        self._fid_list = [int(f) for f in self._fid]
        index = {n: k for k, n in enumerate(self.links)}
        self._edge_idx = np.array([(-1 if e.parent == WORLD_FRAME else index[e.parent], index[e.child])
                                   for e in self.edges], dtype=int)

    def configuration(self, base_position, base_orientation_xyzw, position, joint_names) -> np.ndarray:
        """Pinocchio q of a state; StateError naming the field on bad input."""
        from exo_estimation.errors import ExoEstimationError

        p = np.asarray(base_position, dtype=float)
        quat = np.asarray(base_orientation_xyzw, dtype=float)
        s = np.asarray(position, dtype=float)
        if p.shape != (3,) or not np.all(np.isfinite(p)):
            raise StateError("human_state.base_position", f"must be 3 finite values, got {p}")
        if quat.shape != (4,) or not np.all(np.isfinite(quat)) or abs(np.linalg.norm(quat) - 1.0) > 1e-3:
            raise StateError("human_state.base_orientation", f"must be a unit quaternion x, y, z, w, got {quat}")
        if not np.all(np.isfinite(s)):
            raise StateError("human_state.position", "has NaN or infinite values")
        try:
            return self.hm.configuration(p, quat, s, list(joint_names) if len(joint_names) else None)
        except ExoEstimationError as exc:
            raise StateError("human_state.joint_names", str(exc)) from None

    def compute(self, base_position, base_orientation_xyzw, position, joint_names, t: float = 0.0) -> LinkPoses:
        """Link placements and tf edges of one state (see the module docstring)."""
        q = self.configuration(base_position, base_orientation_xyzw, position, joint_names)
        pin.framesForwardKinematics(self.model, self.data, q)
        oMf = self.data.oMf
        Ms = [oMf[f] for f in self._fid_list]
        pos = np.array([M.translation for M in Ms])
        rot = np.array([M.rotation for M in Ms])
        ip, ic = self._edge_idx[:, 0], self._edge_idx[:, 1]
        root = ip < 0
        Rp = rot[np.where(root, 0, ip)]
        Rp[root] = np.eye(3)
        tp = pos[np.where(root, 0, ip)]
        tp[root] = 0.0
        R = np.einsum("kji,kjl->kil", Rp, rot[ic])           # parent_R_child = Rp^T Rc
        et = np.einsum("kji,kj->ki", Rp, pos[ic] - tp)      # Rp^T (pc - pp)
        return LinkPoses(float(t), self.links, pos, rot, self.edges, et, quaternions_xyzw(R))

    def compute_state(self, state: dict) -> LinkPoses:
        """`compute` of an `exo_estimation.convert.human_state_from_msg` dict."""
        return self.compute(state["base_position"], state["base_orientation_xyzw"], state["position"],
                            state["joint_names"], state.get("t", 0.0))


def compose_world(poses: LinkPoses) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """{link: (rotation, translation) in the world} by composing the edges from `world` (what a tf
    listener does); for checking the published tree against `poses.position/rotation`."""
    out: dict[str, tuple[np.ndarray, np.ndarray]] = {WORLD_FRAME: (np.eye(3), np.zeros(3))}
    pending = list(range(len(poses.edges)))
    while pending:
        rest = []
        for k in pending:
            e = poses.edges[k]
            if e.parent not in out:
                rest.append(k)
                continue
            Rp, tp = out[e.parent]
            x, y, z, w = poses.edge_quaternion[k]
            Rc = pin.Quaternion(w, x, y, z).toRotationMatrix()
            out[e.child] = (Rp @ Rc, tp + Rp @ poses.edge_translation[k])
        if len(rest) == len(pending):
            raise StateError("tf", f"edges {[poses.edges[k].child for k in rest][:3]} are not connected to world")
        pending = rest
    return out

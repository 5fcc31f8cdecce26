"""Force arrows of link wrenches (exoskeleton support forces, estimated external wrenches).

A wrench k of an exo_msgs/LinkWrenches acts on link L_k: force f_k (N) in the link's axes (frame
"link") or the world's (frame "world"), about the link origin; with an application point p_k
(m, link frame) when the message carries one (PAEXO's bracelets and belt), else the origin.
The arrow starts at the point in the world, o_L + R_L p_k, and ends at start + s R f_k (frame
"link") or start + s f_k ("world"), s in m/N. Only the force is drawn (the torque part of an
external wrench estimate is not); forces under `min_force` N are omitted.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from exo_viz.errors import StateError


@dataclass(frozen=True)
class Arrows:
    """World-frame arrows: per wrench the link, start and end points (m), the force (N, world)."""

    links: tuple[str, ...]
    start: np.ndarray
    end: np.ndarray
    force: np.ndarray

    @staticmethod
    def empty() -> "Arrows":
        return Arrows((), np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 3)))

    def __len__(self) -> int:
        return len(self.links)


def wrench_arrows(poses, names, wrenches, frames, points=None, scale: float = 0.005,
                  min_force: float = 0.5) -> Arrows:
    """Arrows of K wrenches (names, (K, 6) [f; tau], frames, optional (K, 3) points) on `poses`
    (`link_frames.LinkPoses`); links that are not in the model raise StateError naming them."""
    W = np.asarray(wrenches, dtype=float).reshape(-1, 6)
    P = np.zeros((len(W), 3)) if points is None or len(points) == 0 else np.asarray(points, float).reshape(-1, 3)
    links, start, end, force = [], [], [], []
    for k, link in enumerate(names):
        try:
            i = poses.index(link)
        except ValueError:
            raise StateError("wrenches.link_names", f"unknown link '{link}'") from None
        R, o = poses.rotation[i], poses.position[i]
        f = W[k, :3]
        fw = f if frames[k] == "world" else R @ f
        if not np.all(np.isfinite(fw)) or np.linalg.norm(fw) < min_force:
            continue
        s = o + R @ P[k]
        links.append(link), start.append(s), end.append(s + scale * fw), force.append(fw)
    if not links:
        return Arrows.empty()
    return Arrows(tuple(links), np.array(start), np.array(end), np.array(force))

"""The subject as drawn: the latest state, torques, forces and game of a session, in one object that
the `human_viz` node and `exo view` both feed with messages (rclpy or rosbags objects alike).

Each `on_*` stores the latest sample only (a drawing never needs an older one); `poses()`,
`spheres()`, `support_arrows()`, `external_arrows()` compute what is drawn from the latest samples
when asked (at the drawing rate, not the message rate). Support forces: PAEXO's (`paexo/forces`,
its `wrenches`) and any other exoskeleton's (`exo/wrenches`, exo_msgs/LinkWrenches) together.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from exo_estimation import convert as C

from exo_viz.scene.effort import EffortMap, SphereStyle, joint_groups, spheres
from exo_viz.scene.forces import Arrows, wrench_arrows
from exo_viz.scene.link_frames import LinkTree


@dataclass
class Wrenches:
    names: tuple
    W: np.ndarray
    frames: tuple
    points: np.ndarray | None
    t: float


def wrenches_from_msg(msg) -> Wrenches:
    """exo_msgs/LinkWrenches (or PaexoForces: its `wrenches`) -> Wrenches."""
    lw = msg.wrenches if hasattr(msg, "f_rsrf") else msg
    names, W, frames = C.link_wrench_arrays_from_msg(lw)
    pts = C.arr(lw.application_points, 3) if hasattr(lw, "application_points") and len(lw.application_points) else None
    t = C.stamp_from_msg(lw.header.stamp) if hasattr(lw, "header") else 0.0
    return Wrenches(names, W, frames, pts if pts is not None and len(pts) == len(names) else None, t)


@dataclass
class SubjectScene:
    human_model: object
    style: SphereStyle = field(default_factory=SphereStyle)
    reference: object = None                 # scene.reference.NeReference (change mode)
    force_scale: float = 0.008            # m/N of the support arrows (PAEXO: ~40 N -> 0.32 m)
    external_scale: float = 0.001         # m/N of the external ones (a foot: ~300 N -> 0.3 m)
    min_force: float = 0.5

    def __post_init__(self):
        self.tree = LinkTree(self.human_model)
        self.groups = joint_groups(self.human_model)
        self.effort_map = EffortMap(self.groups)
        self.state = None          # human_state_from_msg dict
        self.torques = None        # (t, names, tau, session)
        self.efforts = None        # (G,) per-joint efforts of the latest torques
        self.effort_summary = None  # {t, whole_body, areas {name: value}}
        self.support: dict[str, Wrenches] = {}
        self.external: Wrenches | None = None
        self.target = None
        self.status = None
        self._poses = None

    # ----------------------------------------------------------------- inputs
    def on_state(self, msg) -> None:
        self.state = C.human_state_from_msg(msg)
        self._poses = None

    def on_torques(self, msg) -> None:
        names, tau = tuple(msg.joint_names), C.arr(msg.torque)
        self.efforts = self.effort_map.efforts(names, tau)
        self.torques = (C.stamp_from_msg(msg.header.stamp), names, tau, getattr(msg, "session", ""))

    def on_effort(self, msg) -> None:
        self.effort_summary = {"t": C.stamp_from_msg(msg.header.stamp), "whole_body": float(msg.whole_body),
                               "areas": dict(zip(msg.area_names, (float(v) for v in C.arr(msg.area_effort))))}

    def on_support(self, source: str, msg) -> None:
        self.support[source] = wrenches_from_msg(msg)

    def on_external(self, msg) -> None:
        self.external = wrenches_from_msg(msg)

    def on_target(self, msg) -> None:
        from exo_viz.convert import target_from_msg
        self.target = target_from_msg(msg)

    def on_status(self, msg) -> None:
        from exo_viz.convert import status_from_msg
        self.status = status_from_msg(msg)

    # ----------------------------------------------------------------- what is drawn
    @property
    def session(self) -> str:
        if self.torques is not None and self.torques[3]:
            return self.torques[3]
        return self.status["session"] if self.status else ""

    def poses(self):
        """LinkPoses of the latest state (None before the first); computed once per state."""
        if self._poses is None and self.state is not None:
            self._poses = self.tree.compute_state(self.state)
        return self._poses

    def reference_efforts(self) -> np.ndarray | None:
        if self.reference is None:
            return None
        return self.reference.for_block(self.status["block"] if self.status else 0)

    def spheres(self, mode: str | None = None):
        """The effort spheres of the latest torques (None before the first). `mode` overrides the
        style's ("effort" / "change"; "change" without a reference falls back to "effort")."""
        if self.efforts is None:
            return None
        style = self.style
        mode = mode or style.mode
        if mode == "change" and self.reference is None:
            mode = "effort"
        if mode != style.mode:
            style = SphereStyle(mode, style.effort_full_scale, style.change_full_scale, style.radius_min,
                                style.radius_max, style.alpha)
        return spheres(self.groups, self.efforts, style, self.reference_efforts() if mode == "change" else None)

    def _arrows(self, ws: list[Wrenches], scale: float) -> Arrows:
        poses = self.poses()
        if poses is None or not ws:
            return Arrows.empty()
        parts = [wrench_arrows(poses, w.names, w.W, w.frames, w.points, scale, self.min_force) for w in ws]
        parts = [p for p in parts if len(p)]
        if not parts:
            return Arrows.empty()
        return Arrows(sum((p.links for p in parts), ()), np.vstack([p.start for p in parts]),
                      np.vstack([p.end for p in parts]), np.vstack([p.force for p in parts]))

    def support_arrows(self) -> Arrows:
        return self._arrows(list(self.support.values()), self.force_scale)

    def external_arrows(self) -> Arrows:
        return self._arrows([self.external] if self.external is not None else [], self.external_scale)

"""The NE reference of the WE "change" mode: per block, the NE session's mean effort of each joint.

From an NE recording (joint_torques and game/status): each torque frame is assigned to the block
of the latest game status at or before its stamp (`exo_bag.analysis.effort.assign_blocks`: only
the START / REACH / HOLD phases of blocks >= 1 count); per block, e_J^NE(b) = the mean over the
block's frames of e_J = ||tau[J]|| (`effort.EffortMap`), and over all active frames for the
`overall` reference. A WE frame of block b is compared with e_J^NE(b), or with the overall mean
when the NE session had no block b (a shorter NE session, or a frame outside any block).

Decision (seed 003 Fig. 11 shows "the change in the joint effort for the same task performed in
the two sessions" without saying how frames are paired): the live WE effort of a frame against
the NE block mean (the same trials in the same order in both simulated sessions, but not at the
same instants).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from exo_viz.errors import NeReferenceError
from exo_viz.scene.effort import EffortMap


@dataclass(frozen=True)
class NeReference:
    """Per-joint NE efforts (N m): `overall` (G,), `per_block` {block: (G,)}."""

    joints: tuple[str, ...]
    overall: np.ndarray
    per_block: dict = field(default_factory=dict)
    source: str = ""

    def for_block(self, block: int) -> np.ndarray:
        return self.per_block.get(int(block), self.overall)


def reference_from_series(effort_map: EffortMap, stamps, joint_names, torque, status_stamps, status_block,
                          status_phase, status_session=None, source: str = "") -> NeReference:
    """The reference of one NE recording given as arrays (stamps in ns)."""
    from exo_bag.analysis.effort import StatusSeries, assign_blocks

    torque = np.asarray(torque, dtype=float).reshape(len(stamps), -1)
    if len(stamps) == 0:
        raise NeReferenceError("joint_torques", f"{source or 'the NE recording'} has no joint torques")
    e = np.array([effort_map.efforts(joint_names, row) for row in torque])
    if len(status_stamps):
        st = StatusSeries(np.asarray(status_stamps), list(status_session or [""] * len(status_stamps)),
                          np.asarray(status_block), np.asarray(status_phase))
        block, _ = assign_blocks(np.asarray(stamps, dtype=np.int64), st)
    else:
        block = np.zeros(len(stamps), dtype=int)
    active = block > 0
    overall = e[active].mean(axis=0) if active.any() else e.mean(axis=0)
    per_block = {int(b): e[block == b].mean(axis=0) for b in np.unique(block[active])}
    return NeReference(effort_map.names, overall, per_block, source)


def reference_from_bag(effort_map: EffortMap, path: str | Path, torques_topic: str = "joint_torques",
                       status_topic: str = "game/status") -> NeReference:
    """The reference of an NE bag (NeReferenceError naming the bag and what is missing)."""
    from exo_bag.errors import BagError
    from exo_bag.reader import BagReader

    try:
        reader = BagReader(path)
        stamps, rows, names = [], [], None
        st_t, st_b, st_p, st_s = [], [], [], []
        for m in reader.messages([torques_topic, status_topic]):
            msg = m.decode()
            t = int(msg.header.stamp.sec) * 10**9 + int(msg.header.stamp.nanosec) or m.timestamp
            if m.msgtype == "exo_msgs/msg/GameStatus":
                st_t.append(t), st_b.append(int(msg.block)), st_p.append(int(msg.phase)), st_s.append(msg.session)
                continue
            if names is None:
                names = tuple(msg.joint_names)
                session = getattr(msg, "session", "")
                if session and session != "NE":
                    raise NeReferenceError("reference_bag", f"{path} is a {session} session, not NE")
            stamps.append(t)
            rows.append(np.asarray(msg.torque, dtype=float))
    except BagError as exc:
        raise NeReferenceError("reference_bag", f"cannot read {path}: {exc}") from None
    if not stamps:
        raise NeReferenceError("reference_bag", f"{path} has no /{torques_topic.lstrip('/')} messages")
    return reference_from_series(effort_map, np.array(stamps), names, np.array(rows), np.array(st_t), np.array(st_b),
                                 np.array(st_p), st_s, source=str(path))

"""Joint effort per frame and per block (seed 003 §V, eq. 18-19), segmented by the game status.

Per frame k with joint torques tau_k in R^J (N m):
- whole-body effort  e_k^wb = ||tau_k||_2 over all joints (the norm behind eq. 18);
- area effort        e_k^A  = ||tau_k[A]||_2 over the joints of area A in {torso, left_arm,
  right_arm, left_leg, right_leg} (eq. 19a-c; the areas of seed 003 Fig. 3).
Per block (one subject, one session): the mean over the block's frames of e^wb, of e^A, and of
|tau_j| per joint (N m). Decision (seed 003 does not print the reduction over time): a block's
value is the time mean over its active frames; the inter-subject mean (eq. 18) is taken in
``stats``.

Segmentation: a torque frame belongs to the block/session of the latest GameStatus at or
before its stamp; frames while the phase is IDLE, BREAK or DONE, or block 0, are not in any
block (the overhead task is START -> REACH -> HOLD).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import AnalysisError

AREAS = ("torso", "left_arm", "right_arm", "left_leg", "right_leg")
PHASE_IDLE, PHASE_START, PHASE_REACH, PHASE_HOLD, PHASE_BREAK, PHASE_DONE = range(6)
ACTIVE_PHASES = frozenset({PHASE_START, PHASE_REACH, PHASE_HOLD})


def whole_body_norm(torque: np.ndarray) -> np.ndarray:
    """||tau_k||_2 per frame (N m) of an (N, J) torque array (seed 003 eq. 18)."""
    torque = np.asarray(torque, dtype=float)
    if torque.ndim != 2:
        raise AnalysisError(f"torque must be (frames, joints), got shape {torque.shape}")
    return np.linalg.norm(torque, axis=1)


def area_norms(torque: np.ndarray, body_area: list[str]) -> dict[str, np.ndarray]:
    """{area: ||tau_k[area]||_2 per frame} (N m), seed 003 eq. 19; one area label per joint."""
    torque = np.asarray(torque, dtype=float)
    if torque.ndim != 2 or torque.shape[1] != len(body_area):
        raise AnalysisError(f"body_area has {len(body_area)} labels for torque of shape {torque.shape}")
    labels = np.asarray(body_area)
    unknown = sorted(set(body_area) - set(AREAS))
    if unknown:
        raise AnalysisError(f"body_area labels {unknown} are not among {AREAS}")
    return {a: np.linalg.norm(torque[:, labels == a], axis=1) for a in AREAS if np.any(labels == a)}


@dataclass
class TorqueSeries:
    """Joint torques of one recording: stamps (ns), joint names, area per joint, (N, J) torques."""

    stamps: np.ndarray
    joint_names: list[str]
    body_area: list[str]
    torque: np.ndarray
    session: list[str] = field(default_factory=list)  # per frame ("" when unknown)

    def __post_init__(self):
        self.stamps = np.asarray(self.stamps, dtype=np.int64)
        self.torque = np.asarray(self.torque, dtype=float).reshape(len(self.stamps), len(self.joint_names))
        if len(self.body_area) != len(self.joint_names):
            raise AnalysisError(f"body_area has {len(self.body_area)} entries for {len(self.joint_names)} joints")
        if not self.session:
            self.session = [""] * len(self.stamps)


@dataclass
class StatusSeries:
    """Game status changes: stamps (ns), session, block, phase (GameStatus fields)."""

    stamps: np.ndarray
    session: list[str]
    block: np.ndarray
    phase: np.ndarray

    def __post_init__(self):
        self.stamps = np.asarray(self.stamps, dtype=np.int64)
        self.block = np.asarray(self.block, dtype=int)
        self.phase = np.asarray(self.phase, dtype=int)
        order = np.argsort(self.stamps, kind="stable")
        self.stamps, self.block, self.phase = self.stamps[order], self.block[order], self.phase[order]
        self.session = [self.session[i] for i in order]


def assign_blocks(stamps: np.ndarray, status: StatusSeries) -> tuple[np.ndarray, list[str]]:
    """(block per frame, 0 = outside any block; session of the status) from the latest status."""
    stamps = np.asarray(stamps, dtype=np.int64)
    idx = np.searchsorted(status.stamps, stamps, side="right") - 1
    block = np.zeros(len(stamps), dtype=int)
    session = [""] * len(stamps)
    ok = idx >= 0
    active = np.zeros(len(stamps), dtype=bool)
    active[ok] = np.isin(status.phase[idx[ok]], list(ACTIVE_PHASES)) & (status.block[idx[ok]] > 0)
    block[active] = status.block[idx[active]]
    for k in np.flatnonzero(ok):
        session[k] = status.session[idx[k]]
    return block, session


@dataclass
class BlockEffort:
    """Effort of one block of one session (time means over its active frames, N m)."""

    session: str
    block: int
    n_frames: int
    whole_body: float
    area: dict[str, float]
    joint_abs: dict[str, float]


def block_efforts(series: TorqueSeries, status: StatusSeries, default_session: str = "") -> list[BlockEffort]:
    """Per (session, block): mean whole-body, per-area and per-joint |tau| effort.

    Session of a frame: the JointTorques ``session`` field, else the game status's, else
    ``default_session``; a frame without any is an ``AnalysisError`` (which field is missing).
    """
    if len(series.stamps) == 0:
        raise AnalysisError("no joint torque frames")
    blocks, status_session = assign_blocks(series.stamps, status)
    sessions = [s or g or default_session for s, g in zip(series.session, status_session)]
    wb = whole_body_norm(series.torque)
    areas = area_norms(series.torque, series.body_area)
    out: list[BlockEffort] = []
    keys = sorted({(sessions[k], int(blocks[k])) for k in np.flatnonzero(blocks > 0)})
    for sess, blk in keys:
        if not sess:
            raise AnalysisError(f"block {blk}: frames without a session (JointTorques.session, "
                                "GameStatus.session and bag metadata 'session' all empty)")
        m = (blocks == blk) & np.array([s == sess for s in sessions])
        out.append(BlockEffort(
            sess, blk, int(m.sum()), float(wb[m].mean()),
            {a: float(v[m].mean()) for a, v in areas.items()},
            {j: float(np.abs(series.torque[m, i]).mean()) for i, j in enumerate(series.joint_names)},
        ))
    return out

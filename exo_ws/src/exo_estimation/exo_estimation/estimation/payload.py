"""Known payload wrench (seed 003 §III: the 0.66 kg pointing tool held in the right hand).

A point mass m at `c` (link frame, m) rigidly attached to the link exerts on it the wrench
`F = -m (a_c - g)` (N) applied at c, i.e. `[F; c x F]` about the link origin, with a_c the
classical acceleration of the point. In link coordinates, with the link's spatial acceleration
`[a; omega_dot]` (Pinocchio `data.a`, LOCAL) and twist `[v; omega]`:
`a_c = a + omega x v + omega_dot x c + omega x (omega x c)`, and `g_link = R^T g`.
"""
from __future__ import annotations

import numpy as np

from exo_estimation.estimation.kinematics_terms import cross


def payload_wrench(mass: float, point: np.ndarray, R_world_link: np.ndarray, v_link: np.ndarray,
                   a_link: np.ndarray, gravity: np.ndarray) -> np.ndarray:
    """Wrench [N; N m] of the payload on its link, link frame, about the link origin."""
    c = np.asarray(point, dtype=float)
    w, vl = v_link[3:], v_link[:3]
    acc = a_link[:3] + cross(w, vl) + cross(a_link[3:], c) + cross(w, cross(w, c))
    F = -mass * (acc - R_world_link.T @ np.asarray(gravity, dtype=float))
    return np.concatenate([F, cross(c, F)])

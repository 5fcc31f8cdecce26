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
    """Wrench [N; N m] of the payload on its link, link frame, about the link origin (one frame of
    `payload_wrench_batch`)."""
    return payload_wrench_batch(mass, point, np.asarray(R_world_link)[None], np.asarray(v_link, dtype=float)[None],
                                np.asarray(a_link, dtype=float)[None], gravity)[0]


def payload_wrench_batch(mass: float, point: np.ndarray, R_world_link: np.ndarray, v_link: np.ndarray,
                         a_link: np.ndarray, gravity: np.ndarray) -> np.ndarray:
    """`payload_wrench` of F frames: `R_world_link` (F,3,3) world rotations of the link, `v_link`,
    `a_link` (F,6) its twist and spatial acceleration in link coordinates -> (F,6) wrenches, one
    numpy expression for the batch (the former per-frame Python-float arithmetic, same
    operation order)."""
    c = np.asarray(point, dtype=float)
    w, vl, al, ad = v_link[:, 3:], v_link[:, :3], a_link[:, :3], a_link[:, 3:]
    gl = np.asarray(R_world_link).transpose(0, 2, 1) @ np.asarray(gravity, dtype=float)
    wv, adc, wwc = cross(w, vl), cross(ad, c), cross(w, cross(w, c))
    F = -mass * (al + wv + adc + wwc - gl)
    return np.concatenate([F, cross(c, F)], axis=1)

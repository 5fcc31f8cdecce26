"""Known payload wrench (seed 003 §III: the 0.66 kg pointing tool held in the right hand).

A point mass m at `c` (link frame, m) rigidly attached to the link exerts on it the wrench
`F = -m (a_c - g)` (N) applied at c, i.e. `[F; c x F]` about the link origin, with a_c the
classical acceleration of the point. In link coordinates, with the link's spatial acceleration
`[a; omega_dot]` (Pinocchio `data.a`, LOCAL) and twist `[v; omega]`:
`a_c = a + omega x v + omega_dot x c + omega x (omega x c)`, and `g_link = R^T g`.
"""
from __future__ import annotations

import numpy as np



def _cx(a, b) -> tuple[float, float, float]:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def payload_wrench(mass: float, point: np.ndarray, R_world_link: np.ndarray, v_link: np.ndarray,
                   a_link: np.ndarray, gravity: np.ndarray) -> np.ndarray:
    """Wrench [N; N m] of the payload on its link, link frame, about the link origin.
    (3-vectors in Python floats: a dozen numpy calls on 3 elements cost more than the arithmetic.)"""
    c = np.asarray(point, dtype=float).tolist()
    v, a = np.asarray(v_link, dtype=float).tolist(), np.asarray(a_link, dtype=float).tolist()
    w, vl, al, ad = v[3:], v[:3], a[:3], a[3:]
    gl = (np.asarray(R_world_link).T @ np.asarray(gravity, dtype=float)).tolist()
    wv, adc, wwc = _cx(w, vl), _cx(ad, c), _cx(w, _cx(w, c))
    F = [-mass * (al[i] + wv[i] + adc[i] + wwc[i] - gl[i]) for i in range(3)]
    return np.array(F + list(_cx(c, F)))

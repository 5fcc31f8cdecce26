"""Compiled per-frame kinematic terms of `kinematics_terms.FrameKinematics` on the fast models
(a free flyer, then revolute joints about x, y or z: the IIT 48-DoF models).

After Pinocchio's pass of a frame (the base placement `H1` and the world joint Jacobian `J^T`),
the estimator needs each body's placement in its parent (`R_lp`, `p_lp`), in the world
(`oR`, `op`) and its twist in body coordinates (`v`). With numpy these are batched products of
small matrices (Rodrigues, pointer doubling over the tree, the support mask times the Jacobian):
~0.14 ms a frame in the live node (one frame a call, mostly call overhead), ~0.066 ms a frame in
chunks of 48 (`exo reestimate`). Here the same quantities come from one pass down the tree per
frame (parents have smaller indices in Pinocchio):

- ``R_lp = Rpl + sin q (Rpl K) + (1 - cos q) (Rpl K^2)`` (Rodrigues, K = [axis]x), ``p_lp = ppl``;
- ``oR_b = oR_p R_lp``, ``op_b = oR_p p_lp + op_p`` (the body b's parent p);
- the world-frame spatial velocity (linear part at the world origin) accumulates along the
  tree, ``V_b = V_p + nu_c J_c`` (c the joint's velocity column; the base: its six columns), and
  ``v_b = [oR_b^T (V_lin + omega x op_b); oR_b^T omega]``.

The numbers equal the numpy path's to rounding (the products are associated differently:
1e-13 relative, tested, with both paths against Pinocchio's `oMi`, `liMi` and `v` in
test_estimation_fast_paths.py). Measured (`FrameKinematics.update_batch`, this 2-core machine,
same process, alternated, 2026-12-17 ~17:55): one frame a call 143-183 us -> 30 us; chunks of 48
67 -> 21 us a frame (Pinocchio's own pass included in both); `Estimator.estimate` frame by frame
0.99 -> 0.80 ms.
"""
from __future__ import annotations

import numpy as np

from exo_estimation.numba_jit import NUMBA as _NUMBA, njit

_WARM: list = []


def available() -> bool:
    """True when the kernels are compiled."""
    return _NUMBA


@njit(cache=True, nogil=True)
def placements(Q, H1, iq, Rpl, RK, RK2, ppl, parent, R_lp, p_lp, oR, op):  # pragma: no cover - compiled
    """R_lp, p_lp (F, n, 3, 3), (F, n, 3) and oR, op (F, n + 1, 3, 3), (F, n + 1, 3) of F frames:
    Q (F, nq), H1 (F, 4, 4) the base placements; per joint k (body k + 1): iq its configuration
    index, Rpl, RK, RK2 (n, 3, 3), ppl (n, 3) its placement terms, parent[k] its parent body."""
    F, n = Q.shape[0], iq.shape[0]
    for f in range(F):
        for i in range(3):
            for j in range(3):
                oR[f, 0, i, j] = H1[f, i, j]
            op[f, 0, i] = H1[f, i, 3]
        for k in range(n):
            qk = Q[f, iq[k]]
            s, c1 = np.sin(qk), 1.0 - np.cos(qk)
            for i in range(3):
                for j in range(3):
                    R_lp[f, k, i, j] = Rpl[k, i, j] + s * RK[k, i, j] + c1 * RK2[k, i, j]
                p_lp[f, k, i] = ppl[k, i]
            p, b = parent[k], k + 1
            for i in range(3):
                t = op[f, p, i]
                for j in range(3):
                    r = 0.0
                    for l in range(3):
                        r += oR[f, p, i, l] * R_lp[f, k, l, j]
                    oR[f, b, i, j] = r
                    t += oR[f, p, i, j] * ppl[k, j]
                op[f, b, i] = t


@njit(cache=True, nogil=True)
def twists(NU, Jt, oR, op, parent, iv, v):  # pragma: no cover - compiled
    """v (F, n + 1, 6) the body twists [linear; angular] in body coordinates of F frames: NU (F, nv),
    Jt (F, nv, 6) the world joint Jacobians transposed (Pinocchio `data.J.T`), oR, op the world
    placements (`placements`), parent[k] / iv[k] body k + 1's parent and velocity column."""
    F, n = NU.shape[0], parent.shape[0]
    V = np.empty((n + 1, 6))
    for f in range(F):
        for r in range(6):
            t = 0.0
            for c in range(6):
                t += NU[f, c] * Jt[f, c, r]
            V[0, r] = t
        for k in range(n):
            p, c = parent[k], iv[k]
            nuc = NU[f, c]
            for r in range(6):
                V[k + 1, r] = V[p, r] + nuc * Jt[f, c, r]
        for b in range(n + 1):
            wx, wy, wz = V[b, 3], V[b, 4], V[b, 5]
            px, py, pz = op[f, b, 0], op[f, b, 1], op[f, b, 2]
            lx = V[b, 0] + (wy * pz - wz * py)
            ly = V[b, 1] + (wz * px - wx * pz)
            lz = V[b, 2] + (wx * py - wy * px)
            for j in range(3):
                v[f, b, j] = lx * oR[f, b, 0, j] + ly * oR[f, b, 1, j] + lz * oR[f, b, 2, j]
                v[f, b, 3 + j] = wx * oR[f, b, 0, j] + wy * oR[f, b, 1, j] + wz * oR[f, b, 2, j]


def warm_up() -> None:
    """Compile (or load from the disk cache) both kernels once per process, not on the first frame."""
    if _WARM or not _NUMBA:
        return
    F, n, nq, nv = 1, 2, 9, 8
    i64 = np.array([0, 0], dtype=np.int64)
    R = np.zeros((F, n, 3, 3))
    oR, op = np.zeros((F, n + 1, 3, 3)), np.zeros((F, n + 1, 3))
    placements(np.zeros((F, nq)), np.eye(4)[None].copy(), i64 + 7, np.zeros((n, 3, 3)), np.zeros((n, 3, 3)),
               np.zeros((n, 3, 3)), np.zeros((n, 3)), i64, R, np.zeros((F, n, 3)), oR, op)
    twists(np.zeros((F, nv)), np.zeros((F, nv, 6)), oR, op, i64, i64 + 6, np.zeros((F, n + 1, 6)))
    _WARM.append(True)

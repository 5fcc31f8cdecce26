"""Compiled solve of the masked normal equations of the velocity and acceleration solves.

`link_frames.MaskedNormalEquations` gives, for the joint columns s of the world angular
Jacobian rows `J_w` (3, nv) and the residual targets R (k, 3),

    G = (J_s^T J_s) .* C + mu I ,    g = sum over the 3 rows c of  J_s[c] .* (R^T W M_s)[c]

and the joint rates (or accelerations) are `G^-1 g`. With numpy that is two products, an
einsum and LAPACK's LU (`linalg.solve1`): ~70 us a solve on the 48 joints, mostly call
overhead, twice a frame (velocity, acceleration) in human_state. `masked_normal_solve` forms G
(its lower triangle) and g in loops and solves by Cholesky (G is symmetric positive definite:
a damped Gram matrix): ~30 us, measured in `benchmarks/bench_tracker.py`. The result equals the
numpy path to rounding (Cholesky instead of LU, a different summation order: relative
differences ~1e-15 on the tracker's systems, condition numbers ~1e2-1e3; tested to 1e-12).

A pivot that is not positive (a system that is not positive definite: not finite inputs, which
the solvers reject before) returns False, and the caller falls back on the numpy path, which
then gives what it always gave.
"""
from __future__ import annotations

import math

import numpy as np

from exo_estimation.numba_jit import NUMBA as _NUMBA, njit


def available() -> bool:
    """True when the kernel is compiled."""
    return _NUMBA


@njit(cache=True, nogil=True)
def masked_normal_solve(Jw, R, WM, C, mu, out):  # pragma: no cover - compiled
    """out (n,) <- G^-1 g (module docstring) for Jw (3, 6 + n), R (k, 3), WM (k, n), C (n, n);
    False when a Cholesky pivot is not positive (out is then undefined)."""
    k, n = WM.shape
    G = np.empty((n, n))
    g = np.zeros(n)
    for a in range(n):
        ja0, ja1, ja2 = Jw[0, 6 + a], Jw[1, 6 + a], Jw[2, 6 + a]
        for b in range(a + 1):
            G[a, b] = (ja0 * Jw[0, 6 + b] + ja1 * Jw[1, 6 + b] + ja2 * Jw[2, 6 + b]) * C[a, b]
        G[a, a] += mu
    for c in range(3):
        for a in range(n):
            t = 0.0
            for i in range(k):
                t += R[i, c] * WM[i, a]
            g[a] += Jw[c, 6 + a] * t
    for j in range(n):  # G = L L^T, L in the lower triangle of G
        d = G[j, j]
        for p in range(j):
            d -= G[j, p] * G[j, p]
        if not d > 0.0:
            return False
        d = math.sqrt(d)
        G[j, j] = d
        for i in range(j + 1, n):
            s = G[i, j]
            for p in range(j):
                s -= G[i, p] * G[j, p]
            G[i, j] = s / d
    for i in range(n):  # L y = g
        s = g[i]
        for p in range(i):
            s -= G[i, p] * out[p]
        out[i] = s / G[i, i]
    for i in range(n - 1, -1, -1):  # L^T x = y
        s = out[i]
        for p in range(i + 1, n):
            s -= G[p, i] * out[p]
        out[i] = s / G[i, i]
    return True


_WARM: list = []


def warm_up() -> None:
    """Compile (or load from the disk cache) the kernel once per process, not on the first frame.
    The Jacobian rows of the solvers are a view of Pinocchio's column-major `data.J`, so both
    layouts are compiled."""
    if _WARM or not _NUMBA:
        return
    out = np.empty(2)
    for Jw in (np.ones((6, 8))[3:6, :], np.asfortranarray(np.ones((6, 8)))[3:6, :], np.ones((3, 8))):
        masked_normal_solve(Jw, np.ones((1, 3)), np.ones((1, 2)), np.eye(2), 1.0, out)
    _WARM.append(True)

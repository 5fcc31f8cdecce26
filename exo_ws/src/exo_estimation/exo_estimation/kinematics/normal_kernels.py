"""Compiled solve of the masked normal equations of the velocity and acceleration solves.

`link_frames.MaskedNormalEquations` gives, for the joint columns s of the world angular
Jacobian rows `J_w` (3, nv) and the residual targets R (k, 3),

    G = (J_s^T J_s) .* C + mu I ,    g = sum over the 3 rows c of  J_s[c] .* (R^T W M_s)[c]

and the joint rates (or accelerations) are `G^-1 g`. With numpy that is two products, an
einsum and LAPACK's LU (`linalg.solve1`): ~70 us a solve on the 48 joints, mostly call
overhead, twice a frame (velocity, acceleration) in human_state. `masked_normal_solve` forms G
(its lower triangle) and g in loops and solves by Cholesky (G is symmetric positive definite:
a damped Gram matrix) with the Task 2 solver's kernels: ~30 us, measured in
`benchmarks/bench_tracker.py`. (Numba's disk cache does not see an edit of `task2_kernels`
from here: `tools/setup.sh` drops this module's cached code with that one's.) The result equals the
numpy path to rounding (Cholesky instead of LU, a different summation order: relative
differences ~1e-15 on the tracker's systems, condition numbers ~1e2-1e3; tested to 1e-12).

A pivot that is not positive (a system that is not positive definite: not finite inputs, which
the solvers reject before) returns False (an exactly zero one raises ZeroDivisionError in the
factorization), and the caller falls back on the numpy path, which then gives what it always
gave.
"""
from __future__ import annotations

import numpy as np

from exo_estimation.estimation import task2_kernels as _k
from exo_estimation.numba_jit import NUMBA as _NUMBA, njit


def available() -> bool:
    """True when the kernel is compiled."""
    return _NUMBA


@njit(cache=True, nogil=True)
def masked_normal_solve(Jw, R, WM, C, mu, out):  # pragma: no cover - compiled
    """out (n,) <- G^-1 g (module docstring) for Jw (3, 6 + n), R (k, 3), WM (k, n), C (n, n);
    False when a Cholesky pivot is not positive (out is then undefined). The factorization and
    the solve are the Task 2 solver's (`task2_kernels._cholesky`, `_cholesky_solve`)."""
    k, n = WM.shape
    G = np.empty((n, n))
    g = np.zeros((n, 1))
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
            g[a, 0] += Jw[c, 6 + a] * t
    _k._cholesky(G, n)
    for j in range(n):
        if not G[j, j] > 0.0:  # a pivot's square root of a negative (NaN) or zero
            return False
    _k._cholesky_solve(G, g, n, 1)
    for i in range(n):
        out[i] = g[i, 0]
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

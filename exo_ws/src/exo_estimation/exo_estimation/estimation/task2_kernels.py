"""Compiled inner loops of the Task 2 tree solver (`task2_tree.TreeTask2Solver`), with Numba.

The leaves-to-root elimination and the root-to-leaves back-substitution (mean and marginal
covariances) are a loop over the 66 bodies of small dense blocks (6..24 unknowns each). Batched
numpy runs them level by level (17 levels for the IIT models) at ~250 numpy calls per frame,
which made the loops ~60 % of the estimator's time. Here they run body by body in compiled code
on the same work buffer and index tables, with the same algebra (block solve by Cholesky, the
blocks being SPD information matrices; products; scatter-subtract into the parent), so the
results equal the numpy path to rounding (test_estimation_fast_paths.py). `available()` is False when Numba is missing or disabled
(``EXO_NO_NUMBA=1``): the solver then keeps its numpy loops.

The functions are compiled on first use and cached on disk (``cache=True``: ``__pycache__``
next to this file, or ``NUMBA_CACHE_DIR``); `tools/setup.sh` warms the cache once after the build
so that no node pays the compilation at start-up.
"""
from __future__ import annotations


import numpy as np

from exo_estimation.numba_jit import NUMBA as _NUMBA, njit


def available() -> bool:
    """True when the compiled loops can be used."""
    return _NUMBA


# Reassociation and contraction only (SIMD sums, FMA): never the no-NaN/no-inf assumptions, so a
# non-finite block still yields non-finite results (the solver reports them) instead of garbage.
_FAST = {"reassoc", "contract", "nsz"}

if _NUMBA:
    @njit(cache=True, nogil=True)
    def _cholesky(A, n):  # pragma: no cover - compiled
        """In place: the lower Cholesky factor of the SPD block A[:n, :n] (upper part unused)."""
        for j in range(n):
            s = A[j, j]
            for k in range(j):
                s -= A[j, k] * A[j, k]
            d = np.sqrt(s)
            A[j, j] = d
            for i in range(j + 1, n):
                s = A[i, j]
                for k in range(j):
                    s -= A[i, k] * A[j, k]
                A[i, j] = s / d

    @njit(cache=True, nogil=True, fastmath=_FAST)
    def _cholesky_solve(C, B, n, ncol):  # pragma: no cover - compiled
        """In place: B[:n, :ncol] <- (C C^T)^-1 B with C the lower factor of `_cholesky` (row
        operations on contiguous rows of B, which the compiler vectorizes)."""
        for i in range(n):
            for k in range(i):
                c = C[i, k]
                for j in range(ncol):
                    B[i, j] -= c * B[k, j]
            d = 1.0 / C[i, i]
            for j in range(ncol):
                B[i, j] *= d
        for i in range(n - 1, -1, -1):
            for k in range(i + 1, n):
                c = C[k, i]
                for j in range(ncol):
                    B[i, j] -= c * B[k, j]
            d = 1.0 / C[i, i]
            for j in range(ncol):
                B[i, j] *= d

    @njit(cache=True, nogil=True, fastmath=_FAST)
    def _cholesky_inverse(C, Li, n, Y):  # pragma: no cover - compiled
        """Li[:n, :n] <- (C C^T)^-1 = Y^T Y with Y = C^-1 (lower triangular, in the work array Y),
        from the lower factor C of `_cholesky`: n^3 / 3 multiply-adds, where solving for the n
        columns of the identity (`_cholesky_solve`) takes n^3. Row operations on contiguous
        rows, as `_cholesky_solve`; Li is filled whole (symmetric). Measured 2026-12-17 (both
        compiled in one process, alternated): a 12 x 12 block 0.94 -> 0.70 us, 18 x 18 2.1 ->
        1.6 us, 24 x 24 equal (3.0 us); with the mirrored Sigma of `back_substitute_var`, the whole
        `task2_frames.solve_frames` with variances 0.308 -> 0.283 ms a frame (960 frames of the
        simulated session, results within 2e-15 relative). The same products ordered by columns
        (Y[k, i] Y[k, j] summed over k) were slower than the identity solve: 1.07 us at 12 x 12."""
        for i in range(n):
            for j in range(i + 1):
                Y[i, j] = 0.0
            Y[i, i] = 1.0
            for k in range(i):
                c = C[i, k]
                for j in range(k + 1):
                    Y[i, j] -= c * Y[k, j]
            d = 1.0 / C[i, i]
            for j in range(i + 1):
                Y[i, j] *= d
        for i in range(n):
            for j in range(i + 1):
                Li[i, j] = 0.0
        for k in range(n):
            for i in range(k + 1):
                a = Y[k, i]
                for j in range(i + 1):
                    Li[i, j] += a * Y[k, j]
        for i in range(n):
            for j in range(i):
                Li[j, i] = Li[i, j]

    @njit(cache=True, nogil=True, fastmath=_FAST)
    def eliminate(Z, oL, oB, m, order, gsize, upd_flat, need_sig, Li_all, sol_all, want_var):  # pragma: no cover
        """Leaves-to-root elimination. For each body b (in `order`, children before parents),
        with its group's information block L_b (gsize[b] square, at Z[oL + b m m]) and its coupling
        block [Lbp | eta] (gsize[b] x 13, at Z[oB + (b-1) m 13]): sol = L_b^-1 [Lbp | eta] (by
        Cholesky: L_b is SPD), Z[upd_flat[b-1]] -= Lbp^T sol (the parent's 12 coupled columns
        and eta). Keeps sol (and L_b^-1 with `want_var`, for the bodies whose covariance the
        torque variances need: `need_sig`) per body for the back-substitution."""
        C = np.empty((m, m))
        Y = np.empty((m, m))
        rhs = np.empty((m, 13))
        upd = np.empty((12, 13))
        for ii in range(order.shape[0]):
            b = order[ii]
            ml = gsize[b]
            k = b - 1
            base = oL + b * m * m
            for i in range(ml):
                for j in range(i + 1):
                    C[i, j] = Z[base + i * m + j]
            base = oB + k * m * 13
            for i in range(ml):
                for j in range(13):
                    rhs[i, j] = Z[base + i * 13 + j]
                    sol_all[b, i, j] = rhs[i, j]
            _cholesky(C, ml)
            _cholesky_solve(C, sol_all[b], ml, 13)
            if want_var and need_sig[b]:
                _cholesky_inverse(C, Li_all[b], ml, Y)
            sol = sol_all[b]
            for r in range(12):
                for c in range(13):
                    upd[r, c] = 0.0
            for i in range(ml):
                for r in range(12):
                    a = rhs[i, r]
                    for c in range(13):
                        upd[r, c] += a * sol[i, c]
            for r in range(12):
                for c in range(13):
                    Z[upd_flat[k, r, c]] -= upd[r, c]

    @njit(cache=True, nogil=True, fastmath=_FAST)
    def back_substitute_var(SXf, m, order, gsize, sx_flat, need_sig, Li_all, sol_all):  # pragma: no cover
        """Root-to-leaves: [Sigma_b | x_b] = [L_b^-1 + G S_p G^T | sol_eta - G x_p] with
        G = sol[:, :12] and [S_p | x_p] the parent's 12 coupled rows (gathered by sx_flat).
        SXf holds (nb, m, m+1) flat, the root's block filled by the caller."""
        w = m + 1
        Sp = np.empty((12, 13))
        GS = np.empty((m, 13))
        for ii in range(order.shape[0] - 1, -1, -1):
            b = order[ii]
            ml = gsize[b]
            k = b - 1
            for r in range(12):
                for c in range(13):
                    Sp[r, c] = SXf[sx_flat[k, r, c]]
            sol = sol_all[b]
            for i in range(ml):
                for c in range(13):
                    GS[i, c] = 0.0
                for r in range(12):
                    a = sol[i, r]
                    for c in range(13):
                        GS[i, c] += a * Sp[r, c]
            base = b * m * w
            for i in range(ml):
                SXf[base + i * w + m] = sol_all[b, i, 12] - GS[i, 12]
            if need_sig[b]:  # symmetric: the lower triangle, mirrored
                for i in range(ml):
                    for j in range(i + 1):
                        s = Li_all[b, i, j]
                        for r in range(12):
                            s += GS[i, r] * sol_all[b, j, r]
                        SXf[base + i * w + j] = s
                        SXf[base + j * w + i] = s

    @njit(cache=True, nogil=True)
    def back_substitute_mean(xf, m, order, gsize, x_flat, sol_all):  # pragma: no cover
        """Root-to-leaves mean only: x_b = sol_eta - G x_p (xf: (nb, m) flat, root filled)."""
        for ii in range(order.shape[0] - 1, -1, -1):
            b = order[ii]
            ml = gsize[b]
            k = b - 1
            for i in range(ml):
                s = sol_all[b, i, 12]
                for j in range(12):
                    s -= sol_all[b, i, j] * xf[x_flat[k, j]]
                xf[b * m + i] = s


def warm_up() -> None:
    """Compile (or load from the cache) every kernel on a tiny problem."""
    if not _NUMBA:
        return
    m = 12
    Z = np.zeros(2 * m * m + m * 13 + m)
    Z[:2 * m * m].reshape(2, m, m)[:] = np.eye(m)
    order = np.array([1], dtype=np.int64)
    gsize = np.array([m, m], dtype=np.int64)
    upd = (np.arange(12 * 13, dtype=np.int64) % (m * m)).reshape(1, 12, 13)
    Li_all, sol_all = np.zeros((2, m, m)), np.zeros((2, m, 13))
    need = np.array([True, True])
    eliminate(Z, 0, 2 * m * m, m, order, gsize, upd, need, Li_all, sol_all, True)
    eliminate(Z, 0, 2 * m * m, m, order, gsize, upd, need, Li_all, sol_all, False)
    SXf = np.zeros(2 * m * (m + 1))
    sx = (np.arange(12 * 13, dtype=np.int64) % (m * (m + 1))).reshape(1, 12, 13)
    back_substitute_var(SXf, m, order, gsize, sx, need, Li_all, sol_all)
    back_substitute_mean(np.zeros(2 * m), m, order, gsize, np.arange(12, dtype=np.int64).reshape(1, 12), sol_all)

"""Compiled inner loop of the segment IK (`ik.SegmentIK`): one bounded fit per articulation.

The IK (ik.py) fits the articulations from the pelvis outwards; each one has 1-3 revolute
joints and a 3x3 target, so the work is ~22 tiny nonlinear least-squares problems per frame,
which numpy would spend in call overhead. These functions are written in the subset of Python
that Numba compiles (`@njit(cache=True)`: compiled on first use and cached on disk next to this
file; `tools/setup.sh` warms the cache); with Numba missing or disabled (``EXO_NO_NUMBA=1``)
the same functions run as plain Python (slow, identical results: tested).

Notation per articulation a (child link c, parent link p, joints 1..k, k <= 3):

    R_rel(s) = PRE Exp(u_1 s_1) MID_2 Exp(u_2 s_2) MID_3 Exp(u_3 s_3) POST          (p -> c)
    e(s)     = log3( R_rel(s)^T T ),   T = R_p,fit^T R_c*                           (rad, link c)
    F(s)     = sum_i w_i e_i^2 ,   lower <= s <= upper
    de/ds_j  = -Jr^-1(-e) b_j ,    b_j = (Exp(u_j s_j) MID_j+1 ... POST)^T u_j     (local axis of joint j)

Bounded Levenberg-Marquardt with an active set (a joint on a bound whose gradient pushes
outwards is held), Marquardt scaling, a step accepted only if it lowers F (else lambda x 10);
the curvature is Gauss-Newton's `A^T W A` until a step is not below half the previous one, then
F's exact Hessian (central differences of the exact gradient, 2k extra residuals) when it is
positive definite on the free joints: with the residuals of real recordings (tens of degrees
where the model cannot follow) Gauss-Newton alone converges only linearly (36 iterations on a
forearm 90 deg off, 5 with the exact Hessian); converged when the largest step is below `tol`. Start: the warm start (clipped); then, on a cold start or
when the warm start's optimum is on a bound, not converged or costs more than `restart_cost`
(a possibly wrong basin), also the two Euler-angle decompositions of T in the chain's axis order
(the missing axes appended; clipped): the lowest optimum is kept (the warm start on ties).
"""
from __future__ import annotations

import math

import numpy as np

from exo_estimation.numba_jit import NUMBA as _NUMBA, njit


def available() -> bool:
    """True when the kernels are compiled."""
    return _NUMBA


@njit(cache=True, nogil=True)
def _exp_axis(u, t, out):  # pragma: no cover - compiled
    """out <- Exp(u t) (Rodrigues) for a unit axis u."""
    c, s = math.cos(t), math.sin(t)
    v = 1.0 - c
    x, y, z = u[0], u[1], u[2]
    out[0, 0] = c + x * x * v
    out[0, 1] = x * y * v - z * s
    out[0, 2] = x * z * v + y * s
    out[1, 0] = y * x * v + z * s
    out[1, 1] = c + y * y * v
    out[1, 2] = y * z * v - x * s
    out[2, 0] = z * x * v - y * s
    out[2, 1] = z * y * v + x * s
    out[2, 2] = c + z * z * v


@njit(cache=True, nogil=True)
def _mul(A, B, out):  # pragma: no cover - compiled
    for i in range(3):
        for j in range(3):
            out[i, j] = A[i, 0] * B[0, j] + A[i, 1] * B[1, j] + A[i, 2] * B[2, j]


@njit(cache=True, nogil=True)
def _tmul(A, B, out):  # pragma: no cover - compiled
    """out <- A^T B."""
    for i in range(3):
        for j in range(3):
            out[i, j] = A[0, i] * B[0, j] + A[1, i] * B[1, j] + A[2, i] * B[2, j]


@njit(cache=True, nogil=True)
def _log3(R, out):  # pragma: no cover - compiled
    """out <- log3(R) (rad), robust near 0 and pi."""
    tr = R[0, 0] + R[1, 1] + R[2, 2]
    c = min(1.0, max(-1.0, 0.5 * (tr - 1.0)))
    t = math.acos(c)
    wx, wy, wz = R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]
    if t < 1e-6:
        f = 0.5 + t * t / 12.0
        out[0], out[1], out[2] = f * wx, f * wy, f * wz
    elif t < math.pi - 1e-4:
        f = t / (2.0 * math.sin(t))
        out[0], out[1], out[2] = f * wx, f * wy, f * wz
    else:  # near pi: the axis from the symmetric part
        d = 1.0 - c
        ax = math.sqrt(max(0.0, (R[0, 0] - c) / d))
        ay = math.sqrt(max(0.0, (R[1, 1] - c) / d))
        az = math.sqrt(max(0.0, (R[2, 2] - c) / d))
        if ax >= ay and ax >= az:
            ay = math.copysign(ay, R[0, 1] + R[1, 0])
            az = math.copysign(az, R[0, 2] + R[2, 0])
            if wx < 0.0:
                ax, ay, az = -ax, -ay, -az
        elif ay >= az:
            ax = math.copysign(ax, R[0, 1] + R[1, 0])
            az = math.copysign(az, R[1, 2] + R[2, 1])
            if wy < 0.0:
                ax, ay, az = -ax, -ay, -az
        else:
            ax = math.copysign(ax, R[0, 2] + R[2, 0])
            ay = math.copysign(ay, R[1, 2] + R[2, 1])
            if wz < 0.0:
                ax, ay, az = -ax, -ay, -az
        n = math.sqrt(ax * ax + ay * ay + az * az)
        out[0], out[1], out[2] = t * ax / n, t * ay / n, t * az / n


@njit(cache=True, nogil=True)
def _relative(a, s, j0, k, pre, mid, post, axes, R_out, B, tmp, tmp2):  # pragma: no cover - compiled
    """R_out <- R_rel(s) of articulation a; B[j] <- local axis b_j (child frame) of joint j."""
    # suffix products S_j = Exp(u_j s_j) MID_{j+1} ... POST, from the last joint back
    for r in range(3):
        for c in range(3):
            tmp[r, c] = post[a, r, c]
    for jj in range(k - 1, -1, -1):
        if jj < k - 1:
            _mul(mid[a, jj + 1], tmp, tmp2)
            for r in range(3):
                for c in range(3):
                    tmp[r, c] = tmp2[r, c]
        _exp_axis(axes[a, jj], s[j0 + jj], tmp2)
        # S_j = Exp(u_j s_j) * (MID... POST): tmp currently holds MID_{j+1} ... POST
        _mul(tmp2, tmp, R_out)
        # b_j = S_j^T u_j
        for r in range(3):
            B[jj, r] = R_out[0, r] * axes[a, jj, 0] + R_out[1, r] * axes[a, jj, 1] + R_out[2, r] * axes[a, jj, 2]
        for r in range(3):
            for c in range(3):
                tmp[r, c] = R_out[r, c]
    _mul(pre[a], tmp, R_out)


@njit(cache=True, nogil=True)
def _residual(a, s, j0, k, pre, mid, post, axes, T, w, Rr, B, e, tmp, tmp2, tmp3):  # pragma: no cover - compiled
    """e <- log3(R_rel^T T), returns F = sum w e^2 (Rr <- R_rel, B <- local axes)."""
    _relative(a, s, j0, k, pre, mid, post, axes, Rr, B, tmp, tmp2)
    _tmul(Rr, T, tmp3)
    _log3(tmp3, e)
    return w[a, 0] * e[0] * e[0] + w[a, 1] * e[1] * e[1] + w[a, 2] * e[2] * e[2]


@njit(cache=True, nogil=True)
def _euler(T, i, j, kk, out):  # pragma: no cover - compiled
    """out[0:3] <- angles (a, b, c) with T = R_i(a) R_j(b) R_kk(c), first branch; (i, j, kk) a permutation."""
    sign = 1.0 if (j - i) % 3 == 1 else -1.0
    b = math.asin(min(1.0, max(-1.0, sign * T[i, kk])))
    out[0] = math.atan2(-sign * T[j, kk], T[kk, kk])
    out[1] = b
    out[2] = math.atan2(-sign * T[i, j], T[i, i])


@njit(cache=True, nogil=True)
def _wrap(t):  # pragma: no cover - compiled
    return (t + math.pi) % (2.0 * math.pi) - math.pi


@njit(cache=True, nogil=True)
def _solve_small(M, r, k, out):  # pragma: no cover - compiled
    """out[:k] <- M[:k, :k]^-1 r[:k] by Gaussian elimination with partial pivoting (k <= 3; M, r overwritten)."""
    for c in range(k):
        piv = c
        for i in range(c + 1, k):
            if abs(M[i, c]) > abs(M[piv, c]):
                piv = i
        if piv != c:
            for j in range(k):
                M[c, j], M[piv, j] = M[piv, j], M[c, j]
            r[c], r[piv] = r[piv], r[c]
        d = M[c, c]
        if d == 0.0:
            d = 1e-300
        for i in range(c + 1, k):
            f = M[i, c] / d
            for j in range(c, k):
                M[i, j] -= f * M[c, j]
            r[i] -= f * r[c]
    for c in range(k - 1, -1, -1):
        v = r[c]
        for j in range(c + 1, k):
            v -= M[c, j] * out[j]
        d = M[c, c]
        out[c] = v / (d if d != 0.0 else 1e-300)


@njit(cache=True, nogil=True)
def _gradient(a, k, e, B, w, A, g):  # pragma: no cover - compiled
    """A <- Jr^-1(-e) b_j (columns), g <- A^T W e (= -grad F / 2)."""
    t2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2]
    t = math.sqrt(t2)
    if t < 1e-4:
        cc = 1.0 / 12.0 + t2 / 720.0
    else:
        cc = 1.0 / t2 - (1.0 + math.cos(t)) / (2.0 * t * math.sin(t))
    for jj in range(k):
        bx, by, bz = B[jj, 0], B[jj, 1], B[jj, 2]
        c1x, c1y, c1z = e[1] * bz - e[2] * by, e[2] * bx - e[0] * bz, e[0] * by - e[1] * bx
        c2x, c2y, c2z = e[1] * c1z - e[2] * c1y, e[2] * c1x - e[0] * c1z, e[0] * c1y - e[1] * c1x
        A[0, jj] = bx - 0.5 * c1x + cc * c2x
        A[1, jj] = by - 0.5 * c1y + cc * c2y
        A[2, jj] = bz - 0.5 * c1z + cc * c2z
    for p in range(k):
        g[p] = w[a, 0] * A[0, p] * e[0] + w[a, 1] * A[1, p] * e[1] + w[a, 2] * A[2, p] * e[2]


@njit(cache=True, nogil=True)
def _positive_definite(M, k):  # pragma: no cover - compiled
    """True when the symmetric M[:k, :k] is positive definite (Cholesky pivots > 0)."""
    L = np.zeros((3, 3))
    for j in range(k):
        d = M[j, j]
        for q in range(j):
            d -= L[j, q] * L[j, q]
        if d <= 1e-14:
            return False
        L[j, j] = math.sqrt(d)
        for i in range(j + 1, k):
            v = M[i, j]
            for q in range(j):
                v -= L[i, q] * L[j, q]
            L[i, j] = v / L[j, j]
    return True


@njit(cache=True, nogil=True)
def _lm(a, s, j0, k, lo, hi, pre, mid, post, axes, T, w, max_iter, tol, ws, vs):  # pragma: no cover - compiled
    """Bounded LM on the k angles s[j0:j0+k] (in place). Returns (F, iterations, converged).
    `ws` (10, 3, 3) and `vs` (8, 3): work buffers."""
    Rr, B, tmp, tmp2, tmp3, H, A, M = ws[0], ws[1], ws[3], ws[4], ws[5], ws[6], ws[7], ws[8]
    e, g, r, ds, old, snew = vs[0], vs[1], vs[2], vs[3], vs[4], vs[5]
    held = vs[6]
    for jj in range(k):
        s[j0 + jj] = min(hi[j0 + jj], max(lo[j0 + jj], s[j0 + jj]))
    F = _residual(a, s, j0, k, pre, mid, post, axes, T, w, Rr, B, e, tmp, tmp2, tmp3)
    lam = 1e-6
    it = 0
    converged = F < 1e-30
    newton = False     # Gauss-Newton until it converges slowly (a step not below half the last one)
    last_step = 1e300
    while it < max_iter and not converged:
        it += 1
        # gradient g = A^T W e (A = Jr^-1(-e) b_j); active set: a joint on a bound whose gradient
        # pushes outwards is held (step 0)
        _gradient(a, k, e, B, w, A, g)
        nfree = 0
        for p in range(k):
            sp = s[j0 + p]
            held[p] = 1.0 if ((sp <= lo[j0 + p] and g[p] < 0.0) or (sp >= hi[j0 + p] and g[p] > 0.0)) else 0.0
            if held[p] == 0.0:
                nfree += 1
        for p in range(k):
            for q in range(k):
                H[p, q] = w[a, 0] * A[0, p] * A[0, q] + w[a, 1] * A[1, p] * A[1, q] + w[a, 2] * A[2, p] * A[2, q]
        # curvature of F/2 on the free joints: Gauss-Newton's A^T W A, or, once Gauss-Newton
        # converges slowly, the exact one (central differences of g) when positive definite there
        h = 1e-6
        for q in range(k):
            old[q] = s[j0 + q]
        for q in range(k):
            if held[q] > 0.0 or not newton:
                continue
            s[j0 + q] = old[q] + h
            _residual(a, s, j0, k, pre, mid, post, axes, T, w, Rr, B, vs[7], tmp, tmp2, tmp3)
            _gradient(a, k, vs[7], B, w, ws[9], r)
            s[j0 + q] = old[q] - h
            _residual(a, s, j0, k, pre, mid, post, axes, T, w, Rr, B, vs[7], tmp, tmp2, tmp3)
            _gradient(a, k, vs[7], B, w, ws[9], snew)
            s[j0 + q] = old[q]
            for p in range(k):
                M[p, q] = -(r[p] - snew[p]) / (2.0 * h)
        if nfree > 0 and newton:
            # the free block, packed, symmetrized, checked
            F2 = ws[9]
            ip = 0
            for p in range(k):
                if held[p] > 0.0:
                    continue
                iq = 0
                for q in range(k):
                    if held[q] > 0.0:
                        continue
                    F2[ip, iq] = 0.5 * (M[p, q] + M[q, p])
                    iq += 1
                ip += 1
            if _positive_definite(F2, nfree):
                for p in range(k):
                    for q in range(k):
                        if held[p] == 0.0 and held[q] == 0.0:
                            H[p, q] = 0.5 * (M[p, q] + M[q, p])
        if newton:
            _residual(a, s, j0, k, pre, mid, post, axes, T, w, Rr, B, e, tmp, tmp2, tmp3)  # restore B, e at s
        for p in range(k):
            if held[p] > 0.0:
                for q in range(k):
                    M[p, q] = 0.0
                M[p, p] = 1.0
                r[p] = 0.0
            else:
                for q in range(k):
                    M[p, q] = 0.0 if held[q] > 0.0 else H[p, q]
                M[p, p] += lam * abs(H[p, p]) + 1e-12
                r[p] = g[p]
        _solve_small(M, r, k, ds)
        step = 0.0
        for p in range(k):
            v = min(hi[j0 + p], max(lo[j0 + p], s[j0 + p] + ds[p]))
            snew[p] = v
            step = max(step, abs(v - s[j0 + p]))
        for p in range(k):
            old[p] = s[j0 + p]
            s[j0 + p] = snew[p]
        Fn = _residual(a, s, j0, k, pre, mid, post, axes, T, w, Rr, B, e, tmp, tmp2, tmp3)
        if Fn <= F:
            F = Fn
            lam = max(lam * 0.1, 1e-12)
            if step < tol or F < 1e-30:
                converged = True
            if step > 0.5 * last_step:
                newton = True
            last_step = step
        else:
            for p in range(k):
                s[j0 + p] = old[p]
            F = _residual(a, s, j0, k, pre, mid, post, axes, T, w, Rr, B, e, tmp, tmp2, tmp3)
            lam *= 10.0
            if step < tol or lam > 1e12:  # no descent within the tolerance: a stationary point
                converged = True
    return F, it, converged


@njit(cache=True, nogil=True)
def solve_tree(targets, R_base, parent, j0s, ks, pre, mid, post, axes, euler, w, lo, hi, s,
               max_iter, tol, cold, restart_cost, R_fit, res, wres, iters, conv):  # pragma: no cover - compiled
    """Fit the articulations in order (parents first), in place on `s`.

    targets (m, 3, 3): measured link orientations R_c* (world) of the articulations' child links;
    parent[a]: articulation whose child is a's parent link (-1: the base, orientation R_base);
    j0s[a], ks[a]: first joint index and count; pre/mid/post/axes: the chain (module docstring);
    euler[a, 0:3]: coordinate axis index of each joint (-1: not a coordinate axis, no Euler start);
    w (m, 3) weights; lo/hi bounds; the Euler starts are tried when `cold` (no previous solution),
    or when the warm start's optimum is on a bound, not converged or costs more than `restart_cost`. Outputs: R_fit (m, 3, 3) fitted child rotations (world),
    res (m,) |e| rad, wres (m,) sqrt(F / max w) rad (the fitted components), iters (m, 2): LM iterations of the kept start and of
    all starts, conv (m,)."""
    m = targets.shape[0]
    ws = np.zeros((10, 3, 3))
    vs = np.zeros((8, 3))
    T = np.zeros((3, 3))
    eul = np.zeros(3)
    best = np.zeros(3)
    for a in range(m):
        j0, k = j0s[a], ks[a]
        Rp = R_base if parent[a] < 0 else R_fit[parent[a]]
        _tmul(Rp, targets[a], T)
        F, it, ok = _lm(a, s, j0, k, lo, hi, pre, mid, post, axes, T, w, max_iter, tol, ws, vs)
        total_it = it
        kept_it = it
        bound = False
        for jj in range(k):
            if s[j0 + jj] <= lo[j0 + jj] or s[j0 + jj] >= hi[j0 + jj]:
                bound = True
        if euler[a, 0] >= 0 and F > 1e-12 and (cold or bound or not ok or F > restart_cost):
            # Euler starts: the chain's axes, the missing ones appended in cyclic order
            i0 = euler[a, 0]
            i1 = euler[a, 1] if k > 1 else (i0 + 1) % 3
            i2 = euler[a, 2] if k > 2 else 3 - i0 - i1
            # T expressed between the first joint frame and the last (PRE, POST identity when euler is set)
            _euler(T, i0, i1, i2, eul)
            best_F = F
            for jj in range(k):
                best[jj] = s[j0 + jj]
            for branch in range(2):
                if branch == 1:
                    eul[0] = _wrap(eul[0] + math.pi)
                    eul[1] = _wrap(math.pi - eul[1])
                    eul[2] = _wrap(eul[2] + math.pi)
                for jj in range(k):
                    s[j0 + jj] = eul[jj]
                F2, it2, ok2 = _lm(a, s, j0, k, lo, hi, pre, mid, post, axes, T, w, max_iter, tol, ws, vs)
                total_it += it2
                if F2 < best_F - 1e-12 * (1.0 + best_F):
                    best_F, ok, kept_it = F2, ok2, it2
                    for jj in range(k):
                        best[jj] = s[j0 + jj]
            for jj in range(k):
                s[j0 + jj] = best[jj]
            F = best_F
        # fitted child rotation and residuals
        Rr, B, tmp, tmp2 = ws[0], ws[1], ws[3], ws[4]
        _relative(a, s, j0, k, pre, mid, post, axes, Rr, B, tmp, tmp2)
        _mul(Rp, Rr, R_fit[a])
        _tmul(R_fit[a], targets[a], tmp)
        e = vs[7]
        _log3(tmp, e)
        res[a] = math.sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2])
        wres[a] = math.sqrt(F / max(w[a, 0], max(w[a, 1], w[a, 2])))
        iters[a, 0] = kept_it
        iters[a, 1] = total_it
        conv[a] = ok


@njit(cache=True, nogil=True)
def _quat_to_matrix(q, out):  # pragma: no cover - compiled
    """out <- rotation of the quaternion q (x, y, z, w), normalized."""
    x, y, z, w = q[0], q[1], q[2], q[3]
    n = x * x + y * y + z * z + w * w
    x, y, z, w = x / math.sqrt(n), y / math.sqrt(n), z / math.sqrt(n), w / math.sqrt(n)
    out[0, 0] = 1.0 - 2.0 * (y * y + z * z)
    out[0, 1] = 2.0 * (x * y - z * w)
    out[0, 2] = 2.0 * (x * z + y * w)
    out[1, 0] = 2.0 * (x * y + z * w)
    out[1, 1] = 1.0 - 2.0 * (x * x + z * z)
    out[1, 2] = 2.0 * (y * z - x * w)
    out[2, 0] = 2.0 * (x * z - y * w)
    out[2, 1] = 2.0 * (y * z + x * w)
    out[2, 2] = 1.0 - 2.0 * (x * x + y * y)


@njit(cache=True, nogil=True)
def _matrix_to_quat(R, out):  # pragma: no cover - compiled
    """out <- (x, y, z, w) of a rotation matrix (Shepperd), w >= 0."""
    tr = R[0, 0] + R[1, 1] + R[2, 2]
    if tr > 0.0:
        t = math.sqrt(tr + 1.0) * 2.0
        w, x, y, z = 0.25 * t, (R[2, 1] - R[1, 2]) / t, (R[0, 2] - R[2, 0]) / t, (R[1, 0] - R[0, 1]) / t
    elif R[0, 0] > R[1, 1] and R[0, 0] > R[2, 2]:
        t = math.sqrt(1.0 + R[0, 0] - R[1, 1] - R[2, 2]) * 2.0
        w, x, y, z = (R[2, 1] - R[1, 2]) / t, 0.25 * t, (R[0, 1] + R[1, 0]) / t, (R[0, 2] + R[2, 0]) / t
    elif R[1, 1] > R[2, 2]:
        t = math.sqrt(1.0 + R[1, 1] - R[0, 0] - R[2, 2]) * 2.0
        w, x, y, z = (R[0, 2] - R[2, 0]) / t, (R[0, 1] + R[1, 0]) / t, 0.25 * t, (R[1, 2] + R[2, 1]) / t
    else:
        t = math.sqrt(1.0 + R[2, 2] - R[0, 0] - R[1, 1]) * 2.0
        w, x, y, z = (R[1, 0] - R[0, 1]) / t, (R[0, 2] + R[2, 0]) / t, (R[1, 2] + R[2, 1]) / t, 0.25 * t
    if w < 0.0:
        w, x, y, z = -w, -x, -y, -z
    n = math.sqrt(w * w + x * x + y * y + z * z)
    out[0], out[1], out[2], out[3] = x / n, y / n, z / n, w / n


@njit(cache=True, nogil=True)
def solve_frame(quats, positions, has_positions, seg_R_link, base_index, fitted_rows, base_R_link, base_t_link,
                parent, j0s, ks, pre, mid, post, axes, euler, w, lo, hi, s, max_iter, tol, cold, restart_cost,
                dir_from, dir_to, dir_offset, q_base, R_fit, res, wres, iters, conv, direction):  # pragma: no cover
    """One frame: measured link rotations `R(quat) seg_R_link`, the base placement from the base
    link, `solve_tree`, and (with positions) each directed segment's angle to its measured child.
    Returns 0, or -(1 + index) of the first segment whose quaternion is not finite or has a
    norm below 0.5 (nothing solved then). q_base <- (p, quat xyzw) of the free flyer."""
    S = quats.shape[0]
    for k in range(S):
        n = 0.0
        for c in range(4):
            v = quats[k, c]
            if not math.isfinite(v):
                return -(1 + k)
            n += v * v
        if n < 0.25:
            return -(1 + k)
    Rm = np.empty((S, 3, 3))
    tmp = np.empty((3, 3))
    for k in range(S):
        _quat_to_matrix(quats[k], tmp)
        _mul(tmp, seg_R_link[k], Rm[k])
    m = fitted_rows.shape[0]
    targets = np.empty((m, 3, 3))
    for a in range(m):
        for r in range(3):
            for c in range(3):
                targets[a, r, c] = Rm[fitted_rows[a], r, c]
    # base: W_R_base = R_link base_R_link^T, p_base = p_link - W_R_base base_t_link
    Rl = Rm[base_index]
    Rb = np.empty((3, 3))
    for r in range(3):
        for c in range(3):
            Rb[r, c] = Rl[r, 0] * base_R_link[c, 0] + Rl[r, 1] * base_R_link[c, 1] + Rl[r, 2] * base_R_link[c, 2]
    for r in range(3):
        q_base[r] = positions[base_index, r] - (Rb[r, 0] * base_t_link[0] + Rb[r, 1] * base_t_link[1]
                                                + Rb[r, 2] * base_t_link[2])
    quat = np.empty(4)
    _matrix_to_quat(Rb, quat)
    for c in range(4):
        q_base[3 + c] = quat[c]
    R_base = np.empty((3, 3))
    for r in range(3):
        for c in range(3):
            R_base[r, c] = Rl[r, c]
    solve_tree(targets, R_base, parent, j0s, ks, pre, mid, post, axes, euler, w, lo, hi, s, max_iter, tol, cold,
               restart_cost, R_fit, res, wres, iters, conv)
    if has_positions:
        for d in range(dir_from.shape[0]):
            seg, child = dir_from[d], dir_to[d]
            Rs = Rl if seg == base_index else R_fit[_row_of(fitted_rows, seg)]
            ax = Rs[0, 0] * dir_offset[d, 0] + Rs[0, 1] * dir_offset[d, 1] + Rs[0, 2] * dir_offset[d, 2]
            ay = Rs[1, 0] * dir_offset[d, 0] + Rs[1, 1] * dir_offset[d, 1] + Rs[1, 2] * dir_offset[d, 2]
            az = Rs[2, 0] * dir_offset[d, 0] + Rs[2, 1] * dir_offset[d, 1] + Rs[2, 2] * dir_offset[d, 2]
            bx = positions[child, 0] - positions[seg, 0]
            by = positions[child, 1] - positions[seg, 1]
            bz = positions[child, 2] - positions[seg, 2]
            na = math.sqrt(ax * ax + ay * ay + az * az)
            nb = math.sqrt(bx * bx + by * by + bz * bz)
            if na == 0.0 or nb == 0.0 or not math.isfinite(nb):
                direction[d] = math.pi
            else:
                direction[d] = math.acos(min(1.0, max(-1.0, (ax * bx + ay * by + az * bz) / (na * nb))))
    return 0


@njit(cache=True, nogil=True)
def _row_of(rows, value):  # pragma: no cover - compiled
    for i in range(rows.shape[0]):
        if rows[i] == value:
            return i
    return -1


def warm_up() -> None:
    """Compile (or load from the cache) the kernels on a two-segment, one-joint problem."""
    one = np.eye(3)[None]
    i64 = lambda *v: np.array(v, dtype=np.int64)  # noqa: E731
    solve_frame(np.array([[0.0, 0, 0, 1], [0.0, 0, 0, 1]]), np.zeros((2, 3)), True, np.tile(np.eye(3), (2, 1, 1)),
                0, i64(1), np.eye(3), np.zeros(3), i64(-1), i64(0), i64(1), one.copy(), np.tile(np.eye(3), (1, 3, 1, 1)),
                one.copy(), np.array([[[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]]), np.array([[0, -1, -1]], dtype=np.int64),
                np.ones((1, 3)), np.array([-1.0]), np.array([1.0]), np.zeros(1), 10, 1e-9, True, 1e-2, i64(0), i64(1),
                np.array([[0.0, 0, 1]]), np.zeros(7), np.zeros((1, 3, 3)), np.zeros(1), np.zeros(1),
                np.zeros((1, 2), dtype=np.int64), np.zeros(1, dtype=np.bool_), np.zeros(1))

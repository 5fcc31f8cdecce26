"""Compiled Task 2 of whole frames (`task2_tree.TreeTask2Solver.solve_batch`), with Numba.

The tree solver's numpy assembly (`TreeTask2Solver.solve_batch` without kernels) works on the
padded (N_B, m, m) information blocks (m = 24 for the IIT models, most groups 12 wide) with ~60
numpy calls per frame, and a batch of frames multiplies that work buffer (346 kB per frame):
measured on a 60 Hz session, batching the numpy assembly over 32 frames made it *slower* per
frame (memory bound), and it was ~60 % of `Estimator.estimate`. Here each frame is assembled body
by body in compiled code, touching only the used (gsize x gsize) blocks of one work buffer that
stays in cache, then eliminated and back-substituted by the loops of `task2_kernels` (unchanged),
and the posterior (torques, variances, f_ext, s_ddot) read out, all in one call per batch.

Per frame, with the notation of `task2_tree` (X*_k = [[R, 0], [[p]x R, R]] the child -> parent
force transform of joint k (R, p = `R_lp`, `p_lp`), X_k = X*_k^T, w = [omega x v; 0], weights
wm = 1/model_cov, wp = 1/prior_cov, W_k the acceleration equation's weight with s_ddot
marginalized):

    c_k  = w_c - X_k w_p + v_c x (S_k s_dot_k)              h_b = -I_b w_b + v_b x* I_b v_b
    a_f  = w_f + wp,   weff = wm a_f / (wm + a_f),   h'_b = h_b - (w_f y + wp mu) / a_f
    c'_k = c_k + S_k m_s,   m_s = (w_s dds + wp mu) / (w_s + wp)
    L_b  = L0_b + Jd_b^T diag(weff_b) Jd_b + sum_c [X_k^T W_k X_k on alpha_b, diag(weff_c) on f_c]
    eta_b = eta0_b + Jd_b^T (weff_b h'_b) + sum_c [weff_c h'_c on f_c, -X_k^T W_k c'_k on alpha_b]
            + W_(b-1) c'_(b-1) + sum_(IMUs on b) w_i H_i^T (y_i - b_i),  b_i = R_i^T omega x (omega x p_i)
    coupling of H_c with its parent: [-W_k X_k | Jd_c^T diag(weff_c) | eta_c]

with Jd_b = [-I_b | -X*_c ...] (the wrench balance of b in its group H_b = [alpha_b, f_c...]).
After the elimination: tau_k = S_k^T f_k, tau_var_k = S_k^T Sigma[f_k] S_k,
f_ext = (w_f y + wp mu - wm u) / (wm + a_f) with u_b = Jd_b x_b - h_b + f_b, and
s_ddot_k = m_s + wm S_k^T (alpha_c - X_k alpha_p - c'_k) / (wm |S_k|^2 + w_s + wp).
The results equal the numpy path to rounding (test_estimation_fast_paths.py); the root block is
inverted by Cholesky like the other blocks (an information block is SPD).

Compiled on first use and cached on disk like `task2_kernels` (``cache=True``); `tools/setup.sh`
warms both caches (`warm_up`) and drops them first when either file changed (Numba's cache of
this module does not notice an edit of the `task2_kernels` functions it inlines). `available()`
is False without Numba (``EXO_NO_NUMBA=1``).
"""
from __future__ import annotations

import numpy as np

from exo_estimation.estimation import task2_kernels as _k


def available() -> bool:
    """True when the compiled frames can be used (Numba present and enabled)."""
    return _k.available()


if _k.available():
    from exo_estimation.numba_jit import njit

    _FAST = _k._FAST

    @njit(cache=True, nogil=True, fastmath=_FAST)
    def _assemble(f, R_lp, p_lp, v, sd, dds, acc, Y, V, inertia, S, parent, slot, gsize, child_ptr, child_idx,
                  W_acc, L0, eta0, imu_bodies, imu_R, imu_p, imu_HT, wi, wm, wp, mu, w_sdd, a_s, m,
                  Z, Xs, WX, Wc, h, weff, hp, af, amf, cp, m_s, eta, bias):  # pragma: no cover - compiled
        """Fill the work buffer Z ([L | Lbp | eta_root], the layout of `task2_tree`) for frame f and
        keep the per-frame terms the posterior needs (X*, c', h, weff, a_f, a m, m_s)."""
        nb = v.shape[1]
        n = nb - 1
        K = imu_bodies.shape[0]
        wv = np.empty((nb, 3))
        Iv = np.empty(6)
        yb = np.empty(3)
        # --- model terms: X*_k, w_b = omega_b x v_b, h_b, c_k
        for k in range(n):
            p0, p1, p2 = p_lp[f, k, 0], p_lp[f, k, 1], p_lp[f, k, 2]
            for i in range(3):
                for j in range(3):
                    r = R_lp[f, k, i, j]
                    Xs[k, i, j] = r
                    Xs[k, i, j + 3] = 0.0
                    Xs[k, i + 3, j + 3] = r
            for j in range(3):
                r0, r1, r2 = R_lp[f, k, 0, j], R_lp[f, k, 1, j], R_lp[f, k, 2, j]
                Xs[k, 3, j] = -p2 * r1 + p1 * r2
                Xs[k, 4, j] = p2 * r0 - p0 * r2
                Xs[k, 5, j] = -p1 * r0 + p0 * r1
        for b in range(nb):
            vx, vy, vz, ox, oy, oz = v[f, b, 0], v[f, b, 1], v[f, b, 2], v[f, b, 3], v[f, b, 4], v[f, b, 5]
            wv[b, 0] = oy * vz - oz * vy
            wv[b, 1] = oz * vx - ox * vz
            wv[b, 2] = ox * vy - oy * vx
            for i in range(6):
                s = 0.0
                for j in range(6):
                    s += inertia[b, i, j] * v[f, b, j]
                Iv[i] = s
            h[b, 0] = oy * Iv[2] - oz * Iv[1]
            h[b, 1] = oz * Iv[0] - ox * Iv[2]
            h[b, 2] = ox * Iv[1] - oy * Iv[0]
            h[b, 3] = oy * Iv[5] - oz * Iv[4] + vy * Iv[2] - vz * Iv[1]
            h[b, 4] = oz * Iv[3] - ox * Iv[5] + vz * Iv[0] - vx * Iv[2]
            h[b, 5] = ox * Iv[4] - oy * Iv[3] + vx * Iv[1] - vy * Iv[0]
            for i in range(6):
                h[b, i] -= inertia[b, i, 0] * wv[b, 0] + inertia[b, i, 1] * wv[b, 1] + inertia[b, i, 2] * wv[b, 2]
        for k in range(n):
            c, pb = k + 1, parent[k]
            jl0, jl1, jl2 = S[k, 0] * sd[f, k], S[k, 1] * sd[f, k], S[k, 2] * sd[f, k]
            ja0, ja1, ja2 = S[k, 3] * sd[f, k], S[k, 4] * sd[f, k], S[k, 5] * sd[f, k]
            vx, vy, vz, ox, oy, oz = v[f, c, 0], v[f, c, 1], v[f, c, 2], v[f, c, 3], v[f, c, 4], v[f, c, 5]
            ml0 = oy * jl2 - oz * jl1 + vy * ja2 - vz * ja1
            ml1 = oz * jl0 - ox * jl2 + vz * ja0 - vx * ja2
            ml2 = ox * jl1 - oy * jl0 + vx * ja1 - vy * ja0
            for j in range(3):
                rw = wv[pb, 0] * R_lp[f, k, 0, j] + wv[pb, 1] * R_lp[f, k, 1, j] + wv[pb, 2] * R_lp[f, k, 2, j]
                cp[k, j] = wv[c, j] - rw
            cp[k, 0] += ml0
            cp[k, 1] += ml1
            cp[k, 2] += ml2
            cp[k, 3] = oy * ja2 - oz * ja1
            cp[k, 4] = oz * ja0 - ox * ja2
            cp[k, 5] = ox * ja1 - oy * ja0
        # --- f_ext and s_ddot integrated out
        for b in range(nb):
            for i in range(6):
                var = V[f, b, i]
                wf = 1.0 / var if np.isfinite(var) else 0.0
                a = wf + wp
                af[b, i] = a
                amf[b, i] = wf * Y[f, b, i] + wp * mu
                weff[b, i] = wm * a / (wm + a)
                hp[b, i] = h[b, i] - amf[b, i] / a
        for k in range(n):
            m_s[k] = (w_sdd * dds[f, k] + wp * mu) / a_s
            for i in range(6):
                cp[k, i] += S[k, i] * m_s[k]
        # W_k X_k and W_k c'_k of every joint
        for k in range(n):
            for i in range(6):
                s = 0.0
                for l in range(6):
                    s += W_acc[k, i, l] * cp[k, l]
                Wc[k, i] = s
                for j in range(6):
                    s = 0.0
                    for l in range(6):
                        s += W_acc[k, i, l] * Xs[k, j, l]
                    WX[k, i, j] = s
        # --- accelerometers: eta += w_i H_i^T (y_i - b_i)
        for b in range(nb):
            for i in range(m):
                eta[b, i] = eta0[b, i]
        for s_ in range(K):
            b = imu_bodies[s_]
            ox, oy, oz = v[f, b, 3], v[f, b, 4], v[f, b, 5]
            px, py, pz = imu_p[s_, 0], imu_p[s_, 1], imu_p[s_, 2]
            ax = oy * pz - oz * py
            ay = oz * px - ox * pz
            az = ox * py - oy * px
            cx = oy * az - oz * ay
            cy = oz * ax - ox * az
            cz = ox * ay - oy * ax
            for j in range(3):
                bj = cx * imu_R[s_, 0, j] + cy * imu_R[s_, 1, j] + cz * imu_R[s_, 2, j]
                bias[f, s_, j] = bj
                yb[j] = acc[f, s_, j] - bj
            w = wi[s_]
            for i in range(6):
                eta[b, i] += w * (imu_HT[s_, i, 0] * yb[0] + imu_HT[s_, i, 1] * yb[1] + imu_HT[s_, i, 2] * yb[2])
        # --- information blocks, body by body
        oB = nb * m * m
        Jd = np.zeros((6, m))
        JdTW = np.zeros((m, 6))
        for b in range(nb):
            g = gsize[b]
            base = b * m * m
            for r in range(6):
                for j in range(g):
                    Jd[r, j] = 0.0
                for j in range(6):
                    Jd[r, j] = -inertia[b, r, j]
            for cc in range(child_ptr[b], child_ptr[b + 1]):
                c = child_idx[cc]
                o = slot[c]
                for r in range(6):
                    for j in range(6):
                        Jd[r, o + j] = -Xs[c - 1, r, j]
            for i in range(g):
                for r in range(6):
                    JdTW[i, r] = Jd[r, i] * weff[b, r]
            for i in range(g):
                for j in range(g):
                    s = 0.0
                    for r in range(6):
                        s += JdTW[i, r] * Jd[r, j]
                    Z[base + i * m + j] = L0[b, i, j] + s
                s = 0.0
                for r in range(6):
                    s += JdTW[i, r] * hp[b, r]
                eta[b, i] += s
            for cc in range(child_ptr[b], child_ptr[b + 1]):
                c = child_idx[cc]
                k = c - 1
                o = slot[c]
                for i in range(6):
                    Z[base + (o + i) * m + o + i] += weff[c, i]
                    eta[b, o + i] += weff[c, i] * hp[c, i]
                for i in range(6):
                    s = 0.0
                    for l in range(6):
                        s += Xs[k, i, l] * Wc[k, l]
                    eta[b, i] -= s
                    for j in range(6):
                        s = 0.0
                        for l in range(6):
                            s += Xs[k, i, l] * WX[k, l, j]
                        Z[base + i * m + j] += s
            if b == 0:
                for i in range(g):
                    Z[oB + n * m * 13 + i] = eta[0, i]
                continue
            k = b - 1
            for i in range(6):
                eta[b, i] += Wc[k, i]
            bb = oB + k * m * 13
            for i in range(g):
                for j in range(6):
                    Z[bb + i * 13 + j] = -WX[k, i, j] if i < 6 else 0.0
                    Z[bb + i * 13 + 6 + j] = JdTW[i, j]
                Z[bb + i * 13 + 12] = eta[b, i]

    @njit(cache=True, nogil=True, fastmath=_FAST)
    def solve_frames(R_lp, p_lp, v, sd, dds, acc, Y, V, inertia, S, parent, slot, gsize, child_ptr, child_idx,
                     W_acc, L0, eta0, imu_bodies, imu_R, imu_p, imu_HT, wi, wm, wp, mu, w_sdd, a_s, den_s, m,
                     order, upd_flat, need_sig, sx_flat, x_flat, want_var,
                     tau, tau_var, alpha, fext, fj, sdd, bias, ok):  # pragma: no cover - compiled
        """Task 2 of every frame f of the batch (see the module docstring); outputs by frame:
        tau, tau_var (if `want_var`), alpha, fext, fj (joint wrenches), sdd, bias (the
        accelerometers' b_Y), ok (False: an information block is not positive definite)."""
        F, nb = v.shape[0], v.shape[1]
        n = nb - 1
        Z = np.empty(nb * m * m + n * m * 13 + m)
        Li_all = np.zeros((nb, m, m))
        sol_all = np.zeros((nb, m, 13))
        SXf = np.zeros(nb * m * (m + 1))
        xf = np.zeros(nb * m)
        Xs = np.empty((n, 6, 6))
        WX = np.empty((n, 6, 6))
        Wc = np.empty((n, 6))
        h = np.empty((nb, 6))
        weff = np.empty((nb, 6))
        hp = np.empty((nb, 6))
        af = np.empty((nb, 6))
        amf = np.empty((nb, 6))
        cp = np.empty((n, 6))
        m_s = np.empty(n)
        eta = np.empty((nb, m))
        C = np.empty((m, m))
        S0 = np.empty((m, m))
        Y0 = np.empty((m, m))
        w1 = m + 1
        oE = nb * m * m + n * m * 13
        for f in range(F):
            _assemble(f, R_lp, p_lp, v, sd, dds, acc, Y, V, inertia, S, parent, slot, gsize, child_ptr, child_idx,
                      W_acc, L0, eta0, imu_bodies, imu_R, imu_p, imu_HT, wi, wm, wp, mu, w_sdd, a_s, m,
                      Z, Xs, WX, Wc, h, weff, hp, af, amf, cp, m_s, eta, bias)
            _k.eliminate(Z, 0, nb * m * m, m, order, gsize, upd_flat, need_sig, Li_all, sol_all, want_var)
            # root group: Sigma_0 = L_0^-1 (Cholesky), x_0 = Sigma_0 eta_0
            g0 = gsize[0]
            for i in range(g0):
                for j in range(i + 1):
                    C[i, j] = Z[i * m + j]
            _k._cholesky(C, g0)
            _k._cholesky_inverse(C, S0, g0, Y0)
            for i in range(g0):
                s = 0.0
                for j in range(g0):
                    s += S0[i, j] * Z[oE + j]
                if want_var:
                    for j in range(g0):
                        SXf[i * w1 + j] = S0[i, j]
                    SXf[i * w1 + m] = s
                else:
                    xf[i] = s
            if want_var:
                _k.back_substitute_var(SXf, m, order, gsize, sx_flat, need_sig, Li_all, sol_all)
                for b in range(nb):
                    for i in range(gsize[b]):
                        xf[b * m + i] = SXf[b * m * w1 + i * w1 + m]
            else:
                _k.back_substitute_mean(xf, m, order, gsize, x_flat, sol_all)
            good = True
            for b in range(nb):
                for i in range(gsize[b]):
                    if not np.isfinite(xf[b * m + i]):
                        good = False
            ok[f] = good
            # --- posterior: joint wrenches and torques (+ variances), alpha, f_ext, s_ddot
            for k in range(n):
                c, pb = k + 1, parent[k]
                o = slot[c]
                s = 0.0
                for i in range(6):
                    fj[f, k, i] = xf[pb * m + o + i]
                    s += fj[f, k, i] * S[k, i]
                tau[f, k] = s
                if want_var:
                    base = pb * m * w1
                    s = 0.0
                    for i in range(6):
                        t = 0.0
                        for j in range(6):
                            t += SXf[base + (o + i) * w1 + o + j] * S[k, j]
                        s += S[k, i] * t
                    tau_var[f, k] = s
            for b in range(nb):
                for i in range(6):
                    alpha[f, b, i] = xf[b * m + i]
            for b in range(nb):
                for i in range(6):
                    u = -h[b, i]
                    for j in range(6):
                        u -= inertia[b, i, j] * alpha[f, b, j]
                    for cc in range(child_ptr[b], child_ptr[b + 1]):
                        c = child_idx[cc]
                        for j in range(6):
                            u -= Xs[c - 1, i, j] * fj[f, c - 1, j]
                    if b > 0:
                        u += fj[f, b - 1, i]
                    fext[f, b, i] = (amf[b, i] - wm * u) / (wm + af[b, i])
            for k in range(n):
                c, pb = k + 1, parent[k]
                s = 0.0
                for i in range(6):
                    xa = 0.0
                    for j in range(6):
                        xa += Xs[k, j, i] * alpha[f, pb, j]
                    s += S[k, i] * (alpha[f, c, i] - xa - cp[k, i])
                sdd[f, k] = m_s[k] + wm * s / den_s[k]


def warm_up() -> None:
    """Compile (or load from the cache) the kernel on a tiny tree (a base with one child)."""
    if not available():
        return
    nb, n, m, K, F = 2, 1, 12, 1, 1
    eye = np.tile(np.eye(6), (nb, 1, 1))
    R = np.tile(np.eye(3), (F, n, 1, 1))
    L0 = np.tile(np.eye(m), (nb, 1, 1))
    i64 = lambda *a: np.array(a, dtype=np.int64)  # noqa: E731
    out = (np.zeros((F, n)), np.zeros((F, n)), np.zeros((F, nb, 6)), np.zeros((F, nb, 6)), np.zeros((F, n, 6)),
           np.zeros((F, n)), np.zeros((F, K, 3)), np.zeros(F, dtype=np.bool_))
    upd = (np.arange(12 * 13, dtype=np.int64) % (m * m)).reshape(1, 12, 13)
    sx = (np.arange(12 * 13, dtype=np.int64) % (m * (m + 1))).reshape(1, 12, 13)
    for want_var in (True, False):
        solve_frames(R, np.zeros((F, n, 3)), np.zeros((F, nb, 6)), np.zeros((F, n)), np.zeros((F, n)),
                     np.zeros((F, K, 3)), np.zeros((F, nb, 6)), np.ones((F, nb, 6)), eye, np.ascontiguousarray(np.eye(6)[3:4]),
                     i64(0), i64(0, 6), i64(12, 6), i64(0, 1, 1), i64(1), eye[:n], L0, np.zeros((nb, m)),
                     i64(0), np.eye(3)[None], np.zeros((K, 3)), np.zeros((K, 6, 3)), np.ones(K),
                     1.0, 1.0, 0.0, 1.0, 1.0, np.ones(n), m, i64(1), upd, np.ones(nb, dtype=np.bool_), sx,
                     np.arange(12, dtype=np.int64).reshape(1, 12), want_var, *out)

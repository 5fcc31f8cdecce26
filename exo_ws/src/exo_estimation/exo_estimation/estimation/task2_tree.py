"""Task 2 MAP solved by exact block elimination along the kinematic tree (a multifrontal sparse
Cholesky with the fixed leaves-to-root ordering). Same problem and result as `task2.Task2Solver`
(seed 003 eq. 8, docs/models/estimator.md); this is the per-frame production solver.

Local variables first (exact Gaussian marginalization, elementwise, all bodies at once):
- f_ext_b appears only in the wrench balance of b (weight w = 1/model_cov, rows r = u_b + f_ext_b,
  u_b = f_b - I_b alpha_b - sum_c X*_c f_c - h_b), its measurement (weight w_f, mean y) and the
  prior (w_p, mu), all diagonal: with a = w_f + w_p, m = (w_f y + w_p mu) / a, integrating f_ext_b
  out leaves the wrench balance `u_b + m` with the diagonal weight w a / (w + a), and
  f_ext_b = (a m - w u_b) / (w + a) at the posterior mean.
- s_ddot_b appears only in the acceleration equation of b (g_b - S_b s, g_b = alpha_b - X_b alpha_p
  - c_b, weight w I6), its measurement (w_s, dds) and the prior: with a_s = w_s + w_p,
  m_s = (w_s dds + w_p mu) / a_s, integrating it out leaves `g_b - S_b m_s` with the constant weight
  W_b = w I6 - w^2 S_b S_b^T / (w |S_b|^2 + a_s), and s_ddot_b = m_s + w S_b^T g'_b / (w |S_b|^2 + a_s).
The marginals of the remaining variables (and the torque variances) are unchanged.

Grouping that makes every factor pairwise between a body and its parent: group H_b holds
`[alpha_b (6), f_c (6) for each child joint c of b]` (padded to a common size with inert
unit-information slots). Then
- the acceleration equation of body c couples H_c (alpha_c) with H_p (alpha_p),
- the wrench balance of body b couples H_b (alpha_b, the children's f_c) with H_p (f_b),
- the accelerometers and the prior are local to a group.
Information blocks Lambda_bb, Lambda_bp and vectors eta_b are assembled vectorized over bodies;
elimination runs level by level from the deepest bodies (batched over each level):
    K_b = Lambda_bb^-1 [Lambda_bp | eta_b],  Lambda_pp -= Lambda_bp^T K_b,  eta_p -= ...,
then back-substitution from the root, `x_b = K_b,eta - K_b,p x_p`, and (optionally) the marginal
covariances `Sigma_b = Lambda_bb^-1 + G_b Sigma_p G_b^T` (G_b = Lambda_bb^-1 Lambda_bp), from which
the torque variances `S_c^T Sigma[f_c] S_c` follow. No dense 924 x 924 matrix is formed.
"""
from __future__ import annotations

import numpy as np

from exo_estimation.errors import MeasurementError
from exo_estimation.estimation import task2_frames, task2_kernels
from exo_estimation.estimation.kinematics_terms import FrameKinematics, KinematicsBatch, skew
from exo_estimation.estimation.task2 import Task2Result, Task2Solver
from exo_estimation.linalg import inv as _inv
from exo_estimation.linalg import solve as _solve

A0, C0 = 0, 6  # offsets in a group: alpha, children's f


# a x b = (a b^T).ravel() @ _EPS (Levi-Civita as a (9,3) matrix: one product, no per-column work)
_EPS = np.zeros((9, 3))
for _i, _j, _k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
    _EPS[3 * _j + _k, _i], _EPS[3 * _k + _j, _i] = 1.0, -1.0


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise a x b for (..., N, 3) arrays (broadcast)."""
    ab = a[..., :, None] * b[..., None, :]
    return ab.reshape(ab.shape[:-2] + (9,)) @ _EPS


def _not_positive_definite() -> MeasurementError:
    return MeasurementError("task2", "the MAP information matrix is not positive definite "
                                     "(a zero or negative covariance?): no estimate for this frame")


class Task2BatchResult:
    """Posterior of F frames (`TreeTask2Solver.solve_batch`): `tau`, `tau_var` (F, n), `alpha`,
    `f_ext` (F, N_B, 6), `f` (F, n, 6), `s_ddot` (F, n), `ok` (F,) (False: not positive
    definite, no estimate), `imu_bias` (F, K, 3) (the accelerometers' b_Y, for
    `predicted_imu_batch`)."""

    __slots__ = ("tau", "tau_var", "alpha", "f_ext", "f", "s_ddot", "ok", "imu_bias")

    def __init__(self, **kw):
        for k, v in kw.items():
            setattr(self, k, v)

    def frame(self, k: int) -> Task2Result:
        """Frame k as a `Task2Result` (`d` the concatenated posterior mean)."""
        d = np.concatenate([self.alpha[k].ravel(), self.f_ext[k].ravel(), self.f[k].ravel(), self.s_ddot[k]])
        return Task2Result(d=d, tau=self.tau[k], tau_var=None if self.tau_var is None else self.tau_var[k],
                           alpha=self.alpha[k], f_ext=self.f_ext[k], f=self.f[k], s_ddot=self.s_ddot[k])


class TreeTask2Solver(Task2Solver):
    """Drop-in replacement of `Task2Solver.solve` (same arguments and `Task2Result`)."""

    def __init__(self, hm, imu_bodies, imu_R, imu_p, params):
        super().__init__(hm, imu_bodies, imu_R, imu_p, params)
        nb, n = self.nb, self.n
        par = self.parent  # (n,) parent body of body k+1
        children = [[] for _ in range(nb)]
        for k in range(n):
            children[par[k]].append(k + 1)
        self.m = m = C0 + 6 * max(len(c) for c in children)
        slot = np.zeros(nb, dtype=int)  # offset of f_b in its parent's group
        for b in range(nb):
            for j, c in enumerate(children[b]):
                slot[c] = C0 + 6 * j
        self.slot = slot
        depth = np.zeros(nb, dtype=int)
        for b in range(1, nb):
            depth[b] = depth[par[b - 1]] + 1
        self.levels = [np.flatnonzero(depth == d) for d in range(depth.max(), 0, -1)]
        gsize = C0 + 6 * np.array([len(c) for c in children])
        # the coupled variables of a child's parent: alpha_p (6) and the child's f slot (6)
        self.pidx = np.concatenate([np.tile(np.arange(6), (n, 1)), slot[1:, None] + np.arange(6)[None, :]], axis=1)
        self._plan = []
        oL, oB, oE = 0, nb * m * m, nb * m * m + n * m * 13
        for B in self.levels:
            P = par[B - 1]
            to_root = bool(np.all(P == 0))
            if not to_root and np.any(P == 0):
                raise AssertionError("a level mixes children of the base with others")
            pidx = self.pidx[B - 1]
            # flat positions (in the work buffer [L | Lbp | eta_base]) of the parent updates
            # upd (k, 12, 13): columns 0-11 -> L[P, pidx, pidx], column 12 -> eta_P[pidx] (the
            # 13th column of the parent's coupling block, or eta of the base)
            flat = np.zeros((len(B), 12, 13), dtype=np.int64)
            flat[:, :, :12] = oL + P[:, None, None] * m * m + pidx[:, :, None] * m + pidx[:, None, :]
            if to_root:
                flat[:, :, 12] = oE + pidx
            else:
                flat[:, :, 12] = oB + (P - 1)[:, None] * (m * 13) + pidx * 13 + 12
            flat = flat.ravel()
            unique = len(np.unique(flat)) == len(flat)
            ml = int(gsize[B].max())
            # the parents' (alpha_p, f_b) entries of the back-substitution, flat in x (nb*m)
            xflat = P[:, None] * m + pidx
            # with variances: [Sigma_p | x_p] rows pidx, columns (pidx, m), flat in SX (nb,m,m+1)
            sxflat = (P[:, None, None] * m * (m + 1) + pidx[:, :, None] * (m + 1)
                      + np.concatenate([pidx, np.full((len(B), 1), m)], axis=1)[:, None, :])
            need_sig = bool(np.any(gsize[B] > C0))  # leaves' covariances are never used
            self._plan.append((B, B - 1, P, ml, pidx, unique, flat, xflat, (sxflat, need_sig)))
        self._zsize = nb * m * m + n * m * 13 + m
        # per-body tables of the compiled loops (task2_kernels): the same plan, body by body
        self._gsize = np.ascontiguousarray(gsize, dtype=np.int64)
        self._order = np.ascontiguousarray(np.concatenate(self.levels), dtype=np.int64)
        self._upd_flat = np.zeros((n, 12, 13), dtype=np.int64)
        self._sx_flat = np.zeros((n, 12, 13), dtype=np.int64)
        self._x_flat = np.zeros((n, 12), dtype=np.int64)
        for B, k, _, _, _, _, flat, xflat, (sxflat, _) in self._plan:
            self._upd_flat[k] = flat.reshape(len(B), 12, 13)
            self._sx_flat[k] = sxflat
            self._x_flat[k] = xflat
        self._need_sig = self._gsize > C0
        # children of each body in slot order (CSR), for the compiled frames (task2_frames)
        self._child_ptr = np.zeros(nb + 1, dtype=np.int64)
        self._child_ptr[1:] = np.cumsum([len(c) for c in children])
        self._child_idx = np.array([c for cs in children for c in cs], dtype=np.int64)
        self._Li_all = np.zeros((nb, m, m))
        self._sol_all = np.zeros((nb, m, 13))
        self.use_kernels = task2_kernels.available()
        P = params
        wm = 1.0 / P.model_cov
        wp = 1.0 / P.prior_cov
        self.wm, self.wp, self.mu = wm, wp, P.prior_mean
        # s_ddot marginalized: constant weight of the acceleration equation, (n,6,6)
        a_s = 1.0 / P.joint_acc_cov + wp
        self._as = a_s
        self._den_s = wm * np.sum(self.S * self.S, axis=1) + a_s  # (n,)
        self.W_acc = wm * np.eye(6)[None] - (wm * wm) * self.S[:, :, None] * self.S[:, None, :] / self._den_s[:, None, None]
        # constant information: prior, inert padding, acceleration equation on alpha_b
        L0 = np.zeros((nb, m, m))
        used = np.zeros((nb, m), dtype=bool)
        used[:, :C0] = True
        for b in range(nb):
            used[b, C0:C0 + 6 * len(children[b])] = True
        self.used = used
        idx = np.arange(m)
        L0[:, idx, idx] = np.where(used, wp, 1.0)
        L0[1:, A0:A0 + 6, A0:A0 + 6] += self.W_acc
        self.L0 = L0
        self.eta0 = np.where(used, P.prior_mean * wp, 0.0)
        # positions of the f_b slot diagonals in L (flat): the wrench balance of b adds its weight there
        self._slot_diag = (par[:, None] * m * m + (slot[1:, None] + np.arange(6)) * (m + 1)).ravel()
        # dynamics Jacobian of body b in H_b: [-I_b | -X*_c ...] (X* filled per frame)
        Jd0 = np.zeros((nb, 6, m))
        Jd0[:, :, A0:A0 + 6] = -self.inertia
        self.Jd0 = Jd0
        self.child_cols = slot[1:, None] + np.arange(6)[None, :]  # (n,6)
        self._jd_flat = (par[:, None, None] * 6 * m + np.arange(6)[None, :, None] * m
                         + self.child_cols[:, None, :]).ravel()
        self._f_flat = (par[:, None] * m + self.child_cols).ravel()  # f_c inside x (nb*m)
        mm1 = m * (m + 1)
        self._fx_flat = (par[:, None] * mm1 + self.child_cols * (m + 1) + m).ravel()  # f_c in SX
        self._fvar_sx = (par[:, None, None] * mm1 + self.child_cols[:, :, None] * (m + 1) + self.child_cols[:, None, :])
        # accelerometers: H^T H and H^T per IMU on the alpha block
        H = np.array([np.hstack([self.imu_R[s].T, -self.imu_R[s].T @ skew(self.imu_p[s])]) for s in range(self.K)])
        self.imu_H = H.reshape(-1, 3, 6)
        self.imu_HtH = np.einsum("kji,kjl->kil", self.imu_H, self.imu_H) if self.K else np.zeros((0, 6, 6))
        self.w_imu = 1.0 / P.accelerometer_cov
        self.w_sdd = 1.0 / P.joint_acc_cov
        # incidence matrices: parent of each child body, body of each IMU (scatter-add as a matmul)
        self._Pinc = np.zeros((nb, n))
        self._Pinc[par, np.arange(n)] = 1.0
        self._Iinc = np.zeros((nb, self.K))
        self._Iinc[self.imu_bodies, np.arange(self.K)] = 1.0
        self._imu_HtH_flat = self.imu_HtH.reshape(self.K, 36)
        self._imu_HT = np.ascontiguousarray(self.imu_H.transpose(0, 2, 1))
        self._S_row = self.S[:, None, :].copy()
        self._S_col = self.S[:, :, None].copy()
        self._L0_imu: dict = {}  # L0 with the accelerometer information, per imu_weight pattern
        # fused cross products of `model_terms`: left operands gathered from v (nb,6), right ones
        # from [v | vJ | Iv] (flattened); blocks: omega x v_lin (nb), omega x vJ_lin, v_lin x vJ_ang,
        # omega x vJ_ang (n each), omega x (Iv)_f, omega x (Iv)_t, v_lin x (Iv)_f (nb each)
        bi, ci = np.arange(nb), np.arange(1, nb)
        lin, ang = np.arange(3), np.arange(3, 6)
        oV, oJ, oI = 0, 6 * nb, 6 * nb + 6 * n
        kk = np.arange(n)
        left = [bi[:, None] * 6 + ang, ci[:, None] * 6 + ang, ci[:, None] * 6 + lin, ci[:, None] * 6 + ang,
                bi[:, None] * 6 + ang, bi[:, None] * 6 + ang, bi[:, None] * 6 + lin]
        right = [oV + bi[:, None] * 6 + lin, oJ + kk[:, None] * 6 + lin, oJ + kk[:, None] * 6 + ang,
                 oJ + kk[:, None] * 6 + ang, oI + bi[:, None] * 6 + lin, oI + bi[:, None] * 6 + ang,
                 oI + bi[:, None] * 6 + lin]
        self._cl = np.concatenate(left)
        self._cr = np.concatenate(right)

    def _base_information(self, wi: np.ndarray) -> np.ndarray:
        """L0 plus the accelerometers' information (w_i H^T H on the alpha blocks), cached per
        weight pattern (it only changes when an IMU is missing)."""
        key = wi.tobytes()
        L0 = self._L0_imu.get(key)
        if L0 is None:
            L0 = self.L0.copy()
            if self.K:
                L0[:, A0:A0 + 6, A0:A0 + 6] += (self._Iinc @ (wi[:, None] * self._imu_HtH_flat)).reshape(self.nb, 6, 6)
            if len(self._L0_imu) > 16:
                self._L0_imu.clear()
            self._L0_imu[key] = L0
        return L0

    def imu_prediction_bias(self, kin: FrameKinematics) -> np.ndarray:
        """b_Y of the accelerometers: R_s^T omega x (omega x p_s), (K,3) m/s^2."""
        bias = self.imu_prediction_bias_batch(kin.v[None])[0]
        self._bias_of = (kin, getattr(kin, "stamp", None), bias)
        return bias

    def imu_prediction_bias_batch(self, v: np.ndarray) -> np.ndarray:
        """The same for F frames of body twists `v` (F, N_B, 6): (F, K, 3)."""
        om = v[:, self.imu_bodies, 3:]
        cc = _cross(om, _cross(om, self.imu_p))
        return (cc[..., None, :] @ self.imu_R)[..., 0, :]

    def predicted_imu(self, kin: FrameKinematics, alpha: np.ndarray) -> np.ndarray:
        """Accelerometer readings implied by the estimated proper accelerations, (K,3) (the bias
        of the last `solve` is reused when `kin` has not been updated since)."""
        hit = getattr(self, "_bias_of", None)
        if hit is not None and hit[0] is kin and hit[1] is not None and hit[1] == getattr(kin, "stamp", None):
            bias = hit[2]
        else:
            bias = self.imu_prediction_bias(kin)
        return self.predicted_imu_batch(alpha[None], bias[None])[0]

    def predicted_imu_batch(self, alpha: np.ndarray, bias: np.ndarray) -> np.ndarray:
        """`predicted_imu` of F frames: `alpha` (F, N_B, 6), `bias` (F, K, 3) from
        `imu_prediction_bias_batch` (or `Task2BatchResult.imu_bias`): (F, K, 3)."""
        a = alpha[:, self.imu_bodies]
        lin = a[..., :3] - _cross(self.imu_p, a[..., 3:])
        return (lin[..., None, :] @ self.imu_R)[..., 0, :] + bias

    def model_terms(self, kin: FrameKinematics, sd: np.ndarray):
        """`Task2Solver.model_terms` (same X, X*, c_acc, h) with the eight cross products in one
        product and X = X*^T."""
        kb = KinematicsBatch(kin.R_lp[None], kin.p_lp[None], kin.v[None], kin.oR[None], kin.op[None])
        return tuple(x[0] for x in self.model_terms_batch(kb, sd[None]))

    def model_terms_batch(self, kb: KinematicsBatch, sd: np.ndarray):
        """`model_terms` of F frames (`kb`, `sd` (F, n)): X, X* (F, n, 6, 6), c_acc (F, n, 6),
        h (F, N_B, 6)."""
        nb, n = self.nb, self.n
        F = len(sd)
        R = kb.R_lp
        Xs = np.zeros((F, n, 6, 6))
        Xs[..., :3, :3] = R
        Xs[..., 3:, 3:] = R
        Xs[..., 3:, :3] = skew(kb.p_lp) @ R
        X = Xs.transpose(0, 1, 3, 2)
        v = kb.v
        vJ = self.S * sd[:, :, None]
        Iv = (self.inertia @ v[..., None])[..., 0]
        cr = _cross(v.reshape(F, -1)[:, self._cl],
                    np.concatenate([v.reshape(F, -1), vJ.reshape(F, -1), Iv.reshape(F, -1)], axis=1)[:, self._cr])
        o = 0
        wv = cr[:, o:o + nb]; o += nb
        mc_l = cr[:, o:o + n] + cr[:, o + n:o + 2 * n]
        mc_a = cr[:, o + 2 * n:o + 3 * n]; o += 3 * n
        fc_f = cr[:, o:o + nb]
        fc_t = cr[:, o + nb:o + 2 * nb] + cr[:, o + 2 * nb:o + 3 * nb]
        # c_acc = w_b - X_b w_p + v_b x (S s_dot), w = [omega x v; 0]: X w_p = [R^T (omega x v)_p; 0]
        c_acc = np.empty((F, n, 6))
        c_acc[..., :3] = wv[:, 1:] - (wv[:, self.parent][..., None, :] @ R)[..., 0, :] + mc_l
        c_acc[..., 3:] = mc_a
        # h = -I_b w_b + v_b x* I_b v_b
        h = np.empty((F, nb, 6))
        h[..., :3] = fc_f
        h[..., 3:] = fc_t
        h -= (self.inertia[:, :, :3] @ wv[..., None])[..., 0]
        return X, Xs, c_acc, h

    def solve(self, kin: FrameKinematics, sd, dds, imu_acc, imu_weight, wrench, wrench_var,
              want_var: bool = True) -> Task2Result:
        """One frame: the batch of one of `solve_batch` (same arithmetic)."""
        kb = KinematicsBatch(kin.R_lp[None], kin.p_lp[None], kin.v[None], kin.oR[None], kin.op[None])
        r = self.solve_batch(kb, np.asarray(sd)[None], np.asarray(dds)[None], np.asarray(imu_acc)[None], imu_weight,
                             np.asarray(wrench)[None], np.asarray(wrench_var)[None], want_var=want_var)
        if not r.ok[0]:
            raise _not_positive_definite()
        self._bias_of = (kin, getattr(kin, "stamp", None), r.imu_bias[0])
        return r.frame(0)

    def solve_batch(self, kb: KinematicsBatch, sd, dds, imu_acc, imu_weight, wrench, wrench_var,
                    want_var: bool = True) -> "Task2BatchResult":
        """F frames with the same accelerometer pattern: `kb` (`FrameKinematics.update_batch`),
        `sd`, `dds` (F, n), `imu_acc` (F, K, 3), `imu_weight` (K,), `wrench`, `wrench_var`
        (F, N_B, 6). The numpy assembly runs on the whole batch (each frame's numbers are those
        of a one-frame solve: the same operations with a leading frame axis), the compiled
        elimination frame by frame. A frame whose system is not positive definite has
        `ok[f]` False (and non-finite values)."""
        if self.use_kernels and task2_frames.available():
            return self._solve_frames_compiled(kb, sd, dds, imu_acc, imu_weight, wrench, wrench_var, want_var)
        nb, n, m, wm, wp, mu = self.nb, self.n, self.m, self.wm, self.wp, self.mu
        par = self.parent
        F = len(sd)
        X, Xs, c_acc, h = self.model_terms_batch(kb, sd)
        # --- marginalize f_ext (diagonal) and s_ddot (scalar) out, see the module docstring
        wf = np.zeros_like(wrench_var)
        np.divide(1.0, wrench_var, out=wf, where=np.isfinite(wrench_var))
        af = wf + wp
        amf = wf * wrench + wp * mu  # a m
        weff = wm * af / (wm + af)  # (F,nb,6)
        hp = h - amf / af  # wrench balance right-hand side with f_ext integrated out
        m_s = (self.w_sdd * dds + wp * mu) / self._as
        cp = c_acc + self.S * m_s[:, :, None]  # acceleration equation right-hand side
        Z = np.empty((F, self._zsize))  # work buffers: [L | Lbp | eta of the base] per frame
        Lflat = Z[:, :nb * m * m]
        L = Lflat.reshape(F, nb, m, m)
        wi = self.w_imu * np.asarray(imu_weight, dtype=float)
        L[:] = self._base_information(wi)
        eta = np.repeat(self.eta0[None], F, axis=0)
        # --- wrench balance of every body (H_b part): Jd^T W Jd, Jd^T W h'
        Jd = np.repeat(self.Jd0[None], F, axis=0)
        Jd.reshape(F, -1)[:, self._jd_flat] = -Xs.reshape(F, -1)
        JdTW = Jd.transpose(0, 1, 3, 2) * weff[:, :, None, :]  # (F,nb,m,6)
        L += JdTW @ Jd
        eta += (JdTW @ hp[..., None])[..., 0]
        # f_b slot of the parent: weight on the diagonal, W h'_b in eta ((parent, slot) pairs unique)
        Lflat[:, self._slot_diag] += weff[:, 1:].reshape(F, -1)
        eta.reshape(F, -1)[:, self._f_flat] += (weff[:, 1:] * hp[:, 1:]).reshape(F, -1)
        # --- acceleration equation of body c: alpha_p part and the cross blocks
        WX = self.W_acc @ X  # (F,n,6,6)
        XT = X.transpose(0, 1, 3, 2)
        L[:, :, A0:A0 + 6, A0:A0 + 6] += (self._Pinc @ (XT @ WX).reshape(F, n, 36)).reshape(F, nb, 6, 6)
        Wc = (self.W_acc @ cp[..., None])[..., 0]
        eta[:, 1:, A0:A0 + 6] += Wc
        eta[:, :, A0:A0 + 6] -= self._Pinc @ (XT @ Wc[..., None])[..., 0]
        # coupling of H_b with its parent's (alpha_p, f_b) columns, compact (n, m, 13)
        Lbp = Z[:, nb * m * m:nb * m * m + n * m * 13].reshape(F, n, m, 13)
        Lbp[..., 6:12] = JdTW[:, 1:]
        Lbp[:, :, A0:A0 + 6, 0:6] = -WX
        Lbp[:, :, C0:, 0:6] = 0.0
        # --- accelerometers (local to a group)
        bias = self.imu_prediction_bias_batch(kb.v)
        if self.K:
            yb = imu_acc - bias
            eta[:, :, A0:A0 + 6] += self._Iinc @ (wi[:, None] * (self._imu_HT @ yb[..., None])[..., 0])
        # --- elimination, leaves to root (each level batched; only the 12 coupled parent columns).
        # The 13th column of the coupling block carries eta_b (kept current by the children's updates).
        Lbp[..., 12] = eta[:, 1:]
        eta_root = Z[:, nb * m * m + n * m * 13:]
        eta_root[:] = eta[:, 0]
        x = np.empty((F, nb, m))
        f = np.empty((F, n, 6))
        tau_var = np.empty((F, n)) if want_var else None
        for k in range(F):
            if self.use_kernels:
                out = self._eliminate_compiled(Z[k], L[k], eta_root[k], want_var)
            else:
                out = self._eliminate_numpy(Z[k], L[k], Lbp[k], eta_root[k], want_var)
            x[k], f[k] = out[0], out[1]
            if want_var:
                tau_var[k] = out[2]
        # a block that is not positive definite (e.g. a zero covariance) gives non-finite values
        ok = np.isfinite(x.reshape(F, -1)).all(axis=1)
        tau = np.add.reduce(f * self.S, axis=2)
        alpha = x[..., A0:A0 + 6]
        # --- the marginalized variables at the posterior mean
        u = (Jd @ x[..., None])[..., 0] - h  # -I alpha - sum X* f_c - h
        u[:, 1:] += f
        fext = (amf - wm * u) / (wm + af)
        g = alpha[:, 1:] - (X @ alpha[:, par][..., None])[..., 0] - cp
        sdd = m_s + wm * np.add.reduce(self.S * g, axis=2) / self._den_s
        return Task2BatchResult(tau=tau, tau_var=tau_var, alpha=alpha, f_ext=fext, f=f, s_ddot=sdd, ok=ok,
                                imu_bias=bias)

    def _solve_frames_compiled(self, kb, sd, dds, imu_acc, imu_weight, wrench, wrench_var, want_var):
        """`solve_batch` by `task2_frames.solve_frames` (assembly, elimination and posterior
        compiled, one call for the batch)."""
        nb, n, F = self.nb, self.n, len(sd)
        c = np.ascontiguousarray
        wi = self.w_imu * np.asarray(imu_weight, dtype=float)
        tau, alpha, fext, f = np.empty((F, n)), np.empty((F, nb, 6)), np.empty((F, nb, 6)), np.empty((F, n, 6))
        tau_var = np.empty((F, n)) if want_var else np.empty((0, n))
        sdd, bias, ok = np.empty((F, n)), np.empty((F, self.K, 3)), np.empty(F, dtype=np.bool_)
        task2_frames.solve_frames(
            c(kb.R_lp, dtype=float), c(kb.p_lp, dtype=float), c(kb.v, dtype=float), c(sd, dtype=float),
            c(dds, dtype=float), c(imu_acc, dtype=float), c(wrench, dtype=float), c(wrench_var, dtype=float),
            self.inertia, self.S, self.parent, self.slot, self._gsize, self._child_ptr, self._child_idx, self.W_acc,
            self._base_information(wi), self.eta0, self.imu_bodies, self.imu_R, self.imu_p, self._imu_HT, c(wi),
            float(self.wm), float(self.wp), float(self.mu), float(self.w_sdd), float(self._as), self._den_s,
            int(self.m), self._order, self._upd_flat, self._need_sig, self._sx_flat, self._x_flat, bool(want_var),
            tau, tau_var, alpha, fext, f, sdd, bias, ok)
        return Task2BatchResult(tau=tau, tau_var=tau_var if want_var else None, alpha=alpha, f_ext=fext, f=f,
                                s_ddot=sdd, ok=ok, imu_bias=bias)

    def _root_block(self, L, eta_root):
        """[Sigma_0 | x_0] of the root group in a zeroed (nb, m, m+1) array (and its flat view)."""
        nb, m = self.nb, self.m
        SX = np.zeros((nb, m, m + 1))
        S0 = _inv(L[0])
        SX[0, :, :m] = S0
        SX[0, :, m] = S0 @ eta_root
        return SX, SX.reshape(-1)

    def _variance_outputs(self, SXf):
        """(f, tau_var) from the filled [Sigma | x] blocks."""
        f = SXf[self._fx_flat].reshape(self.n, 6)
        return f, (self._S_row @ SXf[self._fvar_sx] @ self._S_col).reshape(self.n)

    def _eliminate_compiled(self, Z, L, eta_root, want_var):
        """Elimination and back-substitution body by body (task2_kernels): (x, f, tau_var)."""
        nb, n, m = self.nb, self.n, self.m
        task2_kernels.eliminate(Z, 0, nb * m * m, m, self._order, self._gsize, self._upd_flat, self._need_sig,
                                self._Li_all, self._sol_all, want_var)
        if want_var:
            SX, SXf = self._root_block(L, eta_root)
            task2_kernels.back_substitute_var(SXf, m, self._order, self._gsize, self._sx_flat, self._need_sig,
                                              self._Li_all, self._sol_all)
            return (SX[:, :, m],) + self._variance_outputs(SXf)
        x = np.zeros((nb, m))
        xf = x.reshape(-1)
        x[0] = _solve(L[0], eta_root[:, None])[:, 0]
        task2_kernels.back_substitute_mean(xf, m, self._order, self._gsize, self._x_flat, self._sol_all)
        return x, xf[self._f_flat].reshape(n, 6), None

    def _eliminate_numpy(self, Z, L, Lbp, eta_root, want_var):
        """The same, level by level with batched numpy (no Numba): (x, f, tau_var)."""
        nb, n, m = self.nb, self.n, self.m
        saved = []
        for B, k, P, ml, pidx, unique, flat, _, _ in self._plan:
            rhs = Lbp[k, :ml]
            if want_var:
                Li = _inv(L[B, :ml, :ml])
                sol = Li @ rhs
            else:
                Li = None
                sol = _solve(L[B, :ml, :ml], rhs)
            upd = (rhs[:, :, :12].transpose(0, 2, 1) @ sol).ravel()  # (k, 12, 13)
            if unique:
                Z[flat] -= upd
            else:
                np.subtract.at(Z, flat, upd)
            saved.append((Li, sol) if want_var else sol)
        tau_var = None
        if want_var:
            # back-substitution of the mean and the covariance recursion in one product per
            # level: G [Sigma_p | x_p] (SX holds [Sigma_b | x_b] per group)
            SX, SXf = self._root_block(L, eta_root)
            for (B, k, P, ml, pidx, _, _, _, (sxflat, need_sig)), (Li, sol) in zip(self._plan[::-1], saved[::-1]):
                G = sol[:, :, :12]
                GS = G @ SXf[sxflat]
                SX[B, :ml, m] = sol[:, :, 12] - GS[:, :, 12]
                if need_sig:
                    SX[B, :ml, :ml] = Li + GS[:, :, :12] @ G.transpose(0, 2, 1)
            x = SX[:, :, m]
            f, tau_var = self._variance_outputs(SXf)
        else:
            x = np.zeros((nb, m))
            xf = x.reshape(-1)
            x[0] = _solve(L[0], eta_root[:, None])[:, 0]
            for (B, k, P, ml, pidx, _, _, xflat, _), sol in zip(self._plan[::-1], saved[::-1]):
                x[B, :ml] = sol[:, :, 12] - (sol[:, :, :12] @ xf[xflat][:, :, None])[:, :, 0]
            f = xf[self._f_flat].reshape(n, 6)  # (n,6) joint wrenches from the parents' groups
        return x, f, tau_var

"""Task 2 MAP solved by exact block elimination along the kinematic tree (a multifrontal sparse
Cholesky with the fixed leaves-to-root ordering). Same problem and result as `task2.Task2Solver`
(seed 003 eq. 8, PRODUCT.md §3); this is the per-frame production solver.

Grouping that makes every factor pairwise between a body and its parent: group H_b holds
`[alpha_b (6), f_ext_b (6), s_ddot_b (1), f_c (6) for each child joint c of b]` (padded to a common
size m with inert unit-information slots). Then
- the acceleration equation of body c couples H_c (alpha_c, s_ddot_c) with H_p (alpha_p),
- the wrench balance of body b couples H_b (alpha_b, f_ext_b, the children's f_c) with H_p (f_b),
- every measurement and the prior are local to a group.
Information blocks Lambda_bb, Lambda_bp and vectors eta_b are assembled vectorized over bodies;
elimination runs level by level from the deepest bodies (batched over each level):
    K_b = Lambda_bb^-1 [Lambda_bp | eta_b],  Lambda_pp -= Lambda_bp^T K_b,  eta_p -= ...,
then back-substitution from the root, `x_b = K_b,eta - K_b,p x_p`, and (optionally) the marginal
covariances `Sigma_b = Lambda_bb^-1 + G_b Sigma_p G_b^T` (G_b = Lambda_bb^-1 Lambda_bp), from which
the torque variances `S_c^T Sigma[f_c] S_c` follow. No dense 924 x 924 matrix is formed.
"""
from __future__ import annotations

import numpy as np

from exo_estimation.estimation.kinematics_terms import FrameKinematics, skew
from exo_estimation.estimation.task2 import Task2Result, Task2Solver

A0, F0, S0, C0 = 0, 6, 12, 13  # offsets in a group: alpha, f_ext, s_ddot, children's f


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
        for B in self.levels:
            P = par[B - 1]
            to_root = bool(np.all(P == 0))
            if not to_root and np.any(P == 0):
                raise AssertionError("a level mixes children of the base with others")
            pidx = self.pidx[B - 1]
            # flat positions (in the work buffer [L | Lbp | eta_base]) of the parent updates
            # upd (k, 12, 13): columns 0-11 -> L[P, pidx, pidx], column 12 -> eta_P[pidx] (the
            # 13th column of the parent's coupling block, or eta of the base)
            oL, oB, oE = 0, nb * m * m, nb * m * m + n * m * 13
            flat = np.zeros((len(B), 12, 13), dtype=np.int64)
            flat[:, :, :12] = oL + P[:, None, None] * m * m + pidx[:, :, None] * m + pidx[:, None, :]
            if to_root:
                flat[:, :, 12] = oE + pidx
            else:
                flat[:, :, 12] = oB + (P - 1)[:, None] * (m * 13) + pidx * 13 + 12
            flat = flat.ravel()
            unique = len(np.unique(flat)) == len(flat)
            self._plan.append((B, B - 1, P, int(gsize[B].max()), pidx, unique, flat))
        self._zsize = nb * m * m + n * m * 13 + m
        P = params
        wm = 1.0 / P.model_cov
        self.wm = wm
        # constant information: prior, inert padding, acceleration equations on H_c, joint accelerations
        L0 = np.zeros((nb, m, m))
        used = np.zeros((nb, m), dtype=bool)
        used[:, :C0] = True
        used[0, S0] = False  # the base has no joint acceleration
        for b in range(nb):
            used[b, C0:C0 + 6 * len(children[b])] = True
        self.used = used
        idx = np.arange(m)
        L0[:, idx, idx] = np.where(used, 1.0 / P.prior_cov, 1.0)
        for b in range(1, nb):
            Jc = np.zeros((6, m))
            Jc[:, A0:A0 + 6] = np.eye(6)
            Jc[:, S0] = -self.S[b - 1]
            L0[b] += wm * Jc.T @ Jc
            L0[b, S0, S0] += 1.0 / P.joint_acc_cov
        # the wrench balance of a child b contributes w I6 on the f_b slot of its parent
        for b in range(1, nb):
            p, s = par[b - 1], slot[b]
            L0[p, s:s + 6, s:s + 6] += wm * np.eye(6)
        self.L0 = L0
        self.eta0 = np.where(used, P.prior_mean / P.prior_cov, 0.0)
        # dynamics Jacobian of body b in H_b: [-I_b | I6 | 0 | -X*_c ...] (X* filled per frame)
        Jd0 = np.zeros((nb, 6, m))
        Jd0[:, :, A0:A0 + 6] = -self.inertia
        Jd0[:, :, F0:F0 + 6] = np.eye(6)
        self.Jd0 = Jd0
        self.child_b = np.arange(1, nb)
        self.child_cols = slot[1:, None] + np.arange(6)[None, :]  # (n,6)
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

    def solve(self, kin: FrameKinematics, sd, dds, imu_acc, imu_weight, wrench, wrench_var,
              want_var: bool = True) -> Task2Result:
        nb, n, m, wm = self.nb, self.n, self.m, self.wm
        par = self.parent
        X, Xs, c_acc, h = self.model_terms(kin, sd)
        Z = np.empty(self._zsize)  # work buffer: [L | Lbp | eta of the base]
        L = Z[:nb * m * m].reshape(nb, m, m)
        L[:] = self.L0
        eta = self.eta0.copy()
        # --- wrench balance of every body (H_b part): w Jd^T Jd, w Jd^T h
        Jd = self.Jd0.copy()
        Jd[par[:, None, None], np.arange(6)[None, :, None], self.child_cols[:, None, :]] = -Xs
        JdT = Jd.transpose(0, 2, 1)
        L += wm * (JdT @ Jd)
        eta += wm * (JdT @ h[:, :, None])[:, :, 0]
        # f_b slot of the parent gets w h_b ((parent, slot) pairs are unique)
        eta[par[:, None], self.child_cols] += wm * h[1:]
        # --- acceleration equation of body c: alpha_p part and the cross blocks
        XtX = X.transpose(0, 2, 1) @ X
        L[:, A0:A0 + 6, A0:A0 + 6] += (self._Pinc @ (wm * XtX).reshape(n, 36)).reshape(nb, 6, 6)
        eta[1:, A0:A0 + 6] += wm * c_acc
        eta[1:, S0] += -wm * np.sum(self.S * c_acc, axis=1) + self.w_sdd * dds
        eta[:, A0:A0 + 6] -= self._Pinc @ (wm * (X.transpose(0, 2, 1) @ c_acc[:, :, None])[:, :, 0])
        # coupling of H_b with its parent's (alpha_p, f_b) columns, compact (n, m, 12)
        Lbp = Z[nb * m * m:nb * m * m + n * m * 13].reshape(n, m, 13)
        Lbp[:] = 0.0
        Lbp[:, A0:A0 + 6, 0:6] = -wm * X
        Lbp[:, S0, 0:6] = wm * (self.S[:, None, :] @ X)[:, 0, :]
        Lbp[:, :, 6:12] += wm * JdT[1:]
        # --- measurements local to a group
        if self.K:
            wi = self.w_imu * imu_weight
            yb = imu_acc - self.imu_prediction_bias(kin)
            L[:, A0:A0 + 6, A0:A0 + 6] += (self._Iinc @ (wi[:, None] * self._imu_HtH_flat)).reshape(nb, 6, 6)
            eta[:, A0:A0 + 6] += self._Iinc @ (wi[:, None] * (self._imu_HT @ yb[:, :, None])[:, :, 0])
        with np.errstate(divide="ignore"):
            wf = np.where(np.isfinite(wrench_var), 1.0 / wrench_var, 0.0)
        fi = np.arange(F0, F0 + 6)
        L[:, fi, fi] += wf
        eta[:, F0:F0 + 6] += wf * wrench
        # --- elimination, leaves to root (each level batched; only the 12 coupled parent columns).
        # The 13th column of the coupling block carries eta_b (kept current by the children's updates).
        Lbp[:, :, 12] = eta[1:]
        eta_root = Z[nb * m * m + n * m * 13:]
        eta_root[:] = eta[0]
        saved = []
        for B, k, P, ml, pidx, unique, flat in self._plan:
            rhs = Lbp[k, :ml]
            if want_var:
                Li = np.linalg.inv(L[B, :ml, :ml])
                sol = Li @ rhs
            else:
                Li = None
                sol = np.linalg.solve(L[B, :ml, :ml], rhs)
            upd = (rhs[:, :, :12].transpose(0, 2, 1) @ sol).ravel()  # (k, 12, 13)
            if unique:
                Z[flat] -= upd
            else:
                np.subtract.at(Z, flat, upd)
            saved.append((Li, sol))
        x = np.zeros((nb, m))
        Sig = None
        if want_var:
            Sig = np.zeros((nb, m, m))
            Sig[0] = np.linalg.inv(L[0])
            x[0] = Sig[0] @ eta_root
        else:
            x[0] = np.linalg.solve(L[0], eta_root)
        for (B, k, P, ml, pidx, _, _), (Li, sol) in zip(self._plan[::-1], saved[::-1]):
            G = sol[:, :, :12]
            xp = x[P[:, None], pidx]
            x[B, :ml] = sol[:, :, 12] - (G @ xp[:, :, None])[:, :, 0]
            if want_var:
                Sp = Sig[P[:, None, None], pidx[:, :, None], pidx[:, None, :]]
                Sig[B, :ml, :ml] = Li + G @ Sp @ G.transpose(0, 2, 1)
        f = x[par[:, None], self.child_cols]  # (n,6) joint wrenches from the parents' groups
        tau = np.einsum("ki,ki->k", f, self.S)
        tau_var = None
        if want_var:
            blocks = Sig[par[:, None, None], self.child_cols[:, :, None], self.child_cols[:, None, :]]
            tau_var = np.einsum("ki,kij,kj->k", self.S, blocks, self.S)
        alpha = x[:, A0:A0 + 6]
        fext = x[:, F0:F0 + 6]
        sdd = x[1:, S0]
        d = np.concatenate([alpha.ravel(), fext.ravel(), f.ravel(), sdd])
        return Task2Result(d=d, tau=tau, tau_var=tau_var, alpha=alpha, f_ext=fext, f=f, s_ddot=sdd)

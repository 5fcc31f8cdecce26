"""Task 2: the sparse MAP over the per-link / per-joint dynamic variables (seed 003 eq. 5-8).

Unknowns (docs/models/estimator.md) for N_B Pinocchio bodies (b = 0 the floating base) and n = N_B - 1
one-DoF joints (joint k moves body k + 1):
    d = [alpha_b (6 N_B) | f_ext_b (6 N_B) | f_k (6 n) | s_ddot_k (n)]       (12 N_B + 7 n)
`alpha_b` is the body's proper *classical* acceleration in body coordinates,
`[R^T (p_ddot - g); omega_dot]` (m/s^2, rad/s^2: "link-frame classical acceleration minus R^T g"),
`f_ext_b` the external wrench on the body, `f_k` the wrench transmitted by joint k from the parent
to body k + 1 in body k + 1 coordinates (Pinocchio `data.f` after RNEA), all [force; torque] about
the body origin (N, N m).

Model equations `D d + b_D = 0`, covariance `model_cov` (with a = alpha - w, w = [omega x v; 0]
the classical-to-spatial correction, X the parent->child motion transform, S the joint axis):
    acceleration:  alpha_b - X_b alpha_p - S_k s_ddot_k = w_b - X_b w_p + v_b x (S_k s_dot_k)
    wrench:        f_k - I_b alpha_b + f_ext_b - sum_c X*_c f_c = -I_b w_b + v_b x* I_b v_b
(for the base the `f_k` term is absent: eq. 1's base rows). Measurements `Y d + b_Y = y`:
joint accelerations; accelerometers `R_s^T [I, -[p_s]x] alpha_b + R_s^T omega x (omega x p_s)`
(the sensor's proper acceleration); external wrenches (F/T shoes, exoskeleton, Task 1 output,
known payload, zero for all other links). MAP (seed 003 eq. 8, docs/models/estimator.md):
    Sigma_post^-1 = Sigma_d^-1 + D^T Sigma_D^-1 D + Y^T Sigma_y^-1 Y
    mu_post = Sigma_post (Y^T Sigma_y^-1 (y - b_Y) - D^T Sigma_D^-1 b_D + Sigma_d^-1 mu_d)
solved with a sparse LU (SuperLU, symmetric mode) of the 924 x 924 information matrix; torque
variances `S^T Sigma_post S` by solving against the n columns of S only (no inverse).
The sparsity pattern is fixed: only the 2 n transform blocks and the weights change per frame.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from exo_estimation.errors import MeasurementError
from exo_estimation.estimation.kinematics_terms import FrameKinematics, cross, force_cross, motion_cross, skew
from exo_estimation.model.human_model import HumanModel

# entries of the parent->child motion transform X = [[R^T, -R^T [p]x], [0, R^T]] that can be non-zero
_X_IJ = np.array([(i, j) for i in range(6) for j in range(6) if not (i >= 3 and j < 3)])
# entries of the child->parent force transform X* = [[R, 0], [[p]x R, R]]
_XS_IJ = np.array([(i, j) for i in range(6) for j in range(6) if not (i < 3 and j >= 3)])


@dataclass
class Task2Result:
    """Posterior of one frame: `d` (the full mean), `tau` (n, N m, model joint order),
    `tau_var` (n, (N m)^2), and views `alpha` (N_B, 6), `f_ext` (N_B, 6), `f` (n, 6), `s_ddot` (n)."""

    d: np.ndarray
    tau: np.ndarray
    tau_var: np.ndarray | None
    alpha: np.ndarray
    f_ext: np.ndarray
    f: np.ndarray
    s_ddot: np.ndarray


class Task2Solver:
    """The MAP of seed 003 eq. (8) with a fixed sparsity pattern (built once per model + IMU set).

    `imu_bodies` (K,) body index of each accelerometer, `imu_R` (K,3,3) / `imu_p` (K,3) its pose in
    the body frame.
    """

    def __init__(self, hm: HumanModel, imu_bodies, imu_R, imu_p, params):
        self.hm, self.params = hm, params
        m = hm.model
        nb = m.njoints - 1
        n = nb - 1
        self.nb, self.n = nb, n
        self.parent = np.array([m.parents[b + 1] - 1 for b in range(1, nb)], dtype=int)  # (n,)
        self.inertia = np.array([m.inertias[b + 1].matrix() for b in range(nb)])  # (nb,6,6)
        self.S = _joint_axes(hm)  # (n,6)
        self.imu_bodies = np.asarray(imu_bodies, dtype=int)
        self.imu_R = np.asarray(imu_R, dtype=float).reshape(-1, 3, 3)
        self.imu_p = np.asarray(imu_p, dtype=float).reshape(-1, 3)
        K = len(self.imu_bodies)
        self.K = K
        self.n_unknowns = 12 * nb + 7 * n
        oa = lambda b: 6 * b  # noqa: E731
        of = lambda b: 6 * nb + 6 * b  # noqa: E731
        oj = lambda k: 12 * nb + 6 * k  # noqa: E731
        os_ = lambda k: 12 * nb + 6 * n + k  # noqa: E731
        self._of, self._oj, self._os = 6 * nb, 12 * nb, 12 * nb + 6 * n
        r_acc, r_dyn = 0, 6 * n
        r_sdd = r_dyn + 6 * nb
        r_imu = r_sdd + n
        r_fx = r_imu + 3 * K
        self.n_rows = r_fx + 6 * nb
        self.rows = dict(acc=r_acc, dyn=r_dyn, sdd=r_sdd, imu=r_imu, fext=r_fx)

        rows, cols, vals = [], [], []

        def add(r0, c0, block):
            block = np.atleast_2d(block)
            ii, jj = np.nonzero(np.ones_like(block, dtype=bool))
            rows.append(r0 + ii), cols.append(c0 + jj), vals.append(block[ii, jj])

        eye6 = np.eye(6)
        # fixed entries
        for k in range(n):
            b = k + 1
            add(r_acc + 6 * k, oa(b), eye6)
            add(r_acc + 6 * k, os_(k), -self.S[k][:, None])
        for b in range(nb):
            if b > 0:
                add(r_dyn + 6 * b, oj(b - 1), eye6)
            add(r_dyn + 6 * b, oa(b), -self.inertia[b])
            add(r_dyn + 6 * b, of(b), eye6)
        for k in range(n):
            add(r_sdd + k, os_(k), np.ones((1, 1)))
        for s in range(K):
            RT = self.imu_R[s].T
            add(r_imu + 3 * s, oa(self.imu_bodies[s]), np.hstack([RT, -RT @ skew(self.imu_p[s])]))
        for b in range(nb):
            add(r_fx + 6 * b, of(b), eye6)
        n_fixed = sum(len(r) for r in rows)
        # variable entries: -X_b in the acceleration rows, -X*_c in the parent's wrench rows
        for k in range(n):
            b, p = k + 1, self.parent[k]
            rows.append(r_acc + 6 * k + _X_IJ[:, 0]), cols.append(oa(p) + _X_IJ[:, 1])
            vals.append(np.zeros(len(_X_IJ)))
        n_x = n * len(_X_IJ)
        for k in range(n):
            p = self.parent[k]
            rows.append(r_dyn + 6 * p + _XS_IJ[:, 0]), cols.append(oj(k) + _XS_IJ[:, 1])
            vals.append(np.zeros(len(_XS_IJ)))
        rows, cols, vals = map(np.concatenate, (rows, cols, vals))
        # CSR with a fixed order: perm maps our entry list to csr.data positions
        order = np.lexsort((cols, rows))
        if np.any((np.diff(rows[order]) == 0) & (np.diff(cols[order]) == 0)):
            raise AssertionError("duplicate entries in the MAP pattern")
        self._rows_sorted = rows[order]
        inv = np.empty_like(order)
        inv[order] = np.arange(len(order))
        self._M = sp.csr_matrix((vals[order], cols[order], np.searchsorted(
            rows[order], np.arange(self.n_rows + 1))), shape=(self.n_rows, self.n_unknowns))
        self._pos_x = inv[n_fixed:n_fixed + n_x]
        self._pos_xs = inv[n_fixed + n_x:]
        self._data0 = self._M.data.copy()
        # weights (inverse variances) per row
        w = np.empty(self.n_rows)
        w[r_acc:r_sdd] = 1.0 / params.model_cov
        w[r_sdd:r_imu] = 1.0 / params.joint_acc_cov
        w[r_imu:r_fx] = 1.0 / params.accelerometer_cov
        w[r_fx:] = 1.0 / params.unmeasured_wrench_cov
        self._w0 = w
        self._y = np.zeros(self.n_rows)
        self._prior_diag = sp.identity(self.n_unknowns, format="csc") / params.prior_cov
        self._prior_rhs = np.full(self.n_unknowns, params.prior_mean / params.prior_cov)
        E = np.zeros((self.n_unknowns, n))
        for k in range(n):
            E[oj(k):oj(k) + 6, k] = self.S[k]
        self._E = E

    # ------------------------------------------------------------------ per frame
    def transforms(self, kin: FrameKinematics) -> tuple[np.ndarray, np.ndarray]:
        """X_b (parent->child motion, (n,6,6)) and X*_b (child->parent force, (n,6,6))."""
        R, p = kin.R_lp, kin.p_lp
        RT = R.transpose(0, 2, 1)
        X = np.zeros((self.n, 6, 6))
        X[:, :3, :3] = RT
        X[:, :3, 3:] = -RT @ skew(p)
        X[:, 3:, 3:] = RT
        Xs = np.zeros((self.n, 6, 6))
        Xs[:, :3, :3] = R
        Xs[:, 3:, :3] = skew(p) @ R
        Xs[:, 3:, 3:] = R
        return X, Xs

    def model_terms(self, kin: FrameKinematics, sd: np.ndarray):
        """X (n,6,6), X* (n,6,6) and the known right-hand sides of the model equations:
        c_acc (n,6) = w_b - X_b w_p + v_b x (S s_dot), h (N_B,6) = -I_b w_b + v_b x* I_b v_b."""
        X, Xs = self.transforms(kin)
        v = kin.v
        wb = np.zeros((self.nb, 6))
        wb[:, :3] = cross(v[:, 3:], v[:, :3])
        vJ = self.S * sd[:, None]
        c_acc = wb[1:] - np.einsum("kij,kj->ki", X, wb[self.parent]) + motion_cross(v[1:], vJ)
        Iv = np.einsum("bij,bj->bi", self.inertia, v)
        h = -np.einsum("bij,bj->bi", self.inertia, wb) + force_cross(v, Iv)
        return X, Xs, c_acc, h

    def imu_prediction_bias(self, kin: FrameKinematics) -> np.ndarray:
        """b_Y of the accelerometers: R_s^T omega x (omega x p_s), (K,3) m/s^2."""
        om = kin.v[self.imu_bodies, 3:]
        cc = cross(om, cross(om, self.imu_p))
        return np.einsum("kji,kj->ki", self.imu_R, cc)

    def solve(self, kin: FrameKinematics, sd: np.ndarray, dds: np.ndarray, imu_acc: np.ndarray,
              imu_weight: np.ndarray, wrench: np.ndarray, wrench_var: np.ndarray,
              want_var: bool = True) -> Task2Result:
        """One frame. `sd`, `dds` (n,) model order; `imu_acc` (K,3) proper accelerations in the
        sensor frames; `imu_weight` (K,) 1 = use, 0 = missing; `wrench` (N_B,6) external wrench
        measurements in body frames, `wrench_var` (N_B,6) their variances (inf = not measured)."""
        n, nb = self.n, self.nb
        X, Xs, c_acc, h = self.model_terms(kin, sd)
        M = self._M
        M.data[self._pos_x] = -X[:, _X_IJ[:, 0], _X_IJ[:, 1]].ravel()
        M.data[self._pos_xs] = -Xs[:, _XS_IJ[:, 0], _XS_IJ[:, 1]].ravel()
        y = self._y
        r = self.rows
        y[r["acc"]:r["dyn"]] = c_acc.ravel()
        y[r["dyn"]:r["sdd"]] = h.ravel()
        y[r["sdd"]:r["imu"]] = dds
        y[r["imu"]:r["fext"]] = (imu_acc - self.imu_prediction_bias(kin)).ravel()
        y[r["fext"]:] = wrench.ravel()
        w = self._w0.copy()
        w[r["imu"]:r["fext"]] *= np.repeat(imu_weight, 3)
        with np.errstate(divide="ignore"):
            w[r["fext"]:] = np.where(np.isfinite(wrench_var.ravel()), 1.0 / wrench_var.ravel(), 0.0)
        Mw = sp.csr_matrix((M.data * w[self._rows_sorted], M.indices, M.indptr), shape=M.shape)
        A = (M.T @ Mw).tocsc() + self._prior_diag
        rhs = M.T @ (w * y) + self._prior_rhs
        self.last_information = A
        lu = spla.splu(A, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                       options={"SymmetricMode": True})
        d = lu.solve(rhs)
        f = d[self._oj:self._os].reshape(n, 6)
        tau = np.einsum("ki,ki->k", f, self.S)
        tau_var = None
        if want_var:
            Z = lu.solve(self._E)
            tau_var = np.einsum("ik,ik->k", self._E, Z)
        return Task2Result(d=d, tau=tau, tau_var=tau_var, alpha=d[:self._of].reshape(nb, 6),
                           f_ext=d[self._of:self._oj].reshape(nb, 6), f=f, s_ddot=d[self._os:])

    def predicted_imu(self, kin: FrameKinematics, alpha: np.ndarray) -> np.ndarray:
        """Accelerometer readings implied by the estimated proper accelerations, (K,3)."""
        a = alpha[self.imu_bodies]
        lin = a[:, :3] - cross(self.imu_p, a[:, 3:])
        return np.einsum("kji,kj->ki", self.imu_R, lin) + self.imu_prediction_bias(kin)


def _joint_axes(hm: HumanModel) -> np.ndarray:
    """Motion subspace S_k (6,) of each 1-DoF joint in its body frame (constant for revolute)."""
    m = hm.model
    d = m.createData()
    q = pin.neutral(m)
    pin.computeJointJacobians(m, d, q)
    S = np.zeros((m.njoints - 2, 6))
    for i in range(2, m.njoints):
        J = pin.getJointJacobian(m, d, i, pin.ReferenceFrame.LOCAL)
        S[i - 2] = J[:, m.joints[i].idx_v]
        if m.joints[i].shortname() not in ("JointModelRX", "JointModelRY", "JointModelRZ",
                                            "JointModelRevoluteUnaligned", "JointModelPX",
                                            "JointModelPY", "JointModelPZ", "JointModelPrismaticUnaligned"):
            raise MeasurementError("model", f"joint '{m.names[i]}' is not a constant-axis 1-DoF joint")
    return S

"""Per-frame kinematic terms of the MAP model equations (seed 003 §II-B, eq. 1, 5-7).

For each Pinocchio body b (joint b+1; b = 0 is the floating base `Pelvis`) and frame:
`R_lp[k], p_lp[k]` the placement of body k+1 in its parent (Pinocchio `liMi`, joint k),
`v[b]` the body twist [v (m/s); omega (rad/s)] in body coordinates, `oR[b], op[b]` the body pose
in the world. Computed once per frame with Pinocchio's forward kinematics and reused by Task 1,
Task 2, the payload and the metrics.
"""
from __future__ import annotations

import numpy as np
import pinocchio as pin

from exo_estimation.estimation import kinematics_kernels
from exo_estimation.model.human_model import HumanModel


# skew(p).ravel() = p @ _SKEW (one product instead of six strided assignments)
_SKEW = np.zeros((3, 9))
_SKEW[2, 1], _SKEW[1, 2], _SKEW[2, 3], _SKEW[0, 5], _SKEW[1, 6], _SKEW[0, 7] = -1, 1, 1, -1, -1, 1


def skew(p: np.ndarray) -> np.ndarray:
    """[p]x for p of shape (..., 3) -> (..., 3, 3)."""
    p = np.asarray(p, dtype=float)
    return (p @ _SKEW).reshape(p.shape[:-1] + (3, 3))


_C1, _C2 = np.array([1, 2, 0]), np.array([2, 0, 1])


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b for (..., 3) arrays (np.cross without its per-call overhead): component i is
    a[i+1] b[i+2] - a[i+2] b[i+1], the same operations as np.cross, in four whole-array steps
    (measured: 8 us for (1, 49, 3), 22 us with three per-component assignments, np.cross ~100 us)."""
    a, b = np.asarray(a), np.asarray(b)
    return a.take(_C1, -1) * b.take(_C2, -1) - a.take(_C2, -1) * b.take(_C1, -1)


def motion_cross(v: np.ndarray, m: np.ndarray) -> np.ndarray:
    """Spatial motion cross product v x m, both (..., 6) [linear; angular] (Featherstone)."""
    w, vl = v[..., 3:], v[..., :3]
    return np.concatenate([cross(w, m[..., :3]) + cross(vl, m[..., 3:]), cross(w, m[..., 3:])], axis=-1)


def force_cross(v: np.ndarray, f: np.ndarray) -> np.ndarray:
    """Spatial force cross product v x* f, (..., 6) [force; torque] (Featherstone)."""
    w, vl = v[..., 3:], v[..., :3]
    return np.concatenate([cross(w, f[..., :3]), cross(w, f[..., 3:]) + cross(vl, f[..., :3])], axis=-1)


class FrameKinematics:
    """Forward kinematics of one frame; arrays are overwritten by each `update` (workspace).

    One Pinocchio pass per frame; its per-body results are read with a single conversion
    (`oMi`): the placements in the parents follow as `R_lp = oR_p^T oR_b`,
    `p_lp = oR_p^T (op_b - op_p)`, and the body twists from the world-frame joint Jacobian
    (`data.J`, one product with the support mask): `v_b = [R_b^T (v_o + omega x op_b); R_b^T omega]`
    with (v_o; omega) the world-frame spatial velocity of body b (linear part at the world origin).
    """

    def __init__(self, hm: HumanModel):
        self.hm = hm
        self.model = hm.model
        self.data = hm.create_data()
        m = self.model
        nb = m.njoints - 1
        self.n_bodies = nb
        self.R_lp = np.zeros((nb - 1, 3, 3))
        self.p_lp = np.zeros((nb - 1, 3))
        self.v = np.zeros((nb, 6))
        self.oR = np.zeros((nb, 3, 3))
        self.op = np.zeros((nb, 3))
        self.q = None
        self.nu = None
        self.stamp = 0  # incremented by every `update` (lets consumers cache per-frame terms)
        self._parent = np.array([m.parents[b + 1] - 1 for b in range(1, nb)], dtype=int)
        support = np.zeros((nb, m.nv))
        for i in range(1, m.njoints):
            for j in m.supports[i][1:]:
                jm = m.joints[j]
                support[i - 1, jm.idx_v:jm.idx_v + jm.nv] = 1.0
        self._support = support
        # revolute joints about x/y/z (the IIT models): liMi = placement * rot(axis, q), so
        # R_lp = Rpl + sin q (Rpl K) + (1 - cos q) (Rpl K^2) (Rodrigues, K = [axis]x), p_lp = ppl,
        # and the world placements by pointer doubling over the tree (log2(depth) batched products)
        # instead of reading Pinocchio's 49 oMi objects one by one; with Numba, both in one pass
        # down the tree per frame (`kinematics_kernels`), the twists too.
        axes = {"JointModelRX": (1.0, 0.0, 0.0), "JointModelRY": (0.0, 1.0, 0.0), "JointModelRZ": (0.0, 0.0, 1.0)}
        shortnames = [m.joints[i].shortname() for i in range(2, m.njoints)]
        self._fast = m.joints[1].shortname() == "JointModelFreeFlyer" and all(sn in axes for sn in shortnames)
        if self._fast:
            K = skew(np.array([axes[sn] for sn in shortnames]))
            Rpl = np.array([m.jointPlacements[i].rotation for i in range(2, m.njoints)])
            self._Rpl = Rpl
            self._RK = Rpl @ K
            self._RK2 = Rpl @ K @ K
            self._ppl = np.array([m.jointPlacements[i].translation for i in range(2, m.njoints)])
            self._iq = np.array([m.joints[i].idx_q for i in range(2, m.njoints)], dtype=np.int64)
            self._iv = np.array([m.joints[i].idx_v for i in range(2, m.njoints)], dtype=np.int64)
            self._parent64 = np.ascontiguousarray(self._parent, dtype=np.int64)
            anc = np.empty(nb + 1, dtype=int)  # index nb: the world (identity, its own ancestor)
            anc[0], anc[nb] = nb, nb
            anc[1:nb] = self._parent
            depth = np.zeros(nb, dtype=int)
            for b in range(1, nb):
                depth[b] = depth[self._parent[b - 1]] + 1
            self._anc = anc
            self._rounds = int(np.ceil(np.log2(depth.max() + 1)))
            H0 = np.zeros((nb + 1, 4, 4))
            H0[:, 3, 3] = 1.0
            H0[nb, :3, :3] = np.eye(3)
            H0[1:nb, :3, 3] = self._ppl
            self._H0 = H0
        # the fast models' placements and twists in one compiled pass down the tree (`kinematics_kernels`)
        self.compiled = self._fast and kinematics_kernels.available()
        if self.compiled:
            kinematics_kernels.warm_up()

    def use_compiled(self, on: bool) -> None:
        """The compiled placements and twists (default on the fast models when Numba is there) or
        the numpy path (``False``: the code before the kernels, for benchmarks and tests)."""
        self.compiled = bool(on) and self._fast and kinematics_kernels.available()

    def update(self, q: np.ndarray, nu: np.ndarray, a: np.ndarray | None = None,
               centroidal: bool = True) -> "FrameKinematics":
        """Kinematics at (q, nu); with the acceleration `a` also `data.a` and, if `centroidal`,
        `data.com[0]` and the centroidal momentum rate `data.dhg` (COM, world axes;
        pin.computeCentroidalMomentumTimeVariation). The batch of one frame of `update_batch`
        (same arithmetic), its arrays copied into this object's workspace."""
        kb = self.update_batch(q[None], nu[None], None if a is None else a[None], centroidal)
        self.R_lp[:], self.p_lp[:], self.v[:], self.oR[:], self.op[:] = kb.R_lp[0], kb.p_lp[0], kb.v[0], kb.oR[0], kb.op[0]
        self.q, self.nu = q, nu
        self.stamp += 1
        return self

    def update_batch(self, Q: np.ndarray, NU: np.ndarray, A: np.ndarray | None = None, centroidal: bool = True,
                     joints: tuple = ()) -> "KinematicsBatch":
        """The kinematics of F frames, (F, nq) configurations, (F, nv) velocities and optionally
        (F, nv) accelerations: one Pinocchio pass per frame (`data` holds the last frame), the
        per-body arrays of `update` stacked along a first axis of length F, computed with the
        same operations per frame (so every frame's numbers are those of a single `update`).
        `joints`: Pinocchio joint ids whose `data.v` / `data.a` (LOCAL, [linear; angular]) are
        kept per frame (the payload links' motion)."""
        d, m = self.data, self.model
        F, nb = len(Q), self.n_bodies
        Jt = np.empty((F, m.nv, 6))
        H1 = np.empty((F, 4, 4)) if self._fast else np.empty((F, nb + 1, 4, 4))
        com = dhg = None
        if A is not None and centroidal:
            com, dhg = np.empty((F, 3)), np.empty((F, 6))
        jv = {j: np.empty((F, 6)) for j in joints}
        ja = {j: np.empty((F, 6)) for j in joints} if A is not None else {}
        for f in range(F):
            q, nu = Q[f], NU[f]
            if A is None:
                pin.forwardKinematics(m, d, q, nu)
            elif centroidal:
                pin.computeCentroidalMomentumTimeVariation(m, d, q, nu, A[f])
                com[f] = d.com[0]
                dhg[f] = d.dhg.vector
            else:
                pin.forwardKinematics(m, d, q, nu, A[f])
            pin.computeJointJacobians(m, d)
            Jt[f] = d.J.T  # C-ordered (nv, 6), as `d.J.T` is
            if self._fast:
                H1[f] = d.oMi[1].homogeneous
            else:
                H1[f] = [M.homogeneous for M in d.oMi]
            for j, out in jv.items():
                out[f] = d.v[j].vector
            for j, out in ja.items():
                out[f] = d.a[j].vector
        R_lp, p_lp, oR, op = self._placements(Q, H1)
        if self._fast and self.compiled:
            v = np.empty((F, nb, 6))
            kinematics_kernels.twists(np.ascontiguousarray(NU, dtype=float), Jt, oR, op, self._parent64, self._iv, v)
            return KinematicsBatch(R_lp, p_lp, v, oR, op, com, dhg, jv, ja)
        Vw = (self._support * NU[:, None, :]) @ Jt  # (F, nb, 6) world-frame spatial velocities
        vlin = Vw[..., :3] + cross(Vw[..., 3:], op)
        v = np.empty((F, nb, 6))
        v[..., :3] = (vlin[..., None, :] @ oR)[..., 0, :]
        v[..., 3:] = (Vw[..., None, 3:] @ oR)[..., 0, :]
        return KinematicsBatch(R_lp, p_lp, v, oR, op, com, dhg, jv, ja)

    def _placements(self, Q: np.ndarray, H1: np.ndarray) -> tuple:
        """(R_lp, p_lp, oR, op) of F frames from their configurations and Pinocchio's base
        placements (fast models: `H1` (F, 4, 4)) or every joint's (others: (F, nb + 1, 4, 4))."""
        F, nb = len(Q), self.n_bodies
        if self._fast and self.compiled:
            R_lp, p_lp = np.empty((F, nb - 1, 3, 3)), np.empty((F, nb - 1, 3))
            oR, op = np.empty((F, nb, 3, 3)), np.empty((F, nb, 3))
            kinematics_kernels.placements(np.ascontiguousarray(Q, dtype=float), H1, self._iq, self._Rpl, self._RK,
                                          self._RK2, self._ppl, self._parent64, R_lp, p_lp, oR, op)
            return R_lp, p_lp, oR, op
        if self._fast:
            qj = Q[:, self._iq]
            sn, cs = np.sin(qj), np.cos(qj)
            R_lp = self._Rpl + sn[:, :, None, None] * self._RK + (1.0 - cs)[:, :, None, None] * self._RK2
            p_lp = np.repeat(self._ppl[None], F, axis=0)
            H = np.repeat(self._H0[None], F, axis=0)
            H[:, 0] = H1
            H[:, 1:nb, :3, :3] = R_lp
            anc = self._anc
            for _ in range(self._rounds):  # H_b <- H_A(b) H_b, A(b) <- A(A(b))
                H = H[:, anc] @ H
                anc = anc[anc]
            oR = np.ascontiguousarray(H[:, :nb, :3, :3])
            op = np.ascontiguousarray(H[:, :nb, :3, 3])
        else:
            oR = np.ascontiguousarray(H1[:, 1:, :3, :3])
            op = np.ascontiguousarray(H1[:, 1:, :3, 3])
            par = self._parent
            RpT = oR[:, par].transpose(0, 1, 3, 2)
            R_lp = RpT @ oR[:, 1:]
            p_lp = (RpT @ (op[:, 1:] - op[:, par])[..., None])[..., 0]
        return R_lp, p_lp, oR, op

    def placements(self, Q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World rotations (F, N_B, 3, 3) and origins (F, N_B, 3) of the bodies of F configurations:
        the `oR`, `op` of `update_batch`, bit for bit (the same operations on the same base
        placement), without the velocities, Jacobians and centroidal terms (position-only
        forward kinematics)."""
        d, m = self.data, self.model
        H1 = np.empty((len(Q), 4, 4)) if self._fast else np.empty((len(Q), self.n_bodies + 1, 4, 4))
        for f in range(len(Q)):
            pin.forwardKinematics(m, d, Q[f])
            H1[f] = d.oMi[1].homogeneous if self._fast else [M.homogeneous for M in d.oMi]
        _, _, oR, op = self._placements(Q, H1)
        return oR, op


class KinematicsBatch:
    """The per-frame kinematic terms of F frames (`FrameKinematics.update_batch`), each array
    with a first axis of length F: `R_lp` (F, n, 3, 3), `p_lp` (F, n, 3), `v` (F, N_B, 6),
    `oR` (F, N_B, 3, 3), `op` (F, N_B, 3); `com` (F, 3) and `dhg` (F, 6) (centroidal), `joint_v`,
    `joint_a`: {joint id: (F, 6)} (Pinocchio LOCAL motions of the requested joints)."""

    __slots__ = ("R_lp", "p_lp", "v", "oR", "op", "com", "dhg", "joint_v", "joint_a")

    def __init__(self, R_lp, p_lp, v, oR, op, com=None, dhg=None, joint_v=None, joint_a=None):
        self.R_lp, self.p_lp, self.v, self.oR, self.op = R_lp, p_lp, v, oR, op
        self.com, self.dhg, self.joint_v, self.joint_a = com, dhg, joint_v or {}, joint_a or {}

    def __len__(self) -> int:
        return len(self.v)

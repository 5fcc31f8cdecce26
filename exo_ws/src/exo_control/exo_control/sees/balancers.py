"""SEES spring balancers (seed 001 §3.4, §3.5.2.2, Appendix eq. 3.37-3.65): the torques the
springs apply at R1..R5, in N mm, over the samples of a movement (``theta``: (N, 6) rad).

**1-DoF linear balancers at R1 and R5** (eq. 3.1-3.2, 3.24, Fig. 3.4a): a spring of free length
``d0`` between points at ``b`` and ``e`` from the joint, stiffness chosen so that a ZFL spring
balances the load exactly,

    k = N g / (b e (1 - d0 / sqrt(b^2 + e^2)))
    M_1,s = k b e cos(theta1) (d1 - d0) / d1,   d1 = sqrt(b^2 + e^2 + 2 b e sin(theta1))
    M_5,s = k b e sin(theta5) (d5 - d0) / d5,   d5 = sqrt(b^2 + e^2 - 2 b e cos(theta5))

with ``N_1 = x1 (m_l1 + m_l1a) + l1 sum m`` and ``N_5 = a5 m2 + x5 m_l5`` (kg mm), b1 = l1,
b5 = l5, e1 = e5 = 30 mm (§3.6.1). Decision: eq. 3.24 writes ``d = sqrt(b^2 + e^2)`` (no theta
dependence); the thesis's code uses the theta-dependent lengths above, which reproduce its numbers
(R1 100 % / 92.9 %, R5 98.5 % / 97.9 % torque reduction with ZFL / NZFL springs, MOV 3, §3.6.1.1.2).

**3-DoF balancer at R2, R3, R4** (eq. 3.26-3.34): springs from link 2's CoM ``p2 = (l_h2, 0,
l_v2)`` (CS2), link 3's ``p3 = (0, -l_h3, -l_v3)`` (CS3) and a point ``n`` of link 4
(eq. 3.39/3.49: ``P4 = (n_x sin theta4 - n_z cos theta4, n_y, n_x cos theta4 + n_z)`` about R4,
CS3 axes) to the parametric points H2, H3, H4, the spring force ``F = k (P - H - D0)`` (eq. 3.26,
``actuators.springs``), and the torques

    MODEL 1 (H fixed to link 2a, GCS2):   M2 = sum_{2,3,4} (P x F)_x (GCS2),
                                          M3 = sum_{3,4} (P x F)_z (CS3 at R3), M4 = (P x F)_y (at R4)
    MODEL 2 (H_i fixed to link i-1):       each spring acts on its own joint only (eq. 3.32-3.34).

The sign convention is the thesis's: ``F`` is the force on H, so these are minus the springs'
moments on the links; the balanced (residual) torque is ``M_b = M - M_s`` (§3.5.2.3).

**Torsional springs** (eq. 3.35): ``M_i,t = k_i (Delta theta_i - theta_i,load)``, Delta theta from
the initial position.
"""
from __future__ import annotations

import numpy as np

from ..actuators.springs import torsional_torque
from .parameters import ALUMINIUM, INITIAL_DEG, LinearSprings, SeesGeometry, SeesMasses, TorsionalSprings
from .statics import G

E1 = E5 = 30.0


def linear_r1(theta, d0: float = 0.0, g: SeesGeometry = SeesGeometry(), m: SeesMasses = ALUMINIUM, e: float = E1):
    """M_1,s (N mm) of the R1 1-DoF balancer (code law, module docstring)."""
    t1 = np.atleast_2d(theta)[:, 1]
    b = g.l1
    N = g.x1 * (m.l1 + m.l1a) + g.l1 * (m.m1 + m.m2 + m.l4 + m.l5 + m.l4a + m.l2a + m.l5a + m.l2 + m.l3)
    k = N * G / (b * e * (1 - d0 / np.hypot(b, e)))
    d = np.sqrt(b**2 + e**2 + 2 * b * e * np.sin(t1))
    return k * b * e * np.cos(t1) * (d - d0) / d


def linear_r5(theta, d0: float = 0.0, g: SeesGeometry = SeesGeometry(), m: SeesMasses = ALUMINIUM, e: float = E5):
    """M_5,s (N mm) of the R5 1-DoF balancer (code law, module docstring)."""
    t5 = np.atleast_2d(theta)[:, 5]
    b = g.l5
    k = (m.m2 * g.a5 + m.l5 * g.x5) * G / (b * e * (1 - d0 / np.hypot(b, e)))
    d = np.sqrt(b**2 + e**2 - 2 * b * e * np.cos(t5))
    return k * b * e * np.sin(t5) * (d - d0) / d


def _rx(t):
    c, s = np.cos(t), np.sin(t)
    R = np.zeros((len(t), 3, 3))
    R[:, 0, 0] = 1.0
    R[:, 1, 1], R[:, 1, 2], R[:, 2, 1], R[:, 2, 2] = c, -s, s, c
    return R


def _rz(t):
    c, s = np.cos(t), np.sin(t)
    R = np.zeros((len(t), 3, 3))
    R[:, 2, 2] = 1.0
    R[:, 0, 0], R[:, 0, 1], R[:, 1, 0], R[:, 1, 1] = c, -s, s, c
    return R


def _mv(R, v):
    return (R @ v[:, :, None])[:, :, 0]


def _mtv(R, v):
    return (np.swapaxes(R, 1, 2) @ v[:, :, None])[:, :, 0]


def _cross(a, b):
    """Row-wise a x b of (N, 3) arrays (numpy's cross is slow on small arrays)."""
    return np.stack([a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1], a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
                     a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]], -1)


def _spring(P, H, k, d0):
    """Vectorized ``seed_spring_force`` over the samples (rows of P)."""
    v = P - H
    if d0 == 0.0:
        return k * v
    return k * (v - d0 * v / np.linalg.norm(v, axis=1, keepdims=True))


def spring_points(theta, point4, g: SeesGeometry = SeesGeometry()) -> dict:
    """Spring attachment points over the samples (rows of ``theta``, (N, 6) rad), mm:
    ``P2``, ``P3``, ``P4`` in GCS2; ``P3_cs3``, ``P4_cs3`` about R3 in CS2-rotated axes (Rx(theta2)^T);
    ``P4_cs4`` about R4 in CS3 axes; and the rotations ``R2``, ``R3`` (N, 3, 3)."""
    th = np.atleast_2d(np.asarray(theta, dtype=float))
    t2, t3, t4 = th[:, 2], th[:, 3], th[:, 4]
    R2, R3 = _rx(t2), _rz(t3)
    n = len(th)
    off3 = np.tile([g.r1, 0.0, g.r3], (n, 1))
    P2 = _mv(R2, np.tile([g.lh2, 0.0, g.lv2], (n, 1)))
    P3_cs3 = _mv(R3, np.tile([0.0, -g.lh3, -g.lv3], (n, 1)))
    P3 = _mv(R2, P3_cs3 + off3)
    nx, ny, nz = point4
    P4_cs4 = np.stack([nx * np.sin(t4) - nz * np.cos(t4), np.full(n, float(ny)), nx * np.cos(t4) + nz], -1)
    P4_cs3 = _mv(R3, P4_cs4 - np.array([0.0, g.r2, g.r3]))
    P4 = _mv(R2, P4_cs3 + off3)
    return {"R2": R2, "R3": R3, "P2": P2, "P3": P3, "P3_cs3": P3_cs3, "P4": P4, "P4_cs3": P4_cs3, "P4_cs4": P4_cs4}


def three_dof(theta, springs: LinearSprings, point4, d0: float = 0.0, model: int = 1,
              g: SeesGeometry = SeesGeometry(), with_forces: bool = False) -> dict:
    """{2, 3, 4: M_i,s (N mm)} of the 3-DoF balancer over the samples (module docstring); with
    ``with_forces`` also the spring points and the seed-convention forces F2, F3, F4 (GCS2 for
    MODEL 1; each spring's own frame for MODEL 2)."""
    P = spring_points(theta, point4, g)
    H2, H3, H4 = (np.asarray(h, dtype=float) for h in (springs.H2, springs.H3, springs.H4))
    if model == 1:
        F2 = _spring(P["P2"], H2, springs.k2, d0)
        F3 = _spring(P["P3"], H3, springs.k3, d0)
        F4 = _spring(P["P4"], H4, springs.k4, d0)
        M2 = sum(_cross(Pi, Fi)[:, 0] for Pi, Fi in ((P["P2"], F2), (P["P3"], F3), (P["P4"], F4)))
        F3_cs3, F4_cs3 = _mtv(P["R2"], F3), _mtv(P["R2"], F4)
        M3 = _cross(P["P3_cs3"], F3_cs3)[:, 2] + _cross(P["P4_cs3"], F4_cs3)[:, 2]
        M4 = _cross(P["P4_cs4"], _mtv(P["R3"], F4_cs3))[:, 1]
    elif model == 2:
        F2 = _spring(P["P2"], H2, springs.k2, d0)
        F3 = _spring(P["P3_cs3"], H3, springs.k3, d0)
        F4 = _spring(P["P4_cs4"], H4, springs.k4, d0)
        M2 = _cross(P["P2"], F2)[:, 0]
        M3 = _cross(P["P3_cs3"], F3)[:, 2]
        M4 = _cross(P["P4_cs4"], F4)[:, 1]
    else:
        raise ValueError(f"model must be 1 or 2, got {model}")
    out = {2: M2, 3: M3, 4: M4}
    if with_forces:
        out.update(points=P, F2=F2, F3=F3, F4=F4)
    return out


def torsional(theta, springs: TorsionalSprings, g: SeesGeometry = SeesGeometry()) -> dict:
    """{1..5: M_i,t (N mm)} of one torsional spring per joint (eq. 3.35)."""
    th = np.atleast_2d(np.asarray(theta, dtype=float))
    start = np.deg2rad(np.array([0.0 if v is None else v for v in INITIAL_DEG]))
    start[1] = g.theta1_0
    return {i: torsional_torque(springs.k[i - 1], th[:, i] - start[i], np.deg2rad(springs.theta_load_deg[i - 1]))
            for i in range(1, 6)}

"""SEES gravity torques (seed 001 §3.5.2.1, eq. 3.16-3.23), as the thesis computes them, and the
exact moments of the same weights (for the device applied to a human).

**The thesis's torques** (``seed_gravity_torques``; its code ``F_LS.m``, Appendix A), N mm, at
joint positions theta (rad, arrays over the samples of a movement), with the force vectors
``f_i = [0, 0, -m_i g]`` expressed in CS3 = ``(R2 R3)^T f``, CS4 = ``(R2 R3 R4)^T f``,
CS5 = ``(R2 R3 R5)^T f`` (eq. 3.16-3.18; R2 = Rx, R3 = Rz, R4, R5 = Ry):

* ``M1 = [x1 (m_l1 + m_l1a) + l1 sum m] g cos(theta1)`` over the links and the arm beyond R1
  (eq. 3.19);
* ``M2`` (eq. 3.20) with the horizontal lever arms ``h_2,i = -rho_i cos(theta2 + atan2(-v_i, h_3,i))``,
  ``rho_i = sqrt(h_3,i^2 + v_i^2)``, ``h_3,i = h_4,i sin(theta3)`` and the code's
  ``r2 cos(theta3) cos(theta2)`` lever of the device links, the link-3 term and no link-2 term.
  Decision: eq. 3.20 writes ``j rho cos(theta2 + atan(-v/h))`` with ``j = +1`` for
  Delta theta3 >= 0; the code uses ``(-1)^j`` with j = 1 / 2, i.e. -1 / +1, which is the
  quadrant-correct ``-rho cos(theta2 + atan2(-v, h))`` for both signs of h (atan and atan2
  differ by pi when h < 0). The code's form is the one that reproduces Table 3.9;
* ``M3 = sum f_y,CS3 |h_4,i| + r2 f_x,CS3`` (device links), ``+ l_h3 f_l3x,CS3``, ``+ sum f_y |h_4,i|``
  (arm) (eq. 3.21);
* ``M4 = x4 (f_l4 + f_l4a)_x,CS4 + l4 (f_2 + f_l5 + f_l5a)_x,CS4 + a4 f_1x,CS4`` (eq. 3.22): the
  forearm masses act at the elbow;
* ``M5 = a5 f_2x,CS5 + x5 f_l5x,CS5`` (eq. 3.23).

Here ``h_4 = l4 sin(theta4)``, ``v_4 = -l4 cos(theta4)`` and likewise for the CoMs at ``x4``,
``a4`` on link 4 and ``x5``, ``a5`` on link 5; link 4a sits ``l_5a`` above link 4's CoM, link 5a
``l_v5a`` above the elbow.

**Exact moments** (``exact_gravity_moments``): the moment about each joint axis (through its
origin, ``kinematics.joint_frames``) of the weights of everything beyond that joint, from the
same kinematics. They equal the thesis's ``M5`` exactly; ``M2``..``M4`` differ (the thesis
drops the forearm's extension beyond the elbow in ``M4``, and the r2 lever of the arm masses in
``M2``): e.g. 6645 vs 7840 N mm in R4 at the initial configuration. Decision: the design
(optimisation, the tables) uses the thesis's torques; the device acting on a human uses the
exact moments of the device's own links.
"""
from __future__ import annotations

import numpy as np

from ..exo_model.loads import cross3
from .kinematics import joint_frames, rot_x, rot_y, rot_z
from .parameters import ALUMINIUM, SeesGeometry, SeesMasses

G = 9.81


def _cs(theta2, theta3, extra=None):
    """(N, 3, 3) rotations R2 R3 (and R2 R3 Ry(extra))."""
    out = []
    for i in range(len(theta2)):
        R = rot_x(theta2[i]) @ rot_z(theta3[i])
        out.append(R if extra is None else R @ rot_y(extra[i]))
    return np.array(out)


def _fx_fy(R, m):
    """x and y components of (R^T [0, 0, -m g]) for each sample."""
    f = np.array([0.0, 0.0, -m * G])
    local = np.einsum("nji,j->ni", R, f)
    return local[:, 0], local[:, 1]


def seed_gravity_torques(theta, g: SeesGeometry = SeesGeometry(), m: SeesMasses = ALUMINIUM) -> dict:
    """{1..5: M_i (N mm)} of the thesis at ``theta`` ((N, 6) rad), see the module docstring."""
    th = np.atleast_2d(np.asarray(theta, dtype=float))
    t1, t2, t3, t4, t5 = (th[:, i] for i in range(1, 6))
    s3, c3, s4, c4, s5, c5 = np.sin(t3), np.cos(t3), np.sin(t4), np.cos(t4), np.sin(t5), np.cos(t5)
    c2, s2 = np.cos(t2), np.sin(t2)

    def h2(h4i, v):  # horizontal lever about R2 (decision in the module docstring)
        h3 = h4i * s3
        return -np.sqrt(h3**2 + v**2) * np.cos(t2 + np.arctan2(-v, h3))

    h4 = g.l4 * s4
    v4 = -g.l4 * c4
    lever_r2 = g.r2 * c3 * c2
    M1 = ((m.l1 + m.l1a) * g.x1 + g.l1 * (m.m1 + m.m2 + m.l4 + m.l5 + m.l4a + m.l2a + m.l5a + m.l2 + m.l3)) * G * np.cos(t1)
    M2 = ((h2(g.x4 * s4, -g.x4 * c4) + lever_r2) * m.l4 * G
          + (h2(g.x4 * s4, -g.x4 * c4 + g.l5a) + lever_r2) * m.l4a * G
          + (h2(h4, v4 + g.lv5a) + lever_r2) * m.l5a * G
          + ((g.lh3 * c3) * c2 + (g.r3 - g.lv3) * s2) * m.l3 * G
          + m.m1 * G * h2(g.a4 * s4, -g.a4 * c4)
          + m.m2 * G * h2(h4 + g.a5 * s5, v4 - g.a5 * c5)
          + (h2(h4 + g.x5 * s5, v4 - g.x5 * c5) + lever_r2) * m.l5 * G)
    R3 = _cs(t2, t3)
    M3 = np.zeros_like(t1)
    for mass, lever in ((m.l4, g.x4 * s4), (m.l4a, g.x4 * s4), (m.l5a, h4), (m.l5, h4 + g.x5 * s5)):
        fx, fy = _fx_fy(R3, mass)
        M3 += fy * np.abs(lever) + fx * g.r2
    fx, _ = _fx_fy(R3, m.l3)
    M3 += fx * g.lh3
    for mass, lever in ((m.m1, g.a4 * s4), (m.m2, h4 + g.a5 * s5)):
        M3 += _fx_fy(R3, mass)[1] * np.abs(lever)
    R4 = _cs(t2, t3, t4)
    M4 = np.zeros_like(t1)
    for mass, lever in ((m.l4, g.x4), (m.l5, g.l4), (m.l4a, g.x4), (m.l5a, g.l4), (m.m1, g.a4), (m.m2, g.l4)):
        M4 += _fx_fy(R4, mass)[0] * lever
    R5 = _cs(t2, t3, t5)
    M5 = _fx_fy(R5, m.m2)[0] * g.a5 + _fx_fy(R5, m.l5)[0] * g.x5
    return {1: M1, 2: M2, 3: M3, 4: M4, 5: M5}


def mass_points(theta, g: SeesGeometry = SeesGeometry(), m: SeesMasses = ALUMINIUM, frames=None) -> list:
    """[(mass kg, position mm in GCS2, first joint it lies beyond (2..5))] of the device links
    beyond R2 and the arm masses at the holders' CoM positions (kinematics of the module docstring)."""
    F = joint_frames(theta, g)
    A, u4, u5, o3, o4 = F["A"], F["u4"], F["u5"], F["o3"], F["o4"]
    ez = np.array([0.0, 0.0, 1.0])
    return [(m.l2, F["R2"] @ np.array([g.lh2, 0.0, g.lv2]), 2),
            (m.l3, o3 + A @ np.array([0.0, -g.lh3, -g.lv3]), 3),
            (m.l4, o4 + A @ (g.x4 * u4), 4),
            (m.l4a, o4 + A @ (g.x4 * u4 + g.l5a * ez), 4),
            (m.l5a, o4 + A @ (g.l4 * u4 + g.lv5a * ez), 4),
            (m.m1, o4 + A @ (g.a4 * u4), 4),
            (m.l5, o4 + A @ (g.l4 * u4 + g.x5 * u5), 5),
            (m.m2, o4 + A @ (g.l4 * u4 + g.a5 * u5), 5)]


def exact_gravity_moments(theta, g: SeesGeometry = SeesGeometry(), m: SeesMasses = ALUMINIUM,
                          gravity=(0.0, 0.0, -G), cache=None) -> dict:
    """{2..5: moment (N mm) of the weights beyond R_i about R_i's axis} at one configuration:
    ``sum_k (p_k - o_i) x (m_k g) . x_i = (g x x_i) . sum_k m_k (p_k - o_i)``; ``cache``:
    ``(joint_frames(theta), mass_points(theta))`` if already computed."""
    F, pts = cache if cache is not None else (joint_frames(theta, g), None)
    pts = pts if pts is not None else mass_points(theta, g, m, F)
    W = np.asarray(gravity, dtype=float)
    mass = np.array([p[0] for p in pts])
    pos = np.array([p[1] for p in pts])
    first = np.array([p[2] for p in pts])
    out = {}
    for i in (2, 3, 4, 5):
        sel = first >= i
        lever = mass[sel] @ pos[sel] - mass[sel].sum() * F[f"o{i}"]
        out[i] = float(cross3(W, F[f"x{i}"]) @ lever)
    return out

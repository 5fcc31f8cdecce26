"""Ground reaction of the feet without force shoes: which feet touch, and how the wrench splits.

Many labs have the suit only. Without shoes the feet's external wrenches are unknown; the six
centroidal equations of Task 1 (seed 003 eq. 10) determine one unknown 6-D wrench, so

- the *total* ground wrench is identifiable when every other external wrench is known (hands
  free or measured, payload, exoskeleton): W_g = h_dot_G - [m g; 0] - sum_known G_X*_b f_b,
  world axes about the centre of mass G;
- with one foot in contact it is that foot's wrench;
- with two feet it is not identifiable by itself (a wrench can flow from one foot to the other
  through the body, the same indeterminacy as two hands). Decision (documented rule, the lever
  rule on the centre of pressure): the total wrench gives the ground's centre of pressure c_p on
  the floor plane z_f (M_G = (c_p - G) x F + tau_z z); each foot takes the share
  w_R = clamp(((c_p - p_L) . (p_R - p_L)) / |p_R - p_L|^2, 0, 1), w_L = 1 - w_R of the force
  (the projection of c_p on the segment between the two soles, horizontal plane) and of the free
  moment tau_z, applied at its sole point shifted by the same offset delta = c_p - (w_L p_L +
  w_R p_R) (delta is across the feet, or forward/back along the foot: each foot's own centre of
  pressure stays next to its sole), so that the two wrenches sum to the total exactly. Standing
  symmetrically: 50/50 under the ankles; leaning over one foot: all on it. It ignores the internal
  wrench the two legs may push against each other (not observable without shoes: the estimate is
  flagged "estimated contacts"). With a vertical force below `min_vertical_force` (no clear
  support) the shares follow the CoM projection instead and the forces act at the soles;
- with no foot in contact (a jump) the ground wrench is zero.

Which feet touch: the recording's own contact flags when it has them (MVN footContacts), else
`ContactDetector`: a foot touches when its sole is within `height_tol` (m) of the floor and
moves slower than `speed_tol` (m/s); the floor is the lowest sole height seen so far in the
session (a standing subject sets it in the first frame).
"""
from __future__ import annotations

import numpy as np

FEET = ("LeftFoot", "RightFoot")


class ContactDetector:
    """Feet in contact from their sole heights and speeds (see the module docstring)."""

    def __init__(self, height_tol: float = 0.03, speed_tol: float = 0.3):
        self.height_tol, self.speed_tol = float(height_tol), float(speed_tol)
        self.floor: float | None = None
        self._last: tuple[float, np.ndarray] | None = None

    def update(self, t: float, soles: np.ndarray) -> tuple[bool, ...]:
        """`soles` (F, 3): world sole points of the feet at time `t` (s); contact per foot."""
        soles = np.asarray(soles, dtype=float)
        low = float(soles[:, 2].min())
        self.floor = low if self.floor is None else min(self.floor, low)
        speed = np.zeros(len(soles))
        if self._last is not None and t > self._last[0]:
            speed = np.linalg.norm(soles - self._last[1], axis=1) / (t - self._last[0])
        self._last = (t, soles.copy())
        return tuple(bool(z - self.floor <= self.height_tol and s <= self.speed_tol)
                     for z, s in zip(soles[:, 2], speed))


def foot_shares(point: np.ndarray, soles: np.ndarray, contact) -> np.ndarray:
    """Share of the ground wrench per foot: all on a single foot in contact, the projection of
    `point` (the centre of pressure, or the CoM) on the segment between two, 0 for none."""
    return np.array(_shares(np.asarray(point, dtype=float).tolist(), np.asarray(soles, dtype=float).tolist(),
                            [bool(c) for c in contact]))


def _shares(point: list, soles: list, on: list) -> list:
    """`foot_shares` on Python floats (a few us instead of ~40 us of numpy calls on 3-vectors)."""
    w = [0.0] * len(soles)
    idx = [i for i, c in enumerate(on) if c]
    if len(idx) == 1:
        w[idx[0]] = 1.0
    elif len(idx) >= 2:
        (ax, ay), (bx, by) = soles[idx[0]][:2], soles[idx[1]][:2]
        dx, dy = bx - ax, by - ay
        den = dx * dx + dy * dy
        r = 0.5 if den < 1e-12 else min(max(((point[0] - ax) * dx + (point[1] - ay) * dy) / den, 0.0), 1.0)
        w[idx[0]], w[idx[1]] = 1.0 - r, r
    return w


def _cross(a, b) -> list:
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _cop(W: list, com: list, floor_z: float):
    """(c_p on the plane z = floor_z, free moment tau_z) of the ground wrench W (world axes about
    `com`), None when its vertical force is too small to define one."""
    fx, fy, fz, mx, my, mz = W
    if fz < 1e-6:
        return None
    rz = floor_z - com[2]
    rx = (rz * fx - my) / fz
    ry = (mx + rz * fy) / fz
    tau = mz - (rx * fy - ry * fx)
    return [com[0] + rx, com[1] + ry, com[2] + rz], tau


def split_ground_wrench(W_g: np.ndarray, com: np.ndarray, soles: np.ndarray, contact,
                        min_vertical_force: float = 10.0) -> np.ndarray:
    """Foot wrenches (F, 6), world axes about `com`, of the ground wrench W_g (see the module
    docstring); their sum is W_g when a foot is in contact, zero when none is. Computed on Python
    floats: with numpy on 3-vectors it was ~0.3 ms a frame of calls (2026-12-17, py-spy of the
    suit-only re-estimation), now ~20 us."""
    on = [bool(c) for c in contact]
    n = len(on)
    out = np.zeros((n, 6))
    if not any(on):
        return out
    W = np.asarray(W_g, dtype=float).tolist()
    G = np.asarray(com, dtype=float).tolist()
    S = np.asarray(soles, dtype=float).tolist()
    zs = [S[i][2] for i in range(n) if on[i]]
    floor_z = sum(zs) / len(zs)
    cop = _cop(W, G, floor_z) if W[2] >= min_vertical_force else None
    F = W[:3]
    if cop is None:  # no clear support: CoM-projection shares, forces at the soles, moment shared
        w = _shares(G, S, on)
        arms = [[S[i][k] - G[k] for k in range(3)] for i in range(n)]
        tot = [0.0, 0.0, 0.0]
        for i in range(n):
            m = _cross(arms[i], [w[i] * f for f in F])
            tot = [tot[k] + m[k] for k in range(3)]
        resid = [W[3 + k] - tot[k] for k in range(3)]
        for i in range(n):
            f = [w[i] * c for c in F]
            m = _cross(arms[i], f)
            out[i] = f + [m[k] + w[i] * resid[k] for k in range(3)]
        return out
    c_p, tau = cop
    w = _shares(c_p, S, on)
    mid = [sum(w[i] * S[i][k] for i in range(n)) for k in range(3)]
    delta = [c_p[k] - mid[k] for k in range(3)]
    for i in range(n):
        if w[i] == 0.0:
            continue
        f = [w[i] * c for c in F]
        m = _cross([S[i][k] + delta[k] - G[k] for k in range(3)], f)
        out[i] = f + [m[0], m[1], m[2] + w[i] * tau]
    return out

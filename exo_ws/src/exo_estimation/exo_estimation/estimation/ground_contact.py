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

from exo_estimation.estimation.kinematics_terms import cross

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
    contact = np.asarray(contact, dtype=bool)
    w = np.zeros(len(soles))
    on = np.flatnonzero(contact)
    if len(on) == 1:
        w[on[0]] = 1.0
    elif len(on) >= 2:
        a, b = soles[on[0], :2], soles[on[1], :2]
        d = b - a
        den = float(d @ d)
        r = 0.5 if den < 1e-12 else float(np.clip((point[:2] - a) @ d / den, 0.0, 1.0))
        w[on[0]], w[on[1]] = 1.0 - r, r
    return w


def centre_of_pressure(W_g: np.ndarray, com: np.ndarray, floor_z: float) -> tuple[np.ndarray, float] | None:
    """(c_p on the plane z = floor_z, free moment tau_z) of the ground wrench W_g (world axes
    about `com`), None when its vertical force is too small to define one."""
    F, M = W_g[:3], W_g[3:]
    if F[2] < 1e-6:
        return None
    rz = floor_z - com[2]
    rx = (rz * F[0] - M[1]) / F[2]
    ry = (M[0] + rz * F[1]) / F[2]
    tau = M[2] - (rx * F[1] - ry * F[0])
    return com + np.array([rx, ry, rz]), float(tau)


def split_ground_wrench(W_g: np.ndarray, com: np.ndarray, soles: np.ndarray, contact,
                        min_vertical_force: float = 10.0) -> np.ndarray:
    """Foot wrenches (F, 6), world axes about `com`, of the ground wrench W_g (see the module
    docstring); their sum is W_g when a foot is in contact, zero when none is."""
    contact = np.asarray(contact, dtype=bool)
    out = np.zeros((len(soles), 6))
    if not contact.any():
        return out
    floor_z = float(np.mean(soles[contact, 2]))
    cop = centre_of_pressure(W_g, com, floor_z) if W_g[2] >= min_vertical_force else None
    F = W_g[:3]
    if cop is None:  # no clear support: CoM-projection shares, forces at the soles, moment shared
        w = foot_shares(com, soles, contact)
        resid = W_g[3:] - sum(cross(soles[i] - com, w[i] * F) for i in range(len(soles)))
        for i in range(len(soles)):
            out[i] = np.r_[w[i] * F, cross(soles[i] - com, w[i] * F) + w[i] * resid]
        return out
    c_p, tau = cop
    w = foot_shares(c_p, soles, contact)
    delta = c_p - w @ soles
    for i in range(len(soles)):
        if w[i] == 0.0:
            continue
        f = w[i] * F
        out[i] = np.r_[f, cross(soles[i] + delta - com, f) + [0.0, 0.0, w[i] * tau]]
    return out

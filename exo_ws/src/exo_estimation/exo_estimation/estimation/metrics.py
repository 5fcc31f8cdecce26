"""Per-frame effort and tuning metrics (seed 003 §V).

Effort (eq. 18-19 per frame): Euclidean norm of the joint-torque vector, N m, over the whole body
and over each body area (torso, left/right arm, left/right leg; `model.body_areas`).
Tuning metric (eq. 17): `||meas - estim|| / ||meas||` per sensor group (dimensionless); NaN when
the group is absent or its measurement is zero.
"""
from __future__ import annotations

import math

import numpy as np


def _norm(x: np.ndarray) -> float:
    return float(np.sqrt(np.sum(x * x)))


def effort(tau: np.ndarray, area_of_joint: np.ndarray, areas: tuple[str, ...]) -> tuple[float, dict[str, float]]:
    """Whole-body and per-area torque norms; `area_of_joint[k]` is the index in `areas` of joint k."""
    sq = tau * tau
    per = np.sqrt(np.bincount(area_of_joint, weights=sq, minlength=len(areas)))
    return float(np.sqrt(np.sum(sq))), dict(zip(areas, per.tolist()))


def relative_error(meas: np.ndarray, estim: np.ndarray) -> float:
    meas = np.asarray(meas, dtype=float).ravel()
    if meas.size == 0:
        return float("nan")
    den = math.sqrt(float(meas @ meas))
    if den == 0.0:
        return float("nan")
    r = meas - np.asarray(estim, dtype=float).ravel()
    return math.sqrt(float(r @ r)) / den

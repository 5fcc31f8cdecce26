"""Task 1 of the stack of tasks (seed 003 §II-D-1, eq. 9-10): all links' external wrenches.

Unknowns: the external wrench f_b of every body (body frame, [N; N m] about the origin). Each has
a Gaussian "measurement": the shoe / exoskeleton / payload value with its covariance, zero with
`unmeasured_wrench_cov` for the links known to be free, or zero with the wide
`unknown_wrench_prior_cov` for the non-instrumented links (the hand on the screen frame). The
centroidal constraint (eq. 10, with gravity and the angular part, docs/models/estimator.md)
    sum_b  G_X*_b f_b  =  h_dot_G - [m g; 0]
(G: the centroidal frame, COM origin, world axes; h_dot_G from the kinematics with
`pin.computeCentroidalMomentumTimeVariation`) is a 6-D measurement with `centroidal_cov`.
The MAP of this linear Gaussian problem is closed form (information filter / Woodbury):
    f = y + P A^T (A P A^T + Sigma_c)^-1 (b - A y),
with P the block-diagonal covariance and A = [G_X*_b]. One unknown 6-D wrench is determined by
the six equations; two or more are not (a wrench can flow from one hand to the other through
the body): `NotIdentifiable` is raised instead of inventing a split (seed 003; docs/models/estimator.md).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from exo_estimation.errors import NotIdentifiable
from exo_estimation.estimation.kinematics_terms import skew
from exo_estimation.linalg import solve1 as _solve1

_EYE6 = np.eye(6)


@dataclass
class Task1Result:
    wrenches: np.ndarray  # (N_B, 6) posterior means, body frames
    unknown_bodies: tuple[int, ...]
    residual: np.ndarray  # (6,) b - A y before the update (N, N m): the unexplained wrench


def centroidal_maps(oR: np.ndarray, op: np.ndarray, com: np.ndarray) -> np.ndarray:
    """G_X*_b (..., N_B, 6, 6): body-frame wrench -> world axes about the COM, for the body
    poses `oR` (..., N_B, 3, 3), `op` (..., N_B, 3) and the COM `com` (..., 3) of one frame or
    of a batch of frames (leading axis)."""
    A = np.zeros(oR.shape[:-2] + (6, 6))
    A[..., :3, :3] = oR
    A[..., 3:, 3:] = oR
    A[..., 3:, :3] = skew(op - com[..., None, :]) @ oR
    return A


def solve_task1(A: np.ndarray, y: np.ndarray, P: np.ndarray, b: np.ndarray, centroidal_cov: float,
                unknown_bodies: tuple[int, ...], body_names: tuple[str, ...]) -> Task1Result:
    """MAP of the external wrenches. `A` (N_B,6,6) from `centroidal_maps`, `y` (N_B,6) means,
    `P` (N_B,6) variances, `b` (6,) = h_dot_G - [m g; 0]. One frame of `solve_task1_batch`."""
    f, resid = solve_task1_batch(A[None], y[None], P[None], b[None], centroidal_cov, unknown_bodies, body_names)
    return Task1Result(wrenches=f[0], unknown_bodies=tuple(unknown_bodies), residual=resid[0])


def check_identifiable(unknown_bodies: tuple[int, ...], body_names: tuple[str, ...]) -> None:
    """`NotIdentifiable` when more than one body's wrench is unknown (see the module docstring)."""
    if len(unknown_bodies) > 1:
        names = [body_names[u] for u in unknown_bodies]
        raise NotIdentifiable(
            f"task 1: {len(names)} unmeasured 6-D wrenches ({', '.join(names)}) but only the 6 "
            "centroidal equations: a wrench can flow between them through the body; measure all but one")


def solve_task1_batch(A: np.ndarray, y: np.ndarray, P: np.ndarray, b: np.ndarray, centroidal_cov: float,
                      unknown_bodies: tuple[int, ...], body_names: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
    """`solve_task1` of F frames with the same unknown bodies: `A` (F,N_B,6,6), `y`, `P`
    (F,N_B,6), `b` (F,6) -> (wrenches (F,N_B,6), residuals (F,6)); each frame's numbers are
    those of a one-frame solve (the same products with a leading frame axis)."""
    check_identifiable(tuple(unknown_bodies), body_names)
    F, nb = A.shape[0], A.shape[1]
    AP = A * P[..., None, :]  # A_b diag(P_b)
    Aw = A.transpose(0, 2, 1, 3).reshape(F, 6, 6 * nb)  # [A_0 ... A_NB]
    APw = AP.transpose(0, 2, 1, 3).reshape(F, 6, 6 * nb)
    S = APw @ Aw.transpose(0, 2, 1) + centroidal_cov * _EYE6
    resid = b - (Aw @ y.reshape(F, 6 * nb, 1))[..., 0]
    lam = _solve1(S, resid)  # S is SPD (centroidal_cov > 0)
    f = y + (lam[:, None, :] @ APw).reshape(F, nb, 6)
    return f, resid

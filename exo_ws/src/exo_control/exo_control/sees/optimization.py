"""SEES spring design over a movement (seed 001 §3.6): the torque-reduction metric and the two
optimisations (linear springs of the 3-DoF balancer; one torsional spring per joint).

**Balanced torque and reduction.** ``M_i,b = M_i - M_i,s`` (§3.5.2.3: gravity minus spring,
``statics.seed_gravity_torques`` and ``balancers``); the "torque reduction" of Tables 3.4, 3.7,
3.9 is

    red_i = 100 (1 - rms(M_i,b) / rms(M_i))          (%, rms over the movement's 101 samples)

(decision: the seed does not define it; this form reproduces R1 100 / 92.9 % and R5 98.5 /
97.9 % with ZFL / NZFL springs, §3.6.1.1.2, and the tables through the case studies).

**Linear springs** (§3.6.1): minimise ``sum_i rms(M_i,b)`` (i = 2..4; R1 and R5 do not depend on
the variables; the code adds them) over the 12 parameters (H2, k2, H3, k3, H4, k4) with
``|h| <= 200 mm`` per coordinate, ``0.1 <= k <= 5 N/mm`` and each H outside the cylinder of radius
65 mm about the x axis through (y, z) = (0, -42.5) mm (the code's ``F_nlc.m``). Decision: the
seed's "|H_i| <= 200 mm" is read per coordinate, as the case-study 2 optimum has |H4| = 208 mm;
the thesis's MultiStart fmincon is replaced by SLSQP from given starts (scipy).

**Torsional springs** (§3.6.2): minimise ``sum_i rms(M_i - k_i (Delta theta_i - theta_i,load))``
with ``0.1 <= k_i <= 20000 N mm/rad``, ``|theta_i,load| <= 180 deg``. The objective separates by
joint and each term is a linear least-squares fit of ``M_i`` against ``Delta theta_i`` in
(k, k theta_load): solved per joint (unconstrained fit, then the bounds by a bounded
least-squares on (k, theta_load)). It reproduces Table 3.10.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares, minimize

from .balancers import linear_r1, linear_r5, three_dof, torsional
from .kinematics import movement
from .parameters import ALUMINIUM, INITIAL_DEG, LinearSprings, SeesGeometry, SeesMasses, TorsionalSprings
from .statics import seed_gravity_torques

H_LIMIT = 200.0
K_BOUNDS = (0.1, 5.0)
CYLINDER = (65.0, 0.0, -42.5)        # radius, y, z (mm)
KT_BOUNDS = (0.1, 20000.0)
THETA_LOAD_LIMIT = 180.0


def rms(x) -> float:
    return float(np.sqrt(np.mean(np.square(x))))


def reduction(M, M_b) -> float:
    """Torque reduction (%) of the balanced torque ``M_b`` against the gravity torque ``M``."""
    return 100.0 * (1.0 - rms(M_b) / rms(M))


@dataclass(frozen=True)
class LinearCase:
    """A linear-spring evaluation: springs, SPRING 4 point, free length d0 (mm), 3-DoF model."""

    springs: LinearSprings
    point4: tuple
    d0: float = 0.0
    model: int = 1


def linear_balance(mov: int, case: LinearCase, g: SeesGeometry = SeesGeometry(), m: SeesMasses = ALUMINIUM) -> dict:
    """{i: (M_i, M_i,b)} for R1..R5 over movement ``mov`` with the 1-DoF balancers at R1, R5 and
    the 3-DoF balancer at R2..R4 (N mm)."""
    th = movement(mov, g)
    M = seed_gravity_torques(th, g, m)
    S = three_dof(th, case.springs, case.point4, case.d0, case.model, g)
    S[1] = linear_r1(th, case.d0, g, m)
    S[5] = linear_r5(th, case.d0, g, m)
    return {i: (M[i], M[i] - S[i]) for i in range(1, 6)}


def linear_reductions(mov: int, case: LinearCase, g: SeesGeometry = SeesGeometry(), m: SeesMasses = ALUMINIUM) -> dict:
    """{i: torque reduction (%)} for R1..R5 (Tables 3.4, 3.7, 3.9 list R2..R4)."""
    return {i: reduction(M, Mb) for i, (M, Mb) in linear_balance(mov, case, g, m).items()}


def linear_objective(x, mov: int, point4, d0: float, model: int = 1, g: SeesGeometry = SeesGeometry(),
                     m: SeesMasses = ALUMINIUM, _cache={}) -> float:
    """sum_{i=2..4} rms(M_i,b) (N mm) of the 12-vector ``x`` (``LinearSprings.vector`` order)."""
    key = (mov, g, m)
    if key not in _cache:
        th = movement(mov, g)
        _cache.clear()
        _cache[key] = (th, seed_gravity_torques(th, g, m))
    th, M = _cache[key]
    S = three_dof(th, LinearSprings.from_vector(x), point4, d0, model, g)
    return sum(rms(M[i] - S[i]) for i in (2, 3, 4))


def optimize_linear(mov: int, point4, d0: float = 0.0, starts=None, model: int = 1,
                    g: SeesGeometry = SeesGeometry(), m: SeesMasses = ALUMINIUM) -> tuple[LinearSprings, float]:
    """(best springs, objective N mm) of the §3.6.1 problem from each start (12-vectors)."""
    bounds = [(-H_LIMIT, H_LIMIT)] * 3 + [K_BOUNDS]
    bounds = bounds * 3
    r, yc, zc = CYLINDER
    cons = [{"type": "ineq", "fun": (lambda x, i=i: (x[i + 1] - yc) ** 2 + (x[i + 2] - zc) ** 2 - r**2)}
            for i in (0, 4, 8)]
    best = None
    for x0 in (starts if starts is not None else [np.array([0, 0, 150, 1] * 3, dtype=float)]):
        res = minimize(linear_objective, np.asarray(x0, dtype=float), args=(mov, point4, d0, model, g, m),
                       method="SLSQP", bounds=bounds, constraints=cons, options={"maxiter": 500, "ftol": 1e-9})
        if best is None or res.fun < best.fun:
            best = res
    return LinearSprings.from_vector(best.x), float(best.fun)


def torsional_balance(mov: int, springs: TorsionalSprings, g: SeesGeometry = SeesGeometry(),
                      m: SeesMasses = ALUMINIUM) -> dict:
    """{i: (M_i, M_i,b)} with one torsional spring per joint (N mm)."""
    th = movement(mov, g)
    M = seed_gravity_torques(th, g, m)
    S = torsional(th, springs, g)
    return {i: (M[i], M[i] - S[i]) for i in range(1, 6)}


def optimize_torsional(mov: int, g: SeesGeometry = SeesGeometry(), m: SeesMasses = ALUMINIUM) -> TorsionalSprings:
    """The §3.6.2 optimum: per joint, bounded least squares of M_i ~ k (Delta theta - theta_load)."""
    th = movement(mov, g)
    M = seed_gravity_torques(th, g, m)
    start = np.deg2rad(np.array([0.0 if v is None else v for v in INITIAL_DEG]))
    start[1] = g.theta1_0
    ks, loads = [], []
    lim = np.deg2rad(THETA_LOAD_LIMIT)
    for i in range(1, 6):
        dth = th[:, i] - start[i]
        A = np.vstack([dth, -np.ones_like(dth)]).T
        k0, L0 = np.linalg.lstsq(A, M[i], rcond=None)[0]
        x0 = np.array([np.clip(k0, *KT_BOUNDS), np.clip(L0 / k0 if k0 else 0.0, -lim, lim)])
        res = least_squares(lambda x: x[0] * (dth - x[1]) - M[i], x0,
                            bounds=([KT_BOUNDS[0], -lim], [KT_BOUNDS[1], lim]), xtol=1e-12, ftol=1e-12)
        ks.append(float(res.x[0]))
        loads.append(float(np.rad2deg(res.x[1])))
    return TorsionalSprings(tuple(ks), tuple(loads))

"""The anchor reactions that keep a device in static equilibrium (its frame on the trunk/pelvis).

A device pushes the human's limbs with support wrenches ``(f_i at p_i, m_i)`` (world). Its frame
is strapped to one or more anchor links (hip belt, thoracic harness, back plate) at anchor points
``a_j`` with shares ``s_j`` (``sum s_j = 1``). With its weight ``m_dev g`` at ``c``, the anchors
must apply to the human, in total about the reference anchor point ``a_0`` (world),

    F_a = m_dev g - sum_i f_i
    M_a = - sum_i [(p_i - a_0) x f_i + m_i] + (c - a_0) x m_dev g

so that the device is in equilibrium (``loads.ExoLoads.imbalance`` = 0). Anchor j takes the force
``s_j F_a`` and the couple ``s_j [M_a - (a_j - a_0) x F_a]``: the shares add up to ``(F_a, M_a)``
about ``a_0`` for any split (the split itself is statically indeterminate: a parameter). This is
PAEXO's belt couple (docs/models/paexo.md) generalized to any device and any set of anchors.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ExoParameterError
from .loads import cross3


@dataclass(frozen=True)
class Anchor:
    """A link the device frame is strapped to: ``point`` (m, link frame) and ``share`` of the load."""

    link: str
    point: tuple = (0.0, 0.0, 0.0)
    share: float = 1.0


def check_anchors(anchors, parameter: str = "anchors") -> tuple:
    """Validated anchors: at least one, finite points, shares >= 0 adding up to 1."""
    anchors = tuple(a if isinstance(a, Anchor) else Anchor(*a) for a in anchors)
    if not anchors:
        raise ExoParameterError(parameter, "at least one anchor link is needed")
    total = 0.0
    for a in anchors:
        p = np.asarray(a.point, dtype=float)
        if not isinstance(a.link, str) or not a.link:
            raise ExoParameterError(parameter, f"anchor link must be a link name, got {a.link!r}")
        if p.shape != (3,) or not np.all(np.isfinite(p)):
            raise ExoParameterError(parameter, f"anchor point of {a.link} must be 3 finite numbers (m)")
        if not (math.isfinite(a.share) and a.share >= 0.0):
            raise ExoParameterError(parameter, f"share of {a.link} must be >= 0, got {a.share}")
        total += a.share
    if abs(total - 1.0) > 1e-9:
        raise ExoParameterError(parameter, f"anchor shares must add up to 1, got {total}")
    return anchors


def anchor_loads(applied, anchor_points_world, shares, mass: float, com_world, gravity) -> list:
    """World (force, couple) on each anchor (module docstring).

    ``applied``: iterable of ``(point_world, force_world, moment_world)`` of the support wrenches
    on the limbs; ``anchor_points_world``: (k, 3) world anchor points, the first is ``a_0``.
    """
    a = np.asarray(anchor_points_world, dtype=float).reshape(-1, 3)
    W = float(mass) * np.asarray(gravity, dtype=float)
    F = W.copy()
    M = cross3(np.asarray(com_world, float) - a[0], W)
    for p, f, m in applied:
        F -= f
        M -= cross3(np.asarray(p, float) - a[0], f) + m
    return [(s * F, s * (M - cross3(aj - a[0], F))) for aj, s in zip(a, shares)]

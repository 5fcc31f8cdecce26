"""Static force of a McKibben pneumatic muscle, six-coefficient exponential law.

Seed 000 eq. 1.9 (Pitel and Tothova's fit, Paterna's Table 2.2 for FESTO DMSP) and seed 002
eq. 5.2 (the "Sarosi form", Lo Piccolo's Table 5.2 for FESTO MAS-20-200N) are the same law:

    F(p, k) = (a1 p + a2) exp(a3 k) + a4 k p + a5 p + a6                (N)

``p`` the supply pressure in **kPa**, ``k`` the contraction ratio in **%** of the nominal length
(``k = 100 (L0 - L) / L0``; negative = stretched). The seeds do not state the units; only kPa
and % reproduce the datasheet forces: DMSP-10 gives F(800 kPa, 0) = 648.9 N against the
catalogue's 630 N at 8 bar (seed 000 §2.1). The law is a fit: outside ``[k_min, k_max]`` it is
not defined by the seeds, and a negative value (a muscle cannot push) is returned as 0 with
``clamped`` set.

Coefficient sets (a1 .. a6):

* ``DMSP-10`` (seed 000 Table 2.2): 0.01534, 130.8, -0.3972, -0.02605, 0.7911, -127.1;
  max contraction 25 %, pre-tension 3 %, 0-8 bar (Table 2.1);
* ``DMSP-20`` (seed 000 Table 2.2): 0.0524, 257.6, -0.3758, -0.08396, 2.583, -242.6; 0-6 bar;
* ``MAS-20`` (seed 002 Table 5.2 as used by its code, Appendix D.6): 0.11210, 263.700,
  -0.35150, -0.08619, 2.62400, -245.60. Decision: the printed Table 5.2 lost digits and signs
  ("53.7", "45.6"); the thesis's own code values are used.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ExoParameterError


@dataclass(frozen=True)
class McKibbenLaw:
    """Coefficients ``a`` (a1..a6 of the law above), the pressure range (kPa) and the contraction
    range (%) where the fit is used."""

    name: str
    a: tuple
    p_max_kpa: float
    k_min: float = -3.0
    k_max: float = 25.0

    def __post_init__(self) -> None:
        if len(self.a) != 6 or not all(math.isfinite(float(x)) for x in self.a):
            raise ExoParameterError("mckibben.a", f"six finite coefficients needed, got {self.a!r}")

    def force(self, p_kpa, k_percent):
        """F(p, k) in N (array-friendly), the raw law (may be negative)."""
        a1, a2, a3, a4, a5, a6 = self.a
        p = np.asarray(p_kpa, dtype=float)
        k = np.asarray(k_percent, dtype=float)
        return (a1 * p + a2) * np.exp(a3 * k) + a4 * k * p + a5 * p + a6

    def tension(self, p_kpa: float, k_percent: float) -> tuple[float, bool]:
        """(tension >= 0 in N, clamped): the law with ``k`` held in ``[k_min, k_max]`` and the
        force floored at 0; ``clamped`` when either limit acted."""
        if not (math.isfinite(p_kpa) and math.isfinite(k_percent)):
            raise ExoParameterError("mckibben", f"non-finite pressure {p_kpa} kPa or contraction {k_percent} %")
        k = min(max(k_percent, self.k_min), self.k_max)
        f = float(self.force(p_kpa, k))
        return max(f, 0.0), bool(k != k_percent or f < 0.0)


DMSP_10 = McKibbenLaw("DMSP-10", (0.01534, 130.8, -0.3972, -0.02605, 0.7911, -127.1), 800.0)
DMSP_20 = McKibbenLaw("DMSP-20", (0.0524, 257.6, -0.3758, -0.08396, 2.583, -242.6), 600.0, -4.0)
MAS_20 = McKibbenLaw("MAS-20", (0.11210, 263.700, -0.35150, -0.08619, 2.62400, -245.60), 600.0)
LAWS = {law.name: law for law in (DMSP_10, DMSP_20, MAS_20)}


def law(name: str) -> McKibbenLaw:
    """A coefficient set by name (``DMSP-10``, ``DMSP-20``, ``MAS-20``)."""
    if name not in LAWS:
        raise ExoParameterError("muscle", f"unknown McKibben muscle {name!r}; known: {', '.join(LAWS)}")
    return LAWS[name]

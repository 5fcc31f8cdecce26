"""Small dense linear algebra without numpy.linalg's per-call wrapper (one concept: speed).

`np.linalg.solve` / `inv` spend ~10 us per call in argument checks and an `errstate` context
before LAPACK runs; on the 6..66-unknown systems of the per-frame kinematics and estimation
(several per frame, 60-240 frames/s) that wrapper was a tenth of human_state's time. These call
numpy's gufuncs directly (same LAPACK routines, same results bit for bit). The matrices are
symmetric positive definite by construction (damped normal equations, information blocks), so
the singular case that `np.linalg` reports with `LinAlgError` cannot arise from finite inputs
(a singular matrix here would give non-finite values, not an exception).
"""
from __future__ import annotations

import numpy as np
from numpy.linalg import _umath_linalg as _ula

if hasattr(_ula, "inv") and hasattr(_ula, "solve") and hasattr(_ula, "solve1"):
    def inv(a: np.ndarray) -> np.ndarray:
        """Inverse of a (..., n, n) stack."""
        return _ula.inv(a, signature="d->d")

    def solve(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """a x = b for (..., n, n) and (..., n, k) stacks."""
        return _ula.solve(a, b, signature="dd->d")

    def solve1(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """a x = b for (..., n, n) and (..., n) stacks."""
        return _ula.solve1(a, b, signature="dd->d")
else:  # pragma: no cover - a numpy without the private gufuncs
    inv, solve, solve1 = np.linalg.inv, np.linalg.solve, np.linalg.solve


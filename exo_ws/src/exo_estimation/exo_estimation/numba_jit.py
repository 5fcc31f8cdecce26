"""Numba for the compiled kernels (estimation/task2_kernels, task2_frames, kinematics/ik_kernels),
switched off by ``EXO_NO_NUMBA=1`` in one place. `NUMBA` tells whether it is in use; without it
`njit` returns the functions unchanged (plain Python), and the kernels' callers keep their numpy
paths (each kernel module's `available()`)."""
from __future__ import annotations

import os

try:  # pragma: no cover - exercised through the kernels' available()
    if os.environ.get("EXO_NO_NUMBA", "") not in ("", "0"):
        raise ImportError("disabled by EXO_NO_NUMBA")
    from numba import njit
    NUMBA = True
except ImportError:  # pragma: no cover - numba is pinned in requirements.lock
    NUMBA = False

    def njit(*args, **kwargs):  # the same functions as plain Python
        if len(args) == 1 and callable(args[0]):
            return args[0]
        return lambda f: f

__all__ = ["NUMBA", "njit"]

"""A name for a worker process, as `ps -o comm`, `top` and psutil's `name()` show it.

`exo reestimate` forks its human_state process and its estimator workers from a multiprocessing
forkserver: without a name they all read `python3` with the forkserver's command line, and an
operator (or `benchmarks/process_tree_cpu.py`) cannot tell which is which. Linux only
(prctl PR_SET_NAME, the calling thread's name: call it from the process's main thread); a
no-op elsewhere. Names are cut to 15 bytes, the kernel's limit.
"""
from __future__ import annotations

import ctypes
import sys

PR_SET_NAME = 15
MAX_LEN = 15


def set_process_name(name: str) -> bool:
    """Name the calling process `name` (cut to 15 bytes); True when the kernel took it."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        return libc.prctl(PR_SET_NAME, ctypes.c_char_p(name.encode("ascii", "replace")[:MAX_LEN]), 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False

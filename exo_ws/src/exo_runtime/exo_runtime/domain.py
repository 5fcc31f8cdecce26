"""A ROS domain id of this process's own, so that concurrent test sessions and benchmarks on one
machine do not see each other's topics (lock files in the temporary directory, held while the
process lives)."""
from __future__ import annotations

import fcntl
import os
import tempfile

_LOCKS: list = []


def reserve_domain_id(first: int = 11, last: int = 100) -> int:
    """The first id in [first, last] whose lock file no other process holds (0 is the default
    domain; ids up to 101 are valid on Linux). Raises RuntimeError when all are taken."""
    for domain in range(first, last + 1):
        fh = open(os.path.join(tempfile.gettempdir(), f"exo-ros-domain-{domain}.lock"), "w")
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            fh.close()
            continue
        _LOCKS.append(fh)
        return domain
    raise RuntimeError(f"no free ROS domain id between {first} and {last}")

"""The project's Numba kernel modules, in one list, and how their on-disk cache is filled.

Every module of `KERNEL_MODULES` has a `warm_up()` that compiles (or loads from Numba's on-disk
cache) each of its kernels for the argument types the estimator and the IK pass. Three users:
- `tools/setup.sh` fills the cache once per kernel source (`python -m exo_estimation.kernel_warmup`),
  each module in an interpreter of its own (`compile_all`): Numba's cache does not follow calls
  across modules (task2_frames and normal_kernels call task2_kernels), so a module compiled in an
  interpreter that had compiled its callee first could cache code that is stale after an edit;
- `exo reestimate`'s forkserver loads them all into memory once (`warm_up_all`, in
  `exo_bag.process_preload`), so the processes it forks start with them;
- `benchmarks/bench_latency.py --before` fills the before tree's own cache the same way.
The order is the dependency order (a callee before its callers).
"""
from __future__ import annotations

import importlib
import subprocess
import sys

KERNEL_MODULES = (
    "exo_estimation.estimation.task2_kernels",
    "exo_estimation.estimation.task2_frames",
    "exo_estimation.kinematics.ik_kernels",
    "exo_estimation.kinematics.normal_kernels",
    "exo_estimation.estimation.kinematics_kernels",
)

_MISSING = 3  # exit code of an interpreter that does not have the module (an older tree)


def warm_up_all(modules=KERNEL_MODULES) -> None:
    """Import every kernel module and run its `warm_up()` in this process."""
    for name in modules:
        importlib.import_module(name).warm_up()


def compile_all(env: dict | None = None, modules=KERNEL_MODULES, python: str = sys.executable,
                skip_missing: bool = False) -> list[str]:
    """Run each module's `warm_up()` in an interpreter of its own (with `env`, e.g. an older tree
    first on PYTHONPATH); the modules warmed. A module the interpreter does not find is skipped
    with `skip_missing`, else an error; a failing warm-up raises RuntimeError with its stderr."""
    done = []
    for name in modules:
        code = (f"import importlib.util, sys\nif importlib.util.find_spec({name!r}) is None: sys.exit({_MISSING})\n"
                f"import {name} as m\nm.warm_up()")
        r = subprocess.run([python, "-c", code], env=env, capture_output=True, text=True)
        if r.returncode == _MISSING and skip_missing:
            continue
        if r.returncode != 0:
            what = "not found" if r.returncode == _MISSING else r.stderr.strip()[-400:]
            raise RuntimeError(f"warming the kernels of {name} failed: {what}")
        done.append(name)
    return done


def main() -> int:
    try:
        for name in compile_all():
            print(f"kernels: {name} compiled", flush=True)
    except RuntimeError as exc:
        print(f"kernel_warmup: error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""The Python packages of an older commit, for a benchmark's "before" runs in the same run.

`extract(commit, root)` unpacks the commit's `exo_ws/src` (`git archive`) under `root` once;
`pythonpath_env(env, src, packages)` puts those packages first on PYTHONPATH (the interfaces and
the compiled parts stay this build's). Used by bench_reestimate (`--before`) and bench_latency
(`--before`)."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

TOP = Path(__file__).resolve().parents[1]


def extract(commit: str, root: Path) -> Path:
    """The folder holding `commit`'s exo_ws/src (extracted under `root` on the first call)."""
    src = Path(root) / f"before_{commit}"
    if not (src / "exo_ws").exists():
        src.mkdir(parents=True, exist_ok=True)
        arch = subprocess.run(["git", "-C", str(TOP), "archive", commit, "exo_ws/src"], capture_output=True,
                              check=True).stdout
        subprocess.run(["tar", "-x", "-C", str(src)], input=arch, check=True)
    return src


def pythonpath_env(env: dict, src: Path, packages) -> dict:
    """`env` with the `packages` of the extracted tree `src` first on PYTHONPATH."""
    paths = [str(Path(src) / "exo_ws" / "src" / p) for p in packages]
    return dict(env, PYTHONPATH=os.pathsep.join(paths + [env.get("PYTHONPATH", "")]))

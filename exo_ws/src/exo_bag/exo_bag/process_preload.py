"""What the worker processes of `exo reestimate` start with: imported, and the estimator's
Numba kernels loaded, once in the multiprocessing forkserver (`estimator_workers.start_forkserver`), which then
forks the human_state process and the estimator workers with all of it in memory.

Measured (this machine, load ~6): a worker that imports and loads this itself takes ~3.5 s
(numba 1.0 s, numpy + pinocchio 0.5 s, the estimator modules 0.85 s, the kernels' cache 0.8 s)
and the human_state process ~5 s (scipy.signal, which the acceleration filters import, 2.2 s);
three of them on two cores started in ~10 s, i.e. 40 % of a 12-minute session's budget at 30x.
"""
from __future__ import annotations

import os

for _k in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_k, "1")  # one core per process

import exo_bag.estimation_pipeline  # noqa: E402,F401
import exo_bag.estimator_workers  # noqa: E402,F401
import exo_bag.state_stage  # noqa: E402,F401
import exo_estimation.estimation.estimator_core  # noqa: E402,F401
import exo_estimation.kinematics.state_assembler  # noqa: E402,F401
from exo_bag.typestore import bag_kit, exo_typestore  # noqa: E402
from exo_estimation.kernel_warmup import warm_up_all  # noqa: E402

exo_typestore()
bag_kit()
warm_up_all()

"""Worker processes named for ps, top and psutil (exo_runtime.process_name)."""
import pytest


def test_a_worker_process_can_be_named():
    """`set_process_name` in a child: /proc/<pid>/comm (what ps, top and psutil show) is the name,
    cut to the kernel's 15 bytes."""
    import multiprocessing as mp
    import sys
    if not sys.platform.startswith("linux"):
        pytest.skip("prctl names are Linux's")
    ctx = mp.get_context("fork")
    q = ctx.Queue()
    p = ctx.Process(target=_named_child, args=(q,))
    p.start()
    took, comm = q.get(timeout=20)
    p.join(timeout=20)
    assert took and comm == "exo-estimator-w"


def _named_child(q) -> None:
    from exo_runtime.process_name import set_process_name

    took = set_process_name("exo-estimator-worker")
    with open("/proc/self/comm", encoding="ascii") as fh:
        q.put((took, fh.read().strip()))

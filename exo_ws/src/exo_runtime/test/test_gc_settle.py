import gc

from exo_runtime.gc_settle import settle


def test_settle_freezes_the_survivors_and_keeps_collecting():
    keep = [[i] for i in range(10000)]  # long-lived start-up objects
    try:
        n = settle()
        assert n >= len(keep) and gc.get_freeze_count() == n
        assert gc.isenabled()
        # a cycle made afterwards is still collected
        a = []
        a.append(a)
        del a
        assert gc.collect() >= 1
    finally:
        gc.unfreeze()

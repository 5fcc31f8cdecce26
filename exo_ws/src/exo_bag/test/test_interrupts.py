"""A Ctrl-C / SIGTERM in the middle of a bag write (exo_bag.interrupts): the write completes, the
interrupt comes after it, and the bag closes whole (its chunks all read)."""
import os
import signal

import pytest

from exo_bag import interrupts
from exo_bag.reader import BagReader
from exo_bag.writer import BagWriter


def test_the_guard_defers_an_interrupt_to_the_end_of_the_critical_section():
    with interrupts.interrupts_between_writes():
        with pytest.raises(KeyboardInterrupt):
            interrupts.interrupt()                      # outside a write: at once
        done = []
        with pytest.raises(KeyboardInterrupt):
            with interrupts.CRITICAL:
                with interrupts.CRITICAL:               # nested: raised at the outermost end only
                    interrupts.interrupt()
                    done.append("inner")
                done.append("outer")
        assert done == ["inner", "outer"]
        with interrupts.CLOSING:                        # a close is never cut, nor followed by the raise
            interrupts.interrupt()
    assert signal.getsignal(signal.SIGTERM) is not interrupts.interrupt


def test_a_sigterm_inside_a_bag_write_leaves_a_whole_bag(tmp_path, monkeypatch):
    """The SIGTERM lands inside the MCAP writer's add_message of message 50 (chunks of 2 kB, so
    chunks are being cut all along): message 50 is stored, KeyboardInterrupt follows, the bag is
    closed and every one of its 50 messages reads back with the CRCs checked."""
    w = BagWriter(tmp_path / "b", chunk_size=2048)
    w.add_topic("chatter", "std_msgs/msg/String")
    payload = bytes([0, 1, 0, 0, 5, 0, 0, 0]) + b"hell\x00" + bytes(3)  # CDR of String "hell"
    real = type(w._mcap).add_message
    calls = {"n": 0}

    def add_message(self, *a, **kw):
        calls["n"] += 1
        if calls["n"] == 50:
            os.kill(os.getpid(), signal.SIGTERM)        # handled at the next bytecode: inside this call
        return real(self, *a, **kw)

    monkeypatch.setattr(type(w._mcap), "add_message", add_message)
    with interrupts.interrupts_between_writes():
        with pytest.raises(KeyboardInterrupt):
            for k in range(200):
                w.write("chatter", (k + 1) * 10**6, payload)
        w.close()
    assert calls["n"] == 50
    r = BagReader(tmp_path / "b")
    assert r.counts == {"/chatter": 50}
    assert sum(1 for _ in r.messages(["chatter"])) == 50

"""exo_bag.state_stage: the human_state process of `exo reestimate --jobs N` ending in the middle
of a message (SIGKILL, the OOM killer) is named at once; the reading side does not wait for the
rest of the message for ever (it did, 1 run in 8 of tests/test_reestimate_signals.py)."""
from __future__ import annotations

import os
import struct
import threading

import pytest

from exo_bag import state_stage
from exo_bag.estimation_pipeline import ReestimateError


def _dies_mid_message(params, inq, outq):  # runs in the forked child
    # the length header of a 1000-byte message, 10 bytes of it, then the process is gone
    outq._writer._send(struct.pack("!i", 1000) + b"x" * 10)
    os._exit(9)


def test_a_child_killed_mid_message_is_named(monkeypatch):
    monkeypatch.setattr(state_stage, "_stage_main", _dies_mid_message)  # inherited by the fork
    stage = state_stage.HumanStateStage(None, own_process=True, context="fork")
    outcome: dict = {}

    def take():
        try:
            stage.next(block=True)
        except Exception as exc:  # noqa: BLE001 - what the caller would get
            outcome["error"] = exc

    t = threading.Thread(target=take, daemon=True)
    t.start()
    t.join(timeout=15)
    try:
        assert not t.is_alive(), "the read waited for the rest of a message the child never sent"
        assert isinstance(outcome.get("error"), ReestimateError), outcome
        assert "human_state process stopped" in str(outcome["error"])
    finally:
        stage.close(terminate=True)


if __name__ == "__main__":
    raise SystemExit(pytest.main([__file__, "-q"]))

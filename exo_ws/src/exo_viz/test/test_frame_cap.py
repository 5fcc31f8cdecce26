"""The page script that caps the browser's frame rate (tests/test_view_graph.py runs it in Chromium)."""
import pytest

from exo_viz.view.frame_cap import cap_frame_rate, frame_cap_script


def test_script_carries_the_cap():
    s = frame_cap_script(7.5)
    assert "const fps = 7.5;" in s and "requestAnimationFrame" in s and "cancelAnimationFrame" in s


@pytest.mark.parametrize("bad", [-1.0, float("nan")])
def test_bad_cap_is_an_error(bad):
    with pytest.raises(ValueError, match="max_fps"):
        frame_cap_script(bad)


def test_no_cap_sends_nothing():
    class Server:  # a viser server would fail on any message: none is sent without a cap
        _websock_interface = None
    cap_frame_rate(Server(), 0.0)


def test_cap_is_queued_for_every_client():
    sent = []

    class Ws:
        def queue_message(self, m):
            sent.append(m)

    class Server:
        _websock_interface = Ws()
    cap_frame_rate(Server(), 4.0)
    assert len(sent) == 1 and "const fps = 4.0;" in sent[0].source

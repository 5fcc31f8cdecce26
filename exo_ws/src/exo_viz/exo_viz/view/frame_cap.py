"""A cap on the browser's frame rate for the exo view page (what the page costs the machine).

viser 1.1.1's client renders on demand, but each render request opens a 250 ms window of
continuous frames (`RENDER_SETTLE_MS` in its App.tsx: texture uploads and effects that finish
after the update then become visible). A scene updated at 4 Hz or more is therefore drawn at the
display's rate, 60 frames a second, whatever the drawing rate of `exo view`: measured
2026-12-17 with a recorded session replayed in headless Chromium (software WebGL), the browser
took 163, 172 and 128 % of a core with `--rate` 20, 5 and 2 Hz, 16 % paused; in the live lab
chain it took what CPU 0 had left (55-67 %) at 20, 10 and 5 Hz, and the estimator's p99 rose by
4-6 ms with the chain alone on CPU 1.

The page gets a script (viser's `RunJavascriptMessage`, the message its Plotly support uses to
load plotly.js; kept in the scene's serialization, so every client that connects runs it) that
wraps `window.requestAnimationFrame` so that frames come at most `max_fps` a second: a frame
requested sooner waits on a timer, then for the next animation frame. The renderer's loop
(react-three-fiber) and three.js look `requestAnimationFrame` up at each call, so the wrapper
applies from the next frame on. `cancelAnimationFrame` is wrapped with it (ids of either kind).
`window.__exoFrameCap.frames` counts the frames drawn (distinct animation-frame times: several
callbacks run in one frame), which the browser test reads.
Decision: the cap defaults to the drawing rate (`--rate`, 20 Hz): the scene changes no faster,
so nothing is lost but the smoothness of a camera dragged by the user (20 frames a second);
`--max-fps 0` removes it.
"""
from __future__ import annotations

_SCRIPT = """
(() => {
  const fps = %(fps)r;
  if (window.__exoFrameCap) { window.__exoFrameCap.fps = fps; return; }
  const raf = window.requestAnimationFrame.bind(window);
  const caf = window.cancelAnimationFrame.bind(window);
  const cap = window.__exoFrameCap = {fps: fps, frames: 0, last: -1e9, next: 1, pending: new Map()};
  window.requestAnimationFrame = (cb) => {
    const id = cap.next++;
    const go = () => cap.pending.set(id, [0, raf((t) => {
      cap.pending.delete(id);
      if (t !== cap.last) { cap.last = t; cap.frames++; }  // callbacks of one frame share its time
      cb(t);
    })]);
    const wait = cap.fps > 0 ? cap.last + 1000 / cap.fps - performance.now() : 0;
    if (wait > 1) cap.pending.set(id, [1, setTimeout(go, wait)]); else go();
    return id;
  };
  window.cancelAnimationFrame = (id) => {
    const p = cap.pending.get(id);
    if (!p) return;
    cap.pending.delete(id);
    if (p[0]) clearTimeout(p[1]); else caf(p[1]);
  };
})();
"""


def frame_cap_script(max_fps: float) -> str:
    """The page script that caps its frames at `max_fps` a second (0: no cap)."""
    if not max_fps >= 0:
        raise ValueError(f"max_fps must be >= 0, got {max_fps}")
    return _SCRIPT % {"fps": float(max_fps)}


def cap_frame_rate(server, max_fps: float) -> None:
    """Send the cap to every client of the viser `server`, the ones to come included. Uses viser's
    internal `RunJavascriptMessage` (viser is pinned, 1.1.1; tests/test_view_graph.py reads the
    cap back from the page, so a viser that drops the message fails there)."""
    if max_fps <= 0:
        return
    from viser import _messages

    server._websock_interface.queue_message(_messages.RunJavascriptMessage(source=frame_cap_script(max_fps)))

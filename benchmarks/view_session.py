"""`exo view` opened for the latency benchmarks (bench_latency --with-view, bench_view_latency):
the server on a free port and, optionally, a headless Chromium showing the page."""
from __future__ import annotations

import os
import socket
import sys

from exo_viz.view.headless import launch_chromium

BROWSER_NICE = 10  # docs/visualization.md: a browser on the acquisition machine runs niced (renice)


def _browser_processes() -> list:
    """The Chromium processes started under this process (by playwright)."""
    import psutil

    me, out = os.getpid(), []
    for p in psutil.process_iter(["name", "cmdline"]):
        try:
            if "chromium" in " ".join(p.info["cmdline"] or [])[:200] and me in [a.pid for a in p.parents()]:
                out.append(p)
        except (psutil.NoSuchProcess, psutil.AccessDenied):
            pass
    return out


def browser_cpu_s() -> float:
    """CPU seconds (user + system) the browser's processes have used so far."""
    import psutil

    total = 0.0
    for p in _browser_processes():
        try:
            t = p.cpu_times()
            total += t.user + t.system
        except psutil.NoSuchProcess:
            pass
    return total


def _renice_browser(inc: int) -> None:
    """The Chromium processes started under this process at `inc` lower priority (as `exo view`
    and human_viz take by default), so that the three parts of the view yield to the graph alike."""
    import psutil

    for p in _browser_processes():
        try:
            p.nice(min(19, p.nice() + inc))
        except (psutil.NoSuchProcess, psutil.AccessDenied):
            pass


class View:
    """`exo view` on a free port and (optionally) a headless Chromium showing the page."""

    def __init__(self, env: dict, browser: bool = True, rate_hz: float | None = None, extra: tuple = ()):
        import subprocess
        import threading

        from playwright.sync_api import sync_playwright

        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            self.port = s.getsockname()[1]
        self.proc = subprocess.Popen([sys.executable, "-m", "exo_bringup.cli", "view", "--port", str(self.port),
                                      *(["--rate", f"{rate_hz:g}"] if rate_hz else []), *extra],
                                     env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                     start_new_session=True)
        for line in self.proc.stdout:
            if "open http://" in line:
                self.url = line.split("open ", 1)[1].strip()  # with its query (--pixel-ratio)
                break
        else:
            raise RuntimeError("exo view did not start")
        threading.Thread(target=lambda: [None for _ in self.proc.stdout], daemon=True).start()
        self.pw = None
        if not browser:
            return
        self.pw = sync_playwright().start()
        self.browser = launch_chromium(self.pw)
        self.page = self.browser.new_page(viewport={"width": 1100, "height": 760})
        if BROWSER_NICE:
            _renice_browser(BROWSER_NICE)
        self.page.goto(self.url)
        self.page.wait_for_selector("#exo-stale", timeout=60000)

    def seen(self) -> str:
        """The whole-body effort the page shows now ("" without a browser)."""
        return self.page.inner_text("#exo-effort-whole_body") if self.pw is not None else ""

    def close(self) -> str:
        import signal
        seen = ""
        if self.pw is not None:
            seen = self.seen()
            self.browser.close()
            self.pw.stop()
        os.killpg(self.proc.pid, signal.SIGINT)
        self.proc.wait(timeout=30)
        return seen

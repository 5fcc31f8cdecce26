"""The page in a headless browser: Debian's Chromium (installed by tools/ensure_chromium.sh),
driven by playwright over the DevTools protocol, software WebGL. Used by the browser test
(tests/test_view_graph.py) and the latency benchmarks, which must open the page alike."""
from __future__ import annotations

import os

CHROMIUM = os.environ.get("EXO_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = ("--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--no-first-run", "--disable-quic", "--enable-unsafe-swiftshader",
                 "--use-angle=swiftshader")


def chromium_available() -> bool:
    return os.path.exists(CHROMIUM) and os.access(CHROMIUM, os.X_OK)


def launch_chromium(playwright):
    """A headless Chromium of `playwright` (a started sync_playwright()); playwright gives every
    launch a fresh, empty profile (user data dir) of its own."""
    return playwright.chromium.launch(executable_path=CHROMIUM, headless=True, args=list(CHROMIUM_ARGS))

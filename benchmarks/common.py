"""Shared pieces of the benchmarks: result rows, timing, the built site, Chromium.

Timings on a small shared machine are noisy, so every figure is a median
over repeats after a warm-up, and compared quantities are measured side by
side in the same loop.
"""

from __future__ import annotations

import contextlib
import functools
import http.server
import os
import socketserver
import statistics
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
VENV_BIN = ROOT / ".venv" / "bin"
PYTHON = VENV_BIN / "python" if (VENV_BIN / "python").exists() else Path(sys.executable)
#: Where the book benchmark builds its copy of the repository.
CLONE = Path(os.environ.get("EE3002_BENCH_CLONE", "/tmp/ee3002-bench-clone"))
CHROMIUM = Path("/usr/bin/chromium")

# The tests' way of launching Debian's Chromium (tests/browser/conftest.py).
sys.path.insert(0, str(ROOT / "tests" / "browser"))
try:
    from conftest import CHROMIUM_ARGS
finally:
    sys.path.pop(0)


@dataclass
class Row:
    """One line of the results table.

    ``ok`` is ``True`` (goal met), ``False`` (missed) or ``None`` (no goal:
    reported for information).
    """

    section: str
    benchmark: str
    model: str
    measured: str
    goal: str = "—"
    ok: bool | None = None

    def mark(self):
        return {True: "✅ pass", False: "❌ miss", None: "—"}[self.ok]


def median(values):
    return statistics.median(values)


def quantile(values, q):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


def ms(seconds):
    """A duration in seconds as milliseconds text, 3 significant digits."""
    value = seconds * 1e3
    return f"{value:.3g} ms" if value < 100 else f"{value:.0f} ms"


def repeat(function, times, warmup=1):
    """Durations [s] of `times` calls of `function` after `warmup` calls."""
    for _ in range(warmup):
        function()
    durations = []
    for _ in range(times):
        start = time.perf_counter()
        function()
        durations.append(time.perf_counter() - start)
    return durations


def size_text(size):
    """A byte count in decimal units (kB = 1000 B, MB = 10^6 B)."""
    return f"{size / 1e3:.1f} kB" if size < 1e6 else f"{size / 1e6:.2f} MB"


def find_site(explicit=None):
    """The built book to measure: `explicit`, else the benchmark clone's
    build, else the repository's ``_build/html``; ``None`` if none exists."""
    candidates = [Path(explicit)] if explicit else [CLONE / "_build" / "html",
                                                   ROOT / "_build" / "html"]
    for site in candidates:
        if (site / "index.html").exists():
            return site
    return None


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@contextlib.contextmanager
def serving(server):
    """Run `server` (a bound socketserver) in a thread; yields its base URL
    and shuts it down after."""
    with server:
        thread = threading.Thread(target=server.serve_forever, daemon=True)
        thread.start()
        try:
            yield f"http://127.0.0.1:{server.server_address[1]}"
        finally:
            server.shutdown()


@contextlib.contextmanager
def serve(site):
    """Serve the directory `site` on 127.0.0.1; yields the base URL."""
    handler = functools.partial(_QuietHandler, directory=str(site))
    with serving(socketserver.ThreadingTCPServer(("127.0.0.1", 0), handler)) as url:
        yield url


@contextlib.contextmanager
def chromium():
    """Headless Debian Chromium through Playwright, as the browser tests
    launch it; yields the Browser."""
    from playwright.sync_api import sync_playwright

    if not CHROMIUM.exists():
        raise RuntimeError(f"{CHROMIUM} is missing (./dev setup installs it as root)")
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True,
                                     args=CHROMIUM_ARGS)
        try:
            yield browser
        finally:
            browser.close()


def same_origin_only(context, origin, foreign):
    """Route every request of `context`: other origins are aborted and
    appended to `foreign` (the book must load nothing from elsewhere)."""
    from urllib.parse import urlsplit

    def route(r):
        parts = urlsplit(r.request.url)
        if parts.scheme in ("data", "blob") or f"{parts.scheme}://{parts.netloc}" == origin:
            r.continue_()
        else:
            foreign.append(r.request.url)
            r.abort()

    context.route("**/*", route)


def notebook_pages(site):
    """The notebook pages of a built book, in order."""
    return sorted((site / "notebooks").glob("*.html"))

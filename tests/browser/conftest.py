"""Fixtures for the real-browser tests: Debian's Chromium driven by Playwright.

Chromium comes from Debian's packages (``./dev test`` installs it when it is
root); Playwright never downloads a browser of its own.  Without Chromium the
tests skip with a loud reason, except under ``CI=true``, where they fail.
"""

import functools
import http.server
import os
import socketserver
import threading
from pathlib import Path
from urllib.parse import urlsplit

import pytest

ROOT = Path(__file__).resolve().parents[2]
SITE = ROOT / "_build" / "html"
CHROMIUM = Path("/usr/bin/chromium")
ARTIFACTS = ROOT / "test-artifacts" / "screenshots"
# Flags the machine's closed network needs (no background connections).
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--disable-dev-shm-usage"]


def _missing(reason):
    if os.environ.get("CI") == "true":
        pytest.fail(f"{reason} (CI=true: browser tests must run)")
    pytest.skip(f"!!! BROWSER TESTS SKIPPED: {reason} !!!")


@pytest.fixture(scope="session")
def browser():
    if not CHROMIUM.exists():
        _missing("Debian's Chromium is not installed at /usr/bin/chromium "
                 "(run as root: apt-get update && apt-get install chromium)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        chromium = pw.chromium.launch(executable_path=str(CHROMIUM), headless=True,
                                      args=CHROMIUM_ARGS)
        yield chromium
        chromium.close()


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="session")
def site():
    """The built book served on 127.0.0.1; yields its base URL."""
    if not (SITE / "index.html").exists():
        pytest.fail("the book is not built: run ./dev build first")
    handler = functools.partial(_QuietHandler, directory=str(SITE))
    with socketserver.ThreadingTCPServer(("127.0.0.1", 0), handler) as server:
        thread = threading.Thread(target=server.serve_forever, daemon=True)
        thread.start()
        yield f"http://127.0.0.1:{server.server_address[1]}"
        server.shutdown()


class Watched:
    """A page whose requests to other origins are blocked and counted."""

    def __init__(self, context, origin):
        self.origin = origin
        self.foreign, self.console_errors, self.failed = [], [], []
        context.route("**/*", self._route)
        self.page = context.new_page()
        self.page.on("console", self._console)
        self.page.on("pageerror", lambda exc: self.console_errors.append(str(exc)))
        self.page.on("requestfailed", lambda req: self.failed.append(req.url))

    def _route(self, route):
        url = route.request.url
        parts = urlsplit(url)
        if parts.scheme in ("data", "blob") or f"{parts.scheme}://{parts.netloc}" == self.origin:
            route.continue_()
        else:
            self.foreign.append(url)
            route.abort()

    def _console(self, message):
        if message.type == "error":
            self.console_errors.append(message.text)


@pytest.fixture
def watched(browser):
    """Factory: ``watched(origin)`` gives a fresh :class:`Watched` page."""
    contexts = []

    def make(origin, **kwargs):
        context = browser.new_context(**{"viewport": {"width": 1280, "height": 900}, **kwargs})
        contexts.append(context)
        return Watched(context, origin)

    yield make
    for context in contexts:
        context.close()


@pytest.fixture
def screenshot():
    """``screenshot(page, name)`` keeps a full-page screenshot under
    test-artifacts/screenshots (git-ignored), for people to look at; none
    with ``EE3002_SCREENSHOTS=0``, which ``.ci/run`` sets (a CI run's clone
    is thrown away, and the 149 screenshots cost about 1.3 s each)."""
    def take(page, name):
        if os.environ.get("EE3002_SCREENSHOTS", "1") == "0":
            return
        ARTIFACTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(ARTIFACTS / f"{name}.png"), full_page=True)
    return take

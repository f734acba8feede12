"""Headless Chromium for the tests, with every request off the machine blocked and recorded.

Debian's Chromium (``/usr/bin/chromium``) driven by Playwright; Playwright's
own browser downloads are never used. :func:`offline_browser` yields a
:class:`OfflineBrowser` whose pages may load ``file:``, ``data:`` and
``blob:`` URLs and loopback hosts only; any other request is aborted and
listed in :attr:`OfflineBrowser.blocked`.
"""

from __future__ import annotations

import contextlib
import os
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import urlsplit

from iwmlib.book.pdf import CHROMIUM_FLAGS

#: Debian's Chromium.
CHROMIUM = os.environ.get("IWM_CHROMIUM", "/usr/bin/chromium")
#: Flags for a quiet headless Chromium as root on a machine without network (the PDF printer's own).
CHROMIUM_ARGS = list(CHROMIUM_FLAGS)
_LOCAL_SCHEMES = {"file", "data", "blob", "about", "chrome-error"}
_LOCAL_HOSTS = {"localhost", "127.0.0.1", "::1", "[::1]"}


def chromium_missing() -> str | None:
    """Why the browser tests cannot run here (None if they can)."""
    if not Path(CHROMIUM).is_file():
        return f"no Chromium at {CHROMIUM} (apt-get install -y chromium; .ci/run installs it)"
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "the Python package playwright is not installed (pinned in requirements.txt)"
    return None


def is_local(url: str) -> bool:
    """True for a URL that does not leave the machine."""
    parts = urlsplit(url)
    return parts.scheme in _LOCAL_SCHEMES or (parts.hostname or "") in _LOCAL_HOSTS


@dataclass
class OfflineBrowser:
    """A Chromium browser whose pages cannot reach other hosts.

    Attributes
    ----------
    browser : playwright.sync_api.Browser
    blocked : list of str
        Every URL a page tried to load from another host (aborted).
    failed : list of str
        Local requests that failed (a missing file, say).
    """

    browser: object
    blocked: list = field(default_factory=list)
    failed: list = field(default_factory=list)

    def _failed(self, request) -> None:
        if is_local(request.url):
            self.failed.append(f"{request.url}: {request.failure}")

    def _route(self, route) -> None:
        url = route.request.url
        if is_local(url):
            route.continue_()
        else:
            self.blocked.append(url)
            route.abort("internetdisconnected")

    def open(
        self,
        path: str | os.PathLike,
        *,
        width: int = 1280,
        height: int = 900,
        wait: str | None = None,
        timeout: float = 30_000,
    ):
        """A new page showing ``path`` (a file), optionally waiting for a JS condition."""
        context = self.browser.new_context(viewport={"width": width, "height": height})
        context.route("**/*", self._route)
        page = context.new_page()
        page.on("requestfailed", self._failed)
        page.goto(Path(path).resolve().as_uri(), wait_until="load", timeout=timeout)
        if wait:
            page.wait_for_function(wait, timeout=timeout)
        return page


@contextlib.contextmanager
def offline_browser():
    """Start Debian's Chromium headless (see :data:`CHROMIUM_ARGS`); yields an :class:`OfflineBrowser`."""
    from playwright.sync_api import sync_playwright

    # Playwright gives the browser a new empty profile of its own
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
        try:
            yield OfflineBrowser(browser)
        finally:
            browser.close()


#: JS: true once MathJax 3 has finished typesetting the page.
MATHJAX_DONE = (
    "() => window.MathJax && MathJax.startup && MathJax.startup.promise"
    " && (MathJax.startup.promise.then(() => { window.__iwm_mj = true; }), window.__iwm_mj === true)"
)
#: JS: true once the widget manager has rendered at least one control.
WIDGETS_DONE = "() => document.querySelectorAll('.jupyter-widgets, .widget-slider, .widget-dropdown').length > 0"

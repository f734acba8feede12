"""Helpers of tests/book/test_live_explorer.py: a minimal static site of the live explorer page, and Chromium.

The site has the layout of the built book, ``<root>/book/live-explorer.html``
beside ``<root>/_static/live-explorer/``: the page is the raw HTML block of
``book/live-explorer.md`` (the same markup Jupyter Book puts on the page),
the static files are the hand-written sources plus what
:func:`iwmlib.book.live_explorer.export_explorer` writes.
"""

from __future__ import annotations

import functools
import http.server
import re
import shutil
import threading
from pathlib import Path
from typing import Self
from urllib.parse import urlparse

from browser import CHROMIUM as _BROWSER_CHROMIUM
from browser import CHROMIUM_ARGS  # noqa: F401 (re-exported for the live explorer tests)

ROOT = Path(__file__).resolve().parent.parent
CHROMIUM = Path(_BROWSER_CHROMIUM)  # Debian's Chromium, flags as for the book's browser tests (tests/browser.py)
LOCAL_HOSTS = {"127.0.0.1", "localhost", ""}


def page_snippet() -> str:
    """The raw HTML block of book/live-explorer.md."""
    text = (ROOT / "book" / "live-explorer.md").read_text(encoding="utf-8")
    match = re.search(r"```\{raw\} html\n(.*?)```", text, re.DOTALL)
    if not match:
        raise AssertionError("book/live-explorer.md has no ```{raw} html``` block")
    return match.group(1)


def build_site(root: Path) -> Path:
    """Write the page and its static files under ``root``; returns the page."""
    from iwmlib.book.live_explorer import export_explorer

    static = root / "_static" / "live-explorer"
    shutil.copytree(ROOT / "book" / "_static" / "live-explorer", static, ignore=shutil.ignore_patterns("generated"))
    export_explorer(static / "generated" / "explorer-data.json")
    page = root / "book" / "live-explorer.html"
    page.parent.mkdir(parents=True)
    page.write_text(
        f"<!doctype html>\n<html><head><meta charset='utf-8'><title>live explorer</title></head>\n"
        f"<body>\n{page_snippet()}</body></html>\n",
        encoding="utf-8",
    )
    return page


class Server:
    """A static http server on 127.0.0.1 (a free port) in a thread."""

    def __init__(self, directory: Path) -> None:
        handler = functools.partial(_QuietHandler, directory=str(directory))
        self.httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)

    @property
    def url(self) -> str:
        host, port = self.httpd.server_address[:2]
        return f"http://{host}:{port}"

    def __enter__(self) -> Self:
        self.thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args) -> None:  # keep the test output clean
        pass


def block_remote(context, blocked: list) -> None:
    """Abort every request that would leave the machine, and record its URL in ``blocked``."""

    def handle(route) -> None:
        url = route.request.url
        parsed = urlparse(url)
        if parsed.scheme in ("file", "data", "blob", "about") or parsed.hostname in LOCAL_HOSTS:
            route.continue_()
        else:
            blocked.append(url)
            route.abort()

    context.route("**/*", handle)


def read_indices(page) -> dict[str, str]:
    """The data-value attributes of the index cells."""
    keys = ("J1", "J3", "Jm", "Jm_H2", "J1_Wk", "J2")
    return {key: page.get_attribute(f'[data-index="{key}"]', "data-value") for key in keys}

"""One quick-profile run of every notebook, shared by test_notebooks and test_book.

Executing the nine notebooks (papermill, quick profile, one shared results
directory, in dependency order) is the expensive part of both the notebook
and the book tests, so it is done once per test session, in a temporary
book directory, by :func:`executed_book`.
"""

from __future__ import annotations

import atexit
import functools
import json
import shutil
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


@functools.cache
def executed_book() -> tuple[Path, Path, dict]:
    """(book_dir, results_dir, wall times) after running every notebook once, quick profile."""
    from iwmlib.book.pipeline import reproduce

    base = Path(tempfile.mkdtemp(prefix="iwm-book-test-"))
    atexit.register(shutil.rmtree, base, ignore_errors=True)
    book_dir, results = base / "book", base / "results"
    start = time.perf_counter()
    times = reproduce(
        profile="quick", build=False, book_dir=book_dir, results_dir=results, root=ROOT, log=lambda *_: None
    )
    times["total"] = time.perf_counter() - start
    return book_dir, results, times


def load(path: Path) -> dict:
    return json.loads(Path(path).read_text(encoding="utf-8"))


def glued(nb: dict) -> dict:
    """Glued values of an executed notebook: name -> text/plain (or the mime bundle)."""
    out = {}
    for cell in nb["cells"]:
        for output in cell.get("outputs", []):
            meta = output.get("metadata", {}).get("scrapbook")
            if meta:
                prefix = meta.get("mime_prefix", "")
                data = {k[len(prefix) :]: v for k, v in output.get("data", {}).items()}
                out[meta["name"]] = data.get("text/plain", data)
    return out


def errors(nb: dict) -> list[str]:
    """Error outputs of an executed notebook."""
    found = []
    for cell in nb["cells"]:
        for output in cell.get("outputs", []):
            if output.get("output_type") == "error":
                found.append(f"{output.get('ename')}: {output.get('evalue')}")
    return found

"""The whole book as one PDF: ``make pdf`` (``python -m iwmlib.book.pdf``).

Jupyter Book's own ``pdfhtml`` builder downloads a browser, which fails
offline; this builds the book as a single HTML page (``--builder
singlehtml``, with the local MathJax of :mod:`iwmlib.book.assets`) and prints
that page with Debian's headless Chromium, with every host but this machine
unreachable. The executed chapters are reused; only the missing ones are
run first (papermill, see :func:`iwmlib.book.pipeline.reproduce`). The widget
controls of the explorer do not render in the single page; its static
figure stands in their place.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path

__all__ = ["PDF_PATH", "CHROMIUM_FLAGS", "build_pdf", "chromium_executable", "main", "missing_chapters", "print_to_pdf"]

#: Where the PDF is written, relative to the book directory.
PDF_PATH = "_build/pdf/book.pdf"
_CHROMIUM_CANDIDATES = ("/usr/bin/chromium", "chromium", "chromium-browser")
#: Flags of a quiet headless Chromium run as root on a machine without network (the PDF and the browser tests).
CHROMIUM_FLAGS: tuple[str, ...] = (
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
)


def chromium_executable() -> str | None:
    """Debian's Chromium (``/usr/bin/chromium``) or one on the ``PATH``; None if there is none."""
    for candidate in _CHROMIUM_CANDIDATES:
        found = candidate if os.path.isabs(candidate) and os.access(candidate, os.X_OK) else shutil.which(candidate)
        if found:
            return found
    return None


def missing_chapters(book_dir: Path) -> list:
    """Chapters (:data:`iwmlib.book.chapters.CHAPTERS`) with no executed notebook in ``book_dir``."""
    from .chapters import CHAPTERS

    return [ch for ch in CHAPTERS if not (book_dir / "book" / "chapters" / ch.filename).is_file()]


def print_to_pdf(
    html: Path, pdf: Path, chromium: str, *, offline: bool = True, budget_ms: int = 30000, timeout: float = 300.0
) -> None:
    """Print ``html`` to ``pdf`` (written atomically) with headless Chromium.

    ``offline`` makes every host name unresolvable, so nothing is fetched
    from the network (the book's assets are local files).
    """
    pdf.parent.mkdir(parents=True, exist_ok=True)
    tmp = pdf.with_name(f".{pdf.name}.{os.getpid()}.tmp")
    profile = pdf.parent / f".chromium-profile-{os.getpid()}"
    command = [
        chromium,
        "--headless",
        *CHROMIUM_FLAGS,
        f"--user-data-dir={profile}",
        f"--virtual-time-budget={budget_ms}",
        "--run-all-compositor-stages-before-draw",
        "--no-pdf-header-footer",
        f"--print-to-pdf={tmp}",
    ]
    if offline:
        command.append("--host-resolver-rules=MAP * ~NOTFOUND")
    command.append(html.resolve().as_uri())
    try:
        proc = subprocess.run(command, check=False, capture_output=True, text=True, timeout=timeout)
        if proc.returncode != 0 or not tmp.is_file() or tmp.stat().st_size == 0:
            last = (proc.stderr.strip().splitlines() or ["no message"])[-1]
            raise RuntimeError(f"Chromium did not print the book (exit status {proc.returncode}): {last}")
        os.replace(tmp, pdf)
    finally:
        tmp.unlink(missing_ok=True)
        shutil.rmtree(profile, ignore_errors=True)


def _print_page(singlehtml: Path) -> Path:
    """The single page, copied to the top of the build (its links are relative to there)."""
    source = singlehtml / "book" / "intro.html"
    if not source.is_file():
        raise RuntimeError(f"the single-page book was not built: {source} is missing")
    page = singlehtml / "print.html"
    tmp = page.with_name(f".{page.name}.{os.getpid()}.tmp")
    shutil.copyfile(source, tmp)
    os.replace(tmp, page)
    return page


def build_pdf(
    book_dir: str | os.PathLike | None = None,
    *,
    profile: str = "full",
    chromium: str | None = None,
    log: Callable[[str], None] = print,
) -> Path:
    """Write ``<book_dir>/_build/pdf/book.pdf``; its path.

    Runs the chapters that have no executed notebook yet (with ``profile``),
    builds the single-page HTML book and prints it.

    Raises
    ------
    RuntimeError
        If there is no Chromium, or the build or the printing fails.
    """
    from . import assets as book_assets
    from .chapters import project_root
    from .pipeline import build_book, reproduce

    chromium = chromium or chromium_executable()
    if not chromium:
        raise RuntimeError("no Chromium to print the book with (Debian: apt-get install -y chromium)")
    root = project_root()
    book_dir = Path(book_dir).resolve() if book_dir else root
    todo = missing_chapters(book_dir)
    if todo:
        log(f"[book pdf] running the chapters not yet executed: {', '.join(ch.short for ch in todo)}")
        reproduce(profile=profile, only=[ch.short for ch in todo], build=False, book_dir=book_dir, root=root, log=log)
    elif book_dir != root:
        from .pipeline import prepare_book_dir

        prepare_book_dir(root, book_dir)
    build_book(book_dir, log=log, builder="singlehtml")
    html = _print_page(book_dir / "_build" / "singlehtml")
    local = book_assets.installed(book_dir / book_assets.ASSETS_DIR)
    pdf = book_dir / PDF_PATH
    print_to_pdf(html, pdf, chromium, offline=local)
    return pdf


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m iwmlib.book.pdf [--book-dir DIR] [--profile full]``."""
    parser = argparse.ArgumentParser(prog="python -m iwmlib.book.pdf", description=__doc__.splitlines()[0])
    parser.add_argument("--book-dir", default=None, help="book directory (default: the project root)")
    parser.add_argument(
        "--profile",
        choices=("quick", "full"),
        default="full",
        help="profile for chapters that must be run first (default: full)",
    )
    args = parser.parse_args(argv)
    start = time.perf_counter()
    try:
        pdf = build_pdf(args.book_dir, profile=args.profile)
    except RuntimeError as exc:
        print(f"make pdf: {exc}", file=sys.stderr)
        return 1
    print(f"PDF written: {pdf} ({pdf.stat().st_size / 1e6:.1f} MB, {time.perf_counter() - start:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

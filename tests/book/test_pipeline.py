"""iwmlib.book.pipeline: the order of the chapters and the book's sources."""

from __future__ import annotations

import json

from iwmlib.book import chapters
from iwmlib.book.pipeline import prepare_book_dir


def test_chapters_start_longest_first(tmp_path):
    """Recorded durations order the chapters longest first; a chapter without one (a fresh build) goes
    before them, the later chapters first; a broken copy counts as unrecorded."""
    from iwmlib.book.pipeline import longest_first

    book = chapters.CHAPTERS[:4]
    durations = {book[0].stem: 3.0, book[1].stem: 9.0}
    for ch in book[:2]:
        (tmp_path / ch.filename).write_text(json.dumps({"metadata": {"papermill": {"duration": durations[ch.stem]}}}))
    (tmp_path / book[2].filename).write_text("{not json")
    assert [ch.stem for ch in longest_first(book, tmp_path)] == [book[3].stem, book[2].stem, book[1].stem, book[0].stem]
    assert [ch.stem for ch in longest_first(book, tmp_path / "none")] == [ch.stem for ch in reversed(book)]


def test_the_book_directory_gets_the_config_toc_and_pages(tmp_path):
    root = chapters.project_root()
    prepare_book_dir(root, tmp_path)
    assert (tmp_path / "_config.yml").read_text() == (root / "_config.yml").read_text()
    assert (tmp_path / "_toc.yml").is_file() and (tmp_path / "book" / "intro.md").is_file()

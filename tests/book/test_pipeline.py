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


def test_chapters_that_read_no_study_run_beside_the_studies_and_failures_are_raised_together(monkeypatch, tmp_path):
    """The concepts, model and explorer chapters start with the studies, one at a time; the others after
    the studies; a failure in each group is raised once, naming both."""
    import threading

    import pytest

    from iwmlib.book import pipeline

    events: list[tuple[str, tuple[str, ...], int]] = []
    studies_done = threading.Event()

    def fake_compute(chs, parameters, *, root, jobs, log):
        events.append(("studies", tuple(ch.stem for ch in chs), jobs))
        studies_done.set()

    def fake_execute(chs, parameters, chapters_dir, *, root, timeout, jobs, log):
        events.append(("chapters", tuple(ch.stem for ch in chs), jobs))
        if any(not ch.studies for ch in chs):
            assert jobs == 1
        else:
            assert studies_done.is_set()  # only once the studies are computed
        if any(ch.stem in ("00_concepts", "13_robustness") for ch in chs):
            raise pipeline.ChapterFailed(f"{chs[0].stem} failed")
        return {ch.stem: 1.0 for ch in chs}

    monkeypatch.setattr(pipeline, "compute_studies", fake_compute)
    monkeypatch.setattr(pipeline, "execute_chapters", fake_execute)
    book = list(chapters.CHAPTERS)
    with pytest.raises(pipeline.ChapterFailed) as caught:
        pipeline._studies_then_chapters(book, {}, tmp_path, root=tmp_path, timeout=None, jobs=2, log=print)
    assert "00_concepts failed" in str(caught.value) and "02_bush_optimisation failed" in str(caught.value)
    beside = next(stems for kind, stems, _ in events if kind == "chapters" and "00_concepts" in stems)
    assert set(beside) == {"00_concepts", "01_model_and_benchmark", "09_explorer"}
    studies = next(stems for kind, stems, _ in events if kind == "studies")
    assert not set(beside) & set(studies) and len(beside) + len(studies) == len(book)

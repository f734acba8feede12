"""iwmlib.book.chapters: the chapters of the book and how a reader names them."""

import pytest

from iwmlib.book.chapters import CHAPTERS, project_root, resolve_chapters


def test_the_root_holds_the_notebooks_and_the_toc():
    root = project_root()
    assert (root / "_toc.yml").is_file() and (root / "notebooks").is_dir()
    assert all((root / "notebooks" / ch.filename).is_file() for ch in CHAPTERS)


def test_chapters_by_number_name_or_stem():
    assert [c.stem for c in resolve_chapters("3,pareto")] == ["03_all_parameters_jm", "11_pareto"]
    assert [c.stem for c in resolve_chapters(None)] == [c.stem for c in CHAPTERS]


def test_an_unknown_chapter_is_refused():
    with pytest.raises(ValueError):
        resolve_chapters("99")

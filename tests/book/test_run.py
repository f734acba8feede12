"""iwmlib.book.run: a chapter's checked parameters and its results directory."""

from pathlib import Path

import pytest

from iwmlib.book.chapters import project_root
from iwmlib.book.run import check_layouts, resolve_results_dir


def test_layouts_are_checked():
    assert check_layouts(["I-1", "III-2"]) == ("I-1", "III-2")
    assert check_layouts([]) is None
    with pytest.raises(ValueError, match="unknown layout 'X'"):
        check_layouts(["X"])


def test_relative_results_are_taken_from_the_project_root(tmp_path):
    assert resolve_results_dir("results") == project_root() / "results"
    assert resolve_results_dir(tmp_path) == tmp_path
    assert Path(resolve_results_dir("a/b")).is_absolute()

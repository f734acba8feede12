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


def test_glue_all_glues_each_entry_with_its_record(monkeypatch):
    from iwmlib.book import run as run_module
    from iwmlib.book.numbers import Glue

    calls = []
    monkeypatch.setattr(run_module, "glue", lambda name, value, **kw: calls.append((name, value, kw)))
    run_module.glue_all([Glue("a", 1.0, "%", "optimum"), Glue("b", "text")])
    assert calls == [
        ("a", 1.0, {"unit": "%", "kind": "optimum", "sense": "min", "number": None}),
        ("b", "text", {"unit": "", "kind": None, "sense": "min", "number": None}),
    ]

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


# --------------------------------------------------------------------------
# thin chapters (issue 18): what a chapter computes is a library call

#: Most code lines of a chapter outside its parameters cell, its exercises' worked solutions included.
MAX_CODE_LINES = 50


def code_lines(notebook: dict) -> tuple[int, int]:
    """(main, solutions): non-blank, non-comment code lines of a notebook, the ``parameters`` cell left out.

    A code cell counts towards the solutions when it lies between a markdown cell's ``{solution-start}``
    directive and the next ``{solution-end}`` (sphinx-exercise's gated solutions).
    """
    import re

    main = solutions = 0
    in_solution = False
    for cell in notebook["cells"]:
        source = "".join(cell["source"])
        if cell["cell_type"] == "markdown":
            for directive in re.findall(r"\{solution-(start|end)\}", source):
                in_solution = directive == "start"
            continue
        if cell["cell_type"] != "code" or "parameters" in cell.get("metadata", {}).get("tags", []):
            continue
        lines = sum(1 for line in source.splitlines() if line.strip() and not line.strip().startswith("#"))
        if in_solution:
            solutions += lines
        else:
            main += lines
    return main, solutions


def test_code_lines_are_counted_outside_parameters_main_and_solutions_apart():
    def cell(kind, source, tags=()):
        return {"cell_type": kind, "source": source, "metadata": {"tags": list(tags)}}

    notebook = {
        "cells": [
            cell("code", "a = 1\nb = 2\n", ["parameters"]),
            cell("code", "# a comment\n\nx = 1\ny = [\n    2,\n]\n"),
            cell("markdown", "```{solution-start} ex-01-1\n:class: dropdown\n```\nThe idea."),
            cell("code", "print(x)\n"),
            cell("markdown", "```{solution-end}\n```"),
            cell("code", "run.provenance()"),
        ]
    }
    assert code_lines(notebook) == (5, 1)  # x, y over three lines, run.provenance(); print(x)
    assert sum(code_lines(notebook)) == 6  # what the rule counts


@pytest.mark.parametrize("chapter", CHAPTERS, ids=lambda ch: ch.short)
def test_every_chapter_is_thin(chapter):
    """At most MAX_CODE_LINES code lines outside the parameters cell, the worked solutions included."""
    import json

    notebook = json.loads((project_root() / "notebooks" / chapter.filename).read_text(encoding="utf-8"))
    main, solutions = code_lines(notebook)
    assert main + solutions <= MAX_CODE_LINES, (
        f"{chapter.filename}: {main} code lines and {solutions} in the solutions; move what it computes into iwmlib"
    )

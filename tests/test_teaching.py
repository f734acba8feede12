"""Teaching (issue 16): exercises on every chapter, the students' edition, every optimum one click away.

The source checks read the notebooks; the browser tests read the built
readers' edition (``built_book``: the quick book, or ``$IWM_BUILT_BOOK``) and
the students' edition (``built_students_book``: built from the same executed
chapters, or ``$IWM_BUILT_STUDENTS_BOOK``) in headless Chromium, offline.
"""

from __future__ import annotations

import json
import os
import re
import shutil
from pathlib import Path
from urllib.parse import urlsplit

import pytest
from browser import chromium_missing, offline_browser

from iwmlib.book import chapters
from iwmlib.book.editions import STUDENTS_HTML

NOTEBOOKS = chapters.project_root() / "notebooks"
EXERCISE = re.compile(r"```\{exercise-start\}[^\n]*\n:label: (ex-\d\d-\d)")
SOLUTION = re.compile(r"```\{solution-start\} (ex-\d\d-\d)\n:class: dropdown")
KINDS = ("By hand", "Compute", "Explore")


def _markdown(stem: str) -> list[str]:
    nb = json.loads((NOTEBOOKS / f"{stem}.ipynb").read_text(encoding="utf-8"))
    return ["".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown"]


def exercise_labels(stem: str) -> list[str]:
    return [m for text in _markdown(stem) for m in EXERCISE.findall(text)]


def solution_phrases(stem: str) -> list[str]:
    """A plain phrase (six words, no markup) from the first prose line of each solution of a chapter."""
    phrases = []
    for text in _markdown(stem):
        for start in re.finditer(r"```\{solution-start\}[^`]*```", text):
            phrase = _first_phrase(text[start.end() :])
            if phrase:
                phrases.append(phrase)
    return phrases


def _first_phrase(body: str) -> str | None:
    for line in body.splitlines():
        if line.startswith("```"):
            return None
        for segment in re.split(r"\$[^$]*\$|`[^`]*`|<[^>]+>|\[[^\]]*\]\([^)]*\)|[*_(),;:.]", line):
            words = segment.split()
            if len(words) >= 5 and all(w.isalpha() for w in words[:5]):
                return " ".join(words[:5])
    return None


# --------------------------------------------------------------------------
# the sources


@pytest.mark.parametrize("chapter", chapters.CHAPTERS, ids=lambda ch: ch.short)
def test_every_chapter_has_objectives_and_two_exercises_with_folded_solutions(chapter):
    text = "\n".join(_markdown(chapter.stem))
    assert "## Learning objectives" in text
    assert text.index("## Learning objectives") < text.index("## Prerequisites")
    labels = exercise_labels(chapter.stem)
    assert len(labels) >= 2, labels
    assert all(label.startswith(f"ex-{chapter.number}-") for label in labels)
    assert sorted(SOLUTION.findall(text)) == sorted(labels)  # one folded solution each
    assert text.count("{solution-end}") == len(labels) and text.count("{exercise-end}") == len(labels)
    assert text.index("## Exercises") < text.index("## Summary")


def test_thirty_exercises_of_three_kinds():
    titles = []
    for ch in chapters.CHAPTERS:
        titles += re.findall(r"```\{exercise-start\} ([^\n]*)", "\n".join(_markdown(ch.stem)))
    assert len(titles) >= 30
    for kind in KINDS:
        assert sum(t.startswith(kind) for t in titles) >= 5, kind


# --------------------------------------------------------------------------
# links to the live explorer


# --------------------------------------------------------------------------
# in the browser


@pytest.fixture(scope="module")
def browser():
    reason = chromium_missing()
    if reason:
        pytest.skip(reason)
    with offline_browser() as b:
        yield b


@pytest.fixture(scope="session")
def built_students_book(built_book):
    """``_build/html-students``: ``$IWM_BUILT_STUDENTS_BOOK``, or built beside ``built_book`` from its chapters."""
    given = os.environ.get("IWM_BUILT_STUDENTS_BOOK")
    if given:
        html = Path(given).resolve()
        if not (html / "index.html").is_file():
            pytest.fail(f"IWM_BUILT_STUDENTS_BOOK={given} is not a built book (no index.html)")
        return html
    from iwmlib.book import pipeline

    book_dir = built_book.parent.parent
    if os.environ.get("IWM_BUILT_BOOK"):  # never write into a given build: copy its sources and chapters
        pytest.fail("set IWM_BUILT_STUDENTS_BOOK as well as IWM_BUILT_BOOK")
    pipeline.build_book(book_dir, log=lambda *_: None, edition="students")
    shutil.rmtree(book_dir / "_build" / ".students", ignore_errors=True)
    return book_dir / STUDENTS_HTML


def _cell_text(page, row, column: int) -> str:
    return row.locator("td").nth(column).inner_text()


@pytest.mark.slow
@pytest.mark.browser
def test_a_table_link_opens_the_explorer_with_the_tables_indices(built_book, browser):
    """Chapter 2's first inerter design in a result table: follow its link, find its J1, J3 and Jm in the explorer."""
    page = browser.open(built_book / "book" / "chapters" / "02_bush_optimisation.html")
    link = page.locator("table a.iwm-explorer-link[href*='b=']").first  # an optimised design with an inerter
    row = link.locator("xpath=ancestor::tr[1]")
    header = [h.inner_text() for h in link.locator("xpath=ancestor::table[1]").locator("thead th").all()]
    columns = {name: i for i, name in enumerate(header)}
    shown = {
        key: _cell_text(page, row, columns[title])
        for key, title in (("J1", "J1 [m/s²]"), ("J3", "J3 [N]"), ("Jm", "Jm [µm]"))
    }
    href = link.get_attribute("href")
    assert len(re.findall(r"\d\.\d{9,}", href)) >= 1  # element values written with >= 10 significant digits
    link.click()
    page.wait_for_selector('#iwm-live-explorer[data-ready="true"]', timeout=15_000)
    assert urlsplit(page.url).path.endswith("/book/live-explorer.html")
    assert page.locator(".iwm-lx-message").is_hidden()  # the address was read without complaint
    for key, text in shown.items():
        value = float(page.get_attribute(f'[data-index="{key}"]', "data-value")) * (1e6 if key == "Jm" else 1.0)
        assert float(f"{value:.4g}") == float(text.replace("−", "-")), key
    page.context.close()
    assert browser.blocked == [] and browser.failed == []


@pytest.mark.slow
@pytest.mark.browser
def test_the_students_edition_has_every_exercise_and_no_solution(built_book, built_students_book, browser):
    readers, students = built_book, built_students_book
    for ch in chapters.CHAPTERS:
        labels = exercise_labels(ch.stem)
        for html, solutions in ((readers, len(labels)), (students, 0)):
            page = browser.open(html / "book" / "chapters" / f"{ch.stem}.html")
            assert page.locator("div.exercise").count() == len(labels), (html, ch.stem)
            for label in labels:
                assert page.locator(f"[id='{label}']").count() == 1, (html, label)
            assert page.locator("div.solution").count() == solutions, (html, ch.stem)
            page.context.close()
    # nothing of a solution anywhere in the students' edition: no solution markup, no page sources
    for path in students.rglob("*"):
        if path.suffix in (".html", ".js", ".txt", ".ipynb"):
            text = path.read_text(encoding="utf-8", errors="replace")
            assert "solution-start" not in text and 'class="solution' not in text, path
    assert not (students / "_sources").exists()
    texts = [
        p.read_text(encoding="utf-8", errors="replace") for p in students.rglob("*") if p.suffix in (".html", ".js")
    ]
    squashed = [re.sub(r"<[^>]+>|\s+", " ", t) for t in texts]
    for ch in chapters.CHAPTERS:
        readers_page = re.sub(
            r"<[^>]+>|\s+", " ", (readers / "book" / "chapters" / f"{ch.stem}.html").read_text("utf-8")
        )
        phrases = solution_phrases(ch.stem)
        assert phrases, ch.stem
        for phrase in phrases:
            pattern = re.compile(r"\s+".join(map(re.escape, phrase.split())))
            assert pattern.search(readers_page), (ch.stem, phrase)  # the check can see a solution where there is one
            assert not any(pattern.search(t) for t in squashed), (ch.stem, phrase)
    assert browser.blocked == [] and browser.failed == []

"""Every notebook runs under papermill with the quick profile; overrides take effect.

The nine notebooks are executed once per session, in dependency order and
sharing one results directory (``notebook_session.executed_book``); the
book test reuses the same executed notebooks.
"""

from __future__ import annotations

import json
import math
import re

import pytest
from notebook_session import ROOT, errors, executed_book, glued, load

from iwmlib.book import chapters

pytestmark = pytest.mark.slow


@pytest.mark.parametrize("chapter", chapters.CHAPTERS, ids=lambda ch: ch.short)
def test_notebook_executes_with_quick_parameters(chapter):
    book_dir, results, _ = executed_book()
    path = book_dir / "book" / "chapters" / chapter.filename
    assert path.is_file(), f"{chapter.stem} was not executed"
    nb = load(path)
    assert not errors(nb)
    injected = [c for c in nb["cells"] if "injected-parameters" in c.get("metadata", {}).get("tags", [])]
    assert injected and 'profile = "quick"' in "".join(injected[0]["source"])
    assert nb["metadata"]["papermill"]["exception"] in (None, False)
    values = glued(nb)
    assert values, "every chapter glues its numbers into the text"
    # every glue key the Markdown uses is defined by the notebook
    import re

    used = set()
    for cell in nb["cells"]:
        if cell["cell_type"] == "markdown":
            src = "".join(cell["source"])
            used |= {m.split(":")[0] for m in re.findall(r"\{glue:text\}`([^`]+)`", src) if "::" not in m}
            used |= set(re.findall(r"```\{glue:figure\} (\S+)", src))
    assert used <= set(values), sorted(used - set(values))


def test_study_notebooks_share_the_results_cache():
    _, results, _ = executed_book()
    studies = ("bushes", "jm_all", "strut", "relaxation", "all", "sensitivity", "fullband", "pareto", "passive_bound")
    studies += ("robustness",)
    for name in studies:
        assert len(list((results / name).glob("*.json"))) == 1, name  # one run per study: every chapter used the same
    assert any((results / "cache").glob("*.json"))


def test_no_chapter_shows_a_path_of_this_machine():
    book_dir, results, _ = executed_book()
    for path in sorted((book_dir / "book" / "chapters").glob("*.ipynb")):
        text = path.read_text(encoding="utf-8")
        for machine_path in (str(ROOT), str(results), str(book_dir)):
            # a relative path to a directory outside the project (../../tmp/...) is not absolute
            assert not re.search(r"(?<!\.\.)" + re.escape(machine_path), text), f"{path.name} shows {machine_path}"


def test_quick_run_reproduces_the_benchmark():
    book_dir, _, _ = executed_book()
    values = glued(load(book_dir / "book" / "chapters" / "01_model_and_benchmark.ipynb"))
    assert f"{float(values['bench_J1']):.4g}" == "1.473"
    assert f"{float(values['bench_J3']):.4g}" == "928.5"
    assert f"{float(values['bench_Jm']):.4g}" == "2.265"
    damper = glued(load(book_dir / "book" / "chapters" / "02_bush_optimisation.ipynb"))["damper_both_change"]
    assert float(damper) == pytest.approx(-82.5, abs=0.1)


def test_papermill_override_changes_the_result(tmp_path):
    """speed_kmh=90 changes the glued J1 of chapter 1 (J1 grows with sqrt(V))."""
    import papermill

    out = tmp_path / "01_at_90.ipynb"
    papermill.execute_notebook(
        str(ROOT / "notebooks" / "01_model_and_benchmark.ipynb"),
        str(out),
        parameters={"speed_kmh": 90.0},
        kernel_name="python3",
        cwd=str(ROOT),
        progress_bar=False,
    )
    at_90 = float(glued(load(out))["J1"])
    book_dir, _, _ = executed_book()
    at_60 = float(glued(load(book_dir / "book" / "chapters" / "01_model_and_benchmark.ipynb"))["J1"])
    assert at_90 == pytest.approx(at_60 * math.sqrt(90 / 60), rel=1e-9)
    text = json.dumps(load(out))
    assert "the paper&#x27;s values do not apply" in text or "the paper's values do not apply" in text


def test_reproduce_only_one_chapter_with_a_parameter(tmp_path):
    """`iwm reproduce --only strut -p speed_kmh=90 --no-build` reruns chapter 4 only, at 90 km/h."""
    from iwmlib.cli import main

    book_dir, results, _ = executed_book()
    before = {p: p.read_bytes() for p in results.rglob("*.json")}
    target = tmp_path / "book"
    code = main(
        [
            "reproduce",
            "--profile",
            "quick",
            "--only",
            "strut",
            "-p",
            "speed_kmh=90",
            "--no-build",
            "--book-dir",
            str(target),
            "--results-dir",
            str(results),
        ]
    )
    assert code == 0
    executed = sorted(p.name for p in (target / "book" / "chapters").glob("*.ipynb"))
    assert executed == ["04_strut_optimisation.ipynb"]
    nb = load(target / "book" / "chapters" / "04_strut_optimisation.ipynb")
    injected = next(c for c in nb["cells"] if "injected-parameters" in c.get("metadata", {}).get("tags", []))
    assert "speed_kmh = 90.0" in "".join(injected["source"])
    assert not errors(nb)
    provenance = [
        "".join(o.get("data", {}).get("text/html", ""))
        for c in nb["cells"]
        if "run.provenance()" in "".join(c["source"])
        for o in c.get("outputs", [])
    ]
    assert any("speed_kmh" in html and "90" in html for html in provenance)  # the changed parameter is shown
    assert all(p.read_bytes() == content for p, content in before.items())  # the 60 km/h results are untouched
    assert len(list((results / "strut").glob("*.json"))) == 2  # the 90 km/h run sits beside them

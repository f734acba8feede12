"""The book builds with `jupyter-book build -W -n --keep-going` from the quick-profile notebooks."""

from __future__ import annotations

import pytest

from iwmlib.book import chapters

pytestmark = pytest.mark.slow

# what each chapter page must contain: tables (by caption) and figures (by alt text)
EXPECTED = {
    "01_model_and_benchmark": [
        "Table 1. Parameters",
        "Eq. 7. Indices",
        "Schematic of the five-mass",
        "Network diagrams of the absorber layouts",
        "Frequency responses of the three models",
        "reconstructed",
    ],
    "02_bush_optimisation": [
        "Table 2. Damper bushes",
        "Table 3. Inerter-integrated bushes",
        "Gap deformation in the time domain",
    ],
    "03_all_parameters_jm": ["Table 4. All parameters optimised"],
    "04_strut_optimisation": ["Table 5. The strut optimised"],
    "05_jm_relaxation": ["Change of J1 and J3 against the relaxation"],
    "06_all_parameters_j1_j3": ["Table 6. All parameters optimised"],
    "07_sensitivity": ["Contours of J1 and J3", "Contours of Jm", "Worst case of"],
    "08_road_simulation": ["Time history, PSD and road profile", "Simulated RMS values"],
    "09_explorer": ["saved state", "Gains and PSDs of the initial design"],
    "11_pareto": ["Trade-off fronts of J1, J3 and Jm", "Knee designs of the fronts"],
    "13_robustness": ["Table 13.2. Headline changes", "Box plots of the headline changes", "Beyond the paper"],
    "10_fullband": ["The J_m optima of the paper and the full-band optima", "Gap deformation PSDs", "Beyond the paper"],
    "12_passive_bound": [
        "The best positive-real biquadratic admittances",
        "Coefficients of the bound admittances",
        "Realisations of the bound admittances",
        "Magnitude of the admittance of each bound",
    ],
}


# built_book (conftest.py): the quick-profile book, built once per session


def test_index_and_every_page_exist(built_book):
    assert (built_book / "index.html").is_file()
    for page in ("book/intro", "book/reproducibility", "book/references"):
        assert (built_book / f"{page}.html").is_file()
    for ch in chapters.CHAPTERS:
        assert (built_book / "book" / "chapters" / f"{ch.stem}.html").is_file(), ch.stem


@pytest.mark.parametrize("stem", list(EXPECTED))
def test_chapter_pages_show_their_tables_and_figures(built_book, stem):
    html = (built_book / "book" / "chapters" / f"{stem}.html").read_text(encoding="utf-8")
    for needle in EXPECTED[stem]:
        assert needle in html, f"{stem}: {needle!r} missing"
    assert "Traceback" not in html
    assert html.count("<img") >= (
        1 if stem not in ("03_all_parameters_jm", "04_strut_optimisation", "06_all_parameters_j1_j3") else 0
    )
    assert "Overview" in html and "Summary" in html and "What next" in html


def test_reproducibility_page_glues_numbers_from_the_chapters(built_book):
    html = (built_book / "book" / "reproducibility.html").read_text(encoding="utf-8")
    assert "1.473" in html and "928.5" in html and "2.265" in html
    assert "reconstructed" in html and "Table 1. Parameters" in html
    refs = (built_book / "book" / "references.html").read_text(encoding="utf-8")
    assert "Luo" in refs and "Smith" in refs


def _head_commit() -> str:
    import subprocess

    return subprocess.run(
        ["git", "rev-parse", "HEAD"], cwd=chapters.project_root(), check=True, capture_output=True, text=True
    ).stdout.strip()


@pytest.mark.parametrize("stem", list(EXPECTED))
def test_every_chapter_ends_with_its_provenance(built_book, stem):
    import numpy

    html = (built_book / "book" / "chapters" / f"{stem}.html").read_text(encoding="utf-8")
    tail = html[html.index("Provenance of this page") :]
    assert _head_commit() in tail
    for needle in (
        "numpy",
        numpy.__version__,
        "scipy",
        "pymoo",
        "matplotlib",
        "papermill",
        "jupyter-book",
        "optimiser, seed",
        "fast, 0",
        "quick",
    ):
        assert needle in tail, f"{stem}: {needle!r} missing from the provenance table"
    # the tests pass results_dir (a temporary folder): the one parameter that differs from the defaults
    assert "parameter <code>results_dir</code>" in tail and "parameter <code>profile</code>" not in tail


def test_reproducibility_and_citation_pages_state_the_commit_and_numpy(built_book):
    import re

    import numpy

    repro = (built_book / "book" / "reproducibility.html").read_text(encoding="utf-8")
    text = re.sub(r"\s+", " ", re.sub(r"<[^>]+>", "", repro))
    assert f"commit {_head_commit()}" in text and f"numpy {numpy.__version__}." in text
    cite = (built_book / "book" / "how-to-cite.html").read_text(encoding="utf-8")
    assert "Vehicle System Dynamics" in cite and "62(8)" in cite and _head_commit() in cite


def test_citation_file_names_the_companion_and_the_paper():
    import yaml

    cff = yaml.safe_load((chapters.project_root() / "CITATION.cff").read_text(encoding="utf-8"))
    assert cff["cff-version"] == "1.2.0" and cff["type"] == "software"
    paper = cff["preferred-citation"]
    assert (paper["journal"], paper["volume"], paper["issue"], paper["year"]) == (
        "Vehicle System Dynamics",
        62,
        8,
        2024,
    )


def test_no_absolute_path_of_this_machine_in_the_html(built_book):
    """Every page, source copy and static file of the built book is free of this machine's paths."""
    from notebook_session import ROOT

    book_dir = built_book.parent.parent
    for path in built_book.rglob("*"):
        if path.is_file() and path.suffix in {".html", ".ipynb", ".txt", ".js", ".json", ".css"}:
            text = path.read_text(encoding="utf-8", errors="replace")
            for machine_path in (str(ROOT), str(book_dir)):
                assert machine_path not in text, f"{path.relative_to(built_book)} shows {machine_path}"

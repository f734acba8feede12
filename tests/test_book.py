"""The book builds with `jupyter-book build -W -n --keep-going` from the quick-profile notebooks."""

from __future__ import annotations

import shutil

import pytest
from notebook_session import executed_book

from iwmlib.book import chapters, pipeline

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
    "10_fullband": ["The J_m optima of the paper and the full-band optima", "Gap deformation PSDs", "Beyond the paper"],
}


@pytest.fixture(scope="module")
def built_book():
    book_dir, _, _ = executed_book()
    shutil.rmtree(book_dir / "_build", ignore_errors=True)
    pipeline.prepare_book_dir(chapters.project_root(), book_dir)
    pipeline.build_book(book_dir, log=lambda *_: None)  # raises if the -W build fails
    return book_dir / "_build" / "html"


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

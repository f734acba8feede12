"""Shared fixtures: the reference model (an independent implementation) and the built book."""

import os
import shutil
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

import iwmlib  # noqa: E402


@pytest.fixture(scope="session")
def benchmark_indices():
    """Indices of the paper's default design, computed by iwmlib."""
    return iwmlib.default_indices()


#: In CI (``CI=true``) a browser or PDF test that skips (no Chromium, no pdftotext, no Playwright, no
#: offline assets) fails instead: CI must test the book as a reader sees it.
IN_CI = os.environ.get("CI", "").lower() == "true"


#: Test modules that share one expensive session object run in one pytest-xdist worker
#: (``make test`` runs two, ``--dist loadgroup``): the quick book executed once
#: (:func:`notebook_session.executed_book`, the ``built_book`` fixture) and the quick studies
#: (the ``quick_studies`` fixture). Every other module is a group of its own, so that its
#: module-scoped fixtures are computed once too.
SHARED_SESSION_GROUPS = {
    "book": ("test_book", "test_browser", "test_live_explorer", "test_notebooks", "test_teaching"),
    "quick_studies": (
        "test_all",
        "test_bushes",
        "test_fullband",
        "test_jm_all",
        "test_pareto",
        "test_passive_bound",
        "test_practical",
        "test_relaxation",
        "test_schema",
        "test_sensitivity",
        "test_strut",
        "test_studies",
        "test_trust",
    ),
}


@pytest.hookimpl(wrapper=True)  # around the other implementations: before pytest-xdist's reads the groups
def pytest_collection_modifyitems(config, items):
    group_of = {module: group for group, modules in SHARED_SESSION_GROUPS.items() for module in modules}
    for item in items:
        module = item.path.stem
        item.add_marker(pytest.mark.xdist_group(group_of.get(module, module)))
    return (yield)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if IN_CI and report.skipped and item.get_closest_marker("browser") is not None:
        reason = report.longrepr[-1] if isinstance(report.longrepr, tuple) else str(report.longrepr)
        report.outcome = "failed"
        report.longrepr = f"a browser test may not skip in CI (CI=true): {reason}"


@pytest.fixture(scope="session")
def quick_studies(tmp_path_factory):
    """Every study, quick profile on the small layout set, run once per session: (results directory, records)."""
    from study_runs import quick_run

    from iwmlib.studies import STUDIES

    results = tmp_path_factory.mktemp("results")
    return results, {name: quick_run(name, results) for name in STUDIES}


@pytest.fixture(scope="session")
def built_book():
    """``_build/html`` of the book the browser tests read.

    ``$IWM_BUILT_BOOK`` names an existing build (CI sets it to the full
    ``make book``); otherwise the quick-profile book (notebooks run once per
    session), built with ``-W``.
    """
    given = os.environ.get("IWM_BUILT_BOOK")
    if given:
        html = Path(given).resolve()
        if not (html / "index.html").is_file():
            pytest.fail(f"IWM_BUILT_BOOK={given} is not a built book (no index.html)")
        return html
    from notebook_session import executed_book

    from iwmlib.book import chapters, pipeline

    book_dir, _, _ = executed_book()
    shutil.rmtree(book_dir / "_build", ignore_errors=True)
    pipeline.prepare_book_dir(chapters.project_root(), book_dir)
    pipeline.build_book(book_dir, log=lambda *_: None)  # raises if the -W build fails
    return book_dir / "_build" / "html"

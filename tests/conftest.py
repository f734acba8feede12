"""Shared fixtures: the reference model (an independent implementation) and the built book."""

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


@pytest.fixture(scope="session")
def built_book():
    """``_build/html`` of the quick-profile book (notebooks run once per session), built with ``-W``."""
    from notebook_session import executed_book

    from iwmlib.book import chapters, pipeline

    book_dir, _, _ = executed_book()
    shutil.rmtree(book_dir / "_build", ignore_errors=True)
    pipeline.prepare_book_dir(chapters.project_root(), book_dir)
    pipeline.build_book(book_dir, log=lambda *_: None)  # raises if the -W build fails
    return book_dir / "_build" / "html"

"""Shared fixtures: the reference model (an independent implementation)."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))

import iwmlib  # noqa: E402


@pytest.fixture(scope="session")
def benchmark_indices():
    """Indices of the paper's default design, computed by iwmlib."""
    return iwmlib.default_indices()

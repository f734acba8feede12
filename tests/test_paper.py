"""iwmlib.paper: the paper's printed benchmark and rounding."""

import pytest

from iwmlib.paper import matches_benchmark, round_significant


@pytest.mark.parametrize(
    ("value", "digits", "expected"),
    [(1.47332, 2, 1.5), (0.0012345, 3, 0.00123), (-98765.0, 2, -99000.0), (0.0, 3, 0.0)],
)
def test_round_significant(value, digits, expected):
    assert round_significant(value, digits) == pytest.approx(expected, rel=1e-12)


def test_the_computed_default_design_matches_eq7(benchmark_indices):
    assert matches_benchmark(benchmark_indices.as_dict())


def test_a_different_design_does_not(benchmark_indices):
    moved = dict(benchmark_indices.as_dict(), J3=benchmark_indices.J3 * 1.2)
    assert not matches_benchmark(moved)

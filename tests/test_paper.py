"""iwmlib.paper: the paper's printed benchmark and rounding."""

import pytest

from iwmlib.paper import PAPER_DEFAULT, benchmark_windows, matches_benchmark, round_significant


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


@pytest.mark.parametrize("digits", [1, 2, 3])
def test_the_benchmark_windows_hold_what_rounds_to_eq7(digits):
    windows = benchmark_windows(digits)
    assert list(windows) == list(PAPER_DEFAULT)
    for name, (low, high) in windows.items():
        printed = PAPER_DEFAULT[name]
        assert low <= printed <= high
        for value, inside in ((low + 0.01 * (high - low), True), (high - 0.01 * (high - low), True),
                              (low - 0.01 * (high - low), False), (high + 0.01 * (high - low), False)):  # fmt: skip
            assert matches_benchmark({**PAPER_DEFAULT, name: value}, digits) is inside


def test_the_two_digit_windows_are_those_the_chapter_quotes():
    quoted = {"J1": (1.45, 1.55), "J3": (925.0, 935.0), "Jm": (2.25e-6, 2.35e-6)}
    assert {name: pytest.approx(ends, rel=1e-12) for name, ends in quoted.items()} == benchmark_windows()

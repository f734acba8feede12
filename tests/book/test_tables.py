"""iwmlib.book.tables: how the book writes numbers and tables."""

import pytest

from iwmlib.book.tables import difference, fmt, html_math, percent, sci


@pytest.mark.parametrize(
    ("value", "digits", "expected"),
    [(1234.5678, 4, "1235"), (1.47332, 4, "1.473"), (0.5, 3, "0.500"), ("text", 4, "text")],
)
def test_fmt_significant_figures(value, digits, expected):
    assert fmt(value, digits) == expected


def test_powers_of_ten_and_percent():
    assert sci(5e-7) == "5×10⁻⁷"
    assert percent(-82.4812) == "−82.48 %"  # a true minus sign
    assert percent(None) == "–"


def test_difference_says_when_a_side_is_missing():
    assert difference(None, 1.0) == "–"
    assert difference(1.0, 1.1, percent=True) == "+0.10 pp"


def test_inline_math_becomes_html():
    assert html_math("a $J_1$ b") == "a <i>J</i><sub>1</sub> b"

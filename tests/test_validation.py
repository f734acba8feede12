"""iwmlib._validation: the checks every boundary of the library calls."""

import math

import numpy as np
import pytest

from iwmlib._validation import check_in_range, check_jobs, check_positive_finite, check_positive_int, check_seed


@pytest.mark.parametrize("value", [1, 2.5, np.float64(3.0)])
def test_positive_finite_values_are_floats(value):
    assert check_positive_finite("k", value) == float(value)
    assert isinstance(check_positive_finite("k", value), float)


@pytest.mark.parametrize("value", [0.0, -1.0, math.inf, math.nan, "4", None, True])
def test_other_values_are_refused_naming_the_quantity(value):
    with pytest.raises(ValueError, match="k"):
        check_positive_finite("k", value)


def test_range_is_inclusive_and_says_the_unit():
    assert check_in_range("b", 10.0, 10.0, 20.0, "kg") == 10.0
    assert check_in_range("b", 20.0, 10.0, 20.0, "kg") == 20.0
    with pytest.raises(ValueError, match="b"):
        check_in_range("b", 20.000001, 10.0, 20.0, "kg")


def test_seed_and_counts():
    assert check_seed(0) == 0
    assert check_seed(None, allow_none=True) is None
    for bad in (-1, 1.5, True, None, "0"):
        with pytest.raises(ValueError):
            check_seed(bad)
    assert check_positive_int("vehicles", 3) == 3
    for bad in (0, -2, 2.0, True):
        with pytest.raises(ValueError, match="vehicles"):
            check_positive_int("vehicles", bad)


def test_jobs():
    assert check_jobs(2) == 2
    assert check_jobs(-1) == -1
    for bad in (0, -2, 1.5, "2"):
        with pytest.raises(ValueError):
            check_jobs(bad)

"""Checks of user input shared by every layer (private).

Each check returns the value in its canonical type or raises ``ValueError``
with one line naming the quantity and saying what was wrong, so that the
boundary (the CLI, a notebook's parameters cell, a public constructor) can
report it as bad input.
"""

from __future__ import annotations

import math
import numbers
import os
from typing import Any, Literal, overload

__all__ = ["check_positive_finite", "check_in_range", "check_seed", "check_positive_int", "check_jobs"]


def check_positive_finite(name: str, value: Any) -> float:
    """Return ``value`` as a float, or raise ``ValueError`` naming ``name``.

    Parameters
    ----------
    name : str
        Name of the quantity, used in the error message.
    value : float
        Value to check; must be a finite real number > 0 (not a bool).
    """
    if isinstance(value, (bool, str, bytes)):
        raise ValueError(f"{name} must be a number, got {value!r}")
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(number):
        raise ValueError(f"{name} must be finite, got {number!r}")
    if number <= 0.0:
        raise ValueError(f"{name} must be positive, got {number!r}")
    return number


def check_in_range(name: str, value: Any, low: float, high: float, unit: str = "", why: str = "") -> float:
    """:func:`check_positive_finite`, and ``low <= value <= high``.

    Parameters
    ----------
    name : str
        Name of the quantity, for the message.
    value : float
        The value.
    low, high : float
        Accepted range (inclusive), in the unit of ``value``.
    unit : str
        Unit shown in the message (e.g. ``"N/m"``).
    why : str
        Why values outside the range are refused, for the message.
    """
    number = check_positive_finite(name, value)
    if not low <= number <= high:
        unit_text = f" {unit}" if unit else ""
        reason = f" ({why})" if why else ""
        raise ValueError(f"{name} = {number:g}{unit_text} is outside {low:g} to {high:g}{unit_text}{reason}")
    return number


@overload
def check_seed(seed: Any, allow_none: Literal[False] = False) -> int: ...
@overload
def check_seed(seed: Any, allow_none: bool) -> int | None: ...


def check_seed(seed: Any, allow_none: bool = False) -> int | None:
    """A random seed: a non-negative integer (or None where ``allow_none``)."""
    if seed is None and allow_none:
        return None
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral) or seed < 0:
        extra = " or None" if allow_none else ""
        raise ValueError(f"seed must be a non-negative integer{extra}, got {seed!r}")
    return int(seed)


def check_positive_int(name: str, value: Any) -> int:
    """A positive integer (not a bool)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < 1:
        raise ValueError(f"{name} must be a positive integer, got {value!r}")
    return int(value)


def check_jobs(n_jobs: Any) -> int:
    """A number of parallel workers: a positive integer, -1 (all CPUs), or None (all CPUs)."""
    if n_jobs is None:
        return os.cpu_count() or 1
    if isinstance(n_jobs, bool) or not isinstance(n_jobs, numbers.Integral) or n_jobs == 0 or n_jobs < -1:
        raise ValueError(f"n_jobs must be a positive integer or -1 (all CPUs), got {n_jobs!r}")
    return int(n_jobs)

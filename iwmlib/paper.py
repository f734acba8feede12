"""The paper's reported numbers, quoted for comparison (not results of this project).

Every entry of :data:`PAPER_RESULTS` is a value printed in the paper's text
(its tables and figures did not survive extraction), with where it is
stated. ``change_percent`` is the change from the default design as the
project reports it (negative = better); the paper prints improvements as
positive percentages. Values are SI: J1 [m/s^2], J3 [N], Jm [m].

The paper's Table 1 could not be recovered; the project uses a
reconstructed parameter set (:mod:`iwmlib.parameters`), so agreement to the
paper's precision is not guaranteed beyond the benchmark (Eq. 7). The
paper's numbering of layouts III-3 ... III-7 (its lost Figure 2) is unknown:
compare layouts by topology, not by name.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

__all__ = ["PAPER_RESULTS", "PAPER_DEFAULT", "round_significant", "matches_benchmark", "benchmark_windows"]

#: Benchmark indices of the default design, Eq. 7 (printed to 4 significant figures).
PAPER_DEFAULT: dict[str, float] = {"J1": 1.473, "J3": 928.5, "Jm": 2.265e-6}

#: name -> {"index", "change_percent", "value", "source", "note"}; None where the paper gives no number.
PAPER_RESULTS: dict[str, dict] = {
    "bushes.damper_both": {
        "index": "Jm",
        "change_percent": -82.5,
        "value": None,
        "source": "Sec. 3.1, Table 2",
        "note": "both bush dampers optimised, J1 and J3 constrained",
    },
    "bushes.damper_single": {
        "index": "Jm",
        "change_percent": 0.0,
        "value": None,
        "source": "Sec. 3.1, Table 2 (columns 3 and 4)",
        "note": "one bush damper optimised, the other default: no improvement",
    },
    "bushes.inerter_best": {
        "index": "Jm",
        "change_percent": -98.1,
        "value": 0.04273e-6,
        "source": "Sec. 3.1, Table 3; Sec. 5.2; Sec. 6",
        "note": "best pair of inerter-integrated bushes",
    },
    "bushes.inerter_single": {
        "index": "Jm",
        "change_percent": None,
        "value": None,
        "source": "Sec. 3.1",
        "note": "one inerter bush alone does not exceed the -82.5 % of both damper bushes; "
        "the single-G optimum drives its stiffness to 1e7 N/m",
    },
    "jm_all.best": {
        "index": "Jm",
        "change_percent": -98.6,
        "value": None,
        "source": "Sec. 3.2, Table 4; Sec. 6",
        "note": "strut and both bushes optimised for Jm",
    },
    "strut.J1": {
        "index": "J1",
        "change_percent": None,
        "value": None,
        "source": "Sec. 4.1, Table 5",
        "note": "small gain; best layout 'III-4' in the paper's numbering; damper strut: no gain",
    },
    "strut.J3": {
        "index": "J3",
        "change_percent": None,
        "value": None,
        "source": "Sec. 4.1, Table 5",
        "note": "small gain; best layout 'III-3' in the paper's numbering; damper strut: no gain",
    },
    "strut.damper": {
        "index": None,
        "change_percent": 0.0,
        "value": None,
        "source": "Sec. 4.1",
        "note": "damper strut (I-1) optimised for J1 or J3: no improvement; Jm constraint active",
    },
    "relaxation.J1": {
        "index": "J1",
        "change_percent": -18.0,
        "value": None,
        "source": "Sec. 4.2, Figure 5a",
        "note": "up to about -18 %; the peak is reached at 35 % relaxation; removing the constraint adds nothing",
        "peak_relaxation": 0.35,
    },
    "relaxation.J3": {
        "index": "J3",
        "change_percent": -7.0,
        "value": None,
        "source": "Sec. 4.2, Figure 5b",
        "note": "up to about -7 %",
    },
    "all.J1": {
        "index": "J1",
        "change_percent": -20.2,
        "value": 1.175,
        "source": "Sec. 4.3, Table 6; Sec. 5.1",
        "note": "strut and both bushes optimised for J1",
    },
    "all.J3": {
        "index": "J3",
        "change_percent": -9.18,
        "value": 843.2,
        "source": "Sec. 4.3, Table 6; Sec. 5.1",
        "note": "strut and both bushes optimised for J3",
    },
    "sensitivity.strut-J1": {
        "index": "J1",
        "change_percent": -14.7,
        "value": 1.256,
        "worst_change_percent": 6.66,
        "source": "Sec. 5.1, Figure 6a",
        "note": "worst case of strut damping and inertance +-20 %",
    },
    "sensitivity.strut-J3": {
        "index": "J3",
        "change_percent": -7.78,
        "value": 856.3,
        "worst_change_percent": 1.54,
        "source": "Sec. 5.1, Figure 6b",
        "note": "worst case of strut damping and inertance +-20 %",
    },
    "sensitivity.G-Jm": {
        "index": "Jm",
        "change_percent": -52.8,
        "value": 1.068e-6,
        "worst_change_percent": 185.0,
        "source": "Sec. 5.2, Figure 7a",
        "note": "worst case of G damping and inertance +-20 %; the paper's 185 % does not follow from its "
        "own 1.068 um vs 0.04273 um",
    },
    "sensitivity.Y-Jm": {
        "index": "Jm",
        "change_percent": -53.6,
        "value": 1.051e-6,
        "worst_change_percent": 184.0,
        "source": "Sec. 5.2, Figure 7b",
        "note": "worst case of Y damping and inertance +-20 %",
    },
}


def round_significant(value: float, digits: int) -> float:
    """``value`` rounded to ``digits`` significant digits (0 stays 0).

    Raises
    ------
    ValueError
        If ``digits`` is not a positive integer or ``value`` is not finite.
    """
    if isinstance(digits, bool) or not isinstance(digits, int) or digits < 1:
        raise ValueError(f"digits must be a positive integer, got {digits!r}")
    if not math.isfinite(value):
        raise ValueError(f"cannot round {value!r} to significant digits")
    if value == 0:
        return 0.0
    return round(value, digits - 1 - math.floor(math.log10(abs(value))))


def matches_benchmark(indices: Mapping[str, float], digits: int = 2) -> bool:
    """Whether J1, J3 and Jm [SI] of a default design round to the paper's Eq. 7 at ``digits`` significant digits.

    At two digits the paper's 1.473 m/s^2, 928.5 N and 2.265 um read 1.5,
    930 and 2.3: a vehicle that passes is one whose default design the
    paper's printed benchmark does not rule out at that precision.
    """
    return all(
        math.isclose(round_significant(indices[name], digits), round_significant(value, digits), rel_tol=1e-9)
        for name, value in PAPER_DEFAULT.items()
    )


def benchmark_windows(digits: int = 2) -> dict[str, tuple[float, float]]:
    """The interval of each Eq. 7 index [SI] whose values round to the paper's at ``digits`` significant digits.

    A value rounds to the printed one, rounded, when it lies within half a unit of its last kept digit:
    at two digits J1 = 1.473 m/s^2 reads 1.5, for 1.45 <= J1 < 1.55. Below a rounded power of ten the
    unit is that of the decade below (1.0 at two digits: from 0.995 to 1.05). Which side an exact half
    rounds to is left open.

    Parameters
    ----------
    digits : int
        Significant digits kept (positive).

    Returns
    -------
    dict of str to (float, float)
        ``"J1"`` [m/s^2], ``"J3"`` [N], ``"Jm"`` [m] -> (lower, upper) end of its interval.

    Examples
    --------
    >>> benchmark_windows()["J3"]
    (925.0, 935.0)
    >>> low, high = benchmark_windows()["J1"]
    >>> inside = {"J1": 0.999 * high, "J3": 928.5, "Jm": 2.265e-6}
    >>> matches_benchmark(inside), matches_benchmark({**inside, "J1": 1.001 * high})
    (True, False)
    """
    windows = {}
    for name, printed in PAPER_DEFAULT.items():
        rounded = round_significant(printed, digits)
        exponent = math.floor(math.log10(rounded))
        half = 0.5 * 10 ** (exponent - digits + 1)
        below = half / 10 if math.isclose(rounded, 10.0**exponent, rel_tol=1e-12) else half
        windows[name] = (rounded - below, rounded + half)
    return windows

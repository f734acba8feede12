"""Coordinates of the search space: biquadratic admittances, designs from records, start points.

A biquadratic location is searched in the quantities
:data:`~iwmlib.optimise.problem.BIQUADRATIC_VARIABLES` (positive real by
construction, :func:`biquadratic_values`); :func:`biquadratic_at_bounds`
and :func:`biquadratic_start_point` convert to and from them. A result
record gives its design (:func:`design_from_record`) and a start point of a
problem (:func:`start_point_from_record`).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence

import numpy as np

from .._validation import check_positive_finite
from ..model import Design
from ..networks import BIQUADRATIC, Absorber, absorber, biquadratic_absorber, layout_biquadratic
from ..quantities import SLOTS
from .problem import BIQUADRATIC_BOUNDS, BIQUADRATIC_VARIABLES, Problem

__all__ = [
    "design_from_record",
    "start_point_from_record",
    "biquadratic_values",
    "biquadratic_start_point",
    "biquadratic_at_bounds",
]


def design_from_record(record: Mapping) -> Design:
    """The :class:`~iwmlib.Design` of a result record (its three locations)."""
    absorbers = {}
    for slot in SLOTS:
        entry = dict(record[slot])
        name = entry.pop("layout")
        if name == BIQUADRATIC:
            if set(entry) != {"num", "den"}:
                raise ValueError(f"a biquadratic {slot} record needs exactly 'num' and 'den', got {sorted(entry)}")
            absorbers[slot] = biquadratic_absorber([float(v) for v in entry["num"]], [float(v) for v in entry["den"]])
        else:
            absorbers[slot] = absorber(name, **{sym: float(v) for sym, v in entry.items()})
    return Design(**absorbers)


def biquadratic_values(variables: Mapping[str, object]) -> dict[str, np.ndarray]:
    """Coefficients a2 ... d0 of the searched quantities a2, a0, d2, d0, e (d1 = 1).

    a1 = (sqrt(a2 d0) - sqrt(a0 d2))^2 + e, so every point of the search
    space (all quantities >= 0) is a positive-real biquadratic.

    Parameters
    ----------
    variables : mapping
        ``a2`` [kg], ``a0`` [N/m], ``d2`` [s], ``d0`` [1/s], ``e`` [N s/m];
        scalars or arrays.
    """
    a2, a0, d2, d0, e = (np.asarray(variables[sym], dtype=float) for sym in BIQUADRATIC_VARIABLES)
    a1 = (np.sqrt(a2 * d0) - np.sqrt(a0 * d2)) ** 2 + e
    return {"a2": a2, "a1": a1, "a0": a0, "d2": d2, "d1": np.ones_like(a1), "d0": d0}


def biquadratic_at_bounds(
    num: Sequence[float], den: Sequence[float], zero: Sequence[str] | None = None, factor: float = 100.0
) -> tuple[list[float], list[float], list[str]]:
    """A searched biquadratic with quantities near their lower bound set to exactly 0.

    The search approaches a zero coefficient (or a zero excess e, the
    boundary of the positive-real set) only down to its lower bound in
    :data:`BIQUADRATIC_BOUNDS`; this sets quantities below ``factor`` times
    that bound to 0 and recomputes the coefficients (a positive-real
    biquadratic still).

    Parameters
    ----------
    num, den : sequence of 3 floats
        [a2, a1, a0] and [d2, d1, d0] with d1 > 0 (scaled to d1 = 1).
    zero : sequence of str, optional
        Set only these of :data:`BIQUADRATIC_VARIABLES` to 0 (if below
        ``factor`` times their bound); all of them by default.
    factor : float
        How close to its lower bound a quantity must be.

    Returns
    -------
    num, den : list of float
        The coefficients with those quantities at 0.
    zeroed : list of str
        Which of :data:`BIQUADRATIC_VARIABLES` were set to 0.
    """
    if not den[1] > 0.0:  # not of the searched form (d1 = 0: III-5)
        return [float(v) for v in num], [float(v) for v in den], []
    a2, a1, a0 = np.asarray(num, dtype=float) / den[1]
    d2, _, d0 = np.asarray(den, dtype=float) / den[1]
    e = a1 - (math.sqrt(a2 * d0) - math.sqrt(a0 * d2)) ** 2
    searched = {"a2": a2, "a0": a0, "d2": d2, "d0": d0, "e": max(e, 0.0)}
    allowed = BIQUADRATIC_VARIABLES if zero is None else zero
    zeroed = [sym for sym, v in searched.items() if sym in allowed and v <= factor * BIQUADRATIC_BOUNDS[sym][0]]
    coefficients = biquadratic_values({sym: 0.0 if sym in zeroed else v for sym, v in searched.items()})
    values = [float(coefficients[sym]) for sym in ("a2", "a1", "a0", "d2", "d1", "d0")]
    return values[:3], values[3:], zeroed


def biquadratic_start_point(ab: Absorber, slot: str) -> dict[str, float]:
    """Start point ``{"slot.a2": ..., ..., "slot.e": ...}`` of a biquadratic search from any absorber.

    The absorber (a layout or a biquadratic) is converted exactly to its
    coefficients with d1 = 1 (:func:`~iwmlib.networks.layout_biquadratic`);
    a quantity that is 0 (or outside the bounds) is clipped into
    :data:`BIQUADRATIC_BOUNDS` (at the lower bound the search takes it as
    exactly 0, so a layout converts to itself). An admittance with d1 = 0 (III-5: a
    lossless k-b branch, which d1 = 1 reaches only as a limit) gives no
    start point (an empty dict).

    Parameters
    ----------
    ab : Absorber
        The absorber converted: a named layout or a biquadratic, scalar
        element values.
    slot : str
        Location of the biquadratic search (``"strut"``, ``"stator_bush"``
        or ``"rotor_bush"``), the prefix of the keys.

    Returns
    -------
    dict of str to float
        ``a2`` [kg], ``a0`` [N/m], ``d2`` [s], ``d0`` [1/s] and ``e``
        [N s/m] of :data:`BIQUADRATIC_VARIABLES`, keyed ``"slot.symbol"``;
        empty for d1 = 0.

    Examples
    --------
    A damper c has a1 = e = c and every other quantity 0 (clipped to its lower bound):

    >>> from iwmlib.networks import absorber
    >>> biquadratic_start_point(absorber("I-1", c=5000.0), "strut")
    {'strut.a2': 1e-06, 'strut.a0': 0.0001, 'strut.d2': 1e-10, 'strut.d0': 1e-07, 'strut.e': 5000.0}
    """
    num, den = layout_biquadratic(ab)
    if not den[1] > 0.0:
        return {}
    a2, a1, a0 = num / den[1]
    d2, _, d0 = den / den[1]
    e = a1 - (math.sqrt(a2 * d0) - math.sqrt(a0 * d2)) ** 2
    values = {"a2": a2, "a0": a0, "d2": d2, "d0": d0, "e": e}
    return {f"{slot}.{sym}": float(np.clip(v, *BIQUADRATIC_BOUNDS[sym])) for sym, v in values.items()}


def start_point_from_record(record: Mapping, problem: Problem) -> dict[str, float]:
    """Element values of ``record`` usable as a start point of ``problem``.

    Takes the values of every variable location whose layout in the record
    is the problem's layout (a partial start point; :func:`~iwmlib.optimise.optimise` fills
    in the rest).

    Parameters
    ----------
    record : mapping
        A result record (``OptimisationResult.record``, or a record of a
        study of :mod:`iwmlib.studies.catalogue`): one entry per location,
        ``{"layout": ..., symbol: value}`` in SI units (k [N/m], c
        [N s/m], b [kg]).
    problem : Problem
        The problem to be started. A biquadratic location of it takes any
        absorber of the record, converted (:func:`biquadratic_start_point`).

    Returns
    -------
    dict of str to float
        ``{"slot.symbol": value}``, possibly partial or empty, for the
        ``start_points`` of :func:`~iwmlib.optimise.optimise`.

    Examples
    --------
    >>> problem = Problem("J1", {"strut": "III-2"})
    >>> record = {"strut": {"layout": "III-2", "c": 3000.0, "k": 2e4, "b": 150.0}}
    >>> start_point_from_record(record, problem)
    {'strut.c': 3000.0, 'strut.k': 20000.0, 'strut.b': 150.0}
    """
    seed: dict[str, float] = {}
    for slot, name in problem.layouts.items():  # any absorber converts to a biquadratic start point
        entry = record.get(slot)
        if name == BIQUADRATIC and entry:
            seed.update(biquadratic_start_point(design_from_record({**Design().as_record(), slot: entry})[slot], slot))
    for name in problem.variables:
        if problem.layouts[name.split(".")[0]] == BIQUADRATIC:
            continue
        slot, sym = name.split(".")
        entry = record.get(slot) or {}
        if entry.get("layout") == problem.layouts[slot] and sym in entry:
            seed[name] = float(entry[sym])
    return seed


def _check_start_points(problem: Problem, points: Iterable[Mapping[str, float]] | None) -> list[dict[str, float]]:
    checked = []
    for point in points or ():
        if not isinstance(point, Mapping):
            raise ValueError(f"a start point must be a mapping of 'slot.symbol' to value, got {point!r}")
        out = {}
        for name, value in point.items():
            if name not in problem.variables:
                raise ValueError(
                    f"start point names {name!r}, which is not a variable; variables: {', '.join(problem.variables)}"
                )
            out[name] = check_positive_finite(name, value)
        if out:
            checked.append(out)
    return checked

"""Absorbers, a network with element values: :class:`Absorber` and its JSON record, the checks of the values,
:func:`absorber` (a named layout), :func:`biquadratic_absorber`, and a layout's biquadratic coefficients.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import NotRequired, TypedDict, cast

import numpy as np

from ..quantities import ELEMENT_RANGE, ELEMENT_UNITS
from .biquadratic import _validated_biquadratic
from .elements import BIQUADRATIC, BIQUADRATIC_SYMBOLS, Biquadratic, Network, _check_tree, admittance, symbols
from .layouts import LAYOUT_DESCRIPTIONS, LAYOUTS, layout_tree, removable_symbols
from .polynomial_form import rational

__all__ = [
    "AbsorberRecord",
    "Absorber",
    "absorber",
    "biquadratic_absorber",
    "layout_biquadratic",
]


class AbsorberRecord(TypedDict):
    """JSON form of an absorber (:meth:`Absorber.as_record`): its ``layout`` and its values.

    A layout's record holds its element values; a biquadratic admittance's
    (``layout`` ``"biquadratic"``) its coefficients ``num`` = [a2, a1, a0]
    and ``den`` = [d2, d1, d0].
    """

    layout: str
    k: NotRequired[float]  # stiffness [N/m]
    c: NotRequired[float]  # damping [N s/m]
    b: NotRequired[float]  # inertance [kg]
    kp: NotRequired[float]  # parasitic stiffness in series with the inerter [N/m]
    cp: NotRequired[float]  # parasitic damping in parallel with the inerter [N s/m]
    num: NotRequired[list[float]]  # a2 [kg], a1 [N s/m], a0 [N/m]
    den: NotRequired[list[float]]  # d2 [s^2], d1 [s], d0 [1]


@dataclass(frozen=True)
class Absorber:
    """A network with element values: one absorber of a design.

    Parameters
    ----------
    name : str
        Layout name (e.g. ``"III-2"``) or ``"custom"``.
    tree : Network
        Topology.
    values : dict of str to float or ndarray
        Element values by symbol: springs [N/m], dampers [N s/m],
        inerters [kg]. Each is positive and finite; a spring in parallel
        with the rest of the network may be 0 (removed). Arrays describe a
        batch of designs sharing the topology.
    """

    name: str
    tree: Network
    values: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        _check_tree(self.tree)
        if self.name == BIQUADRATIC and not isinstance(self.tree, Biquadratic):
            raise ValueError(f"layout {BIQUADRATIC!r} needs a Biquadratic tree, got {self.tree!r}")
        if isinstance(self.tree, Biquadratic):
            object.__setattr__(self, "values", _validated_biquadratic(self.values))
            return
        if self.name in LAYOUTS and self.tree != LAYOUTS[self.name]:
            raise ValueError(
                f"the tree given does not have the topology of layout {self.name} ({LAYOUT_DESCRIPTIONS[self.name]})"
            )
        object.__setattr__(self, "values", _validated_values(self.name, self.tree, self.values))

    def admittance(self, s: object) -> np.ndarray:
        """Y(s) [N s/m] at Laplace variable(s) ``s`` [rad/s]."""
        return admittance(self.tree, self.values, s)

    def rational(self) -> tuple[np.ndarray, np.ndarray]:
        """(p, q), ascending coefficients of Y(s) = p(s)/q(s); see :func:`~iwmlib.networks.polynomial_form.rational`."""
        return rational(self.tree, self.values)

    @property
    def is_batch(self) -> bool:
        """True if any value is an array with more than zero dimensions."""
        return any(np.ndim(v) > 0 for v in self.values.values())

    def spec(self) -> str:
        """Compact text form ``LAYOUT:k=...,c=...`` (scalar values only).

        A biquadratic admittance is ``biquadratic:num=a2/a1/a0,den=d2/d1/d0``,
        its coefficients written exactly (shortest round-trip form): one on
        the edge of the positive-real set must stay on it when read back.
        """
        if isinstance(self.tree, Biquadratic):
            v = [repr(float(self.values[sym])).removesuffix(".0") for sym in BIQUADRATIC_SYMBOLS]
            return f"{BIQUADRATIC}:num={'/'.join(v[:3])},den={'/'.join(v[3:])}"
        body = ",".join(f"{sym}={float(v):.6g}" for sym, v in self.values.items())
        return f"{self.name}:{body}"

    def as_record(self) -> AbsorberRecord:
        """JSON-ready ``{"layout": name, symbol: value, ...}`` (scalar values; :class:`AbsorberRecord`).

        A biquadratic admittance is ``{"layout": "biquadratic", "num": [a2,
        a1, a0], "den": [d2, d1, d0]}``.
        """
        if isinstance(self.tree, Biquadratic):
            coefficients = [float(self.values[sym]) for sym in BIQUADRATIC_SYMBOLS]
            return {"layout": BIQUADRATIC, "num": coefficients[:3], "den": coefficients[3:]}
        return cast(AbsorberRecord, {"layout": self.name, **{sym: float(v) for sym, v in self.values.items()}})


def _validated_values(name: str, tree: Network, values: Mapping[str, object]) -> dict:
    needed = symbols(tree)
    unknown = sorted(set(values) - set(needed))
    if unknown:
        raise ValueError(f"layout {name} has no element {unknown[0]!r} (its elements: {', '.join(needed)})")
    missing = [sym for sym in needed if sym not in values]
    if missing:
        raise ValueError(f"layout {name} needs a value for {missing[0]!r}")
    removable = removable_symbols(tree)
    checked = {}
    for sym in needed:
        if isinstance(values[sym], (str, bytes, bool, np.bool_)):
            raise ValueError(f"{name} element {sym} must be a number, got {values[sym]!r}")
        try:
            arr = np.asarray(values[sym], dtype=float)
        except (TypeError, ValueError):
            raise ValueError(f"{name} element {sym} must be a number, got {values[sym]!r}") from None
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"{name} element {sym} must be finite, got {values[sym]!r}")
        low_ok = arr >= 0.0 if sym in removable else arr > 0.0
        if not np.all(low_ok):
            what = "non-negative" if sym in removable else "positive"
            raise ValueError(f"{name} element {sym} must be {what}, got {values[sym]!r}")
        low, high = ELEMENT_RANGE
        outside = (arr != 0.0) & ((arr < low) | (arr > high))
        if np.any(outside):
            bad = float(np.atleast_1d(arr)[np.atleast_1d(outside)][0])
            raise ValueError(
                f"{name} element {sym} = {bad:g} is outside {low:g} to {high:g} [{ELEMENT_UNITS[sym]}], "
                "the range in which the evaluation is tested"
            )
        checked[sym] = float(arr) if arr.ndim == 0 else arr
    return checked


def biquadratic_absorber(num: Sequence[float] | np.ndarray, den: Sequence[float] | np.ndarray) -> Absorber:
    """A biquadratic admittance Y(s) = (a2 s^2 + a1 s + a0)/(d2 s^2 + d1 s + d0) as an absorber.

    Parameters
    ----------
    num : sequence of 3 floats
        [a2, a1, a0], descending powers of s (SI units; with d1 = 1: a2
        [kg], a1 [N s/m], a0 [N/m]).
    den : sequence of 3 floats
        [d2, d1, d0] (with d1 = 1: d2 [s], d0 [1/s]).

    Raises
    ------
    ValueError
        If a coefficient is negative or not finite, a polynomial is all zero,
        or Y is not positive real.

    Examples
    --------
    >>> biquadratic_absorber([0, 5000, 0], [0, 1, 0]).spec()
    'biquadratic:num=0/5000/0,den=0/1/0'
    """
    for what, coefficients in (("num", num), ("den", den)):
        if isinstance(coefficients, (str, bytes)) or np.shape(coefficients) != (3,):
            raise ValueError(f"{what} must be three coefficients [x2, x1, x0], got {coefficients!r}")
    return Absorber(BIQUADRATIC, Biquadratic(), dict(zip(BIQUADRATIC_SYMBOLS, (*num, *den))))


def layout_biquadratic(ab: Absorber) -> tuple[np.ndarray, np.ndarray]:
    """The biquadratic coefficients of an absorber (exact up to rounding).

    Every named layout has an admittance of degree <= 2; its coefficients
    come from :func:`~iwmlib.networks.polynomial_form.rational` (the series/parallel algebra, s factors
    cancelled), padded to degree 2 (a constant denominator, as of a damper
    c = c s / s, multiplied by s) and scaled so that d1 = 1 (or d2 = 1 if
    d1 = 0, as for III-5, whose denominator is b s^2 + k).

    Parameters
    ----------
    ab : Absorber
        An absorber whose admittance has degree <= 2 (every named layout
        and :class:`Biquadratic`), scalar or batch values.

    Returns
    -------
    num, den : ndarray, shape (..., 3)
        [a2, a1, a0] and [d2, d1, d0], descending powers of s.

    Raises
    ------
    ValueError
        If the admittance is of degree higher than 2.

    Examples
    --------
    >>> num, den = layout_biquadratic(absorber("III-2", k=2e4, c=3000, b=150))   # c - (k || b)
    >>> num.tolist(), [round(float(v), 6) for v in den]
    ([150.0, 0.0, 20000.0], [0.05, 1.0, 6.666667])
    """
    p, q = ab.rational()
    if p.shape[-1] > 3 or q.shape[-1] > 3:
        raise ValueError(f"the admittance of {ab.name} is not biquadratic (degree {max(p.shape[-1], q.shape[-1]) - 1})")
    num = np.zeros(p.shape[:-1] + (3,))
    den = np.zeros(q.shape[:-1] + (3,))
    num[..., : p.shape[-1]] = p
    den[..., : q.shape[-1]] = q
    if q.shape[-1] == 1 and p.shape[-1] <= 2:  # c / 1 = c s / s, c + b s = (b s^2 + c s) / s: the d1 = 1 scale
        num, den = np.roll(num, 1, axis=-1), np.roll(den, 1, axis=-1)
    scale = np.where(den[..., 1] > 0.0, den[..., 1], np.where(den[..., 2] > 0.0, den[..., 2], den[..., 0]))
    return num[..., ::-1] / scale[..., None], den[..., ::-1] / scale[..., None]


def absorber(layout_name: str, **values: object) -> Absorber:
    """A named layout with element values.

    Parameters
    ----------
    layout_name : str
        One of :data:`LAYOUTS` (``"I-1"``, ``"III-1"`` ... ``"III-8"``).
    **values : float or array
        ``k`` [N/m], ``c`` [N s/m], ``b`` [kg], as the layout needs.

    Examples
    --------
    >>> absorber("III-2", k=2e4, c=3000, b=150).spec()
    'III-2:c=3000,k=20000,b=150'
    """
    return Absorber(layout_name, layout_tree(layout_name), values)

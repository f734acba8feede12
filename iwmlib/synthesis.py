"""Networks of springs, dampers and inerters that realise a positive-real admittance.

:func:`realise` builds, for a positive-real admittance Y(s) = n(s)/d(s) of
degree <= 2 (e.g. a :class:`~iwmlib.networks.Biquadratic` absorber), a
series-parallel tree of :class:`~iwmlib.networks.Spring`,
:class:`~iwmlib.networks.Damper` and :class:`~iwmlib.networks.Inerter`
elements (each with its own symbol) and their values, by the classical
steps of network synthesis (e.g. Guillemin, *Synthesis of Passive
Networks*, 1957; Smith 2002 for the mechanical analogy), applied to the
admittance F = Y or, alternately, to the impedance F = 1/Y:

1. *Foster preamble*: a pole of F at s = infinity, at s = 0 or on the
   imaginary axis is removed as one element or one two-element branch (an
   inerter, a spring or a spring-inerter branch of Y; their duals of 1/Y).
2. *Minimum real part*: the least real part of F(j w) over all w is
   removed as a damper (in parallel for Y, in series for 1/Y); what is left
   has a zero of its real part, at w = 0 or infinity (step 1 applies to its
   reciprocal) or at some w1 > 0.
3. *Bott-Duffin* (Bott and Duffin, J. Appl. Phys. 20, 1949): a minimum
   function of degree 2 with F(j w1) = j X, X != 0, is split by Richards'
   theorem into two degree-2 functions, each with a pole or zero at j w1
   that step 1 removes: six reactive elements and two dampers, eight in
   all. With the damper of step 2 a general biquadratic needs at most nine.

Both orders (admittance first, impedance first) are tried; the realisation
with fewer elements is kept. :func:`realise` then checks that the tree's
admittance equals Y on a frequency grid.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from typing import Any, cast

import numpy as np
from numpy.polynomial import Polynomial as P

from .networks import LAYOUTS, Damper, Inerter, Network, Parallel, Series, Spring, absorber, admittance, symbols

__all__ = ["Realisation", "realise", "REALISATION_RTOL", "CHECK_OMEGA", "nearest_layout", "BAND_OMEGA"]

#: Largest relative error of a realisation's admittance against Y on :data:`CHECK_OMEGA`.
REALISATION_RTOL = 1e-9
#: Frequencies of the check of a realisation [rad/s] (0.001 to 1e5 rad/s).
CHECK_OMEGA = np.logspace(-3, 5, 401)
_ZERO = 1e-13  # a coefficient below this times the largest one of its polynomial is 0
_CANCEL = 1e-11  # a difference below this times the sum of magnitudes of its terms is 0


@dataclass(frozen=True)
class Realisation:
    """A network of springs, dampers and inerters with values.

    Attributes
    ----------
    tree : Network
        Series-parallel tree; every element has its own symbol (``k1``,
        ``c1``, ``b1``, ...).
    values : dict of str to float
        Element values: springs [N/m], dampers [N s/m], inerters [kg].
    method : str
        ``"series-parallel"`` (steps 1-2 alone) or ``"Bott-Duffin"``.
    max_rel_error : float
        Largest relative difference of the tree's admittance from Y over
        :data:`CHECK_OMEGA`.
    """

    tree: Network
    values: dict = field(default_factory=dict)
    method: str = "series-parallel"
    max_rel_error: float = 0.0

    @property
    def element_count(self) -> int:
        """Number of springs, dampers and inerters."""
        return len(self.values)

    @property
    def counts(self) -> dict[str, int]:
        """Elements by kind: ``{"spring": .., "damper": .., "inerter": ..}``."""
        kinds = {"k": "spring", "c": "damper", "b": "inerter"}
        out = dict.fromkeys(kinds.values(), 0)
        for sym in self.values:
            out[kinds[sym[0]]] += 1
        return out

    def description(self) -> str:
        """The topology, e.g. ``"k1 – (c1 ‖ b1)"`` (‖ parallel, – series)."""
        return _describe(self.tree, top=True)

    def admittance(self, s: object) -> np.ndarray:
        """Y(s) [N s/m] of the realised network at ``s`` [rad/s]."""
        return admittance(self.tree, self.values, s)

    def as_record(self) -> dict:
        """JSON-ready ``{"network", "method", "elements", "counts", "values", "max_rel_error"}``."""
        return {
            "network": self.description(),
            "method": self.method,
            "elements": self.element_count,
            "counts": self.counts,
            "values": {sym: float(v) for sym, v in self.values.items()},
            "max_rel_error": float(self.max_rel_error),
        }


def _describe(tree: Network, top: bool = False) -> str:
    if isinstance(tree, (Spring, Damper, Inerter)):
        return tree.symbol
    joiner = " ‖ " if isinstance(tree, Parallel) else " – "
    connection = cast("Series | Parallel", tree)  # a synthesised tree has no Biquadratic
    text = joiner.join(_describe(child) for child in connection.children)
    return text if top else f"({text})"


# --------------------------------------------------------------------------
# polynomial helpers (numpy Polynomial, ascending coefficients)


def _clean(p: P) -> P:
    """``p`` with negligible coefficients set to 0 and the top zeros trimmed."""
    c = np.array(p.coef, dtype=float)
    big = np.max(np.abs(c)) if c.size else 0.0
    c[np.abs(c) <= _ZERO * big] = 0.0
    c = np.trim_zeros(c, "b")
    return P(c if c.size else [0.0])


def _degree(p: P) -> int:
    return len(_clean(p).coef) - 1


def _lead(p: P) -> float:
    return float(_clean(p).coef[-1])


def _is_zero(p: P) -> bool:
    return not np.any(_clean(p).coef)


def _reduce(n: P, d: P) -> tuple[P, P]:
    """Cancel common factors of s and normalise d to a leading coefficient of 1."""
    n, d = _clean(n), _clean(d)
    while len(n.coef) > 1 and len(d.coef) > 1 and n.coef[0] == 0.0 and d.coef[0] == 0.0:
        n, d = P(n.coef[1:]), P(d.coef[1:])
    scale = d.coef[-1]
    return P(n.coef / scale), P(d.coef / scale)


def _value(n: P, d: P, s: complex) -> complex:
    return complex(n(s) / d(s))


def _minus(a: P, b: P) -> P:
    """a - b, a coefficient set to 0 where it cancels to rounding (relative to |a| + |b| there)."""
    size = max(len(a.coef), len(b.coef))
    ca, cb = np.zeros(size), np.zeros(size)
    ca[: len(a.coef)], cb[: len(b.coef)] = a.coef, b.coef
    out = ca - cb
    out[np.abs(out) <= _CANCEL * (np.abs(ca) + np.abs(cb))] = 0.0
    return _clean(P(out))


def _quotient(a: P, b: P) -> P:
    """a / b for an exact divisor b (remainder dropped)."""
    q, _ = divmod(a, b)
    return _clean(q)


# --------------------------------------------------------------------------
# the building blocks, in the language of F (an admittance "Y" or an impedance "Z")


class _Names:
    """Distinct element symbols k1, k2, ..., c1, ..., b1, ... and their values."""

    def __init__(self) -> None:
        self.values: dict[str, float] = {}
        self.bott_duffin = False
        self._by_kind = {"k": itertools.count(1), "c": itertools.count(1), "b": itertools.count(1)}

    def element(self, kind: str, value: float) -> Network:
        if not (np.isfinite(value) and value > 0.0):
            raise ArithmeticError(f"synthesis produced a non-positive element ({kind} = {value!r})")
        sym = f"{kind}{next(self._by_kind[kind])}"
        self.values[sym] = float(value)
        classes: dict[str, type[Spring | Damper | Inerter]] = {"k": Spring, "c": Damper, "b": Inerter}
        return classes[kind](sym)


def _flip(kind: str) -> str:
    return "Z" if kind == "Y" else "Y"


def _join(kind: str, parts: list[Network | None]) -> Network:
    """Parts whose F add (parallel for Y, series for Z); a part None (F = 0) is left out."""
    kept = [p for p in parts if p is not None]
    if len(kept) == 1:
        return kept[0]
    return Parallel(*kept) if kind == "Y" else Series(*kept)


def _constant(kind: str, r: float, names: _Names) -> Network:
    """F = r: a damper c = r (Y) or c = 1/r (Z)."""
    return names.element("c", r if kind == "Y" else 1.0 / r)


def _proportional(kind: str, a: float, names: _Names) -> Network:
    """F = a s: an inerter b = a (Y) or a spring k = 1/a (Z)."""
    return names.element("b", a) if kind == "Y" else names.element("k", 1.0 / a)


def _inverse(kind: str, a: float, names: _Names) -> Network:
    """F = a / s: a spring k = a (Y) or an inerter b = 1/a (Z)."""
    return names.element("k", a) if kind == "Y" else names.element("b", 1.0 / a)


def _resonant(kind: str, a: float, w2: float, names: _Names) -> Network:
    """F = a s / (s^2 + w2): a spring-inerter branch in series (Y) or in parallel (Z)."""
    if kind == "Y":  # k - b: Y = k s / (s^2 + k/b)
        return Series(names.element("k", a), names.element("b", a / w2))
    return Parallel(names.element("k", w2 / a), names.element("b", 1.0 / a))  # k || b: Z = (1/b) s / (s^2 + k/b)


# --------------------------------------------------------------------------
# the steps


def _foster(n: P, d: P, kind: str, names: _Names):
    """Remove one pole of F = n/d at infinity, 0 or on the imaginary axis; (element, n', d') or None."""
    if _degree(n) == _degree(d) + 1:  # pole at infinity: F = a s + ...
        a = _lead(n) / _lead(d)
        return _proportional(kind, a, names), *_reduce(_minus(n, P([0.0, a]) * d), d)
    if _degree(d) >= 1 and d.coef[0] == 0.0 and n.coef[0] != 0.0:  # pole at 0: F = a / s + ...
        a = n.coef[0] / d.coef[1]
        d_rest = P(d.coef[1:])
        return _inverse(kind, a, names), *_reduce(_quotient(_minus(n, a * d_rest), P([0.0, 1.0])), d_rest)
    if _degree(d) == 2 and d.coef[1] == 0.0 and d.coef[0] > 0.0:  # poles at +- j w: F = a s / (s^2 + w^2) + ...
        w2 = d.coef[0] / d.coef[2]
        s = 1j * np.sqrt(w2)
        a = float(np.real(n(s) / (s * d.coef[2])))
        rest = _minus(n, P([0.0, a * d.coef[2]]))
        return _resonant(kind, a, w2, names), *_reduce(_quotient(rest, P([w2, 0.0, 1.0])), P([1.0]) * d.coef[2])
    return None


def _alternate(coef: np.ndarray) -> np.ndarray:
    """``coef[i] (-1)^i``: p(s) -> p(-s) (and, for the even part's coefficients, s^2 -> -x)."""
    return coef * (-1.0) ** np.arange(len(coef))


def _even_part(n: P, d: P) -> P:
    """Numerator of Re F(j w) as a polynomial in x = w^2 (denominator |d(j w)|^2 >= 0)."""
    mirror = P(_alternate(d.coef))
    mirror_n = P(_alternate(n.coef))
    even = (n * mirror + mirror_n * d) / 2.0  # even in s
    coef = _alternate(even.coef[0::2])  # s^2 = -x
    return P(coef)


def _min_real_part(n: P, d: P) -> tuple[float, float]:
    """(min over w >= 0 of Re F(j w), the w of the minimum; inf for w = infinity)."""
    num = _even_part(n, d)
    mirror = P(_alternate(d.coef))
    dd = d * mirror
    den = P(_alternate(dd.coef[0::2]))
    stationary: np.ndarray | list = (
        (num.deriv() * den - num * den.deriv()).roots() if _degree(num) + _degree(den) > 0 else []
    )
    candidates = [0.0] + [
        float(r.real) for r in np.atleast_1d(stationary) if abs(r.imag) <= 1e-9 * abs(r) and r.real > 0
    ]
    values = [float(num(x) / den(x)) for x in candidates]
    if _degree(d) >= _degree(n):
        at_inf = float(num.coef[-1] / den.coef[-1]) if _degree(num) == _degree(den) else 0.0
        candidates.append(np.inf)
        values.append(at_inf)
    i = int(np.argmin(values))
    return values[i], float(np.sqrt(candidates[i]))


def _bott_duffin(n: P, d: P, kind: str, w1: float, names: _Names) -> Network:
    """Bott-Duffin step for a minimum biquadratic F = n/d with F(j w1) = j w1 L, L > 0.

    With k > 0 such that F(k) = k L, Richards' function
    R = (k F - s F(k)) / (k F(k) - s F) is positive real, of degree 2 (the
    factor s - k cancels) and has zeros at +- j w1, so that
    1/R = q2/alpha + (q1/alpha) s / (s^2 + w1^2) (R = alpha (s^2 + w1^2) / q).
    F = [F(k) R, dual with k F(k)/s] + [F(k)/R, dual with s F(k)/k]; each
    bracket is a damper, a resonant branch and one more reactive element.
    """
    L = float(np.imag(_value(n, d, 1j * w1))) / w1

    def gap(log_sigma: float) -> float:
        sigma = np.exp(log_sigma)
        return float(np.log(_value(n, d, sigma).real / sigma) - np.log(L))

    import scipy.optimize  # here: importing it costs a chapter that only reads results

    k = float(np.exp(scipy.optimize.brentq(gap, -80.0, 80.0, xtol=1e-14, rtol=4 * np.finfo(float).eps)))
    Fk = _value(n, d, k).real
    s = P([0.0, 1.0])
    root = P([-k, 1.0])  # both vanish at s = k: cancel the factor
    rn = _quotient(_minus(k * n, Fk * s * d), root)
    rd = _quotient(_minus(k * Fk * d, s * n), root)
    if _degree(rn) != 2 or _degree(rd) != 2:
        raise ArithmeticError("Richards' function of a minimum biquadratic is not of degree 2")
    alpha = _lead(rn)
    q1, q2 = float(rd.coef[1]), float(rd.coef[2])
    w2 = w1 * w1
    names.bott_duffin = True
    flip = _flip(kind)
    first = _join(flip, [_constant(flip, q2 / (Fk * alpha), names), _resonant(flip, q1 / (Fk * alpha), w2, names)])
    second = _join(kind, [_constant(kind, Fk * q2 / alpha, names), _resonant(kind, Fk * q1 / alpha, w2, names)])
    return _join(
        kind,
        [
            _dual_pair(kind, first, _inverse(kind, k * Fk, names)),
            _dual_pair(kind, second, _proportional(kind, Fk / k, names)),
        ],
    )


def _dual_pair(kind: str, a: Network, b: Network) -> Network:
    """Two parts whose 1/F add (series for Y, parallel for Z)."""
    return _join(_flip(kind), [a, b])


def _synthesise(n: P, d: P, kind: str, names: _Names, depth: int = 0) -> Network | None:
    """A tree whose F (kind "Y" or "Z") is n/d; None for F = 0."""
    if depth > 40:
        raise ArithmeticError("network synthesis did not terminate")
    n, d = _reduce(n, d)
    if _is_zero(n):
        return None
    if _degree(n) == 0 and _degree(d) == 0:
        return _constant(kind, n.coef[0] / d.coef[0], names)
    step = _foster(n, d, kind, names)
    if step is not None:
        part, n2, d2 = step
        return _join(kind, [part, _synthesise(n2, d2, kind, names, depth + 1)])
    step = _foster(d, n, _flip(kind), names)  # a pole of 1/F: the rest is in series (Y) or parallel (Z)
    if step is not None:
        part, num_inverse, den_inverse = step  # what is left of 1/F
        inverse_rest = _synthesise(num_inverse, den_inverse, _flip(kind), names, depth + 1)
        return _join(_flip(kind), [part, inverse_rest])
    r, w1 = _min_real_part(n, d)
    scale = max(abs(_value(n, d, 1j * w)) for w in (1e-3, 1.0, 1e3))
    if r > 1e-12 * scale:
        rest = _minus(n, r * d)
        coef = np.zeros(max(len(rest.coef), len(d.coef)))
        coef[: len(rest.coef)] = rest.coef
        if w1 == 0.0:  # Re F vanishes at w = 0: so does F
            coef[0] = 0.0
        elif w1 == np.inf:  # ... at infinity: F falls below the degree of d
            coef[len(d.coef) - 1 :] = 0.0
        return _join(kind, [_constant(kind, r, names), _synthesise(_clean(P(coef)), d, kind, names, depth + 1)])
    if not 0.0 < w1 < np.inf:
        raise ArithmeticError("minimum function with its zero of real part at 0 or infinity was not reduced")
    if np.imag(_value(n, d, 1j * w1)) > 0.0:
        return _bott_duffin(n, d, kind, w1, names)
    return _join(_flip(kind), [_bott_duffin(d, n, _flip(kind), w1, names)])


def realise(num, den, rtol: float = REALISATION_RTOL) -> Realisation:
    """A network of springs, dampers and inerters whose admittance is Y = num/den.

    Parameters
    ----------
    num, den : sequence of float
        Coefficients of Y(s) [N s/m] in *descending* powers of s (e.g.
        ``[a2, a1, a0]`` and ``[d2, d1, d0]`` of a biquadratic); Y positive
        real, degree <= 2.
    rtol : float
        Largest accepted relative error of the tree's admittance against Y
        over :data:`CHECK_OMEGA`.

    Returns
    -------
    Realisation
        The realisation with fewer elements of the two orders (admittance
        first, impedance first).

    Raises
    ------
    ArithmeticError
        If neither order gives a network whose admittance matches Y to ``rtol``.
    """
    n = P(np.asarray(num, dtype=float)[::-1])
    d = P(np.asarray(den, dtype=float)[::-1])
    s = 1j * CHECK_OMEGA
    target = n(s) / d(s)
    found = []
    errors = []
    for kind in ("Y", "Z"):
        names = _Names()
        try:
            with np.errstate(all="ignore"):
                tree = _synthesise(n, d, "Y", names) if kind == "Y" else _flip_start(n, d, names)
        except (ArithmeticError, ValueError, ZeroDivisionError) as exc:
            errors.append(str(exc))
            continue
        if tree is None:
            continue
        error = float(np.max(np.abs(admittance(tree, names.values, s) - target) / np.abs(target)))
        method = "Bott-Duffin" if names.bott_duffin else "series-parallel"
        if error <= rtol:
            found.append(Realisation(tree, dict(names.values), method, error))
        else:
            errors.append(f"admittance off by {error:.2g} (relative)")
    if not found:
        raise ArithmeticError(f"no realisation of Y matched to {rtol:g}: {'; '.join(errors)}")
    best = min(found, key=lambda r: (r.element_count, r.max_rel_error))
    assert set(symbols(best.tree)) == set(best.values)
    return best


def _flip_start(n: P, d: P, names: _Names) -> Network | None:
    """Synthesis started from the impedance 1/Y = d/n."""
    return _synthesise(d, n, "Z", names)


# --------------------------------------------------------------------------
# the nearest three-element layout

#: Frequencies at which :func:`nearest_layout` compares admittances [rad/s]: 0.1 to 25 Hz.
BAND_OMEGA = 2 * np.pi * np.logspace(-1, np.log10(25.0), 200)


def _layout_values(name: str, a2: float, a1: float, a0: float, d2: float, d0: float) -> dict[str, float]:
    """Element values of layout ``name`` read from biquadratic coefficients with d1 = 1 (its conversion inverted)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        table = {
            "I-1": {"c": a1},
            "III-1": {"k": a0, "c": a1, "b": a2},
            "III-2": {"c": a0 / d0, "k": a0, "b": a2},
            "III-3": {"k": a0, "c": a0 / d0, "b": d2 * a0 / d0},
            "III-4": {"b": a2, "k": d0 * a2 / d2, "c": a2 / d2},
            "III-6": {"b": a2, "k": a0, "c": a0 / d0},
            "III-7": {"k": a1 / d2, "c": a1, "b": a1 / d0},
            "III-8": {"k": a0, "c": a2 / d2, "b": a2},
        }
    return {sym: float(v) for sym, v in table.get(name, {}).items()}


def nearest_layout(num, den, omega: np.ndarray = BAND_OMEGA) -> dict | None:
    """The three-element layout whose admittance is closest to Y = num/den over ``omega``.

    Each layout's element values are read off the coefficients (the inverse
    of :func:`~iwmlib.networks.layout_biquadratic`, with d1 = 1; III-5,
    whose d1 is 0, is not tried), and the largest relative difference
    ``max |Y_layout - Y| / |Y|`` over ``omega`` measures the distance.

    Parameters
    ----------
    num, den : sequence of 3 floats
        [a2, a1, a0] and [d2, d1, d0], d1 > 0.
    omega : ndarray
        Frequencies [rad/s]; 0.1-25 Hz by default.

    Returns
    -------
    dict or None
        ``layout``, ``values`` (SI) and ``max_rel_diff``; None if no layout's values are all positive.
    """
    num = np.asarray(num, dtype=float) / den[1]
    den = np.asarray(den, dtype=float) / den[1]
    s = 1j * np.asarray(omega, dtype=float)
    target = np.polyval(num, s) / np.polyval(den, s)
    best: dict[str, Any] | None = None
    for name in LAYOUTS:
        values = _layout_values(name, num[0], num[1], num[2], den[0], den[2])
        if not values or not all(np.isfinite(v) and 1e-6 <= v <= 1e12 for v in values.values()):
            continue
        diff = float(np.max(np.abs(absorber(name, **values).admittance(s) - target) / np.abs(target)))
        if best is None or diff < best["max_rel_diff"]:
            best = {"layout": name, "values": values, "max_rel_diff": diff}
    return best

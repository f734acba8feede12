"""Passive absorber networks of springs, dampers and inerters.

A network is a series/parallel tree of two-terminal elements. It is described
by its *admittance* Y(s) = force / relative velocity (the force-current
analogy of Smith 2002):

=========  ===========  ====================
element    admittance   parameter [unit]
=========  ===========  ====================
spring     k / s        stiffness k [N/m]
damper     c            damping c [N s/m]
inerter    b s          inertance b [kg]
=========  ===========  ====================

Admittances add in parallel; impedances 1/Y add in series. A network placed
between two masses contributes ``s Y(s)`` to the dynamic stiffness.

Trees are *symbolic*: each element carries a symbol (``"k"``, ``"c"``, ``"b"``)
and values are supplied separately, as scalars or as arrays of many designs,
so one tree serves a whole batch of designs.

The nine named layouts of the paper (its Figure 2 is lost; this numbering is
the project's, see :data:`LAYOUT_DESCRIPTIONS`):

I-1 damper; III-1 k‖c‖b; III-2 c–(k‖b) (the paper's Eq. A3); III-3 k–(c‖b);
III-4 b–(k‖c); III-5 c‖(k–b); III-6 b‖(k–c); III-7 k–c–b; III-8 k‖(c–b),
where ‖ is "in parallel with" and – is "in series with".

Beyond the layouts, a :class:`Biquadratic` leaf stands for any positive-real
biquadratic admittance Y(s) = (a2 s^2 + a1 s + a0) / (d2 s^2 + d1 s + d0)
(layout name ``"biquadratic"``, :func:`biquadratic_absorber`); every layout
above is one (:func:`layout_biquadratic`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from typing import TYPE_CHECKING, NotRequired, TypedDict, cast

import numpy as np

from . import polynomials as poly
from .quantities import ELEMENT_RANGE, ELEMENT_UNITS

if TYPE_CHECKING:  # pragma: no cover - for type checkers
    from numpy.typing import ArrayLike

__all__ = [
    "AbsorberRecord",
    "Spring",
    "Damper",
    "Inerter",
    "Series",
    "Parallel",
    "Network",
    "Absorber",
    "LAYOUTS",
    "LAYOUT_DESCRIPTIONS",
    "PARALLEL_SPRING_LAYOUTS",
    "absorber",
    "parse_absorber_spec",
    "symbols",
    "admittance",
    "rational",
    "static_stiffness",
    "removable_symbols",
    "monomials",
    "monomial_maps",
    "Biquadratic",
    "BIQUADRATIC",
    "BIQUADRATIC_SYMBOLS",
    "PR_RTOL",
    "layout_tree",
    "nonideal_tree",
    "NONIDEAL",
    "PARASITIC_SYMBOLS",
    "is_positive_real_biquadratic",
    "biquadratic_excess",
    "biquadratic_absorber",
    "layout_biquadratic",
]


@dataclass(frozen=True)
class Spring:
    """Linear spring, admittance k/s; ``symbol`` names its stiffness [N/m]."""

    symbol: str = "k"
    kind = "spring"


@dataclass(frozen=True)
class Damper:
    """Linear viscous damper, admittance c; ``symbol`` names its damping [N s/m]."""

    symbol: str = "c"
    kind = "damper"


@dataclass(frozen=True)
class Inerter:
    """Ideal inerter, admittance b s; ``symbol`` names its inertance [kg]."""

    symbol: str = "b"
    kind = "inerter"


@dataclass(frozen=True)
class Series:
    """Sub-networks in series (their impedances add).

    Parameters
    ----------
    *children : Network
        Two or more sub-networks (elements or connections), in order.

    Raises
    ------
    ValueError
        With fewer than two sub-networks.

    Examples
    --------
    >>> Series(Spring(), Damper())
    Series(children=(Spring(symbol='k'), Damper(symbol='c')))
    """

    children: tuple

    def __init__(self, *children: Network) -> None:
        if len(children) < 2:
            raise ValueError("a series connection needs at least two sub-networks")
        object.__setattr__(self, "children", tuple(children))


@dataclass(frozen=True)
class Parallel:
    """Sub-networks in parallel (their admittances add).

    Parameters
    ----------
    *children : Network
        Two or more sub-networks (elements or connections).

    Raises
    ------
    ValueError
        With fewer than two sub-networks.
    """

    children: tuple

    def __init__(self, *children: Network) -> None:
        if len(children) < 2:
            raise ValueError("a parallel connection needs at least two sub-networks")
        object.__setattr__(self, "children", tuple(children))


#: Layout name of a general biquadratic admittance.
BIQUADRATIC = "biquadratic"
#: Coefficient symbols of a :class:`Biquadratic`: numerator a2, a1, a0, then denominator d2, d1, d0.
BIQUADRATIC_SYMBOLS: tuple[str, ...] = ("a2", "a1", "a0", "d2", "d1", "d0")


@dataclass(frozen=True)
class Biquadratic:
    """A general biquadratic admittance, one leaf holding six coefficients.

    Y(s) = (a2 s^2 + a1 s + a0) / (d2 s^2 + d1 s + d0) [N s/m]. Only the
    ratio matters; with the scale d1 = 1 (the optimiser's choice) a2 is an
    inertance [kg], a1 a damping [N s/m], a0 a stiffness [N/m], d2 a time
    [s] and d0 a rate [1/s]. It must be the whole network of an absorber
    (not a branch of a series or parallel connection).

    Parameters
    ----------
    symbols : tuple of str, default BIQUADRATIC_SYMBOLS
        Symbols of the six coefficients, ``("a2", "a1", "a0", "d2", "d1",
        "d0")``; an absorber accepts no others.
    """

    symbols: tuple = BIQUADRATIC_SYMBOLS
    kind = "biquadratic"


Network = Spring | Damper | Inerter | Series | Parallel | Biquadratic
_ELEMENTS = (Spring, Damper, Inerter)

k, c, b = Spring(), Damper(), Inerter()

#: The named layouts: I-1 and the eight one-spring, one-damper, one-inerter networks.
LAYOUTS: dict[str, Network] = {
    "I-1": c,
    "III-1": Parallel(k, c, b),
    "III-2": Series(c, Parallel(k, b)),
    "III-3": Series(k, Parallel(c, b)),
    "III-4": Series(b, Parallel(k, c)),
    "III-5": Parallel(c, Series(k, b)),
    "III-6": Parallel(b, Series(k, c)),
    "III-7": Series(k, c, b),
    "III-8": Parallel(k, Series(c, b)),
}
del k, c, b

#: Human-readable topology of each named layout.
LAYOUT_DESCRIPTIONS: dict[str, str] = {
    "I-1": "damper c",
    "III-1": "k ‖ c ‖ b",
    "III-2": "c – (k ‖ b)",
    "III-3": "k – (c ‖ b)",
    "III-4": "b – (k ‖ c)",
    "III-5": "c ‖ (k – b)",
    "III-6": "b ‖ (k – c)",
    "III-7": "k – c – b",
    "III-8": "k ‖ (c – b)",
}

#: Layouts whose spring is in parallel with the whole network. Its stiffness
#: would add to the static stiffness, so optimisations fix it to 0.
PARALLEL_SPRING_LAYOUTS: frozenset[str] = frozenset({"III-1", "III-8"})


def _check_tree(tree: Network, root: bool = True) -> None:
    if isinstance(tree, Biquadratic):
        if not root:
            raise TypeError("a biquadratic admittance must be the whole network, not a branch of one")
        if tree.symbols != BIQUADRATIC_SYMBOLS:
            raise TypeError(f"a biquadratic admittance has the coefficients {', '.join(BIQUADRATIC_SYMBOLS)}")
        return
    if isinstance(tree, _ELEMENTS):
        return
    if isinstance(tree, (Series, Parallel)):
        for child in tree.children:
            _check_tree(child, root=False)
        return
    raise TypeError(f"not a network element or connection: {tree!r}")


def _walk(tree: Network):
    if isinstance(tree, (*_ELEMENTS, Biquadratic)):
        yield tree
    else:
        for child in tree.children:
            yield from _walk(child)


def symbols(tree: Network) -> tuple[str, ...]:
    """Element symbols of ``tree`` in order of first appearance."""
    _check_tree(tree)
    if isinstance(tree, Biquadratic):
        return tree.symbols
    seen: dict[str, None] = {}
    for element in _walk(tree):
        seen.setdefault(element.symbol, None)
    return tuple(seen)


def removable_symbols(tree: Network) -> frozenset[str]:
    """Symbols of springs in parallel with the rest of the whole network.

    Such a spring may be given the value 0 (the branch is then removed); any
    other element must be positive. A symbol that also names another
    element of the tree is not removable.

    Parameters
    ----------
    tree : Network
        The network.

    Returns
    -------
    frozenset of str
        The removable spring symbols; empty unless ``tree`` is a
        :class:`Parallel` connection with a spring among its children.

    Examples
    --------
    >>> sorted(removable_symbols(LAYOUTS["III-8"])), sorted(removable_symbols(LAYOUTS["III-2"]))
    (['k'], [])
    """
    if not isinstance(tree, Parallel):
        return frozenset()
    counts: dict[str, int] = {}
    for element in _walk(tree):
        counts[element.symbol] = counts.get(element.symbol, 0) + 1
    return frozenset(ch.symbol for ch in tree.children if isinstance(ch, Spring) and counts[ch.symbol] == 1)


# --------------------------------------------------------------------------
# numeric evaluation


def admittance(tree: Network, values: Mapping[str, object], s: object) -> np.ndarray:
    """Admittance Y(s) = force / relative velocity [N s/m] of a network.

    Parameters
    ----------
    tree : Network
        The network.
    values : mapping of str to float or array
        Element values by symbol: stiffness [N/m], damping [N s/m],
        inertance [kg]. Arrays broadcast against ``s``.
    s : complex or array
        Laplace variable [rad/s].

    Returns
    -------
    ndarray
        Y(s), broadcast over ``s`` and the values.
    """
    s = np.asarray(s, dtype=complex)
    if isinstance(tree, Biquadratic):
        a2, a1, a0, d2, d1, d0 = (np.asarray(values[sym], dtype=float) for sym in BIQUADRATIC_SYMBOLS)
        return ((a2 * s + a1) * s + a0) / ((d2 * s + d1) * s + d0)
    if isinstance(tree, Spring):
        return np.asarray(values[tree.symbol]) / s
    if isinstance(tree, Damper):
        return np.asarray(values[tree.symbol]) + 0.0 * s
    if isinstance(tree, Inerter):
        return np.asarray(values[tree.symbol]) * s
    parts = [admittance(child, values, s) for child in tree.children]
    if isinstance(tree, Parallel):
        return sum(parts[1:], parts[0])
    return 1.0 / sum((1.0 / part for part in parts[1:]), 1.0 / parts[0])


def rational(tree: Network, values: Mapping[str, object]) -> tuple[np.ndarray, np.ndarray]:
    """Admittance as a ratio of polynomials, Y(s) = p(s) / q(s).

    Parameters
    ----------
    tree : Network
        The network.
    values : mapping of str to float or array
        Element values by symbol [N/m, N s/m, kg]; arrays give a batch.

    Returns
    -------
    p, q : ndarray
        Coefficients in *ascending* powers of s along the last axis, batch
        dimensions first. Common factors of s that the series/parallel
        algebra creates (e.g. two springs in parallel) are cancelled, and a
        spring of value exactly 0 in parallel with the rest is removed.
        Other common factors are *not* cancelled: two identical k-b branches
        in parallel keep a factor b s^2 + k, an undamped internal mode that
        the indices then report as not asymptotically stable (``inf``).
    """
    _check_tree(tree)
    batch = np.broadcast_shapes(*(np.shape(cast("ArrayLike", values[sym])) for sym in symbols(tree)))
    tree = _without(tree, _zero_parallel_springs(tree, values))
    maps = _multilinear_maps(tree)
    if maps is not None:
        names, p_map, q_map = maps
        return (m := monomials(names, values, batch)) @ p_map, m @ q_map
    p, q = _rational(tree, values, batch)
    return poly.cancel_common_s(p, q)


def monomials(names: Sequence[str], values: Mapping[str, object], batch: tuple = ()) -> np.ndarray:
    """Products of the element values over every subset of ``names``.

    Parameters
    ----------
    names : sequence of str
        Element symbols.
    values : mapping of str to float or array
        Element values [N/m, N s/m, kg].
    batch : tuple
        Batch shape the values broadcast to.

    Returns
    -------
    ndarray, shape batch + (2 ** len(names),)
        Entry m is the product of the values of the elements e whose bit
        2^e is set in m (entry 0 is 1).
    """
    out = np.empty(batch + (2 ** len(names),))
    out[..., 0] = 1.0
    for e, sym in enumerate(names):  # the entries with bit e set: those without it, times the value of e
        value = np.asarray(values[sym], dtype=float)[..., None]
        np.multiply(out[..., : 2**e], value, out=out[..., 2**e : 2 ** (e + 1)])
    return out


def monomial_maps(tree: Network, zero_springs: frozenset[str] = frozenset()):
    """Fixed matrices from the :func:`monomials` of the element values to p and q.

    Parameters
    ----------
    tree : Network
        The network.
    zero_springs : frozenset of str
        Removable springs (:func:`removable_symbols`) that are 0, i.e. removed.

    Returns
    -------
    (names, p_map, q_map) or None
        ``monomials(names, values) @ p_map`` are the ascending coefficients
        of p in Y = p/q, exactly as :func:`rational` gives them, for every
        positive value of the remaining elements ``names``. None for a tree
        in which a symbol names two elements (not multilinear).
    """
    return _multilinear_maps(_without(tree, frozenset(zero_springs)))


def _without(tree: Network, zeros) -> Network:
    """The tree with the parallel springs named in ``zeros`` removed."""
    if not zeros:
        return tree
    parallel = cast(Parallel, tree)  # zeros are removable_symbols(tree): none unless tree is a Parallel
    kept = tuple(ch for ch in parallel.children if not (isinstance(ch, Spring) and ch.symbol in zeros))
    return kept[0] if len(kept) == 1 else Parallel(*kept)


@lru_cache(maxsize=256)
def _multilinear_maps(tree: Network) -> tuple[tuple[str, ...], np.ndarray, np.ndarray] | None:
    """Fixed matrices from the monomials of the element values to (p, q).

    In a tree whose symbols are all distinct, every coefficient of p and q
    is a multilinear polynomial in the element values with non-negative
    integer coefficients (a series or parallel connection multiplies
    polynomials of disjoint sets of elements), and the powers of s that
    cancel are the same for all positive values. The polynomial is read
    off exactly from the tree's values at the corners of {1, 2}^E (small
    integers, exact in floating point) by inverting the tensor-product
    interpolation; monomial m (bit e of m set: element e present) maps to
    the coefficients through row m. None for a tree with a repeated symbol.
    """
    names = symbols(tree)
    if len(names) != len(list(_walk(tree))) or len(names) > 8:
        return None
    count = len(names)
    rows = np.arange(2**count)
    corners = {sym: 1.0 + ((rows >> e) & 1) for e, sym in enumerate(names)}  # row m: value 2 where bit e is set
    p, q = poly.cancel_common_s(*_rational(tree, corners, (len(rows),)))
    inverse = np.array([[2.0, -1.0], [-1.0, 1.0]])  # f(1), f(2) -> constant and linear part
    maps = []
    for f in (p, q):
        coeffs = f.reshape((2,) * count + (f.shape[-1],))  # axis a: element count - 1 - a
        for axis in range(count):
            coeffs = np.moveaxis(np.tensordot(inverse, coeffs, axes=([1], [axis])), 0, axis)
        maps.append(np.ascontiguousarray(coeffs.reshape(2**count, f.shape[-1])))
    # the map must reproduce the tree at a generic point, else the recursion is used
    generic = {sym: np.array([1.0 + 0.37 * e + 0.113 * e * e]) for e, sym in enumerate(names)}
    at_generic = monomials(names, generic, (1,))
    p_ref, q_ref = poly.cancel_common_s(*_rational(tree, generic, (1,)))
    for ref, m in ((p_ref, maps[0]), (q_ref, maps[1])):
        if ref.shape[-1] != m.shape[-1] or not np.allclose(at_generic @ m, ref, rtol=1e-12, atol=0.0):
            return None
    return names, maps[0], maps[1]


def _zero_parallel_springs(tree: Network, values: Mapping[str, object]) -> set[str]:
    zeros = set()
    for sym in removable_symbols(tree):
        v = np.asarray(values[sym], dtype=float)
        if np.all(v == 0.0):
            zeros.add(sym)
        elif np.any(v == 0.0):
            raise ValueError(f"spring {sym!r} is 0 for some designs of a batch and not for others")
    return zeros


def _rational(tree: Network, values: Mapping[str, object], batch: tuple) -> tuple[np.ndarray, np.ndarray]:
    if isinstance(tree, Biquadratic):
        a2, a1, a0, d2, d1, d0 = (
            np.broadcast_to(np.asarray(values[sym], dtype=float), batch) for sym in BIQUADRATIC_SYMBOLS
        )
        return np.stack([a0, a1, a2], axis=-1), np.stack([d0, d1, d2], axis=-1)
    if isinstance(tree, _ELEMENTS):
        v = np.broadcast_to(np.asarray(values[tree.symbol], dtype=float), batch)[..., None]
        one = np.ones(batch + (1,))
        zero = np.zeros(batch + (1,))
        if isinstance(tree, Spring):
            return v, np.concatenate([zero, one], axis=-1)  # k / s
        if isinstance(tree, Damper):
            return v, one  # c / 1
        return np.concatenate([zero, v], axis=-1), one  # b s / 1
    p, q = _rational(tree.children[0], values, batch)
    for child in tree.children[1:]:
        p2, q2 = _rational(child, values, batch)
        cross = poly.add(poly.mul(p, q2), poly.mul(p2, q))
        if isinstance(tree, Parallel):
            p, q = cross, poly.mul(q, q2)
        else:  # series: Y = Y1 Y2 / (Y1 + Y2)
            p, q = poly.mul(p, p2), cross
        p, q = poly.cancel_common_s(p, q)
    return p, q


def static_stiffness(tree: Network, values: Mapping[str, object]) -> np.ndarray:
    """Static stiffness the network adds, lim_{s->0} s Y(s) [N/m].

    Nonzero only for a network with a path of springs alone between its
    terminals, e.g. the parallel spring of III-1.

    Parameters
    ----------
    tree : Network
        The network.
    values : mapping of str to float or array
        Element values by symbol: stiffness [N/m], damping [N s/m],
        inertance [kg]; arrays for a batch of designs.

    Returns
    -------
    ndarray
        Static stiffness [N/m], one per design (0-d for scalar values).

    Examples
    --------
    >>> float(static_stiffness(LAYOUTS["III-1"], {"k": 2e4, "c": 1000.0, "b": 10.0}))
    20000.0
    >>> float(static_stiffness(LAYOUTS["III-2"], {"k": 2e4, "c": 1000.0, "b": 10.0}))
    0.0
    """
    p, q = rational(tree, values)
    # s Y(s) = s p / q; finite at 0: equals p(0)/q'(0) if q(0) = 0, else 0.
    q0 = q[..., 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        pole = p[..., 0] / q[..., 1] if q.shape[-1] > 1 else np.zeros_like(q0)
    return np.where(q0 == 0.0, pole, 0.0)


# --------------------------------------------------------------------------
# absorbers: a layout with values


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
        """(p, q), ascending coefficients of Y(s) = p(s)/q(s); see :func:`rational`."""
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


# --------------------------------------------------------------------------
# biquadratic admittances

#: Relative tolerance of the positive-real test of a biquadratic, against
#: a2 d0 + a0 d2: sixteen units of rounding (2**-52 each). The layouts lie on
#: the boundary of the positive-real set, where the rounding of their
#: converted coefficients may put the two sides of the test a few units
#: apart; anything farther out is refused.
PR_RTOL = 16 * 2.0**-52


#: Suffix of a layout's non-ideal variant (``"III-4*"``): each inerter with its parasitic elements.
NONIDEAL = "*"
#: Symbols of the parasitic elements of a non-ideal inerter: series stiffness [N/m], parallel damping [N s/m].
PARASITIC_SYMBOLS: tuple[str, str] = ("kp", "cp")


def nonideal_tree(tree: Network) -> Network:
    """``tree`` with every inerter made non-ideal: (inerter ‖ parasitic damper) – parasitic spring.

    A physical inerter is not ideal: friction and viscous losses act in
    parallel with its inertance (damping ``cp`` [N s/m]) and the elasticity of
    its screw, rack or fluid path in series with it (stiffness ``kp``
    [N/m]); ball-screw and fluid inerters are modelled so in the
    literature (e.g. Papageorgiou, Houghton & Smith 2009; Swift et al.
    2013). Trees without an inerter are returned unchanged.

    Parameters
    ----------
    tree : Network
        The network whose inerters (:class:`Inerter`) are replaced.

    Returns
    -------
    Network
        The same topology with each inerter ``b`` replaced by
        ``(b ‖ cp) – kp`` (symbols :data:`PARASITIC_SYMBOLS`).

    Examples
    --------
    >>> symbols(nonideal_tree(LAYOUTS["III-4"]))
    ('b', 'cp', 'kp', 'k', 'c')
    """
    if isinstance(tree, Inerter):
        return Series(Parallel(tree, Damper(PARASITIC_SYMBOLS[1])), Spring(PARASITIC_SYMBOLS[0]))
    if isinstance(tree, (Series, Parallel)):
        return type(tree)(*(nonideal_tree(child) for child in tree.children))
    return tree


def layout_tree(name: str) -> Network:
    """Tree of layout ``name``: one of :data:`LAYOUTS`, ``"biquadratic"`` (a :class:`Biquadratic`), or a
    layout's non-ideal variant ``name + "*"`` (:func:`nonideal_tree`: elements ``kp`` and ``cp`` besides its own)."""
    if name == BIQUADRATIC:
        return Biquadratic()
    base = name.removesuffix(NONIDEAL)
    if base != name and base in LAYOUTS and any(isinstance(e, Inerter) for e in _walk(LAYOUTS[base])):
        return nonideal_tree(LAYOUTS[base])
    try:
        return LAYOUTS[name]
    except KeyError:
        raise ValueError(f"unknown layout {name!r}; known: {', '.join(LAYOUTS)}, {BIQUADRATIC}") from None


def is_positive_real_biquadratic(num: object, den: object, rtol: float = PR_RTOL) -> np.ndarray:
    """Whether (a2 s^2 + a1 s + a0)/(d2 s^2 + d1 s + d0) is positive real.

    With all coefficients finite and >= 0, neither polynomial all zero, the
    biquadratic is positive real if and only if
    (sqrt(a2 d0) - sqrt(a0 d2))^2 <= a1 d1 (tested with a relative
    tolerance ``rtol`` of a2 d0 + a0 d2, :data:`PR_RTOL`: the rounding of a
    boundary case, nothing more; numerator and denominator are each scaled
    by a power of two first, so any finite coefficients can be tested).

    Parameters
    ----------
    num, den : array_like, shape (..., 3)
        Numerator [a2, a1, a0] and denominator [d2, d1, d0], descending
        powers of s; leading axes a batch.
    rtol : float
        Tolerance of the inequality (relative).

    Returns
    -------
    ndarray of bool
        One verdict per biquadratic of the batch.
    """
    num = np.asarray(num, dtype=float)
    den = np.asarray(den, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        finite = np.all(np.isfinite(num), axis=-1) & np.all(np.isfinite(den), axis=-1)
        signs = np.all(num >= 0.0, axis=-1) & np.all(den >= 0.0, axis=-1)
        nonzero = np.any(num > 0.0, axis=-1) & np.any(den > 0.0, axis=-1)
        num, den = (_unit_scale(np.where(np.isfinite(x), np.abs(x), 0.0)) for x in (num, den))
        a2, a1, a0 = np.moveaxis(num, -1, 0)
        d2, d1, d0 = np.moveaxis(den, -1, 0)
        gap = (np.sqrt(a2 * d0) - np.sqrt(a0 * d2)) ** 2 - a1 * d1
        ok = gap <= rtol * (a2 * d0 + a0 * d2)
    return finite & signs & nonzero & ok


def biquadratic_excess(num: object, den: object) -> np.ndarray:
    """The excess e = a1 d1 - (sqrt(a2 d0) - sqrt(a0 d2))^2 of a biquadratic over the positive-real edge.

    For non-negative coefficients (neither polynomial all zero) e >= 0 is the
    condition of :func:`is_positive_real_biquadratic` (there tested with a
    tolerance and after scaling): e > 0 inside the passive set, e = 0 on its
    edge. With d1 = 1 its unit is that of a1 (N s/m for an admittance).

    Parameters
    ----------
    num, den : array_like, shape (..., 3)
        Numerator [a2, a1, a0] and denominator [d2, d1, d0] (non-negative), descending powers of s; leading
        axes a batch.

    Returns
    -------
    ndarray
        One excess per biquadratic of the batch (units of a1 d1).

    Examples
    --------
    A damper c = 800 N s/m in parallel with an inerter and a spring, Y = (b s^2 + c s + k)/s, has e = c;
    a spring in series with a damper and an inerter in parallel (III-3) lies on the edge:

    >>> float(biquadratic_excess([50.0, 800.0, 2e4], [0.0, 1.0, 0.0]))
    800.0
    >>> k, c, b = 2e4, 800.0, 50.0
    >>> float(biquadratic_excess([0.0, k * b / c, k], [b / c, 1.0, k / c]))
    0.0
    """
    num = np.asarray(num, dtype=float)
    den = np.asarray(den, dtype=float)
    a2, a1, a0 = num[..., 0], num[..., 1], num[..., 2]
    d2, d1, d0 = den[..., 0], den[..., 1], den[..., 2]
    return a1 * d1 - (np.sqrt(a2 * d0) - np.sqrt(a0 * d2)) ** 2


#: Largest coefficient of a biquadratic, scaled so that d1 = 1 (or d2 = 1, or d0 = 1, the first that is
#: nonzero): that of the layouts' coefficients over :data:`~iwmlib.quantities.ELEMENT_RANGE` (products
#: and ratios of two element values, up to 1e30), the range in which the evaluation is tested. (Small
#: coefficients are harmless: at worst they vanish against the others.)
BIQUADRATIC_MAX = 1e30


def biquadratic_in_range(num: object, den: object) -> np.ndarray:
    """Whether every coefficient is at most :data:`BIQUADRATIC_MAX` (d1 = 1 scale); one verdict per row."""
    num = np.asarray(num, dtype=float)
    den = np.asarray(den, dtype=float)
    d2, d1, d0 = np.moveaxis(den, -1, 0)
    scale = np.where(d1 > 0.0, d1, np.where(d2 > 0.0, d2, d0))
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        scaled = np.concatenate([num, den], axis=-1) / scale[..., None]
        return np.all(scaled <= BIQUADRATIC_MAX, axis=-1)


def _unit_scale(coefficients: np.ndarray) -> np.ndarray:
    """Coefficients (..., 3) scaled by a power of two so that the largest is in [1, 2) (exact; 0 stays 0).

    The positive-real test is homogeneous in the numerator and in the
    denominator, so this changes its verdict for no input, and keeps its
    products from overflowing (coefficients up to 1e308).
    """
    largest = np.max(coefficients, axis=-1, keepdims=True)
    _, exponent = np.frexp(np.where(largest > 0.0, largest, 1.0))
    return np.ldexp(coefficients, 1 - exponent)


def _validated_biquadratic(values: Mapping[str, object]) -> dict:
    """Coefficients of a biquadratic absorber, checked (one-line ``ValueError`` otherwise)."""
    unknown = sorted(set(values) - set(BIQUADRATIC_SYMBOLS))
    if unknown:
        raise ValueError(f"a biquadratic admittance has no coefficient {unknown[0]!r} (its coefficients: a2 ... d0)")
    missing = [sym for sym in BIQUADRATIC_SYMBOLS if sym not in values]
    if missing:
        raise ValueError(f"a biquadratic admittance needs a value for {missing[0]!r}")
    arrays = {}
    for sym in BIQUADRATIC_SYMBOLS:
        value = values[sym]
        if isinstance(value, (str, bytes, bool, np.bool_)):
            raise ValueError(f"biquadratic coefficient {sym} must be a number, got {value!r}")
        try:
            arr = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            raise ValueError(f"biquadratic coefficient {sym} must be a number, got {value!r}") from None
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"biquadratic coefficient {sym} must be finite, got {value!r}")
        if not np.all(arr >= 0.0):
            raise ValueError(f"biquadratic coefficient {sym} must be non-negative, got {value!r}")
        if arr.ndim > 0 and np.any(arr == 0.0) and not np.all(arr == 0.0):
            raise ValueError(f"biquadratic coefficient {sym} is 0 for some designs of a batch and not for others")
        arrays[sym] = arr
    batch = np.broadcast_shapes(*(a.shape for a in arrays.values()))
    num = np.stack([np.broadcast_to(arrays[sym], batch) for sym in ("a2", "a1", "a0")], axis=-1)
    den = np.stack([np.broadcast_to(arrays[sym], batch) for sym in ("d2", "d1", "d0")], axis=-1)
    if not np.all(np.any(num > 0.0, axis=-1)):
        raise ValueError("the numerator a2 s^2 + a1 s + a0 of a biquadratic admittance is all zero")
    if not np.all(np.any(den > 0.0, axis=-1)):
        raise ValueError("the denominator d2 s^2 + d1 s + d0 of a biquadratic admittance is all zero")
    ok = is_positive_real_biquadratic(num, den)
    if np.all(ok) and not np.all(biquadratic_in_range(num, den)):
        raise ValueError(
            f"a coefficient of the biquadratic admittance, scaled to d1 = 1, is above {BIQUADRATIC_MAX:g} "
            "(the largest of the layouts' coefficients, up to which the evaluation is tested)"
        )
    if not np.all(ok):
        bad = np.flatnonzero(~np.atleast_1d(ok))[0]
        (a2, a1, a0), (d2, d1, d0) = np.reshape(num, (-1, 3))[bad], np.reshape(den, (-1, 3))[bad]
        raise ValueError(
            "biquadratic admittance is not positive real (not a passive network): "
            f"(sqrt(a2 d0) - sqrt(a0 d2))^2 = {(np.sqrt(a2 * d0) - np.sqrt(a0 * d2)) ** 2:.12g}"
            f" > a1 d1 = {a1 * d1:.12g}"
        )
    return {sym: float(a) if a.ndim == 0 else a for sym, a in arrays.items()}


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
    come from :func:`rational` (the series/parallel algebra, s factors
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


def parse_absorber_spec(spec: str) -> Absorber:
    """Parse ``"LAYOUT:k=...,c=...,b=..."`` into an :class:`Absorber`.

    Parameters
    ----------
    spec : str
        ``"LAYOUT:SYMBOL=VALUE,..."`` with a layout of :data:`LAYOUTS` or
        its non-ideal variant (``"III-4*"``, with ``kp`` [N/m] and ``cp``
        [N s/m]) and the element values k [N/m], c [N s/m], b [kg]; or
        ``"biquadratic:num=a2/a1/a0,den=d2/d1/d0"``. The form
        :meth:`Absorber.spec` writes.

    Returns
    -------
    Absorber

    Raises
    ------
    ValueError
        With a one-line message naming what is wrong.

    Examples
    --------
    >>> parse_absorber_spec("III-4:b=2,k=8,c=4").values
    {'b': 2.0, 'k': 8.0, 'c': 4.0}
    """
    name, sep, body = spec.strip().partition(":")
    name = name.strip()
    if name == BIQUADRATIC:
        return _parse_biquadratic(spec, body)
    if name not in LAYOUTS and name.removesuffix(NONIDEAL) not in LAYOUTS:
        raise ValueError(f"unknown layout {name!r} in {spec!r}; known: {', '.join(LAYOUTS)}")
    values: dict[str, float] = {}
    for item in filter(None, (part.strip() for part in body.split(","))):
        sym, eq, text = item.partition("=")
        if not eq or not sym.strip():
            raise ValueError(f"expected NAME=VALUE in {spec!r}, got {item!r}")
        if sym.strip() in values:
            raise ValueError(f"element {sym.strip()!r} is given twice in {spec!r}")
        try:
            values[sym.strip()] = float(text)
        except ValueError:
            raise ValueError(f"value of {sym.strip()!r} in {spec!r} is not a number: {text!r}") from None
    return absorber(name, **values)


def _parse_biquadratic(spec: str, body: str) -> Absorber:
    """``num=a2/a1/a0,den=d2/d1/d0`` of a ``biquadratic:`` spec."""
    parts: dict[str, list[float]] = {}
    for item in filter(None, (part.strip() for part in body.split(","))):
        key, eq, text = item.partition("=")
        key = key.strip()
        if not eq or key not in ("num", "den"):
            raise ValueError(f"expected num=a2/a1/a0,den=d2/d1/d0 in {spec!r}, got {item!r}")
        if key in parts:
            raise ValueError(f"{key!r} is given twice in {spec!r}")
        fields = text.split("/")
        if len(fields) != 3:
            raise ValueError(f"{key} needs three coefficients x2/x1/x0 in {spec!r}, got {text!r}")
        try:
            parts[key] = [float(f) for f in fields]
        except ValueError:
            raise ValueError(f"a coefficient of {key!r} in {spec!r} is not a number: {text!r}") from None
    for key in ("num", "den"):
        if key not in parts:
            raise ValueError(f"{spec!r} needs {key}=x2/x1/x0 (biquadratic:num=a2/a1/a0,den=d2/d1/d0)")
    return biquadratic_absorber(parts["num"], parts["den"])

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
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from . import polynomials as poly
from .quantities import ELEMENT_RANGE, ELEMENT_UNITS

__all__ = [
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
    """Sub-networks in series (their impedances add)."""

    children: tuple

    def __init__(self, *children: Network) -> None:
        if len(children) < 2:
            raise ValueError("a series connection needs at least two sub-networks")
        object.__setattr__(self, "children", tuple(children))


@dataclass(frozen=True)
class Parallel:
    """Sub-networks in parallel (their admittances add)."""

    children: tuple

    def __init__(self, *children: Network) -> None:
        if len(children) < 2:
            raise ValueError("a parallel connection needs at least two sub-networks")
        object.__setattr__(self, "children", tuple(children))


Network = Spring | Damper | Inerter | Series | Parallel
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


def _check_tree(tree: Network) -> None:
    if isinstance(tree, _ELEMENTS):
        return
    if isinstance(tree, (Series, Parallel)):
        for child in tree.children:
            _check_tree(child)
        return
    raise TypeError(f"not a network element or connection: {tree!r}")


def _walk(tree: Network):
    if isinstance(tree, _ELEMENTS):
        yield tree
    else:
        for child in tree.children:
            yield from _walk(child)


def symbols(tree: Network) -> tuple[str, ...]:
    """Element symbols of ``tree`` in order of first appearance."""
    _check_tree(tree)
    seen: dict[str, None] = {}
    for element in _walk(tree):
        seen.setdefault(element.symbol, None)
    return tuple(seen)


def removable_symbols(tree: Network) -> frozenset[str]:
    """Symbols of springs in parallel with the rest of the whole network.

    Such a spring may be given the value 0 (the branch is then removed); any
    other element must be positive. A symbol that also names another
    element of the tree is not removable.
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
    batch = np.broadcast_shapes(*(np.shape(values[sym]) for sym in symbols(tree)))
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
    out = np.ones(batch + (1,))
    for sym in names:
        v = np.broadcast_to(np.asarray(values[sym], dtype=float), batch)[..., None]
        out = np.concatenate([out, out * v], axis=-1)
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
    kept = tuple(ch for ch in tree.children if not (isinstance(ch, Spring) and ch.symbol in zeros))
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
    """Static stiffness the network adds, lim_{s->0} s Y(s) [N/m]."""
    p, q = rational(tree, values)
    # s Y(s) = s p / q; finite at 0: equals p(0)/q'(0) if q(0) = 0, else 0.
    q0 = q[..., 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        pole = p[..., 0] / q[..., 1] if q.shape[-1] > 1 else np.zeros_like(q0)
    return np.where(q0 == 0.0, pole, 0.0)


# --------------------------------------------------------------------------
# absorbers: a layout with values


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
        """Compact text form ``LAYOUT:k=...,c=...`` (scalar values only)."""
        body = ",".join(f"{sym}={float(v):.6g}" for sym, v in self.values.items())
        return f"{self.name}:{body}"

    def as_record(self) -> dict:
        """JSON-ready ``{"layout": name, symbol: value, ...}`` (scalar values)."""
        return {"layout": self.name, **{sym: float(v) for sym, v in self.values.items()}}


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
    try:
        tree = LAYOUTS[layout_name]
    except KeyError:
        raise ValueError(f"unknown layout {layout_name!r}; known: {', '.join(LAYOUTS)}") from None
    return Absorber(layout_name, tree, values)


def parse_absorber_spec(spec: str) -> Absorber:
    """Parse ``"LAYOUT:k=...,c=...,b=..."`` into an :class:`Absorber`.

    Raises
    ------
    ValueError
        With a one-line message naming what is wrong.
    """
    name, sep, body = spec.strip().partition(":")
    name = name.strip()
    if name not in LAYOUTS:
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

"""The elements and their trees: springs, dampers, inerters, series and parallel connections, the
:class:`Biquadratic` leaf; the symbols of a tree and its admittance.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from .. import polynomials as poly

__all__ = [
    "Spring",
    "Damper",
    "Inerter",
    "Series",
    "Parallel",
    "Biquadratic",
    "BIQUADRATIC",
    "BIQUADRATIC_SYMBOLS",
    "Network",
    "symbols",
    "admittance",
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

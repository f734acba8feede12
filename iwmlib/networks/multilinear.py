"""The monomial maps: the coefficients of Y = p/q as fixed matrices applied to the products of the element
values (a tree with distinct symbols is multilinear in them); used by
:func:`~iwmlib.networks.polynomial_form.rational` and :mod:`iwmlib.indices.batch`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from functools import lru_cache
from typing import cast

import numpy as np

from .. import polynomials as poly
from .elements import Network, Parallel, Spring, _rational, _walk, symbols

__all__ = [
    "monomials",
    "monomial_maps",
]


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
        of p in Y = p/q, exactly as :func:`~iwmlib.networks.polynomial_form.rational` gives them, for every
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

"""The admittance as a ratio of polynomials, Y(s) = p(s)/q(s), for one design or a batch, and the static
stiffness a network adds.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, cast

import numpy as np

from .. import polynomials as poly
from .elements import Network, _check_tree, _rational, symbols
from .layouts import removable_symbols
from .multilinear import _multilinear_maps, _without, monomials

if TYPE_CHECKING:  # pragma: no cover - for type checkers
    from numpy.typing import ArrayLike

__all__ = [
    "rational",
    "static_stiffness",
]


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


def _zero_parallel_springs(tree: Network, values: Mapping[str, object]) -> set[str]:
    zeros = set()
    for sym in removable_symbols(tree):
        v = np.asarray(values[sym], dtype=float)
        if np.all(v == 0.0):
            zeros.add(sym)
        elif np.any(v == 0.0):
            raise ValueError(f"spring {sym!r} is 0 for some designs of a batch and not for others")
    return zeros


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
    >>> from iwmlib.networks import LAYOUTS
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

"""The compiled loop of the search's scoring: non-finite values made infeasible, the best feasible point.

One pass over a batch of points replaces a dozen numpy calls of
:meth:`iwmlib.optimise.search._Search.evaluate` (each a few microseconds,
the cost of a whole SLSQP line-search point's polynomial work). It only
compares and copies, so its result is exactly that of the numpy calls it
replaces. Imported by a search when it starts (Numba is not loaded by code
that does not optimise).
"""

from __future__ import annotations

import math

import numba
import numpy as np

__all__ = ["scored"]


@numba.njit(cache=True, nogil=True)
def scored(
    obj: np.ndarray,
    cons: np.ndarray,
    X: np.ndarray,
    low: np.ndarray,
    high: np.ndarray,
    margin: float,
    infeasible: float,
) -> int:  # pragma: no cover - compiled
    """Make non-finite values of ``obj`` and ``cons`` ``infeasible`` (in place); the best feasible point.

    Parameters
    ----------
    obj : ndarray, shape (P,)
        Objective values log10(J / J_default) [-] of P points.
    cons : ndarray, shape (P, C)
        Constraint values log10(J_i / limit_i) [-].
    X : ndarray, shape (P, D)
        The points (log10 of element values).
    low, high : ndarray, shape (D,)
        The search's bounds.
    margin : float
        A feasible point has every constraint value at most ``-margin``.
    infeasible : float
        The score of a non-finite value (larger than any feasible one).

    Returns
    -------
    int
        The first point of smallest objective among those within the
        bounds, with every constraint met by ``margin`` and a finite
        objective; -1 if there is none.
    """
    count = obj.shape[0]
    best = -1
    for i in range(count):
        if not math.isfinite(obj[i]):
            obj[i] = infeasible
        ok = obj[i] < infeasible
        for j in range(cons.shape[1]):
            if not math.isfinite(cons[i, j]):
                cons[i, j] = infeasible
            if not cons[i, j] <= -margin:
                ok = False
        for j in range(X.shape[1]):
            if not (X[i, j] >= low[j] and X[i, j] <= high[j]):
                ok = False
        if ok and (best < 0 or obj[i] < obj[best]):
            best = i
    return best

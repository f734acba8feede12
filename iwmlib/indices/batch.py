"""Fast evaluation of J1, J3, Jm (and Jm,H2) for many designs at once.

This is the optimiser's inner loop, and a second method, independent of the
state-space/Lyapunov path of :mod:`iwmlib.indices.statespace`:

1. Each output is a rational function N(s)/D(s) of the road velocity. The
   vehicle part of N and D is precomputed once, exactly
   (:func:`iwmlib.indices.rational.multilinear_transfer_polynomials`); each design's
   networks enter through their admittance polynomials, so building N and D
   for a batch is a handful of vectorised polynomial products.
2. H2 norms: ``||N/D||_2^2 = x_{n-1}/d_n`` where X solves the linear
   "spectral split" N(s)N(-s) = D(s)X(-s) + D(-s)X(s) (the method behind
   the classical integral tables of James, Nichols & Phillips 1947), one
   n x n solve per design (LU, in a compiled loop over the designs,
   :mod:`iwmlib.indices.kernels`) after scaling s to the design's natural
   frequency; every scaling is a power of two, so the float system is
   exactly that of the coefficients, and the refinement's residuals are
   formed to twice the working precision. An adjoint of the solve bounds the effect of the
   coefficients' own rounding: a design where it exceeds
   ILL_CONDITIONED_RTOL is flagged (``BatchIndices.ill_conditioned``).
3. Jm: the paper's 1571-point sum of ``|N/D|^2``, with the real and imaginary
   parts of N(j w) and D(j w) evaluated as polynomials in
   x = (w / w_max)^2 by Horner's rule, compiled and vectorised over the
   grid points.
4. Stability: a vectorised Routh test of D. A design it cannot certify in
   floating point (a very lightly damped mode, whose H2 system is then
   nearly singular too) is decided by an exact Routh test, and its H2
   norms computed by an exact solve, both in rational arithmetic on the
   same coefficients (milliseconds each; rare), or, with
   ``fallback="reject"`` (for search loops), set to ``inf`` and marked
   ``uncertified``. A design that is not asymptotically stable gets
   ``inf`` with a warning. Only a certified design whose result is still
   not finite is recomputed by the state-space route, as a last resort.

The networks enter through one matrix product too: D and every N are
trilinear in the three slots' admittance coefficients, so a fixed matrix
maps the outer product of those coefficients to all output coefficients.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from typing import Any, cast

import numpy as np

from .. import polynomials as poly
from ..model import Design, LumpedModel, iwm_model
from ..networks import (
    BIQUADRATIC_SYMBOLS,
    Absorber,
    Biquadratic,
    Network,
    biquadratic_in_range,
    is_positive_real_biquadratic,
    layout_tree,
    monomial_maps,
    monomials,
    rational,
    removable_symbols,
    symbols,
)
from ..quantities import ELEMENT_RANGE, SLOTS
from ..road import Road
from ..weighting import wk_polynomials
from .definitions import IllConditionedWarning, jm_grid, jm_step, warn_or_note
from .exact import exact_indices
from .rational import h2_squared_exact, is_hurwitz, multilinear_transfer_polynomials

__all__ = ["BatchIndices", "BatchEvaluator", "FALLBACKS", "ILL_CONDITIONED_RTOL", "h2_squared", "routh_stable"]

#: Values of :class:`BatchEvaluator`'s ``fallback`` option.
FALLBACKS = ("exact", "reject")
#: Relative error bound of J1, J3 or Jm_H2 above which a design is reported as
#: ill-conditioned (:attr:`BatchIndices.ill_conditioned`).
ILL_CONDITIONED_RTOL = 1e-9
#: Bound on the rounding of a computed polynomial coefficient, relative to
#: the sum of the magnitudes of its terms (a few units in the last place:
#: the network coefficients, the vehicle coefficients and their sum).
COEFFICIENT_ROUNDING = 4.0 * np.finfo(float).eps


@dataclass(frozen=True)
class BatchIndices:
    """Indices of a batch of designs (arrays of shape (N,)).

    Attributes
    ----------
    J1 : ndarray
        Body acceleration [m/s^2].
    J3 : ndarray
        Tyre load [N].
    Jm : ndarray or None
        Gap deformation, Eq. 6 [m]; None for a model without a motor.
    Jm_H2 : ndarray or None
        Full-band gap deformation, Eq. A9 [m], if requested.
    J1_Wk : ndarray or None
        Body acceleration weighted by ISO 2631-1 Wk [m/s^2], with ``with_ride``.
    J2 : ndarray or None
        Strut deflection (body minus hub displacement) [m], with ``with_ride``.
    uncertified : ndarray of bool or None
        With ``fallback="reject"``: the designs set to ``inf`` because the
        float route could not certify them (not necessarily unstable).
    ill_conditioned : ndarray of bool
        Designs whose J1, J3 or (if computed) Jm_H2 may be off by more than
        :data:`ILL_CONDITIONED_RTOL` (relative) because the rounding of
        their polynomial coefficients decides it (a mode damped at a ratio
        of ~1e-12: the H2 norm of the float coefficients is computed
        exactly, but those differ from the exact coefficients in the last
        bit); an :class:`~iwmlib.indices.IllConditionedWarning` says how many.
    error_bound : ndarray or None
        First-order bound on the relative error of J1, J3 and Jm_H2 (the
        largest of them) that the rounding of each design's coefficients
        causes; None with ``fallback="reject"`` (not computed).
    """

    J1: np.ndarray
    J3: np.ndarray
    Jm: np.ndarray | None
    Jm_H2: np.ndarray | None = None
    J1_Wk: np.ndarray | None = None
    J2: np.ndarray | None = None
    uncertified: np.ndarray | None = None
    ill_conditioned: np.ndarray | None = None
    error_bound: np.ndarray | None = None


def _batch_indices(result: Mapping[str, np.ndarray], **flags: np.ndarray | None) -> BatchIndices:
    """:class:`BatchIndices` of the indices by name ``result`` (J1, J3 and those computed) and the flags."""
    names = ("Jm", "Jm_H2", "J1_Wk", "J2")
    return BatchIndices(J1=result["J1"], J3=result["J3"], **{name: result.get(name) for name in names}, **flags)


def _kernels():
    """The compiled loops (:mod:`iwmlib.indices.kernels`), imported at first use: Numba is not loaded
    by code that evaluates no batch (e.g. ``iwm indices``, one design by the exact route)."""
    global _KERNELS
    if _KERNELS is None:  # a search calls this a few times per evaluation: the import statement costs more
        from . import kernels

        _KERNELS = kernels
    return _KERNELS


_KERNELS = None


def routh_stable(den: np.ndarray) -> np.ndarray:
    """True where every root of ``den`` has negative real part.

    Parameters
    ----------
    den : ndarray, shape (N, n+1)
        Ascending coefficients with a non-zero leading coefficient.

    Notes
    -----
    The first column of the Routh array must be positive. A pivot that is
    not clearly positive gives False, so a borderline design is sent to the
    exact path rather than trusted. Compiled:
    :func:`iwmlib.indices.kernels.routh_stable`.
    """
    return _kernels().routh_stable(np.ascontiguousarray(den, dtype=float))


def h2_squared(
    num: np.ndarray, den: np.ndarray, num_error: np.ndarray | None = None, den_error: np.ndarray | None = None
) -> np.ndarray | tuple[np.ndarray, np.ndarray]:
    """Squared H2 norms ``(1/2pi) int |num/den|^2 dw`` for a batch, several outputs.

    Parameters
    ----------
    num : ndarray, shape (N, p, m)
        Ascending numerator coefficients of p outputs, m <= n (strictly proper).
    den : ndarray, shape (N, n+1)
        Ascending denominator coefficients (Hurwitz).
    num_error, den_error : ndarray, optional
        Bounds on the absolute errors of the coefficients (shapes as
        ``num`` and ``den``), e.g. their rounding. If given, a first-order
        bound on the relative error of each result that they cause is
        returned too.

    Returns
    -------
    h2 : ndarray, shape (N, p)
        NaN where the refined float solve has not converged to
        :data:`CONVERGED_RTOL` (an ill-conditioned system: a nearly undamped
        mode); the caller then uses
        :func:`iwmlib.indices.rational.h2_squared_exact`.
    relative_error : ndarray, shape (N, p)
        Only with ``num_error`` and ``den_error``: sum over the
        coefficients of ``|d h2 / d coefficient|`` times its error bound,
        divided by h2 (an adjoint of the solve; the solve itself is
        accurate to ~1e-15). A design with a very lightly damped mode has
        an H2 norm that the last bits of its coefficients decide: this is
        how it is recognised.

    Notes
    -----
    The compiled loop :func:`iwmlib.indices.kernels.h2_solve`. Every
    scaling is a power of two: the frequency scale w0 (s = w0 sigma, w0 the
    geometric mean of the pole magnitudes rounded to a power of two), the
    normalisation of the coefficients and the row and column equilibration.
    The float system is therefore exactly the system of the given
    coefficients; its right-hand side (products of coefficients) is formed
    exactly and the residuals of the refinement to twice the working
    precision, so the refined solve converges to the exact H2 norm of the
    coefficients (to ~1e-15 relative on the optimiser's bound corners; the
    browser port's double-double arithmetic does the same).
    """
    num = np.ascontiguousarray(num, dtype=float)
    den = np.ascontiguousarray(den, dtype=float)
    with_errors = num_error is not None and den_error is not None
    if with_errors:
        den_error = np.ascontiguousarray(den_error, dtype=float)
        num_error = np.ascontiguousarray(num_error, dtype=float)
    else:
        den_error, num_error = np.empty((0, den.shape[1])), np.empty((0,) + num.shape[1:])
    h2, change, rel = _kernels().h2_solve(den, num, den_error, num_error)
    h2[~(change <= CONVERGED_RTOL)] = np.nan
    return (h2, rel) if with_errors else h2


#: Relative size of the last refinement correction below which an H2 solve
#: counts as converged.
CONVERGED_RTOL = 1e-11


def _pq_weights(p_map: np.ndarray, q_map: np.ndarray) -> np.ndarray:
    """Weights [Q | P] of u = s Y = s p / q from the maps of p and q (rows: features, or designs).

    P = s p; powers of s common to every row of P and Q are cancelled and
    trailing all-zero columns dropped; both are zero-padded to one length.
    """
    P = np.concatenate([np.zeros((p_map.shape[0], 1)), p_map], axis=1)
    P, Q = poly.cancel_common_s(P, q_map)
    L = max(P.shape[-1], Q.shape[-1])
    out = np.zeros((P.shape[0], 2 * L))
    out[:, : Q.shape[-1]] = Q
    out[:, L : L + P.shape[-1]] = P
    return out


@lru_cache(maxsize=1024)
def _combine_tensor(
    model: LumpedModel, lengths: tuple[int, ...], names: tuple[str, ...] | None = None
) -> tuple[np.ndarray, dict[str, slice]]:
    """The fixed trilinear map from the slots' (Q, P) coefficients to D and N.

    Every output is sum over subsets S of a_S(s) prod_{i in S} P_i(s)
    prod_{i not in S} Q_i(s), multilinear in the network coefficients.
    With v_i = [Q_i, P_i] (zero-padded to ``lengths[i]`` each), every
    output coefficient is a fixed linear function of the outer product
    v_1 x v_2 x v_3: this returns that matrix (rows: the outer product,
    flattened; columns: the outputs' coefficients side by side) and the
    columns of each output. ``names``: the outputs (D, the acceleration,
    the tyre force and the gap by default; the ride outputs, the strut
    deflection, have a map of their own, so that the default map and every
    product with it are the same whether they are asked for or not).
    """
    polys = multilinear_transfer_polynomials(model)
    slots = polys["slots"]
    if names is None:
        names = ("den", "acceleration", "tyre_force") + (("gap",) if "gap" in polys else ())
    spread = sum(L - 1 for L in lengths)
    columns, at = {}, 0
    for name in names:
        width = max(len(c) for c in polys[name]) + spread
        columns[name] = slice(at, at + width)
        at += width
    tensor = np.zeros(tuple(2 * L for L in lengths) + (at,))
    subsets = {frozenset(s): i for i, s in enumerate(polys["subsets"])}
    for index in np.ndindex(*tensor.shape[:-1]):
        which = [i // L for i, L in zip(index, lengths)]
        shift = sum(i % L for i, L in zip(index, lengths))
        subset = subsets[frozenset(slot for slot, w in zip(slots, which) if w)]
        for name in names:
            coeff = polys[name][subset]
            start = columns[name].start + shift
            tensor[index + (slice(start, start + len(coeff)),)] += coeff
    matrix = tensor.reshape(-1, at)
    matrix.flags.writeable = False  # shared by every evaluator of the model
    return matrix, columns


#: The outputs behind the ride indices J2 (the strut deflection) and J1_Wk (the body acceleration, weighted).
_RIDE_OUTPUTS: tuple[str, ...] = ("deflection",)

#: The maps of :meth:`BatchEvaluator._combined`, shared by every evaluator: (model, the slots' weight keys) -> map.
_COMBINED: dict[tuple, tuple[np.ndarray, dict[str, slice]]] = {}
_COMBINED_SIZE = 4096
_MISSING = object()


class BatchEvaluator:
    """Evaluate many designs that share their layouts.

    Parameters
    ----------
    model : LumpedModel, optional
        Vehicle model; the five-mass IWM model by default.
    layouts : mapping of slot to layout name or Network
        The locations whose element values vary over the batch, e.g.
        ``{"strut": "III-2"}``; a name is one of :data:`~iwmlib.networks.LAYOUTS`
        or ``"biquadratic"`` (columns a2, a1, a0, d2, d1, d0).
    road : Road, optional
        Speed [m/s] and roughness [m^3/cycle].
    base : Design, optional
        Absorbers of the slots not in ``layouts`` (the benchmark dampers by
        default).
    jm_omega : ndarray, optional
        Frequencies of the Jm sum [rad/s]; the paper's grid by default.
    with_jm_h2 : bool
        Also compute Jm,H2.
    with_ride : bool
        Also compute the ride-engineering indices J1_Wk (body acceleration
        weighted by ISO 2631-1 Wk, :mod:`iwmlib.weighting`) and J2 (strut
        deflection).
    fallback : {"exact", "reject"}
        What happens to a design that the float route cannot certify (the
        float Routh test does not certify it stable, or the refined H2
        solve does not converge: a nearly undamped mode, about 1 in 400
        random inerter designs over the optimiser's bounds).
        ``"exact"`` (default): decided by an exact Routh test and solved
        exactly in rational arithmetic (milliseconds each). ``"reject"``:
        its indices are set to ``inf`` without a warning and it is marked
        in :attr:`BatchIndices.uncertified`, a conservative decision for a
        search loop (such a design is never reported as feasible; every
        reported optimum must be re-evaluated with ``"exact"``, e.g. by
        :func:`iwmlib.indices.evaluate`). This mode also skips the
        coefficient-rounding check (:attr:`BatchIndices.ill_conditioned`
        is then all False).

    Examples
    --------
    >>> ev = BatchEvaluator(layouts={"strut": "I-1"})
    >>> ev.parameter_names
    ('strut.c',)
    >>> round(float(ev(np.array([[5000.0]])).J1[0]), 5)
    1.47332
    """

    def __init__(
        self,
        model: LumpedModel | None = None,
        layouts: Mapping[str, str | Network] | None = None,
        road: Road | None = None,
        base: Design | None = None,
        jm_omega: np.ndarray | None = None,
        with_jm_h2: bool = False,
        fallback: str = "exact",
        with_ride: bool = False,
    ) -> None:
        if fallback not in FALLBACKS:
            raise ValueError(f"unknown fallback {fallback!r}; use one of {', '.join(FALLBACKS)}")
        self.fallback = fallback
        self.model = model or iwm_model()
        self.road = road or Road()
        self.base = base or Design()
        self.with_jm_h2 = with_jm_h2
        self.with_ride = with_ride
        layouts = dict(layouts or {})
        for slot in layouts:
            if slot not in SLOTS:
                raise ValueError(f"unknown absorber location {slot!r}; known: {', '.join(SLOTS)}")
            if slot not in self.model.slots:
                raise ValueError(f"model {self.model.name!r} has no absorber slot {slot!r}")
        self.layout_names: dict[str, str] = {}
        self.trees: dict[str, Network] = {}
        # what names a slot's tree in a cache key: a named layout by its name (its tree is that name's),
        # so that the key of every evaluation hashes a string, not the tree
        self._tree_keys: dict[str, str | Network] = {}
        for slot, lay in layouts.items():
            if isinstance(lay, str):
                self.layout_names[slot], self.trees[slot] = lay, layout_tree(lay)  # a named layout, or "biquadratic"
            else:
                self.layout_names[slot], self.trees[slot] = "custom", lay
            self._tree_keys[slot] = lay
        self.parameter_names: tuple[str, ...] = tuple(
            f"{slot}.{sym}" for slot in SLOTS if slot in self.trees for sym in symbols(self.trees[slot])
        )
        # element trees (springs, dampers, inerters, each symbol once) are checked as one array
        self._checked_at_once = all(monomial_maps(tree) is not None for tree in self.trees.values())
        self._removable = {slot: removable_symbols(tree) for slot, tree in self.trees.items()}
        self._removable_columns = np.array(
            [name.split(".")[1] in self._removable[name.split(".")[0]] for name in self.parameter_names], dtype=bool
        )
        self._biquadratic_columns = [
            np.array([self.parameter_names.index(f"{slot}.{sym}") for sym in BIQUADRATIC_SYMBOLS])
            for slot, tree in self.trees.items()
            if isinstance(tree, Biquadratic)
        ]
        in_biquadratic = {int(i) for columns in self._biquadratic_columns for i in columns}
        self._element_columns = np.array([i for i in range(len(self.parameter_names)) if i not in in_biquadratic], int)
        self._polys = multilinear_transfer_polynomials(self.model)
        self.has_gap = "gap" in self._polys
        omega = jm_grid() if jm_omega is None else np.asarray(jm_omega, dtype=float)
        self._jm_step = jm_step(omega)
        self._jm_scale = 2.0 * math.pi * self.road.speed * self.road.kappa * self._jm_step  # Jm = sqrt(this * sum)
        self._jm_omega = omega
        self._omega_ref = float(max(omega.max(), 1.0))
        self._x = (omega / self._omega_ref) ** 2
        self._weights_cache: dict[tuple, Any] = {}  # (weights, key), (names, weights) or None, by key
        self._columns_by_slot: dict[str, list[tuple[str, int]]] = {}
        for col, name in enumerate(self.parameter_names):
            slot, sym = name.split(".")
            self._columns_by_slot.setdefault(slot, []).append((sym, col))
        self._maps: dict[tuple, tuple[np.ndarray, dict[str, slice]]] = {}  # this evaluator's view of _COMBINED
        self._half_factors: dict[int, np.ndarray] = {}  # the Jm sum's scale and sign of each coefficient
        # the search's own case, evaluated by :meth:`_rejecting_chunk`: element trees, no error bounds
        self._rejecting = fallback == "reject" and self._checked_at_once
        self._removable_at = [
            tuple((sym, col) for sym, col in self._columns_by_slot[slot] if sym in self._removable[slot])
            for slot in self.trees
        ]
        self._plans: dict[tuple, tuple] = {}  # zero pattern -> (monomial columns, their counts per slot, maps)

    #: Designs evaluated together; bounds the memory of the work arrays
    #: (the outer product of the slots' features and the polynomials).
    chunk_size = 2048

    # ------------------------------------------------------------------
    def _values_by_slot(self, values) -> tuple[dict[str, dict[str, np.ndarray]], int]:
        """Validated ``{slot: {symbol: 1-D array}}`` and the batch size."""
        out: dict[str, dict[str, np.ndarray]] = {}
        if isinstance(values, Mapping):
            unknown = sorted(set(values) - set(self.trees))
            if unknown:
                raise ValueError(
                    f"values given for {unknown[0]!r}, which is not a variable location of this evaluator "
                    f"(variable: {', '.join(self.trees) or 'none'})"
                )
            for slot in self.trees:
                if slot not in values:
                    raise ValueError(f"missing values for absorber location {slot!r}")
                out[slot] = dict(values[slot])
                for sym, v in out[slot].items():
                    if np.ndim(v) > 1:
                        raise ValueError(f"values of {slot}.{sym} must be a scalar or a 1-D array")
        else:
            arr = np.asarray(values, dtype=float)
            if arr.ndim == 1:
                arr = arr[None, :]
            if arr.ndim != 2 or arr.shape[1] != len(self.parameter_names):
                raise ValueError(
                    f"expected an array of shape (N, {len(self.parameter_names)}) with columns {self.parameter_names}"
                )
            out = self._column_views(arr)
            if self._checked_at_once and self._valid_columns(arr):  # else the checks below say what is wrong
                return out, len(arr)
        for slot, vals in out.items():
            checked = Absorber(self.layout_names[slot], self.trees[slot], vals).values  # validates
            out[slot] = {sym: np.atleast_1d(np.asarray(v, dtype=float)) for sym, v in checked.items()}
        sizes = {len(v) for vals in out.values() for v in vals.values()} - {1}
        if len(sizes) > 1:
            raise ValueError(f"element value arrays have different lengths: {sorted(sizes)}")
        count = sizes.pop() if sizes else 1
        for vals in out.values():
            for sym in vals:
                vals[sym] = np.broadcast_to(vals[sym], (count,))
        return out, count

    def admissible(self, values: np.ndarray) -> np.ndarray:
        """Which rows of an (N, P) array of element values are designs this evaluator accepts.

        The same rules as :class:`~iwmlib.networks.Absorber` applies to one
        design, row by row and without raising: every element value finite
        and within :data:`~iwmlib.quantities.ELEMENT_RANGE` (a removable
        parallel spring may be 0), and a biquadratic admittance with
        finite, non-negative coefficients, neither polynomial all zero, and
        positive real. A search evaluates only the admissible rows of a
        batch and scores the others as infeasible (a point of its box may
        map to no absorber at all: a biquadratic with a2 = a0 = e = 0 is
        Y = 0).

        Parameters
        ----------
        values : ndarray, shape (N, P)
            Columns in the order of :attr:`parameter_names`: stiffness
            [N/m], damping [N s/m], inertance [kg] (or biquadratic
            coefficients, SI units).

        Returns
        -------
        ndarray of bool, shape (N,)

        Examples
        --------
        >>> ev = BatchEvaluator(layouts={"strut": "biquadratic"})
        >>> ev.admissible(np.array([[0, 5000, 0, 0, 1, 0], [0, 0, 0, 0, 1, 0]])).tolist()
        [True, False]
        """
        arr = np.atleast_2d(np.asarray(values, dtype=float))
        if arr.ndim != 2 or arr.shape[1] != len(self.parameter_names):
            raise ValueError(
                f"expected an array of shape (N, {len(self.parameter_names)}) with columns {self.parameter_names}"
            )
        low, high = ELEMENT_RANGE
        elements = arr[:, self._element_columns]
        with np.errstate(invalid="ignore"):
            inside = (elements >= low) & (elements <= high)
        ok = (inside | (self._removable_columns[self._element_columns] & (elements == 0.0))).all(axis=1)
        for columns in self._biquadratic_columns:  # a2, a1, a0, d2, d1, d0 of each biquadratic slot
            num, den = arr[:, columns[:3]], arr[:, columns[3:]]
            ok &= is_positive_real_biquadratic(num, den) & biquadratic_in_range(num, den)
        return ok

    def admissible_pattern(self, values: np.ndarray) -> tuple[np.ndarray, bool]:
        """:meth:`admissible` of each row, and whether every row is 0 in the same columns (a search's check).

        Parameters
        ----------
        values : ndarray, shape (N, P)
            Element values as for :meth:`admissible`.

        Returns
        -------
        admissible : ndarray of bool, shape (N,)
        one_pattern : bool
            The rows share their zero entries, so they can be evaluated as one batch.
        """
        arr = np.atleast_2d(np.asarray(values, dtype=float))
        if not self._biquadratic_columns and arr.ndim == 2 and arr.shape[1] == len(self.parameter_names):
            low, high = ELEMENT_RANGE  # element trees: one compiled pass
            ok, one = _kernels().admissible_elements(np.ascontiguousarray(arr), low, high, self._removable_columns)
            return ok, bool(one)
        zeros = arr == 0.0
        return self.admissible(arr), bool((zeros == zeros[0]).all())

    def _column_views(self, arr: np.ndarray) -> dict[str, dict[str, np.ndarray]]:
        """``{slot: {symbol: column of arr}}`` of an (N, P) array of element values (views, no copies)."""
        return {slot: {sym: arr[:, col] for sym, col in cols} for slot, cols in self._columns_by_slot.items()}

    def _valid_columns(self, arr: np.ndarray) -> bool:
        """True if every value of an (N, P) array passes the checks of :class:`~iwmlib.networks.Absorber`."""
        low, high = ELEMENT_RANGE
        with np.errstate(invalid="ignore"):
            inside = (arr >= low) & (arr <= high)
            return bool((inside | (self._removable_columns & (arr == 0.0))).all())

    def _slot_features(self, slot: str, by_slot, count: int) -> tuple[np.ndarray, np.ndarray, tuple]:
        """Features of one slot's network and the fixed map to its v = [Q, P] coefficients.

        u = s Y(s) = P/Q. For a variable slot whose tree is multilinear the
        features are the monomials of its element values and the map is
        fixed (:func:`iwmlib.networks.monomial_maps`, with the powers of s
        that P = s p and Q share cancelled); for a fixed slot the feature
        is 1 and the map its coefficients; otherwise (a custom tree with a
        repeated symbol) the features are the coefficients themselves.

        Returns
        -------
        features : ndarray, shape (N, F)
        weights : ndarray, shape (F, 2 L)
            Q in the first L columns, P in the last L (zero-padded).
        key : tuple
            Identifies ``weights`` (for the cache of combined maps).
        """
        if slot not in by_slot:
            cached_base = self._weights_cache.get((slot, "base"))
            if cached_base is None:
                p, q = self.base[slot].rational()
                weights = _pq_weights(np.atleast_2d(p), np.atleast_2d(q))
                cached_base = self._weights_cache[(slot, "base")] = (weights, (slot, "base", weights.tobytes()))
            return np.ones((count, 1)), *cached_base
        values = by_slot[slot]
        tree = self.trees[slot]
        zeros = frozenset(sym for sym in self._removable[slot] if not values[sym].any())
        key = (slot, self._tree_keys[slot], zeros)
        cached = self._weights_cache.get(key, _MISSING)
        if cached is _MISSING:
            maps = monomial_maps(tree, zeros)
            cached = self._weights_cache[key] = None if maps is None else (maps[0], _pq_weights(maps[1], maps[2]))
        if cached is not None:
            names, weights = cached
            return monomials(names, values, (count,)), weights, key
        p, q = rational(tree, values)  # a custom tree with a repeated symbol: its coefficients are the features
        features = _pq_weights(np.broadcast_to(p, (count, p.shape[-1])), np.broadcast_to(q, (count, q.shape[-1])))
        width = features.shape[-1]
        return features, np.eye(width), (slot, "direct", width)

    def polynomials(self, values) -> dict[str, np.ndarray]:
        """Ascending coefficients of D(s) and each output's N(s), shape (N, .).

        ``values`` as for :meth:`__call__`. Outputs are from road velocity
        [m/s] to body acceleration [m/s^2], tyre force [N] and gap [m].
        """
        return self._polynomials(*self._values_by_slot(values))

    def _polynomials(self, by_slot, count: int, errors: bool = False) -> dict[str, np.ndarray]:
        """D and the N (see :meth:`polynomials`); with ``errors``, also
        ``name + "_error"``: bounds on the rounding error of every
        coefficient, COEFFICIENT_ROUNDING times the sum of the magnitudes
        of the terms that form it."""
        parts = [self._slot_features(slot, by_slot, count) for slot in self._polys["slots"]]
        keys = tuple(part[2] for part in parts)
        maps = [self._combined_map(keys, parts, None)]
        if self.with_ride:
            maps.append(self._combined_map(keys, parts, _RIDE_OUTPUTS))
        outer = parts[0][0]
        out = {}
        with np.errstate(over="ignore", invalid="ignore"):  # a design beyond float range is decided exactly
            for features, _, _ in parts[1:]:
                outer = (outer[:, :, None] * features[:, None, :]).reshape(count, -1)
            for combined, columns in maps:
                flat = outer @ combined
                for name, cols in columns.items():
                    out[name] = poly.trim(flat[:, cols])  # also zero for every design: a direct slot's padding
                if errors:
                    bound = COEFFICIENT_ROUNDING * (np.abs(outer) @ np.abs(combined))
                    for name, cols in columns.items():
                        out[name + "_error"] = bound[:, cols][:, : out[name].shape[-1]]
        return out

    def _combined_map(self, keys: tuple, parts: list, names: tuple[str, ...] | None):
        """The combined map of the slots' weights ``parts`` for ``names``, shared through :data:`_COMBINED`."""
        found = self._maps.get((keys, names))
        if found is not None:
            return found
        key = (self.model, keys, names)
        if key not in _COMBINED:
            if len(_COMBINED) >= _COMBINED_SIZE:
                _COMBINED.pop(next(iter(_COMBINED)))
            _COMBINED[key] = self._combined(tuple(part[1] for part in parts), names)
        if len(self._maps) >= _COMBINED_SIZE:
            self._maps.clear()
        found = self._maps[(keys, names)] = _COMBINED[key]
        return found

    def _combined(
        self, weights: tuple[np.ndarray, ...], names: tuple[str, ...] | None = None
    ) -> tuple[np.ndarray, dict[str, slice]]:
        """The map from the outer product of the slots' features to every output coefficient.

        The product of the slots' weight matrices (Kronecker) with the
        trilinear map of :func:`_combine_tensor` (of the outputs ``names``);
        the columns of each output end at its last coefficient that is not
        structurally zero.
        """
        tensor, columns = _combine_tensor(self.model, tuple(w.shape[-1] // 2 for w in weights), names)
        kron = weights[0]
        for w in weights[1:]:
            kron = np.kron(kron, w)
        combined = kron @ tensor
        widths = {name: poly.trim(combined[:, cols]).shape[-1] for name, cols in columns.items()}
        return combined, {name: slice(cols.start, cols.start + widths[name]) for name, cols in columns.items()}

    def __call__(self, values, noted: list[Warning] | None = None) -> BatchIndices:
        """Indices of the batch.

        Parameters
        ----------
        values : ndarray of shape (N, P) or mapping
            Either columns in the order of :attr:`parameter_names`, or
            ``{slot: {symbol: array}}``; stiffness [N/m], damping [N s/m],
            inertance [kg].
        noted : list, optional
            Where the warnings of this call (:class:`IllConditionedWarning`,
            ``RuntimeWarning``) are appended, as warning instances, instead
            of being raised: kept as data, they do not depend on the
            process's warning filters (a study's run stores them,
            :func:`iwmlib.studies.run_study`).

        Returns
        -------
        BatchIndices
            A design that is not asymptotically stable (exact Routh test)
            gets ``inf``, with a ``RuntimeWarning``.
        """
        if self._rejecting and not isinstance(values, Mapping):
            arr = np.asarray(values, dtype=float)
            arr = arr[None, :] if arr.ndim == 1 else arr
            if arr.ndim == 2 and arr.shape[1] == len(self.parameter_names) and len(arr) <= self.chunk_size:
                if self._valid_columns(arr):  # else the checks of _values_by_slot say what is wrong
                    return self._rejecting_chunk(arr, noted)
        by_slot, count = self._values_by_slot(values)
        keys = ["J1", "J3"] + (["Jm"] if self.has_gap else []) + (["Jm_H2"] if self.has_gap and self.with_jm_h2 else [])
        keys += ["J1_Wk", "J2"] if self.with_ride else []
        keys += ["uncertified", "ill_conditioned", "error_bound"]
        if count <= self.chunk_size:
            result = self._evaluate_chunk(by_slot, count)
        else:
            result = {key: np.empty(count) for key in keys}
            for start in range(0, count, self.chunk_size):
                rows = slice(start, min(count, start + self.chunk_size))
                chunk = {slot: {sym: v[rows] for sym, v in vals.items()} for slot, vals in by_slot.items()}
                for key, arr in self._evaluate_chunk(chunk, rows.stop - rows.start).items():
                    result[key][rows] = arr
        uncertified = result.pop("uncertified").astype(bool)
        ill = result.pop("ill_conditioned").astype(bool)
        error_bound = result.pop("error_bound")
        uncertain = ~np.isfinite(np.column_stack(list(result.values()))).all(axis=1) & ~uncertified
        if uncertain.any():
            self._resolve(np.flatnonzero(uncertain), by_slot, result, noted)
        if ill.any():
            bound = float(np.max(error_bound[ill]))
            message = (
                f"{int(ill.sum())} design(s) with a mode so lightly damped that the rounding of their polynomial "
                f"coefficients may change J1, J3 or Jm_H2 by more than {ILL_CONDITIONED_RTOL:g} (relative; "
                f"by at most {bound:.1e}): see BatchIndices.ill_conditioned"
            )
            warn_or_note(IllConditionedWarning(message, int(ill.sum()), bound), noted, stacklevel=3)
        return _batch_indices(
            result,
            uncertified=uncertified if self.fallback == "reject" else None,
            ill_conditioned=ill,
            error_bound=error_bound if self.fallback == "exact" else None,
        )

    def evaluate_admissible(self, values: np.ndarray, noted: list[Warning] | None = None) -> BatchIndices:
        """Indices of an (N, P) array of element values whose rows are all :meth:`admissible` and share
        their zeros: as :meth:`__call__`, without checking the values again (a search's call).

        Parameters
        ----------
        values : ndarray, shape (N, P)
            Rows that :meth:`admissible` accepts, all with the same zero
            entries (element values [N/m, N s/m, kg], as there).
        noted : list, optional
            As for :meth:`__call__`.

        Returns
        -------
        BatchIndices
        """
        if self._rejecting and len(values) <= self.chunk_size:
            return self._rejecting_chunk(np.asarray(values, dtype=float), noted)
        return self(values, noted)

    def _plan(self, arr: np.ndarray) -> tuple:
        """The monomial columns of each slot and the combined map for the zero pattern of ``arr``'s rows.

        Made once per pattern of removed parallel springs (by
        :meth:`_slot_features` and :meth:`_combined_map`, so the map is the
        one the general path uses): the columns of ``arr`` whose products
        are the slots' features, slot after slot, how many each slot has
        (0: a fixed slot, whose feature is 1), and the maps with their
        columns (the ride outputs' second, with ``with_ride``).
        """
        zeros = tuple(
            frozenset(sym for sym, col in removable if not arr[:, col].any()) for removable in self._removable_at
        )
        plan = self._plans.get(zeros)
        if plan is None:
            slots = self._polys["slots"]
            parts = [self._slot_features(slot, self._column_views(arr), len(arr)) for slot in slots]
            keys = tuple(part[2] for part in parts)
            maps = [self._combined_map(keys, parts, None)]
            if self.with_ride:
                maps.append(self._combined_map(keys, parts, _RIDE_OUTPUTS))
            features: list[int] = []
            counts: list[int] = []
            for slot, key in zip(slots, keys):  # a variable slot's key names its monomials in the weights cache
                names: tuple[str, ...] = self._weights_cache[key][0] if slot in self.trees else ()
                column_of = dict(self._columns_by_slot.get(slot, ()))
                features += [column_of[name] for name in names]
                counts.append(len(names))
            plan = (
                np.array(features, dtype=np.int64),
                np.array(counts, dtype=np.int64),
                tuple(maps),
                self._fused_inputs(maps[0][1]),
            )
            self._plans[zeros] = plan
        return plan

    def _fused_inputs(self, columns: Mapping[str, slice]) -> tuple[np.ndarray, np.ndarray] | None:
        """The blocks of the outputs in the combined map and the Jm factors of each width, for
        :func:`~iwmlib.indices.kernels.search_indices`; None where it does not apply (the ride
        indices, or a model without the gap)."""
        if self.with_ride or tuple(columns) != ("den", "acceleration", "tyre_force", "gap"):
            return None
        blocks = np.array([[cols.start, cols.stop] for cols in columns.values()], dtype=np.int64)
        size = int((blocks[:, 1] - blocks[:, 0]).max()) + 1
        factors = np.zeros((size, size))
        for width in range(1, size):
            factors[width, :width] = self._factors(width)
        return blocks, factors

    def _factors(self, width: int) -> np.ndarray:
        """The Jm sum's factor of each of ``width`` coefficients: w_ref to its power, and the sign of j^2."""
        factors = self._half_factors.get(width)
        if factors is None:  # s = w_ref * sigma, and the signs of j^2 of the even and odd parts
            powers = poly.scale(np.ones(width), self._omega_ref)
            signs = (-1.0) ** (np.arange(width) // 2)
            factors = self._half_factors[width] = powers * signs
        return factors

    def _rejecting_chunk(self, arr: np.ndarray, noted: list[Warning] | None = None) -> BatchIndices:
        """The indices of valid element values ``arr`` (N, P), N at most :attr:`chunk_size`, for ``"reject"``.

        The search's evaluation, with the arithmetic of :meth:`_polynomials`
        and :meth:`_evaluate_chunk` step for step (the same products, maps,
        solves and sum, so the same bits) and none of their general cases:
        only element trees, no error bounds. A design the float route cannot
        certify is set to ``inf`` and marked uncertified; one left open (a
        non-positive H2 norm) goes to the exact route, as in :meth:`__call__`.
        """
        count = len(arr)
        features, counts, maps, fused = self._plan(arr)
        outer = _kernels().outer_monomials(arr, features, counts)  # the monomials of each slot, multiplied out
        if fused is not None:  # J1, J3, Jm (and Jm_H2): what follows, in one compiled call
            with np.errstate(over="ignore", invalid="ignore"):
                flat = outer @ maps[0][0]
            values, uncertified, improper, open_rows = _kernels().search_indices(
                flat,
                fused[0],
                3 if self.with_jm_h2 else 2,
                fused[1],
                self._x,
                self.road.h2_scale,
                self._jm_scale,
                CONVERGED_RTOL,
            )
            if improper:  # cannot happen for passive networks
                raise ArithmeticError("a transfer function is not strictly proper")
            result = {"J1": values[0], "J3": values[1], "Jm": values[2]}
            if self.with_jm_h2:
                result["Jm_H2"] = values[3]
            if open_rows:
                return self._checked_chunk(arr, result, uncertified, noted)
            return _batch_indices(result, uncertified=uncertified, ill_conditioned=np.zeros(count, dtype=bool))
        polys: dict[str, np.ndarray] = {}
        with np.errstate(over="ignore", invalid="ignore"):  # a design beyond float range is decided exactly
            for combined, columns in maps:
                flat = outer @ combined
                polys.update((name, poly.trim(flat[:, cols])) for name, cols in columns.items())
        den = polys["den"]
        n = den.shape[1] - 1
        outputs = ["acceleration", "tyre_force"] + (["gap"] if (self.has_gap and self.with_jm_h2) else [])
        outputs += ["deflection"] if self.with_ride else []
        num = np.zeros((count, len(outputs), n))
        for i, name in enumerate(outputs):
            c = polys[name]
            if c.shape[-1] > n and c[:, n:].any():  # cannot happen for passive networks
                raise ArithmeticError(f"{name} transfer function is not strictly proper")
            num[:, i, : min(n, c.shape[-1])] = c[:, :n]
        with np.errstate(all="ignore"):
            h2 = cast(np.ndarray, h2_squared(num, den))
            if self.with_ride:  # J1_Wk: (N_acc Wn) / (D Wd), the weighting's own poles added
                h2 = np.concatenate([h2, self._weighted(polys, den, False)[0]], axis=1)
            certified = routh_stable(den)
            uncertified = ~certified | np.isnan(h2).any(axis=1)
            certified[uncertified] = False
            h2[uncertified] = np.inf
        result = self._named_indices(h2, certified, polys, den)
        return self._checked_chunk(arr, result, uncertified, noted)

    def _checked_chunk(
        self, arr: np.ndarray, result: dict[str, np.ndarray], uncertified: np.ndarray, noted: list[Warning] | None
    ) -> BatchIndices:
        """The end of :meth:`_rejecting_chunk`: a design left open (not finite, yet certified) goes the exact route."""
        finite = np.ones(len(arr), dtype=bool)
        for value in result.values():
            finite &= np.isfinite(value)
        uncertain = ~finite & ~uncertified
        if uncertain.any():
            self._resolve(np.flatnonzero(uncertain), self._column_views(arr), result, noted)
        return _batch_indices(
            result,
            uncertified=uncertified,
            ill_conditioned=np.zeros(len(arr), dtype=bool),
        )

    def _evaluate_chunk(self, by_slot, count: int) -> dict[str, np.ndarray]:
        """Indices of one chunk; NaN marks a design the fast path leaves open."""
        check = self.fallback == "exact"
        polys = self._polynomials(by_slot, count, errors=check)
        den = polys["den"]
        n = den.shape[1] - 1
        outputs = ["acceleration", "tyre_force"] + (["gap"] if (self.has_gap and self.with_jm_h2) else [])
        outputs += ["deflection"] if self.with_ride else []
        num = np.zeros((count, len(outputs), n))
        num_error = np.zeros((count, len(outputs), n))
        for i, name in enumerate(outputs):
            if polys[name][:, n:].any():  # cannot happen for passive networks
                raise ArithmeticError(f"{name} transfer function is not strictly proper")
            c = polys[name][:, :n]
            num[:, i, : c.shape[-1]] = c
            if check:
                num_error[:, i, : c.shape[-1]] = polys[name + "_error"][:, :n]
        with np.errstate(all="ignore"):
            if check:
                h2, rel = h2_squared(num, den, num_error, polys["den_error"])
            else:
                h2, rel = h2_squared(num, den), np.zeros((count, len(outputs)))
            if self.with_ride:  # J1_Wk: (N_acc Wn) / (D Wd), the weighting's own poles added
                h2_w, rel_w, num_w, den_w = self._weighted(polys, den, check)
                h2, rel = np.concatenate([h2, h2_w], axis=1), np.concatenate([rel, rel_w], axis=1)
            certified = routh_stable(den)
            open_rows = np.flatnonzero(~certified | np.isnan(h2).any(axis=1))
            uncertified = np.zeros(count, dtype=bool)
            if self.fallback == "reject":
                certified[open_rows] = False
                uncertified[open_rows] = True
                h2[open_rows] = np.inf
            else:  # nearly undamped modes: decide stability, and solve, exactly for these coefficients
                for r in open_rows:  # (coefficients beyond float range: the exact route only)
                    finite = np.all(np.isfinite(den[r])) and np.all(np.isfinite(num[r]))
                    certified[r] = finite and is_hurwitz(den[r])
                    if certified[r]:
                        h2[r, : len(outputs)] = h2_squared_exact(num[r], den[r])
                        if self.with_ride:
                            h2[r, -1] = h2_squared_exact(num_w[r], den_w[r])[0]
                    else:  # rounded coefficients may be unstable where the design is not: the exact route decides
                        h2[r] = rel[r] = np.nan
            if check:  # J = sqrt(h2): half the relative error of h2
                bound = np.where(certified, 0.5 * rel.max(axis=1), np.nan) if rel.shape[1] else np.zeros(count)
                ill = certified & (bound > ILL_CONDITIONED_RTOL)
            else:  # no error bound computed ("reject"): rel is 0, no design is ill-conditioned
                bound, ill = np.where(certified, 0.0, np.nan), np.zeros(count, dtype=bool)
        out = self._named_indices(h2, certified, polys, den)
        out["uncertified"] = uncertified
        out["ill_conditioned"] = ill
        out["error_bound"] = bound
        return out

    def _named_indices(
        self, h2: np.ndarray, certified: np.ndarray, polys: dict, den: np.ndarray
    ) -> dict[str, np.ndarray]:
        """The indices from the squared H2 norms ``h2`` (N, outputs) and the Eq. 6 sum, by name.

        J1 [m/s^2], J3 [N], and as computed Jm and Jm_H2 [m], J2 [m] and
        J1_Wk [m/s^2]. A certified design with a non-positive norm gets NaN
        (left to the exact route; ``h2`` is changed in place); Jm is inf
        where a design is not certified.
        """
        with np.errstate(all="ignore"):
            h2[certified & (h2 <= 0).any(axis=1)] = np.nan  # -> the exact route
            indices = self.road.h2_scale * np.sqrt(h2)
        out = {"J1": indices[:, 0], "J3": indices[:, 1]}
        if self.has_gap:
            out["Jm"] = np.where(certified, self._jm(polys["gap"], den), np.inf)
            if self.with_jm_h2:
                out["Jm_H2"] = indices[:, 2]
        if self.with_ride:
            out["J2"], out["J1_Wk"] = indices[:, -2], indices[:, -1]
        return out

    def _weighted(self, polys: dict, den: np.ndarray, check: bool) -> tuple[np.ndarray, ...]:
        """Squared H2 norm of the Wk-weighted body acceleration per design: (h2, relative error bound), (N, 1),
        and its numerator (N, 1, m) and denominator (N, n + 1).

        N_acc Wn / (D Wd): the fixed weighting (:func:`iwmlib.weighting.wk_polynomials`)
        multiplies numerator and denominator; the error bounds of N_acc and
        D carry over through the products (plus their own rounding).
        """
        wn, wd = (np.asarray(c, dtype=float) for c in wk_polynomials())
        den_w = poly.mul(den, wd)
        acc = polys["acceleration"]
        num_w = np.zeros((len(den), 1, den_w.shape[1] - 1))
        product = poly.mul(acc, wn)[:, : num_w.shape[-1]]
        num_w[:, 0, : product.shape[-1]] = product
        if not check:
            h2 = cast(np.ndarray, h2_squared(num_w, den_w))  # without error bounds: the array alone
            return h2, np.zeros((len(den), 1)), num_w, den_w
        rounding = COEFFICIENT_ROUNDING
        den_err = poly.mul(polys["den_error"], np.abs(wd)) + rounding * poly.mul(np.abs(den), np.abs(wd))
        acc_err = poly.mul(polys["acceleration_error"], np.abs(wn)) + rounding * poly.mul(np.abs(acc), np.abs(wn))
        num_err = np.zeros_like(num_w)
        num_err[:, 0, : min(acc_err.shape[-1], num_w.shape[-1])] = acc_err[:, : num_w.shape[-1]]
        h2, rel = h2_squared(num_w, den_w, num_err, den_err[:, : den_w.shape[-1]])
        return h2, rel, num_w, den_w

    def _jm(self, num: np.ndarray, den: np.ndarray) -> np.ndarray:
        """The paper's Eq. 6 sum for every design of the batch [m].

        N(j w) and D(j w) are evaluated through their even and odd parts,
        polynomials in x = (w / w_ref)^2 on [0, 1], by Horner's rule in a
        compiled loop over designs and blocks of grid points
        (:func:`iwmlib.indices.kernels.jm_sums`). Forming
        |N(j w)|^2 and |D(j w)|^2 as polynomials in x instead would square
        the condition number of the evaluation near a lightly damped mode
        (measured: Jm off by up to 3e-5 on random inerter designs, against
        1e-11 this way).
        """
        halves = [_kernels().scaled_halves(c, self._factors(c.shape[-1])) for c in (num, den)]
        total = _kernels().jm_sums(*halves, self._x)
        return np.sqrt(self._jm_scale * total)

    def _resolve(
        self, rows: np.ndarray, by_slot, result: dict[str, np.ndarray], noted: list[Warning] | None = None
    ) -> None:
        """Decide the designs left open by the exact route, and warn about unstable ones (inf).

        These are the designs whose rounded coefficients an exact Routh test
        calls unstable, or whose H2 system the float solve could not handle.
        The exact route (:mod:`iwmlib.indices.exact`) forms each one's
        transfer functions in rational arithmetic from its element values,
        so its stability verdict is that of the design itself, not of its
        rounded coefficients (a passive design such a test calls unstable is
        stable here). Slow (up to a second for a design of a drawn vehicle),
        and rare.
        """
        unstable = []
        for r in rows:
            absorbers = {
                slot: Absorber(self.layout_names[slot], self.trees[slot], {sym: float(v[r]) for sym, v in vals.items()})
                for slot, vals in by_slot.items()
            }
            res, stable = exact_indices(self.base.replace(**absorbers), self.model, self.road, self._jm_omega)
            for key, arr in result.items():
                arr[r] = getattr(res, key)
            if not stable:
                unstable.append(r)
        if unstable:
            message = f"{len(unstable)} design(s) not asymptotically stable: indices set to inf"
            warn_or_note(RuntimeWarning(message), noted, stacklevel=4)

"""Indices of one design: :func:`evaluate`, the entry point of :mod:`iwmlib.indices`."""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..model import Design, LumpedModel, iwm_model
from ..road import Road
from .batch import BatchEvaluator
from .definitions import Indices, StateSpaceAccuracyWarning, warn_or_note
from .exact import exact_indices
from .statespace import state_space_report

__all__ = ["evaluate", "default_indices", "METHODS"]

#: Routes of :func:`evaluate`.
METHODS: tuple[str, ...] = ("polynomial", "exact", "state-space")


#: The warning of an unstable design.
_UNSTABLE = "design is not asymptotically stable: indices are infinite"


def evaluate(
    design: Design | None = None,
    model: LumpedModel | None = None,
    road: Road | None = None,
    jm_omega: np.ndarray | None = None,
    method: str = "polynomial",
    noted: list[Warning] | None = None,
) -> Indices:
    """Indices of one design, in closed form (no quadrature).

    Parameters
    ----------
    design : Design, optional
        Absorbers; the paper's benchmark by default.
    model : LumpedModel, optional
        Vehicle model; the five-mass IWM model with the reconstructed
        Table 1 by default.
    road : Road, optional
        Speed [m/s] and roughness [m^3/cycle]; 60 km/h and 5e-7 by default.
    jm_omega : ndarray, optional
        Frequencies of the Jm sum [rad/s], uniformly spaced; the paper's
        grid (:func:`jm_grid`) by default.
    method : {"polynomial", "exact", "state-space"}
        ``"polynomial"`` (default): the rational transfer functions of
        :mod:`iwmlib.indices.batch`, H2 norms in closed form (compiled,
        fast, accurate to ~1e-15).
        ``"exact"``: the same transfer functions formed and reduced in
        rational arithmetic, stability and H2 norms decided exactly
        (:mod:`iwmlib.indices.exact`; milliseconds, no compiled code; the
        arbiter where a float route cannot decide).
        ``"state-space"``: Lyapunov equation for the H2 norms and a dense
        frequency response for Jm; an independent second method, less
        accurate on stiff designs. It checks itself
        (:func:`iwmlib.indices.statespace.state_space_report`); where it
        cannot vouch for its numbers, this warns with
        :class:`StateSpaceAccuracyWarning` and returns the polynomial
        route's (exact) value instead, so a cross-check then agrees by
        construction.
    noted : list, optional
        Where this evaluation's warnings are appended (warning instances)
        instead of being raised: as data, they do not depend on the
        process's warning filters or on other threads (a study keeps them
        with its stored run).

    Returns
    -------
    Indices
        A design that is not asymptotically stable gets ``inf`` for every
        index, with a ``RuntimeWarning``.

    Examples
    --------
    The paper's benchmark design (Eq. 7) by the exact route:

    >>> indices = evaluate(method="exact")
    >>> f"J1 = {indices.J1:.4f} m/s^2, J3 = {indices.J3:.2f} N, Jm = {indices.Jm:.4e} m"
    'J1 = 1.4733 m/s^2, J3 = 928.54 N, Jm = 2.2649e-06 m'
    """
    design = design or Design()
    model = model or iwm_model()
    road = road or Road()
    batch = [slot for slot in model.slots if design[slot].is_batch]
    if batch:
        raise ValueError(
            f"evaluate takes one design, but the {batch[0]} has arrays of values; use iwmlib.indices.batch"
        )
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r}; use one of: {', '.join(METHODS)}")
    if method == "exact":
        indices, stable = exact_indices(design, model, road, jm_omega)
        if not stable:
            warn_or_note(RuntimeWarning(_UNSTABLE), noted, stacklevel=3)
        return indices
    if method == "state-space":
        report = state_space_report(design, model, road, jm_omega)
        if report.reliable:
            if np.isinf(report.indices.J1):
                warn_or_note(RuntimeWarning(_UNSTABLE), noted, stacklevel=3)
            return report.indices
        message = (
            f"the state-space route cannot vouch for this design ({report.reason}); "
            "returning the exact value of the polynomial route instead"
        )
        warn_or_note(StateSpaceAccuracyWarning(message), noted, stacklevel=3)
    values = {slot: design[slot].values for slot in model.slots}
    res = _evaluator(model, tuple(design[slot].tree for slot in model.slots), road, jm_omega)(values, noted)

    def optional(arr):
        return None if arr is None else float(arr[0])

    return Indices(
        float(res.J1[0]), float(res.J3[0]), optional(res.Jm), optional(res.Jm_H2), optional(res.J1_Wk), optional(res.J2)
    )


def _evaluator(model: LumpedModel, trees: tuple, road: Road, jm_omega: np.ndarray | None) -> BatchEvaluator:
    """A batch evaluator with every slot of ``model`` variable (its trees in slot order), reused per process.

    Building one costs more than evaluating a design with it; a design's
    values are checked on every call, so sharing it changes nothing else.
    """
    if jm_omega is not None:
        return BatchEvaluator(
            model, dict(zip(model.slots, trees)), road, jm_omega=jm_omega, with_jm_h2=True, with_ride=True
        )
    return _shared_evaluator(model, trees, road)


@lru_cache(maxsize=2048)
def _shared_evaluator(model: LumpedModel, trees: tuple, road: Road) -> BatchEvaluator:
    return BatchEvaluator(model, dict(zip(model.slots, trees)), road, with_jm_h2=True, with_ride=True)


def default_indices(model: LumpedModel | None = None, road: Road | None = None) -> Indices:
    """Indices of the benchmark design (paper Eq. 7), computed.

    The benchmark is the default :class:`~iwmlib.model.Design` (a 5000 N s/m
    damper in the strut, 1000 N s/m dampers in both bushes), evaluated by
    the polynomial route of :func:`evaluate`.

    Parameters
    ----------
    model : LumpedModel, optional
        Vehicle model; the five-mass IWM model with the reconstructed
        Table 1 (:func:`~iwmlib.model.iwm_model`) by default.
    road : Road, optional
        Speed [m/s] and roughness [m^3/cycle]; 60 km/h and 5e-7 by default.

    Returns
    -------
    Indices
        J1 [m/s^2], J3 [N], Jm and Jm_H2 [m] (None without a motor), J1_Wk
        [m/s^2] and J2 [m] of the benchmark.
    """
    return evaluate(Design(), model, road)

"""The state-space route: indices of one design from its realisation.

An independent second method (Lyapunov equation for the H2 norms, a dense
frequency response for Jm), used as the optimiser's cross-check and as
the last resort of :mod:`iwmlib.indices.batch`.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from ..model import Design, LumpedModel
from ..realisation import state_space
from ..road import Road
from .definitions import Indices, jm_from_response, jm_grid, jm_step

__all__ = ["state_space_indices"]


def state_space_indices(design: Design, model: LumpedModel, road: Road, jm_omega: np.ndarray | None = None) -> Indices:
    """Indices by the state-space route (see :func:`evaluate`, ``method="state-space"``)."""
    ss = state_space(model, design)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        h2 = ss.h2_squared()
    has_gap = "gap" in ss.outputs
    if any(math.isinf(v) for v in h2.values()):
        warnings.warn("design is not asymptotically stable: indices are infinite", RuntimeWarning, stacklevel=3)
        inf = float("inf")
        return Indices(inf, inf, inf if has_gap else None, inf if has_gap else None)
    scale = road.h2_scale
    J1 = scale * math.sqrt(h2["acceleration"])
    J3 = scale * math.sqrt(h2["tyre_force"])
    if not has_gap:
        return Indices(J1, J3, None, None)
    omega = jm_grid() if jm_omega is None else np.asarray(jm_omega, dtype=float)
    gap = ss.frequency_response(omega)[ss.outputs.index("gap")]
    Jm = jm_from_response(gap, jm_step(omega), road)
    return Indices(J1, J3, Jm, scale * math.sqrt(h2["gap"]))

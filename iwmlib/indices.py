"""Performance indices J1, J3, Jm (paper Eqs. 4-6) and Jm,H2 (Eq. A9).

With road velocity white noise (Appendix B), each index is a norm of the
transfer function from road velocity w = s x0 to an output:

* J1 = 2 pi sqrt(kappa V) ||s T_{x0->x2}||_2, body acceleration [m/s^2];
* J3 = 2 pi sqrt(kappa V) ||(1/s) T_{x0->k1(x1-x0)}||_2, tyre load [N];
* Jm = sqrt(2 pi V kappa dw sum_{w=w1}^{w2} |(1/s) T_{x0->(x33-x32)}(j w)|^2),
  magnetic gap deformation [m], the paper's one-sided Riemann sum over
  0 <= w <= 50 pi rad/s (25 Hz) in steps of 0.1 rad/s, exactly as written;
* Jm,H2 = 2 pi sqrt(kappa V) ||(1/s) T_{x0->(x33-x32)}||_2 [m], the RMS
  gap deformation over the full band (it includes the bearing modes above
  25 Hz). Because the paper's sum for Jm is one-sided (0 <= w, not
  -w2 <= w <= w2), Jm taken over the whole band would be Jm,H2 / sqrt(2),
  and the band-limited RMS of the gap is sqrt(2) Jm.

Here ||F||_2^2 = (1/2 pi) integral |F(j w)|^2 dw over the whole real line.
This module evaluates one design exactly from its state-space realisation
(Lyapunov equation for the H2 norms). :mod:`iwmlib.batch` evaluates many
designs at once by a second, independent method.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import asdict, dataclass

import numpy as np

from .model import Design, LumpedModel, iwm_model, state_space
from .parameters import Road

__all__ = [
    "JM_OMEGA_MIN",
    "JM_OMEGA_MAX",
    "JM_DOMEGA",
    "Indices",
    "jm_grid",
    "jm_step",
    "jm_from_response",
    "evaluate",
    "state_space_indices",
    "default_indices",
]

#: Band and step of the Jm sum (paper Eq. 6) [rad/s].
JM_OMEGA_MIN = 0.0
JM_OMEGA_MAX = 50.0 * math.pi
JM_DOMEGA = 0.1


def jm_grid(omega_min: float = JM_OMEGA_MIN, omega_max: float = JM_OMEGA_MAX, step: float = JM_DOMEGA) -> np.ndarray:
    """Frequencies of the Jm sum, omega_min + i*step <= omega_max [rad/s].

    With the paper's values this is 0, 0.1, ..., 157.0: 1571 points.
    """
    if not (math.isfinite(omega_min) and math.isfinite(omega_max) and math.isfinite(step)):
        raise ValueError("Jm band and step must be finite")
    if step <= 0 or omega_max < omega_min or omega_min < 0:
        raise ValueError(f"need 0 <= omega_min <= omega_max and step > 0, got {omega_min}, {omega_max}, {step}")
    count = int(math.floor((omega_max - omega_min) / step + 1e-9)) + 1
    return omega_min + step * np.arange(count)


@dataclass(frozen=True)
class Indices:
    """The indices of one design.

    Attributes
    ----------
    J1 : float
        RMS body vertical acceleration [m/s^2].
    J3 : float
        RMS tyre dynamic load [N].
    Jm : float or None
        Band-limited RMS magnetic gap deformation, Eq. 6 [m]; None for a
        model without a motor (the quarter car).
    Jm_H2 : float or None
        Full-band RMS gap deformation, Eq. A9 [m]; None without a motor.
    """

    J1: float
    J3: float
    Jm: float | None
    Jm_H2: float | None

    def as_dict(self) -> dict:
        """``{"J1": ..., "J3": ..., "Jm": ..., "Jm_H2": ...}`` in SI units."""
        return asdict(self)


def evaluate(
    design: Design | None = None,
    model: LumpedModel | None = None,
    road: Road | None = None,
    jm_omega: np.ndarray | None = None,
    method: str = "polynomial",
) -> Indices:
    """Exact indices of one design.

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
    method : {"polynomial", "state-space"}
        ``"polynomial"`` (default): the rational transfer functions of
        :mod:`iwmlib.batch`, H2 norms in closed form, the most accurate.
        ``"state-space"``: Lyapunov equation for the H2 norms and a dense
        frequency response for Jm; an independent second method, less
        accurate on stiff designs (see :meth:`StateSpace.h2_squared`).

    Returns
    -------
    Indices
        A design that is not asymptotically stable gets ``inf`` for every
        index, with a ``RuntimeWarning``.
    """
    design = design or Design()
    model = model or iwm_model()
    road = road or Road()
    batch = [slot for slot in model.slots if design[slot].is_batch]
    if batch:
        raise ValueError(f"evaluate takes one design, but the {batch[0]} has arrays of values; use iwmlib.batch")
    if method == "state-space":
        return state_space_indices(design, model, road, jm_omega)
    if method != "polynomial":
        raise ValueError(f"unknown method {method!r}; use 'polynomial' or 'state-space'")
    from .batch import BatchEvaluator  # batch builds on this module

    layouts = {slot: design[slot].tree for slot in model.slots}
    values = {slot: design[slot].values for slot in model.slots}
    res = BatchEvaluator(model, layouts, road, base=design, jm_omega=jm_omega, with_jm_h2=True)(values)
    optional = (lambda arr: None if arr is None else float(arr[0]))
    return Indices(float(res.J1[0]), float(res.J3[0]), optional(res.Jm), optional(res.Jm_H2))


def state_space_indices(
    design: Design, model: LumpedModel, road: Road, jm_omega: np.ndarray | None = None
) -> Indices:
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


def jm_step(omega: np.ndarray) -> float:
    """Spacing of a uniform Jm grid [rad/s] (the paper's 0.1 for one point)."""
    omega = np.asarray(omega, dtype=float)
    if omega.ndim != 1 or len(omega) == 0:
        raise ValueError("the Jm grid must be a non-empty 1-D array of frequencies")
    if not np.all(np.isfinite(omega)) or omega[0] < 0:
        raise ValueError("the Jm grid frequencies must be finite and non-negative")
    if len(omega) == 1:
        return JM_DOMEGA
    steps = np.diff(omega)
    if not np.allclose(steps, steps[0], rtol=1e-9, atol=0.0) or steps[0] <= 0:
        raise ValueError("the Jm grid must be uniformly spaced and increasing")
    return float(steps[0])


def jm_from_response(response: np.ndarray, step: float, road: Road) -> float:
    """Eq. 6 from the gap response at the grid frequencies [m].

    Parameters
    ----------
    response : ndarray
        (1/s) T_{x0 -> gap}(j w) at the grid, i.e. the response to road
        velocity [s].
    step : float
        Grid spacing [rad/s].
    road : Road
    """
    return math.sqrt(2.0 * math.pi * road.speed * road.kappa * step * float(np.sum(np.abs(response) ** 2)))


def default_indices(model: LumpedModel | None = None, road: Road | None = None) -> Indices:
    """Indices of the benchmark design (paper Eq. 7), computed."""
    return evaluate(Design(), model, road)

"""Performance indices J1, J3, Jm (paper Eqs. 4-6) and Jm,H2 (Eq. A9).

With road velocity white noise (Appendix B), each index is a norm of the
transfer function from road velocity w = s x0 to an output:

* ``J1 = 2 pi sqrt(kappa V) ||s T_{x0->x2}||_2``, body acceleration [m/s^2];
* ``J3 = 2 pi sqrt(kappa V) ||(1/s) T_{x0->k1(x1-x0)}||_2``, tyre load [N];
* ``Jm = sqrt(2 pi V kappa dw sum_{w=w1}^{w2} |(1/s) T_{x0->(x33-x32)}(j w)|^2)``,
  magnetic gap deformation [m], the paper's one-sided Riemann sum over
  0 <= w <= 50 pi rad/s (25 Hz) in steps of 0.1 rad/s, exactly as written;
* ``Jm,H2 = 2 pi sqrt(kappa V) ||(1/s) T_{x0->(x33-x32)}||_2`` [m], the RMS
  gap deformation over the full band (it includes the bearing modes above
  25 Hz). Because the paper's sum for Jm is one-sided (0 <= w, not
  -w2 <= w <= w2), Jm taken over the whole band would be Jm,H2 / sqrt(2),
  and the band-limited RMS of the gap is sqrt(2) Jm.

Here ``||F||_2^2 = (1/2 pi) integral |F(j w)|^2 dw`` over the whole real line.
This module holds the definitions (the Jm grid and sum, the result type);
:mod:`iwmlib.indices.batch` (polynomial route) and
:mod:`iwmlib.indices.statespace` (state-space route) compute them, and
:func:`iwmlib.indices.evaluate.evaluate` is the entry point for one design.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import asdict, dataclass

import numpy as np

from ..road import Road

__all__ = [
    "JM_OMEGA_MIN",
    "JM_OMEGA_MAX",
    "JM_DOMEGA",
    "Indices",
    "jm_grid",
    "jm_step",
    "jm_from_response",
    "StateSpaceAccuracyWarning",
    "IllConditionedWarning",
]


def warn_or_note(warning: Warning, noted: list[Warning] | None, stacklevel: int) -> None:
    """Raise ``warning`` (``stacklevel`` as :func:`warnings.warn` counts it from here), or append it to ``noted``."""
    if noted is None:
        warnings.warn(warning, stacklevel=stacklevel)
    else:
        noted.append(warning)


class IllConditionedWarning(RuntimeWarning):
    """Designs whose J1, J3 or Jm_H2 the rounding of their polynomial coefficients may change.

    Issued by :class:`~iwmlib.indices.BatchEvaluator` (and so by
    :func:`~iwmlib.indices.evaluate`) for designs with a mode damped at a
    ratio of about 1e-12: their H2 norms are solved exactly for the float
    coefficients, but those differ from the exact coefficients in the last
    bit, which may move the result by more than
    :data:`~iwmlib.indices.batch.ILL_CONDITIONED_RTOL` (relative).

    Parameters
    ----------
    message : str
        The warning's text.
    count : int, default 1
        Designs of the batch so affected.
    bound : float, default nan
        The largest first-order bound on their relative error [-].

    Attributes
    ----------
    count : int
        Designs of the batch so affected.
    bound : float
        The largest first-order bound on their relative error.
    """

    def __init__(self, message: str, count: int = 1, bound: float = float("nan")) -> None:
        super().__init__(message)
        self.count = int(count)
        self.bound = float(bound)


class StateSpaceAccuracyWarning(RuntimeWarning):
    """The state-space route cannot vouch for its numbers on this design.

    Issued by :func:`iwmlib.indices.state_space_indices` and by
    :func:`iwmlib.indices.evaluate` with ``method="state-space"`` (which then
    returns the exact polynomial-route value instead). A cross-check against
    the state-space route should defer to the polynomial route when it sees
    this warning (or ``StateSpaceReport.reliable`` is False).
    """


#: Band and step of the Jm sum (paper Eq. 6) [rad/s].
JM_OMEGA_MIN = 0.0
JM_OMEGA_MAX = 50.0 * math.pi
JM_DOMEGA = 0.1


def jm_grid(omega_min: float = JM_OMEGA_MIN, omega_max: float = JM_OMEGA_MAX, step: float = JM_DOMEGA) -> np.ndarray:
    """Frequencies of the Jm sum, omega_min + i*step <= omega_max [rad/s].

    With the paper's values this is 0, 0.1, ..., 157.0: 1571 points.

    Parameters
    ----------
    omega_min : float, default JM_OMEGA_MIN
        Lowest frequency of the sum [rad/s]; 0 by default. Must be >= 0.
    omega_max : float, default JM_OMEGA_MAX
        Highest frequency [rad/s], included if it falls on the grid (to
        within 1e-9 of a step); 50 pi (25 Hz) by default.
    step : float, default JM_DOMEGA
        Spacing of the grid [rad/s], > 0; 0.1 by default.

    Returns
    -------
    ndarray
        The grid frequencies [rad/s], increasing.

    Raises
    ------
    ValueError
        A non-finite band or step, ``step <= 0``, ``omega_max < omega_min``
        or ``omega_min < 0``.

    Examples
    --------
    >>> omega = jm_grid()
    >>> len(omega), float(omega[-1])
    (1571, 157.0)
    >>> jm_grid(0.0, 1.0, 0.25).tolist()
    [0.0, 0.25, 0.5, 0.75, 1.0]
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
        Magnetic gap deformation, Eq. 6 [m]: the paper's one-sided sum of
        the gap PSD over 0-25 Hz (the band-limited RMS of the gap is
        sqrt(2) times this); None for a
        model without a motor (the quarter car).
    Jm_H2 : float or None
        Full-band RMS gap deformation, Eq. A9 [m]; None without a motor.
    J1_Wk : float or None
        RMS body acceleration weighted by ISO 2631-1 Wk [m/s^2] (ride
        comfort as ride engineers report it); None where not computed.
    J2 : float or None
        RMS strut deflection, body minus hub displacement [m] (the
        suspension working space); None where not computed.
    """

    J1: float
    J3: float
    Jm: float | None
    Jm_H2: float | None
    J1_Wk: float | None = None
    J2: float | None = None

    def as_dict(self) -> dict:
        """``{"J1": ..., "J3": ..., "Jm": ..., "Jm_H2": ...}`` in SI units."""
        return asdict(self)


def jm_step(omega: np.ndarray) -> float:
    """Spacing of a uniform Jm grid [rad/s] (the paper's 0.1 for one point).

    Parameters
    ----------
    omega : array_like
        Frequencies of the grid [rad/s]: 1-D, non-empty, finite,
        non-negative, increasing and uniformly spaced (relative tolerance
        1e-9).

    Returns
    -------
    float
        The spacing [rad/s]; :data:`JM_DOMEGA` (0.1) for a single frequency.

    Raises
    ------
    ValueError
        A grid that is not as described above.

    Examples
    --------
    >>> jm_step(jm_grid(0.0, 10.0, 0.5))
    0.5
    >>> jm_step([3.0])
    0.1
    """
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

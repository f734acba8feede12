"""Biquadratic admittances: the positive-real test, the excess over its edge, the coefficient range, and the
checks of a biquadratic absorber's coefficients.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from .elements import BIQUADRATIC_SYMBOLS

__all__ = [
    "PR_RTOL",
    "is_positive_real_biquadratic",
    "biquadratic_excess",
]


#: Relative tolerance of the positive-real test of a biquadratic, against
#: a2 d0 + a0 d2: sixteen units of rounding (2**-52 each). The layouts lie on
#: the boundary of the positive-real set, where the rounding of their
#: converted coefficients may put the two sides of the test a few units
#: apart; anything farther out is refused.
PR_RTOL = 16 * 2.0**-52


def is_positive_real_biquadratic(num: object, den: object, rtol: float = PR_RTOL) -> np.ndarray:
    """Whether (a2 s^2 + a1 s + a0)/(d2 s^2 + d1 s + d0) is positive real.

    With all coefficients finite and >= 0, neither polynomial all zero, the
    biquadratic is positive real if and only if
    (sqrt(a2 d0) - sqrt(a0 d2))^2 <= a1 d1 (tested with a relative
    tolerance ``rtol`` of a2 d0 + a0 d2, :data:`PR_RTOL`: the rounding of a
    boundary case, nothing more; numerator and denominator are each scaled
    by a power of two first, so any finite coefficients can be tested).

    Parameters
    ----------
    num, den : array_like, shape (..., 3)
        Numerator [a2, a1, a0] and denominator [d2, d1, d0], descending
        powers of s; leading axes a batch.
    rtol : float
        Tolerance of the inequality (relative).

    Returns
    -------
    ndarray of bool
        One verdict per biquadratic of the batch.
    """
    num = np.asarray(num, dtype=float)
    den = np.asarray(den, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        finite = np.all(np.isfinite(num), axis=-1) & np.all(np.isfinite(den), axis=-1)
        signs = np.all(num >= 0.0, axis=-1) & np.all(den >= 0.0, axis=-1)
        nonzero = np.any(num > 0.0, axis=-1) & np.any(den > 0.0, axis=-1)
        num, den = (_unit_scale(np.where(np.isfinite(x), np.abs(x), 0.0)) for x in (num, den))
        a2, a1, a0 = np.moveaxis(num, -1, 0)
        d2, d1, d0 = np.moveaxis(den, -1, 0)
        gap = (np.sqrt(a2 * d0) - np.sqrt(a0 * d2)) ** 2 - a1 * d1
        ok = gap <= rtol * (a2 * d0 + a0 * d2)
    return finite & signs & nonzero & ok


def biquadratic_excess(num: object, den: object) -> np.ndarray:
    """The excess e = a1 d1 - (sqrt(a2 d0) - sqrt(a0 d2))^2 of a biquadratic over the positive-real edge.

    For non-negative coefficients (neither polynomial all zero) e >= 0 is the
    condition of :func:`is_positive_real_biquadratic` (there tested with a
    tolerance and after scaling): e > 0 inside the passive set, e = 0 on its
    edge. With d1 = 1 its unit is that of a1 (N s/m for an admittance).

    Parameters
    ----------
    num, den : array_like, shape (..., 3)
        Numerator [a2, a1, a0] and denominator [d2, d1, d0] (non-negative), descending powers of s; leading
        axes a batch.

    Returns
    -------
    ndarray
        One excess per biquadratic of the batch (units of a1 d1).

    Examples
    --------
    A damper c = 800 N s/m in parallel with an inerter and a spring, Y = (b s^2 + c s + k)/s, has e = c;
    a spring in series with a damper and an inerter in parallel (III-3) lies on the edge:

    >>> float(biquadratic_excess([50.0, 800.0, 2e4], [0.0, 1.0, 0.0]))
    800.0
    >>> k, c, b = 2e4, 800.0, 50.0
    >>> float(biquadratic_excess([0.0, k * b / c, k], [b / c, 1.0, k / c]))
    0.0
    """
    num = np.asarray(num, dtype=float)
    den = np.asarray(den, dtype=float)
    a2, a1, a0 = num[..., 0], num[..., 1], num[..., 2]
    d2, d1, d0 = den[..., 0], den[..., 1], den[..., 2]
    return a1 * d1 - (np.sqrt(a2 * d0) - np.sqrt(a0 * d2)) ** 2


#: Largest coefficient of a biquadratic, scaled so that d1 = 1 (or d2 = 1, or d0 = 1, the first that is
#: nonzero): that of the layouts' coefficients over :data:`~iwmlib.quantities.ELEMENT_RANGE` (products
#: and ratios of two element values, up to 1e30), the range in which the evaluation is tested. (Small
#: coefficients are harmless: at worst they vanish against the others.)
BIQUADRATIC_MAX = 1e30


def biquadratic_in_range(num: object, den: object) -> np.ndarray:
    """Whether every coefficient is at most :data:`BIQUADRATIC_MAX` (d1 = 1 scale); one verdict per row."""
    num = np.asarray(num, dtype=float)
    den = np.asarray(den, dtype=float)
    d2, d1, d0 = np.moveaxis(den, -1, 0)
    scale = np.where(d1 > 0.0, d1, np.where(d2 > 0.0, d2, d0))
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        scaled = np.concatenate([num, den], axis=-1) / scale[..., None]
        return np.all(scaled <= BIQUADRATIC_MAX, axis=-1)


def _unit_scale(coefficients: np.ndarray) -> np.ndarray:
    """Coefficients (..., 3) scaled by a power of two so that the largest is in [1, 2) (exact; 0 stays 0).

    The positive-real test is homogeneous in the numerator and in the
    denominator, so this changes its verdict for no input, and keeps its
    products from overflowing (coefficients up to 1e308).
    """
    largest = np.max(coefficients, axis=-1, keepdims=True)
    _, exponent = np.frexp(np.where(largest > 0.0, largest, 1.0))
    return np.ldexp(coefficients, 1 - exponent)


def _validated_biquadratic(values: Mapping[str, object]) -> dict:
    """Coefficients of a biquadratic absorber, checked (one-line ``ValueError`` otherwise)."""
    unknown = sorted(set(values) - set(BIQUADRATIC_SYMBOLS))
    if unknown:
        raise ValueError(f"a biquadratic admittance has no coefficient {unknown[0]!r} (its coefficients: a2 ... d0)")
    missing = [sym for sym in BIQUADRATIC_SYMBOLS if sym not in values]
    if missing:
        raise ValueError(f"a biquadratic admittance needs a value for {missing[0]!r}")
    arrays = {}
    for sym in BIQUADRATIC_SYMBOLS:
        value = values[sym]
        if isinstance(value, (str, bytes, bool, np.bool_)):
            raise ValueError(f"biquadratic coefficient {sym} must be a number, got {value!r}")
        try:
            arr = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            raise ValueError(f"biquadratic coefficient {sym} must be a number, got {value!r}") from None
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"biquadratic coefficient {sym} must be finite, got {value!r}")
        if not np.all(arr >= 0.0):
            raise ValueError(f"biquadratic coefficient {sym} must be non-negative, got {value!r}")
        if arr.ndim > 0 and np.any(arr == 0.0) and not np.all(arr == 0.0):
            raise ValueError(f"biquadratic coefficient {sym} is 0 for some designs of a batch and not for others")
        arrays[sym] = arr
    batch = np.broadcast_shapes(*(a.shape for a in arrays.values()))
    num = np.stack([np.broadcast_to(arrays[sym], batch) for sym in ("a2", "a1", "a0")], axis=-1)
    den = np.stack([np.broadcast_to(arrays[sym], batch) for sym in ("d2", "d1", "d0")], axis=-1)
    if not np.all(np.any(num > 0.0, axis=-1)):
        raise ValueError("the numerator a2 s^2 + a1 s + a0 of a biquadratic admittance is all zero")
    if not np.all(np.any(den > 0.0, axis=-1)):
        raise ValueError("the denominator d2 s^2 + d1 s + d0 of a biquadratic admittance is all zero")
    ok = is_positive_real_biquadratic(num, den)
    if np.all(ok) and not np.all(biquadratic_in_range(num, den)):
        raise ValueError(
            f"a coefficient of the biquadratic admittance, scaled to d1 = 1, is above {BIQUADRATIC_MAX:g} "
            "(the largest of the layouts' coefficients, up to which the evaluation is tested)"
        )
    if not np.all(ok):
        bad = np.flatnonzero(~np.atleast_1d(ok))[0]
        (a2, a1, a0), (d2, d1, d0) = np.reshape(num, (-1, 3))[bad], np.reshape(den, (-1, 3))[bad]
        raise ValueError(
            "biquadratic admittance is not positive real (not a passive network): "
            f"(sqrt(a2 d0) - sqrt(a0 d2))^2 = {(np.sqrt(a2 * d0) - np.sqrt(a0 * d2)) ** 2:.12g}"
            f" > a1 d1 = {a1 * d1:.12g}"
        )
    return {sym: float(a) if a.ndim == 0 else a for sym, a in arrays.items()}

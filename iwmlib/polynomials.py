"""Batched polynomial arithmetic on coefficient arrays.

Coefficients are in *ascending* powers along the last axis (``a[..., i]``
multiplies ``s**i``); leading axes are a batch of designs. Exact (rational
arithmetic) counterparts for one-off precomputation live in
:mod:`iwmlib.indices.rational`.
"""

from __future__ import annotations

import numpy as np

__all__ = ["mul", "add", "scale", "trim", "cancel_common_s", "mirror"]


def mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Product of two batched polynomials (broadcast over the batch axes)."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    batch = np.broadcast_shapes(a.shape[:-1], b.shape[:-1])
    out = np.zeros(batch + (a.shape[-1] + b.shape[-1] - 1,))
    for i in range(a.shape[-1]):
        out[..., i : i + b.shape[-1]] += a[..., i, None] * b
    return out


def add(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Sum of two batched polynomials of possibly different degree."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    n = max(a.shape[-1], b.shape[-1])
    batch = np.broadcast_shapes(a.shape[:-1], b.shape[:-1])
    out = np.zeros(batch + (n,))
    out[..., : a.shape[-1]] += a
    out[..., : b.shape[-1]] += b
    return out


def scale(a: np.ndarray, factor: float) -> np.ndarray:
    """Substitute s -> factor * s: coefficient i is multiplied by factor**i."""
    a = np.asarray(a, dtype=float)
    return a * np.asarray(factor, dtype=float)[..., None] ** np.arange(a.shape[-1])


def trim(a: np.ndarray) -> np.ndarray:
    """Drop the highest coefficients that are 0 for every polynomial of the batch (at least one is kept)."""
    while a.shape[-1] > 1 and not a[..., -1].any():
        a = a[..., :-1]
    return a


def cancel_common_s(p: np.ndarray, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Cancel powers of s common to p and q, and drop all-zero leading terms.

    Only factors that are *structurally* zero (exactly 0 for every design of
    the batch) are removed, so the result does not depend on a tolerance.
    """
    while p.shape[-1] > 1 and q.shape[-1] > 1 and not p[..., 0].any() and not q[..., 0].any():
        p, q = p[..., 1:], q[..., 1:]
    return trim(p), trim(q)


def mirror(a: np.ndarray) -> np.ndarray:
    """Coefficients of a(-s)."""
    a = np.asarray(a, dtype=float)
    return a * (-1.0) ** np.arange(a.shape[-1])

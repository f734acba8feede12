"""Compiled inner loops of the batch evaluator (Numba).

Two loops dominate the search's evaluation of a design, and numpy can only
do them as many passes over temporary arrays: the paper's 1571-point Jm
sum and the small linear solve behind each H2 norm. Here each is a loop
over designs, compiled once by Numba (and cached on disk beside this
module, or wherever ``NUMBA_CACHE_DIR`` points), whose work arrays stay in
the processor's first-level cache.

Both follow the formulation of :mod:`iwmlib.indices.batch` (see there for
the method). Where a residual must be formed more precisely than in double
precision, these use error-free transformations (an exact product by fused
multiply-add and Knuth's exact sum: the ``Dot2`` scheme of Ogita, Rump and
Oishi 2005), which are as precise as twice the working precision on every
platform.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from llvmlite import ir
from numba import types
from numba.extending import intrinsic

__all__ = [
    "jm_sums",
    "h2_solve",
    "routh_stable",
    "outer_monomials",
    "scaled_halves",
    "search_indices",
    "admissible_elements",
]

#: Floating-point flags of the Jm loop: reassociation and contraction
#: (fused multiply-add), so the loops over grid points vectorise. No
#: assumption about NaN or inf, which carry meaning here. The H2 solve is
#: compiled without them: its exact transformations need strict rounding.
_FASTMATH = {"reassoc", "contract", "nsz", "arcp"}

#: Relative size of a refinement correction at which the H2 solve stops
#: refining: a correction this small shows the solution already accurate to
#: about this, far inside the convergence test of the caller.
_SETTLED = 1e-14

#: Grid points evaluated together (their accumulators stay in L1 cache).
_BLOCK = 128


@numba.njit(cache=True, fastmath=_FASTMATH, nogil=True, error_model="numpy")
def jm_sums(num: np.ndarray, den: np.ndarray, x: np.ndarray) -> np.ndarray:  # pragma: no cover - compiled
    """Sum over the grid of ``|N(jw)|^2 / |D(jw)|^2`` for each design.

    Parameters
    ----------
    num, den : ndarray, shape (N, 2, T)
        Ascending coefficients, in x, of the even and the odd part of N
        (and of D), signs of j^2 applied, so that
        N(jw) = E(x) + j sqrt(x) O(x).
    x : ndarray, shape (K,)
        Grid, (w / w_ref)^2 [-].

    Returns
    -------
    ndarray, shape (N,)
        sum_k (E_N^2 + x O_N^2) / (E_D^2 + x O_D^2) at x_k.

    Notes
    -----
    Horner's rule, run for a block of grid points at a time so that the
    loop over the points vectorises.
    """
    count = num.shape[0]
    points = x.shape[0]
    out = np.empty(count)
    num_sq = np.empty(_BLOCK)
    den_sq = np.empty(_BLOCK)
    even = np.empty(_BLOCK)
    odd = np.empty(_BLOCK)
    for d in range(count):
        total = 0.0
        for k0 in range(0, points, _BLOCK):
            width = min(_BLOCK, points - k0)
            xs = x[k0 : k0 + width]
            _squared_modulus(num[d], xs, even, odd, num_sq)
            _squared_modulus(den[d], xs, even, odd, den_sq)
            for k in range(width):
                num_sq[k] /= den_sq[k]
            block = 0.0
            for k in range(width):
                block += num_sq[k]
            total += block
        out[d] = total
    return out


@numba.njit(cache=True, fastmath=_FASTMATH, inline="always", error_model="numpy")
def _squared_modulus(c: np.ndarray, xs: np.ndarray, even: np.ndarray, odd: np.ndarray, out: np.ndarray) -> None:
    """out[k] = E(x_k)^2 + x_k O(x_k)^2 for the even and odd parts c[0], c[1]."""  # pragma: no cover
    terms = c.shape[1]
    width = xs.shape[0]
    c0 = c[0, terms - 1]
    c1 = c[1, terms - 1]
    for k in range(width):
        even[k] = c0
        odd[k] = c1
    for i in range(terms - 2, -1, -1):
        c0 = c[0, i]
        c1 = c[1, i]
        for k in range(width):
            xk = xs[k]
            even[k] = even[k] * xk + c0
            odd[k] = odd[k] * xk + c1
    for k in range(width):
        out[k] = even[k] * even[k] + xs[k] * odd[k] * odd[k]


# --------------------------------------------------------------------------
# error-free transformations


@intrinsic
def _fma(typingctx, a, b, c):  # pragma: no cover - compiled
    """a * b + c rounded once (LLVM's fma intrinsic)."""
    sig = types.float64(types.float64, types.float64, types.float64)

    def codegen(context, builder, signature, args):
        double = ir.DoubleType()
        fn = builder.module.declare_intrinsic("llvm.fma", [double], ir.FunctionType(double, [double] * 3))
        return builder.call(fn, args)

    return sig, codegen


@numba.njit(cache=True, inline="always", error_model="numpy")
def _two_sum(a: float, b: float) -> tuple[float, float]:  # pragma: no cover - compiled
    """s, e with s = fl(a + b) and s + e = a + b exactly (Knuth)."""
    s = a + b
    v = s - a
    return s, (a - (s - v)) + (b - v)


@numba.njit(cache=True, inline="always", error_model="numpy")
def _two_prod(a: float, b: float) -> tuple[float, float]:  # pragma: no cover - compiled
    """p, e with p = fl(a b) and p + e = a b exactly."""
    p = a * b
    return p, _fma(a, b, -p)  # type: ignore[call-arg]  # numba intrinsic: numba passes typingctx


@numba.njit(cache=True, inline="always", error_model="numpy")
def _pow2(v: float) -> float:  # pragma: no cover - compiled
    """Nearest power of two to v > 0 (1 for 0, inf or NaN)."""
    if v > 0.0 and v < math.inf:
        return 2.0 ** round(math.log2(v))
    return 1.0


@numba.njit(cache=True, inline="always", error_model="numpy")
def _lu_solve(lu: np.ndarray, piv: np.ndarray, v: np.ndarray) -> None:  # pragma: no cover - compiled
    """Overwrite v with the solution of (P L U) z = v."""
    n = v.shape[0]
    for j in range(n):
        p = piv[j]
        if p != j:
            t = v[j]
            v[j] = v[p]
            v[p] = t
    for m in range(n):
        s = v[m]
        for j in range(m):
            s -= lu[m, j] * v[j]
        v[m] = s
    for m in range(n - 1, -1, -1):
        s = v[m]
        for j in range(m + 1, n):
            s -= lu[m, j] * v[j]
        v[m] = s / lu[m, m]


@numba.njit(cache=True, inline="always", error_model="numpy")
def _lu_solve_transposed(lu: np.ndarray, piv: np.ndarray, v: np.ndarray) -> None:  # pragma: no cover - compiled
    """Overwrite v with the solution of (P L U)^T z = v."""
    n = v.shape[0]
    for m in range(n):  # U^T
        s = v[m]
        for j in range(m):
            s -= lu[j, m] * v[j]
        v[m] = s / lu[m, m]
    for m in range(n - 1, -1, -1):  # L^T (unit diagonal)
        s = v[m]
        for j in range(m + 1, n):
            s -= lu[j, m] * v[j]
        v[m] = s
    for j in range(n - 1, -1, -1):  # P^T
        p = piv[j]
        if p != j:
            t = v[j]
            v[j] = v[p]
            v[p] = t


@numba.njit(cache=True, nogil=True, error_model="numpy")
def h2_solve(
    den: np.ndarray, num: np.ndarray, den_error: np.ndarray, num_error: np.ndarray, steps: int = 2
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # pragma: no cover - compiled
    """Squared H2 norms ``(1/2pi) int |num/den|^2 dw`` by the spectral split.

    For each design: s is scaled by w0, the power of two nearest to the
    geometric mean of the pole magnitudes, and the coefficients normalised
    by a power of two (both exact); then M y = r is solved for the
    coefficients of X in N(s)N(-s) = D(s)X(-s) + D(-s)X(s), with
    M[m, j] = 2 (-1)^j a_{2m-j}, its rows and columns equilibrated by
    powers of two (exact). r is formed exactly (as an unevaluated sum of
    two doubles), the solve is by LU with partial pivoting, and each
    refinement step forms its residual r - M y to twice the working
    precision. The result is y_{n-1}/a_n, scaled back.

    Parameters
    ----------
    den : ndarray, shape (N, n+1)
        Ascending denominator coefficients (Hurwitz).
    num : ndarray, shape (N, p, m), m <= n
        Ascending numerator coefficients of p outputs.
    den_error, num_error : ndarray
        Bounds on the absolute errors of the coefficients (shapes as
        ``den`` and ``num``), or empty arrays of shape (0, .) and (0, ., .)
        to skip the error bound.
    steps : int
        Refinement steps.

    Returns
    -------
    h2 : ndarray, shape (N, p)
        Squared norms [unit of num/den squared times rad/s]; NaN for a
        singular system.
    change : ndarray, shape (N, p)
        ``|last correction of y_{n-1}| / |y_{n-1}|``: ~1e-16 where the
        refinement has converged, large for a system too ill-conditioned
        to solve in double precision (inf for a singular one).
    relative_error : ndarray, shape (N, p)
        With error bounds given: a first-order bound on the relative error
        of h2 caused by the coefficients' errors, sum over the coefficients
        of ``|d h2 / d coefficient|`` times its error bound, divided by h2 (by
        the adjoint lam = M^-T e_{n-1}); zeros without them.
    """
    count, n1 = den.shape
    n = n1 - 1
    outputs = num.shape[1]
    m_len = num.shape[2]
    h2 = np.empty((count, outputs))
    change = np.empty((count, outputs))
    rel = np.zeros((count, outputs))
    bound = den_error.shape[0] == count and num_error.shape[0] == count
    lam = np.empty(n)
    a = np.empty(n1)
    b = np.empty(m_len)
    mat = np.empty((n, n))
    lu = np.empty((n, n))
    piv = np.empty(n, dtype=np.int64)
    r_hi = np.empty(n)
    r_lo = np.empty(n)
    y = np.empty(n)
    work = np.empty(n)
    row = np.empty(n)
    col = np.empty(n)
    for d in range(count):
        ratio = abs(den[d, 0] / den[d, n]) ** (1.0 / n) if den[d, n] != 0.0 else 1.0
        w0 = _pow2(ratio)
        scale = 1.0
        big = 0.0
        for i in range(n1):
            a[i] = den[d, i] * scale
            big = max(big, abs(a[i]))
            scale *= w0
        norm = _pow2(big)
        for i in range(n1):
            a[i] /= norm
        # the matrix, equilibrated by rows, then by columns
        for m in range(n):
            big = 0.0
            for j in range(n):
                kk = 2 * m - j
                v = 0.0
                if 0 <= kk <= n:
                    v = 2.0 * a[kk] if j % 2 == 0 else -2.0 * a[kk]
                mat[m, j] = v
                big = max(big, abs(v))
            row[m] = _pow2(big)
            for j in range(n):
                mat[m, j] /= row[m]
        for j in range(n):
            big = 0.0
            for m in range(n):
                big = max(big, abs(mat[m, j]))
            col[j] = _pow2(big)
            for m in range(n):
                mat[m, j] /= col[j]
        # LU with partial pivoting
        singular = False
        for m in range(n):
            for j in range(n):
                lu[m, j] = mat[m, j]
        for j in range(n):
            p = j
            big = abs(lu[j, j])
            for m in range(j + 1, n):
                if abs(lu[m, j]) > big:
                    big = abs(lu[m, j])
                    p = m
            piv[j] = p
            if not (big > 0.0 and big < math.inf):
                singular = True
                break
            if p != j:
                for q in range(n):
                    t = lu[j, q]
                    lu[j, q] = lu[p, q]
                    lu[p, q] = t
            inv = 1.0 / lu[j, j]
            for m in range(j + 1, n):
                f = lu[m, j] * inv
                lu[m, j] = f
                if f != 0.0:
                    for q in range(j + 1, n):
                        lu[m, q] -= f * lu[j, q]
        for o in range(outputs):
            if singular:
                h2[d, o] = math.nan
                change[d, o] = math.inf
                continue
            scale = 1.0
            for i in range(m_len):
                b[i] = num[d, o, i] * scale / norm
                scale *= w0
            # r: coefficient of s^{2m} of B(s) B(-s), row-scaled (exact scalings)
            for m in range(n):
                hi = 0.0
                lo = 0.0
                for i in range(max(0, 2 * m - m_len + 1), min(2 * m, m_len - 1) + 1):
                    ph, pl = _two_prod(b[i], b[2 * m - i])
                    if (2 * m - i) % 2 == 1:
                        ph, pl = -ph, -pl
                    hi, e = _two_sum(hi, ph)
                    lo += pl + e
                r_hi[m], r_lo[m] = _two_sum(hi / row[m], lo / row[m])
            for m in range(n):
                work[m] = r_hi[m]
            _lu_solve(lu, piv, work)
            for m in range(n):
                y[m] = work[m]
            last = math.inf
            for step in range(steps):
                if step > 0 and last <= _SETTLED * abs(y[n - 1]):
                    break  # the first correction was at rounding level: nothing left to refine
                for m in range(n):  # r - M y, to twice the working precision
                    hi = r_hi[m]
                    lo = r_lo[m]
                    for j in range(max(0, 2 * m - n), min(n - 1, 2 * m) + 1):
                        ph, pl = _two_prod(-mat[m, j], y[j])
                        hi, e = _two_sum(hi, ph)
                        lo += pl + e
                    work[m] = hi + lo
                _lu_solve(lu, piv, work)
                for m in range(n):
                    y[m] += work[m]
                last = abs(work[n - 1])
            finite = True
            for m in range(n):
                finite = finite and math.isfinite(y[m])
            if finite and y[n - 1] != 0.0:
                h2[d, o] = y[n - 1] / col[n - 1] / a[n] * w0
                change[d, o] = last / abs(y[n - 1])
                if bound:
                    rel[d, o] = _relative_error(
                        lu, piv, mat, row, col, a, b, y, lam, w0, norm, den_error[d], num_error[d, o]
                    )
            elif finite:
                h2[d, o] = 0.0
                change[d, o] = math.inf
            else:
                h2[d, o] = math.nan
                change[d, o] = math.inf
    return h2, change, rel


@numba.njit(cache=True, error_model="numpy")
def _relative_error(lu, piv, mat, row, col, a, b, y, lam, w0, norm, den_error, num_error):  # pragma: no cover
    """First-order relative error of y_{n-1} / a_n from the coefficient errors.

    |dy_{n-1}| <= |lam|^T (|dM| |y| + |dr|) with lam = M^-T e_{n-1}, the
    errors scaled exactly as the coefficients were.
    """
    n = y.shape[0]
    m_len = b.shape[0]
    for m in range(n):
        lam[m] = 0.0
    lam[n - 1] = 1.0
    _lu_solve_transposed(lu, piv, lam)
    dy = 0.0
    for m in range(n):
        s = 0.0
        for j in range(max(0, 2 * m - n), min(n - 1, 2 * m) + 1):
            s += 2.0 * den_error[2 * m - j] * w0 ** (2 * m - j) / norm / row[m] / col[j] * abs(y[j])
        for i in range(max(0, 2 * m - m_len + 1), min(2 * m, m_len - 1) + 1):
            s += 2.0 * abs(b[i]) * num_error[2 * m - i] * w0 ** (2 * m - i) / norm / row[m]
        dy += abs(lam[m]) * s
    return dy / abs(y[n - 1]) + den_error[n] * w0**n / norm / abs(a[n])


@numba.njit(cache=True, nogil=True, error_model="numpy")
def routh_stable(den: np.ndarray) -> np.ndarray:  # pragma: no cover - compiled
    """True where the first column of the Routh array of ``den`` is clearly positive.

    Parameters
    ----------
    den : ndarray, shape (N, n+1)
        Ascending coefficients, leading one non-zero.

    Returns
    -------
    ndarray of bool, shape (N,)
        False also where a pivot is not above 1e-14 times the entry above
        it (a borderline design, left to the exact test).
    """
    count, n1 = den.shape
    n = n1 - 1
    width = n // 2 + 1
    out = np.empty(count, dtype=np.bool_)
    r0 = np.empty(width)
    r1 = np.empty(width)
    for d in range(count):
        sign = 1.0 if den[d, n] > 0.0 else -1.0
        big = 0.0
        for i in range(n1):
            big = max(big, abs(den[d, i]))
        for i in range(width):
            r0[i] = 0.0
            r1[i] = 0.0
        for i in range(n1):  # descending coefficients, leading one positive
            v = den[d, n - i] * sign / big
            if i % 2 == 0:
                r0[i // 2] = v
            else:
                r1[i // 2] = v
        ok = r0[0] > 0.0
        for _ in range(n):
            if not ok:
                break
            pivot = r1[0]
            ok = pivot > 1e-14 * abs(r0[0])
            if not ok:
                break
            f = r0[0] / pivot
            for i in range(width - 1):
                t = r0[i + 1] - f * r1[i + 1]
                r0[i] = r1[i]
                r1[i] = t
            r0[width - 1] = r1[width - 1]
            r1[width - 1] = 0.0
        if ok:
            for i in range(width):
                ok = ok and math.isfinite(r0[i]) and math.isfinite(r1[i])
        out[d] = ok
    return out


@numba.njit(cache=True, nogil=True, error_model="numpy")
def outer_monomials(values: np.ndarray, columns: np.ndarray, counts: np.ndarray) -> np.ndarray:  # pragma: no cover
    """The outer product of the slots' monomials of element values, for each design.

    Parameters
    ----------
    values : ndarray, shape (N, P)
        Element values [N/m, N s/m, kg].
    columns : ndarray of int, shape (sum(counts),)
        The columns of ``values`` whose products are each slot's monomials,
        slot after slot.
    counts : ndarray of int, shape (S,)
        How many columns each slot has (0: a fixed slot, whose one feature is 1).

    Returns
    -------
    ndarray, shape (N, prod(2 ** counts))
        Row by row what :func:`iwmlib.networks.monomials` of each slot and
        their outer product (first slot slowest) give: the same products,
        each rounded once, in the same order, so the same bits.
    """
    count = values.shape[0]
    width = 1
    largest = 0
    for k in counts:
        width *= 1 << k
        largest = max(largest, k)
    out = np.empty((count, width))
    features = np.empty(1 << largest)
    for d in range(count):
        out[d, 0] = 1.0
        filled = 1
        start = 0
        for k in counts:
            size = 1 << k
            features[0] = 1.0
            for e in range(k):  # entry m + 2^e is entry m times the value of element e
                value = values[d, columns[start + e]]
                half = 1 << e
                for m in range(half):
                    features[half + m] = features[m] * value
            start += k
            for a in range(filled - 1, -1, -1):  # in place, from the top: entry a * size + b is a's times b's
                base = out[d, a]
                for b in range(size - 1, -1, -1):
                    out[d, a * size + b] = base * features[b]
            filled *= size
    return out


@numba.njit(cache=True, nogil=True, error_model="numpy")
def scaled_halves(coefficients: np.ndarray, factors: np.ndarray) -> np.ndarray:  # pragma: no cover - compiled
    """The even and the odd part of each polynomial, each coefficient times its factor.

    Parameters
    ----------
    coefficients : ndarray, shape (N, W)
        Ascending coefficients.
    factors : ndarray, shape (W,)
        Factor of each coefficient (a power of the frequency scale and the sign of j^2).

    Returns
    -------
    ndarray, shape (N, 2, (W + 1) // 2)
        ``[:, 0]`` the even coefficients times their factors, ``[:, 1]`` the
        odd ones (zero-padded): the input of :func:`jm_sums`.
    """
    count, width = coefficients.shape
    out = np.zeros((count, 2, (width + 1) // 2))
    for d in range(count):
        for i in range(width):
            out[d, i % 2, i // 2] = coefficients[d, i] * factors[i]
    return out


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _width(flat: np.ndarray, start: int, stop: int) -> int:  # pragma: no cover - compiled
    """The columns of ``flat[:, start:stop]`` up to the last one not 0 for every row (at least one): ``poly.trim``."""
    width = stop - start
    while width > 1:
        for d in range(flat.shape[0]):
            if flat[d, start + width - 1] != 0.0:  # NaN counts as not 0, as in ``ndarray.any``
                return width
        width -= 1
    return width


@numba.njit(cache=True, nogil=True, error_model="numpy")
def search_indices(
    flat: np.ndarray,
    blocks: np.ndarray,
    h2_outputs: int,
    factors: np.ndarray,
    x: np.ndarray,
    h2_scale: float,
    jm_scale: float,
    converged: float,
) -> tuple[np.ndarray, np.ndarray, int, int]:  # pragma: no cover - compiled
    """J1, J3, Jm (and Jm,H2) of a batch from its polynomials' coefficients, in one call.

    The search's evaluation after the product with the combined map
    (:meth:`iwmlib.indices.batch.BatchEvaluator._rejecting_chunk`), step
    for step with the same loops (:func:`h2_solve`, :func:`routh_stable`,
    :func:`scaled_halves`, :func:`jm_sums`) and the same scalar operations
    in the same order, so the same bits: only the work of numpy between
    them (trimming, masks, square roots) is done here, at no call's cost.

    Parameters
    ----------
    flat : ndarray, shape (N, C)
        Ascending coefficients of D, the body acceleration's, the tyre
        force's and the gap's numerator, side by side.
    blocks : ndarray of int, shape (4, 2)
        Start and stop columns of each of the four in ``flat``.
    h2_outputs : int
        2: the H2 norms of the acceleration and the tyre force; 3: also the gap's (Jm,H2).
    factors : ndarray, shape (W, W)
        Row w: the Jm sum's factor of each of w coefficients (``BatchEvaluator._jm``).
    x : ndarray, shape (K,)
        The Jm grid, (w / w_ref)^2 [-].
    h2_scale : float
        ``Road.h2_scale``: an index is h2_scale times an H2 norm.
    jm_scale : float
        2 pi v kappa dw: Jm is the square root of jm_scale times the sum.
    converged : float
        Largest last correction of a converged H2 solve (relative).

    Returns
    -------
    indices : ndarray, shape (4, N)
        J1 [m/s^2], J3 [N], Jm [m], Jm,H2 [m] (NaN unless ``h2_outputs`` is
        3); inf where a design is not certified, NaN where a certified
        design has a non-positive squared norm (left to the exact route).
    uncertified : ndarray of bool, shape (N,)
        Not certified stable by the float Routh test, or an H2 solve that did not converge.
    improper : int
        1 if an output is not strictly proper (cannot happen for passive networks), else 0.
    open_rows : int
        How many certified designs have an index that is not finite (for the exact route).
    """
    count = flat.shape[0]
    widths = np.empty(4, dtype=np.int64)
    for b in range(4):
        widths[b] = _width(flat, blocks[b, 0], blocks[b, 1])
    n = widths[0] - 1
    den = np.empty((count, n + 1))
    for d in range(count):
        for i in range(n + 1):
            den[d, i] = flat[d, blocks[0, 0] + i]
    num = np.zeros((count, h2_outputs, n))
    improper = 0
    for o in range(h2_outputs):
        start, width = blocks[o + 1, 0], widths[o + 1]
        for d in range(count):
            for i in range(width):
                if i < n:
                    num[d, o, i] = flat[d, start + i]
                elif flat[d, start + i] != 0.0:
                    improper = 1
    out = np.empty((4, count))
    uncertified = np.empty(count, dtype=np.bool_)
    if improper:
        return out, uncertified, improper, 0
    h2, change, _ = h2_solve(den, num, np.empty((0, n + 1)), np.empty((0, h2_outputs, n)))
    certified = routh_stable(den)
    gap = flat[:, blocks[3, 0] : blocks[3, 0] + widths[3]]
    halves_num = scaled_halves(gap, factors[widths[3], : widths[3]])
    halves_den = scaled_halves(den, factors[n + 1, : n + 1])
    total = jm_sums(halves_num, halves_den, x)
    for d in range(count):
        bad = not certified[d]
        for o in range(h2_outputs):
            if not change[d, o] <= converged:
                h2[d, o] = np.nan
            if math.isnan(h2[d, o]):
                bad = True
        uncertified[d] = bad
        nonpositive = False
        for o in range(h2_outputs):
            if bad:
                h2[d, o] = np.inf
            elif h2[d, o] <= 0.0:
                nonpositive = True
        for o in range(h2_outputs):
            value = np.nan if nonpositive else h2[d, o]
            out[o if o < 2 else 3, d] = h2_scale * math.sqrt(value)
        if h2_outputs < 3:
            out[3, d] = np.nan
        out[2, d] = np.inf if bad else math.sqrt(jm_scale * total[d])
    open_rows = 0
    for d in range(count):
        if not uncertified[d]:
            for o in range(4 if h2_outputs > 2 else 3):
                if not math.isfinite(out[o, d]):
                    open_rows += 1
                    break
    return out, uncertified, 0, open_rows


@numba.njit(cache=True, nogil=True, error_model="numpy")
def admissible_elements(
    values: np.ndarray, low: float, high: float, removable: np.ndarray
) -> tuple[np.ndarray, bool]:  # pragma: no cover - compiled
    """Which rows of element values are admissible, and whether all rows have the same zero entries.

    Parameters
    ----------
    values : ndarray, shape (N, P)
        Element values [N/m, N s/m, kg] (element trees only: no biquadratic columns).
    low, high : float
        :data:`~iwmlib.quantities.ELEMENT_RANGE`.
    removable : ndarray of bool, shape (P,)
        The columns that may be 0 (a removable parallel spring).

    Returns
    -------
    admissible : ndarray of bool, shape (N,)
        Every value of the row within [low, high], or 0 in a removable column
        (NaN is not): :meth:`iwmlib.indices.BatchEvaluator.admissible`.
    one_pattern : bool
        Every row is 0 in the same columns.
    """
    count, width = values.shape
    ok = np.empty(count, dtype=np.bool_)
    one_pattern = True
    for d in range(count):
        row_ok = True
        for j in range(width):
            v = values[d, j]
            if not (low <= v <= high or (removable[j] and v == 0.0)):
                row_ok = False
            if d > 0 and (v == 0.0) != (values[0, j] == 0.0):
                one_pattern = False
        ok[d] = row_ok
    return ok, one_pattern

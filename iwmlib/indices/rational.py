"""Exact rational polynomial algebra for one-off precomputation.

The dynamic stiffness matrix of a lumped model is
Z(s; u) = s^2 M + K + sum_i u_i e_i e_i^T, where u_i = s Y_i(s) is the
network in slot i. Its determinant and cofactors are *multilinear* in the
u_i (each enters through a rank-one term), so

    det Z(s; u) = sum over subsets S of slots of  a_S(s) prod_{i in S} u_i

with polynomials a_S(s) that depend on the vehicle only. This module
computes those polynomials once per vehicle in exact rational arithmetic
(:class:`fractions.Fraction`; every float is a rational number), so that the
structural zeros (e.g. a transfer function that vanishes at s = 0) are
exactly zero and can be divided out exactly.
"""

from __future__ import annotations

import math
from fractions import Fraction
from functools import cache, lru_cache
from itertools import combinations

import numpy as np

from ..model import LumpedModel

__all__ = [
    "Poly",
    "multilinear_transfer_polynomials",
    "exact_transfer_polynomials",
    "is_hurwitz",
    "h2_squared_exact",
    "p_add",
    "p_mul",
    "p_divmod",
    "p_gcd",
]

Poly = tuple  # ascending tuple of Fractions


def _fraction(value) -> Fraction:
    """A Fraction as it is; a float (or numpy scalar) as the exact rational it represents."""
    return value if isinstance(value, Fraction) else Fraction(float(value))


def _trim(p: list) -> Poly:
    while len(p) > 1 and p[-1] == 0:
        p.pop()
    return tuple(p)


def p_add(a: Poly, b: Poly) -> Poly:
    """Sum a + b of two polynomials, exactly.

    Parameters
    ----------
    a, b : Poly
        Ascending coefficients (:class:`~fractions.Fraction`), of any lengths.

    Returns
    -------
    Poly
        Ascending coefficients of the sum, trailing zeros removed (the zero
        polynomial is ``(Fraction(0),)``).

    Examples
    --------
    >>> from fractions import Fraction as F
    >>> [str(v) for v in p_add((F(1), F(1)), (F(0), F(-1), F(1, 2)))]   # (1 + s) + (-s + s^2/2)
    ['1', '0', '1/2']
    """
    out = [Fraction(0)] * max(len(a), len(b))
    for i, v in enumerate(a):
        out[i] += v
    for i, v in enumerate(b):
        out[i] += v
    return _trim(out)


def p_neg(a: Poly) -> Poly:
    return tuple(-v for v in a)


def p_mul(a: Poly, b: Poly) -> Poly:
    """Product a b of two polynomials, exactly.

    Parameters
    ----------
    a, b : Poly
        Ascending coefficients (:class:`~fractions.Fraction`), each with at
        least one coefficient.

    Returns
    -------
    Poly
        Ascending coefficients of the product, trailing zeros removed.

    Examples
    --------
    >>> from fractions import Fraction as F
    >>> [str(v) for v in p_mul((F(1), F(1)), (F(-1), F(1)))]   # (1 + s)(s - 1) = s^2 - 1
    ['-1', '0', '1']
    """
    out = [Fraction(0)] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        if x:
            for j, y in enumerate(b):
                out[i + j] += x * y
    return _trim(out)


def p_divmod(a: Poly, b: Poly) -> tuple[Poly, Poly]:
    """Quotient and remainder of a / b (b not the zero polynomial), exactly.

    Parameters
    ----------
    a : Poly
        Dividend, ascending coefficients (:class:`~fractions.Fraction`).
    b : Poly
        Divisor, ascending coefficients; trailing zeros are ignored.

    Returns
    -------
    quotient, remainder : Poly
        ``a = quotient * b + remainder`` with the remainder of lower degree
        than ``b``; trailing zeros removed.

    Raises
    ------
    ZeroDivisionError
        If ``b`` is the zero polynomial.

    Examples
    --------
    >>> from fractions import Fraction as F
    >>> q, r = p_divmod((F(1), F(0), F(1)), (F(1), F(1)))   # (s^2 + 1) / (s + 1)
    >>> [str(v) for v in q], [str(v) for v in r]
    (['-1', '1'], ['2'])
    """
    b = _trim(list(b))
    if len(b) == 1 and b[0] == 0:
        raise ZeroDivisionError("polynomial division by zero")
    rem = list(a)
    quot = [Fraction(0)] * max(1, len(a) - len(b) + 1)
    lead = b[-1]
    for i in range(len(a) - len(b), -1, -1):
        f = rem[i + len(b) - 1] / lead
        quot[i] = f
        if f:
            for j, v in enumerate(b):
                rem[i + j] -= f * v
    return _trim(quot), _trim(rem[: max(1, len(b) - 1)] or [Fraction(0)])


#: Primes (below 2^61) for the modular coprimality test of :func:`p_gcd`.
_PRIMES = (2305843009213693951, 2305843009213693921, 2305843009213693907)


def _coprime_modulo(a: Poly, b: Poly, prime: int) -> bool | None:
    """True if a and b are certainly coprime over the rationals (their gcd modulo ``prime`` is 1).

    Reduced modulo a prime that divides no denominator and neither leading
    coefficient, two polynomials keep their degrees, and their gcd over the
    rationals reduces to a divisor of the gcd modulo the prime: a constant
    gcd there proves them coprime. None when the prime does not qualify or
    the gcd modulo it is not constant (then only Euclid over the rationals
    decides).
    """

    def reduce(p: Poly) -> list[int] | None:
        out = []
        for v in p:
            if v.denominator % prime == 0:
                return None
            out.append(v.numerator * pow(v.denominator, -1, prime) % prime)
        return out if out[-1] else None

    x, y = reduce(a), reduce(b)
    if x is None or y is None:
        return None
    while any(y):
        while y and y[-1] == 0:
            y.pop()
        inverse = pow(y[-1], -1, prime)
        while len(x) >= len(y):  # x mod y
            f = x[-1] * inverse % prime
            shift = len(x) - len(y)
            for j, v in enumerate(y):
                x[shift + j] = (x[shift + j] - f * v) % prime
            x.pop()
            while x and x[-1] == 0:
                x.pop()
        x, y = y, x
        if not y:
            break
    return True if len(x) == 1 else None


def p_gcd(a: Poly, b: Poly) -> Poly:
    """Monic greatest common divisor of two polynomials (exact); (1,) if they are coprime.

    Coprime polynomials (the usual case) are recognised modulo a large prime
    (:func:`_coprime_modulo`, integer arithmetic); otherwise Euclid's
    algorithm runs over the rationals.

    Parameters
    ----------
    a, b : Poly
        Ascending coefficients (:class:`~fractions.Fraction`); trailing
        zeros are ignored.

    Returns
    -------
    Poly
        The gcd, ascending coefficients, leading coefficient 1.

    Examples
    --------
    >>> from fractions import Fraction as F
    >>> [str(v) for v in p_gcd((F(2), F(3), F(1)), (F(-1), F(0), F(1)))]   # (s + 1)(s + 2), (s + 1)(s - 1)
    ['1', '1']
    """
    a, b = _trim(list(a)), _trim(list(b))
    if len(a) > 1 and len(b) > 1 and any(_coprime_modulo(a, b, prime) for prime in _PRIMES):
        return (Fraction(1),)
    while not (len(b) == 1 and b[0] == 0):
        a, b = b, p_divmod(a, b)[1]
    if len(a) == 1:
        return (Fraction(1),)
    return tuple(v / a[-1] for v in a)


def p_scale(a: Poly, f: Fraction) -> Poly:
    return _trim([v * f for v in a])


def p_shift_down(a: Poly) -> Poly:
    """Divide by s; the constant term must be exactly zero."""
    if a[0] != 0:
        raise ArithmeticError("polynomial is not divisible by s")
    return a[1:] if len(a) > 1 else (Fraction(0),)


def p_shift_up(a: Poly) -> Poly:
    """Multiply by s."""
    return (Fraction(0),) + tuple(a)


def determinant(matrix: list[list[Poly]]) -> Poly:
    """Determinant of a small polynomial matrix by Laplace expansion (memoised).

    The entries are scaled to integer polynomials by the least common
    denominator of their coefficients, so that the expansion runs in
    integer arithmetic (no gcd at every step); the result is scaled back,
    exactly.
    """
    n = len(matrix)
    if n == 0:
        return (Fraction(1),)
    scale = math.lcm(*(Fraction(v).denominator for row in matrix for entry in row for v in entry))
    integer = [[tuple(int(v * scale) for v in entry) for entry in row] for row in matrix]
    denominator = scale**n
    return tuple(Fraction(v, denominator) for v in _int_determinant(integer))


def _int_add(a: tuple, b: tuple) -> tuple:
    if len(a) < len(b):
        a, b = b, a
    out = list(a)
    for i, v in enumerate(b):
        out[i] += v
    while len(out) > 1 and out[-1] == 0:
        out.pop()
    return tuple(out)


def _int_mul(a: tuple, b: tuple) -> tuple:
    out = [0] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        if x:
            for j, y in enumerate(b):
                out[i + j] += x * y
    while len(out) > 1 and out[-1] == 0:
        out.pop()
    return tuple(out)


def _int_determinant(matrix: list[list[tuple]]) -> tuple:
    """Laplace expansion of a matrix of integer polynomials (ascending tuples of int)."""
    n = len(matrix)

    @cache
    def minor(row: int, cols: tuple) -> tuple:
        if row == n:
            return (1,)
        total: tuple = (0,)
        for pos, col in enumerate(cols):
            entry = matrix[row][col]
            if len(entry) == 1 and entry[0] == 0:
                continue
            term = _int_mul(entry, minor(row + 1, cols[:pos] + cols[pos + 1 :]))
            total = _int_add(total, term if pos % 2 == 0 else tuple(-v for v in term))
        return total

    return minor(0, tuple(range(n)))


def cofactor(matrix: list[list[Poly]], i: int, j: int) -> Poly:
    """(-1)^(i+j) times the minor of ``matrix`` without row i and column j."""
    sub = [[entry for c, entry in enumerate(row) if c != j] for r, row in enumerate(matrix) if r != i]
    d = determinant(sub)
    return d if (i + j) % 2 == 0 else p_neg(d)


def _dynamic_stiffness(model: LumpedModel, unit_slots: tuple) -> list[list[Poly]]:
    n = model.n_masses
    M = model.mass_matrix
    U = np.zeros((n, n))
    for slot in unit_slots:
        e = model.incidence(slot)
        U += np.outer(e, e)
    # exact: stiffness entries are sums of the float parameters, formed
    # again here in rational arithmetic from the links
    Kx = [[Fraction(0)] * n for _ in range(n)]
    for link in model.links:
        kv = Fraction(link.stiffness)
        for (r, c_), sign in (
            ((link.a, link.a), 1),
            ((link.b, link.b), 1),
            ((link.a, link.b), -1),
            ((link.b, link.a), -1),
        ):
            Kx[r][c_] += sign * kv
    Kx[model.tyre_node][model.tyre_node] += Fraction(model.tyre_stiffness)
    out = []
    for r in range(n):
        row = []
        for c_ in range(n):
            mass = Fraction(M[r, c_]) if r == c_ else Fraction(0)
            row.append(_trim([Kx[r][c_], Fraction(0), mass]) if (mass or Kx[r][c_]) else (Fraction(0),))
        out.append(row)
    # unit admittance terms: u_i enters with coefficient U[r, c] (a constant)
    for r in range(n):
        for c_ in range(n):
            if U[r, c_]:
                out[r][c_] = p_add(out[r][c_], (Fraction(U[r, c_]),))
    return out


@lru_cache(maxsize=1024)
def multilinear_transfer_polynomials(model: LumpedModel) -> dict:
    """:func:`exact_transfer_polynomials` with every coefficient rounded to float (arrays).

    Returns
    -------
    dict
        ``{"slots": tuple, "subsets": tuple of tuples, "den": [...],
        output: [...]}``: for each subset S (a tuple of slots, in
        ``subsets`` order) a float array of ascending coefficients of a_S(s).
    """
    exact = exact_transfer_polynomials(model)
    result: dict = {"slots": exact["slots"], "subsets": exact["subsets"]}
    for name, coeffs in exact.items():
        if name not in ("slots", "subsets"):
            result[name] = [np.array([float(v) for v in poly]) for poly in coeffs]
    return result


@lru_cache(maxsize=1024)
def exact_transfer_polynomials(model: LumpedModel) -> dict:
    """Multilinear coefficients of the denominator and output numerators, exactly.

    For road velocity input w, every output is N(s; u) / D(s; u) with

    * D = det Z;
    * acceleration: N = s k1 C_{t,body};
    * tyre force:   N = k1 (k1 C_{t,t} - det Z) / s;
    * gap:          N = k1 (C_{t,rotor} - C_{t,stator}) / s,
    * deflection:   N = k1 (C_{t,body} - C_{t,hub}) / s (the strut's),

    where t is the tyre node and C are cofactors of Z. The divisions by s
    are exact.

    Parameters
    ----------
    model : LumpedModel

    Returns
    -------
    dict
        ``{"slots": tuple, "subsets": tuple of tuples, "den": [...],
        output: [...]}``: for each subset S (a tuple of slots, in
        ``subsets`` order) the ascending coefficients of a_S(s), a tuple of
        :class:`~fractions.Fraction` (the model's float parameters taken as
        the exact rationals they represent).
    """
    slots = model.slots
    subsets = tuple(c for r in range(len(slots) + 1) for c in combinations(slots, r))
    n, t = model.n_masses, model.tyre_node
    k1 = Fraction(model.tyre_stiffness)
    body, hub = model.strut_nodes
    columns = {body, t, hub, *(model.gap_nodes or ())}
    # Z of every subset, scaled by one common denominator to integer
    # polynomials: the determinants, cofactors and the Moebius inversion
    # below run in integer arithmetic, and the few combinations at the end
    # in exact rationals (every step is exact, so the result is the same)
    matrices = {subset: _dynamic_stiffness(model, subset) for subset in subsets}
    scale = math.lcm(*(v.denominator for Z in matrices.values() for row in Z for entry in row for v in entry))
    raw: dict[tuple, dict] = {}
    for subset, Z in matrices.items():
        Zi = [[tuple(int(v * scale) for v in entry) for entry in row] for row in Z]
        parts: dict[str | int, tuple] = {"det": _int_determinant(Zi)}  # "det", and a cofactor by column
        for j in columns:
            reduced = [[entry for c, entry in enumerate(row) if c != j] for r, row in enumerate(Zi) if r != t]
            minor = _int_determinant(reduced)
            parts[j] = minor if (t + j) % 2 == 0 else tuple(-v for v in minor)
        raw[subset] = parts
    # Moebius inversion over the subset lattice, part by part
    inverted: dict[tuple, dict] = {}
    for subset in subsets:
        parts = {}
        for part in raw[()]:
            total: tuple = (0,)
            for r in range(len(subset) + 1):
                for sub in combinations(subset, r):
                    term = raw[sub][part]
                    total = _int_add(total, term if (len(subset) - r) % 2 == 0 else tuple(-v for v in term))
            parts[part] = total
        inverted[subset] = parts
    det_scale, cof_scale = Fraction(1, scale**n), Fraction(1, scale ** (n - 1))

    def rational(p: tuple, factor: Fraction) -> Poly:
        return _trim([v * factor for v in p])

    result: dict = {"slots": slots, "subsets": subsets}
    outputs: dict[str, list] = {"den": [], "acceleration": [], "tyre_force": []}
    if model.gap_nodes is not None:
        outputs["gap"] = []
    outputs["deflection"] = []
    for subset in subsets:
        parts = inverted[subset]
        det = rational(parts["det"], det_scale)
        outputs["den"].append(det)
        outputs["acceleration"].append(p_shift_up(rational(parts[body], k1 * cof_scale)))
        outputs["tyre_force"].append(p_shift_down(p_add(rational(parts[t], k1 * k1 * cof_scale), p_scale(det, -k1))))
        if model.gap_nodes is not None:
            stator, rotor = model.gap_nodes
            outputs["gap"].append(
                p_shift_down(rational(_int_add(parts[rotor], tuple(-v for v in parts[stator])), k1 * cof_scale))
            )
        outputs["deflection"].append(
            p_shift_down(rational(_int_add(parts[body], tuple(-v for v in parts[hub])), k1 * cof_scale))
        )
    result.update(outputs)
    return result


def is_hurwitz(coefficients) -> bool:
    """Exact Routh test: do all roots of the polynomial have Re < 0?

    Parameters
    ----------
    coefficients : sequence of float or Fraction
        Ascending coefficients (each float is taken as the exact rational it
        represents, so the verdict is exact for the polynomial as given).

    Returns
    -------
    bool
        False if any root lies in the closed right half-plane (a zero in
        the first column of the Routh array means a root on the imaginary
        axis or in the right half-plane).
    """
    d = [_fraction(c) for c in coefficients][::-1]  # descending
    while d and d[0] == 0:
        d.pop(0)
    if len(d) < 2:
        return len(d) == 1
    if d[0] < 0:
        d = [-c for c in d]
    r0, r1 = d[0::2], d[1::2]
    width = len(r0)
    r1 = r1 + [Fraction(0)] * (width - len(r1))
    for _ in range(len(d) - 1):
        if r1[0] <= 0:
            return False
        ratio = r0[0] / r1[0]
        nxt = [r0[j + 1] - ratio * r1[j + 1] for j in range(width - 1)] + [Fraction(0)]
        r0, r1 = r1, nxt
    return True


def h2_squared_exact(numerators, denominator) -> list[float]:
    """``(1/2 pi) int |N/D|^2 dw`` for several numerators, in rational arithmetic.

    The same spectral split as :func:`iwmlib.indices.batch.h2_squared`,
    ``N(s)N(-s) = D(s)X(-s) + D(-s)X(s)``, ``||N/D||^2 = x_{n-1}/d_n``, solved
    exactly: each equation is scaled to integers (by the least common
    multiple of its denominators) and eliminated fraction-free (Bareiss
    1968: every division exact, no gcd), and only the last unknown is read
    off the last eliminated row. Milliseconds for degree 16.

    Parameters
    ----------
    numerators : sequence of sequences of float or Fraction
        Ascending coefficients of each numerator, degree below that of D.
    denominator : sequence of float or Fraction
        Ascending coefficients of a Hurwitz D (see :func:`is_hurwitz`).

    Returns
    -------
    list of float
        Each squared norm, correctly rounded from its exact value.
    """
    a = [_fraction(c) for c in denominator]
    n = len(a) - 1
    rows = []
    for m in range(n):
        rows.append([2 * (-1) ** j * a[2 * m - j] if 0 <= 2 * m - j <= n else Fraction(0) for j in range(n)])
    for num in numerators:
        b = ([_fraction(c) for c in num] + [Fraction(0)] * n)[:n]
        for m in range(n):
            lo, hi = max(0, 2 * m - n + 1), min(n, 2 * m + 1)
            rows[m].append(sum(((-1) ** (2 * m - i) * b[i] * b[2 * m - i] for i in range(lo, hi)), Fraction(0)))
    width = n + len(numerators)
    M = []
    for row in rows:  # each equation times the lcm of its denominators: integers
        scale = 1
        for v in row:
            scale = scale * v.denominator // math.gcd(scale, v.denominator)
        M.append([int(v * scale) for v in row])
    previous = 1
    for k in range(n - 1):
        pivot = next(r for r in range(k, n) if M[r][k] != 0)
        M[k], M[pivot] = M[pivot], M[k]
        mkk = M[k][k]
        for i in range(k + 1, n):
            mik = M[i][k]
            row_i, row_k = M[i], M[k]
            for j in range(k + 1, width):
                row_i[j] = (row_i[j] * mkk - mik * row_k[j]) // previous
            row_i[k] = 0
        previous = mkk
    last = M[n - 1]
    return [float(Fraction(last[n + c], last[n - 1]) / a[n]) for c in range(len(numerators))]

"""The exact route: one design's transfer functions in rational arithmetic, and its indices.

Every float element value is a rational number, so a design's polynomials
can be formed with no rounding at all: each network's admittance Y = p/q
by the series and parallel rules (:func:`exact_admittance`), u = s Y reduced
to lowest terms, and the vehicle's multilinear coefficients
(:func:`~iwmlib.indices.rational.exact_transfer_polynomials`) combined with
them exactly. Each output's N/D is then reduced to lowest terms (a common
factor of N and D is no mode of that output: e.g. a biquadratic
(s^2 + 1)/(s^2 + 1) is Y = 1), its stability decided by an exact Routh test
and its H2 norm by an exact solve (:func:`~iwmlib.indices.rational.h2_squared_exact`),
correctly rounded. Only Jm, the paper's 1571-point sum, is evaluated in
floating point, from the exact coefficients rounded once.

This is the slowest route (milliseconds) and the most trustworthy one:
``evaluate(..., method="exact")``, the command line's default for one
design, and the arbiter where the float routes cannot decide. It needs no
compiled code.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import cast

import numpy as np

from ..model import Design, LumpedModel
from ..networks import Absorber, Biquadratic, Damper, Inerter, Parallel, Series, Spring
from ..road import Road
from ..weighting import wk_polynomials
from .definitions import Indices, jm_grid, jm_step
from .rational import Poly, exact_transfer_polynomials, h2_squared_exact, is_hurwitz, p_add, p_divmod, p_gcd, p_mul

__all__ = ["exact_admittance", "exact_transfer", "exact_indices", "EXACT_OUTPUTS"]

#: Outputs of the exact route and the index each gives (an H2 norm; Jm is the sum over the grid of the gap).
EXACT_OUTPUTS: dict[str, str] = {"acceleration": "J1", "tyre_force": "J3", "gap": "Jm_H2", "deflection": "J2"}

_ZERO: Poly = (Fraction(0),)
_ONE: Poly = (Fraction(1),)


def _cancel_s(p: Poly, q: Poly) -> tuple[Poly, Poly]:
    while len(p) > 1 and len(q) > 1 and p[0] == 0 and q[0] == 0:
        p, q = p[1:], q[1:]
    return p, q


def _tree_admittance(tree, values) -> tuple[Poly, Poly]:
    if isinstance(tree, Spring):
        return (Fraction(float(values[tree.symbol])),), (Fraction(0), Fraction(1))  # k / s
    if isinstance(tree, Damper):
        return (Fraction(float(values[tree.symbol])),), _ONE  # c
    if isinstance(tree, Inerter):
        return (Fraction(0), Fraction(float(values[tree.symbol]))), _ONE  # b s
    parts = [_tree_admittance(child, values) for child in tree.children]
    p, q = parts[0]
    for p2, q2 in parts[1:]:
        cross = p_add(p_mul(p, q2), p_mul(p2, q))
        if isinstance(tree, Parallel):
            p, q = cross, p_mul(q, q2)
        elif isinstance(tree, Series):  # Y = Y1 Y2 / (Y1 + Y2)
            p, q = p_mul(p, p2), cross
        p, q = _cancel_s(p, q)
    return p, q


def exact_admittance(absorber: Absorber) -> tuple[Poly, Poly]:
    """Y = p / q of one absorber, ascending exact coefficients (the element values' exact rationals).

    A parallel spring of value 0 is removed (its branch is open).

    Parameters
    ----------
    absorber : Absorber
        A named layout or a biquadratic, scalar element values (k [N/m],
        c [N s/m], b [kg]).

    Returns
    -------
    p, q : Poly
        Numerator and denominator of Y(s) [N s/m], ascending exact
        :class:`~fractions.Fraction` coefficients of s [rad/s], in lowest
        terms (monic gcd divided out).

    Raises
    ------
    ValueError
        For an absorber with arrays of values (a batch).

    Examples
    --------
    >>> from iwmlib.networks import absorber
    >>> p, q = exact_admittance(absorber("III-4", b=2.0, k=8.0, c=4.0))   # b - (k || c)
    >>> [str(v) for v in p], [str(v) for v in q]
    (['0', '16', '8'], ['8', '4', '2'])
    """
    if absorber.is_batch:
        raise ValueError("the exact route takes one design (scalar element values)")
    if isinstance(absorber.tree, Biquadratic):
        v = {sym: Fraction(float(x)) for sym, x in absorber.values.items()}
        return _reduced((v["a0"], v["a1"], v["a2"]), (v["d0"], v["d1"], v["d2"]))
    tree = absorber.tree
    zeros = {sym for sym, x in absorber.values.items() if float(x) == 0.0}
    if zeros and isinstance(tree, Parallel):
        kept = [ch for ch in tree.children if not (isinstance(ch, Spring) and ch.symbol in zeros)]
        tree = kept[0] if len(kept) == 1 else Parallel(*kept)
    return _reduced(*_tree_admittance(tree, absorber.values))


def _trim(p) -> Poly:
    p = list(p)
    while len(p) > 1 and p[-1] == 0:
        p.pop()
    return tuple(p)


def _reduced(p, q) -> tuple[Poly, Poly]:
    """p / q in lowest terms (their monic gcd divided out)."""
    p, q = _trim(p), _trim(q)
    g = p_gcd(p, q)
    if len(g) > 1:
        p, q = p_divmod(p, g)[0], p_divmod(q, g)[0]
    return p, q


def exact_transfer(design: Design, model: LumpedModel) -> dict[str, tuple[Poly, Poly]]:
    """Each output's transfer function from road velocity, (N, D) in lowest terms, exactly.

    Outputs as in :data:`EXACT_OUTPUTS`: body acceleration [m/s^2], tyre
    force [N], (for a model with a motor) gap [m] and strut deflection
    [m], per road velocity [m/s]; ascending exact coefficients of s [rad/s].

    Parameters
    ----------
    design : Design
        Absorbers, one per location, with scalar element values; only the
        slots ``model`` has are used.
    model : LumpedModel
        Vehicle model (e.g. :func:`~iwmlib.model.iwm_model`).

    Returns
    -------
    dict of str to (Poly, Poly)
        ``{output: (N, D)}``, the numerator and denominator of each output
        present in ``model``, exact :class:`~fractions.Fraction` coefficients.

    Examples
    --------
    >>> from iwmlib.model import Design, quarter_car_model
    >>> transfer = exact_transfer(Design(), quarter_car_model())
    >>> {name: (len(num) - 1, len(den) - 1) for name, (num, den) in transfer.items()}   # degrees
    {'acceleration': (2, 4), 'tyre_force': (3, 4), 'deflection': (1, 4)}
    """
    exact = exact_transfer_polynomials(model)
    factors = {}
    for slot in exact["slots"]:
        p, q = exact_admittance(design[slot])
        factors[slot] = _reduced((Fraction(0), *p), q)  # u = s Y = P / Q
    out = {}
    names = ["den"] + [name for name in EXACT_OUTPUTS if name in exact]
    combined = {}
    for name in names:
        total: Poly = _ZERO
        for subset, coefficients in zip(exact["subsets"], exact[name]):
            term = coefficients
            for slot in exact["slots"]:
                term = p_mul(term, factors[slot][0] if slot in subset else factors[slot][1])
            total = p_add(total, term)
        combined[name] = total
    den = combined.pop("den")
    for name, num in combined.items():
        out[name] = _reduced(num, den)
    return out


def _h2_squared(num: Poly, den: Poly) -> float:
    """||N/D||_2^2 (N, D in lowest terms): exact if D is Hurwitz and N/D strictly proper, else inf."""
    if len(num) == 1 and num[0] == 0:
        return 0.0
    if not is_hurwitz(den) or len(num) >= len(den):
        return math.inf
    try:
        return h2_squared_exact([num], den)[0]
    except OverflowError:  # beyond the largest float (a design far outside the tested ranges)
        return math.inf


def _jm_sum(num: Poly, den: Poly, omega: np.ndarray) -> float:
    """sum over the grid of |N(j w)|^2 / |D(j w)|^2, from the exact coefficients rounded once.

    s = w_max sigma, and each polynomial is scaled by a power of two so that
    its largest coefficient is about 1 before it is rounded (exact; undone
    on the sum), so that no coefficient overflows whatever the design.
    """
    scale = Fraction(float(max(omega.max(), 1.0)))

    def values(poly: Poly) -> tuple[np.ndarray, int]:
        exact = [v * scale**i for i, v in enumerate(poly)]
        largest = max(abs(v) for v in exact)
        shift = largest.numerator.bit_length() - largest.denominator.bit_length() if largest else 0
        factor = Fraction(2) ** -shift
        c = np.array([float(v * factor) for v in exact])
        return np.polynomial.polynomial.polyval(1j * omega / float(scale), c), shift

    (n, n_shift), (d, d_shift) = values(num), values(den)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        total = float(np.sum(np.abs(n) ** 2 / np.abs(d) ** 2))
        return math.ldexp(total, 2 * (n_shift - d_shift)) if total and math.isfinite(total) else total


def exact_indices(
    design: Design, model: LumpedModel, road: Road, jm_omega: np.ndarray | None = None
) -> tuple[Indices, bool]:
    """Indices of one design by the exact route, and whether every output is asymptotically stable.

    Parameters
    ----------
    design : Design
        Absorbers, one per location, with scalar element values.
    model : LumpedModel
        Vehicle model (e.g. :func:`~iwmlib.model.iwm_model`).
    road : Road
        Speed [m/s] and roughness [m^3/cycle].
    jm_omega : ndarray, optional
        Frequencies of the Jm sum [rad/s], uniformly spaced; the paper's
        grid (:func:`~iwmlib.indices.definitions.jm_grid`) by default.

    Returns
    -------
    indices : Indices
        J1 [m/s^2], J3 [N], Jm and Jm_H2 [m] (None without a motor), J1_Wk
        [m/s^2] and J2 [m]; an output whose reduced denominator is not
        Hurwitz gets ``inf``.
    stable : bool
        True if every output (and the Wk-weighted acceleration) is
        asymptotically stable.

    Examples
    --------
    >>> from iwmlib.model import Design, quarter_car_model
    >>> from iwmlib.road import Road
    >>> indices, stable = exact_indices(Design(), quarter_car_model(), Road())
    >>> round(indices.J1, 4), round(indices.J3, 2), indices.Jm, stable
    (1.5879, 1043.36, None, True)
    """
    transfer = exact_transfer(design, model)
    values: dict[str, float | None] = {"Jm": None, "Jm_H2": None}
    stable = True
    wn, wd = (tuple(Fraction(v) for v in c) for c in wk_polynomials())  # the weighting's float coefficients, exactly
    acc_num, acc_den = transfer["acceleration"]
    weighted = _reduced(p_mul(acc_num, wn), p_mul(acc_den, wd))
    for name, (num, den) in [*transfer.items(), ("weighted", weighted)]:
        h2 = _h2_squared(num, den)
        stable &= math.isfinite(h2)
        values["J1_Wk" if name == "weighted" else EXACT_OUTPUTS[name]] = road.h2_scale * math.sqrt(h2)
    if "gap" in transfer:
        if math.isfinite(cast(float, values["Jm_H2"])):  # set from transfer["gap"] above
            omega = jm_grid() if jm_omega is None else np.asarray(jm_omega, dtype=float)
            total = _jm_sum(*transfer["gap"], omega)
            values["Jm"] = math.sqrt(2.0 * math.pi * road.speed * road.kappa * jm_step(omega) * total)
        else:
            values["Jm"] = math.inf
    j1, j3 = cast(float, values["J1"]), cast(float, values["J3"])  # every transfer has these outputs
    indices = Indices(j1, j3, values["Jm"], values["Jm_H2"], values["J1_Wk"], values["J2"])
    return indices, bool(stable)

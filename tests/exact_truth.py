"""Exact indices in rational arithmetic (SymPy): an independent truth.

The five-mass model of the paper's Eq. 3 is built symbolically with every
parameter as the exact rational value of its float, the networks from their
series/parallel formulas, and the transfer functions reduced exactly
(polynomial gcd). The H2 norms are then exact rationals: the spectral split
N(s)N(-s) = D(s)X(-s) + D(-s)X(s) solved by exact LU, ||N/D||^2 = x_{n-1}/d_n.
Jm is the paper's sum, with each term evaluated in 50-digit arithmetic.

Slow (about 3 s a design) and therefore used on a few designs only. Shares
no code with iwmlib.
"""

from __future__ import annotations

import math
from fractions import Fraction

import mpmath
import sympy as sp

s = sp.symbols("s")


def _r(x):
    return sp.Rational(Fraction(float(x)))


def admittance(layout, k=None, c=None, b=None):
    """Exact symbolic admittance of a named layout."""
    spring = _r(k) / s if k else None
    damper = _r(c) if c is not None else None
    inerter = _r(b) * s if b is not None else None

    def ser(*ys):
        return 1 / sum(1 / y for y in ys)

    forms = {
        "I-1": lambda: damper,
        "III-1": lambda: sum(y for y in (spring, damper, inerter) if y is not None),
        "III-2": lambda: ser(damper, inerter + spring),
        "III-3": lambda: ser(spring, damper + inerter),
        "III-4": lambda: ser(inerter, spring + damper),
        "III-5": lambda: damper + ser(spring, inerter),
        "III-6": lambda: inerter + ser(spring, damper),
        "III-7": lambda: ser(spring, damper, inerter),
        "III-8": lambda: (spring if spring is not None else 0) + ser(damper, inerter),
    }
    return sp.together(forms[layout]())


def _poly(expr):
    return sp.Poly(sp.expand(expr), s)


def transfer_functions(params, H, G, Y):
    """Reduced (numerator, denominator) Polys from road velocity to the outputs."""
    m1, m2, m31, m32, m33 = (_r(params[n]) for n in ("m1", "m2", "m31", "m32", "m33"))
    k1, k2, k31, k32, k41, k42 = (_r(params[n]) for n in ("k1", "k2", "k31", "k32", "k41", "k42"))
    h, g, y = (sp.together(s * net) for net in (H, G, Y))
    Z = sp.Matrix(
        [
            [m1 * s**2 + y + k1 + k32 + k41, 0, -k41, 0, -(y + k32)],
            [0, m2 * s**2 + h + k2, -(h + k2), 0, 0],
            [-k41, -(h + k2), m31 * s**2 + h + g + k2 + k31 + k41, -(g + k31), 0],
            [0, 0, -(g + k31), m32 * s**2 + g + k31 + k42, -k42],
            [-(y + k32), 0, 0, -k42, m33 * s**2 + y + k32 + k42],
        ]
    )
    D = sp.Mul(*(sp.denom(e) for e in (h, g, y)))
    Zp = Z.applyfunc(lambda e: sp.expand(sp.cancel(e * D)))  # polynomial entries
    det = _poly(Zp.det(method="berkowitz"))
    # Z symmetric: (Z^-1)_{j,0} = C_{0,j} / det Z, and Zp = D Z
    cof = [_poly(Zp.minor_submatrix(0, j).det(method="berkowitz")) * (-1) ** j for j in range(5)]
    Dp, S, K1 = _poly(D), _poly(s), _poly(k1)

    def reduced(num, den):
        common = sp.gcd(num, den)
        return sp.div(num, common)[0], sp.div(den, common)[0]

    return {
        "acceleration": reduced(S * K1 * Dp * cof[1], det),
        "tyre_force": reduced(K1 * (K1 * Dp * cof[0] - det), S * det),
        "gap": reduced(K1 * Dp * (cof[4] - cof[3]), S * det),
    }


def h2_squared(num, den):
    """Exact (1/2pi) int |num/den|^2 dw for Hurwitz den, as a Rational."""
    a = den.all_coeffs()[::-1]
    n = len(a) - 1
    b = num.all_coeffs()[::-1]
    b = b + [0] * (n - len(b))
    M = sp.zeros(n, n)
    rhs = sp.zeros(n, 1)
    for m in range(n):
        for j in range(n):
            if 0 <= 2 * m - j <= n:
                M[m, j] = 2 * (-1) ** j * a[2 * m - j]
        rhs[m] = sum((-1) ** (2 * m - i) * b[i] * b[2 * m - i] for i in range(2 * m + 1) if i < n and 2 * m - i < n)
    x = M.LUsolve(rhs)
    return x[n - 1] / a[n]


def indices(params, strut, stator_bush, rotor_bush, speed, kappa):
    """J1, J3, Jm_H2 exact and Jm (Eq. 6) in 50 digits, as floats."""
    tfs = transfer_functions(params, admittance(*strut), admittance(*stator_bush), admittance(*rotor_bush))
    scale = 2 * math.pi * math.sqrt(kappa * speed)
    out = {
        "J1": scale * math.sqrt(float(h2_squared(*tfs["acceleration"]))),
        "J3": scale * math.sqrt(float(h2_squared(*tfs["tyre_force"]))),
        "Jm_H2": scale * math.sqrt(float(h2_squared(*tfs["gap"]))),
    }
    with mpmath.workdps(50):
        num, den = ([mpmath.mpf(int(c.p)) / int(c.q) for c in p.all_coeffs()] for p in tfs["gap"])
        total = mpmath.mpf(0)
        for i in range(1571):  # 0, 0.1, ..., 157.0 rad/s
            jw = mpmath.mpc(0, mpmath.mpf(i) / 10)
            total += abs(mpmath.polyval(num, jw) / mpmath.polyval(den, jw)) ** 2
        out["Jm"] = float(
            mpmath.sqrt(2 * mpmath.pi * mpmath.mpf(speed) * mpmath.mpf(kappa) * mpmath.mpf("0.1") * total)
        )
    return out

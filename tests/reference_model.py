"""Independent reference implementation of the 5-mass in-wheel-motor model.

This module is a *test oracle*: it is written independently of ``iwmlib``
(it neither imports nor copies it) and favours transparency over speed.

Model (paper Eq. 1/3): five masses, displacement vector ordered as
``[x1, x2, x31, x32, x33]``

* m1  tyre/rim, on the tyre spring k1 to the road x0;
* m2  sprung body, on the strut (k2 in parallel with network H(s)) to m31;
* m31 hub, on the wheel bearing k41 to m1;
* m32 stator, on the stator bush (k31 in parallel with G(s)) to m31;
* m33 rotor, on the motor bearing k42 to m32 and on the rotor bush
  (k32 in parallel with Y(s)) to m1.

Network admittances are force / relative velocity [N s/m]; a network with
admittance Y(s) therefore contributes ``s*Y(s)`` to the dynamic stiffness
(a plain damper c contributes ``s*c``).

Performance indices (road *velocity* is white noise, paper Eq. 4-6, App. B)::

    J1    = 2 pi sqrt(kappa V) || s T_{x0->x2} ||_2                [m/s^2]
    J3    = 2 pi sqrt(kappa V) || (1/s) T_{x0->k1(x1-x0)} ||_2     [N]
    Jm    = sqrt(2 pi V kappa dw sum_{k=0}^{1570} |(1/s) T_{x0->(x33-x32)}(j k dw)|^2)
                                                                    [m]
    Jm_H2 = 2 pi sqrt(kappa V) || (1/s) T_{x0->(x33-x32)} ||_2     [m]

with ``||F||_2^2 = (1/2 pi) int_{-inf}^{inf} |F(j w)|^2 dw``.  The H2 norms
are evaluated here by adaptive quadrature (``scipy.integrate.quad``) over
frequency -- deliberately *not* by a Lyapunov / state-space method, so that
this oracle is independent of such implementations.

Achieved accuracy of the quadrature: at the default benchmark J1, J3 and
Jm_H2 agree with an *exact rational-arithmetic* evaluation (polynomial
transfer functions and a companion-form Lyapunov equation solved in
``fractions.Fraction``; a one-off scratch check, not part of this module)
to <= 1e-15 relative; the quarter-car J1 agrees with its closed form to
<= 3e-16.  The ``quad`` error estimates (``return_info=True``) are
~1e-14 at the default and <= ~3e-13 for the inerter layouts tried, and
re-running with a wider/finer split changes the results by <= ~3e-13.
(A float64 Lyapunov solve via scipy is *less* accurate here: ~3e-8 on
Jm_H2, because of the stiff bearings.)

Default parameters are the *reconstructed* Table 1 (the paper's Table 1 was
not recoverable; see ``/work/shared/paper/reference-values.md``).
"""

from __future__ import annotations

import math

import numpy as np
from scipy import integrate

__all__ = [
    "DEFAULT_PARAMS",
    "DEFAULT_V",
    "DEFAULT_KAPPA",
    "JM_DW",
    "JM_NPOINTS",
    "LAYOUTS",
    "admittance",
    "network",
    "default_networks",
    "dynamic_stiffness",
    "transfer",
    "relative_transfer",
    "frequency_responses",
    "h2_norm_squared",
    "indices",
    "quarter_car_J1",
    "quarter_car_c_opt",
    "quarter_car_J1_opt",
    "quarter_car_transfer",
    "quarter_car_indices",
]

#: Reconstructed Table 1 (masses [kg], stiffnesses [N/m]). NOT published.
DEFAULT_PARAMS = {
    "m1": 60.0,
    "m2": 420.0,
    "m31": 20.0,
    "m32": 30.0,
    "m33": 20.0,
    "k1": 400e3,
    "k2": 80e3,
    "k31": 5e3,
    "k32": 5e3,
    "k41": 5e6,
    "k42": 5e6,
}

#: Vehicle speed, 60 km/h expressed in [m/s].
DEFAULT_V = 60.0 / 3.6
#: Road roughness [m^3/cycle].
DEFAULT_KAPPA = 5e-7
#: Frequency step of the Jm sum [rad/s].
JM_DW = 0.1
#: Number of points in the Jm sum: w = 0, 0.1, ..., 157.0 rad/s (<= 50 pi).
JM_NPOINTS = 1571

#: Layout names understood by :func:`admittance`.
LAYOUTS = ("I-1", "III-1", "III-2", "III-3", "III-4", "III-5", "III-6", "III-7", "III-8")

_MASS_KEYS = ("m1", "m2", "m31", "m32", "m33")


# ---------------------------------------------------------------------------
# Admittances
# ---------------------------------------------------------------------------
def _require(layout, **kw):
    missing = [name for name, val in kw.items() if val is None]
    if missing:
        raise ValueError(f"layout {layout!r} needs parameter(s) {missing}")
    return [float(kw[name]) for name in kw]


def admittance(layout, s, k=None, c=None, b=None):
    """Closed-form force/velocity admittance of a passive absorber layout.

    Each formula below was derived by hand (parallel: admittances add;
    series: impedances ``1/Y`` add; spring ``k/s``, damper ``c``, inerter
    ``b s``) and is written as one simplified rational function of ``s``.

    Parameters
    ----------
    layout : str
        One of ``'I-1'`` (damper), ``'III-1'`` (k || c || b),
        ``'III-2'`` (c series (k || b)), ``'III-3'`` (k series (c || b)),
        ``'III-4'`` (b series (k || c)), ``'III-5'`` (c || (k series b)),
        ``'III-6'`` (b || (k series c)), ``'III-7'`` (k series c series b),
        ``'III-8'`` (k || (c series b)).  This numbering is the one of the
        project brief; the paper's Figure 2 numbering is unknown.
    s : complex or array_like of complex
        Laplace variable [rad/s].
    k : float, optional
        Spring stiffness [N/m] (required by all ``III-*`` layouts).
    c : float
        Damping coefficient [N s/m].
    b : float, optional
        Inertance [kg] (required by all ``III-*`` layouts).

    Returns
    -------
    Y : complex or ndarray of complex
        Admittance (force / relative velocity) [N s/m], same shape as ``s``.
    """
    s = np.asarray(s, dtype=complex)
    if layout == "I-1":
        (c,) = _require(layout, c=c)
        return c * np.ones_like(s)
    if layout not in LAYOUTS:
        raise ValueError(f"unknown layout {layout!r}")
    k, c, b = _require(layout, k=k, c=c, b=b)
    s2 = s * s
    if layout == "III-1":  # k || c || b
        return (b * s2 + c * s + k) / s
    if layout == "III-2":  # c series (k || b)
        return c * (b * s2 + k) / (b * s2 + c * s + k)
    if layout == "III-3":  # k series (c || b)
        return k * (b * s + c) / (b * s2 + c * s + k)
    if layout == "III-4":  # b series (k || c)
        return b * s * (c * s + k) / (b * s2 + c * s + k)
    if layout == "III-5":  # c || (k series b)
        return (b * c * s2 + b * k * s + c * k) / (b * s2 + k)
    if layout == "III-6":  # b || (k series c)
        return (b * c * s2 + b * k * s + c * k) / (c * s + k)
    if layout == "III-7":  # k series c series b
        return b * c * k * s / (b * c * s2 + b * k * s + c * k)
    # III-8: k || (c series b)
    return (b * c * s2 + b * k * s + c * k) / (s * (b * s + c))


def network(layout, k=None, c=None, b=None):
    """Return a callable ``s -> admittance(layout, s, k, c, b)``.

    Parameters
    ----------
    layout : str
        Layout name, see :func:`admittance`.
    k : float, optional
        Spring stiffness [N/m].
    c : float, optional
        Damping coefficient [N s/m].
    b : float, optional
        Inertance [kg].

    Returns
    -------
    callable
        Function of the Laplace variable ``s`` [rad/s] returning the
        admittance [N s/m].
    """
    return lambda s: admittance(layout, s, k=k, c=c, b=b)


def default_networks():
    """Default networks of the benchmark (Eq. 7).

    Returns
    -------
    H, G, Y : callable
        Strut damper 5000 [N s/m], stator-bush damper 1000 [N s/m] and
        rotor-bush damper 1000 [N s/m].
    """
    return network("I-1", c=5000.0), network("I-1", c=1000.0), network("I-1", c=1000.0)


# ---------------------------------------------------------------------------
# 5-mass model
# ---------------------------------------------------------------------------
def dynamic_stiffness(s, params, H, G, Y):
    """Dynamic stiffness matrix Z(s) of paper Eq. 3.

    The coordinates are ordered ``[x1, x2, x31, x32, x33]`` and
    ``Z(s) x = [k1 x0, 0, 0, 0, 0]``.

    Parameters
    ----------
    s : complex or array_like of complex
        Laplace variable(s) [rad/s], any shape ``(...)``.
    params : dict
        Masses ``m1, m2, m31, m32, m33`` [kg] and stiffnesses
        ``k1, k2, k31, k32, k41, k42`` [N/m].
    H, G, Y : callable
        Admittances [N s/m] of the strut (m2-m31), stator-bush (m31-m32)
        and rotor-bush (m33-m1) networks, as functions of ``s``.

    Returns
    -------
    Z : ndarray of complex, shape ``(..., 5, 5)``
        Dynamic stiffness [N/m].

    Notes
    -----
    Networks with a parallel spring (III-1, III-8) have ``Y ~ k/s`` and
    cannot be evaluated at ``s = 0`` (their ``s Y(s) -> k`` is finite, but
    the callable is evaluated as given); use ``s != 0`` for those.
    """
    s = np.asarray(s, dtype=complex)
    p = params
    s2 = s * s
    zh = s * np.asarray(H(s), dtype=complex) + p["k2"]  # strut
    zg = s * np.asarray(G(s), dtype=complex) + p["k31"]  # stator bush
    zy = s * np.asarray(Y(s), dtype=complex) + p["k32"]  # rotor bush
    k1, k41, k42 = p["k1"], p["k41"], p["k42"]
    Z = np.zeros(s.shape + (5, 5), dtype=complex)
    # row x1
    Z[..., 0, 0] = p["m1"] * s2 + zy + k1 + k41
    Z[..., 0, 2] = -k41
    Z[..., 0, 4] = -zy
    # row x2
    Z[..., 1, 1] = p["m2"] * s2 + zh
    Z[..., 1, 2] = -zh
    # row x31
    Z[..., 2, 0] = -k41
    Z[..., 2, 1] = -zh
    Z[..., 2, 2] = p["m31"] * s2 + zh + zg + k41
    Z[..., 2, 3] = -zg
    # row x32
    Z[..., 3, 2] = -zg
    Z[..., 3, 3] = p["m32"] * s2 + zg + k42
    Z[..., 3, 4] = -k42
    # row x33
    Z[..., 4, 0] = -zy
    Z[..., 4, 3] = -k42
    Z[..., 4, 4] = p["m33"] * s2 + zy + k42
    return Z


def transfer(s, params, H, G, Y):
    """Transfer functions from road displacement to the five displacements.

    Solves ``Z(s) x = [k1, 0, 0, 0, 0]`` with dense ``numpy.linalg.solve``.

    Parameters
    ----------
    s : complex or array_like of complex
        Laplace variable(s) [rad/s], shape ``(...)``.
    params : dict
        Model parameters, see :func:`dynamic_stiffness`.
    H, G, Y : callable
        Network admittances [N s/m].

    Returns
    -------
    T : ndarray of complex, shape ``(..., 5)``
        ``T[..., i] = x_i / x0`` [-] for ``[x1, x2, x31, x32, x33]``.
    """
    Z = dynamic_stiffness(s, params, H, G, Y)
    rhs = np.zeros(Z.shape[:-1], dtype=complex)
    rhs[..., 0] = params["k1"]
    return np.linalg.solve(Z, rhs[..., None])[..., 0]


def relative_transfer(s, params, H, G, Y):
    """Displacements relative to the road, ``(x_i - x0) / x0``, cancellation-free.

    Writing ``x = x0 (1 + y)`` with ``1 = [1, 1, 1, 1, 1]``: every row of
    Z(s) minus its mass term sums to zero except the first, which sums to
    ``k1`` (springs and networks only act on relative motion, the tyre is
    the only connection to ground).  Hence ``Z 1 = s^2 m + k1 e1`` and
    ``Z y = -s^2 m`` with ``m = [m1, m2, m31, m32, m33]``, i.e.

        y = -s^2 Z(s)^{-1} m.

    This is algebraically identical to ``transfer(...) - 1`` but avoids the
    cancellation ``T_i - 1`` at low frequency, and makes the ``O(s^2)``
    behaviour explicit (Z(0) is the static stiffness, which is non-singular
    because k1 > 0 grounds the chain).

    Parameters
    ----------
    s : complex or array_like of complex
        Laplace variable(s) [rad/s], shape ``(...)``.
    params : dict
        Model parameters, see :func:`dynamic_stiffness`.
    H, G, Y : callable
        Network admittances [N s/m].

    Returns
    -------
    y : ndarray of complex, shape ``(..., 5)``
        ``(x_i - x0) / x0`` [-].
    """
    s = np.asarray(s, dtype=complex)
    u = _solve_mass(s, params, H, G, Y)
    return -(s * s)[..., None] * u


def _solve_mass(s, params, H, G, Y, with_road=False):
    """Return ``u = Z(s)^{-1} m`` [m/N * kg], shape ``(..., 5)``.

    With ``with_road`` also return ``T = Z(s)^{-1} [k1, 0, 0, 0, 0]``.
    """
    Z = dynamic_stiffness(s, params, H, G, Y)
    m = np.array([params[key] for key in _MASS_KEYS], dtype=complex)
    if not with_road:
        rhs = np.broadcast_to(m, Z.shape[:-1])
        return np.linalg.solve(Z, rhs[..., None])[..., 0]
    rhs = np.zeros(Z.shape[:-1] + (2,), dtype=complex)
    rhs[..., 0] = m
    rhs[..., 0, 1] = params["k1"]
    sol = np.linalg.solve(Z, rhs)
    return sol[..., 0], sol[..., 1]


def frequency_responses(w, params, H, G, Y):
    """The three index transfer functions evaluated at ``s = j w``.

    Parameters
    ----------
    w : float or array_like of float
        Angular frequency [rad/s], ``w >= 0`` (``w = 0`` allowed).
    params : dict
        Model parameters, see :func:`dynamic_stiffness`.
    H, G, Y : callable
        Network admittances [N s/m].

    Returns
    -------
    F1 : ndarray of complex
        ``s T_{x0->x2}`` [1/s]: body acceleration per road velocity.
    F3 : ndarray of complex
        ``(1/s) T_{x0->k1(x1-x0)}`` [N s/m]: tyre force per road velocity.
    Fm : ndarray of complex
        ``(1/s) T_{x0->(x33-x32)}`` [s]: magnetic-gap deformation per road
        velocity.

    Notes
    -----
    Two algebraically identical forms of the relative displacements are
    available (see :func:`relative_transfer`):

    (A) ``y = T - 1`` with ``T = Z^{-1} k1 e1``;
    (B) ``y = -s^2 u`` with ``u = Z^{-1} m``.

    A dense solve has an absolute error of order ``eps * ||solution||``, so
    the form whose solution vector is smaller is the accurate one: (B) at
    low frequency (``T ~ 1``, ``y ~ s^2``) and (A) at high frequency
    (``T -> 0``, ``y -> -1``; there ``x33 - x32`` would otherwise be lost
    in the cancellation ``y33 - y32``).  Each frequency uses the form with
    the smaller norm, ``||T||`` versus ``||y||``.

    In form (B), ``(1/s) k1 (x1-x0)/x0 = -s k1 u1`` and
    ``(1/s) (x33-x32)/x0 = -s (u33 - u32)``.  Since Z(0) is the static
    stiffness, non-singular because the tyre k1 grounds the chain, u is
    finite at ``s = 0`` and both expressions are *exactly* 0 there: this is
    the analytic limit of ``(1/s) T`` at ``w = 0``.  Physically T ~ s^2
    because a rigid-body road motion ``x = x0 1`` loads no spring or
    network, and the first non-zero load is the inertial one, ~ s^2.  Form
    (B) is always the one selected near ``w = 0`` (``||T|| -> sqrt(5)``,
    ``||y|| -> 0``), so no division by a small ``s`` occurs.  ``F1 = s T2``
    (T2 from the direct solve) is 0 at ``s = 0`` trivially, T2(0) = 1.

    At exactly ``w = 0`` all three responses are therefore set to their
    limit 0.  This is not a blind skip: the argument above holds for every
    layout because each network's ``s Y(s)`` has a finite limit at ``s = 0``
    (0, or ``k`` for III-1/III-8), so Z(0) is a finite non-singular
    static stiffness and ``-s u -> 0``.  It is needed because the III-1 and
    III-8 admittances have a pole at ``s = 0`` (the parallel spring ``k/s``)
    and cannot be *evaluated* there.  For finite-at-0 networks (e.g. plain
    dampers) form (B) evaluated at ``s = 0`` gives exactly the same 0.
    """
    w = np.asarray(w, dtype=float)
    at_zero = w == 0.0
    s = 1j * np.where(at_zero, 1.0, w)  # dummy s = j at w = 0, reset below
    u, T = _solve_mass(s, params, H, G, Y, with_road=True)
    y_b = -(s * s)[..., None] * u
    use_a = np.linalg.norm(T, axis=-1) < np.linalg.norm(y_b, axis=-1)
    s_safe = np.where(use_a, s, 1.0)  # s != 0 wherever use_a
    F1 = s * T[..., 1]
    F3 = np.where(use_a, params["k1"] * (T[..., 0] - 1.0) / s_safe, -s * params["k1"] * u[..., 0])
    Fm = np.where(use_a, (T[..., 4] - T[..., 3]) / s_safe, -s * (u[..., 4] - u[..., 3]))
    F1, F3, Fm = (np.where(at_zero, 0.0, F) for F in (F1, F3, Fm))
    return F1, F3, Fm


# ---------------------------------------------------------------------------
# H2 norms by quadrature
# ---------------------------------------------------------------------------
def h2_norm_squared(fsq, w_lo=1e-3, w_hi=1e7, n_grid=20001, epsrel=1e-12, limit=200):
    """Squared H2 norm ``(1/pi) int_0^inf fsq(w) dw`` by adaptive quadrature.

    Uses the symmetry ``|F(-jw)| = |F(jw)|`` of a real-coefficient transfer
    function, so ``(1/2pi) int_{-inf}^{inf} = (1/pi) int_0^{inf}``.

    The half-line is split into ``[0, w_lo]``, sub-intervals of
    ``[w_lo, w_hi]`` and a tail ``[w_hi, inf)``.  The finite part is cut at
    every half decade and at every local maximum of ``fsq`` found on a
    log-spaced grid of ``n_grid`` points (grid ratio ~1.002, so resonance
    peaks with damping ratios down to ~1e-3 are used as breakpoints).  The
    tail is mapped with ``w = w_hi / t``, ``t in (0, 1]``, which gives a
    bounded integrand for ``fsq ~ w^-2`` (J3-type integrands).

    Parameters
    ----------
    fsq : callable
        Vectorised ``w [rad/s] -> |F(j w)|^2``.
    w_lo, w_hi : float, optional
        Ends of the finite split region [rad/s].
    n_grid : int, optional
        Number of grid points used to locate peaks.
    epsrel : float, optional
        Relative tolerance requested from every ``quad`` call.
    limit : int, optional
        Maximum number of ``quad`` subintervals per piece.

    Returns
    -------
    value : float
        ``||F||_2^2`` [units of F squared].
    abserr : float
        Sum of the ``quad`` absolute error estimates (same units).
    """
    grid = np.geomspace(w_lo, w_hi, n_grid)
    g = np.asarray(fsq(grid), dtype=float)
    peaks = grid[1:-1][(g[1:-1] > g[:-2]) & (g[1:-1] >= g[2:])]
    ndec = int(round(2 * math.log10(w_hi / w_lo)))
    edges = np.unique(np.concatenate([[0.0], np.geomspace(w_lo, w_hi, ndec + 1), peaks]))
    # absolute tolerance: tiny fraction of a crude (trapezoidal) estimate
    scale = max(float(np.trapezoid(g, grid)), np.finfo(float).tiny)
    epsabs = 1e-14 * scale

    def f_scalar(w):
        return float(fsq(np.array([w]))[0])

    def tail(t):
        w = w_hi / t
        return f_scalar(w) * w_hi / (t * t)

    total, err = 0.0, 0.0
    for a, b in zip(edges[:-1], edges[1:]):
        val, e = integrate.quad(f_scalar, a, b, epsabs=epsabs, epsrel=epsrel, limit=limit)
        total += val
        err += e
    val, e = integrate.quad(tail, 0.0, 1.0, epsabs=epsabs, epsrel=epsrel, limit=limit)
    total += val
    err += e
    return total / math.pi, err / math.pi


def indices(params, H, G, Y, V=DEFAULT_V, kappa=DEFAULT_KAPPA, return_info=False):
    """Performance indices J1, J3, Jm and Jm_H2 of the 5-mass model.

    Parameters
    ----------
    params : dict
        Model parameters, see :func:`dynamic_stiffness`.
    H, G, Y : callable
        Network admittances [N s/m] (strut, stator bush, rotor bush).
    V : float, optional
        Vehicle speed [m/s] (default 60 km/h).
    kappa : float, optional
        Road roughness [m^3/cycle].
    return_info : bool, optional
        Also return the quadrature error estimates.

    Returns
    -------
    J : dict
        ``J1`` body acceleration [m/s^2], ``J3`` dynamic tyre load [N],
        ``Jm`` magnetic-gap deformation by the paper's one-sided sum
        (w = 0, 0.1, ..., 157.0 rad/s) [m], ``Jm_H2`` the same transfer
        function's full-band H2 form [m].
    info : dict, optional
        Relative error estimates ``relerr_J1``, ``relerr_J3``,
        ``relerr_Jm_H2`` of the indices (from ``quad``); only if
        ``return_info``.
    """

    def resp(w):
        return frequency_responses(w, params, H, G, Y)

    gain = 2.0 * math.pi * math.sqrt(kappa * V)
    out, info = {}, {}
    for name, idx in (("J1", 0), ("J3", 1), ("Jm_H2", 2)):
        n2, e2 = h2_norm_squared(lambda w, idx=idx: np.abs(resp(w)[idx]) ** 2)
        out[name] = gain * math.sqrt(n2)
        info["relerr_" + name] = 0.5 * e2 / n2  # d(sqrt x)/sqrt x = dx/2x
    # Paper Eq. 6 / A8, one-sided sum exactly as written.  The w = 0 term is
    # the exact limit 0 of (1/s) T (see frequency_responses).
    w = JM_DW * np.arange(JM_NPOINTS)
    Fm = resp(w)[2]
    out["Jm"] = math.sqrt(2.0 * math.pi * V * kappa * JM_DW * float(np.sum(np.abs(Fm) ** 2)))
    if return_info:
        return out, info
    return out


# ---------------------------------------------------------------------------
# 2-mass quarter car
# ---------------------------------------------------------------------------
def quarter_car_J1(ms, mu, kt, k, c, V, kappa):
    """Closed-form J1 of the 2-mass quarter car with a k || c strut.

    Uses ``||T_acc||_2^2 = (kt c^2 + (ms + mu) k^2) / (2 c ms^2)`` for road
    velocity -> body acceleration.

    Parameters
    ----------
    ms, mu : float
        Sprung and unsprung mass [kg].
    kt : float
        Tyre stiffness [N/m].
    k : float
        Strut spring stiffness [N/m].
    c : float
        Strut damping [N s/m].
    V : float
        Vehicle speed [m/s].
    kappa : float
        Road roughness [m^3/cycle].

    Returns
    -------
    float
        J1 [m/s^2].
    """
    n2 = (kt * c**2 + (ms + mu) * k**2) / (2.0 * c * ms**2)
    return 2.0 * math.pi * math.sqrt(kappa * V) * math.sqrt(n2)


def quarter_car_c_opt(ms, mu, kt, k):
    """Damping minimising the quarter-car J1, ``c* = k sqrt((ms+mu)/kt)``.

    Parameters
    ----------
    ms, mu : float
        Sprung and unsprung mass [kg].
    kt : float
        Tyre stiffness [N/m].
    k : float
        Strut spring stiffness [N/m].

    Returns
    -------
    float
        c* [N s/m].
    """
    return k * math.sqrt((ms + mu) / kt)


def quarter_car_J1_opt(ms, mu, kt, k, V, kappa):
    """Minimum over c of the quarter-car J1.

    ``J1* = 2 pi sqrt(kappa V) sqrt(k sqrt(kt (ms + mu))) / ms``.

    Parameters
    ----------
    ms, mu : float
        Sprung and unsprung mass [kg].
    kt : float
        Tyre stiffness [N/m].
    k : float
        Strut spring stiffness [N/m].
    V : float
        Vehicle speed [m/s].
    kappa : float
        Road roughness [m^3/cycle].

    Returns
    -------
    float
        J1* [m/s^2].
    """
    return 2.0 * math.pi * math.sqrt(kappa * V) * math.sqrt(k * math.sqrt(kt * (ms + mu))) / ms


def quarter_car_transfer(s, ms, mu, kt, k, c):
    """Dense-solve quarter car: unsprung mu on tyre kt, sprung ms on k || c.

    Parameters
    ----------
    s : complex or array_like of complex
        Laplace variable(s) [rad/s], shape ``(...)``.
    ms, mu : float
        Sprung and unsprung mass [kg].
    kt : float
        Tyre stiffness [N/m].
    k : float
        Strut spring stiffness [N/m].
    c : float
        Strut damping [N s/m].

    Returns
    -------
    T : ndarray of complex, shape ``(..., 2)``
        ``[x_u / x0, x_s / x0]`` [-], from ``Z x = [kt, 0]``.
    y : ndarray of complex, shape ``(..., 2)``
        ``[(x_u - x0)/x0, (x_s - x0)/x0]`` [-], computed cancellation-free
        as ``-s^2 Z^{-1} [mu, ms]``.
    """
    s = np.asarray(s, dtype=complex)
    T, u = _quarter_car_solve(s, ms, mu, kt, k, c)
    return T, -(s * s)[..., None] * u


def _quarter_car_solve(s, ms, mu, kt, k, c):
    """Return ``(Z^{-1} [kt, 0], Z^{-1} [mu, ms])`` for the quarter car."""
    zs = c * s + k
    Z = np.zeros(s.shape + (2, 2), dtype=complex)
    Z[..., 0, 0] = mu * s * s + zs + kt
    Z[..., 0, 1] = -zs
    Z[..., 1, 0] = -zs
    Z[..., 1, 1] = ms * s * s + zs
    rhs = np.zeros(s.shape + (2, 2), dtype=complex)
    rhs[..., 0, 0] = kt
    rhs[..., 0, 1] = mu
    rhs[..., 1, 1] = ms
    sol = np.linalg.solve(Z, rhs)
    return sol[..., 0], sol[..., 1]


def quarter_car_indices(ms, mu, kt, k, c, V, kappa):
    """Quarter-car J1 and J3 by dense solve and quadrature.

    Parameters
    ----------
    ms, mu : float
        Sprung and unsprung mass [kg].
    kt : float
        Tyre stiffness [N/m].
    k : float
        Strut spring stiffness [N/m].
    c : float
        Strut damping [N s/m].
    V : float
        Vehicle speed [m/s].
    kappa : float
        Road roughness [m^3/cycle].

    Returns
    -------
    dict
        ``J1`` [m/s^2] from ``||s T_{x0->xs}||_2`` and ``J3`` [N] from
        ``||(1/s) kt (T_{x0->xu} - 1)||_2``; the latter is evaluated as
        ``-s kt u_u`` with ``u = Z^{-1} [mu, ms]`` (no division by s).
    """

    def f1(w):
        s = 1j * np.asarray(w, dtype=float)
        T, _ = quarter_car_transfer(s, ms, mu, kt, k, c)
        return np.abs(s * T[..., 1]) ** 2

    def f3(w):
        s = 1j * np.asarray(w, dtype=float)
        _, u = _quarter_car_solve(s, ms, mu, kt, k, c)
        # (1/s) kt (x_u - x0)/x0 = (1/s) kt (-s^2 u_u) = -s kt u_u
        return np.abs(s * kt * u[..., 0]) ** 2

    gain = 2.0 * math.pi * math.sqrt(kappa * V)
    return {"J1": gain * math.sqrt(h2_norm_squared(f1)[0]), "J3": gain * math.sqrt(h2_norm_squared(f3)[0])}

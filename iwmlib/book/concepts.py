"""What the concepts chapter (chapter 0) computes: symbolic admittances, the road as white noise, band-limiting, PR.

Each function here is a check of one idea the later chapters assume, done
by a second route where one exists: the admittances of the layouts derived
in SymPy from the series and parallel rules alone and compared with
:func:`iwmlib.networks.admittance`; the H2 norm against the running RMS of
a simulated road; the indices at other speeds and roughnesses; the share of
the gap's mean square above the 25 Hz band of Jm; the real part of an
admittance on the imaginary axis.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import cast

import numpy as np

from ..indices import evaluate
from ..model import Design, LumpedModel
from ..networks import (
    LAYOUTS,
    Damper,
    Inerter,
    Network,
    Parallel,
    Series,
    Spring,
    admittance,
    is_positive_real_biquadratic,
    symbols,
)
from ..quantities import INDICES, percent_change
from ..road import Road, RoadProfile
from .numbers import Glue
from .tables import Table, fmt

__all__ = [
    "device_glues",
    "road_record_glues",
    "gap_band_glues",
    "symbolic_admittance",
    "layout_admittances",
    "admittance_markdown",
    "admittance_agreement",
    "running_rms",
    "plot_running_rms",
    "scaling_table",
    "gap_band_shares",
    "plot_gap_psd",
    "plot_positive_real",
]


def symbolic_admittance(tree: Network):
    """Y(s) of a network as a SymPy expression, from the two rules alone.

    A spring k has Y = k/s, a damper c has Y = c, an inerter b has Y = b s;
    admittances in parallel add, and so do impedances 1/Y in series.

    Examples
    --------
    >>> symbolic_admittance(LAYOUTS["III-5"])  # c in parallel with (k in series with b)
    (b*k*s + c*(b*s**2 + k))/(b*s**2 + k)
    """
    import sympy as sp

    s = sp.Symbol("s")
    if isinstance(tree, Spring):
        return sp.Symbol(tree.symbol, positive=True) / s
    if isinstance(tree, Damper):
        return sp.Symbol(tree.symbol, positive=True)
    if isinstance(tree, Inerter):
        return sp.Symbol(tree.symbol, positive=True) * s
    if not isinstance(tree, (Parallel, Series)):  # e.g. a Biquadratic (before: AttributeError on .children)
        raise TypeError(f"no symbolic admittance for {type(tree).__name__}")
    parts = [symbolic_admittance(child) for child in tree.children]
    if isinstance(tree, Parallel):
        return sp.simplify(sp.Add(*parts))
    return sp.simplify(1 / sp.Add(*(1 / p for p in parts)))


def layout_admittances(names: Sequence[str] | None = None) -> dict:
    """``{layout: Y(s)}`` (SymPy, simplified and in lowest terms) of the named layouts (default: all nine)."""
    import sympy as sp

    return {name: sp.factor(sp.cancel(symbolic_admittance(LAYOUTS[name]))) for name in names or LAYOUTS}


def admittance_markdown(admittances: Mapping[str, object]) -> str:
    """A Markdown table of the layouts' admittances in LaTeX (for ``IPython.display.Markdown``)."""
    import sympy as sp

    rows = ["| layout | $Y(s)$ |", "|---|---|"]
    rows += [f"| {name} | ${sp.latex(expr)}$ |" for name, expr in admittances.items()]
    return "\n".join(rows)


def admittance_agreement(admittances: Mapping[str, object], points: int = 50, seed: int = 0) -> float:
    """Largest relative difference of the SymPy admittances from :func:`iwmlib.networks.admittance` [-].

    At ``points`` random values of s (on and off the imaginary axis) and of
    the elements (log-uniform over the optimiser's ranges), for every layout.
    """
    import sympy as sp

    rng = np.random.default_rng(seed)
    s = sp.Symbol("s")
    worst = 0.0
    for name, expr in admittances.items():
        syms = symbols(LAYOUTS[name])
        fn = sp.lambdify([s, *(sp.Symbol(x, positive=True) for x in syms)], expr, "numpy")
        values = {
            x: 10.0 ** rng.uniform({"k": 2, "c": 1, "b": -1}[x], {"k": 8, "c": 6, "b": 5}[x], points) for x in syms
        }
        sv = 10.0 ** rng.uniform(-1, 3, points) * np.exp(1j * rng.uniform(0.0, np.pi / 2, points))
        ours = admittance(LAYOUTS[name], values, sv)
        theirs = fn(sv, *(values[x] for x in syms))
        worst = max(worst, float(np.max(np.abs(ours - theirs) / np.abs(theirs))))
    return worst


def running_rms(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    """RMS of ``y`` over [0, t] at every sample (the estimate an ever longer record gives)."""
    y = np.asarray(y, dtype=float)
    return np.sqrt(np.cumsum(y**2) / np.arange(1, y.size + 1))


def plot_running_rms(
    t: np.ndarray, y: np.ndarray, index: float, sigma: float, name: str, unit: str, figsize=(8.5, 3.4)
):
    """The running RMS of a simulated output against its index, with the ±2σ band of a record that long.

    ``sigma`` is the relative standard error of the RMS of a record of 1 s
    (:func:`iwmlib.spectra.rms_relative_standard_error`); it falls as 1/sqrt(T).
    """
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=figsize)
    keep = t >= t[-1] / 200
    band = 2 * sigma / np.sqrt(t[keep])
    ax.fill_between(
        t[keep], index * (1 - band), index * (1 + band), color="0.85", label="index ± 2σ of a record this long"
    )
    ax.plot(t[keep], running_rms(t, y)[keep], lw=1.2, label="RMS of the simulated record so far")
    ax.axhline(index, color="k", lw=1.0, ls="--", label="index (H2 norm)")
    ax.set_xscale("log")
    ax.set_xlabel("record length [s]")
    ax.set_ylabel(f"{name} [{unit}]")
    ax.set_ylim(index * 0.6, index * 1.4)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8.5)
    return fig


def scaling_table(designs: Mapping[str, Design], model: LumpedModel, roads: Sequence[Road], caption: str = "") -> Table:
    """Each design's J1, J3, Jm and their change against the default design, on each road."""
    rows = []
    for road in roads:
        base = evaluate(Design(), model, road).as_dict()
        for label, design in designs.items():
            ind = evaluate(design, model, road).as_dict()
            cells = []
            for key in ("J1", "J3", "Jm"):
                q = INDICES[key]
                change = percent_change(ind[key], base[key])
                cells.append(f"{fmt(q.display(ind[key]))} ({change:+.6f} %)".replace("-", "−"))
            rows.append([f"{road.speed_kmh:g} km/h, κ = {road.kappa:g}", label, *cells])
    header = ["road", "design", "$J_1$ [m/s²] (change)", "$J_3$ [N] (change)", "$J_m$ [µm] (change)"]
    return Table(header, rows, caption, "", "llrrr")


def gap_band_shares(design: Design, model: LumpedModel | None = None, road: Road | None = None) -> dict[str, float]:
    """How the gap's mean square splits at 25 Hz, and Jm against the band RMS.

    Returns ``below`` and ``above`` (shares of the full-band mean square
    below and above 25 Hz [-]), ``Jm`` (the paper's Eq. 6 [m]),
    ``band_rms`` (the RMS within 0-25 Hz [m]), ``Jm_H2`` (the full band [m]).
    """
    from ..spectra import analytic_rms

    full = analytic_rms(design, model, road)["gap"]
    band = analytic_rms(design, model, road, band=(0.0, 25.0))["gap"]
    jm = cast(float, evaluate(design, model, road).Jm)  # not None: the model has a gap (analytic_rms gave it)
    return {"below": (band / full) ** 2, "above": 1 - (band / full) ** 2, "Jm": jm, "band_rms": band, "Jm_H2": full}


def plot_gap_psd(
    designs: Mapping[str, Design], model: LumpedModel | None = None, road: Road | None = None, figsize=(8.5, 3.6)
):
    """The gap deformation's PSD of each design, the 25 Hz band of Jm shaded."""
    import matplotlib.pyplot as plt

    from ..spectra import analytic_psd

    f = np.geomspace(0.3, 300.0, 1500)
    fig, ax = plt.subplots(figsize=figsize)
    ax.axvspan(f[0], 25.0, color="0.92", label="0–25 Hz: the band of $J_m$")
    for label, design in designs.items():
        ax.loglog(f, analytic_psd(design, model, road, f)["gap"] * 1e12, label=label)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("gap PSD [µm²/Hz]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8.5)
    return fig


def plot_positive_real(curves: Mapping[str, tuple[Sequence[float], Sequence[float]]], figsize=(8.5, 3.6)):
    """Re Y(jω) of biquadratic admittances (num, den: descending powers of s), PR or not as the test says."""
    import matplotlib.pyplot as plt

    w = np.geomspace(0.1, 1e3, 800)
    fig, ax = plt.subplots(figsize=figsize)
    for label, (num, den) in curves.items():
        y = np.polyval(num, 1j * w) / np.polyval(den, 1j * w)
        pr = bool(is_positive_real_biquadratic(num, den))
        ax.semilogx(
            w,
            y.real,
            lw=1.4,
            ls="-" if pr else "--",
            label=f"{label}: {'positive real' if pr else 'not positive real'}",
        )
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_xlabel("ω [rad/s]")
    ax.set_ylabel("Re Y(jω) [N s/m]")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8.5)
    return fig


def device_glues(flywheel_mass: float, flywheel_radius: float, screw_lead: float) -> list[Glue]:
    """What chapter 0 glues of a built inerter: the flywheel [kg, m] and its inertia [kg cm²], the inertance [kg] of
    a ball screw of lead ``screw_lead`` [m] and of a rack and pinion (20 mm pinion, 4:1 gears), and the ratio of the
    ball screw's inertance to the flywheel's mass [-].

    Parameters
    ----------
    flywheel_mass : float
        Mass of the disc flywheel [kg].
    flywheel_radius : float
        Its radius [m].
    screw_lead : float
        Travel of the nut per turn of the screw [m].

    Examples
    --------
    >>> glued = {g.name: g.value for g in device_glues(0.5, 0.05, 0.005)}
    >>> round(glued["b_screw"], 1), round(glued["b_ratio"])
    (987.0, 1974)
    """
    from ..devices import ballscrew_inertance, disc_inertia, rack_pinion_inertance

    J = disc_inertia(flywheel_mass, flywheel_radius)
    b_screw = ballscrew_inertance(J, screw_lead)
    return [
        Glue("flywheel_mass", flywheel_mass, "kg"),
        Glue("flywheel_radius", flywheel_radius, "m"),
        Glue("screw_lead", screw_lead, "m"),
        Glue("flywheel_J", J * 1e4, "kg cm²"),
        Glue("b_screw", b_screw, "kg"),
        Glue("b_rack", rack_pinion_inertance(J, 0.02, 4.0), "kg"),
        Glue("b_ratio", b_screw / flywheel_mass),
    ]


def road_record_glues(profile: RoadProfile, model: LumpedModel, road: Road, duration: float) -> list[Glue]:
    """The default design simulated on a random road against its H2 norms: the record's length [s], its RMS body
    acceleration [m/s²] against J1, the differences [%] for J1 and J3, the standard error [%] of the RMS of a record
    that long, and the figure of the running RMS (``fig_running_rms``).

    Parameters
    ----------
    profile : RoadProfile
        The simulated road (:func:`iwmlib.road.random_road` of ``road``, ``duration`` long).
    model : LumpedModel
        The vehicle model.
    road : Road
        The road the profile was drawn from (speed [m/s], roughness [m³/cycle]).
    duration : float
        Length of the record [s].
    """
    from ..simulate import simulate
    from ..spectra import rms_relative_standard_error

    response = simulate(Design(), model, profile, initial_state="stationary")
    index = evaluate(Design(), model, road)
    sigma_1s = rms_relative_standard_error(Design(), model, road, 1.0)
    measured = response.rms()
    figure = plot_running_rms(
        response.t + 1 / profile.fs, response.acceleration, index.J1, sigma_1s["acceleration"],
        "body acceleration", "m/s²",
    )  # fmt: skip
    return [
        Glue("duration_used", duration, "s"),
        Glue("sim_J1", measured["acceleration"], "m/s²", "design"),
        Glue("index_J1", index.J1, "m/s²"),
        Glue("sim_J1_diff", percent_change(measured["acceleration"], index.J1), "%", "design"),
        Glue("sim_J1_sigma", 100 * sigma_1s["acceleration"] / duration**0.5, "%"),
        Glue("sim_J3_diff", percent_change(measured["tyre_force"], index.J3), "%", "design"),
        Glue("fig_running_rms", figure),
    ]


def gap_band_glues(designs: Mapping[str, Design], model: LumpedModel, road: Road) -> list[Glue]:
    """The share [%] of the gap's mean square above 25 Hz of the default design and of the example inerter design,
    and the default design's RMS within 0-25 Hz over its Jm [-] (:func:`gap_band_shares`).

    Parameters
    ----------
    designs : mapping
        ``"default design"`` and ``"example inerter design"`` -> Design.
    model : LumpedModel
        The vehicle model.
    road : Road
        The road.
    """
    shares = {label: gap_band_shares(d, model, road) for label, d in designs.items()}
    default = shares["default design"]
    return [
        Glue("default_above", 100 * default["above"], "%"),
        Glue("example_above", 100 * shares["example inerter design"]["above"], "%", "design"),
        Glue("band_ratio", default["band_rms"] / default["Jm"]),
    ]

"""Time histories and PSDs (Figure 4, the road-simulation chapter and the full-band chapter's gap PSDs).

* :func:`plot_response_comparison` draws the time history, PSD and road profile of several designs.
* :func:`plot_simulated_psds` draws it with the Welch estimates against the analytic PSDs.
* :func:`plot_gap_psds` draws the analytic gap PSDs of several designs.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np

from ...model import Design, LumpedModel
from ...quantities import OUTPUTS

if TYPE_CHECKING:  # pragma: no cover - for type checkers
    from ...simulate import Response

__all__ = ["plot_simulated_psds", "plot_response_comparison", "plot_gap_psds"]


def plot_simulated_psds(
    responses: Mapping[str, Response],
    designs: Mapping[str, Design],
    model: LumpedModel,
    road,
    output: str,
    fs: float,
    skip: float = 2.0,
    f_grid=None,
    f_range: tuple[float, float] = (0.2, 200.0),
):
    """:func:`plot_response_comparison` with the PSDs: Welch estimates of the simulated ``output`` against the
    analytic PSDs of its designs, with confidence bands (:func:`iwmlib.spectra.psd_comparison`).

    Parameters
    ----------
    responses : mapping of str to :class:`iwmlib.simulate.Response`
        Legend label to response (all to the same road profile).
    designs : mapping of str to Design
        The design behind each response (same labels).
    model : LumpedModel
        The vehicle model.
    road : Road
        Speed [m/s] and roughness [m^3/cycle] of the simulated road.
    output : {"gap", "acceleration", "tyre_force"}
        The output shown.
    fs : float
        Sample rate of the simulation [Hz].
    skip : float
        Start-up transient left out of the estimates [s].
    f_grid : array_like, optional
        Frequencies of the analytic curves [Hz] (see :func:`iwmlib.spectra.psd_comparison`).
    f_range : (float, float)
        Frequency span shown [Hz].
    """
    from ...spectra import psd_comparison

    psds = psd_comparison(responses, designs, model, road, output, fs, skip=skip, f_grid=f_grid)
    return plot_response_comparison(
        responses,
        output,
        psd_estimates=psds["estimates"],
        psd_analytic=psds["analytic"],
        psd_bands=psds["bands"],
        f_range=f_range,
    )


def plot_response_comparison(
    responses: Mapping[str, Response],
    output: str = "gap",
    *,
    psd_estimates: Mapping[str, tuple] | None = None,
    psd_analytic: Mapping[str, tuple] | None = None,
    psd_bands: Mapping[str, tuple] | None = None,
    t_window: tuple[float, float] | None = None,
    f_range: tuple[float, float] = (0.2, 200.0),
    band_hz: float | None = 25.0,
    show_road: bool = True,
    figsize=None,
):
    """Time history, PSD and road profile of several designs (the paper's Figure 4).

    Parameters
    ----------
    responses : mapping of str to :class:`iwmlib.simulate.Response`
        Legend label to response (all to the same road profile).
    output : {"gap", "acceleration", "tyre_force"}
    psd_estimates : mapping of str to (f, P), optional
        Welch estimates per label [Hz, unit²/Hz] (SI units).
    psd_analytic : mapping of str to (f, P), optional
        Analytic PSDs per label, drawn dashed.
    psd_bands : mapping of str to (f, lower, upper), optional
        Confidence bands of the estimates, shaded.
    t_window : (float, float), optional
        Time span shown [s] (default: 5 s after the first 2 s).
    show_road : bool
        Add a third panel with the road displacement.

    Returns
    -------
    matplotlib Figure
    """
    import matplotlib.pyplot as plt

    name, factor, unit = OUTPUTS[output].label, OUTPUTS[output].scale, OUTPUTS[output].display_unit
    fig = plt.figure(figsize=figsize or (10.0, 7.2))
    grid = fig.add_gridspec(2, 2 if show_road else 1, height_ratios=(1.0, 1.25))
    axes = [fig.add_subplot(grid[0, :]), fig.add_subplot(grid[1, 0])]
    if show_road:
        axes.append(fig.add_subplot(grid[1, 1]))
    first = next(iter(responses.values()))
    t = first.t
    t0, t1 = t_window or (min(2.0, t[-1] / 2), min(5.0, t[-1]))
    keep = (t >= t0) & (t <= t1)
    colours = {}
    for label, resp in responses.items():
        y = resp.outputs[output] * factor
        (line,) = axes[0].plot(t[keep], y[keep], lw=0.9, label=label)
        colours[label] = line.get_color()
    axes[0].set_xlabel("time [s]")
    axes[0].set_ylabel(f"{name} [{unit}]")
    axes[0].set_title(f"(a) {name}, time history")
    axes[0].grid(True, alpha=0.3)
    ax = axes[1]
    for label, (f, P) in (psd_estimates or {}).items():
        ok = (f >= f_range[0]) & (f <= f_range[1])
        ax.loglog(f[ok], P[ok] * factor**2, lw=0.9, color=colours.get(label), label=f"{label} (Welch)")
    for label, (f, lo, hi) in (psd_bands or {}).items():
        ok = (f >= f_range[0]) & (f <= f_range[1])
        ax.fill_between(f[ok], lo[ok] * factor**2, hi[ok] * factor**2, color=colours.get(label), alpha=0.15, lw=0)
    for label, (f, P) in (psd_analytic or {}).items():
        ok = (f >= f_range[0]) & (f <= f_range[1])
        ax.loglog(f[ok], P[ok] * factor**2, "--", lw=1.2, color="black" if label not in colours else colours[label])
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel(f"PSD of {name} [{unit}²/Hz]")
    ax.set_title("(b) power spectral density")
    ax.grid(True, which="both", alpha=0.3)
    if band_hz:
        ax.axvspan(band_hz, f_range[1], color="0.92", zorder=0)
    ax.set_xlim(*f_range)
    if show_road:
        road = first.road_profile
        axes[2].plot(road.t[keep], road.displacement[keep] * 1e3, color="0.3", lw=0.9)
        axes[2].set_xlabel("time [s]")
        axes[2].set_ylabel("road displacement $x_0$ [mm]")
        speed = road.road.speed if road.road is not None else None
        title = "(c) road profile" + (f" at {speed * 3.6:g} km/h" if speed else "")
        axes[2].set_title(title)
        axes[2].grid(True, alpha=0.3)
    handles, labels = axes[0].get_legend_handles_labels()
    axes[0].legend(handles, labels, loc="upper right", ncol=min(len(labels), 4), fontsize=9, framealpha=0.9)
    fig.tight_layout()
    return fig


def plot_gap_psds(
    designs: Mapping[str, Design],
    model: LumpedModel,
    road,
    band_hz: float = 25.0,
    f_hz=None,
    figsize=(7.5, 4.2),
):
    """One-sided analytic PSDs of the gap deformation of several designs, with the Jm band marked.

    Parameters
    ----------
    designs : mapping of str to Design
        Label -> design.
    model : LumpedModel
    road : Road
        Speed [m/s] and roughness [m^3/cycle].
    band_hz : float
        Upper end of the Jm band [Hz] (25 Hz in the paper); drawn as a line.
    f_hz : array_like, optional
        Frequencies [Hz]; 0.1-1000 Hz, log-spaced, by default.

    Returns
    -------
    matplotlib Figure
        Gap PSD [µm²/Hz] against frequency [Hz], log-log.
    """
    import matplotlib.pyplot as plt

    from ...spectra import analytic_psd

    f = np.geomspace(0.1, 1000.0, 3000) if f_hz is None else np.asarray(f_hz, dtype=float)
    fig, ax = plt.subplots(figsize=figsize)
    for label, design in designs.items():
        ax.loglog(f, analytic_psd(design, model, road, f)["gap"] * 1e12, label=label)
    ax.axvline(band_hz, color="0.4", ls="--", lw=1)
    ax.text(
        band_hz * 1.08,
        0.97,
        f"{band_hz:g} Hz: end of the $J_m$ band",
        transform=ax.get_xaxis_transform(),
        va="top",
        fontsize=8,
        color="0.3",
    )
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("gap deformation PSD [µm²/Hz]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig

"""Matplotlib helpers for the notebooks and the book, one module per kind of figure.

* :mod:`~iwmlib.book.plots.style`: :func:`use_book_style`, the book's matplotlib settings.
* :mod:`~iwmlib.book.plots.schematics`: :func:`draw_network` draws any series/parallel tree of springs,
  dampers and inerters (:mod:`iwmlib.networks`) as a mechanical network diagram; :func:`draw_layouts`
  draws a grid of named layouts (the project's version of the paper's lost Figure 2).
* :mod:`~iwmlib.book.plots.models`: :func:`draw_model` draws the lumped-mass models (the paper's
  Figures 1 and 3); :func:`model_figure`, :func:`models_figure`.
* :mod:`~iwmlib.book.plots.responses`: :func:`frequency_responses` computes the gains from road
  displacement to body acceleration, tyre load and gap deformation, and :func:`plot_frequency_responses`
  draws them on log axes.
* :mod:`~iwmlib.book.plots.psds`: time histories and PSDs (:func:`plot_response_comparison`,
  :func:`plot_simulated_psds`, :func:`plot_gap_psds`).
* :mod:`~iwmlib.book.plots.labels`: :func:`design_label`.

The figures of one study each (:mod:`iwmlib.book.studies`) are re-exported here (``plots.plot_relaxation``,
...), so a notebook needs only ``from iwmlib.book import plots``. As this package imports those study
modules, a module of :mod:`iwmlib.book.studies` imports from the submodule it needs
(``from ..plots.responses import frequency_responses``), never from here.

Everything here only draws; the numbers come from the rest of ``iwmlib``.
"""

from __future__ import annotations

from ..studies.pareto import plot_pareto_fronts
from ..studies.passive_bound import plot_bound_admittances
from ..studies.relaxation import plot_relaxation
from ..studies.robustness import plot_robustness
from ..studies.sensitivity import plot_sensitivity, sensitivity_panels
from .labels import design_label
from .models import draw_model
from .models import model_figure as model_figure
from .models import models_figure as models_figure
from .psds import plot_gap_psds as plot_gap_psds
from .psds import plot_response_comparison as plot_response_comparison
from .psds import plot_simulated_psds
from .responses import RESPONSE_LABELS, frequency_responses, plot_frequency_responses
from .schematics import Block, draw_layouts, draw_network, network_size
from .style import use_book_style

# the names of the single module this package was; model_figure, models_figure, plot_gap_psds and
# plot_response_comparison were public without being listed, and are re-exported above as they were
__all__ = [
    "use_book_style",
    "Block",
    "network_size",
    "draw_network",
    "draw_layouts",
    "draw_model",
    "frequency_responses",
    "plot_frequency_responses",
    "RESPONSE_LABELS",
    "design_label",
    "plot_relaxation",
    "plot_sensitivity",
    "sensitivity_panels",
    "plot_pareto_fronts",
    "plot_bound_admittances",
    "plot_robustness",
    "plot_simulated_psds",
]

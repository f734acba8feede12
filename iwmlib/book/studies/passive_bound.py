"""Tables and figures of the ``passive_bound`` study (chapter 12): the bounds against the best layouts, their
coefficients and realisations, and the admittances of the bounds and of the best layouts.

The figure is re-exported by :mod:`iwmlib.book.plots` (``plots.plot_bound_admittances``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from ...model import Design
from ...optimise import BIQUADRATIC_BOUNDS
from ...quantities import INDICES, SLOT_SYMBOLS, SLOTS, percent_change
from ..links import ExplorerLink
from ..numbers import Glue
from ..tables import Table, fmt, percent

__all__ = [
    "plot_bound_admittances",
    "problem_key",
    "bound_glues",
    "bound_table",
    "coefficient_table",
    "realisation_table",
    "realisation_glues",
]


def problem_key(problem: str) -> str:
    """The glue-name prefix of a ``passive_bound`` problem.

    Examples
    --------
    >>> problem_key("strut, J1")
    'strut_J1'
    """
    return problem.replace(", ", "_")


def bound_glues(bounds: Mapping[str, Mapping]) -> list[Glue]:
    """What chapter 12 glues of each bound: its index [display unit] and change [%] against the default, the best
    layout's, the gap [%], where the bound comes from, its active constraints and element count; then the search
    bounds, which search won, and the problems of the largest and the smallest gap.

    Parameters
    ----------
    bounds : mapping
        Problem -> its record (:func:`iwmlib.studies.records.bound_records`).
    """
    out = [
        Glue("bounds_text", "; ".join(f"{sym} from {lo:g} to {hi:g}" for sym, (lo, hi) in BIQUADRATIC_BOUNDS.items()))
    ]
    for name, rec in bounds.items():
        key, objective = problem_key(name), rec["objective"]
        q = INDICES[objective]
        default, unit = rec["default"][objective], q.display_unit
        layout_design = {**{slot: rec[slot] for slot in SLOTS}, **rec["best_layout_design"]}  # the default elsewhere
        elements = sum(rec["realisation"][slot].get("elements", 0) for slot in rec["locations"])
        source = "the search" if rec["bound_source"] == "search" else "the converted layout optimum"
        out += [
            Glue(f"{key}_unit", unit),
            Glue(f"{key}_default", q.display(default), unit),
            Glue(f"{key}_bound", q.display(rec["bound"]), unit, "optimum"),
            Glue(f"{key}_layout", q.display(rec["best_layout"]), unit, "optimum"),
            Glue(f"{key}_layout_case", rec["best_layout_case"], kind="design"),
            Glue(f"{key}_layout_explorer", ExplorerLink(layout_design)),
            Glue(f"{key}_bound_change", percent_change(rec["bound"], default), "%", "optimum"),
            Glue(f"{key}_layout_change", percent_change(rec["best_layout"], default), "%", "optimum"),
            Glue(f"{key}_gap", rec["gap_percent"], "%", "design"),
            Glue(f"{key}_source", source, kind="design"),
            Glue(f"{key}_active", ", ".join(rec["active_constraints"]) or "none", kind="design"),
            Glue(f"{key}_elements", elements, kind="design"),
        ]
    winners = (
        f"{name}: {rec['search'] if rec['bound_source'] == 'search' else 'the layout optimum'}"
        for name, rec in bounds.items()
    )
    largest = min(bounds.values(), key=lambda r: r["gap_percent"])
    smallest = max(bounds.values(), key=lambda r: r["gap_percent"])
    return out + [
        Glue("search_winners", "; ".join(winners)),
        Glue("largest_gap_problem", largest["problem"], kind="design"),
        Glue("largest_gap", largest["gap_percent"], "%", "design"),
        Glue("smallest_gap_problem", smallest["problem"], kind="design"),
        Glue("smallest_gap", smallest["gap_percent"], "%", "design"),
    ]


def bound_table(bounds: Mapping[str, Mapping], paper_note: str = "") -> Table:
    """Each problem's default, best three-element layout and positive-real biquadratic bound, with the changes [%]
    against the default, the gap [%] and the active constraints.

    Parameters
    ----------
    bounds : mapping
        Problem -> its record (:func:`iwmlib.studies.records.bound_records`).
    paper_note : str
        The page's note on the paper's values (:attr:`iwmlib.book.run.Run.paper_note`), first in the note.
    """
    rows = []
    for name, rec in bounds.items():
        q = INDICES[rec["objective"]]
        default = rec["default"][rec["objective"]]
        layout_change = percent(percent_change(rec["best_layout"], default))
        rows.append(
            [
                f"{name}",
                f"${q.tex}$ [{q.display_unit}]",
                fmt(q.display(default)),
                f"{rec['best_layout_case']}<br>{fmt(q.display(rec['best_layout']))} ({layout_change})",
                f"{fmt(q.display(rec['bound']))} ({percent(percent_change(rec['bound'], default))})",
                percent(rec["gap_percent"]),
                ", ".join(rec["active_constraints"]) or "–",
                "search" if rec["bound_source"] == "search" else "layout",
            ]
        )
    header = [
        "problem",
        "index",
        "default",
        "best three-element layout (change)",
        "PR biquadratic bound (change)",
        "gap to the bound",
        "active constraints",
        "bound from",
    ]
    caption = "The best positive-real biquadratic admittances against the best three-element layouts"
    note = (
        paper_note + " Gap: bound over best layout, minus one (negative: the bound is lower). "
        "The paper reports no such bound."
    )
    return Table(header, rows, caption=caption, note=note, align="llrlrrll")


def coefficient_table(bounds: Mapping[str, Mapping]) -> Table:
    """The coefficients of each location's bound admittance (a2 [kg], a1 [N s/m], a0 [N/m], d2 [s], d1, d0 [1/s])
    and the searched quantities set to exactly zero.

    Parameters
    ----------
    bounds : mapping
        Problem -> its record (:func:`iwmlib.studies.records.bound_records`).
    """
    rows = []
    for name, rec in bounds.items():
        for slot in rec["locations"]:
            realised = rec["realised_design"][slot]
            rows.append(
                [name, SLOT_SYMBOLS[slot]]
                + [fmt(v) for v in realised["num"]]
                + [fmt(v) for v in realised["den"]]
                + [", ".join(rec["zeroed"][slot]) or "–"]
            )
    header = [
        "problem",
        "location",
        "a<sub>2</sub> [kg]",
        "a<sub>1</sub> [N s/m]",
        "a<sub>0</sub> [N/m]",
        "d<sub>2</sub> [s]",
        "d<sub>1</sub>",
        "d<sub>0</sub> [1/s]",
        "set to 0",
    ]
    note = (
        "Y(s) = (a2 s² + a1 s + a0) / (d2 s² + d1 s + d0), s in rad/s. 'Set to 0': searched quantities "
        "that ended at their lower bound and were put at exactly 0 (e: the excess over the positive-real edge), "
        "kept only where the design still holds every constraint and its objective moves by less than 1e-7 "
        "(relative)."
    )
    return Table(
        header, rows, caption="Coefficients of the bound admittances (d1 = 1)", note=note, align="ll" + "r" * 7
    )


def realisation_table(bounds: Mapping[str, Mapping]) -> Table:
    """The network realising each location's bound admittance, its elements, the method, the largest relative error
    of its admittance and the nearest three-element layout (with its largest relative distance over 0.1-25 Hz).

    Parameters
    ----------
    bounds : mapping
        Problem -> its record (:func:`iwmlib.studies.records.bound_records`).
    """
    rows = []
    for name, rec in bounds.items():
        for slot in rec["locations"]:
            r = rec["realisation"][slot]
            near = r.get("nearest_layout")
            near_text = f"{near['layout']} ({near['max_rel_diff']:.1e})" if near else "–"
            if "error" in r:
                rows.append([name, SLOT_SYMBOLS[slot], "not realised: " + r["error"], "–", "–", "–", near_text])
                continue
            counts = r["counts"]
            rows.append(
                [
                    name,
                    SLOT_SYMBOLS[slot],
                    r["network"].replace("‖", "&#8214;"),
                    f"{r['elements']} ({counts['spring']} k, {counts['damper']} c, {counts['inerter']} b)",
                    r["method"],
                    f"{r['max_rel_error']:.1e}",
                    near_text,
                ]
            )
    header = [
        "problem",
        "location",
        "network (‖ parallel, – series)",
        "elements",
        "method",
        "max. rel. error of Y",
        "nearest layout (distance)",
    ]
    note = (
        "Element values are in the study records (realisation.values). Series-parallel: Foster steps and "
        "minimum-real-part dampers only; Bott-Duffin: the construction was needed. Nearest layout: the "
        "three-element layout whose values, read off the coefficients, come closest to the bound's admittance; "
        "distance: the largest relative difference of Y over 0.1-25 Hz."
    )
    return Table(header, rows, caption="Realisations of the bound admittances", note=note, align="lllrlrl")


def realisation_glues(bounds: Mapping[str, Mapping]) -> list[Glue]:
    """What chapter 12 glues of the realisations: the largest relative change of an objective when quantities were
    set to zero, how many admittances were realised, the largest network and error, how many lie within 1 % of a
    layout, and the bound farthest from every layout (its problem, layout, distance and gap [%]).

    Parameters
    ----------
    bounds : mapping
        Problem -> its record (:func:`iwmlib.studies.records.bound_records`).
    """
    panels = [(rec, slot, rec["realisation"][slot]) for rec in bounds.values() for slot in rec["locations"]]
    realised = [r for _, _, r in panels]
    near = [r.get("nearest_layout") for r in realised]
    far_rec, far_slot, far = max(
        ((rec, slot, r) for rec, slot, r in panels if r.get("nearest_layout")),
        key=lambda panel: panel[2]["nearest_layout"]["max_rel_diff"],
    )
    return [
        Glue("snap_change", max(abs(r["realised_value"] / r["bound"] - 1) for r in bounds.values()), kind="design"),
        Glue("realised_count", sum("error" not in r for r in realised), kind="design"),
        Glue("realisation_count", len(realised)),
        Glue("max_elements", max((r.get("elements", 0) for r in realised), default=0), kind="design"),
        Glue("max_realisation_error", max((r.get("max_rel_error", 0.0) for r in realised), default=0.0), kind="error"),
        Glue("far_problem", f"{far_rec['problem']} ({SLOT_SYMBOLS[far_slot]})", kind="design"),
        Glue("far_distance", far["nearest_layout"]["max_rel_diff"], kind="design"),
        Glue("far_layout", far["nearest_layout"]["layout"], kind="design"),
        Glue("far_gap", far_rec["gap_percent"], "%", "design"),
        Glue("near_layout_count", sum(1 for n in near if n and n["max_rel_diff"] < 1e-2), kind="design"),
    ]


def _absorber_admittance(entry: Mapping, s: np.ndarray) -> np.ndarray:
    """Y(s) [N s/m] of an absorber record (a layout or a biquadratic)."""
    from ...optimise import design_from_record

    record = {**Design().as_record(), "strut": dict(entry)}
    return design_from_record(record)["strut"].admittance(s)


def plot_bound_admittances(records: Sequence[Mapping], f_hz=None, ncols: int = 3, figsize=None):
    """|Y(j w)| of each location of each ``passive_bound`` record: the bound against the best layout.

    Parameters
    ----------
    records : sequence of dict
        Records of the ``passive_bound`` study.
    f_hz : array, optional
        Frequencies [Hz]; 0.1 to 100 Hz by default (the grey band is the 0-25 Hz band of Jm).
    """
    import matplotlib.pyplot as plt

    f_hz = np.logspace(-1, 2, 400) if f_hz is None else np.asarray(f_hz, dtype=float)
    s = 2j * np.pi * f_hz
    panels = [(rec, slot) for rec in records for slot in rec["locations"]]
    nrows = -(-len(panels) // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=figsize or (3.6 * ncols, 2.7 * nrows), squeeze=False)
    for ax, (rec, slot) in zip(axes.flat, panels):
        layout = rec["best_layout_design"][slot]
        ax.axvspan(f_hz[0], 25.0, color="0.93", zorder=0)
        ax.loglog(
            f_hz, np.abs(_absorber_admittance(layout, s)), "--", color="C0", label=f"best layout: {layout['layout']}"
        )
        ax.loglog(f_hz, np.abs(_absorber_admittance(rec[slot], s)), "-", color="C3", label="PR biquadratic bound")
        ax.set_title(f"{rec['problem']}: {SLOT_SYMBOLS[slot]}", fontsize=10)
        ax.set_xlabel("frequency [Hz]")
        ax.set_ylabel("|Y(jω)| [N s/m]")
        ax.legend(fontsize=7, loc="best")
    for ax in list(axes.flat)[len(panels) :]:
        ax.set_visible(False)
    fig.tight_layout()
    return fig

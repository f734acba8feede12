"""Tables of the ``bushes`` study (chapter 2, Tables 2 and 3): the damper bushes and the inerter-integrated bushes
against the paper, and what the chapter glues of them; the designs' simulated gap (the paper's Figure 4).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np

from ...model import Design, LumpedModel
from ...optimise import design_from_record
from ...paper import PAPER_RESULTS
from ...quantities import INDICES
from ...road import Road, random_road
from ...simulate import Response, simulate
from ..links import ExplorerLink
from ..numbers import Glue
from ..plots.psds import plot_simulated_psds
from ..tables import Row, Table, comparison_table, results_table, sci

if TYPE_CHECKING:  # pragma: no cover
    from ..run import Run

__all__ = [
    "damper_table",
    "damper_glues",
    "inerter_table",
    "inerter_glues",
    "damper_designs_table",
    "inerter_designs_table",
    "all_bushes_table",
    "fig4_designs",
    "simulate_fig4",
    "plot_fig4",
    "gap_rms",
    "rms_glues",
]

#: The first seconds of a simulation left out of the PSDs and RMS values (the start-up transient) [s].
SKIP_S = 2.0


def damper_table(optima: Mapping[str, Mapping], run: Run) -> Table:
    """Table 2: the change of Jm [%] with the stator damper, the rotor damper and both, against the paper's.

    Parameters
    ----------
    optima : mapping
        :func:`iwmlib.studies.bushes.bush_optima`.
    run : Run
        The chapter's run (the paper's values where they apply, and its note).
    """
    single, both = run.paper("bushes.damper_single"), run.paper("bushes.damper_both")
    rows = [
        Row(f"change of $J_m$, {what}", paper, optima[key]["improvement"]["Jm"], "%", percent=True)
        for what, paper, key in (
            ("stator damper $G$ only", single, "damper_g"),
            ("rotor damper $Y$ only", single, "damper_y"),
            ("both damper bushes", both, "damper_both"),
        )
    ]
    return comparison_table(
        rows,
        caption="Table 2. Damper bushes optimised for $J_m$ ($J_1$, $J_3$ constrained)",
        note=run.paper_note + " Differences of percentages are in percentage points (pp).",
    )


def damper_glues(optima: Mapping[str, Mapping], run: Run) -> list[Glue]:
    """The change of Jm [%] with both damper bushes (with the paper's, a link, its active constraints) and the
    better single damper's.

    Parameters
    ----------
    optima : mapping
        :func:`iwmlib.studies.bushes.bush_optima`.
    run : Run
        The chapter's run (the paper's values where they apply).
    """
    both, g, y = optima["damper_both"], optima["damper_g"], optima["damper_y"]
    return [
        Glue("damper_both_change", both["improvement"]["Jm"], "%", "optimum"),
        Glue("paper_damper_both", run.paper_text("bushes.damper_both")),
        Glue("damper_single_change", min(g["improvement"]["Jm"], y["improvement"]["Jm"]), "%", "optimum"),
        Glue("damper_both_explorer", ExplorerLink(both)),
        Glue("damper_both_active", ", ".join(both["active_constraints"]) or "none", kind="design"),
    ]


def inerter_table(optima: Mapping[str, Mapping], run: Run) -> Table:
    """Table 3: the change of Jm [%] and Jm [µm] of the best pair of bushes against the paper's, and the change
    with the best inerter-integrated bush at G alone and at Y alone.

    Parameters
    ----------
    optima : mapping
        :func:`iwmlib.studies.bushes.bush_optima`.
    run : Run
        The chapter's run (the paper's values where they apply, and its note).
    """
    pair, jm = optima["pair"], INDICES["Jm"]
    paper_best = run.paper("bushes.inerter_best", "value")
    rows = [
        Row(
            "change of $J_m$, best pair of bushes",
            run.paper("bushes.inerter_best"),
            pair["improvement"]["Jm"],
            "%",
            percent=True,
        ),
        Row(
            "$J_m$, best pair of bushes",
            None if paper_best is None else jm.display(paper_best),
            jm.display(pair["Jm"]),
            jm.display_unit,
        ),
        Row(
            "change of $J_m$, best inerter bush $G$ alone",
            None,
            optima["single_g"]["improvement"]["Jm"],
            "%",
            percent=True,
        ),
        Row(
            "change of $J_m$, best inerter bush $Y$ alone",
            None,
            optima["single_y"]["improvement"]["Jm"],
            "%",
            percent=True,
        ),
    ]
    note = (
        run.paper_note
        + " On a single inerter bush the paper reports: "
        + PAPER_RESULTS["bushes.inerter_single"]["note"]
        + "."
    )
    return comparison_table(rows, caption="Table 3. Inerter-integrated bushes optimised for $J_m$", note=note)


def inerter_glues(optima: Mapping[str, Mapping], run: Run) -> list[Glue]:
    """What chapter 2 glues of the inerter-integrated bushes: links, the changes of Jm [%], the pair's Jm [µm] and
    layouts, and the best single stator bush's layout and stiffness [N/m].

    Parameters
    ----------
    optima : mapping
        :func:`iwmlib.studies.bushes.bush_optima`.
    run : Run
        The chapter's run (the paper's values where they apply).
    """
    pair, single_g, jm = optima["pair"], optima["single_g"], INDICES["Jm"]
    k = single_g["stator_bush"].get("k", float("nan"))
    return [Glue(f"{name}_explorer", ExplorerLink(optima[name])) for name in ("pair", "single_g", "single_y")] + [
        Glue("pair_change", pair["improvement"]["Jm"], "%", "optimum"),
        Glue("paper_pair", run.paper_text("bushes.inerter_best")),
        Glue("pair_Jm", jm.display(pair["Jm"]), jm.display_unit, "optimum"),
        Glue("pair_layouts", f"G = {pair['stator_bush']['layout']}, Y = {pair['rotor_bush']['layout']}", kind="design"),
        Glue("single_g_change", single_g["improvement"]["Jm"], "%", "optimum"),
        Glue("single_y_change", optima["single_y"]["improvement"]["Jm"], "%", "optimum"),
        Glue("single_g_layout", single_g["stator_bush"]["layout"], kind="design"),
        Glue("single_g_k", sci(k), "N/m", "design", number=k),
    ]


def damper_designs_table(optima: Mapping[str, Mapping]) -> Table:
    """Table 2's designs: the optimised damper bush at G, at Y, and both.

    Parameters
    ----------
    optima : mapping
        :func:`iwmlib.studies.bushes.bush_optima`.
    """
    return results_table(
        [optima["damper_g"], optima["damper_y"], optima["damper_both"]],
        caption="Table 2, designs: the optimised damper bushes",
    )


def inerter_designs_table(optima: Mapping[str, Mapping]) -> Table:
    """Table 3's designs: the best inerter-integrated bush at G alone, at Y alone, and the best pair.

    Parameters
    ----------
    optima : mapping
        :func:`iwmlib.studies.bushes.bush_optima`.
    """
    return results_table(
        [optima["single_g"], optima["single_y"], optima["pair"]],
        labels=["best $G$ alone", "best $Y$ alone", "best pair"],
        caption="Table 3, designs: the best inerter-integrated bushes",
    )


def all_bushes_table(records: Sequence[Mapping]) -> Table:
    """Every optimisation of the bush study, best Jm first (with its stage).

    Parameters
    ----------
    records : sequence of dict
        The records of the ``bushes`` study.
    """
    ranked = sorted(records, key=lambda r: r["Jm"])
    return results_table(
        ranked, caption="All optimisations of the bush study, best $J_m$ first", show_stage=True, show_case=False
    )


def fig4_designs(optima: Mapping[str, Mapping]) -> dict[str, Design]:
    """The designs of Figure 4, label -> design: the default dampers, the best damper bushes, the best pair.

    Parameters
    ----------
    optima : mapping
        :func:`iwmlib.studies.bushes.bush_optima`.
    """
    return {
        "default dampers": Design(),
        "best damper bushes": design_from_record(optima["damper_both"]),
        "best inerter bushes": design_from_record(optima["pair"]),
    }


def simulate_fig4(
    designs: Mapping[str, Design], model: LumpedModel, road: Road, duration_s: float, fs_hz: float, seed: int
) -> dict[str, Response]:
    """Each design simulated on one random road profile, label -> response.

    Parameters
    ----------
    designs : mapping
        Label -> design (:func:`fig4_designs`).
    model : LumpedModel
        The vehicle model.
    road : Road
        Speed and roughness of the random road.
    duration_s : float
        Length of the road profile [s].
    fs_hz : float
        Sample rate [Hz].
    seed : int
        Seed of the road profile.
    """
    profile = random_road(road, duration=duration_s, fs=fs_hz, seed=seed)
    return {label: simulate(design, model, profile) for label, design in designs.items()}


def plot_fig4(
    responses: Mapping[str, Response], designs: Mapping[str, Design], model: LumpedModel, road: Road, fs_hz: float
):
    """Figure 4: the simulated PSDs of the gap, 0.1 to 200 Hz, against the analytic ones.

    Parameters
    ----------
    responses : mapping
        Label -> simulated response (:func:`simulate_fig4`).
    designs : mapping
        Label -> design (:func:`fig4_designs`).
    model : LumpedModel
        The vehicle model.
    road : Road
        The road the responses were simulated on.
    fs_hz : float
        Sample rate [Hz] of the simulation.
    """
    f_grid = np.logspace(-1, np.log10(200.0), 500)
    return plot_simulated_psds(responses, designs, model, road, "gap", fs_hz, skip=SKIP_S, f_grid=f_grid)


def gap_rms(responses: Mapping[str, Response]) -> dict[str, float]:
    """The RMS of each simulated gap deformation [µm], the first :data:`SKIP_S` seconds left out.

    Parameters
    ----------
    responses : mapping
        Label -> simulated response (:func:`simulate_fig4`).
    """
    return {label: INDICES["Jm"].display(r.rms(skip=SKIP_S)["gap"]) for label, r in responses.items()}


def rms_glues(rms: Mapping[str, float], duration_s: float) -> list[Glue]:
    """What chapter 2 glues of the simulation: the RMS gap [µm] of the default dampers and of the best pair, and the
    simulated duration [s].

    Parameters
    ----------
    rms : mapping
        Label -> RMS gap [µm] (:func:`gap_rms`).
    duration_s : float
        Length of the simulation [s].
    """
    return [
        Glue("rms_default", rms["default dampers"], "µm"),
        Glue("rms_inerter", rms["best inerter bushes"], "µm", "design"),
        Glue("duration", duration_s, "s"),
    ]

"""Tables of the model chapter (chapter 1): Table 1, the Eq. 7 benchmark, the three models compared (with their
frequency responses) and the optimisers' recorded comparison.

Chapter 1 runs no study: its tables are those of the model and its default design.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping

import numpy as np

from ...indices import Indices
from ...model import Design, LumpedModel, iwm_model, quarter_car_model, three_mass_model
from ...paper import PAPER_DEFAULT
from ...parameters import VehicleParameters
from ...quantities import INDICES
from ..measurements import method_reports, report_note
from ..numbers import Glue
from ..plots.responses import frequency_responses
from ..tables import Row, Table, comparison_table, fmt, method_comparison_table, parameter_rows, sci

__all__ = [
    "table1",
    "eq7_table",
    "benchmark_glues",
    "three_models",
    "model_table",
    "model_glues",
    "model_responses",
    "method_table",
]


def table1(vehicle: VehicleParameters, overridden: Iterable[str] = ()) -> Table:
    """Table 1: the parameters of the five-mass model [kg, kN/m], the paper's value where it states one.

    Parameters
    ----------
    vehicle : VehicleParameters
        The parameters of this run.
    overridden : iterable of str
        Names overridden in this run (tagged "computed" and named in the note).
    """
    overridden = list(overridden)
    note = (
        "<b>reconstructed</b>: not published, chosen to reproduce Eq. 7 (see the reproducibility page); "
        "<b>stated in the paper</b>: given in the paper's text. "
        + ("Overridden in this run: " + ", ".join(overridden) + "." if overridden else "")
    )
    return comparison_table(
        parameter_rows(vehicle, overridden), caption="Table 1. Parameters of the five-mass IWM model", note=note
    )


def eq7_table(bench: Indices, applies: bool = True) -> Table:
    """Eq. 7: J1 [m/s²], J3 [N], Jm [µm] and Jm_H2 [µm] of the default design against the paper's.

    Parameters
    ----------
    bench : Indices
        The default design's indices (:func:`iwmlib.evaluate`).
    applies : bool
        The run is the paper's (speed, roughness, vehicle): its values are shown, else "not reported".
    """
    Jm, JmH2 = INDICES["Jm"], INDICES["Jm_H2"]
    jm_h2 = JmH2.display(bench.Jm_H2) if bench.Jm_H2 is not None else None
    rows = [
        Row("$J_1$ body acceleration", PAPER_DEFAULT["J1"] if applies else None, bench.J1, "m/s²"),
        Row("$J_3$ dynamic tyre load", PAPER_DEFAULT["J3"] if applies else None, bench.J3, "N"),
        Row(
            "$J_m$ gap deformation, 0–25 Hz (Eq. 6)",
            Jm.display(PAPER_DEFAULT["Jm"]) if applies else None,
            Jm.display(_value(bench.Jm)),
            Jm.display_unit,
        ),
        Row("$J_{m,H_2}$ gap deformation, full band (Eq. A9)", None, jm_h2, JmH2.display_unit),
    ]
    note = (
        "Paper: Eq. 7, printed to four significant figures."
        if applies
        else "This run differs from the paper's speed, roughness or vehicle, so the paper's values do not apply."
    )
    return comparison_table(rows, caption="Eq. 7. Indices of the default design (the benchmark)", note=note)


def _value(x: float | None) -> float:
    if x is None:
        raise ValueError("the five-mass model has a motor gap: Jm is defined")
    return x


def benchmark_glues(bench: Indices, check: Indices, speed_kmh: float, kappa: float, profile: str) -> list[Glue]:
    """What chapter 1 glues of the benchmark: the default design's indices [display units], the road, the largest
    relative disagreement of the polynomial and the state-space routes, the profile and the paper's Eq. 7.

    Parameters
    ----------
    bench, check : Indices
        The default design's indices by the polynomial route and by the state-space route.
    speed_kmh : float
        Vehicle speed [km/h].
    kappa : float
        Road roughness [m³/cycle].
    profile : str
        The optimisation profile of the run.
    """
    Jm, JmH2 = INDICES["Jm"], INDICES["Jm_H2"]
    out = [
        Glue(f"bench_{key}", INDICES[key].display(getattr(bench, key)), INDICES[key].display_unit)
        for key in ("J1", "J3", "Jm")
    ]
    return out + [
        Glue("bench_JmH2", JmH2.display(_value(bench.Jm_H2)), JmH2.display_unit),
        Glue("speed_kmh", speed_kmh, "km/h"),
        Glue("kappa", sci(kappa), "m³/cycle", number=kappa),
        Glue("J1", bench.J1, "m/s²"),
        Glue(
            "method_gap", max(abs(getattr(bench, k) / getattr(check, k) - 1) for k in ("J1", "J3", "Jm")), kind="error"
        ),
        Glue("profile", profile),
        Glue("paper_J1", PAPER_DEFAULT["J1"], INDICES["J1"].unit),
        Glue("paper_J3", PAPER_DEFAULT["J3"], INDICES["J3"].unit),
        Glue("paper_Jm", Jm.display(PAPER_DEFAULT["Jm"]), Jm.display_unit),
    ]


def three_models(vehicle: VehicleParameters) -> dict[str, LumpedModel]:
    """The quarter car, the three-mass and the five-mass IWM model of ``vehicle``, by their titles (a) to (c)."""
    return {
        "(a) quarter car": quarter_car_model(vehicle),
        "(b) three-mass IWM": three_mass_model(vehicle),
        "(c) five-mass IWM": iwm_model(vehicle),
    }


def model_table(indices: Mapping[str, Indices]) -> Table:
    """J1 [m/s²], J3 [N], Jm [µm] and Jm_H2 [µm] of each model with the default dampers.

    Parameters
    ----------
    indices : mapping
        Model title -> the default design's indices on it (the models of :func:`three_models`).
    """
    Jm, JmH2 = INDICES["Jm"], INDICES["Jm_H2"]
    rows = [
        [
            title,
            fmt(ind.J1),
            fmt(ind.J3),
            fmt(Jm.display(ind.Jm)) if ind.Jm is not None else "no motor gap",
            fmt(JmH2.display(ind.Jm_H2)) if ind.Jm_H2 is not None else "–",
        ]
        for title, ind in indices.items()
    ]
    return Table(
        ["model", "$J_1$ [m/s²]", "$J_3$ [N]", "$J_m$ [µm]", "$J_{m,H_2}$ [µm]"],
        rows,
        caption="Indices of the three models with the default dampers "
        "(computed here; the paper shows no numbers for this comparison)",
    )


def model_glues(indices: Mapping[str, Indices]) -> list[Glue]:
    """The three-mass model's Jm [µm], its ratio to the five-mass model's, and the quarter car's J1 [m/s²].

    Parameters
    ----------
    indices : mapping
        Model title -> the default design's indices on it (the models of :func:`three_models`).
    """
    Jm = INDICES["Jm"]
    three, five = _value(indices["(b) three-mass IWM"].Jm), _value(indices["(c) five-mass IWM"].Jm)
    return [
        Glue("three_mass_Jm", Jm.display(three), Jm.display_unit),
        Glue("ratio_Jm", three / five),
        Glue("qc_J1", indices["(a) quarter car"].J1, "m/s²"),
    ]


def model_responses(models: Mapping[str, LumpedModel], f_hz=None) -> dict[str, dict[str, np.ndarray]]:
    """The gains of each model with the default design (:func:`iwmlib.book.plots.frequency_responses`).

    Parameters
    ----------
    models : mapping
        Title -> model (:func:`three_models`).
    f_hz : array_like, optional
        Frequencies [Hz]; default 700 points from 0.1 Hz to 300 Hz, log-spaced.
    """
    f = np.logspace(-1, np.log10(300.0), 700) if f_hz is None else f_hz
    return {title: frequency_responses(model, Design(), f) for title, model in models.items()}


def method_table(root: str | os.PathLike | None = None) -> Table:
    """The paper's cascade against the fast optimiser (full profile): the recorded measurements, not recomputed.

    Parameters
    ----------
    root : path, optional
        Project root with ``benchmarks/results/`` (:func:`iwmlib.book.measurements.method_reports`).
    """
    reports = method_reports(root)
    note = report_note(reports) or "No recorded measurement in benchmarks/results/: run make bench-methods."
    caption = "The paper's cascade against the fast optimiser, full profile (measured, not recomputed at this build)"
    return method_comparison_table(reports, caption=caption, note=note)

"""Tables and figures of the ``practical`` study (chapter 14, "Buildable absorbers")."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import cast

import numpy as np

from ...indices import evaluate
from ...model import Design, LumpedModel
from ...optimise import Bounds
from ...optimise.space import design_from_record
from ...parameters import VehicleParameters
from ...quantities import INDICES, SLOT_SYMBOLS, SLOTS
from ...road import Road, bump_profile, step_profile
from ...studies.practical import CAPS, HEADLINES, PARASITICS, best_capped, best_nonideal, headline_optimum
from ...weighting import wk_gain
from ..links import ExplorerLink
from ..numbers import Glue
from ..tables import Table, design_text, fmt, percent

__all__ = [
    "HEADLINE_LABELS",
    "NONIDEAL_CAPTION",
    "NONIDEAL_NOTE",
    "headline_optima",
    "inertance_upper",
    "transient_peak_table",
    "cap_gain_table",
    "ride_table",
    "road_events",
    "transient_designs",
    "transient_peaks",
    "inertances",
    "inertance_table",
    "cap_table",
    "plot_cap_gains",
    "nonideal_table",
    "transient_table",
    "plot_transients",
    "BUILT_INERTANCE_RANGE",
    "ride_glues",
    "inertance_glues",
    "cap_glues",
    "nonideal_glues",
    "static_tyre_load",
    "transient_glues",
]

#: Plain-language name of each headline.
HEADLINE_LABELS: dict[str, str] = {
    "Jm_bushes": "best bush pair, Jm",
    "Jm_all": "all parameters, Jm",
    "J1_all": "all parameters, J1",
    "J3_all": "all parameters, J3",
}
#: Inertances [kg] of inerters built for vehicle suspensions: of the order of 1e2 to 1e3 kg (the reviews of
#: Smith 2020 and Wagg 2021), drawn as a band beside the caps.
BUILT_INERTANCE_RANGE: tuple[float, float] = (1e2, 1e3)
#: Caption and note of the table of non-ideal inerters (:func:`nonideal_table`).
NONIDEAL_CAPTION = "The headlines with non-ideal inerters (parasitic series stiffness $k_p$ and parallel damping $c_p$)"
NONIDEAL_NOTE = (
    "Re-evaluated: the ideal design with each inerter replaced by (inerter ‖ $c_p$) – $k_p$, against the same limits; "
    "re-optimised: the same layouts searched again with the parasitic elements fixed; best design found: the best "
    "of these, of the non-ideal designs of headlines with the same objective on fewer locations, and of plain "
    "dampers (which have no inerter to be non-ideal). The two parasitic cases are representative, not the "
    "measured values of one device."
)


def headline_optima(sources: Mapping[str, list]) -> dict[str, Mapping]:
    """Each headline's uncapped optimum in its own study, headline -> record (the chapters' headline numbers).

    Parameters
    ----------
    sources : mapping
        Records of the ``bushes``, ``jm_all`` and ``all`` studies, by study name
        (:func:`iwmlib.studies.practical.headline_optimum`).
    """
    return {headline: headline_optimum(sources, headline) for headline in HEADLINES}


def inertance_upper() -> float:
    """The optimiser's upper bound of an inertance [kg] (:class:`iwmlib.optimise.Bounds`), the largest cap."""
    return float(Bounds().b[1])


def ride_table(optima: Mapping[str, Mapping], model: LumpedModel, road: Road, caption: str = "") -> Table:
    """J1 [m/s²], J1_Wk [m/s²] and J2 [mm] of the default design and of each uncapped headline optimum."""
    rows = []
    for label, design in [("default design", Design())] + [
        (HEADLINE_LABELS[h], design_from_record(rec)) for h, rec in optima.items()
    ]:
        ind = evaluate(design, model, road)
        j2 = cast(float, ind.J2)  # evaluate computes the ride indices
        rows.append([label, fmt(ind.J1), fmt(ind.J1_Wk), fmt(INDICES["J2"].display(j2))])
    return Table(["design", "$J_1$ [m/s²]", "$J_{1,W_k}$ [m/s²]", "$J_2$ [mm]"], rows, caption, "", "lrrr")


def road_events(bump_height: float, bump_length: float, step_height: float, speed: float) -> dict:
    """The chapter's two road events: ``{"bump": (label, profile), "step": (label, profile)}``.

    A half-sine bump ``bump_height`` [m] high and ``bump_length`` [m] long
    and a step of ``step_height`` [m], at ``speed`` [m/s].
    """
    return {
        "bump": (
            f"half-sine bump {100 * bump_height:g} cm × {bump_length:g} m",
            bump_profile(bump_height, bump_length, speed),
        ),
        "step": (f"step of {100 * step_height:+g} cm", step_profile(step_height, speed)),
    }


def transient_designs(optima: Mapping[str, Mapping], records: Sequence[Mapping], capped_at: float) -> dict:
    """``{key: (label, design)}``: the default design, each uncapped headline optimum and its best design under the
    cap ``capped_at`` [kg] (keys ``"default"``, the headline, the headline + ``"_capped"``)."""
    designs = {"default": ("default", Design())}
    for headline in HEADLINES:
        designs[headline] = (HEADLINE_LABELS[headline], design_from_record(optima[headline]))
        capped = best_capped(records, headline).get(capped_at)
        if capped is not None:
            label = f"{HEADLINE_LABELS[headline]}, b ≤ {capped_at:g} kg"
            designs[f"{headline}_capped"] = (label, design_from_record(capped))
    return designs


def transient_peaks(designs: Mapping[str, tuple], model: LumpedModel, events: Mapping[str, tuple]):
    """(responses, peaks): each design's exact simulation on each event, and the peak of each output.

    Both are nested ``{event key: {design key: ...}}`` (keys of
    :func:`road_events` and :func:`transient_designs`); the peaks are those
    of :meth:`iwmlib.simulate.Response.peaks` (acceleration [m/s²], tyre
    load change [N], gap [m], strut deflection [m]).
    """
    from ...simulate import simulate

    responses = {
        event: {key: simulate(design, model, profile) for key, (_, design) in designs.items()}
        for event, (_, profile) in events.items()
    }
    peaks = {event: {key: r.peaks() for key, r in by.items()} for event, by in responses.items()}
    return responses, peaks


def inertances(record: Mapping) -> dict[str, float]:
    """The inertance [kg] of each location of a design record that has an inerter."""
    return {
        slot: float(record[slot]["b"])
        for slot in SLOTS
        if isinstance(record.get(slot), Mapping) and "b" in record[slot]
    }


def inertance_table(optima: Mapping[str, Mapping], upper: float, caption: str = "") -> Table:
    """The inertances each uncapped headline optimum uses, and whether they sit at the search's bound."""
    rows = []
    for headline, rec in optima.items():
        used = inertances(rec)
        text = (
            ", ".join(
                f"{SLOT_SYMBOLS[s]}: {fmt(b)} kg" + (" (at the bound)" if b >= upper * (1 - 1e-6) else "")
                for s, b in used.items()
            )
            or "none"
        )
        objective = rec["objective"]
        rows.append(
            [
                HEADLINE_LABELS[headline],
                design_text(rec),
                text,
                percent(rec["improvement"][objective]),
                fmt(INDICES["J2"].display(rec["J2"])) if rec.get("J2") is not None else "–",
            ]
        )
    header = ["headline", "design", "inertances", "change of its objective", "$J_2$ [mm]"]
    return Table(header, rows, caption, "", "lllrr")


def cap_table(records: Sequence[Mapping], optima: Mapping[str, Mapping], caption: str = "", note: str = "") -> Table:
    """Per headline: the uncapped optimum's change, then the best change under each cap (J2 held)."""
    header = (
        ["headline", "no cap (J2 free)"]
        + [f"b ≤ {cap:g} kg" for cap in CAPS[:-1]]
        + [f"b ≤ {CAPS[-1]:g} kg (the search's bound)"]
    )
    rows = []
    for headline in HEADLINES:
        objective = HEADLINES[headline][0]
        best = best_capped(records, headline)
        cells = [percent(best[cap]["improvement"][objective]) if cap in best else "–" for cap in CAPS]
        rows.append([HEADLINE_LABELS[headline], percent(optima[headline]["improvement"][objective]), *cells])
    return Table(header, rows, caption, note, "l" + "r" * (1 + len(CAPS)))


def plot_cap_gains(records: Sequence[Mapping], optima: Mapping[str, Mapping], upper: float, figsize=(10.5, 4.2)):
    """Gain of each headline against the inertance cap, the uncapped optima's inertances and the built range."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=figsize)
    lo, hi = BUILT_INERTANCE_RANGE
    ax.axvspan(lo, hi, color="0.88", label="inertances of built suspension inerters (order of magnitude)")
    for headline in HEADLINES:
        objective = HEADLINES[headline][0]
        best = best_capped(records, headline)
        caps = [cap for cap in CAPS if cap in best]
        gains = [-best[cap]["improvement"][objective] for cap in caps]
        (line,) = ax.plot(caps, gains, "o-", label=f"{HEADLINE_LABELS[headline]} (J2 held)")
        unc = optima[headline]
        used = max(inertances(unc).values() or [upper])
        ax.plot([used], [-unc["improvement"][objective]], marker="*", ms=13, color=line.get_color(), ls="none")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("inertance cap $b_{max}$ [kg] (stars: the largest inertance of the uncapped optimum)")
    ax.set_ylabel("gain: reduction of the objective [%]")
    ax.set_xlim(5, upper * 2)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8.5, loc="lower right")
    return fig


def nonideal_table(records: Sequence[Mapping], caption: str = NONIDEAL_CAPTION, note: str = NONIDEAL_NOTE) -> Table:
    """Per headline and parasitic case: the ideal design re-evaluated, and re-optimised with non-ideal inerters.

    Parameters
    ----------
    records : sequence of dict
        Records of the ``practical`` study.
    caption, note : str
        The table's caption and note (default: the chapter's).
    """
    rows = []
    for headline in HEADLINES:
        objective = HEADLINES[headline][0]
        mine = [r for r in records if r.get("headline") == headline and r.get("parasitics")]
        for case in sorted({r["parasitics"]["name"] for r in mine}):
            of = [r for r in mine if r["parasitics"]["name"] == case]

            cells = []
            for kind, cap in (
                ("nonideal evaluated", None),
                ("nonideal evaluated", 1000.0),
                ("nonideal optimised", 1000.0),
            ):
                rec = _pick(of, kind, cap)
                if rec is None:
                    cells.append("–")
                elif rec.get("fallback") is not None:
                    cells.append("nothing feasible found (the default design kept)")
                elif not rec["feasible"]:
                    cells.append(f"{percent(rec['improvement'][objective])} (breaks {', '.join(_broken(rec))})")
                else:
                    cells.append(percent(rec["improvement"][objective]))
            p = of[0]["parasitics"]
            survivor = best_nonideal(records, headline, case)
            if survivor is None:
                cells.append("–")
            else:
                source = (
                    "plain dampers"
                    if survivor["kind"] == "capped"
                    else f"{HEADLINE_LABELS[survivor['headline']]}, {survivor['kind'].split()[1]}"
                )
                cells.append(f"{percent(survivor['improvement'][objective])}<br>({source}: {survivor['case']})")
            rows.append(
                [HEADLINE_LABELS[headline], f"{case}: $k_p$ = {fmt(p['kp'])} N/m, $c_p$ = {fmt(p['cp'])} N s/m", *cells]
            )
    header = [
        "headline",
        "parasitic elements",
        "uncapped optimum, non-ideal",
        "1000 kg optimum, non-ideal",
        "re-optimised non-ideal, ≤ 1000 kg",
        "best design found, non-ideal, ≤ 1000 kg",
    ]
    return Table(header, rows, caption, note, "llrrrl")


def _pick(records: Sequence[Mapping], kind: str, cap: float | None) -> Mapping | None:
    found = [r for r in records if r["kind"] == kind and r["b_max"] == cap]
    return found[0] if found else None


def _broken(record: Mapping) -> list[str]:
    limits = {k: v for k, v in record["limits"].items() if v is not None}
    return [k for k, v in limits.items() if record[k] > v] or ["a limit"]


def transient_table(peaks: Mapping, designs: Mapping, events: Mapping, caption: str = "", note: str = "") -> Table:
    """Peaks of each design on each road event: body acceleration, tyre load change, gap, strut deflection."""
    header = [
        "event",
        "design",
        "body acceleration [m/s²]",
        "tyre load change [N]",
        "gap deformation [µm]",
        "strut deflection [mm]",
    ]
    rows = []
    for event, by_design in peaks.items():
        for key, p in by_design.items():
            rows.append(
                [
                    events[event][0],
                    designs[key][0],
                    fmt(p["acceleration"]),
                    fmt(p["tyre_force"]),
                    fmt(1e6 * p["gap"]),
                    fmt(1e3 * p["deflection"]),
                ]
            )
    return Table(header, rows, caption, note, "llrrrr")


def plot_transients(
    responses: Mapping,
    designs: Mapping,
    events: Mapping,
    shown: Sequence[str],
    window: float = 1.2,
    figsize=(11.5, 8.0),
):
    """Time histories of each event (columns) for the designs ``shown`` (keys): acceleration, tyre load, gap,
    strut deflection (rows)."""
    import matplotlib.pyplot as plt

    outputs = [
        ("acceleration", 1.0, "body acc. [m/s²]"),
        ("tyre_force", 1e-3, "tyre load change [kN]"),
        ("gap", 1e6, "gap [µm]"),
        ("deflection", 1e3, "strut deflection [mm]"),
    ]
    fig, axes = plt.subplots(len(outputs), len(responses), figsize=figsize, sharex=True, squeeze=False)
    for col, (event, by_design) in enumerate(responses.items()):
        for key in shown:
            response = by_design[key]
            keep = response.t <= window
            for row, (name, scale, ylabel) in enumerate(outputs):
                y = response.outputs[name]
                axes[row, col].plot(response.t[keep], scale * np.asarray(y)[keep], lw=1.1, label=designs[key][0])
                axes[row, col].set_ylabel(ylabel)
        axes[0, col].set_title(events[event][0])
        axes[-1, col].set_xlabel("time [s]")
    axes[0, 0].legend(fontsize=8)
    for ax in axes.ravel():
        ax.grid(True, alpha=0.3)
    return fig


def ride_glues(optima: Mapping[str, Mapping], model: LumpedModel, road: Road) -> list[Glue]:
    """What chapter 14 glues of the ride indices: the Wk weighting at 1 and 4 Hz, the default design's J1_Wk
    [m/s²] and J2 [mm], and each headline optimum's change of J2 and J1_Wk [%].

    Parameters
    ----------
    optima : mapping
        Headline -> its uncapped optimum (:func:`iwmlib.studies.practical.headline_optimum`).
    model : LumpedModel
        The vehicle model.
    road : Road
        The road.
    """
    default = evaluate(Design(), model, road)
    out = [
        Glue("wk_1hz", float(wk_gain(1.0))),
        Glue("wk_4hz", float(wk_gain(4.0))),
        Glue("default_J1_Wk", default.J1_Wk, "m/s²"),
        Glue("default_J2", 1e3 * cast(float, default.J2), "mm"),
    ]
    for h, rec in optima.items():
        out.append(Glue(f"{h}_J2_change", rec["improvement"]["J2"], "%", "design"))
        out.append(Glue(f"{h}_J1_Wk_change", rec["improvement"]["J1_Wk"], "%", "design"))
    return out


#: Text of the live-explorer link of each headline optimum.
_LINK_TEXTS = {"Jm_bushes": "best bush pair", "Jm_all": "Jm optimum", "J1_all": "J1 optimum", "J3_all": "J3 optimum"}


def inertance_glues(optima: Mapping[str, Mapping], upper: float) -> list[Glue]:
    """The search's inertance bound ``upper`` [kg], and each headline optimum's largest inertance [kg] and link.

    Parameters
    ----------
    optima : mapping
        Headline -> its uncapped optimum (:func:`iwmlib.studies.practical.headline_optimum`).
    upper : float
        The optimiser's upper bound of an inertance [kg].
    """
    out = [Glue("b_upper", upper, "kg")]
    for h, rec in optima.items():
        used = inertances(rec)
        out.append(Glue(f"{h}_b_max", max(used.values()) if used else 0.0, "kg", "design"))
        out.append(Glue(f"{h}_explorer", ExplorerLink(rec, f"{_LINK_TEXTS[h]} in the live explorer")))
    return out


def cap_glues(records: Sequence[Mapping], optima: Mapping[str, Mapping]) -> list[Glue]:
    """Each headline's uncapped change [%], and its best change [%], layouts and link under each inertance cap.

    Parameters
    ----------
    records : sequence of dict
        Records of the ``practical`` study.
    optima : mapping
        Headline -> its uncapped optimum (:func:`iwmlib.studies.practical.headline_optimum`).
    """
    out = []
    for h in HEADLINES:
        objective = HEADLINES[h][0]
        out.append(Glue(f"{h}_uncapped", optima[h]["improvement"][objective], "%", "optimum"))
        for cap, rec in best_capped(records, h).items():
            out.append(Glue(f"{h}_cap_{cap:g}", rec["improvement"][objective], "%", "optimum"))
            out.append(Glue(f"{h}_cap_{cap:g}_layouts", rec["case"], kind="design"))
            out.append(Glue(f"{h}_cap_{cap:g}_explorer", ExplorerLink(rec)))
    return out


def nonideal_glues(records: Sequence[Mapping]) -> list[Glue]:
    """The change [%] of each non-ideal record (``<headline>_<case>_<evaluated|optimised>_<capped|uncapped>``) and
    of the best non-ideal design of each headline and parasitic case (``<headline>_<case>_survives``, 0 if none).

    Parameters
    ----------
    records : sequence of dict
        Records of the ``practical`` study.
    """
    out = []
    for rec in records:
        if rec.get("kind", "").startswith("nonideal"):
            how = "capped" if rec["b_max"] else "uncapped"
            key = f"{rec['headline']}_{rec['parasitics']['name']}_{rec['kind'].split()[1]}_{how}"
            out.append(Glue(key, rec["improvement"][rec["objective"]], "%", "design"))
    for h in HEADLINES:
        for case in PARASITICS:
            survivor = best_nonideal(records, h, case)
            value = survivor["improvement"][HEADLINES[h][0]] if survivor else 0.0
            out.append(Glue(f"{h}_{case}_survives", value, "%", "optimum"))
    return out


def static_tyre_load(vehicle: VehicleParameters) -> float:
    """The quarter vehicle's weight on the tyre [N]: (m2 + the unsprung masses) g, g = 9.81 m/s².

    Examples
    --------
    >>> from iwmlib.parameters import VehicleParameters
    >>> v = VehicleParameters()
    >>> static_tyre_load(v) == (v.m2 + v.unsprung_mass) * 9.81
    True
    """
    return (vehicle.m2 + vehicle.unsprung_mass) * 9.81


def transient_glues(peaks: Mapping, vehicle: VehicleParameters, step_height: float) -> list[Glue]:
    """Each peak of :func:`transient_peaks` (``peak_<event>_<design>_<output>``), the quarter vehicle's static
    tyre load [kN] and the tyre spring's load change [kN] on a step of ``step_height`` [m].

    Parameters
    ----------
    peaks : mapping
        The peaks of :func:`transient_peaks`.
    vehicle : VehicleParameters
        The vehicle.
    step_height : float
        Height of the step [m].
    """
    out = [
        Glue(f"peak_{event}_{key}_{name}", value, kind="fixed" if key == "default" else "design")
        for event, by in peaks.items()
        for key, p in by.items()
        for name, value in p.items()
    ]
    static_load = static_tyre_load(vehicle)
    return out + [
        Glue("static_load", static_load / 1e3, "kN"),
        Glue("step_tyre", vehicle.k1 * abs(step_height) / 1e3, "kN"),
    ]


def transient_peak_table(
    peaks: Mapping, designs: Mapping, events: Mapping, speed_kmh: float, vehicle: VehicleParameters
) -> Table:
    """:func:`transient_table` with the chapter's caption (the speed) and note (the static tyre load [kN]).

    Parameters
    ----------
    peaks : mapping
        Event -> design -> its peaks (:func:`transient_peaks`).
    designs : mapping
        Design key -> (label, design) (:func:`transient_designs`).
    events : mapping
        Event key -> (label, profile) (:func:`road_events`).
    speed_kmh : float
        Vehicle speed [km/h].
    vehicle : VehicleParameters
        The vehicle (its static tyre load, :func:`static_tyre_load`).
    """
    note = (
        "Linear model: the tyre never leaves the road, so a tyre load change larger than the static load "
        f"({static_tyre_load(vehicle) / 1e3:.2f} kN for this quarter vehicle) means a real tyre would lift off."
    )
    return transient_table(peaks, designs, events, f"Peaks on a bump and a step at {speed_kmh:g} km/h", note)


def cap_gain_table(records: Sequence[Mapping], optima: Mapping[str, Mapping], paper_note: str = "") -> Table:
    """:func:`cap_table` with the chapter's caption and note.

    Parameters
    ----------
    records : sequence of dict
        Records of the ``practical`` study.
    optima : mapping
        Headline -> its uncapped optimum (:func:`headline_optima`).
    paper_note : str
        Whether the paper's values apply (:attr:`iwmlib.book.run.Run.paper_note`), the note's first sentence.
    """
    caption = "The gain of each headline under each inertance cap ($J_2$ held at its default)"
    note = paper_note + " The first column is the headline of its chapter, without the cap and without $J_2$ held."
    return cap_table(records, optima, caption, note)

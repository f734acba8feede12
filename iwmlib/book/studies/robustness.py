"""Tables and figures of the ``robustness`` study (chapter 13): the drawn vehicles, the headline changes over
them, their rank correlations with the reconstructed values, and the winning bush pairs.

The figure is re-exported by :mod:`iwmlib.book.plots` (``plots.plot_robustness``).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np

from ...parameters import PARAMETER_DESCRIPTIONS, RECONSTRUCTED, VehicleParameters
from ...quantities import INDICES
from ...studies.profiles import ROBUSTNESS_SETTINGS
from ...studies.records import (
    BUSHES,
    ROBUST_HEADLINES,
    best,
    best_damper,
    best_pair,
    robust_drivers,
    robust_headline_records,
    robust_pair_changes,
    robust_pair_margins,
    robust_pair_winners,
    robust_shortlist_check,
    robust_vehicles,
)
from ..links import ExplorerLink
from ..numbers import Glue
from ..tables import Table, percent

__all__ = [
    "plot_robustness",
    "robustness_table",
    "study_options",
    "headline_bases",
    "headline_table",
    "HEADLINE_KEYS",
    "vehicle_glues",
    "vehicle_table",
    "protocol_glues",
    "headline_glues",
    "correlation_table",
    "driver_glues",
    "pair_glues",
    "pair_table",
]

#: Glue-name prefix of each headline of :data:`~iwmlib.studies.records.ROBUST_HEADLINES`.
HEADLINE_KEYS: dict[str, str] = {
    "damper bushes, Jm": "damper",
    "best bush pair, Jm": "pair",
    "all parameters, J1": "j1",
    "all parameters, J3": "j3",
}
_LINK_TEXTS = {"damper": "damper bushes", "pair": "best pair", "j1": "J1 optimum", "j3": "J3 optimum"}
_NAN = float("nan")


def _draws(vehicles: Mapping[int, Mapping], sample: str) -> list[int]:
    return [d for d, rec in vehicles.items() if rec["sample"] == sample]


def vehicle_glues(records: Sequence[Mapping], draw_seed: int, unsprung_mass: float) -> list[Glue]:
    """What chapter 13 glues of the drawn vehicles: the span [%], how the unsprung total was treated, the counts of
    random and Eq. 7-consistent draws and of further candidates, the seed and the number of vehicles.

    Parameters
    ----------
    records : sequence of dict
        Records of the ``robustness`` study.
    draw_seed : int
        The seed of the vehicle draws (as the chapter was given it).
    unsprung_mass : float
        The stated total unsprung mass [kg] of the base vehicle.
    """
    vehicles = robust_vehicles(records)
    random_draws, extra = _draws(vehicles, "random"), _draws(vehicles, "eq7")
    total = {
        "kept": "the four unsprung masses are rescaled together after the draw so that they add up to "
        f"{unsprung_mass:g} kg again",
        "free": "the four unsprung masses are drawn independently and their total varies",
    }[records[0]["unsprung_total"]]
    return [
        Glue("span_pct", 100 * records[0]["span"], "%"),
        Glue("total_text", total),
        Glue("n_random", len(random_draws)),
        Glue("random_n", len(random_draws)),
        Glue("n_random_eq7", sum(vehicles[d]["eq7_consistent"] for d in random_draws)),
        Glue("n_extra_eq7", len(extra)),
        Glue("n_candidates", (max(extra) if extra else len(random_draws)) - len(random_draws)),
        Glue("draw_seed_used", draw_seed),
        Glue("n_vehicles", len(vehicles)),
    ]


def _range(values) -> str:
    values = np.asarray(values, dtype=float)
    return f"{values.min():.4g} – {values.max():.4g}" if len(values) else "–"


def vehicle_table(records: Sequence[Mapping], vehicle: VehicleParameters) -> Table:
    """Table 13.1: each reconstructed value (masses [kg], stiffnesses [kN/m]) and the default design's indices, for
    the base vehicle and their ranges over the random and the Eq. 7 draws.

    Parameters
    ----------
    records : sequence of dict
        Records of the ``robustness`` study.
    vehicle : VehicleParameters
        The base vehicle.
    """
    vehicles = robust_vehicles(records)
    samples = (_draws(vehicles, "random"), _draws(vehicles, "eq7"))
    rows = []
    for name in RECONSTRUCTED:
        what, unit = PARAMETER_DESCRIPTIONS[name]
        scale, shown = (1e-3, "kN/m") if unit == "N/m" else (1.0, unit)
        ranges = [_range([vehicles[d]["params"][name] * scale for d in draws]) for draws in samples]
        rows.append([f"{name}: {what} [{shown}]", f"{getattr(vehicle, name) * scale:.4g}", *ranges])
    for index in ("J1", "J3", "Jm"):
        q = INDICES[index]
        ranges = [_range([q.display(vehicles[d]["default"][index]) for d in draws]) for draws in samples]
        rows.append(
            [
                f"default design: ${q.tex}$ [{q.display_unit}]",
                f"{q.display(vehicles[0]['default'][index]):.4g}",
                *ranges,
            ]
        )
    return Table(
        ["reconstructed value", "base vehicle", "random draws (range)", "Eq. 7 draws (range)"],
        rows,
        caption="Table 13.1. The vehicles drawn around the reconstructed Table 1",
        note="Stated values (m2, k2, k41, k42) are those of the base vehicle in every draw. "
        "The default design's indices of each vehicle are its own constraints.",
    )


def study_options(
    vehicles: int | None, consistent: int | None, span: float, draw_seed: int, unsprung_total: str
) -> dict[str, Any]:
    """The options of the ``robustness`` study a chapter's parameters give: those not None (None: the profile's).

    Parameters
    ----------
    vehicles : int or None
        Random draws of the vehicle.
    consistent : int or None
        Further draws kept because they reproduce Eq. 7.
    span : float
        Half-width of the log-uniform factors of the reconstructed values [-] (0.15: ±15 %).
    draw_seed : int
        Seed of the vehicle draws.
    unsprung_total : {"kept", "free"}
        Whether the total unsprung mass is rescaled to the stated one or varies.

    Examples
    --------
    >>> study_options(None, 12, 0.15, 0, "kept")
    {'consistent': 12, 'span': 0.15, 'draw_seed': 0, 'unsprung_total': 'kept'}
    """
    options = {
        "vehicles": vehicles,
        "consistent": consistent,
        "span": span,
        "draw_seed": draw_seed,
        "unsprung_total": unsprung_total,
    }
    return {key: value for key, value in options.items() if value is not None}


def headline_bases(
    bushes: Sequence[Mapping], every: Sequence[Mapping], paper: Callable[[str], float | None]
) -> tuple[dict[str, Mapping], dict[str, float], dict[str, float | None]]:
    """The base vehicle's headline optima in their own studies (chapters 2 and 6), their changes [%] and the
    paper's.

    Parameters
    ----------
    bushes, every : sequence of dict
        The records of the ``bushes`` and ``all`` studies.
    paper : callable
        Paper result name -> its change [%] or None (:meth:`iwmlib.book.run.Run.paper`).

    Returns
    -------
    records, changes, paper_changes : dict
        Headline (of :data:`~iwmlib.studies.records.ROBUST_HEADLINES`) -> its optimum, its change [%] of the
        headline's index, the paper's change [%].
    """
    records = {
        "damper bushes, Jm": best_damper(bushes, BUSHES),
        "best bush pair, Jm": best_pair(bushes),
        "all parameters, J1": best(every, objective="J1"),
        "all parameters, J3": best(every, objective="J3"),
    }
    changes = {h: rec["improvement"][ROBUST_HEADLINES[h][1]] for h, rec in records.items()}
    return records, changes, {h: paper(ROBUST_HEADLINES[h][0]) for h in ROBUST_HEADLINES}


def protocol_glues(records: Sequence[Mapping], profile: str, base_records: Mapping[str, Mapping]) -> list[Glue]:
    """What chapter 13 glues of the study's protocol: the pairs screened, the profile's settings, the shortlist
    check, the base vehicle's layouts and how many optimisations fell back to the default design.

    Parameters
    ----------
    records : sequence of dict
        Records of the ``robustness`` study.
    profile : {"quick", "full"}
        The profile whose settings the study ran with (:data:`iwmlib.studies.profiles.ROBUSTNESS_SETTINGS`).
    base_records : mapping
        Headline -> the base vehicle's optimum in its own study.
    """
    settings = ROBUSTNESS_SETTINGS[profile]
    b = settings.all_refine_budget
    worst = robust_shortlist_check(records)["worst"]
    by_draw = robust_headline_records(records)
    pairs = {rec["case"] for rec in records if rec["group"] == "robust pair" and rec["draw"] == 0}
    return [
        Glue("n_pairs", len(pairs), kind="design"),
        Glue("n_refined", settings.refine_pairs),
        Glue("n_full_screen", settings.full_screen_draws),
        Glue("n_all_refine", settings.all_refine),
        Glue(
            "all_refine_budget",
            f"population {b.population} per variable, {b.generations} generations, "
            f"{b.local_evaluations} local evaluations",
        ),
        Glue("n_shortlist", settings.shortlist if settings.shortlist is not None else "all"),
        Glue("shortlist_worst", worst if worst is not None else "– (no such draw)", kind="design"),
        Glue("j1_layouts", base_records["all parameters, J1"]["case"], kind="design"),
        Glue("j3_layouts", base_records["all parameters, J3"]["case"], kind="design"),
        Glue("n_fallback", sum(rec["fallback"] is not None for rec in records), kind="design"),
        Glue(
            "n_fallback_headline",
            sum(rec["fallback"] is not None for recs in by_draw.values() for rec in recs.values()),
            kind="design",
        ),
        Glue("n_records", len(records), kind="design"),
    ]


def headline_glues(
    distributions: Sequence[Mapping], base: Mapping[str, float], base_records: Mapping[str, Mapping]
) -> list[Glue]:
    """What chapter 13 glues of each headline: the base vehicle's optimum (live-explorer link, change [%]), its
    change under this protocol [%], and the size and quartiles of its change [%] over each sample of draws.

    Parameters
    ----------
    distributions : sequence of dict
        :func:`iwmlib.studies.records.robust_distributions`.
    base : mapping
        Headline -> change [%] of the base vehicle in its own study.
    base_records : mapping
        Headline -> the base vehicle's optimum in its own study.
    """
    out = [
        Glue(
            f"{HEADLINE_KEYS[h]}_base_explorer",
            ExplorerLink(rec, f"{_LINK_TEXTS[HEADLINE_KEYS[h]]} in the live explorer"),
        )
        for h, rec in base_records.items()
    ]
    for dist in distributions:
        key = HEADLINE_KEYS[dist["headline"]]
        out.append(Glue(f"{key}_base", base[dist["headline"]], "%", "optimum"))
        out.append(Glue(f"{key}_nominal", dist["nominal"] if dist["nominal"] is not None else _NAN, "%", "optimum"))
        for sample in ("random", "eq7"):
            for stat in ("min", "q1", "median", "q3", "max"):
                value = dist[sample][stat]
                out.append(Glue(f"{key}_{sample}_{stat}", _NAN if value is None else value, "%", "optimum"))
            out.append(Glue(f"{key}_{sample}_n", dist[sample]["n"], kind="design"))
    return out


def correlation_table(correlations: Mapping[str, Mapping[str, float]]) -> Table:
    """Table 13.3: the rank correlation [-] of each headline change with each reconstructed value.

    Parameters
    ----------
    correlations : mapping
        :func:`iwmlib.studies.records.robust_correlations` of :data:`~iwmlib.parameters.RECONSTRUCTED`.
    """
    rows = [
        [h]
        + [
            f"{correlations[h][name]:+.2f}".replace("-", "−") if np.isfinite(correlations[h][name]) else "–"
            for name in RECONSTRUCTED
        ]
        for h in ROBUST_HEADLINES
    ]
    return Table(
        ["headline"] + [f"${name[0]}_{{{name[1:]}}}$" for name in RECONSTRUCTED],
        rows,
        caption="Table 13.3. Rank correlation of each headline change with each reconstructed value",
        note="Spearman rank correlation over the random draws; negative: a larger value gives a larger "
        "cut (a more negative change).",
    )


def driver_glues(correlations: Mapping[str, Mapping[str, float]]) -> list[Glue]:
    """The reconstructed value each headline follows most closely, and its rank correlation [-].

    Parameters
    ----------
    correlations : mapping
        :func:`iwmlib.studies.records.robust_correlations` of :data:`~iwmlib.parameters.RECONSTRUCTED`.
    """
    drivers = robust_drivers({h: {n: correlations[h][n] for n in RECONSTRUCTED} for h in ROBUST_HEADLINES})
    out = []
    for h, key in HEADLINE_KEYS.items():
        name, rho = drivers[h]
        out += [Glue(f"{key}_driver", name, kind="design"), Glue(f"{key}_driver_rho", rho, kind="design")]
    return out


def pair_glues(records: Sequence[Mapping], base_records: Mapping[str, Mapping]) -> list[Glue]:
    """What chapter 13 glues of the winning bush pairs: the base vehicle's pair, how many drawn vehicles another pair
    wins, how many pairs win, and the margin between the two best pairs [percentage points].

    Parameters
    ----------
    records : sequence of dict
        Records of the ``robustness`` study.
    base_records : mapping
        Headline -> the base vehicle's optimum in its own study.
    """
    ref = base_records["best bush pair, Jm"]
    pairs = robust_pair_changes(records, (ref["stator_bush"]["layout"], ref["rotor_bush"]["layout"]))
    margins = robust_pair_margins(records)
    nominal = robust_headline_records(records).get(0, {}).get("best bush pair, Jm")
    drawn = [m for d, m in margins.items() if d != 0]
    return [
        Glue("ref_pair", ref["case"], kind="design"),
        Glue("nominal_pair", nominal["case"] if nominal else "none", kind="design"),
        Glue("pair_draws", pairs["draws"], kind="design"),
        Glue("pair_changed", pairs["changed"], kind="design"),
        Glue("pair_eq7_draws", pairs["eq7_draws"], kind="design"),
        Glue("pair_eq7_changed", pairs["eq7_changed"], kind="design"),
        Glue("pair_n_winners", len(pairs["winners"]), kind="design"),
        Glue("margin_median", float(np.median(drawn)) if drawn else _NAN, "%", "design"),
        Glue("margin_q3", float(np.quantile(drawn, 0.75)) if drawn else _NAN, "%", "design"),
        Glue("margin_base", margins.get(0, _NAN), "%", "design"),
    ]


def pair_table(records: Sequence[Mapping], base_records: Mapping[str, Mapping]) -> Table:
    """Table 13.4: each winning bush pair, how many drawn vehicles (and Eq. 7-consistent ones) it wins, and its
    median change of Jm [%] over them.

    Parameters
    ----------
    records : sequence of dict
        Records of the ``robustness`` study.
    base_records : mapping
        Headline -> the base vehicle's optimum in its own study.
    """
    ref = base_records["best bush pair, Jm"]["case"]
    rows = [
        [
            label + (" (the base vehicle's best)" if label == ref else ""),
            str(won["draws"]),
            str(won["eq7"]),
            percent(won["median_change"]),
        ]
        for label, won in robust_pair_winners(records).items()
    ]
    return Table(
        ["winning pair", "drawn vehicles", "of them Eq. 7-consistent", "median change of $J_m$"],
        rows,
        caption="Table 13.4. The best bush layout pair of the drawn vehicles",
        note=f"The base vehicle's best pair in its own study: {ref}.",
    )


def plot_robustness(
    distributions: Sequence[Mapping],
    changes: Mapping[str, Mapping[str, Sequence[float]]],
    base: Mapping[str, float | None],
    paper: Mapping[str, float | None],
    figsize=None,
):
    """Box plots of each headline change [%] over the drawn vehicles, all draws and the Eq. 7-consistent ones.

    Parameters
    ----------
    distributions : sequence of dict
        :func:`iwmlib.studies.records.robust_distributions` (panel order and indices).
    changes : mapping
        Headline -> {"all draws": changes [%], "Eq. 7-consistent": changes [%]}.
    base, paper : mapping of str to float or None
        Headline -> change [%] of the base vehicle in its own study, and the paper's.

    Returns
    -------
    matplotlib Figure
        One panel per headline; every draw a dot over its box, the base vehicle and the paper as lines.
    """
    import matplotlib.pyplot as plt

    n = len(distributions)
    fig, axes = plt.subplots(1, n, figsize=figsize or (3.1 * n, 3.6), squeeze=False)
    rng = np.random.default_rng(0)  # horizontal jitter of the dots only
    for ax, dist in zip(axes[0], distributions):
        headline = dist["headline"]
        groups = [(label, np.asarray(values, dtype=float)) for label, values in changes[headline].items()]
        shown = [(label, v) for label, v in groups if v.size]
        if shown:
            ax.boxplot([v for _, v in shown], widths=0.5, showfliers=False)
            for i, (_, v) in enumerate(shown, start=1):
                ax.plot(i + rng.uniform(-0.12, 0.12, v.size), v, ".", color="tab:blue", ms=4, alpha=0.7)
            ax.set_xticks(range(1, len(shown) + 1), [f"{label}\n(n = {v.size})" for label, v in shown], fontsize=8)
        if base.get(headline) is not None:
            ax.axhline(base[headline], color="k", lw=1.2, label="base vehicle, its study")
        if paper.get(headline) is not None:
            ax.axhline(paper[headline], color="tab:red", ls="--", lw=1.2, label="paper")
        ax.set_title(f"{headline}", fontsize=10)
        ax.set_ylabel(f"change of ${INDICES[dist['index']].tex}$ [%]")
        if ax is axes[0][0] and ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def _spread_text(dist: Mapping) -> str:
    """``−85.3 % [−86.1, −84.2] (−88.0 … −80.1), n = 50`` of a robustness distribution, or "–" if empty."""
    if not dist.get("n"):
        return "– (no draw)"
    core = f"{dist['median']:+.1f} % [{dist['q1']:+.1f}, {dist['q3']:+.1f}] ({dist['min']:+.1f} … {dist['max']:+.1f})"
    return f"{core}, n = {dist['n']}".replace("-", "−")


def robustness_table(
    distributions: Sequence[Mapping],
    base: Mapping[str, float | None],
    paper: Mapping[str, float | None],
    caption: str = "",
    note: str = "",
) -> Table:
    """The headline changes of the ``robustness`` study: base vehicle, all draws, Eq. 7-consistent draws, paper.

    Parameters
    ----------
    distributions : sequence of dict
        :func:`iwmlib.studies.records.robust_distributions`.
    base : mapping of str to float or None
        Headline -> change [%] of the base vehicle in its own full study (``bushes``, ``all``).
    paper : mapping of str to float or None
        Headline -> the paper's change [%] (None: not shown).
    """
    header = [
        "headline",
        "index",
        "base vehicle, its study",
        "base vehicle, this protocol",
        "all draws: median [quartiles] (range)",
        "Eq. 7-consistent draws",
        "paper",
    ]
    rows = []
    for dist in distributions:
        headline = dist["headline"]
        rows.append(
            [
                headline,
                f"${INDICES[dist['index']].tex}$",
                percent(base.get(headline)),
                percent(dist["nominal"]),
                _spread_text(dist["random"]),
                _spread_text(dist["eq7"]),
                percent(paper.get(headline)),
            ]
        )
    return Table(header, rows, caption, note, "llrrrrr")


def headline_table(
    distributions: Sequence[Mapping],
    base: Mapping[str, float | None],
    paper: Mapping[str, float | None],
    paper_note: str = "",
) -> Table:
    """Table 13.2 of chapter 13: :func:`robustness_table` with the chapter's caption and note.

    Parameters
    ----------
    distributions : sequence of dict
        :func:`iwmlib.studies.records.robust_distributions`.
    base : mapping of str to float or None
        Headline -> change [%] of the base vehicle in its own full study (``bushes``, ``all``).
    paper : mapping of str to float or None
        Headline -> the paper's change [%] (None: not shown).
    paper_note : str
        Whether the paper's values apply (:attr:`iwmlib.book.run.Run.paper_note`), the note's first sentence.
    """
    note = (
        paper_note + " Changes against each vehicle's own default design, J1, J3 (and Jm where not minimised) "
        "held at that vehicle's default values. Median [quartiles] (range) over the draws."
    )
    caption = "Table 13.2. Headline changes: the base vehicle and the drawn vehicles"
    return robustness_table(distributions, base, paper, caption=caption, note=note)

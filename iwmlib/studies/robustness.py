"""The ``robustness`` study (beyond the paper): the headline optima re-found for drawn vehicles.

The headline optima (damper bushes, best bush pair, all parameters for J1 and J3) re-found for vehicles
drawn around the reconstructed Table 1 (random draws, and draws that reproduce Eq. 7).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping, Sequence
from typing import cast

from ..cache import cache_key
from ..indices import evaluate
from ..model import Design, iwm_model
from ..optimise import Problem
from ..paper import PAPER_DEFAULT, matches_benchmark, round_significant
from ..parameters import UNSPRUNG_TOTALS, VehicleDraw, VehicleParameters, check_draw_range, check_span, draw_vehicles
from ..realisation import state_space
from ..road import Road
from .common import PARETO_FREE, Dependency, Study, check_comfort
from .engine import Context, default_record, run_inputs, start_point
from .ledger import content_digest
from .profiles import PROFILE_SETTINGS, ROBUSTNESS_SETTINGS, Profile
from .records import (
    BUSHES,
    GROUP_PAIR,
    GROUP_ROBUST_ALL,
    GROUP_ROBUST_DAMPER,
    GROUP_ROBUST_PAIR,
    ROBUST_HEADLINES,
    STAGE_FULL,
    STAGE_REFINE,
    STAGE_SCREEN,
    best,
    best_by_pair,
    best_damper,
    case_label,
    optimised_slots,
    robust_distributions,
    robust_headline_records,
)
from .schema import RobustnessRecord, StudyRecord, absorber_at
from .summary import summary_row

__all__ = [
    "STUDY",
    "ROBUSTNESS_MAX",
    "ROBUST_OBJECTIVES",
    "check_robustness_options",
    "run_robustness",
    "summarise_robustness",
]


#: Relative widening of the Eq. 7 rounding windows in the fast pre-filter of candidate draws.
_EQ7_PREFILTER_RTOL = 1e-4


#: Candidate draws evaluated per batch while looking for Eq. 7-consistent vehicles.
_EQ7_CHUNK = 500


#: Largest counts of the robustness study's options (each vehicle costs about 19 optimisations).
ROBUSTNESS_MAX = {"vehicles": 1000, "consistent": 1000, "candidates": 1_000_000}


def check_robustness_options(options: Mapping, profile: Profile, params: VehicleParameters | None = None) -> dict:
    """The robustness study's options, checked and resolved (they enter the run key).

    ``vehicles``: random draws (>= 1); ``consistent``: further draws kept
    because they reproduce Eq. 7 at two digits (>= 0); ``candidates``: at
    most this many further draws tried for them (>= 1); ``span``: relative
    half-width of the log-uniform factors, 0 < span < 1; ``draw_seed``:
    seed of the draws (>= 0); ``unsprung_total``: ``"kept"`` (the four
    unsprung masses rescaled to their stated total) or ``"free"``. Defaults
    from :data:`~iwmlib.studies.profiles.ROBUSTNESS_SETTINGS`.

    Parameters
    ----------
    options : mapping
        The options as given.
    profile : Profile
        The run's profile (its robustness settings are the defaults).
    params : VehicleParameters, optional
        The run's vehicle (the draws' range is checked around it).

    Returns
    -------
    dict
        The options above, resolved, and ``comfort`` unless J1.

    Raises
    ------
    ValueError
        For an unknown or bad option.
    """
    known = ("vehicles", "consistent", "candidates", "span", "draw_seed", "unsprung_total")
    comfort = check_comfort(options, "robustness", known)
    settings = ROBUSTNESS_SETTINGS[next(name for name, p in PROFILE_SETTINGS.items() if p is profile)]

    def count(name: str, default: int, low: int) -> int:
        value = options.get(name)
        value = default if value is None else value
        high = ROBUSTNESS_MAX[name]
        if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
            raise ValueError(f"{name} must be an integer from {low} to {high}, got {value!r}")
        return int(value)

    span = options.get("span")
    total = options.get("unsprung_total", "kept")
    if total not in UNSPRUNG_TOTALS:
        raise ValueError(f"unsprung_total must be one of {', '.join(UNSPRUNG_TOTALS)}, got {total!r}")
    seed = options.get("draw_seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ValueError(f"draw_seed must be a non-negative integer, got {seed!r}")
    resolved = {
        "vehicles": count("vehicles", settings.vehicles, 1),
        "consistent": count("consistent", settings.consistent, 0),
        "candidates": count("candidates", settings.candidates, 1),
        "span": check_span(settings.span if span is None else span),
        "draw_seed": int(seed),
        "unsprung_total": total,
    }
    check_draw_range(params or VehicleParameters(), resolved["span"], total)
    return {**resolved, **comfort}


def _may_match_benchmark(indices: Mapping[str, float]) -> bool:
    """Whether indices [SI] from a fast route could round to Eq. 7 (each index's window widened a little).

    Only the indices given are checked (a first pass may check J1 and J3 alone).
    """
    return all(
        any(
            round_significant(indices[name] * (1.0 + e), 2) == round_significant(value, 2)
            for e in (-_EQ7_PREFILTER_RTOL, 0.0, _EQ7_PREFILTER_RTOL)
        )
        for name, value in PAPER_DEFAULT.items()
        if name in indices
    )


def _eq7_consistent(params: VehicleParameters, road: Road, noted: list[Warning]) -> bool:
    """Whether the default design of ``params`` reproduces Eq. 7 at two digits (polynomial route).

    The evaluation's warnings are appended to ``noted``.
    """
    return matches_benchmark(evaluate(Design(), iwm_model(params), road, noted=noted).as_dict())


def _robustness_vehicles(ctx: Context) -> list[tuple[VehicleDraw, str, bool]]:
    """(draw, sample, Eq. 7-consistent) of the base vehicle, the random draws and the Eq. 7 draws.

    The Eq. 7 draws continue the random stream after the random draws: each
    candidate is pre-filtered by the state-space route and confirmed by the
    polynomial route; at most ``candidates`` are tried. Which draws the
    search kept is cached under a key of its inputs (the search takes
    seconds); on a read, the draws are drawn again and every kept one is
    confirmed again by the polynomial route. What the evaluations of the
    kept draws warned about goes to ``ctx.noted`` (on a search, only the
    draws kept: as on a read), and the file of the kept draws to
    ``ctx.verified``.
    """
    opts = ctx.options
    n = opts["vehicles"]

    def stream(count: int) -> list[VehicleDraw]:
        return draw_vehicles(count, opts["span"], opts["draw_seed"], ctx.params, opts["unsprung_total"])

    base = VehicleDraw(0, ctx.params, {})
    out = [(base, "nominal", _eq7_consistent(ctx.params, ctx.road, ctx.noted))]
    out += [(d, "random", _eq7_consistent(d.params, ctx.road, ctx.noted)) for d in stream(n)]
    key = cache_key({"robustness_eq7_draws": run_inputs(ctx), "prefilter_rtol": _EQ7_PREFILTER_RTOL})
    kept = ctx.cache.get(key)
    if isinstance(kept, list) and kept and all(isinstance(i, int) and i > n for i in kept):
        draws = stream(max(kept))
        found: list[VehicleDraw] = [draws[i - 1] for i in kept]
        noted: list[Warning] = []
        if len(found) == min(opts["consistent"], len(kept)) and all(
            _eq7_consistent(d.params, ctx.road, noted) for d in found
        ):
            ctx.noted += noted
            _note_file(ctx, key)
            return out + [(d, "eq7", True) for d in found]
    found = []
    tried = 0
    while len(found) < opts["consistent"] and tried < opts["candidates"]:
        chunk = min(_EQ7_CHUNK, opts["candidates"] - tried)
        for draw in stream(n + tried + chunk)[n + tried :]:
            if len(found) < opts["consistent"] and _may_match_fast(draw.params, ctx.road):
                noted = []
                if _eq7_consistent(draw.params, ctx.road, noted):
                    found.append(draw)
                    ctx.noted += noted
        tried += chunk
    if found:
        ctx.cache.put(key, [d.index for d in found])
        _note_file(ctx, key)
    return out + [(d, "eq7", True) for d in found]


def _note_file(ctx: Context, key: str) -> None:
    """Note the cache file ``key`` (read or written by the run) in ``ctx.verified``, by its SHA-256."""
    try:
        ctx.verified[key] = content_digest(ctx.cache.path(key).read_bytes())
    except OSError:
        pass


def _may_match_fast(params: VehicleParameters, road: Road) -> bool:
    """The pre-filter of :func:`_robustness_vehicles`: the state-space route's indices of the default design.

    J1 and J3 first, from the Lyapunov solve alone (about 2 ms; most draws
    fall outside the narrow J3 window), and only then Jm, which needs the
    frequency response (about 15 ms).
    """
    model = iwm_model(params)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        h2 = state_space(model, Design()).h2_squared()
        first = {"J1": h2["acceleration"], "J3": h2["tyre_force"]}
        if not all(v >= 0.0 for v in first.values()):
            return False
        if not _may_match_benchmark({name: road.h2_scale * math.sqrt(v) for name, v in first.items()}):
            return False
        indices = evaluate(Design(), model, road, method="state-space").as_dict()
    return _may_match_benchmark(indices)


#: The index each headline of the robustness study minimises.
ROBUST_OBJECTIVES: dict[str, str] = {headline: index for headline, (_, index, _) in ROBUST_HEADLINES.items()}


def _robust_labels(ctx: Context, draw: VehicleDraw, sample: str, eq7: bool, headline: str, lay, group, stage) -> dict:
    return {
        "case": case_label(lay),
        "group": group,
        "stage": stage,
        "headline": headline,
        "draw": draw.index,
        "sample": sample,
        "eq7_consistent": eq7,
        "factors": dict(draw.factors),
        "span": ctx.options["span"],
        "unsprung_total": ctx.options["unsprung_total"],
    }


def _base_pair_ranking(bushes: Sequence[StudyRecord], layouts: Sequence[str]) -> list[tuple[str, str]]:
    """Every (G, Y) bush layout pair but the damper pair, best first by the base vehicle's Jm (``bushes`` study)."""
    found = best_by_pair(bushes, GROUP_PAIR)
    pairs = [(g, y) for g in layouts for y in layouts if (g, y) != ("I-1", "I-1")]
    return sorted(pairs, key=lambda pair: found[pair]["Jm"] if pair in found else math.inf)


def _robust_all_refine(
    ctx: Context, tasks: Sequence, records: Sequence[StudyRecord], sources: Mapping[str, StudyRecord]
) -> list:
    """Refining tasks of the ``all_refine`` vehicles with the smallest all-parameter gain, per objective."""
    settings = ROBUSTNESS_SETTINGS[ctx.profile_name]
    refine = []
    for objective in ("J1", "J3"):
        headline = f"all parameters, {objective}"
        mine = [i for i, rec in enumerate(records) if tasks[i].labels["headline"] == headline]
        gain = [records[i]["improvement"][records[i]["objective"]] for i in mine]  # the comfort option: J1_Wk
        worst = [mine[j] for j in sorted(range(len(mine)), key=lambda j: gain[j], reverse=True)[: settings.all_refine]]
        for i in worst:
            problem = tasks[i].problem
            points = [start_point(problem, [records[i]]), start_point(problem, [sources[headline]])]
            labels = {**tasks[i].labels, "stage": STAGE_REFINE}
            refine.append(ctx.task(labels, problem, settings.all_refine_budget, points))
    return refine


def run_robustness(ctx: Context, dependency: Dependency) -> list[RobustnessRecord]:
    """Per vehicle: both damper bushes, the bush pairs (screened, the best refined), all parameters for J1, J3.

    Every optimisation of a drawn vehicle starts from the base vehicle's
    optimum of the same layouts (``bushes`` and ``all`` studies); its limits
    are that vehicle's own default indices. The base vehicle and the first
    ``full_screen_draws`` random draws screen every bush pair, the others
    the ``shortlist`` pairs best for the base vehicle (each pair record
    carries its ``base_rank``, so the first ones check the shortlist).
    All-parameter designs keep the base vehicle's best layouts for J1 and
    for J3 (their values are re-optimised, their layouts not searched again);
    the ``all_refine`` vehicles with the smallest gain are refined again
    with a larger budget.

    Parameters
    ----------
    ctx : Context
        The run (:class:`~iwmlib.studies.engine.Context`): vehicle, road,
        method, seed, layouts, options, cache and workers.
    dependency : callable
        ``dependency(name) -> records``: the records of study ``name`` with
        the same inputs (the catalogue runs or reads them); here ``bushes``, ``all``.

    Returns
    -------
    list of dict
        The records of every vehicle and headline, then the refined ones.
    """
    settings = ROBUSTNESS_SETTINGS[ctx.profile_name]
    comfort = ctx.options.get("comfort", "J1")
    bushes = dependency("bushes")
    every = dependency("all")
    pair_sources = best_by_pair(bushes, GROUP_PAIR)
    ranking = _base_pair_ranking(bushes, ctx.layouts)
    sources = {
        "damper bushes, Jm": best_damper(bushes, BUSHES),
        **{f"all parameters, {objective}": best(every, objective=objective) for objective in ("J1", "J3")},
    }
    groups = {"damper bushes, Jm": GROUP_ROBUST_DAMPER}
    budgets = {"damper bushes, Jm": settings.damper}
    first: list = []
    screens: list[list[int]] = []
    vehicles = _robustness_vehicles(ctx)
    for draw, sample, eq7 in vehicles:

        def task(headline, objective, lay, group, stage, budget, starts, extra=None, draw=draw, sample=sample, eq7=eq7):
            if objective == "J1" and comfort != "J1":  # the comfort option: that index in place of J1, J1 free
                objective, factors = comfort, {"J1": PARETO_FREE}
            else:
                factors = None
            problem = Problem(objective, dict(lay), 0.0, draw.params, ctx.road, limit_factors=factors)
            labels = {**_robust_labels(ctx, draw, sample, eq7, headline, lay, group, stage), **(extra or {})}
            return ctx.task(labels, problem, budget, [start_point(problem, [src]) for src in starts])

        for headline, source in sources.items():
            objective = ROBUST_OBJECTIVES[headline]
            lay = {slot: absorber_at(source, slot)["layout"] for slot in optimised_slots(source)}
            group, budget = groups.get(headline, GROUP_ROBUST_ALL), budgets.get(headline, settings.all_parameters)
            first.append(task(headline, objective, lay, group, STAGE_FULL, budget, [source, default_record()]))
        every_pair = sample == "nominal" or (sample == "random" and draw.index <= settings.full_screen_draws)
        screened = ranking if every_pair or settings.shortlist is None else ranking[: settings.shortlist]
        screens.append([])
        for g, y in screened:
            lay = {"stator_bush": g, "rotor_bush": y}
            extra = {"base_rank": ranking.index((g, y)) + 1, "every_pair": every_pair}
            screens[-1].append(len(first))
            starts = [pair_sources.get((g, y)), default_record()]
            first.append(
                task(
                    "best bush pair, Jm",
                    "Jm",
                    lay,
                    GROUP_ROBUST_PAIR,
                    STAGE_SCREEN,
                    settings.pair_screen,
                    starts,
                    extra,
                )
            )
    records = ctx.run(first, f"{len(vehicles)} vehicles: damper bushes, all parameters, pair screen")
    refine = _robust_all_refine(ctx, first, records, sources)
    for mine in screens:
        ranked = sorted((i for i in mine if records[i]["feasible"]), key=lambda i: records[i]["Jm"])
        for i in ranked[: settings.refine_pairs]:
            screened = first[i]
            lay = screened.problem.layouts
            pair_source = pair_sources.get((lay["stator_bush"], lay["rotor_bush"]))
            points = [start_point(screened.problem, [records[i]]), start_point(screened.problem, [pair_source])]
            labels = {**screened.labels, "stage": STAGE_REFINE}
            refine.append(ctx.task(labels, screened.problem, settings.pair_refine, points))
    refined = ctx.run(refine, f"{len(vehicles)} vehicles: refine the best pairs and the smallest gains")
    return cast("list[RobustnessRecord]", records + refined)  # their labels (_robust_labels) make them so


def summarise_robustness(records: Sequence[RobustnessRecord]) -> list[dict]:
    """Per headline: the base vehicle's optimum, and the random draw at the median change (range in ``active``).

    Parameters
    ----------
    records : sequence of dict
        Records of the ``robustness`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    list of dict
        Summary rows (:func:`summary_row`).
    """
    by_draw = robust_headline_records(records)
    rows = []
    for dist in robust_distributions(records):
        headline, index = dist["headline"], dist["index"]
        paper = ROBUST_HEADLINES[headline][0]
        if headline in by_draw.get(0, {}):
            rows.append(summary_row(f"{headline}, base vehicle", by_draw[0][headline], paper))
        drawn = sorted(
            (recs[headline] for recs in by_draw.values() if headline in recs and recs[headline]["sample"] == "random"),
            key=lambda rec: rec["improvement"][index],
        )
        if drawn:
            row = summary_row(f"{headline}, median draw", drawn[(len(drawn) - 1) // 2], paper)
            spread = dist["random"]
            if spread["n"]:
                row["active"] = f"{spread['n']} draws: {spread['min']:+.1f} .. {spread['max']:+.1f} %"
            rows.append(row)
    return rows


#: The study's entry of :data:`~iwmlib.studies.catalogue.CATALOGUE`.
STUDY = Study(
    "robustness",
    run_robustness,
    summarise_robustness,
    "beyond the paper: the headline optima re-found for vehicles drawn around the reconstructed Table 1",
    check_robustness_options,
    beyond_paper=True,
    depends=("bushes", "all"),
)

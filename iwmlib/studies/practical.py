"""The ``practical`` study (beyond the paper): the headline optima with inertances a device can have.

The headline optima of the book are what the model allows within the
optimiser's bounds (inertance up to 1e5 kg); some put an inerter at that
bound. This study asks what is left of each headline when the inertance is
capped and the suspension working space may not grow:

* each headline (:data:`HEADLINES`: the best bush pair for Jm, all
  parameters for Jm, for J1 and for J3) is re-optimised for every cap
  ``b_max`` of :data:`CAPS` [kg], with the strut deflection J2 held at its
  default on top of the paper's constraints; the candidates are the best
  :data:`CANDIDATES` layout combinations of the headline's own study and the
  same locations with plain dampers (always feasible: a floor);
* every inerter is then made non-ideal (:data:`PARASITICS`: a parasitic
  stiffness in series and a parasitic damping in parallel,
  :func:`iwmlib.networks.nonideal_tree`): the uncapped headline optimum and
  the best design under the 1000 kg cap are re-evaluated so, and that
  design's layouts re-optimised so.

Each record carries ``"study": "practical"``, ``"headline"``, ``"b_max"``
[kg] (None: the optimiser's own bound), ``"kind"`` (``"capped"``,
``"nonideal evaluated"``, ``"nonideal optimised"``), ``"parasitics"`` and
its ``"limits"`` (J2 among them).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any, cast

from ..indices import evaluate
from ..model import Design, iwm_model
from ..networks import LAYOUTS, NONIDEAL, PARASITIC_SYMBOLS, absorber, symbols
from ..optimise import Bounds, Budget, Problem, derived_fields, design_from_record, problem_limits
from .common import Dependency, Study
from .engine import Context, default_record, start_point
from .records import STAGE_FULL, best, best_by_pair, case_label
from .schema import PracticalEvaluation, PracticalRecord, StudyRecord, absorber_at, index_value
from .summary import summary_row

__all__ = [
    "STUDY",
    "CAPS",
    "HEADLINES",
    "PARASITICS",
    "CANDIDATES",
    "NONIDEAL_CAP",
    "GROUP_PRACTICAL",
    "run_practical",
    "summarise_practical",
    "best_capped",
    "best_nonideal",
    "headline_optimum",
    "NONIDEAL_BUDGET",
    "QUICK_BUDGETS",
    "budgets",
]

#: Inertance caps [kg]: from a small ball-screw device to beyond any built vehicle inerter, and last the
#: optimiser's own bound (:class:`~iwmlib.optimise.Bounds`), which separates what holding J2 costs from
#: what the cap costs.
CAPS: tuple[float, ...] = (10.0, 100.0, 1000.0, 10000.0, 100000.0)
#: The headlines: name -> (objective, the study whose optimum it is, its locations).
HEADLINES: dict[str, tuple[str, str, tuple[str, ...]]] = {
    "Jm_bushes": ("Jm", "bushes", ("stator_bush", "rotor_bush")),
    "Jm_all": ("Jm", "jm_all", ("strut", "stator_bush", "rotor_bush")),
    "J1_all": ("J1", "all", ("strut", "stator_bush", "rotor_bush")),
    "J3_all": ("J3", "all", ("strut", "stator_bush", "rotor_bush")),
}
#: Layout combinations re-optimised per headline and cap: the best of its own study (plus plain dampers).
CANDIDATES = 2
#: Non-ideal inerters: name -> (series stiffness kp [N/m], parallel damping cp [N s/m]). Two cases that
#: bracket the orders of magnitude of the parasitic elements identified on ball-screw, rack-and-pinion
#: and fluid inerters (Papageorgiou, Houghton & Smith 2009; Swift et al. 2013; Madhamshetty & Manimala
#: 2018; reviewed by Wagg 2021): representative choices, not one device's measured values.
PARASITICS: dict[str, tuple[float, float]] = {"stiff": (1e6, 100.0), "compliant": (1e5, 500.0)}
#: The cap [kg] of the non-ideal re-optimisation.
NONIDEAL_CAP = 1000.0
#: Budget of each capped optimisation of the study (the ``all`` study's shortlist budget).
BUDGET = Budget(population=8, generations=60, local_evaluations=3000, local_starts=2)
#: Budget of each non-ideal re-optimisation: larger (eight of them), their landscapes being rougher.
NONIDEAL_BUDGET = Budget(population=12, generations=100, local_evaluations=6000, local_starts=4)
#: The budgets of the quick profile (tests, CI): (capped, non-ideal), a tenth of the full ones' effort.
QUICK_BUDGETS = (
    Budget(population=4, generations=10, local_evaluations=400, local_starts=1),
    Budget(population=4, generations=15, local_evaluations=600, local_starts=1),
)


def budgets(profile: str) -> tuple[Budget, Budget]:
    """(capped, non-ideal) budgets of a profile: :data:`BUDGET` and :data:`NONIDEAL_BUDGET` at ``"full"``.

    Parameters
    ----------
    profile : {"quick", "full"}
        The study profile.

    Returns
    -------
    (Budget, Budget)
        Budget of each capped optimisation, and of each non-ideal re-optimisation.
    """
    return (BUDGET, NONIDEAL_BUDGET) if profile == "full" else QUICK_BUDGETS


#: Record group of the study.
GROUP_PRACTICAL = "practical"
#: The working space held: J2 at most this factor of its default.
HELD = {"J2": 1.0}


def _dampers(slots: Sequence[str]) -> dict:
    """A record whose locations ``slots`` are plain dampers (the benchmark's)."""
    record = default_record()
    return {**record, "variables": [f"{slot}.c" for slot in slots]}


def _candidates(sources: Mapping[str, list[StudyRecord]], headline: str) -> list[Mapping]:
    """The layout combinations re-optimised for a headline: the best of its study, then plain dampers."""
    objective, study, slots = HEADLINES[headline]
    records = sources[study]
    if study == "bushes":
        pairs = sorted(best_by_pair(records).values(), key=lambda rec: index_value(rec, objective))
        found = pairs[:CANDIDATES]
    else:
        mine = sorted(
            (r for r in records if r["objective"] == objective and r["feasible"]),
            key=lambda r: index_value(r, objective),
        )
        found, seen = [], set()
        for rec in mine:
            key = tuple(absorber_at(rec, slot)["layout"] for slot in slots)
            if key not in seen:
                seen.add(key)
                found.append(rec)
            if len(found) == CANDIDATES:
                break
    return found + [_dampers(slots)]


def _capped(problem_of: Callable, ctx: Context, headline: str, candidates: list[Mapping]) -> list:
    objective, _, slots = HEADLINES[headline]
    tasks = []
    for rank, source in enumerate(candidates, start=1):
        lay = {slot: source[slot]["layout"] for slot in slots}
        for cap in CAPS:
            problem = problem_of(objective, lay, Bounds(b=(0.1, cap)), None)
            labels = {
                "case": case_label(lay),
                "group": GROUP_PRACTICAL,
                "stage": STAGE_FULL,
                "headline": headline,
                "b_max": cap,
                "kind": "capped",
                "candidate": rank,
                "parasitics": None,
            }
            budget = budgets(ctx.profile_name)[0]
            tasks.append(ctx.task(labels, problem, budget, [start_point(problem, [source, default_record()])]))
    return tasks


def _nonideal_design(record: Mapping, slots: Sequence[str], parasitics: tuple[float, float]) -> Design:
    """The design of ``record`` with every inerter of ``slots`` made non-ideal."""
    design = design_from_record(record)
    changed = {}
    for slot in slots:
        ab = design[slot]
        if "b" in symbols(LAYOUTS.get(ab.name, ab.tree)):
            values = {**ab.values, **dict(zip(PARASITIC_SYMBOLS, parasitics))}
            changed[slot] = absorber(ab.name + NONIDEAL, **values)
    return design.replace(**changed)


def _evaluated(ctx: Context, record: Mapping, headline: str, name: str, parasitics, b_max) -> PracticalEvaluation:
    """``record``'s design with non-ideal inerters, evaluated against the record's own limits (no optimisation)."""
    objective, _, slots = HEADLINES[headline]
    design = _nonideal_design(record, slots, parasitics)
    values = evaluate(design, iwm_model(ctx.params), ctx.road, noted=ctx.noted).as_dict()
    limits = {k: v for k, v in record["limits"].items() if v is not None}
    evaluated: dict[str, Any] = {
        **{k: record[k] for k in ("case", "objective", "default")},
        **design.as_record(),
        **values,
        **derived_fields(values, record["default"], limits),
        "study": ctx.name,
        "profile": ctx.profile_name,
        "group": GROUP_PRACTICAL,
        "headline": headline,
        "b_max": b_max,
        "kind": "nonideal evaluated",
        "parasitics": {"name": name, "kp": parasitics[0], "cp": parasitics[1]},
        "fallback": None,
        "variables": record.get("variables", []),
    }
    return cast(PracticalEvaluation, evaluated)  # checked as such when stored (iwmlib.studies.schema.to_json)


def run_practical(ctx: Context, dependency: Dependency) -> list[PracticalRecord | PracticalEvaluation]:
    """The study's records (see the module docstring); ``dependency(name)`` gives another study's records.

    Parameters
    ----------
    ctx : Context
        The run of the ``practical`` study (:class:`~iwmlib.studies.engine.Context`):
        vehicle, road, method, seed, cache and workers.
    dependency : callable
        ``dependency(name) -> records``: the records of study ``name``
        (``"bushes"``, ``"jm_all"`` and ``"all"``) with the same inputs
        (the catalogue runs or reads them).

    Returns
    -------
    list of dict
        The capped records, then per headline and parasitics case the
        non-ideal evaluations (uncapped and capped), then the non-ideal
        re-optimisations.
    """
    sources = {study: dependency(study) for study in ("bushes", "jm_all", "all")}

    def problem_of(objective, lay, bounds, parasitics):
        return Problem(
            objective, dict(lay), 0.0, ctx.params, ctx.road, bounds=bounds, limit_factors=HELD, parasitics=parasitics
        )

    tasks = []
    for headline in HEADLINES:
        tasks += _capped(problem_of, ctx, headline, _candidates(sources, headline))
    capped = cast("list[PracticalRecord]", ctx.run(tasks, "headlines under inertance caps"))  # labels: practical
    out: list[PracticalRecord | PracticalEvaluation] = list(capped)
    nonideal_tasks = []
    for headline, (objective, _, slots) in HEADLINES.items():
        uncapped = headline_optimum(sources, headline)
        chosen = best_capped(capped, headline)[NONIDEAL_CAP]
        lay = {slot: chosen[slot]["layout"] for slot in slots}
        for name, pair in PARASITICS.items():
            held_uncapped = {
                **uncapped,
                "limits": problem_limits(problem_of(objective, lay, Bounds(), None), uncapped["default"]),
            }
            out.append(_evaluated(ctx, held_uncapped, headline, name, pair, None))
            out.append(_evaluated(ctx, chosen, headline, name, pair, NONIDEAL_CAP))
            problem = problem_of(objective, lay, Bounds(b=(0.1, NONIDEAL_CAP)), pair)
            labels = {
                "case": case_label(lay),
                "group": GROUP_PRACTICAL,
                "stage": STAGE_FULL,
                "headline": headline,
                "b_max": NONIDEAL_CAP,
                "kind": "nonideal optimised",
                "parasitics": {"name": name, "kp": pair[0], "cp": pair[1]},
            }
            nonideal_tasks.append(
                ctx.task(
                    labels, problem, budgets(ctx.profile_name)[1], [start_point(problem, [chosen, default_record()])]
                )
            )
    return out + cast("list[PracticalRecord]", ctx.run(nonideal_tasks, "non-ideal inerters"))


def headline_optimum(sources: Mapping[str, list[StudyRecord]], headline: str) -> StudyRecord:
    """The uncapped headline optimum of its own study (the book's headline number).

    Parameters
    ----------
    sources : mapping of str to list of dict
        Records of the studies the headlines come from, by study name
        (``"bushes"``, ``"jm_all"``, ``"all"``; :func:`iwmlib.studies.run_study`).
    headline : str
        A key of :data:`HEADLINES` (``"Jm_bushes"``, ``"Jm_all"``,
        ``"J1_all"``, ``"J3_all"``).

    Returns
    -------
    dict
        The feasible record with the lowest objective (for ``Jm_bushes``,
        over the best record of each bush layout pair).
    """
    objective, study, _ = HEADLINES[headline]
    records = sources[study]
    if study == "bushes":
        return min(best_by_pair(records).values(), key=lambda rec: index_value(rec, objective))
    return best(records, objective=objective)


def best_capped(records: Sequence[Mapping], headline: str) -> dict[float, Mapping]:
    """The best feasible design of a headline under each cap [kg].

    Every capped record's design respects its own cap, so it respects every
    larger one too: the best under a cap is taken over all records of caps
    up to it (so the gain never falls as the cap rises).

    Parameters
    ----------
    records : sequence of dict
        Records of the ``practical`` study (:func:`run_practical`); only
        its ``"capped"`` ones are used.
    headline : str
        A key of :data:`HEADLINES`.

    Returns
    -------
    dict of float to dict
        Cap ``b_max`` [kg] -> the best feasible record, by rising cap.
    """
    objective = HEADLINES[headline][0]
    mine = [r for r in records if r.get("kind") == "capped" and r["headline"] == headline and r["feasible"]]
    out: dict[float, Mapping] = {}
    for cap in sorted({r["b_max"] for r in mine}):
        allowed = [r for r in mine if r["b_max"] <= cap]
        out[cap] = min(allowed, key=lambda r: r[objective])
    return out


def _has_inerter(record: Mapping) -> bool:
    return any(
        isinstance(record.get(slot), Mapping) and "b" in record[slot] for slot in ("strut", "stator_bush", "rotor_bush")
    )


def best_nonideal(records: Sequence[Mapping], headline: str, parasitics: str) -> Mapping | None:
    """The best feasible design of a headline with non-ideal inerters (case ``parasitics``), inertances <= the cap.

    Every design below is one of the headline's problem with those
    parasitic elements and an inertance of at most :data:`NONIDEAL_CAP`:
    the non-ideal records (evaluated under the cap, or re-optimised) of the
    headlines with the same objective whose locations are among this
    headline's (a bush design is also an all-parameter design), and the
    capped designs with no inerter at all (plain dampers, which parasitic
    elements do not touch). None if none is feasible.

    Parameters
    ----------
    records : sequence of dict
        Records of the ``practical`` study (:func:`run_practical`).
    headline : str
        A key of :data:`HEADLINES`.
    parasitics : str
        A key of :data:`PARASITICS` (``"stiff"`` or ``"compliant"``).

    Returns
    -------
    dict or None
        The feasible record with the lowest objective.
    """
    objective, _, slots = HEADLINES[headline]
    same = {h for h, (obj, _, locs) in HEADLINES.items() if obj == objective and set(locs) <= set(slots)}
    found = []
    for rec in records:
        if rec.get("headline") not in same or not rec["feasible"] or rec.get("fallback") is not None:
            continue
        if rec["kind"] == "capped" and not _has_inerter(rec):
            found.append(rec)
        elif rec["kind"] != "capped" and rec["parasitics"]["name"] == parasitics and rec["b_max"] == NONIDEAL_CAP:
            found.append(rec)
    return min(found, key=lambda r: r[objective]) if found else None


def summarise_practical(records: Sequence[PracticalRecord | PracticalEvaluation]) -> list[dict]:
    """For each headline of ``practical``: the best design under each inertance cap (J2 held).

    Parameters
    ----------
    records : sequence of dict
        Records of the ``practical`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    list of dict
        Summary rows (:func:`~iwmlib.studies.summary.summary_row`).
    """
    rows = []
    for headline in HEADLINES:
        for cap, rec in best_capped(records, headline).items():
            rows.append(summary_row(f"{headline}, b <= {cap:g} kg", rec))
    return rows


#: The study's entry of :data:`~iwmlib.studies.catalogue.CATALOGUE`.
STUDY = Study(
    "practical",
    run_practical,
    summarise_practical,
    "beyond the paper: the headline optima with the inertance capped (10 to 10000 kg), the working space "
    "held, and non-ideal inerters",
    beyond_paper=True,
    depends=("bushes", "jm_all", "all"),
)

"""The study records' vocabulary, and the domain queries on them.

A study's result is a list of records, whose types are declared in
:mod:`iwmlib.studies.schema` (:class:`~iwmlib.studies.schema.StudyRecord`,
:class:`~iwmlib.studies.schema.SensitivityRecord`, ...). This module holds the group and stage
vocabulary as named constants, and answers the questions the book and the
command line ask of the records ("the best damper pair", "the relaxation
curve") with one function each. Records stay plain JSON-ready dicts, so
the files on disk are readable without iwmlib.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any, TypeVar, cast

from ..quantities import SLOT_SYMBOLS, SLOTS

__all__ = [
    "GROUP_DAMPER",
    "GROUP_SINGLE",
    "GROUP_PAIR",
    "GROUP_STRUT",
    "GROUP_RELAXATION",
    "GROUP_ALL",
    "FULLBAND_MIN_H2",
    "FULLBAND_H2_HELD",
    "ALL_PARAMETER_GROUP_PREFIX",
    "pair_rank_group",
    "STAGE_FULL",
    "STAGE_SCREEN",
    "STAGE_SHORTLIST",
    "STAGE_REFINE",
    "BUSHES",
    "case_label",
    "layouts_of",
    "optimised_slots",
    "best",
    "find_best",
    "best_damper",
    "best_single",
    "best_pair",
    "best_by_pair",
    "relaxation_curve",
    "relaxation_reach",
    "FULLBAND_PAPER",
    "fullband_optima",
    "PARETO_FRONTS",
    "front_indices",
    "record_fronts",
    "COMFORT_INDICES",
    "pareto_fronts",
    "PARETO_ALL",
    "PARETO_STRUT",
    "nondominated",
    "knee",
    "pareto_front",
    "GROUP_ROBUST_DAMPER",
    "GROUP_ROBUST_PAIR",
    "GROUP_ROBUST_ALL",
    "ROBUST_HEADLINES",
    "ROBUST_SAMPLES",
    "robust_headline_records",
    "robust_distribution",
    "robust_distributions",
    "robust_pair_changes",
    "robust_pair_margins",
    "robust_shortlist_check",
    "robust_correlations",
]

#: A record type: the queries below return the records they are given, with their type.
R = TypeVar("R", bound=Mapping[str, Any])

#: Record groups: damper bushes; one inerter bush; a pair of bushes; strut layouts;
#: the Jm relaxation; all three locations at once.
GROUP_DAMPER = "damper"
GROUP_SINGLE = "single"
GROUP_PAIR = "pair"
GROUP_STRUT = "strut"
GROUP_RELAXATION = "relaxation"
GROUP_ALL = "all"

#: Problems of the ``fullband`` study: (a) the full-band gap Jm_H2 minimised with J1, J3 held at their
#: defaults (Jm free); (b) the paper's Jm minimised with J1, J3 and also Jm_H2 held at their defaults.
FULLBAND_MIN_H2 = "min Jm_H2"
FULLBAND_H2_HELD = "min Jm, Jm_H2 held"
#: Label of the paper's own Jm problem (J1, J3 held; Jm_H2 free) among the ``fullband`` optima.
FULLBAND_PAPER = "paper: min Jm"
#: Fronts of the ``pareto`` study: name -> (minimised index, epsilon-constrained index, index held at its default).
PARETO_FRONTS: dict[str, tuple[str, str, str]] = {
    "J1-Jm": ("J1", "Jm", "J3"),
    "J3-Jm": ("J3", "Jm", "J1"),
    "J1-J3": ("J1", "J3", "Jm"),
}
#: Comfort indices a study can use in place of J1 (``comfort`` option of ``pareto`` and ``robustness``).
COMFORT_INDICES: tuple[str, ...] = ("J1", "J1_Wk")


def pareto_fronts(comfort: str = "J1") -> dict[str, tuple[str, str, str]]:
    """:data:`PARETO_FRONTS` with the comfort index ``comfort`` in place of J1 (names and indices).

    Parameters
    ----------
    comfort : {"J1", "J1_Wk"}, default "J1"
        The comfort index (:data:`COMFORT_INDICES`): RMS body acceleration
        J1 [m/s^2], or its ISO 2631-1 Wk-weighted counterpart J1_Wk [m/s^2].

    Returns
    -------
    dict of str to (str, str, str)
        Front name -> (minimised, epsilon-constrained, held) indices.

    Raises
    ------
    ValueError
        For another comfort index.

    Examples
    --------
    >>> list(pareto_fronts("J1_Wk"))
    ['J1_Wk-Jm', 'J3-Jm', 'J1_Wk-J3']
    """
    if comfort not in COMFORT_INDICES:
        raise ValueError(f"comfort must be one of {', '.join(COMFORT_INDICES)}, got {comfort!r}")
    swap = {"J1": comfort}
    return {
        name.replace("J1", comfort): (
            swap.get(indices[0], indices[0]),
            swap.get(indices[1], indices[1]),
            swap.get(indices[2], indices[2]),
        )
        for name, indices in PARETO_FRONTS.items()
    }


def front_indices(front: str) -> tuple[str, str, str]:
    """(minimised, epsilon-constrained, held) indices of a front of any comfort index.

    Parameters
    ----------
    front : str
        Front name of the ``pareto`` study, a key of :func:`pareto_fronts`
        for some comfort index (``"J1-Jm"``, ``"J1_Wk-J3"``, ...).

    Returns
    -------
    (str, str, str)
        The indices.

    Raises
    ------
    KeyError
        For an unknown front.

    Examples
    --------
    >>> front_indices("J1_Wk-J3")
    ('J1_Wk', 'J3', 'Jm')
    """
    for comfort in COMFORT_INDICES:
        fronts = pareto_fronts(comfort)
        if front in fronts:
            return fronts[front]
    raise KeyError(f"unknown Pareto front {front!r}")


def record_fronts(records: Iterable[Mapping]) -> dict[str, tuple[str, str, str]]:
    """The fronts present in ``records`` (in the order of :func:`pareto_fronts`), with their indices."""
    present = {r.get("front") for r in records}
    found: dict[str, tuple[str, str, str]] = {}
    for position in range(len(PARETO_FRONTS)):
        for comfort in COMFORT_INDICES:
            front, indices = list(pareto_fronts(comfort).items())[position]
            if front in present:
                found.setdefault(front, indices)
    return found


#: Design sets of the ``pareto`` study: all parameters (strut and both bushes), the strut alone.
PARETO_ALL = "all parameters"
PARETO_STRUT = "strut"
#: Groups of the all-parameter designs (the strut with the k-th best bush pair, :func:`pair_rank_group`).
ALL_PARAMETER_GROUP_PREFIX = "pair "

#: Stages: a single full-budget optimisation; the screening, shortlist and refining stages.
STAGE_FULL = "full"
STAGE_SCREEN = "screen"
STAGE_SHORTLIST = "shortlist"
STAGE_REFINE = "refine"

#: The two bush locations.
BUSHES: tuple[str, ...] = ("stator_bush", "rotor_bush")


def pair_rank_group(rank: int) -> str:
    """Group of the all-parameter Jm study built on the ``rank``-th best bush pair (``"pair 1"``)."""
    return f"{ALL_PARAMETER_GROUP_PREFIX}{rank}"


# --------------------------------------------------------------------------
# accessors


def case_label(layouts: Mapping[str, str]) -> str:
    """``"H=III-2, G=I-1, Y=III-5"`` for the variable locations.

    Parameters
    ----------
    layouts : mapping of str to str
        Layout name of each variable location (``"strut"``,
        ``"stator_bush"``, ``"rotor_bush"``); other keys are ignored.

    Returns
    -------
    str
        The case label of a record (``case``), in :data:`~iwmlib.quantities.SLOTS` order.

    Examples
    --------
    >>> case_label({"stator_bush": "III-2", "strut": "III-4"})
    'H=III-4, G=III-2'
    """
    return ", ".join(f"{SLOT_SYMBOLS[slot]}={layouts[slot]}" for slot in SLOTS if slot in layouts)


def layouts_of(record: Mapping) -> dict[str, str]:
    """``{slot: layout}`` of every location of a record's design."""
    return {slot: (record.get(slot) or {}).get("layout", "I-1") for slot in SLOTS}


def optimised_slots(record: Mapping) -> list[str]:
    """Locations whose absorber a record optimised (from its ``variables``), in :data:`SLOTS` order."""
    variables = record.get("variables") or []
    slots = [slot for slot in SLOTS if any(v.split(".", 1)[0] == slot for v in variables)]
    return slots or [slot for slot in SLOTS if layouts_of(record)[slot] != "I-1"]


# --------------------------------------------------------------------------
# queries


def best(
    records: Iterable[R],
    objective: str | None = None,
    where: Callable[[Mapping], bool] | Mapping[str, Any] | None = None,
) -> R:
    """The feasible record with the lowest objective value.

    Parameters
    ----------
    records : iterable of dict
        Optimisation records (e.g. of :func:`iwmlib.studies.run_study`).
    objective : {"J1", "J3", "Jm"}, optional
        Only records minimising this index; required if the records mix
        objectives.
    where : callable or mapping, optional
        Further filter: a predicate on a record, or ``{key: value}`` pairs
        a record must match (e.g. ``{"group": "pair", "stage": "refine"}``).

    Raises
    ------
    ValueError
        If no record matches, or the objectives are mixed and none is given.
    """
    if callable(where):
        keep = where
    else:
        pairs = dict(where or {})

        def keep(rec: Mapping) -> bool:
            return all(rec.get(k) == v for k, v in pairs.items())

    candidates = [
        rec
        for rec in records
        if "objective" in rec
        and rec.get("feasible")
        and (objective is None or rec["objective"] == objective)
        and keep(rec)
    ]
    if not candidates:
        raise ValueError(f"no feasible record matches objective={objective!r}, where={where!r}")
    objectives = {rec["objective"] for rec in candidates}
    if len(objectives) > 1:
        raise ValueError(f"records minimise different indices ({', '.join(sorted(objectives))}); pass objective=")
    return cast(R, dict(min(candidates, key=lambda rec: rec[rec["objective"]])))


def find_best(records: Iterable[R], **kwargs) -> R | None:
    """:func:`best`, or None where no record matches.

    Parameters
    ----------
    records : iterable of dict
        Optimisation records (e.g. of :func:`iwmlib.studies.run_study`).
    **kwargs
        ``objective`` and ``where``, as for :func:`best`.

    Returns
    -------
    dict or None
        The feasible record with the lowest objective value.

    Examples
    --------
    >>> records = [
    ...     {"objective": "Jm", "feasible": True, "Jm": 2e-6, "group": "pair"},
    ...     {"objective": "Jm", "feasible": True, "Jm": 1e-6, "group": "single"},
    ...     {"objective": "Jm", "feasible": False, "Jm": 5e-7, "group": "pair"},
    ... ]
    >>> find_best(records, where={"group": "pair"})["Jm"], find_best(records, objective="J1")
    (2e-06, None)
    """
    try:
        return best(records, **kwargs)
    except ValueError:
        return None


def best_damper(records: Iterable[R], slots: Sequence[str]) -> R:
    """Best Jm record of the damper bushes at exactly ``slots`` (the bush study).

    Parameters
    ----------
    records : iterable of dict
        Records of the ``bushes`` study (:func:`iwmlib.studies.run_study`).
    slots : sequence of str
        The damper locations: ``["stator_bush"]``, ``["rotor_bush"]`` or both.

    Returns
    -------
    dict

    Raises
    ------
    ValueError
        If no feasible record matches.
    """
    wanted = [slot for slot in SLOTS if slot in slots]
    return best(records, "Jm", lambda r: r.get("group") == GROUP_DAMPER and optimised_slots(r) == wanted)


def best_single(records: Iterable[R], slot: str) -> R:
    """Best Jm record with one inerter-integrated bush at ``slot`` (the bush study).

    Parameters
    ----------
    records : iterable of dict
        Records of the ``bushes`` study (:func:`iwmlib.studies.run_study`).
    slot : {"stator_bush", "rotor_bush"}
        The one optimised bush.

    Returns
    -------
    dict

    Raises
    ------
    ValueError
        If no feasible record matches.
    """
    return best(records, "Jm", lambda r: r.get("group") == GROUP_SINGLE and optimised_slots(r) == [slot])


def best_pair(records: Iterable[R]) -> R:
    """Best Jm record over every pair of bush layouts (the bush study).

    Parameters
    ----------
    records : iterable of dict
        Records of the ``bushes`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    dict

    Raises
    ------
    ValueError
        If no feasible record of the pair group exists.
    """
    return best(records, "Jm", {"group": GROUP_PAIR})


def best_by_pair(records: Iterable[R], group: str | None = None, index: str = "Jm") -> dict[tuple[str, str], R]:
    """Feasible record of each (G, Y) layout pair with the lowest ``index`` (Jm by default).

    Parameters
    ----------
    records : iterable of dict
        Study records with a ``feasible`` flag and both bushes, e.g. of the
        ``bushes`` study (:func:`iwmlib.studies.run_study`).
    group : str, optional
        Only records of this group (e.g. :data:`GROUP_PAIR`); all by default.
    index : str, default "Jm"
        The index compared (a record key, e.g. ``"Jm"`` [m] or ``"Jm_H2"`` [m]).

    Returns
    -------
    dict of (str, str) to dict
        (stator bush layout, rotor bush layout) -> record.
    """
    found: dict[tuple[str, str], R] = {}
    for rec in records:
        if rec["feasible"] and (group is None or rec.get("group") == group):
            pair = (rec["stator_bush"]["layout"], rec["rotor_bush"]["layout"])
            if pair not in found or rec[index] < found[pair][index]:
                found[pair] = rec
    return found


def relaxation_curve(records: Iterable[R], objective: str) -> list[R]:
    """Records of the relaxation study minimising ``objective``, by rising Jm limit (removed last).

    Parameters
    ----------
    records : iterable of dict
        Records of the ``relaxation`` study (:func:`iwmlib.studies.run_study`).
    objective : {"J1", "J3"}
        The minimised index.

    Returns
    -------
    list of dict
        The records, by ``relaxation`` (None, the removed limit, last).
    """
    mine = [rec for rec in records if rec.get("objective") == objective and "relaxation" in rec]
    return sorted(mine, key=lambda r: float("inf") if r["relaxation"] is None else r["relaxation"])


def relaxation_reach(records: Iterable[Mapping], objective: str, tolerance_pp: float = 0.1) -> dict:
    """What relaxing the Jm limit buys for ``objective`` (the relaxation study).

    Parameters
    ----------
    records : iterable of dict
        Records of the ``relaxation`` study (:func:`iwmlib.studies.run_study`).
    objective : {"J1", "J3"}
        The minimised index.
    tolerance_pp : float, default 0.1
        How close to the best change of the objective ``reach`` must come
        [percentage points].

    Returns
    -------
    dict
        ``best``: the record with the lowest objective among the finite
        relaxations; ``reach``: the smallest relaxation whose change of the
        objective is within ``tolerance_pp`` percentage points of that best
        change; ``removed``: the record with the Jm constraint removed, or None.

    Raises
    ------
    ValueError
        If no record with a finite relaxation minimises ``objective``.
    """
    curve = relaxation_curve(records, objective)
    finite = [r for r in curve if r["relaxation"] is not None]
    if not finite:
        raise ValueError(f"no relaxation record minimises {objective!r}")
    top = min(finite, key=lambda r: r[objective])
    target = top["improvement"][objective] + tolerance_pp
    reach = min((r for r in finite if r["improvement"][objective] <= target), key=lambda r: r["relaxation"])
    removed = next((r for r in curve if r["relaxation"] is None), None)
    return {"best": top, "reach": reach, "removed": removed}


def fullband_optima(fullband: Sequence[Mapping], bushes: Sequence[Mapping], jm_all: Sequence[Mapping]) -> list[dict]:
    """The optima the ``fullband`` chapter compares, for each problem: damper bushes, best pair, all parameters.

    Problems: the paper's (:data:`FULLBAND_PAPER`: ``bushes`` and ``jm_all``
    records, Jm minimised, J1 and J3 held), then :data:`FULLBAND_MIN_H2`
    and :data:`FULLBAND_H2_HELD` (``fullband`` records).

    Parameters
    ----------
    fullband : sequence of dict
        Records of the ``fullband`` study.
    bushes : sequence of dict
        Records of the ``bushes`` study.
    jm_all : sequence of dict
        Records of the ``jm_all`` study.

    Returns
    -------
    list of dict
        ``{"problem": str, "design": str, "record": dict}``; a design
        without a feasible record is left out.
    """
    out = []
    sources = {
        FULLBAND_PAPER: (list(bushes), list(jm_all)),
        FULLBAND_MIN_H2: ([r for r in fullband if r.get("problem") == FULLBAND_MIN_H2],) * 2,
        FULLBAND_H2_HELD: ([r for r in fullband if r.get("problem") == FULLBAND_H2_HELD],) * 2,
    }
    for problem, (bush_recs, all_recs) in sources.items():
        if not bush_recs:
            continue
        objective = bush_recs[0]["objective"]

        def damper_pair(r: Mapping) -> bool:
            return r.get("group") == GROUP_DAMPER and optimised_slots(r) == list(BUSHES)

        queries = (
            ("damper bushes", bush_recs, damper_pair),
            ("best bush pair", bush_recs, {"group": GROUP_PAIR}),
            ("all parameters", all_recs, lambda r: str(r.get("group", "")).startswith(ALL_PARAMETER_GROUP_PREFIX)),
        )
        for design, recs, where in queries:
            rec = find_best(recs, objective=objective, where=where)
            if rec is not None:
                out.append({"problem": problem, "design": design, "record": rec})
    return out


def nondominated(points: Sequence[Sequence[float]]) -> list[bool]:
    """For each (x, y) point (both minimised): True if no other point is at least as good in both and better in one.

    Equal points are all kept.
    """
    import numpy as np

    p = np.asarray(points, dtype=float).reshape(-1, 2)
    le = np.all(p[:, None, :] <= p[None, :, :], axis=2)  # le[j, i]: j at least as good as i
    lt = np.any(p[:, None, :] < p[None, :, :], axis=2)
    return [not bool(np.any(le[:, i] & lt[:, i])) for i in range(len(p))]


def knee(points: Sequence[Sequence[float]]) -> int:
    """Index of the knee of a front of (x, y) points: the point farthest below the line joining its two ends.

    The coordinates are first scaled to [0, 1] between the ends; on that scale the knee minimises
    x + y (the farthest point from the chord x + y = 1).

    Parameters
    ----------
    points : sequence of (float, float)
        The front's (x, y) points, both minimised (e.g. J1 [m/s^2] and Jm [m]).

    Returns
    -------
    int
        Position of the knee in ``points``.

    Examples
    --------
    >>> knee([(0.0, 1.0), (0.2, 0.3), (0.5, 0.1), (1.0, 0.0)])
    1
    """
    import numpy as np

    p = np.asarray(points, dtype=float).reshape(-1, 2)
    span = np.ptp(p, axis=0)
    scaled = (p - p.min(axis=0)) / np.where(span > 0, span, 1.0)
    return int(np.argmin(scaled.sum(axis=1)))


def pareto_front(records: Iterable[R], front: str, design_set: str) -> list[R]:
    """The distinct nondominated designs of one front of the ``pareto`` study, by rising minimised index.

    A front point that adopted a neighbour's design (``adopted``) has the
    neighbour's indices; such copies are listed once (the knee's record
    kept where it is one of them).

    Parameters
    ----------
    records : iterable of dict
        Records of the ``pareto`` study (:func:`iwmlib.studies.run_study`).
    front : str
        The front (:func:`pareto_fronts`, e.g. ``"J1-Jm"``).
    design_set : {"all parameters", "strut"}
        :data:`PARETO_ALL` or :data:`PARETO_STRUT`.

    Returns
    -------
    list of dict
        The front's records, by rising minimised index.
    """
    mine = [r for r in records if r.get("front") == front and r.get("design_set") == design_set and r["nondominated"]]
    x, y, _ = front_indices(front)
    distinct: dict[tuple[float, float], R] = {}
    for rec in mine:
        point = (rec[x], rec[y])
        if point not in distinct or (rec["knee"] and not distinct[point]["knee"]):
            distinct[point] = rec
    return sorted(distinct.values(), key=lambda r: r[x])


# --------------------------------------------------------------------------
# passive_bound (beyond the paper): the best positive-real biquadratic admittances

__all__ += ["GROUP_BOUND", "BOUND_PROBLEMS", "BOUND_STARTS", "bound_layout_record"]
__all__ += ["bound_layout_records", "bound_record"]

#: Start points of each bound search: the best layout combinations of the same problem (then the default dampers).
BOUND_STARTS = 3

#: Record group of the ``passive_bound`` study.
GROUP_BOUND = "passive bound"
#: Problems of the ``passive_bound`` study: name -> (objective, locations, study of the three-element layouts).
BOUND_PROBLEMS: dict[str, tuple[str, tuple[str, ...], str]] = {
    "bushes, Jm": ("Jm", BUSHES, "bushes"),
    "strut, J1": ("J1", ("strut",), "strut"),
    "strut, J3": ("J3", ("strut",), "strut"),
    "all, J1": ("J1", SLOTS, "all"),
    "all, J3": ("J3", SLOTS, "all"),
}


def bound_layout_record(records: Iterable[R], objective: str, locations: Sequence[str]) -> R:
    """The best feasible record of ``objective`` whose optimised locations are exactly ``locations``.

    Records reporting the default design (``fallback``) are left out.

    Parameters
    ----------
    records : iterable of dict
        Records of a study of three-element layouts (``bushes``, ``strut``
        or ``all``, as :data:`BOUND_PROBLEMS` names them).
    objective : str
        The minimised index (``"J1"``, ``"J3"`` or ``"Jm"``).
    locations : sequence of str
        The optimised locations (``"strut"``, ``"stator_bush"``,
        ``"rotor_bush"``), in any order.

    Returns
    -------
    dict

    Raises
    ------
    ValueError
        If there is none.
    """
    wanted = [slot for slot in SLOTS if slot in locations]
    return best(records, objective, lambda r: optimised_slots(r) == wanted and r.get("fallback") is None)


def bound_layout_records(records: Iterable[R], objective: str, locations: Sequence[str], count: int) -> list[R]:
    """The ``count`` best layout combinations (one record each, best first) of :func:`bound_layout_record`'s kind.

    Parameters
    ----------
    records : iterable of dict
        Records of a study of three-element layouts (``bushes``, ``strut``
        or ``all``).
    objective : str
        The minimised index (``"J1"``, ``"J3"`` or ``"Jm"``).
    locations : sequence of str
        The optimised locations, in any order.
    count : int
        At most this many combinations (``case``), each by its best record.

    Returns
    -------
    list of dict
        The records (copies), best first; fewer where fewer combinations exist.
    """
    wanted = [slot for slot in SLOTS if slot in locations]
    mine = [
        r
        for r in records
        if r.get("objective") == objective
        and r.get("feasible")
        and r.get("fallback") is None
        and optimised_slots(r) == wanted
    ]
    by_case: dict[str, R] = {}
    for rec in sorted(mine, key=lambda r: r[objective]):
        by_case.setdefault(rec["case"], rec)
    return [cast(R, dict(rec)) for rec in list(by_case.values())[:count]]


def bound_record(records: Iterable[R], problem: str) -> R:
    """The record of one problem (a key of :data:`BOUND_PROBLEMS`) of the ``passive_bound`` study.

    Parameters
    ----------
    records : iterable of dict
        Records of the ``passive_bound`` study (:func:`iwmlib.studies.run_study`).
    problem : str
        A key of :data:`BOUND_PROBLEMS` (e.g. ``"bushes, Jm"``).

    Returns
    -------
    dict
        A copy of the record (:class:`~iwmlib.studies.schema.BoundRecord`).

    Raises
    ------
    ValueError
        If there is none.
    """
    for rec in records:
        if rec.get("problem") == problem and rec.get("group") == GROUP_BOUND:
            return cast(R, dict(rec))
    raise ValueError(f"no passive_bound record of problem {problem!r}")


# the ``robustness`` study (beyond the paper): headline optima re-found for vehicles drawn around Table 1

#: Record groups of the ``robustness`` study: both damper bushes; the inerter bush pairs; all parameters.
GROUP_ROBUST_DAMPER = "robust damper"
GROUP_ROBUST_PAIR = "robust pair"
GROUP_ROBUST_ALL = "robust all"
#: The paper's headline results the ``robustness`` study re-finds per vehicle:
#: headline -> (its PAPER_RESULTS entry, the index minimised, its record group).
ROBUST_HEADLINES: dict[str, tuple[str, str, str]] = {
    "damper bushes, Jm": ("bushes.damper_both", "Jm", GROUP_ROBUST_DAMPER),
    "best bush pair, Jm": ("bushes.inerter_best", "Jm", GROUP_ROBUST_PAIR),
    "all parameters, J1": ("all.J1", "J1", GROUP_ROBUST_ALL),
    "all parameters, J3": ("all.J3", "J3", GROUP_ROBUST_ALL),
}
#: Samples of vehicles: the base vehicle itself (draw 0); the random draws (an unconditional sample);
#: further draws of the same stream kept only because they reproduce Eq. 7 (a sample of that subset).
ROBUST_SAMPLES: tuple[str, ...] = ("nominal", "random", "eq7")


def robust_headline_records(records: Iterable[R]) -> dict[int, dict[str, R]]:
    """Per draw, the best feasible record of each headline (``{draw: {headline: record}}``).

    The best bush pair of a draw is the lowest Jm over every pair it
    screened and refined; every record is a verified optimum (or the
    default design, ``fallback: "default"``).

    Parameters
    ----------
    records : iterable of dict
        Records of the ``robustness`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    dict of int to dict
        Draw number (0: the base vehicle) -> headline of
        :data:`ROBUST_HEADLINES` -> record, by draw.
    """
    out: dict[int, dict[str, R]] = {}
    for rec in records:
        headline = rec.get("headline")
        if headline not in ROBUST_HEADLINES or not rec.get("feasible"):
            continue
        index = rec.get("objective") or ROBUST_HEADLINES[headline][1]  # the comfort option may replace J1
        mine = out.setdefault(rec["draw"], {})
        if headline not in mine or rec[index] < mine[headline][index]:
            mine[headline] = cast(R, dict(rec))
    return dict(sorted(out.items()))


def robust_distribution(values: Sequence[float]) -> dict[str, float | int | None]:
    """``n``, ``min``, ``q1``, ``median``, ``q3``, ``max`` of ``values`` (None for an empty sample)."""
    import numpy as np

    v = np.asarray(list(values), dtype=float)
    if v.size == 0:
        return {"n": 0, "min": None, "q1": None, "median": None, "q3": None, "max": None}
    q = np.quantile(v, [0.0, 0.25, 0.5, 0.75, 1.0])
    return {"n": int(v.size), **{k: float(x) for k, x in zip(("min", "q1", "median", "q3", "max"), q)}}


def robust_distributions(records: Iterable[Mapping]) -> list[dict]:
    """Per headline: the change [%] of the base vehicle and its distribution over the draws.

    Parameters
    ----------
    records : iterable of dict
        Records of the ``robustness`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    list of dict
        ``headline``, ``index``, ``paper`` (its PAPER_RESULTS entry),
        ``nominal`` (change of draw 0 [%], None if missing), ``random``
        (:func:`robust_distribution` of the random draws) and ``eq7`` (of
        every draw, random or not, that reproduces Eq. 7 at two digits).
    """
    by_draw = robust_headline_records(records)
    rows = []
    for headline, (paper, index, _group) in ROBUST_HEADLINES.items():
        found = [(draw, recs[headline]) for draw, recs in by_draw.items() if headline in recs]
        index = found[0][1].get("objective", index) if found else index  # the comfort option may replace J1
        nominal = [rec["improvement"][index] for draw, rec in found if draw == 0]
        rows.append(
            {
                "headline": headline,
                "index": index,
                "paper": paper,
                "nominal": nominal[0] if nominal else None,
                "random": robust_distribution(
                    [rec["improvement"][index] for _, rec in found if rec["sample"] == "random"]
                ),
                "eq7": robust_distribution(
                    [rec["improvement"][index] for draw, rec in found if draw != 0 and rec["eq7_consistent"]]
                ),
            }
        )
    return rows


def robust_pair_changes(records: Iterable[Mapping], reference: tuple[str, str]) -> dict:
    """How often the best bush pair of a drawn vehicle differs from ``reference`` (G layout, Y layout).

    Parameters
    ----------
    records : iterable of dict
        Records of the ``robustness`` study (:func:`iwmlib.studies.run_study`).
    reference : (str, str)
        The reference pair, (stator bush layout, rotor bush layout), e.g.
        the base vehicle's best pair.

    Returns
    -------
    dict
        ``draws`` (drawn vehicles with a best pair), ``changed`` (how many
        of them have another best pair), ``winners`` (``"G=..., Y=..."`` to
        the number of drawn vehicles it wins, most first) and ``eq7_draws``
        / ``eq7_changed``, the same two counts over the Eq. 7-consistent draws.
    """
    pairs = {
        draw: (recs[headline]["stator_bush"]["layout"], recs[headline]["rotor_bush"]["layout"], recs[headline])
        for draw, recs in robust_headline_records(records).items()
        for headline in ("best bush pair, Jm",)
        if headline in recs and draw != 0
    }
    winners: dict[str, int] = {}
    for g, y, _ in pairs.values():
        label = case_label({"stator_bush": g, "rotor_bush": y})
        winners[label] = winners.get(label, 0) + 1
    eq7 = [(g, y) for g, y, rec in pairs.values() if rec["eq7_consistent"]]
    return {
        "draws": len(pairs),
        "changed": sum((g, y) != tuple(reference) for g, y, _ in pairs.values()),
        "winners": dict(sorted(winners.items(), key=lambda item: (-item[1], item[0]))),
        "eq7_draws": len(eq7),
        "eq7_changed": sum(pair != tuple(reference) for pair in eq7),
    }


def robust_pair_margins(records: Iterable[Mapping]) -> dict[int, float]:
    """Per draw: how far the second-best bush pair is behind the best [percentage points of the Jm change].

    Parameters
    ----------
    records : iterable of dict
        Records of the ``robustness`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    dict of int to float
        Draw number -> margin [percentage points], for each draw with at
        least two feasible pairs.
    """
    best_of: dict[int, dict[tuple[str, str], float]] = {}
    for rec in records:
        if rec.get("headline") == "best bush pair, Jm" and rec.get("feasible"):
            pair = (rec["stator_bush"]["layout"], rec["rotor_bush"]["layout"])
            mine = best_of.setdefault(rec["draw"], {})
            mine[pair] = min(mine.get(pair, float("inf")), rec["improvement"]["Jm"])
    return {
        draw: sorted(changes.values())[1] - sorted(changes.values())[0]
        for draw, changes in sorted(best_of.items())
        if len(changes) > 1
    }


def robust_correlations(records: Iterable[Mapping], names: Sequence[str]) -> dict[str, dict[str, float]]:
    """Spearman rank correlation of each headline change with each vehicle parameter, over the random draws.

    Parameters
    ----------
    records : iterable of dict
        Records of the ``robustness`` study.
    names : sequence of str
        Vehicle parameters (e.g. :data:`iwmlib.parameters.RECONSTRUCTED`).

    Returns
    -------
    dict
        Headline -> parameter -> rank correlation in [-1, 1] (NaN where a
        parameter does not vary or there are fewer than three draws).
    """
    import numpy as np

    def ranks(x: np.ndarray) -> np.ndarray:
        return np.argsort(np.argsort(x)).astype(float)

    out: dict[str, dict[str, float]] = {}
    by_draw = robust_headline_records(records)
    for headline, (_, index, _) in ROBUST_HEADLINES.items():
        recs = [r[headline] for r in by_draw.values() if headline in r and r[headline]["sample"] == "random"]
        change = np.array([r["improvement"][r.get("objective") or index] for r in recs])
        row = {}
        for name in names:
            value = np.array([r["params"][name] for r in recs])
            if len(recs) < 3 or np.ptp(value) == 0 or np.ptp(change) == 0:
                row[name] = float("nan")
            else:
                row[name] = float(np.corrcoef(ranks(value), ranks(change))[0, 1])
        out[headline] = row
    return out


def robust_shortlist_check(records: Iterable[Mapping]) -> dict:
    """Where the winning bush pair of each drawn vehicle that screened *every* pair ranks for the base vehicle.

    Parameters
    ----------
    records : iterable of dict
        Records of the ``robustness`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    dict
        ``ranks``: draw -> base-vehicle rank of its best pair (1: the base
        vehicle's best); ``worst``: the largest of them (None if no such
        draw). A shortlist of the base vehicle's best ``worst`` pairs or more
        would have contained every winner of these draws.
    """
    ranks = {
        draw: recs["best bush pair, Jm"]["base_rank"]
        for draw, recs in robust_headline_records(records).items()
        if draw != 0 and "best bush pair, Jm" in recs and recs["best bush pair, Jm"].get("every_pair")
    }
    return {"ranks": ranks, "worst": max(ranks.values()) if ranks else None}


# queries of several records of one study, for the chapters' tables and figures

__all__ += ["bound_records"]


def bound_records(records: Iterable[dict]) -> dict[str, dict]:
    """The record of each problem of the ``passive_bound`` study, in the order of :data:`BOUND_PROBLEMS`.

    Parameters
    ----------
    records : iterable of dict
        Records of the ``passive_bound`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    dict
        Problem name -> a copy of its record (:func:`bound_record`).

    Raises
    ------
    ValueError
        If a problem has no record.

    Examples
    --------
    >>> recs = [{"problem": p, "group": GROUP_BOUND} for p in reversed(BOUND_PROBLEMS)]
    >>> list(bound_records(recs)) == list(BOUND_PROBLEMS)
    True
    """
    records = list(records)
    return {name: bound_record(records, name) for name in BOUND_PROBLEMS}


__all__ += ["robust_vehicles", "robust_headline_changes", "robust_pair_winners", "robust_drivers"]


def robust_vehicles(records: Iterable[Mapping]) -> dict[int, dict]:
    """One record per vehicle of the ``robustness`` study: what every record of a draw shares (its ``sample``,
    ``eq7_consistent`` flag, ``params`` and ``default`` indices), by draw in order of appearance.

    Parameters
    ----------
    records : iterable of dict
        Records of the ``robustness`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    dict of int to dict
        Draw number (0: the base vehicle) -> the last of its records.

    Examples
    --------
    >>> robust_vehicles([{"draw": 0, "x": 1}, {"draw": 1, "x": 2}, {"draw": 0, "x": 3}])
    {0: {'draw': 0, 'x': 3}, 1: {'draw': 1, 'x': 2}}
    """
    return {rec["draw"]: dict(rec) for rec in records}


def robust_headline_changes(records: Iterable[Mapping]) -> dict[str, dict[str, list[float]]]:
    """Per headline: the change [%] of its index for each drawn vehicle, random and Eq. 7-consistent.

    Parameters
    ----------
    records : iterable of dict
        Records of the ``robustness`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    dict
        Headline -> ``{"all draws": [...], "Eq. 7-consistent": [...]}``: the
        changes of the random draws and of every drawn vehicle (random or
        not) that reproduces Eq. 7, in draw order (the base vehicle left
        out), as :func:`iwmlib.book.plots.plot_robustness` takes them.
    """
    records = list(records)
    by_draw = robust_headline_records(records)
    out = {}
    for dist in robust_distributions(records):
        headline, index = dist["headline"], dist["index"]
        mine = [recs[headline] for draw, recs in by_draw.items() if headline in recs and draw != 0]
        out[headline] = {
            "all draws": [rec["improvement"][index] for rec in mine if rec["sample"] == "random"],
            "Eq. 7-consistent": [rec["improvement"][index] for rec in mine if rec["eq7_consistent"]],
        }
    return out


def robust_pair_winners(records: Iterable[Mapping]) -> dict[str, dict]:
    """Each bush pair that is the best of at least one drawn vehicle, most wins first.

    Parameters
    ----------
    records : iterable of dict
        Records of the ``robustness`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    dict
        Pair label (``"G=..., Y=..."``) -> ``draws`` (drawn vehicles it
        wins), ``eq7`` (how many of them reproduce Eq. 7) and
        ``median_change`` (median change of Jm [%] over them), in the order
        of :func:`robust_pair_changes`'s ``winners``.
    """
    import numpy as np

    records = list(records)
    by_draw = robust_headline_records(records)
    headline = "best bush pair, Jm"
    won = [recs[headline] for draw, recs in by_draw.items() if draw != 0 and headline in recs]
    out = {}
    for label, count in robust_pair_changes(records, ("", ""))["winners"].items():
        mine = [rec for rec in won if rec["case"] == label]
        out[label] = {
            "draws": count,
            "eq7": sum(rec["eq7_consistent"] for rec in mine),
            "median_change": float(np.median([rec["improvement"]["Jm"] for rec in mine])),
        }
    return out


def robust_drivers(correlations: Mapping[str, Mapping[str, float]]) -> dict[str, tuple[str, float]]:
    """Per headline: the reconstructed value with the largest rank correlation in magnitude, and that correlation.

    Parameters
    ----------
    correlations : mapping
        Headline -> value name -> Spearman rank correlation [-]
        (:func:`robust_correlations`; nan where undefined).

    Returns
    -------
    dict
        Headline -> (name, correlation); the first name, with nan, if every
        correlation of the headline is nan.

    Examples
    --------
    >>> robust_drivers({"h": {"m1": 0.2, "k1": -0.7, "k31": float("nan")}})
    {'h': ('k1', -0.7)}
    """
    import math

    out = {}
    for headline, row in correlations.items():
        name = max(row, key=lambda n: abs(row[n]) if math.isfinite(row[n]) else -1.0)
        out[headline] = (name, row[name] if math.isfinite(row[name]) else float("nan"))
    return out

"""The types of the study records, and their one way in and out of JSON (:func:`from_json`, :func:`to_json`).

A study's result is a list of records: plain JSON-ready dicts, so that the
files on disk are readable without iwmlib. Their schema is declared here
once, as TypedDicts with every key's unit, one per study
(:data:`RECORD_TYPES`). The type checker (mypy, in ``make lint``) checks the
code that builds and reads them: a misspelt key or a value of the wrong type
is an error there. At run time every record goes through :func:`to_json`
before it is stored and :func:`from_json` when it is read, which check it
against its type (:func:`iwmlib.typecheck.type_problems`): a record with a
missing, unknown or mistyped key is never written, and a stored one is never
used. The JSON itself is unchanged by these types (:data:`RECORD_SCHEMA`
versions it).
"""

from collections.abc import Iterable, Mapping
from typing import Any, NotRequired, TypedDict, cast

from ..cache import to_jsonable
from ..networks import AbsorberRecord
from ..optimise.record import OptimisationRecord, ScoredRecord
from ..typecheck import type_problems

__all__ = [
    "RECORD_SCHEMA",
    "WarningRecord",
    "SolvedRecord",
    "StudyRecord",
    "Jm_H2Check",
    "FullbandRecord",
    "AdoptedSeed",
    "ParetoRecord",
    "RealisationRecord",
    "BoundRecord",
    "RobustnessRecord",
    "Parasitics",
    "PracticalRecord",
    "PracticalEvaluation",
    "SensitivityRecord",
    "AnyRecord",
    "RECORD_TYPES",
    "record_type",
    "index_value",
    "absorber_at",
    "from_json",
    "to_json",
]

#: Version of the study result files (:mod:`iwmlib.studies.store`) and of these records.
RECORD_SCHEMA = "iwm-study-1"


class WarningRecord(TypedDict):
    """Warnings of one category an optimisation raised (:func:`iwmlib.studies.engine.merge_warnings`)."""

    category: str  # the warning's class name
    message: str  # the first one's text
    count: int  # designs it counts (1 for a warning that counts none)
    bound: float | None  # largest error bound it reports [relative]; None for others


class SolvedRecord(OptimisationRecord):
    """An optimisation record as the study engine stores it in its cache: its key and warnings added."""

    key: str  # cache key of the optimisation (iwmlib.studies.engine.Task.key)
    warnings: list[WarningRecord]


class StudyRecord(SolvedRecord):
    """An optimisation record of a study: its labels added."""

    study: str
    case: str  # "H=III-2, G=I-1" (the variable locations)
    group: str  # one of the GROUP_* constants of iwmlib.studies.records (or pair_rank_group)
    stage: str  # one of the STAGE_* constants
    profile: str


class Jm_H2Check(TypedDict):
    """Jm_H2 of a design by a second method (the state-space Lyapunov route)."""

    method: str  # "state-space"
    Jm_H2: float  # [m]
    rel_diff: float  # |second - polynomial| / polynomial [relative]
    exact_Jm_H2: float | None  # [m], exact rational H2 solve, where the state-space route disagreed
    exact_rel_diff: float | None  # [relative]
    ok: bool  # rel_diff <= iwmlib.optimise.CROSSCHECK_RTOL, or exact_rel_diff <= 1e-9


class FullbandRecord(StudyRecord):
    """A record of the ``fullband`` study: a study record, its problem and the second-method Jm_H2."""

    problem: str  # FULLBAND_MIN_H2 or FULLBAND_H2_HELD
    Jm_H2_check: Jm_H2Check


class AdoptedSeed(TypedDict):
    """The neighbouring point a Pareto record adopted (it met the constraints better than the search's own)."""

    end: str | None  # the seed's end label (None: an inner point)
    limits: dict[str, float | None]  # the seed's limits [SI]


class ParetoRecord(StudyRecord):
    """A point of a front of the ``pareto`` study (an epsilon-constrained optimum, an end or the source)."""

    front: str  # a key of PARETO_FRONTS ("J1-Jm")
    design_set: str  # "all parameters" or "strut"
    end: str | None  # the index minimised alone at a front's end, "source" for the study optimum, None inside
    minimised: str  # the front's minimised index
    epsilon_index: str  # the front's epsilon-constrained index
    held: str  # the index held at its default
    nondominated: bool
    knee: bool  # the front's knee (largest distance from the line between its ends)
    source_study: NotRequired[str]  # the source point's study
    repaired: NotRequired[bool]  # re-optimised from a better neighbour
    adopted: NotRequired[AdoptedSeed]


class RealisationRecord(TypedDict):
    """A network of springs, dampers and inerters that realises a biquadratic admittance (:mod:`iwmlib.synthesis`)."""

    network: NotRequired[str]  # "b1 – (k1 ‖ c1)"
    method: NotRequired[str]  # "series-parallel" or "Bott-Duffin"
    elements: NotRequired[int]
    counts: NotRequired[dict[str, int]]  # elements of each kind
    values: NotRequired[dict[str, float]]  # element values [N/m, N s/m, kg]
    max_rel_error: NotRequired[float]  # of the realised admittance [relative]
    nearest_layout: NotRequired[dict[str, Any]]  # layout, values, max_rel_diff of Y over 0.1-25 Hz
    error: NotRequired[str]  # why no network was found


class BoundRecord(StudyRecord):
    """A record of the ``passive_bound`` study: every location of ``locations`` a biquadratic admittance.

    The absorbers of ``locations`` are ``{"layout": "biquadratic", "num":
    [a2, a1, a0], "den": [d2, d1, d0]}`` (Y in N s/m, s in rad/s).
    """

    problem: str  # a key of BOUND_PROBLEMS
    locations: list[str]  # the biquadratic locations, in SLOTS order
    bound: float  # the objective of the best biquadratic design [SI]
    bound_source: str  # "search" or "best layout" (the layout optimum itself, exactly converted, was better)
    search: str  # which search gave the record: "seeded" (from the best layouts) or "free" (from the default)
    searches: dict[str, float | None]  # the verified optimum of each search [SI] (None: none verified)
    search_value: float | None  # the objective of the better search's verified optimum [SI]
    best_layout: float  # the objective of the best three-element layout design of the same problem [SI]
    best_layout_case: str  # its layouts ("H=III-4, G=III-3, Y=III-3")
    best_layout_key: str | None  # cache key of its optimisation
    best_layout_design: dict[str, AbsorberRecord]  # its absorbers at ``locations``
    gap_percent: float  # 100 (bound / best_layout - 1) [%], never positive beyond rounding (~1e-14 %)
    layout_check_rel_diff: float  # best layout design evaluated as biquadratics vs as layouts [relative]
    realised_design: dict[str, AbsorberRecord]  # per location: the realised biquadratic (quantities at bounds -> 0)
    realised_value: float  # the objective of the realised design [SI], within 1e-7 (relative) of the bound
    zeroed: dict[str, list[str]]  # per location: the searched quantities (a2, a0, d2, d0, e) set to 0
    realisation: dict[str, RealisationRecord]  # per location


class RobustnessRecord(StudyRecord):
    """A record of the ``robustness`` study: a study record of one vehicle drawn around Table 1."""

    headline: str  # a key of ROBUST_HEADLINES
    draw: int  # 0: the base vehicle; 1, 2, ...: the drawn vehicles (params: its masses and stiffnesses)
    sample: str  # one of ROBUST_SAMPLES
    eq7_consistent: bool  # its default J1, J3, Jm round to the paper's Eq. 7 at two significant digits
    factors: dict[str, float]  # drawn factor of each reconstructed Table 1 value [-]
    span: float  # relative half-width of the draws (0.15 = +-15 %)
    unsprung_total: str  # "kept" (masses rescaled to the stated total) or "free"
    base_rank: NotRequired[int]  # bush pairs only: rank of the pair for the base vehicle (1: its best pair)
    every_pair: NotRequired[bool]  # bush pairs only: this vehicle screened every pair (not only the shortlist)


class Parasitics(TypedDict):
    """The parasitic elements of every inerter of a design (a pair of :data:`~iwmlib.studies.practical.PARASITICS`)."""

    name: str  # "stiff" or "compliant"
    kp: float  # series stiffness [N/m]
    cp: float  # parallel damping [N s/m]


class PracticalRecord(StudyRecord):
    """An optimised record of the ``practical`` study: a headline re-optimised under an inertance cap."""

    headline: str  # a key of PRACTICAL_HEADLINES
    b_max: float | None  # inertance cap [kg]; None: the optimiser's own bound
    kind: str  # "capped" or "nonideal optimised"
    parasitics: Parasitics | None  # None: ideal inerters
    candidate: NotRequired[int]  # capped only: rank of the uncapped candidate it started from


class PracticalEvaluation(ScoredRecord):
    """An evaluated record of the ``practical`` study: an optimum re-evaluated with non-ideal inerters."""

    study: str
    case: str
    group: str
    profile: str
    headline: str
    b_max: float | None  # the cap of the design evaluated [kg]; None: uncapped
    kind: str  # "nonideal evaluated"
    parasitics: Parasitics


class SensitivityRecord(TypedDict):
    """A grid of the sensitivity study: one or two elements of one location varied (by default c and b)."""

    study: str
    case: str  # "strut-J1", "strut-J3", "G-Jm", "Y-Jm"
    profile: str
    index: str  # the index studied
    slot: str
    source_study: str
    source_case: str
    strut: AbsorberRecord
    stator_bush: AbsorberRecord
    rotor_bush: AbsorberRecord
    elements: list[str]  # the varied element symbols ("k", "c", "b"): grid rows, then columns
    span: float  # relative variation of each element (0.2 = +-20 %)
    factors: list[float]  # the factors of each varied element
    row_factors: list[float]  # factors of elements[0] ([1.0] if the absorber lacks it)
    column_factors: list[float]  # factors of elements[1] ([1.0] if none or the absorber lacks it)
    element_factors: dict[str, list[float]]  # {symbol: factors} of each element asked for
    grid: list[list[float]]  # the index over the grid [SI], rows x columns
    grids: dict[str, list[list[float]]]  # every index over the grid [SI]
    optimum: float  # [SI]
    default: float  # [SI]
    worst: float  # [SI]
    worst_factors: dict[str, float]
    worst_change_percent: float  # [%]
    improvement_vs_default_percent: float  # [%]
    optimum_improvement_percent: float  # [%]
    limits: dict[str, float | None]
    worst_constraint_ratio: dict[str, float]


#: A record of any study.
AnyRecord = (
    StudyRecord
    | FullbandRecord
    | ParetoRecord
    | BoundRecord
    | RobustnessRecord
    | PracticalRecord
    | PracticalEvaluation
    | SensitivityRecord
)

#: The record type of each study (a union where a study writes records of two kinds).
RECORD_TYPES: dict[str, Any] = {
    "bushes": StudyRecord,
    "jm_all": StudyRecord,
    "strut": StudyRecord,
    "relaxation": StudyRecord,
    "all": StudyRecord,
    "sensitivity": SensitivityRecord,
    "fullband": FullbandRecord,
    "pareto": ParetoRecord,
    "passive_bound": BoundRecord,
    "robustness": RobustnessRecord,
    "practical": PracticalRecord | PracticalEvaluation,
}


def record_type(study: str) -> Any:
    """The record type of ``study`` (:data:`RECORD_TYPES`).

    Parameters
    ----------
    study : str
        A study's name.

    Returns
    -------
    type
        A TypedDict, or a union of two.

    Raises
    ------
    ValueError
        For a study with no declared record type.

    Examples
    --------
    >>> record_type("pareto").__name__
    'ParetoRecord'
    """
    try:
        return RECORD_TYPES[study]
    except KeyError:
        known = ", ".join(RECORD_TYPES)
        raise ValueError(f"no record type is declared for study {study!r} (known: {known})") from None


def index_value(record: ScoredRecord | SensitivityRecord | Mapping[str, Any], name: str) -> float:
    """The value of the index ``name`` of a record, for a name known only at run time (``record[objective]``).

    The type checker checks a record's keys where they are written out
    (``record["Jm"]``); this is the one place a record is read by a key held
    in a variable.

    Parameters
    ----------
    record : ScoredRecord or mapping
        A record holding indices (an optimisation or study record).
    name : str
        An index name (``"J1"``, ``"Jm"``, ...): J1, J1_Wk [m/s^2], J3 [N],
        Jm, Jm_H2, J2 [m].

    Returns
    -------
    float
        The index [SI].

    Examples
    --------
    >>> index_value({"J1": 1.2, "objective": "J1"}, "J1")
    1.2
    """
    return cast("float", cast("Mapping[str, Any]", record)[name])


def absorber_at(record: ScoredRecord | SensitivityRecord | Mapping[str, Any], slot: str) -> AbsorberRecord:
    """The absorber of a record at the location ``slot``, for a location known only at run time.

    Parameters
    ----------
    record : ScoredRecord or mapping
        A record holding a design.
    slot : str
        ``"strut"``, ``"stator_bush"`` or ``"rotor_bush"``.

    Returns
    -------
    AbsorberRecord
        Its layout and values (k [N/m], c [N s/m], b [kg]).

    Examples
    --------
    >>> absorber_at({"strut": {"layout": "I-1", "c": 5000.0}}, "strut")
    {'layout': 'I-1', 'c': 5000.0}
    """
    return cast("AbsorberRecord", cast("Mapping[str, Any]", record)[slot])


def _checked(study: str, records: Iterable[Mapping[str, Any]], direction: str) -> list[dict[str, Any]]:
    hint = record_type(study)
    out = []
    for i, record in enumerate(records):
        problems = type_problems(record, hint, f"record {i}")
        if problems:
            raise ValueError(
                f"{study} {direction}: record {i} does not conform to its type "
                f"(iwmlib.studies.schema): " + "; ".join(problems)
            )
        out.append(dict(record))
    return out


def to_json(study: str, records: Iterable[Mapping[str, Any]]) -> list[dict[str, Any]]:
    """The JSON form of a study's records, each checked against the study's record type first.

    Parameters
    ----------
    study : str
        The study's name (its record type is :func:`record_type`).
    records : iterable of mapping
        The study's records.

    Returns
    -------
    list of dict
        JSON-ready records (:func:`iwmlib.cache.to_jsonable`: tuples as
        lists, non-finite floats as strings).

    Raises
    ------
    ValueError
        If a record has a missing, unknown or mistyped key (all of its
        problems are listed, up to ten).

    Examples
    --------
    >>> to_json("sensitivity", [{"study": "sensitivity"}])  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: sensitivity to JSON: record 0 does not conform ...: missing key 'case' (SensitivityRecord); ...
    """
    return cast("list[dict[str, Any]]", to_jsonable(_checked(study, records, "to JSON")))


def from_json(study: str, data: Any) -> list[AnyRecord]:
    """A study's records read from their JSON form, each checked against the study's record type.

    Parameters
    ----------
    study : str
        The study's name (its record type is :func:`record_type`).
    data : list
        Parsed JSON: the ``"records"`` of a result file.

    Returns
    -------
    list of dict
        The records, typed as the study's record type.

    Raises
    ------
    ValueError
        If ``data`` is not a list or a record does not conform to its type.

    Examples
    --------
    >>> from_json("bushes", [])
    []
    >>> from_json("bushes", {"J1": 1.0})
    Traceback (most recent call last):
    ...
    ValueError: bushes from JSON: the records must be a list, got dict
    """
    if not isinstance(data, list):
        raise ValueError(f"{study} from JSON: the records must be a list, got {type(data).__name__}")
    return cast("list[AnyRecord]", _checked(study, data, "from JSON"))

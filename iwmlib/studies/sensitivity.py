"""The ``sensitivity`` study (Sec. 5, Figures 6-7): the best designs' elements varied on a grid.

Damping and inertance (by default; options: any one or two elements, any span) of the best
all-parameter designs for J1 and J3 (at the strut) and of the best bush pair for Jm (at G and at Y)
varied +-20 % on a grid, stiffness fixed.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence

import numpy as np

from ..indices import BatchEvaluator
from ..model import iwm_model
from ..optimise import design_from_record
from ..paper import PAPER_RESULTS
from ..parameters import VehicleParameters
from ..quantities import ELEMENT_NAMES, percent_change
from .common import Dependency, Study
from .engine import Context
from .profiles import Profile
from .records import best
from .schema import SensitivityRecord, StudyRecord, index_value

__all__ = ["STUDY", "SENSITIVITY_MAX_GRID", "check_sensitivity_options", "run_sensitivity", "summarise_sensitivity"]


def _factors(span: float, grid: int) -> list[float]:
    """``grid`` factors evenly spaced over ``1 - span ... 1 + span`` (1.0 exactly in the middle)."""
    factors = [float(f) for f in np.linspace(1.0 - span, 1.0 + span, grid)]
    if grid % 2:
        factors[grid // 2] = 1.0
    return factors


#: Largest ``grid`` of the sensitivity study (points per axis: 201 x 201 designs per case, about a second).
SENSITIVITY_MAX_GRID = 201


def check_sensitivity_options(options: Mapping, profile: Profile, params: VehicleParameters | None = None) -> dict:
    """The sensitivity study's options, checked and resolved (they enter the run key).

    ``elements``: one or two of ``"k"``, ``"c"``, ``"b"`` (grid rows, then
    columns); ``span``: relative variation, 0 < span < 1 (0.2 = +-20 %; the
    profile's ``spread`` by default); ``grid``: odd number of points per
    axis, 3 to :data:`SENSITIVITY_MAX_GRID` (the profile's by default).

    Parameters
    ----------
    options : mapping
        The options as given.
    profile : Profile
        The run's profile (its ``spread`` and ``grid`` are the defaults).
    params : VehicleParameters, optional
        The run's vehicle (unused).

    Returns
    -------
    dict
        ``elements``, ``span`` and ``grid``, resolved.

    Raises
    ------
    ValueError
        For an unknown or bad option.
    """
    unknown = [key for key in options if key not in ("elements", "span", "grid")]
    if unknown:
        raise ValueError(f"unknown option {unknown[0]!r} of study 'sensitivity'; its options: elements, span, grid")
    elements = options.get("elements", ("c", "b"))
    if isinstance(elements, str):
        elements = [part.strip() for part in elements.split(",") if part.strip()]
    if not isinstance(elements, Iterable) or not all(isinstance(e, str) for e in elements):
        raise ValueError(f"elements must be one or two of {', '.join(ELEMENT_NAMES)}, got {elements!r}")
    elements = list(dict.fromkeys(elements))
    if not 1 <= len(elements) <= 2 or any(e not in ELEMENT_NAMES for e in elements):
        raise ValueError(f"elements must be one or two of {', '.join(ELEMENT_NAMES)}, got {elements!r}")
    span = options.get("span")
    span = profile.spread if span is None else span
    if isinstance(span, bool) or not isinstance(span, (int, float)) or not 0.0 < span < 1.0:
        raise ValueError(f"span must be a number with 0 < span < 1 (0.2 = +-20 %), got {span!r}")
    grid = options.get("grid")
    grid = profile.grid if grid is None else grid
    if isinstance(grid, bool) or not isinstance(grid, int) or not 3 <= grid <= SENSITIVITY_MAX_GRID or grid % 2 == 0:
        raise ValueError(
            f"grid must be an odd integer from 3 to {SENSITIVITY_MAX_GRID} (points per axis), got {grid!r}"
        )
    return {"elements": elements, "span": float(span), "grid": int(grid)}


def _sensitivity_case(ctx: Context, case: str, record: StudyRecord, slot: str, index: str) -> SensitivityRecord:
    """Vary the chosen elements of ``slot`` of ``record``'s design on the grid.

    The grid's rows vary ``elements[0]``, its columns ``elements[1]`` (or
    nothing: one column); an element the absorber does not have is not
    varied (its axis is ``[1.0]``).
    """
    options = ctx.options
    design = design_from_record(record)
    absorber = design[slot]
    factors = _factors(options["span"], options["grid"])
    axes = list(options["elements"]) + [None] * (2 - len(options["elements"]))
    axis_factors = [factors if element in absorber.values else [1.0] for element in axes]
    evaluator = BatchEvaluator(iwm_model(ctx.params), {slot: absorber.name}, ctx.road, base=design)
    rows_f, cols_f = np.meshgrid(np.array(axis_factors[0]), np.array(axis_factors[1]), indexing="ij")
    columns = []
    for name in evaluator.parameter_names:
        symbol = name.split(".")[1]
        scale = np.ones_like(rows_f)
        if symbol == axes[0]:
            scale = scale * rows_f
        if symbol == axes[1]:
            scale = scale * cols_f
        columns.append(absorber.values[symbol] * scale.ravel())
    result = evaluator(np.column_stack(columns), ctx.noted)
    shape = rows_f.shape
    grids = {name: getattr(result, name).reshape(shape).tolist() for name in ("J1", "J3", "Jm")}
    grid = np.array(grids[index])
    default = record["default"][index]
    worst = float(grid.max())
    optimum = float(index_value(record, index))
    where = np.unravel_index(int(grid.argmax()), shape)
    varied = {element: axis_factors[i] for i, element in enumerate(axes) if element is not None}
    return {
        "study": ctx.name,
        "case": case,
        "profile": ctx.profile_name,
        "index": index,
        "slot": slot,
        "source_study": record["study"],
        "source_case": record["case"],
        "strut": record["strut"],
        "stator_bush": record["stator_bush"],
        "rotor_bush": record["rotor_bush"],
        "elements": list(options["elements"]),
        "span": options["span"],
        "factors": factors,
        "row_factors": axis_factors[0],
        "column_factors": axis_factors[1],
        "element_factors": varied,
        "grid": grids[index],
        "grids": grids,
        "optimum": optimum,
        "default": default,
        "worst": worst,
        "worst_factors": {element: varied[element][where[i]] for i, element in enumerate(axes) if element},
        "worst_change_percent": percent_change(worst, optimum),
        "improvement_vs_default_percent": percent_change(worst, default),
        "optimum_improvement_percent": percent_change(optimum, default),
        "limits": record["limits"],
        "worst_constraint_ratio": {
            name: float(np.max(np.array(grids[name])) / limit)
            for name, limit in record["limits"].items()
            if limit and name in grids
        },
    }


def run_sensitivity(ctx: Context, dependency: Dependency) -> list[SensitivityRecord]:
    """The ``sensitivity`` study's records (see the module docstring).

    Parameters
    ----------
    ctx : Context
        The run (:class:`~iwmlib.studies.engine.Context`): vehicle, road,
        method, seed, layouts, options, cache and workers.
    dependency : callable
        ``dependency(name) -> records``: the records of study ``name`` with
        the same inputs (the catalogue runs or reads them); here ``all``, ``bushes``.

    Returns
    -------
    list of dict
        One :class:`~iwmlib.studies.schema.SensitivityRecord` per case (strut-J1, strut-J3, G-Jm, Y-Jm).
    """
    every = dependency("all")
    bushes = dependency("bushes")
    records = [
        _sensitivity_case(ctx, "strut-J1", best(every, objective="J1"), "strut", "J1"),
        _sensitivity_case(ctx, "strut-J3", best(every, objective="J3"), "strut", "J3"),
    ]
    top = best(bushes, objective="Jm")
    for case, slot in (("G-Jm", "stator_bush"), ("Y-Jm", "rotor_bush")):
        records.append(_sensitivity_case(ctx, case, top, slot, "Jm"))
    return records


def summarise_sensitivity(records: Sequence[SensitivityRecord]) -> list[dict]:
    """The worst case of each sensitivity grid.

    Parameters
    ----------
    records : sequence of dict
        Records of the ``sensitivity`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    list of dict
        Summary rows (:func:`summary_row`).
    """
    rows = []
    for rec in records:
        entry = PAPER_RESULTS.get(f"sensitivity.{rec['case']}")
        rows.append(
            {
                "label": f"{rec['case']} worst of {'/'.join(rec['elements'])} +-{100 * rec['span']:.0f} %",
                "case": rec["source_case"],
                "index": rec["index"],
                "value": rec["worst"],
                "default": rec["default"],
                "change_percent": rec["improvement_vs_default_percent"],
                "paper_percent": entry["change_percent"] if entry else None,
                "active": f"{rec['worst_change_percent']:+.2f} % vs optimum",
            }
        )
    return rows


#: The study's entry of :data:`~iwmlib.studies.catalogue.CATALOGUE`.
STUDY = Study(
    "sensitivity",
    run_sensitivity,
    summarise_sensitivity,
    "grids of +-span of any one or two elements; +-20 % of damping and inertance (Sec. 5, Figs. 6-7)",
    check_sensitivity_options,
    depends=("all", "bushes"),
)

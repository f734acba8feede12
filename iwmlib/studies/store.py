"""Study result files, keyed by everything that determines them.

A study run is stored as ``<results_dir>/<study>/<key>.json``, where the key
is a hash of the run's inputs (:func:`~iwmlib.studies.engine.run_inputs`: study, profile, vehicle,
road, optimiser method, seed, layouts and the optimiser's fixed settings).
Runs with other inputs therefore sit side by side and never replace each
other, and a reader asks for exactly the run it wants. Each file holds a
header (schema, study, key, inputs), what the run's own computations warned
about (:func:`warning_entries`) and the records; :func:`read_run`
checks the header against what was asked, :func:`list_runs` lists what is
stored. A file whose content would not change is not rewritten, so a
results directory that is read-only works when everything is cached.
"""

from __future__ import annotations

import json
import math
import os
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..cache import atomic_write_json, cache_key, read_json, to_jsonable
from .schema import RECORD_SCHEMA, AnyRecord, from_json, to_json

__all__ = [
    "RunInfo",
    "run_key",
    "run_path",
    "write_run",
    "read_run",
    "read_stored",
    "list_runs",
    "warning_entries",
    "as_warning",
]


def run_key(inputs: Mapping[str, Any]) -> str:
    """Key of a run: hash of its inputs and :data:`~iwmlib.studies.schema.RECORD_SCHEMA`."""
    return cache_key({"schema": RECORD_SCHEMA, **inputs})


def run_path(results_dir: str | os.PathLike, study: str, key: str) -> Path:
    """File of a run: ``<results_dir>/<study>/<key>.json``.

    Parameters
    ----------
    results_dir : str or path
        The results directory.
    study : str
        The study's name (a subdirectory).
    key : str
        The run's key (:func:`run_key`).

    Returns
    -------
    Path

    Examples
    --------
    >>> run_path("results", "bushes", "abc123").as_posix()
    'results/bushes/abc123.json'
    """
    return Path(results_dir) / study / f"{key}.json"


def _content(study: str, inputs: Mapping[str, Any], records: Sequence[Mapping], noted: Sequence[Mapping]) -> dict:
    return {
        "schema": RECORD_SCHEMA,
        "study": study,
        "key": run_key(inputs),
        "inputs": to_jsonable(dict(inputs)),
        "warnings": to_jsonable([dict(entry) for entry in noted]),
        "records": to_json(study, records),
    }


def warning_entries(noted: Sequence[Warning]) -> list[dict]:
    """JSON-ready entries ``{"category", "message", "count", "bound"}`` of warning instances, in order.

    ``count`` and ``bound`` are those of an
    :class:`~iwmlib.indices.IllConditionedWarning` (1 and None for others).

    Parameters
    ----------
    noted : sequence of Warning
        Warning instances (e.g. the ``noted`` list of a :class:`~iwmlib.studies.engine.Context`).

    Returns
    -------
    list of dict

    Examples
    --------
    >>> warning_entries([RuntimeWarning("m")])
    [{'category': 'RuntimeWarning', 'message': 'm', 'count': 1, 'bound': None}]
    """
    out = []
    for warning in noted:
        bound = getattr(warning, "bound", None)
        out.append(
            {
                "category": type(warning).__name__,
                "message": str(warning),
                "count": int(getattr(warning, "count", 1)),
                "bound": float(bound) if bound is not None and math.isfinite(bound) else None,
            }
        )
    return out


def as_warning(entry: Mapping[str, Any]) -> Warning:
    """The warning instance of an entry of :func:`warning_entries` (its category, message, count and bound).

    Parameters
    ----------
    entry : mapping
        ``{"category", "message", "count", "bound"}``; a category other
        than :class:`~iwmlib.indices.IllConditionedWarning` and
        :class:`~iwmlib.indices.StateSpaceAccuracyWarning` becomes a
        ``RuntimeWarning``.

    Returns
    -------
    Warning

    Examples
    --------
    >>> w = as_warning({"category": "IllConditionedWarning", "message": "m", "count": 2, "bound": 1e-9})
    >>> type(w).__name__, w.count, w.bound
    ('IllConditionedWarning', 2, 1e-09)
    """
    from ..indices import IllConditionedWarning, StateSpaceAccuracyWarning

    category, message = entry["category"], str(entry["message"])
    if category == "IllConditionedWarning":
        bound = entry.get("bound")
        return IllConditionedWarning(message, int(entry["count"]), math.nan if bound is None else float(bound))
    known: dict[str, type[Warning]] = {"StateSpaceAccuracyWarning": StateSpaceAccuracyWarning}
    return known.get(category, RuntimeWarning)(message)


def write_run(
    results_dir: str | os.PathLike,
    study: str,
    inputs: Mapping[str, Any],
    records: Sequence[Mapping],
    noted: Sequence[Mapping] = (),
) -> Path:
    """Store a run's records (atomically; not at all if the stored file is already the same).

    Parameters
    ----------
    results_dir : str or path
        The results directory.
    study : str
        The study's name.
    inputs : mapping
        Everything that determines the records
        (:func:`iwmlib.studies.engine.run_inputs`); the key is their hash.
    records : sequence of mapping
        The study's records (of :func:`iwmlib.studies.catalogue.run_study`),
        each checked against the study's record type
        (:func:`iwmlib.studies.schema.to_json`).
    noted : sequence of mapping, optional
        What the run's own computations warned about, in order
        (:func:`warning_entries`): a read of the run says it again.

    Returns
    -------
    Path
        The run's file.

    Raises
    ------
    ValueError
        If a record does not conform to the study's record type (nothing is written).
    """
    content = _content(study, inputs, records, noted)
    path = run_path(results_dir, study, content["key"])
    if read_json(path) == json.loads(json.dumps(content)):
        return path
    return atomic_write_json(path, content)


def _stored(results_dir: str | os.PathLike, study: str, inputs: Mapping[str, Any]) -> tuple[dict, bytes] | None:
    """The stored run's content and bytes if its header is exactly that of these inputs, else None."""
    key = run_key(inputs)
    try:
        raw = run_path(results_dir, study, key).read_bytes()
        data = json.loads(raw)
    except (FileNotFoundError, UnicodeDecodeError, json.JSONDecodeError):
        return None
    if not isinstance(data, dict) or not isinstance(data.get("records"), list):
        return None
    expected = {"schema": RECORD_SCHEMA, "study": study, "key": key, "inputs": to_jsonable(dict(inputs))}
    if any(data.get(name) != value for name, value in json.loads(json.dumps(expected)).items()):
        return None
    return data, raw


def read_run(results_dir: str | os.PathLike, study: str, inputs: Mapping[str, Any]) -> list[AnyRecord] | None:
    """Records of the run with these inputs, or None if it is not stored (or does not match).

    The stored header must be exactly the one of these inputs, and each
    record must conform to the study's record type
    (:func:`iwmlib.studies.schema.from_json`); a file whose records do not
    is not used (a RuntimeWarning says why), so the run is computed again.

    Parameters
    ----------
    results_dir : str or path
        The results directory.
    study : str
        The study's name.
    inputs : mapping
        The run's inputs (:func:`iwmlib.studies.engine.run_inputs`);
        the stored header must hold exactly these.

    Returns
    -------
    list of dict or None
        The records, as :func:`write_run` stored them (typed by the
        study's record type).
    """
    found = _stored(results_dir, study, inputs)
    if found is None:
        return None
    try:
        return from_json(study, found[0]["records"])
    except ValueError as exc:
        where = run_path(results_dir, study, run_key(inputs))
        warnings.warn(f"{where} is not used: {exc}", RuntimeWarning, stacklevel=2)
        return None


def read_stored(
    results_dir: str | os.PathLike, study: str, inputs: Mapping[str, Any]
) -> tuple[list[AnyRecord], list[dict], bytes] | None:
    """:func:`read_run` with what the run warned about and the file's bytes: (records, warnings, bytes), or None.

    Parameters
    ----------
    results_dir : str or path
        The results directory.
    study : str
        The study's name.
    inputs : mapping
        The run's inputs (:func:`iwmlib.studies.engine.run_inputs`).

    Returns
    -------
    tuple or None
        The records (typed), the warning entries (:func:`warning_entries`)
        and the bytes of the file; None if there is no such run, or its
        header, warnings or records do not match (silently: the run is run).
    """
    found = _stored(results_dir, study, inputs)
    if found is None:
        return None
    data, raw = found
    entries = data.get("warnings")
    if not isinstance(entries, list) or not all(_is_entry(e) for e in entries):
        return None
    try:
        return from_json(study, data["records"]), entries, raw
    except ValueError:
        return None


def _is_entry(entry: Any) -> bool:
    return (
        isinstance(entry, dict)
        and isinstance(entry.get("category"), str)
        and isinstance(entry.get("message"), str)
        and isinstance(entry.get("count"), int)
        and (entry.get("bound") is None or isinstance(entry.get("bound"), float))
    )


@dataclass(frozen=True)
class RunInfo:
    """A stored run: where it is and what produced it.

    Parameters
    ----------
    study : str
        The study's name.
    key : str
        The run's key (:func:`run_key`).
    path : Path
        The run's file.
    inputs : dict
        The run's inputs, as stored in its header.
    records : int
        Number of records in the file.
    modified : float
        Modification time of the file, POSIX [s].
    """

    study: str
    key: str
    path: Path
    inputs: dict
    records: int
    modified: float  # POSIX time of the file [s]

    def describe(self) -> str:
        """One line: study, profile, speed, roughness, method, seed, overrides, records."""
        i = self.inputs
        road = i.get("road") or {}
        speed = road.get("speed", float("nan")) * 3.6
        overrides = ", ".join(f"{k}={v:g}" for k, v in sorted((i.get("overrides") or {}).items())) or "Table 1"
        layouts = ",".join(i.get("layouts") or [])
        return (
            f"{self.study:<12} {self.key}  {i.get('profile', '?'):<5} V={speed:g} km/h kappa={road.get('kappa', 0):g} "
            f"{i.get('method', '?')} seed={i.get('seed', '?')} vehicle: {overrides}; layouts {layouts}; "
            f"{self.records} records"
        )


def list_runs(results_dir: str | os.PathLike) -> list[RunInfo]:
    """Every stored run under ``results_dir``, by study then time."""
    found = []
    root = Path(results_dir)
    if not root.is_dir():
        return []
    for path in sorted(root.glob("*/*.json")):
        data = read_json(path)
        if not isinstance(data, dict) or data.get("schema") != RECORD_SCHEMA or path.parent.name == "cache":
            continue
        found.append(
            RunInfo(
                study=str(data.get("study")),
                key=str(data.get("key")),
                path=path,
                inputs=dict(data.get("inputs") or {}),
                records=len(data.get("records") or []),
                modified=path.stat().st_mtime,
            )
        )
    return sorted(found, key=lambda r: (r.study, r.modified))

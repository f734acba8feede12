"""The numbers the book glues, collected and guarded (``_build/numbers.json``, ``iwm numbers``).

Every number a chapter glues (:func:`iwmlib.book.run.glue`) is recorded in the
executed notebook beside its glue output, with its unit and its *kind*:

``"fixed"``
    a computed value of a fixed input (an index of a given design, a count,
    a simulated RMS on a seeded road): it must be reproduced to
    :data:`FIXED_RTOL` (relative).
``"optimum"``
    the value an optimiser reached (smaller is better, or larger with
    ``sense="max"``): a better value is reported, a worse one fails beyond
    :data:`OPTIMUM_RTOL` (relative). A percent change (unit ``"%"``) is
    compared through the ratio 1 + value / 100, i.e. as the index itself.
``"design"``
    a property of an optimum other than its objective (an element value,
    another index, a layout name): it must match to :data:`OPTIMUM_RTOL`
    while the optima it follows are unchanged (those of its page, and of
    the pages of the studies its page's studies depend on: the document's
    ``follows``), and is reported, not failed, when one of them moved (a
    better optimum may be another design).
``"error"``
    a measured relative disagreement between two methods (floating-point
    noise, not reproducible to the bit across machines): it fails only
    above :data:`ERROR_FACTOR` times the expected value (or
    :data:`ERROR_FLOOR`, whichever is larger).

Text is recorded only when a glue call names a kind for it (a layout name of
an optimum, say); other glued text (commit, dates, sentences) is not a number.

:func:`collect` reads the executed chapters into the document written to
``_build/numbers.json`` (schema :data:`SCHEMA`); :func:`compare` checks it
against the committed ``book/numbers.expected.json`` (``iwm numbers check``),
and ``iwm numbers update`` rewrites that file, so that a change of a number
is a diff in review.
"""

from __future__ import annotations

import json
import math
import numbers as _numbers
import os
import tempfile
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple

__all__ = [
    "Glue",
    "SCHEMA",
    "KINDS",
    "FIXED_RTOL",
    "OPTIMUM_RTOL",
    "ERROR_FACTOR",
    "ERROR_FLOOR",
    "METADATA_KEY",
    "number_metadata",
    "collect",
    "write_numbers",
    "read_numbers",
    "Comparison",
    "compare",
]

#: Schema of ``numbers.json``.
SCHEMA = "iwm-numbers-1"
#: Kinds of a recorded number (see the module docstring).
KINDS: tuple[str, ...] = ("fixed", "optimum", "design", "error")
#: Relative tolerance of a ``fixed`` number.
FIXED_RTOL = 1e-9
#: How much worse (relative) an ``optimum`` may be, and the tolerance of a ``design`` number.
OPTIMUM_RTOL = 1e-6
#: An ``error`` number fails above this many times its expected value ...
ERROR_FACTOR = 10.0
#: ... or above this, whichever is larger (relative disagreements).
ERROR_FLOOR = 1e-13
#: Key of the glue output's metadata that holds the record.
METADATA_KEY = "iwm_number"
_SENSES = ("min", "max")


class Glue(NamedTuple):
    """One value a chapter glues, with what :func:`iwmlib.book.run.glue` records of it.

    The tables-and-figures modules of the studies (:mod:`iwmlib.book.studies`)
    return lists of these, and a chapter glues them all with
    :func:`iwmlib.book.run.glue_all`.

    Parameters
    ----------
    name : str
        Glue name, unique on the page.
    value : object
        A number, text, a table or a figure.
    unit : str
        Unit of a number as the page shows it (``"%"``, ``"µm"``, ...).
    kind : {"fixed", "optimum", "design", "error"}, optional
        What the number is (see the module docstring).
    sense : {"min", "max"}
        Which way an ``"optimum"`` is better.
    number : float, optional
        The number behind a value glued as formatted text.

    Examples
    --------
    >>> Glue("gain", -82.5, "%", "optimum")
    Glue(name='gain', value=-82.5, unit='%', kind='optimum', sense='min', number=None)
    """

    name: str
    value: Any
    unit: str = ""
    kind: str | None = None
    sense: str = "min"
    number: Any = None


def _is_number(value: Any) -> bool:
    return isinstance(value, _numbers.Real) and not isinstance(value, bool)


def number_metadata(
    value: Any, unit: str = "", kind: str | None = None, sense: str = "min", number: Any = None
) -> dict | None:
    """The record of one glued value, for the glue output's metadata (None if it is not a number).

    Parameters
    ----------
    value : object
        The glued value.
    unit : str
        Its unit as shown (``"%"``, ``"µm"``, ``"N"``, ``""`` for a count or ratio).
    kind : {"fixed", "optimum", "design", "error"}, optional
        See the module docstring; ``"fixed"`` for a number by default. Text is
        recorded only with a kind.
    sense : {"min", "max"}
        Which way an ``optimum`` is better.
    number : float, optional
        The number behind a value glued as formatted text (recorded instead).

    Examples
    --------
    >>> number_metadata(-82.48, "%", "optimum")
    {'value': -82.48, 'unit': '%', 'kind': 'optimum', 'sense': 'min'}
    >>> number_metadata("a sentence") is None
    True
    """
    if number is not None:
        value = number
    if kind is None:
        if not _is_number(value):
            return None
        kind = "fixed"
    if kind not in KINDS:
        raise ValueError(f"unknown kind {kind!r} of a glued number; use one of {', '.join(KINDS)}")
    if sense not in _SENSES:
        raise ValueError(f"sense must be 'min' or 'max', got {sense!r}")
    if _is_number(value):
        value = float(value) if not isinstance(value, _numbers.Integral) else int(value)
        if isinstance(value, float) and not math.isfinite(value):
            value = repr(value)  # JSON has no inf or nan; compared as text
    elif not isinstance(value, str):
        raise ValueError(f"a glued number must be a real number or text, got {type(value).__name__}")
    out = {"value": value, "unit": str(unit), "kind": kind}
    if kind == "optimum":
        out["sense"] = sense
    return out


def _glued(notebook: Mapping) -> Iterable[tuple[str, dict]]:
    for cell in notebook.get("cells", []):
        for output in cell.get("outputs", []) if cell.get("cell_type") == "code" else []:
            meta = output.get("metadata") or {}
            record = meta.get(METADATA_KEY)
            name = (meta.get("scrapbook") or {}).get("name")
            if record is not None and name:
                yield name, record


def collect(
    chapters: Sequence[tuple[str, Path]], profile: str | None = None, follows: Mapping[str, Sequence[str]] | None = None
) -> dict:
    """The numbers document of executed chapters: ``{"schema", "profile", "follows", "numbers": [...]}``.

    Parameters
    ----------
    chapters : sequence of (page, path)
        Each executed notebook and its page name (``"chapters/02_bush_optimisation"``).
    follows : mapping of page to pages, optional
        The pages whose optima each page's ``design`` numbers follow (besides its own).
    profile : str, optional
        The profile recorded (and compared by :func:`compare`); by default
        the one papermill passed to every chapter (``"mixed"`` if they differ).

    Raises
    ------
    ValueError
        If a page glues one name twice with different values.
    """
    out: list[dict] = []
    profiles = set()
    for page, path in chapters:
        notebook = json.loads(Path(path).read_text(encoding="utf-8"))
        parameters = (notebook.get("metadata", {}).get("papermill") or {}).get("parameters") or {}
        profiles.add(parameters.get("profile"))
        seen: dict[str, dict] = {}
        for name, record in _glued(notebook):
            entry = {"name": name, "page": page, **record}
            if name in seen and seen[name] != entry:
                raise ValueError(f"{page} glues {name!r} twice with different values")
            if name not in seen:
                seen[name] = entry
                out.append(entry)
    if profile is None:
        profile = profiles.pop() if len(profiles) == 1 else "mixed"
    follows = {page: sorted(pages) for page, pages in (follows or {}).items() if pages}
    return {"schema": SCHEMA, "profile": profile, "follows": follows, "numbers": out}


def write_numbers(document: Mapping, path: str | os.PathLike) -> Path:
    """Write a numbers document as JSON, atomically (sorted by page and name, one number a line)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    rows = sorted(document["numbers"], key=lambda n: (n["page"], n["name"]))
    body = ",\n".join("    " + json.dumps(row, ensure_ascii=False, sort_keys=False) for row in rows)
    text = (
        "{\n"
        f'  "schema": {json.dumps(document["schema"])},\n'
        f'  "profile": {json.dumps(document.get("profile"))},\n'
        f'  "follows": {json.dumps(document.get("follows") or {}, ensure_ascii=False)},\n'
        f'  "numbers": [\n{body}\n  ]\n'
        "}\n"
    )
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    with os.fdopen(fd, "w", encoding="utf-8") as handle:
        handle.write(text)
    os.chmod(tmp, 0o644)
    os.replace(tmp, path)
    return path


def read_numbers(path: str | os.PathLike) -> dict:
    """A numbers document, checked (one-line ``ValueError`` if it is not one)."""
    try:
        document = json.loads(Path(path).read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path} is not JSON: {exc.msg} (line {exc.lineno})") from None
    if not isinstance(document, dict) or document.get("schema") != SCHEMA:
        raise ValueError(f"{path} is not a numbers file of schema {SCHEMA}")
    rows = document.get("numbers")
    if not isinstance(rows, list) or not all(
        isinstance(r, dict) and {"name", "page", "value", "unit", "kind"} <= set(r) for r in rows
    ):
        raise ValueError(f"{path}: 'numbers' must be a list of {{name, page, value, unit, kind}}")
    keys = [(r["page"], r["name"]) for r in rows]
    if len(set(keys)) != len(keys):
        raise ValueError(f"{path} lists a number twice")
    return document


@dataclass
class Comparison:
    """The outcome of :func:`compare`.

    Attributes
    ----------
    failures : list of str
        One line per number outside its tolerance, and per name that
        appeared or disappeared.
    improved : list of str
        Optima better than expected.
    changed : list of str
        ``design`` numbers that moved with their page's optimum.
    checked : int
        Numbers compared.
    """

    failures: list[str] = field(default_factory=list)
    improved: list[str] = field(default_factory=list)
    changed: list[str] = field(default_factory=list)
    checked: int = 0

    @property
    def ok(self) -> bool:
        """True if nothing failed."""
        return not self.failures


def _relative(built: float, expected: float) -> float:
    if built == expected:
        return 0.0
    return abs(built - expected) / max(abs(expected), abs(built))


def _as_ratio(value: float, unit: str) -> float:
    """A percent change as the ratio of the index to its reference; anything else as it is."""
    return 1.0 + value / 100.0 if unit == "%" else value


def _same(built: Any, expected: Any, rtol: float) -> bool:
    if _is_number(built) and _is_number(expected):
        return _relative(float(built), float(expected)) <= rtol
    return built == expected


def _label(row: Mapping) -> str:
    unit = f" {row['unit']}" if row.get("unit") else ""
    return f"{row['page']}::{row['name']}"[:120] + f" = {row['value']!r}{unit}"


def compare(expected: Mapping, built: Mapping) -> Comparison:
    """Check a built numbers document against the expected one (see the module docstring).

    Examples
    --------
    >>> e = {"profile": "full", "numbers": [{"name": "x", "page": "p", "value": -50.0, "unit": "%",
    ...       "kind": "optimum", "sense": "min"}]}
    >>> b = {"profile": "full", "numbers": [{**e["numbers"][0], "value": -51.0}]}
    >>> result = compare(e, b)
    >>> result.ok, len(result.improved)
    (True, 1)
    >>> compare(b, e).failures[0].startswith("worse")
    True
    """
    result = Comparison()
    if expected.get("profile") != built.get("profile"):
        result.failures.append(
            f"profile: the expected numbers are of the {expected.get('profile')!r} profile, "
            f"the built ones of {built.get('profile')!r}"
        )
        return result
    want = {(r["page"], r["name"]): r for r in expected["numbers"]}
    have = {(r["page"], r["name"]): r for r in built["numbers"]}
    for key in sorted(set(want) - set(have)):
        result.failures.append(f"disappeared: {_label(want[key])}")
    for key in sorted(set(have) - set(want)):
        result.failures.append(f"appeared: {_label(have[key])}")
    moved_pages = set()
    follows = {page: {page, *pages} for page, pages in (built.get("follows") or {}).items()}
    for key in sorted(set(want) & set(have)):
        e, b = want[key], have[key]
        if e["kind"] != "optimum":
            continue
        result.checked += 1
        if _same(b["value"], e["value"], FIXED_RTOL):
            continue
        moved_pages.add(key[0])
        if not (_is_number(b["value"]) and _is_number(e["value"])):
            result.failures.append(f"changed: {_label(b)}, expected {e['value']!r}")
            continue
        sign = 1.0 if e.get("sense", "min") == "min" else -1.0
        x_b, x_e = _as_ratio(b["value"], e["unit"]), _as_ratio(e["value"], e["unit"])
        worse = sign * (x_b - x_e) / abs(x_e) if x_e else sign * x_b
        if worse <= 0.0:
            result.improved.append(f"better: {_label(b)}, expected {e['value']!r}")
        elif worse > OPTIMUM_RTOL:
            result.failures.append(f"worse by {worse:.3g} (relative): {_label(b)}, expected {e['value']!r}")
    for key in sorted(set(want) & set(have)):
        e, b = want[key], have[key]
        if e["kind"] == "optimum":
            continue
        result.checked += 1
        if e["kind"] != b["kind"] or e.get("unit") != b.get("unit"):
            result.failures.append(f"kind or unit changed: {_label(b)}, expected {e['kind']} [{e.get('unit')}]")
            continue
        if e["kind"] == "fixed":
            if not _same(b["value"], e["value"], FIXED_RTOL):
                result.failures.append(f"changed: {_label(b)}, expected {e['value']!r}")
        elif e["kind"] == "error":
            limit = max(ERROR_FACTOR * abs(e["value"]), ERROR_FLOOR) if _is_number(e["value"]) else None
            if limit is None or not _is_number(b["value"]) or abs(b["value"]) > limit:
                result.failures.append(f"larger than {limit!r}: {_label(b)}, expected {e['value']!r}")
        elif not _same(b["value"], e["value"], OPTIMUM_RTOL):
            if moved_pages & set(follows.get(key[0], [key[0]])):
                result.changed.append(f"moved with its optimum: {_label(b)}, expected {e['value']!r}")
            else:
                result.failures.append(f"changed (its optima did not): {_label(b)}, expected {e['value']!r}")
    return result

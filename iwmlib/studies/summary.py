"""Summary rows of a study's best results against the default and the paper, and their text table.

Each study's summary function (``summarise_<study>``) is in the study's module and makes its rows
with :func:`summary_row`.

Each row: ``label``, ``case``, ``index``, ``value`` [SI], ``default`` [SI],
``change_percent`` [%], ``paper_percent`` [%] (None where the paper gives no
number) and ``active`` (active constraints).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from ..paper import PAPER_RESULTS
from ..quantities import INDICES

__all__ = ["summary_row", "format_summary"]


def summary_row(label: str, record: Mapping, paper: str | None = None, index: str | None = None) -> dict:
    """One row for ``record`` (its objective unless ``index``), with the paper's result ``paper``.

    Parameters
    ----------
    label : str
        What the row shows (``"damper G+Y"``, ``"best bush pair"``, ...).
    record : mapping
        A study record (:class:`~iwmlib.studies.schema.StudyRecord`):
        its indices [SI], ``default``, ``improvement`` [%], ``case`` and
        ``active_constraints`` are read.
    paper : str, optional
        Key of the paper's result (:data:`iwmlib.paper.PAPER_RESULTS`)
        whose ``change_percent`` is shown; None: the paper gives none.
    index : str, optional
        The index shown (J1 [m/s^2], J3 [N], Jm [m], ...); the record's
        objective by default.

    Returns
    -------
    dict
        ``label``, ``case``, ``index``, ``value`` [SI], ``default`` [SI],
        ``change_percent`` [%], ``paper_percent`` [%] (or None) and
        ``active`` (the active constraints, ``"-"`` if none).

    Examples
    --------
    >>> record = {"objective": "Jm", "case": "G=I-1, Y=I-1", "Jm": 2e-6, "default": {"Jm": 2.26e-6},
    ...           "improvement": {"Jm": -11.5}, "active_constraints": ["J1"]}
    >>> row = summary_row("damper G+Y", record, "bushes.damper_both")
    >>> row["value"], row["change_percent"], row["paper_percent"], row["active"]
    (2e-06, -11.5, -82.5, 'J1')
    """
    index = index or record["objective"]
    entry = PAPER_RESULTS.get(paper) if paper else None
    return {
        "label": label,
        "case": record.get("case"),
        "index": index,
        "value": record[index],
        "default": record["default"][index],
        "change_percent": record["improvement"][index],
        "paper_percent": entry["change_percent"] if entry else None,
        "active": ",".join(record.get("active_constraints", [])) or "-",
    }


def format_summary(rows: Sequence[Mapping]) -> str:
    """Summary rows as a fixed-width text table (display units, ASCII)."""
    lines = [
        f"{'result':<30} {'layouts':<28} {'index':<5} {'value':>11} {'default':>11} {'change':>9} {'paper':>8}  active"
    ]
    for row in rows:
        quantity = INDICES[row["index"]]
        paper = "" if row["paper_percent"] is None else f"{row['paper_percent']:+.1f}%"
        lines.append(
            f"{row['label']:<30} {row['case'] or '':<28} {row['index']:<5} {quantity.display(row['value']):>11.5g} "
            f"{quantity.display(row['default']):>11.5g} {row['change_percent']:>+8.2f}% {paper:>8}  {row['active']}"
        )
    return "\n".join(lines)

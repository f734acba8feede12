"""Tables of the ``fullband`` study (chapter 10): the paper's Jm optima beside the full-band optima."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from ...quantities import INDICES
from ..tables import Table, design_text, fmt, percent

__all__ = ["fullband_table"]


def fullband_table(optima: Sequence[Mapping], caption: str = "", note: str = "") -> Table:
    """Optima of the ``fullband`` chapter (:func:`iwmlib.studies.records.fullband_optima`): Jm and Jm_H2 side by side.

    Columns: problem, design, optimised absorbers, J1 [m/s²], J3 [N], Jm and
    Jm_H2 [µm] with their change against the default, active constraints.
    """
    header = [
        "problem",
        "design",
        "optimised absorbers",
        "$J_1$ [m/s²]",
        "$J_3$ [N]",
        "$J_m$ [µm]",
        "$J_{m,H_2}$ [µm]",
        "active constraints",
    ]
    rows = []
    for item in optima:
        rec = item["record"]
        gap = [f"{fmt(INDICES[i].display(rec[i]))} ({percent(rec['improvement'][i])})" for i in ("Jm", "Jm_H2")]
        active = ", ".join(f"${INDICES[a].tex}$" for a in rec.get("active_constraints") or []) or "none"
        rows.append([item["problem"], item["design"], design_text(rec), fmt(rec["J1"]), fmt(rec["J3"]), *gap, active])
    return Table(header, rows, caption, note, "lllrrrrl")

"""Measured run times of the two optimisers, for the reproducibility page.

``benchmarks/bench_studies.py --method M --output benchmarks/results/studies-full-M.json``
(``make bench-methods`` runs both) times the full profile of the paper's
studies from an empty results directory and records, per study, the wall
time [s] and the headline optima, with the commit, date, machine and load
it ran on. Timing every optimisation twice at every book build would take
far longer than the book itself, so the book shows these recorded
measurements, says when and where they were made, and is rebuilt with new
ones by rerunning the benchmark.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

from .chapters import project_root

__all__ = ["METHOD_REPORTS", "method_reports", "report_note"]

#: Report of each optimiser, relative to the project root.
METHOD_REPORTS: dict[str, str] = {
    "fast": "benchmarks/results/studies-full-fast.json",
    "paper": "benchmarks/results/studies-full-paper.json",
}


def method_reports(root: str | os.PathLike | None = None) -> dict[str, dict]:
    """The recorded benchmark report of each optimiser that has one.

    Parameters
    ----------
    root : path, optional
        Project root (found from the working directory by default).

    Returns
    -------
    dict of method name to report
        Only the methods whose file exists; a report whose profile is not
        ``full`` is left out (it would not compare like with like).
    """
    base = Path(root) if root is not None else project_root()
    out = {}
    for method, rel in METHOD_REPORTS.items():
        path = base / rel
        if path.is_file():
            report = json.loads(path.read_text(encoding="utf-8"))
            if report.get("profile") == "full" and report.get("method") == method:
                out[method] = report
    return out


def report_note(reports: dict[str, dict]) -> str:
    """One sentence per report: where, when and on what it was measured."""
    parts = []
    for method, report in reports.items():
        commit = (report.get("commit") or "unknown")[:10]
        load = report.get("load_average_at_start") or [float("nan")]
        total = report.get("total_wall_s", float("nan"))
        parts.append(
            f"<code>{method}</code>: measured {report.get('measured', 'at an unrecorded date')} at commit "
            f"<code>{commit}</code> on {report.get('cpus', '?')} CPUs (load average {load[0]:.1f} at the start), "
            f"{total:.0f} s in all"
        )
    return "; ".join(parts) + "." if parts else ""

"""Tables of the ``fullband`` study (chapter 10): the paper's Jm optima beside the full-band optima, the designs of
its gap PSD figure, and what the chapter glues of them and of the study's Jm_H2 checks.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from ...model import Design
from ...optimise import design_from_record
from ...quantities import INDICES
from ...studies.records import FULLBAND_H2_HELD, FULLBAND_MIN_H2, FULLBAND_PAPER
from ..links import ExplorerLink
from ..numbers import Glue
from ..tables import Table, design_text, fmt, percent

__all__ = ["fullband_table", "optimum_glues", "psd_designs", "check_glues"]

#: The short name of each problem in the glue names.
PROBLEM_KEYS = {FULLBAND_PAPER: "paper", FULLBAND_MIN_H2: "h2", FULLBAND_H2_HELD: "held"}

#: The optima the gap PSD figure shows, (problem, design) -> its label.
PSD_DESIGNS = {
    (FULLBAND_PAPER, "all parameters"): "paper's Jm optimum, all parameters",
    (FULLBAND_MIN_H2, "all parameters"): "(a) min Jm_H2, all parameters",
    (FULLBAND_H2_HELD, "all parameters"): "(b) min Jm, Jm_H2 held, all parameters",
    (FULLBAND_PAPER, "best bush pair"): "paper's Jm optimum, best bush pair",
}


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


def optimum_glues(found: Mapping[tuple[str, str], Mapping]) -> list[Glue]:
    """What chapter 10 glues of each optimum: the change of Jm and of Jm_H2 [%], Jm_H2 over the default's, its case
    and its link, named ``<problem>_<design>_...`` (``h2_all_jm``); the minimised index an optimum, the other a design.

    Parameters
    ----------
    found : mapping
        (problem, design) -> its record, from :func:`iwmlib.studies.records.fullband_optima`.
    """
    glues = []
    for (problem, design), rec in found.items():
        key = PROBLEM_KEYS[problem] + "_" + design.split()[0]
        h2_kind, jm_kind = ("optimum", "design") if problem == FULLBAND_MIN_H2 else ("design", "optimum")
        glues += [
            Glue(f"{key}_jm", rec["improvement"]["Jm"], "%", jm_kind),
            Glue(f"{key}_h2", rec["improvement"]["Jm_H2"], "%", h2_kind),
            Glue(f"{key}_h2_ratio", rec["Jm_H2"] / rec["default"]["Jm_H2"], kind=h2_kind),
            Glue(f"{key}_case", rec["case"], kind="design"),
            Glue(f"{key}_explorer", ExplorerLink(rec)),
        ]
    return glues


def psd_designs(found: Mapping[tuple[str, str], Mapping]) -> dict[str, Design]:
    """The designs of the gap PSD figure, label -> design: the default, then those of :data:`PSD_DESIGNS` found.

    Parameters
    ----------
    found : mapping
        (problem, design) -> its record, from :func:`iwmlib.studies.records.fullband_optima`.
    """
    designs = {"default": Design()}
    for key, label in PSD_DESIGNS.items():
        if key in found:
            designs[label] = design_from_record(found[key])
    return designs


def check_glues(records: Sequence[Mapping]) -> list[Glue]:
    """What chapter 10 glues of the study's checks of Jm_H2: how many, whether all passed, the largest relative
    difference to the Lyapunov route, and how many were also checked exactly (with the largest difference).

    Parameters
    ----------
    records : sequence of dict
        The records of the ``fullband`` study.
    """
    checks = [rec["Jm_H2_check"] for rec in records]
    exact = [c["exact_rel_diff"] for c in checks if c["exact_rel_diff"] is not None]
    return [
        Glue("check_count", len(checks), kind="design"),
        Glue("check_all_ok", "all" if all(c["ok"] for c in checks) else "not all"),
        Glue("check_max_lyapunov", max(c["rel_diff"] for c in checks), kind="error"),
        Glue("check_exact_count", len(exact), kind="design"),
        Glue("check_max_exact", max(exact or [0.0]), kind="error"),
    ]

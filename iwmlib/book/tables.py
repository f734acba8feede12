"""HTML tables for the notebooks: the paper's value beside this project's.

pandas is not a dependency; :class:`Table` renders a small HTML table (in a
horizontally scrolling wrapper, so a wide table never gets cut on a narrow
page) and a plain-text fallback. :func:`comparison_rows` builds the usual
"quantity | paper | this project | difference | source" table.

Difference: for an ordinary value, the relative difference
100 (project - paper) / paper in %; for a value that is itself a percentage
(an improvement), the difference in percentage points (pp).
"""

from __future__ import annotations

import html
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from ..parameters import PARAMETER_DESCRIPTIONS, TABLE1_PROVENANCE, VehicleParameters
from ..quantities import ELEMENT_UNITS, INDICES, RIDE_INDICES, SLOT_SYMBOLS, SLOTS, index_label
from ..studies.records import optimised_slots
from .links import explorer_link

__all__ = [
    "Table",
    "Row",
    "fmt",
    "difference",
    "comparison_table",
    "PROVENANCE_TAGS",
    "html_math",
    "sci",
    "percent",
    "parameter_rows",
    "UNSPRUNG_STATED",
    "absorber_text",
    "design_text",
    "results_table",
    "method_comparison_table",
]

#: Text and colour of each provenance tag.
PROVENANCE_TAGS: dict[str, tuple[str, str]] = {
    "paper": ("paper", "#2c6e49"),
    "stated": ("stated in the paper", "#2c6e49"),
    "reconstructed": ("reconstructed", "#b35c00"),
    "computed": ("computed here", "#1f4e79"),
    "not reported": ("not reported", "#666666"),
}


def fmt(value: Any, digits: int = 4, unit_scale: float = 1.0, trailing_zeros: bool = True) -> str:
    """Format a number to ``digits`` significant figures (strings pass through).

    ``trailing_zeros=False`` drops zeros after the decimal point (for the
    paper's values, which are shown as printed: 82.5, not 82.50).
    """
    if value is None:
        return "–"
    if isinstance(value, str):
        return value
    number = float(value) * unit_scale
    if math.isnan(number):
        return "–"
    if math.isinf(number):
        return "∞" if number > 0 else "−∞"
    if number == 0:
        return "0"
    magnitude = abs(number)
    if 1e-3 <= magnitude < 1e4 or (magnitude < 1e6 and digits > 4):
        decimals = max(0, digits - 1 - int(math.floor(math.log10(magnitude))))
        text = f"{number:.{decimals}f}"
        if not trailing_zeros and "." in text:
            text = text.rstrip("0").rstrip(".")
    else:
        mantissa, exp = f"{number:.{digits - 1}e}".split("e")
        text = f"{mantissa}×10<sup>{int(exp)}</sup>"
    return text.replace("-", "−")


_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def sci(value: float, digits: int = 3) -> str:
    """Plain-text number with a Unicode power of ten, e.g. ``5×10⁻⁷`` (for glued text)."""
    number = float(value)
    if number == 0 or not math.isfinite(number):
        return f"{number:g}"
    if 1e-3 <= abs(number) < 1e5:
        return f"{number:.{digits}g}"
    mantissa, exp = f"{number:.{digits - 1}e}".split("e")
    mantissa = mantissa.rstrip("0").rstrip(".")
    power = f"10{str(int(exp)).translate(_SUPERSCRIPT)}"
    return power if mantissa == "1" else f"{mantissa}×{power}"


def difference(paper: Any, project: Any, percent: bool = False) -> str:
    """Difference of ``project`` from ``paper`` as text ("–" if either is missing).

    Relative difference in % for ordinary values; percentage points (pp) if
    ``percent`` (both values are themselves percentages).
    """
    if not isinstance(paper, (int, float)) or not isinstance(project, (int, float)):
        return "–"
    if isinstance(paper, bool) or isinstance(project, bool):
        return "–"
    if not (math.isfinite(paper) and math.isfinite(project)):
        return "–"
    if percent:
        return f"{project - paper:+.2f} pp".replace("-", "−")
    if paper == 0:
        return "–"
    return f"{100.0 * (project - paper) / abs(paper):+.2f} %".replace("-", "−")


@dataclass
class Row:
    """One row of a comparison table.

    Parameters
    ----------
    quantity : str
        What the row shows (HTML allowed).
    paper, project : float or str or None
        The paper's value and this project's, in the unit of ``unit``.
    unit : str
        Unit shown after the quantity.
    percent : bool
        Both values are percentages: difference in percentage points.
    source : str
        Provenance tag of the project's value (a key of :data:`PROVENANCE_TAGS`).
    digits : int
        Significant figures of the project's value.
    paper_shown, project_shown : str, optional
        Text shown instead of the formatted number (the difference is still
        computed from the numbers).
    """

    quantity: str
    paper: Any = None
    project: Any = None
    unit: str = ""
    percent: bool = False
    source: str = "computed"
    digits: int = 4
    paper_shown: str | None = None
    project_shown: str | None = None


_GREEK = {"kappa": "κ", "omega": "ω", "Delta": "Δ", "mu": "µ", "pi": "π", "parallel": "‖", "times": "×", "le": "≤"}


def _math_to_html(tex: str) -> str:
    """A small subset of TeX (letters, sub/superscripts, a few symbols) as HTML."""
    out, i = [], 0
    while i < len(tex):
        ch = tex[i]
        if ch in "_^":
            tag = "sub" if ch == "_" else "sup"
            i += 1
            if i < len(tex) and tex[i] == "{":
                depth, j = 1, i + 1
                while j < len(tex) and depth:
                    depth += {"{": 1, "}": -1}.get(tex[j], 0)
                    j += 1
                inner, i = tex[i + 1 : j - 1], j
            else:
                inner, i = tex[i : i + 1], i + 1
            out.append(f"<{tag}>{_math_to_html(inner)}</{tag}>")
        elif ch == "\\":
            j = i + 1
            while j < len(tex) and tex[j].isalpha():
                j += 1
            name = tex[i + 1 : j]
            out.append(_GREEK.get(name, "" if name in ("", "left", "right", "mathrm", "text") else name))
            if j == i + 1 and j < len(tex):  # \, \; and the like
                j += 1
                out.append(" " if tex[i + 1] in ",;:" else "")
            i = j
        elif ch.isalpha():
            out.append(f"<i>{ch}</i>")
            i += 1
        elif ch in "{}":
            i += 1
        elif ch in "+=":
            out.append(f" {ch} ")
            i += 1
        elif ch == "-":
            out.append(" − ")
            i += 1
        else:
            out.append(html.escape(ch))
            i += 1
    return "".join(out)


def html_math(text: str) -> str:
    """Replace ``$...$`` spans of ``text`` by HTML (the book's HTML tables get no MathJax)."""
    import re

    return re.sub(r"\$([^$]+)\$", lambda m: _math_to_html(m.group(1)), str(text))


def _tag(source: str) -> str:
    text, colour = PROVENANCE_TAGS.get(source, (source, "#444444"))
    return f'<span style="color:{colour};font-weight:600;white-space:nowrap">{html.escape(text)}</span>'


@dataclass
class Table:
    """A small HTML table with a caption, rendered by Jupyter and the book.

    Parameters
    ----------
    header : sequence of str
        Column titles (HTML allowed).
    rows : list of sequences
        Cell contents, already formatted (HTML allowed).
    caption : str
        Caption above the table.
    note : str
        Footnote below the table.
    align : str
        One letter per column, ``l`` or ``r`` (default: first left, rest right).
    """

    header: Sequence[str]
    rows: list = field(default_factory=list)
    caption: str = ""
    note: str = ""
    align: str | None = None

    def _repr_html_(self) -> str:
        align = self.align or ("l" + "r" * (len(self.header) - 1))
        style = {"l": "text-align:left", "r": "text-align:right", "c": "text-align:center"}
        cell = "padding:3px 9px;border-bottom:1px solid #ddd;"
        parts = [
            '<div class="iwm-table" style="overflow-x:auto;max-width:100%;margin:0.6em 0 1.2em 0">',
            '<table style="border-collapse:collapse;font-size:0.88em;line-height:1.35;min-width:50%">',
        ]
        if self.caption:
            parts.append(
                '<caption style="caption-side:top;text-align:left;font-weight:600;padding:0 0 5px 0">'
                f"{html_math(self.caption)}</caption>"
            )
        parts.append("<thead><tr>")
        for h, a in zip(self.header, align):
            parts.append(
                f'<th style="{cell}border-bottom:2px solid #555;{style[a]};vertical-align:bottom">{html_math(h)}</th>'
            )
        parts.append("</tr></thead><tbody>")
        for row in self.rows:
            parts.append("<tr>")
            for value, a in zip(row, align):
                nowrap = "white-space:nowrap;" if a == "r" else ""
                parts.append(f'<td style="{cell}{nowrap}{style[a]}">{html_math(value)}</td>')
            parts.append("</tr>")
        parts.append("</tbody></table>")
        if self.note:
            parts.append(f'<div style="font-size:0.8em;color:#555;margin-top:4px">{html_math(self.note)}</div>')
        parts.append("</div>")
        return "".join(parts)

    def __repr__(self) -> str:  # plain-text fallback
        import re

        strip = lambda s: html.unescape(re.sub(r"<[^>]+>", "", str(s)))  # noqa: E731
        lines = [strip(self.caption)] if self.caption else []
        lines.append(" | ".join(strip(h) for h in self.header))
        for row in self.rows:
            lines.append(" | ".join(strip(v) for v in row))
        return "\n".join(lines)


def _fmt_percent(value: Any) -> str:
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
        return fmt(value)
    text = f"{value:.2f}"
    return ("0.00" if text in ("-0.00", "0.00") else text).replace("-", "−")


def comparison_table(rows: Iterable[Row], caption: str = "", note: str = "") -> Table:
    """Table with columns quantity, paper, this project, difference, source."""
    out = []
    for r in rows:
        unit = f" [{r.unit}]" if r.unit else ""
        paper = r.paper_shown or (fmt(r.paper, trailing_zeros=False) if r.paper is not None else "not reported")
        project = r.project_shown or (_fmt_percent(r.project) if r.percent else fmt(r.project, r.digits))
        out.append(
            [
                f"{r.quantity}{unit}",
                paper,
                project,
                difference(r.paper, r.project, r.percent),
                _tag(r.source),
            ]
        )
    return Table(["quantity", "paper", "this project", "difference", "source"], out, caption, note, "lrrrl")


def absorber_text(absorber: Mapping, slot: str | None = None) -> str:
    """``H: III-3, k = 3.14×10⁷ N/m, c = 2869 N s/m, b = 8.85 kg`` (HTML) of a record's absorber."""
    layout = absorber.get("layout", "I-1")
    parts = [
        f'<span style="white-space:nowrap"><i>{sym}</i> = {fmt(absorber[sym])} {unit}</span>'
        for sym, unit in ELEMENT_UNITS.items()
        if sym in absorber
    ]
    head = f'<span style="white-space:nowrap"><b>{SLOT_SYMBOLS[slot]}</b>: {layout}</span>' if slot else layout
    return head + (" " + ", ".join(parts) if parts else "")


def design_text(record: Mapping, slots: Sequence[str] | None = None, link: bool = True) -> str:
    """The optimised absorbers of a record, one per line (HTML), and a link to the live explorer with its design.

    The link (:func:`iwmlib.book.links.explorer_link`, every element value
    at full precision) is left out with ``link=False`` and for a design the
    explorer cannot show (a biquadratic admittance, a non-ideal inerter).
    """
    slots = list(slots) if slots is not None else optimised_slots(record)
    text = "<br>".join(absorber_text(record[s], s) for s in slots) or "default dampers"
    anchor = explorer_link(record) if link and all(isinstance(record.get(s), Mapping) for s in SLOTS) else ""
    return f"{text}<br>{anchor}" if anchor else text


def percent(value: Any) -> str:
    """``−82.48 %`` (or "–")."""
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "–"
    return f"{value:+.2f} %".replace("-", "−")


def results_table(
    records: Sequence[Mapping],
    caption: str = "",
    note: str = "",
    *,
    labels: Sequence[str] | None = None,
    slots: Sequence[str] | None = None,
    show_stage: bool = False,
    show_case: bool = True,
) -> Table:
    """Table of optimisation records: design, indices, change of the objective, active constraints.

    The ride indices J1_Wk and J2 get columns of their own where the records
    have them.

    Parameters
    ----------
    records : sequence of dict
        Records of :func:`iwmlib.studies.run_study`.
    labels : sequence of str, optional
        First-column text per record (default: its ``case``).
    slots : sequence of str, optional
        Locations to show (default: those each record optimised).
    show_stage : bool
        Add the optimisation stage (screen/refine/full).
    show_case : bool
        Show the first column (the case); without ``labels`` it repeats the
        layouts of the design column, so long listings leave it out.
    """
    ride = [name for name in RIDE_INDICES if any(rec.get(name) is not None for rec in records)]
    header = ["case", "optimised absorbers", "$J_1$ [m/s²]", "$J_3$ [N]", "$J_m$ [µm]"]
    header += [INDICES[name].header for name in ride] + ["change of objective", "active constraints"]
    align = "ll" + "r" * (4 + len(ride)) + "l"
    if show_stage:
        header.insert(1, "stage")
        align = "ll" + align[1:]
    if not show_case and not labels:
        header, align = header[1:], align[1:]
    rows = []
    for i, rec in enumerate(records):
        objective = rec.get("objective")
        change = rec.get("improvement", {}).get(objective) if objective else None
        label = labels[i] if labels else rec.get("case", "")
        relax = rec.get("relaxation", 0.0)
        if relax not in (0.0, None) or (relax is None and "relaxation" in rec):
            label += " (Jm limit removed)" if relax is None else f" (Jm limit +{100 * relax:.0f} %)"
        row = [
            label,
            design_text(rec, slots),
            fmt(rec["J1"]),
            fmt(rec["J3"]),
            fmt(INDICES["Jm"].display(rec["Jm"])),
            *(fmt(INDICES[name].display(rec[name])) if rec.get(name) is not None else "–" for name in ride),
            f"{index_label(objective)}: {percent(change)}" if objective else "–",
            ", ".join(index_label(a) for a in rec.get("active_constraints") or []) or "none",
        ]
        if show_stage:
            row.insert(1, rec.get("stage", ""))
        if not show_case and not labels:
            row = row[1:]
            if relax is not None and relax != 0.0 and "relaxation" in rec:
                row[0] = f"Jm limit +{100 * relax:.0f} %<br>" + row[0]
            elif relax is None and "relaxation" in rec:
                row[0] = "Jm limit removed<br>" + row[0]
        rows.append(row)
    return Table(header, rows, caption, note, align)


def method_comparison_table(reports: Mapping[str, Mapping], caption: str = "", note: str = "") -> Table:
    """The headline optimum and the wall time of every study, by optimiser.

    Parameters
    ----------
    reports : mapping of method name to report
        JSON reports of ``benchmarks/bench_studies.py`` (one per method,
        e.g. ``{"fast": ..., "paper": ...}``), each with ``studies``:
        study name -> ``wall_s`` [s] and ``summary`` rows (label, case,
        index, value [SI], change_percent [%]).

    Returns
    -------
    Table
        One row per (study, summary label): each method's change of the
        optimised index [%] (with its layouts where the methods found
        different ones) and the study's wall time [s] (shown on the study's
        first row); a dash where a method has no such row.
    """
    methods = list(reports)
    studies: dict[str, None] = {}
    for report in reports.values():
        studies.update(dict.fromkeys(report.get("studies", {})))
    header = ["study", "result", "index"]
    header += [f"{m}: change [%]" for m in methods] + [f"{m}: wall time [s]" for m in methods]
    rows = []
    for study in studies:
        by_method = {m: reports[m].get("studies", {}).get(study) for m in methods}
        labels: dict[tuple[str, str], None] = {}
        for entry in by_method.values():
            for row in (entry or {}).get("summary", []):
                labels.setdefault((row["label"], row["index"]), None)
        if not labels:
            labels[("(no summary rows)", "")] = None
        for i, (label, index) in enumerate(labels):
            found = {}
            for m in methods:
                match = [
                    r for r in (by_method[m] or {}).get("summary", []) if (r["label"], r["index"]) == (label, index)
                ]
                found[m] = match[0] if match else None
            cases = {row.get("case") for row in found.values() if row}
            cells = []
            for m in methods:  # the layouts too, where the methods found different ones
                row = found[m]
                text = _fmt_percent(row["change_percent"]) if row else "–"
                cells.append(f"{text} ({row['case']})" if row and len(cases) > 1 and row.get("case") else text)
            times = [
                f"{by_method[m]['wall_s']:,.0f}" if (i == 0 and by_method[m]) else ("–" if i == 0 else "")
                for m in methods
            ]
            tex = f"${INDICES[index].tex}$" if index in INDICES else index
            rows.append([study if i == 0 else "", label, tex, *cells, *times])
    return Table(header, rows, caption, note, "lll" + "r" * (2 * len(methods)))


#: The paper's stated total unsprung mass (Sec. 2.2; an input, not a result) [kg].
UNSPRUNG_STATED = 130.0


def parameter_rows(vehicle: VehicleParameters, overridden: Iterable[str] = ()) -> list[Row]:
    """Rows of Table 1: each parameter (stiffnesses in kN/m) with the paper's value where it is stated.

    Parameters
    ----------
    vehicle : VehicleParameters
        The parameters of this run [kg, N/m].
    overridden : iterable of str
        Names overridden in this run (tagged "computed").
    """
    defaults = VehicleParameters()
    overridden = set(overridden)
    rows = []
    for name, value in vehicle.as_dict().items():
        description, unit = PARAMETER_DESCRIPTIONS[name]
        provenance = TABLE1_PROVENANCE[name]
        paper_value = getattr(defaults, name) if provenance == "stated" else None
        scale, shown_unit = (1e-3, "kN/m") if unit == "N/m" else (1.0, unit)
        rows.append(
            Row(
                f"${name[0]}_{{{name[1:]}}}$ {description}",
                None if paper_value is None else paper_value * scale,
                value * scale,
                shown_unit,
                source=provenance if name not in overridden else "computed",
                project_shown=f"{value * scale:g}",
                paper_shown="lost" if paper_value is None else f"{paper_value * scale:g}",
            )
        )
    rows.append(
        Row(
            "total unsprung mass $m_1+m_{31}+m_{32}+m_{33}$",
            UNSPRUNG_STATED,
            vehicle.unsprung_mass,
            "kg",
            source="computed",
            paper_shown=f"{UNSPRUNG_STATED:g}",
            project_shown=f"{vehicle.unsprung_mass:g}",
        )
    )
    return rows

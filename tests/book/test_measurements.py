"""The recorded optimiser measurements and their table on the reproducibility page."""

from __future__ import annotations

import json

from iwmlib.book import measurements, tables


def _report(method: str, wall: float, change: float, profile: str = "full") -> dict:
    return {
        "profile": profile,
        "method": method,
        "cpus": 2,
        "measured": "2026-12-18T03:00:00Z",
        "commit": "0123456789abcdef",
        "load_average_at_start": [1.5, 1.0, 0.5],
        "total_wall_s": wall,
        "studies": {
            "bushes": {
                "wall_s": wall,
                "summary": [
                    {
                        "label": "both damper bushes",
                        "case": "G:I-1 Y:I-1",
                        "index": "Jm",
                        "value": 4e-7,
                        "change_percent": change,
                    },
                ],
            }
        },
    }


def test_reports_are_read_by_method_and_profile(tmp_path):
    (tmp_path / "benchmarks" / "results").mkdir(parents=True)
    for method, profile in (("fast", "full"), ("paper", "quick")):
        path = tmp_path / measurements.METHOD_REPORTS[method]
        path.write_text(json.dumps(_report(method, 10.0, -82.5, profile)), encoding="utf-8")
    reports = measurements.method_reports(tmp_path)
    assert list(reports) == ["fast"]  # a quick-profile report does not compare like with like
    assert "0123456789" in measurements.report_note(reports)
    assert measurements.method_reports(tmp_path / "nowhere") == {}


def test_method_table_puts_both_methods_side_by_side():
    fast, paper = _report("fast", 12.0, -82.479), _report("paper", 345.0, -82.4)
    paper["studies"]["strut"] = {"wall_s": 55.0, "summary": []}
    table = tables.method_comparison_table({"fast": fast, "paper": paper})
    assert table.header[-4:] == ["fast: change [%]", "paper: change [%]", "fast: wall time [s]", "paper: wall time [s]"]
    first = table.rows[0]
    assert first[0] == "bushes" and first[3:] == ["−82.48", "−82.40", "12", "345"]
    assert "both damper bushes" in repr(table)
    # a study that one method has and the other lacks is shown with a dash, not dropped
    strut = [row for row in table.rows if row[0] == "strut"]
    assert strut and strut[0][-2:] == ["–", "55"]


def test_method_table_names_the_layouts_where_the_methods_differ():
    fast, paper = _report("fast", 12.0, -99.1), _report("paper", 345.0, -98.1)
    paper["studies"]["bushes"]["summary"][0]["case"] = "G=III-6, Y=III-7"
    row = tables.method_comparison_table({"fast": fast, "paper": paper}).rows[0]
    assert row[3:5] == ["−99.10 (G:I-1 Y:I-1)", "−98.10 (G=III-6, Y=III-7)"]


def test_method_table_without_reports_is_empty():
    assert tables.method_comparison_table({}).rows == []

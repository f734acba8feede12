"""The numbers guard: recording glued numbers, collecting them, comparing with the expected file."""

from __future__ import annotations

import json
import subprocess
import sys

import nbformat
import pytest

from iwmlib.book import numbers
from iwmlib.book.numbers import FIXED_RTOL, OPTIMUM_RTOL, collect, compare, number_metadata, read_numbers, write_numbers


def _doc(*rows, profile="full"):
    return {"schema": numbers.SCHEMA, "profile": profile, "numbers": [dict(r) for r in rows]}


def _row(name, value, kind="fixed", unit="", page="chapters/p", **extra):
    return {"name": name, "page": page, "value": value, "unit": unit, "kind": kind, **extra}


def test_metadata_of_numbers_and_text():
    assert number_metadata(3) == {"value": 3, "unit": "", "kind": "fixed"}
    assert number_metadata(1.5, "N", "optimum", "max")["sense"] == "max"
    assert number_metadata("III-2") is None  # text only with a kind
    assert number_metadata("III-2", kind="design") == {"value": "III-2", "unit": "", "kind": "design"}
    assert number_metadata("5 × 10⁻⁷", "m³/cycle", number=5e-7)["value"] == 5e-7
    assert number_metadata(True) is None
    assert number_metadata(float("nan"))["value"] == "nan"
    with pytest.raises(ValueError, match="unknown kind"):
        number_metadata(1.0, kind="approximate")


def test_fixed_numbers_to_1e9():
    e = _doc(_row("x", 2.0), _row("label", "III-2", "design"))
    assert compare(e, _doc(_row("x", 2.0 * (1 + 0.5 * FIXED_RTOL)), _row("label", "III-2", "design"))).ok
    bad = compare(e, _doc(_row("x", 2.0 * (1 + 3 * FIXED_RTOL)), _row("label", "III-2", "design")))
    assert len(bad.failures) == 1 and bad.failures[0].startswith("changed: chapters/p::x")


def test_optimum_better_reported_worse_fails():
    e = _doc(_row("J", 1.0, "optimum", "N", sense="min"), _row("k", 3e4, "design", "N/m"))
    better = compare(e, _doc(_row("J", 0.9, "optimum", "N", sense="min"), _row("k", 2e4, "design", "N/m")))
    assert better.ok and len(better.improved) == 1 and len(better.changed) == 1
    slightly = compare(e, _doc(_row("J", 1.0 + 0.5 * OPTIMUM_RTOL, "optimum", "N", sense="min"), e["numbers"][1]))
    assert slightly.ok
    worse = compare(e, _doc(_row("J", 1.0 + 2 * OPTIMUM_RTOL, "optimum", "N", sense="min"), e["numbers"][1]))
    assert not worse.ok and worse.failures[0].startswith("worse")
    # a design number that moves while its optimum does not is a failure
    still = compare(e, _doc(e["numbers"][0], _row("k", 2e4, "design", "N/m")))
    assert not still.ok and "its optima did not" in still.failures[0]


def test_percent_changes_compare_as_ratios():
    e = _doc(_row("gain", -0.5, "optimum", "%", sense="min"))
    # J / J0 = 0.995; 1e-7 relative worse in J is -0.5 + 0.995e-5 pp: within 1e-6
    assert compare(e, _doc(_row("gain", -0.5 + 0.995e-5, "optimum", "%", sense="min"))).ok
    assert not compare(e, _doc(_row("gain", -0.5 + 0.995e-3, "optimum", "%", sense="min"))).ok
    maxed = _doc(_row("gain", 10.0, "optimum", "%", sense="max"))
    assert compare(maxed, _doc(_row("gain", 11.0, "optimum", "%", sense="max"))).improved


def test_names_that_appear_or_disappear_fail():
    e = _doc(_row("x", 1.0), _row("y", 2.0))
    result = compare(e, _doc(_row("x", 1.0), _row("z", 2.0)))
    assert sorted(line.split(":")[0] for line in result.failures) == ["appeared", "disappeared"]


def test_profile_mismatch_fails():
    assert not compare(_doc(_row("x", 1.0)), _doc(_row("x", 1.0), profile="quick")).ok


def test_collect_from_notebook_outputs(tmp_path):
    nb = nbformat.v4.new_notebook()
    cell = nbformat.v4.new_code_cell("glue(...)")
    cell.outputs = [
        nbformat.v4.new_output(
            "display_data",
            data={"application/papermill.record/text/plain": "1.5"},
            metadata={"scrapbook": {"name": "a", "mime_prefix": ""}, numbers.METADATA_KEY: number_metadata(1.5, "N")},
        ),
        nbformat.v4.new_output(
            "display_data",
            data={"application/papermill.record/text/plain": "'x'"},
            metadata={"scrapbook": {"name": "sentence", "mime_prefix": ""}},
        ),
    ]
    nb.cells.append(cell)
    nb.metadata["papermill"] = {"parameters": {"profile": "quick"}}
    path = tmp_path / "ch.ipynb"
    nbformat.write(nb, path)
    doc = collect([("chapters/ch", path)])
    assert doc["profile"] == "quick"
    assert doc["numbers"] == [{"name": "a", "page": "chapters/ch", "value": 1.5, "unit": "N", "kind": "fixed"}]
    out = write_numbers(doc, tmp_path / "_build" / "numbers.json")
    assert read_numbers(out) == doc


def test_read_refuses_other_files(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"schema": "other"}))
    with pytest.raises(ValueError, match="not a numbers file"):
        read_numbers(bad)
    bad.write_text("{")
    with pytest.raises(ValueError, match="not JSON"):
        read_numbers(bad)


def test_glue_records_numbers_in_the_output_metadata():
    """glue() in a kernel-less IPython: the display carries the record beside myst-nb's scrapbook entry."""
    code = (
        "from IPython.core.interactiveshell import InteractiveShell\n"
        "shell = InteractiveShell.instance()\n"
        "captured = []\n"
        "shell.display_pub.publish = lambda data, metadata=None, **kw: captured.append((data, metadata))\n"
        "from iwmlib.book.run import glue, _GLUE_PREFIX\n"
        "import myst_nb.ext.glue as g\n"
        "assert _GLUE_PREFIX == g.GLUE_PREFIX\n"
        "import numpy as np\n"
        "glue('gain', np.float64(-82.5), unit='%', kind='optimum')\n"
        "glue('words', 'a sentence')\n"
        "import json; print(json.dumps([m for _, m in captured]))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    first, second = json.loads(out.strip().splitlines()[-1])
    assert first["scrapbook"] == {"name": "gain", "mime_prefix": "application/papermill.record/"}
    assert first[numbers.METADATA_KEY] == {"value": -82.5, "unit": "%", "kind": "optimum", "sense": "min"}
    assert numbers.METADATA_KEY not in second


def test_cli_check_and_update(tmp_path):
    from iwmlib.cli import main

    expected, built = tmp_path / "expected.json", tmp_path / "numbers.json"
    write_numbers(_doc(_row("x", 1.0), _row("J", 1.0, "optimum", sense="min")), built)
    args = ["--expected", str(expected), "--built", str(built)]
    assert main(["numbers", "update", *args]) == 0
    assert main(["numbers", "check", *args]) == 0
    write_numbers(_doc(_row("x", 1.1), _row("J", 1.0, "optimum", sense="min")), built)
    assert main(["numbers", "check", *args]) == 1
    assert main(["numbers", "check", "--expected", str(tmp_path / "missing.json"), "--built", str(built)]) == 2


def test_error_measures_may_shrink_not_grow():
    e = _doc(_row("gap", 2e-15, "error"))
    assert compare(e, _doc(_row("gap", 0.0, "error"))).ok
    assert compare(e, _doc(_row("gap", 1e-14, "error"))).ok
    assert not compare(e, _doc(_row("gap", 1e-12, "error"))).ok


def test_design_numbers_follow_the_optima_of_the_pages_they_rest_on():
    e = _doc(_row("J", 1.0, "optimum", page="chapters/a", sense="min"), _row("k", 3.0, "design", page="chapters/b"))
    e["follows"] = {"chapters/b": ["chapters/a"]}
    moved = _doc(_row("J", 0.5, "optimum", page="chapters/a", sense="min"), _row("k", 4.0, "design", page="chapters/b"))
    moved["follows"] = e["follows"]
    assert compare(e, moved).ok
    moved["follows"] = {}
    assert not compare(e, moved).ok

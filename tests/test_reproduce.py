"""`iwm reproduce`: chapters, parameters, the unknown-parameter check, clean notebooks."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from iwmlib.book import chapters
from iwmlib.book import parameters as nb_parameters
from iwmlib.book import run as book_run
from iwmlib.cli import main

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_chapters_match_notebooks_and_toc():
    stems = sorted(p.stem for p in NOTEBOOKS.glob("*.ipynb"))
    assert stems == [ch.stem for ch in chapters.CHAPTERS]
    toc = (ROOT / "_toc.yml").read_text()
    for ch in chapters.CHAPTERS:
        assert f"book/chapters/{ch.stem}" in toc
    for page in ("book/intro", "book/reproducibility", "book/references"):
        assert page in toc and (ROOT / f"{page}.md").is_file()


@pytest.mark.parametrize("chapter", chapters.CHAPTERS, ids=lambda ch: ch.short)
def test_source_notebooks_are_clean_and_parameterised(chapter):
    nb = json.loads((NOTEBOOKS / chapter.filename).read_text())
    assert nb["metadata"]["kernelspec"]["name"] == "python3"
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    assert all(not c.get("outputs") and c.get("execution_count") is None for c in code), (
        "commit notebooks without outputs"
    )
    tagged = [c for c in code if "parameters" in c.get("metadata", {}).get("tags", [])]
    assert len(tagged) == 1
    declared = nb_parameters.declared_parameters(NOTEBOOKS / chapter.filename)
    for name, default in nb_parameters.COMMON_PARAMETERS.items():
        assert declared[name] == default, name
    # the cell after the parameters refuses unknown ones (papermill injects between the two)
    after = code[code.index(tagged[0]) + 1]
    assert "run = setup(globals()" in "".join(after["source"])
    text = json.dumps(nb)
    for section in ("## Overview", "## Prerequisites", "## Summary", "## What next"):
        assert section in text, section


def test_notebooks_share_few_lines():
    """Code lines (not blank, not comments; parameters cells and exercise solutions aside) in five notebooks or more:
    at most 6."""
    counts: dict[str, int] = {}
    for ch in chapters.CHAPTERS:
        nb = json.loads((NOTEBOOKS / ch.filename).read_text())
        lines = set()
        for cell in nb["cells"]:
            tags = cell.get("metadata", {}).get("tags", [])
            if cell["cell_type"] == "code" and "parameters" not in tags and "solution" not in tags:
                source = "".join(cell["source"])
                lines |= {
                    line.strip() for line in source.splitlines() if line.strip() and not line.strip().startswith("#")
                }
        for line in lines:
            counts[line] = counts.get(line, 0) + 1
    shared = sorted(line for line, n in counts.items() if n >= 5)
    assert len(shared) <= 6, shared


def test_resolve_chapters_by_name_number_and_stem():
    assert [c.short for c in chapters.resolve_chapters("strut")] == ["strut"]
    assert [c.short for c in chapters.resolve_chapters(["04,01", "9"])] == ["model", "strut", "explorer"]
    assert [c.short for c in chapters.resolve_chapters("07_sensitivity")] == ["sensitivity"]
    with pytest.raises(ValueError, match="unknown chapter 'nope'"):
        chapters.resolve_chapters("nope")


@pytest.mark.parametrize(
    "item, expected",
    [
        ("speed_kmh=90", ("speed_kmh", 90)),
        ("layouts=[III-2, III-4]", ("layouts", ["III-2", "III-4"])),
        ("params={m2: 380}", ("params", {"m2": 380})),
        ("method=paper", ("method", "paper")),
        ("kappa=1e-6", ("kappa", 1e-6)),
    ],
)
def test_parse_parameter_reads_yaml(item, expected):
    assert nb_parameters.parse_parameter(item) == expected


def test_validate_parameters_converts_and_refuses():
    declared = nb_parameters.declared_parameters(NOTEBOOKS / "04_strut_optimisation.ipynb")
    assert nb_parameters.validate_parameters({"speed_kmh": 90}, declared, "x") == {"speed_kmh": 90.0}
    with pytest.raises(ValueError, match="unknown parameter 'spede_kmh'.*speed_kmh"):
        nb_parameters.validate_parameters({"spede_kmh": 90}, declared, "x")
    with pytest.raises(ValueError, match="expects a float"):
        nb_parameters.validate_parameters({"speed_kmh": "fast"}, declared, "x")


@pytest.mark.parametrize(
    "argv, message",
    [
        (
            ["--only", "strut", "-p", "spede_kmh=90"],
            "unknown parameter 'spede_kmh' for 04_strut_optimisation; parameters: profile, speed_kmh",
        ),
        (["--only", "nope"], "unknown chapter 'nope'"),
        (["-p", "speed_kmh"], "KEY=VALUE"),
        (["--only", "model", "-p", "speed_kmh=fast"], "expects a float"),
        (["-p", "profile=quick"], "set profile with --profile"),
    ],
)
def test_cli_bad_input_is_one_line_exit_2(capsys, argv, message, tmp_path):
    code, out, err = run(capsys, "reproduce", "--no-build", "--book-dir", str(tmp_path), *argv)
    assert code == 2, err
    assert err.count("\n") == 1 and err.startswith("iwm: error:") and message in err
    assert not (tmp_path / "book" / "chapters").exists() or not any((tmp_path / "book" / "chapters").iterdir())


def test_check_parameters_reads_the_injected_cell():
    class Shell:
        user_ns = {"In": ["", "import x", 'profile = "quick"\nspeed_kmh = 60.0', "# Parameters\nspeed_kmh = 90\n"]}

    assert nb_parameters.check_parameters(Shell()) == ["speed_kmh"]
    Shell.user_ns["In"][-1] = "# Parameters\nspede_kmh = 90\n"
    with pytest.raises(
        ValueError, match="unknown parameter 'spede_kmh'; this notebook's parameters: profile, speed_kmh"
    ):
        nb_parameters.check_parameters(Shell())
    Shell.user_ns["In"] = ["", "a = 1"]  # run by hand: nothing injected, nothing to check
    assert nb_parameters.check_parameters(Shell()) == []


def test_run_validates_values(tmp_path):
    r = book_run.Run(profile="full", speed_kmh=90, params={"m2": 380.0}, results_dir=tmp_path)
    assert r.road.speed_kmh == pytest.approx(90) and r.vehicle.m2 == 380.0 and not r.is_default
    assert book_run.Run(results_dir=tmp_path).is_default
    with pytest.raises(ValueError, match="profile must be one of"):
        book_run.Run(profile="medium")
    with pytest.raises(ValueError, match="unknown vehicle parameter 'mass'"):
        book_run.Run(params={"mass": 3.0})
    assert book_run.Run(results_dir="results").results_dir == ROOT / "results"


@pytest.mark.skipif(
    shutil.which("papermill") is None and not Path(sys.executable).with_name("papermill").exists(),
    reason="papermill command not installed",
)
def test_plain_papermill_refuses_unknown_parameter(tmp_path):
    exe = Path(sys.executable).with_name("papermill")
    cmd = [
        str(exe) if exe.exists() else "papermill",
        str(NOTEBOOKS / "01_model_and_benchmark.ipynb"),
        str(tmp_path / "out.ipynb"),
        "-k",
        "python3",
        "-p",
        "spede_kmh",
        "90",
        "--cwd",
        str(ROOT),
    ]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert proc.returncode != 0
    assert "unknown parameter 'spede_kmh'" in proc.stdout + proc.stderr

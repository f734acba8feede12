import json
import subprocess
import sys

import pytest

from iwmlib.cli import main


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_json_defaults_reproduce_eq7(capsys):
    code, out, _ = run(capsys, "indices", "--json")
    assert code == 0
    data = json.loads(out)
    assert set(data) == {"J1", "J3", "Jm", "J1_Wk", "J2"}
    assert f"{data['J1']:.4g}" == "1.473" and f"{data['J3']:.4g}" == "928.5" and f"{data['Jm'] * 1e6:.4g}" == "2.265"


def test_table_output_and_options(capsys):
    code, out, _ = run(
        capsys, "indices", "--strut", "III-2:k=2e4,c=3000,b=150", "--speed-kmh", "90", "--param", "m2=400"
    )
    assert code == 0 and "III-2" in out and "V = 90 km/h" in out and "J1" in out and "um" in out


def test_quarter_car_json_has_null_jm(capsys):
    code, out, _ = run(capsys, "indices", "--model", "quarter-car", "--json")
    assert code == 0 and json.loads(out)["Jm"] is None


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--strut", "III-9:c=1"], "unknown layout 'III-9'"),
        (["--param", "mass=3"], "unknown vehicle parameter 'mass'"),
        (["--param", "m1"], "NAME=VALUE"),
        (["--strut", "III-2:k=2e4,c=3000"], "needs a value for 'b'"),
        (["--rotor-bush", "I-1:c=-1"], "must be positive"),
        (["--param", "k1=nan"], "must be finite"),
        (["--kappa", "0"], "kappa must be positive"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(capsys, argv, message):
    code, out, err = run(capsys, "indices", *argv)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and message in err and err.startswith("iwm: error:")


def test_unstable_design_prints_null_and_exits_1(capsys, monkeypatch):
    import iwmlib.indices
    from iwmlib.indices import Indices

    monkeypatch.setattr(
        iwmlib.indices, "evaluate", lambda *a, **k: Indices(float("inf"), float("inf"), float("inf"), float("inf"))
    )
    code, out, _ = run(capsys, "indices", "--json")
    assert code == 1 and json.loads(out) == {"J1": None, "J3": None, "Jm": None, "J1_Wk": None, "J2": None}


def test_console_script_is_declared_and_runs():
    import tomllib
    from pathlib import Path

    project = tomllib.loads((Path(__file__).parents[1] / "pyproject.toml").read_text())
    assert project["project"]["scripts"]["iwm"] == "iwmlib.cli:main"
    proc = subprocess.run([sys.executable, "-m", "iwmlib.cli", "indices", "--json"], capture_output=True, text=True)
    assert proc.returncode == 0 and "J1" in proc.stdout


def test_one_design_loads_no_optimiser_and_no_compiled_loops():
    """``iwm indices`` imports by sub-command: no Numba, no scipy.optimize or scipy.stats, no studies."""
    code = (
        "import sys, iwmlib.cli\n"
        "assert iwmlib.cli.main(['indices', '--json']) == 0\n"
        "heavy = [m for m in ('numba', 'scipy.optimize', 'scipy.stats', 'iwmlib.optimise', 'iwmlib.studies',"
        " 'iwmlib.indices.kernels', 'matplotlib', 'IPython') if m in sys.modules]\n"
        "print('HEAVY', heavy)\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert "HEAVY []" in proc.stdout, proc.stdout


def test_exact_route_is_the_default_and_agrees_with_the_batch_route(capsys):
    code, out, _ = run(capsys, "indices", "--json", "--strut", "III-4:k=3e4,c=4e3,b=200")
    exact = json.loads(out)
    code2, out2, _ = run(capsys, "indices", "--json", "--strut", "III-4:k=3e4,c=4e3,b=200", "--method", "polynomial")
    batch = json.loads(out2)
    assert code == code2 == 0
    assert all(abs(exact[k] / batch[k] - 1) < 1e-13 for k in exact)


def test_numbers_empty_file_means_the_default(tmp_path):  # --expected "" crashed (a None project root)
    import argparse

    from iwmlib.book.chapters import project_root
    from iwmlib.cli import _numbers_paths

    expected, built = _numbers_paths(argparse.Namespace(expected="", built=str(tmp_path / "numbers.json")))
    assert expected == project_root() / "book" / "numbers.expected.json"
    assert built == tmp_path / "numbers.json"

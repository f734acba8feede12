"""The provenance table: commit, versions and the parameters that differ from the defaults."""

from __future__ import annotations

import datetime as dt

from iwmlib.book import provenance as pv
from iwmlib.book.parameters import COMMON_PARAMETERS, notebook_parameters


def test_only_parameters_that_differ_from_the_defaults_are_listed():
    defaults = {"speed_kmh": 60.0, "seed": 0, "layouts": ["I-1", "III-2"], "flag": False}
    given = {"speed_kmh": 60, "seed": 2, "layouts": ("I-1", "III-2"), "flag": 0}
    assert pv.changed_parameters(given, defaults) == {"seed": 2, "flag": 0}


def test_outside_a_git_checkout_the_commit_is_unknown(tmp_path):
    assert pv.git_state(tmp_path) == {"commit": None, "dirty": None}
    info = pv.provenance(
        {"profile": "full"},
        {"profile": "quick", "method": "fast", "seed": 0},
        root=tmp_path,
        now=dt.datetime(2024, 5, 1, 12, 0, tzinfo=dt.UTC),
    )
    assert info["built"] == "2024-05-01T12:00:00+00:00" and info["changed"] == {"profile": "full"}
    html = pv.provenance_table(info)._repr_html_()
    assert "unknown (not a git checkout)" in html and "<code>&#x27;full&#x27;</code>" in html


def test_the_table_names_the_commit_python_and_every_key_package(tmp_path):
    info = pv.provenance({}, {"profile": "quick", "method": "fast", "seed": 0})
    html = pv.provenance_table(info)._repr_html_()
    assert info["commit"] and info["commit"] in html
    for name in pv.KEY_PACKAGES:
        assert f">{name}<" in html
    assert "parameters changed from the notebook&#x27;s defaults" in html or "defaults" in html


class _Shell:
    def __init__(self, history):
        self.user_ns = {"In": ["", *history]}


def test_defaults_and_injected_values_are_read_from_the_kernel_history():
    declared = "\n".join(f"{k} = {v!r}" for k, v in COMMON_PARAMETERS.items()) + "\nextra = 1"
    injected = '# Parameters\nprofile = "full"\nextra = 2\n'
    defaults, values = notebook_parameters(_Shell([declared, injected, "run.provenance()"]))
    assert defaults["extra"] == 1 and defaults["profile"] == "quick"
    assert values == {"profile": "full", "extra": 2}
    assert notebook_parameters(_Shell(["x = 1"])) == ({}, {})

"""Every public function and class of the API reference documents each of its parameters (after python-control's
``control/tests/docstrings_test.py``), and the reference covers the public API.

The public API is each documented module's ``__all__`` (the modules the
book's "Library" pages list). A parameter counts as documented when the
docstring's ``Parameters`` section (or, for a class, ``Parameters`` or
``Attributes``) names it, alone or in a group (``num, den : array_like``).
"""

from __future__ import annotations

import importlib
import inspect
import re
from pathlib import Path

import pytest
from numpydoc.docscrape import ClassDoc, FunctionDoc

ROOT = Path(__file__).resolve().parent.parent
API_PAGES = sorted((ROOT / "book" / "api").glob("*.md"))
AUTOMODULE = re.compile(r"^\.\. automodule:: (\S+)\n((?:   :\S+:.*\n)*)", re.MULTILINE)


def documented_modules() -> list[str]:
    """Modules the API pages document with their members."""
    found = []
    for page in API_PAGES:
        for name, options in AUTOMODULE.findall(page.read_text(encoding="utf-8")):
            if ":members:" in options:
                found.append(name)
    return found


def public_callables() -> list[tuple[str, object]]:
    out = []
    for name in documented_modules():
        module = importlib.import_module(name)
        for attr in getattr(module, "__all__", ()):
            obj = getattr(module, attr)
            if (inspect.isfunction(obj) or inspect.isclass(obj)) and obj.__module__ == name:
                out.append((f"{name}.{attr}", obj))
    return out


def _documented(section) -> set[str]:
    names = set()
    for param in section:
        for part in param.name.split(","):
            names.add(part.strip().lstrip("*"))
    return names


def _parameters(obj) -> list[str]:
    try:
        signature = inspect.signature(obj)
    except (TypeError, ValueError):
        return []
    return [
        p.name for p in signature.parameters.values() if p.name not in ("self", "cls") and not p.name.startswith("_")
    ]


def test_the_reference_covers_the_public_api():
    modules = documented_modules()
    assert len(modules) >= 25, modules
    assert len(public_callables()) >= 60
    for name in (
        "iwmlib.model",
        "iwmlib.networks.elements",
        "iwmlib.networks.absorbers",
        "iwmlib.networks.specs",
        "iwmlib.indices.evaluate",
        "iwmlib.optimise.problem",
        "iwmlib.optimise.verify",
        "iwmlib.studies.catalogue",
        "iwmlib.simulate",
        "iwmlib.spectra",
        "iwmlib.synthesis",
    ):
        assert name in modules, name


@pytest.mark.parametrize("name, obj", public_callables(), ids=lambda x: x if isinstance(x, str) else "")
def test_every_parameter_is_documented(name, obj):
    doc = inspect.getdoc(obj)
    assert doc, f"{name} has no docstring"
    params = _parameters(obj)
    if not params:
        return
    if inspect.isclass(obj):
        parsed = ClassDoc(obj, config={"show_class_members": False})
        documented = _documented(parsed["Parameters"]) | _documented(parsed["Attributes"])
    else:
        parsed = FunctionDoc(obj, config={})
        documented = _documented(parsed["Parameters"]) | _documented(parsed["Other Parameters"])
    missing = [p for p in params if p not in documented]
    if len(params) == 1 and not documented and len(doc.splitlines()) <= 3:
        # a one-parameter function described in its summary line (``f(x): ... of x``) may name it there
        assert re.search(rf"``{params[0]}``|\b{params[0]}\b", doc), f"{name}: parameter {params[0]} not mentioned"
        return
    assert not missing, f"{name}: undocumented parameters {missing}"


def test_doctest_examples_are_plenty():
    """At least 40 example lines (``>>>``) across the documented modules; ``make test`` runs them."""
    lines = 0
    for name in documented_modules():
        source = inspect.getsource(importlib.import_module(name))
        lines += len(re.findall(r"^\s*>>> ", source, re.MULTILINE))
    assert lines >= 40, lines

"""Notebook parameters: what a chapter declares, and checks of what a run passes.

Papermill only warns on a parameter that a notebook does not declare; here
it is an error (one line naming the declared parameters).
"""

from __future__ import annotations

import ast
import json
import math
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from ..quantities import DEFAULT_KAPPA, DEFAULT_SPEED_KMH

__all__ = [
    "COMMON_PARAMETERS",
    "declared_parameters",
    "parse_parameter",
    "validate_parameters",
    "check_parameters",
    "notebook_parameters",
]

#: Parameters every notebook declares, with their defaults.
COMMON_PARAMETERS: dict[str, Any] = {
    "profile": "quick",
    "speed_kmh": DEFAULT_SPEED_KMH,
    "kappa": DEFAULT_KAPPA,
    "params": {},
    "method": "fast",
    "seed": 0,
    "results_dir": "results",
}


def _assigned_names(source: str) -> dict[str, Any]:
    """Names assigned at top level in ``source``, with literal values where possible."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return {}
    out: dict[str, Any] = {}
    for node in tree.body:
        targets = []
        if isinstance(node, ast.Assign):
            targets = node.targets
            value = node.value
        elif isinstance(node, ast.AnnAssign) and node.value is not None:
            targets = [node.target]
            value = node.value
        else:
            continue
        for target in targets:
            if isinstance(target, ast.Name):
                try:
                    out[target.id] = ast.literal_eval(value)
                except (ValueError, SyntaxError, TypeError):
                    out[target.id] = None
    return out


def declared_parameters(notebook: str | os.PathLike | Mapping) -> dict[str, Any]:
    """Parameters (name to default) of the cell tagged ``parameters`` of a notebook.

    Parameters
    ----------
    notebook : path or notebook dict
        The notebook (``.ipynb`` path or its JSON as a dict).

    Raises
    ------
    ValueError
        If the notebook has no cell tagged ``parameters``.
    """
    if isinstance(notebook, Mapping):
        nb = notebook
        name = "notebook"
    else:
        path = Path(notebook)
        nb = json.loads(path.read_text(encoding="utf-8"))
        name = path.name
    for cell in nb.get("cells", []):
        if cell.get("cell_type") == "code" and "parameters" in cell.get("metadata", {}).get("tags", []):
            source = cell["source"] if isinstance(cell["source"], str) else "".join(cell["source"])
            return _assigned_names(source)
    raise ValueError(f"{name} has no cell tagged 'parameters'")


def parse_parameter(item: str) -> tuple[str, Any]:
    """Parse ``KEY=VALUE``; the value is read as YAML (like ``papermill -y``).

    ``speed_kmh=90`` gives 90, ``layouts=[III-2, III-4]`` a list of strings,
    ``params={m2: 380}`` a dict; anything that is not valid YAML stays a string.
    """
    import yaml

    key, eq, text = item.partition("=")
    key = key.strip()
    if not eq or not key:
        raise ValueError(f"expected a parameter as KEY=VALUE, got {item!r}")
    if not key.isidentifier():
        raise ValueError(f"parameter name {key!r} is not a valid Python name")
    try:
        value = yaml.safe_load(text) if text.strip() else ""
    except yaml.YAMLError:
        value = text
    if isinstance(value, str):  # YAML 1.1 reads 1e-6 (no dot) as a string
        try:
            number = float(value)
        except ValueError:
            pass
        else:
            if math.isfinite(number):
                value = number
    return key, value


def _type_ok(default: Any, value: Any) -> bool:
    if default is None or value is None:
        return True
    if isinstance(default, bool):
        return isinstance(value, bool)
    if isinstance(default, (int, float)):
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    if isinstance(default, str):
        return isinstance(value, str)
    if isinstance(default, (list, tuple)):
        return isinstance(value, (list, tuple)) or isinstance(value, str)
    if isinstance(default, dict):
        return isinstance(value, dict)
    return True


def validate_parameters(parameters: Mapping[str, Any], declared: Mapping[str, Any], where: str) -> dict[str, Any]:
    """Check names (and rough types) of ``parameters`` against ``declared``.

    Returns the parameters with integers given for float parameters
    converted to float.

    Raises
    ------
    ValueError
        One line naming the first unknown parameter (with the declared
        ones) or the first value of the wrong kind.
    """
    out = {}
    for key, value in parameters.items():
        if key not in declared:
            raise ValueError(f"unknown parameter {key!r} for {where}; its parameters: {', '.join(declared)}")
        default = declared[key]
        if not _type_ok(default, value):
            raise ValueError(
                f"parameter {key!r} of {where} expects a {type(default).__name__} like {default!r}, got {value!r}"
            )
        if isinstance(default, float) and isinstance(value, int):
            value = float(value)
        out[key] = value
    return out


def check_parameters(shell=None) -> list[str]:
    """Refuse parameters that papermill injected but the notebook does not declare.

    Call it in the cell right after the ``parameters`` cell. Papermill
    injects its parameters as a new cell (starting ``# Parameters``) right
    after the cell tagged ``parameters``; this reads both from the kernel's
    input history and compares the names. With no injected cell (the
    notebook run by hand) there is nothing to check.

    Returns
    -------
    list of str
        The injected parameter names (all declared).

    Raises
    ------
    ValueError
        If an injected parameter is not declared.
    """
    if shell is None:
        try:
            from IPython import get_ipython
        except ImportError:  # pragma: no cover
            return []
        shell = get_ipython()
    if shell is None:
        return []
    history = list(shell.user_ns.get("In", []))
    injected_at = [
        i for i, src in enumerate(history) if isinstance(src, str) and src.lstrip().startswith("# Parameters\n")
    ]
    if not injected_at:
        return []
    at = injected_at[-1]
    injected = _assigned_names(history[at])
    declared: dict[str, Any] = {}
    for src in reversed(history[:at]):
        declared = _assigned_names(src)
        if declared:
            break
    unknown = [name for name in injected if name not in declared]
    if unknown:
        raise ValueError(
            f"unknown parameter {unknown[0]!r}; this notebook's parameters: {', '.join(declared) or '(none)'}"
        )
    return list(injected)


def notebook_parameters(shell=None) -> tuple[dict[str, Any], dict[str, Any]]:
    """(declared defaults, values papermill injected) of the running notebook.

    Read from the kernel's input history, as :func:`check_parameters` does:
    the parameters cell is the first one assigning every name of
    :data:`COMMON_PARAMETERS`, the injected cell the last one starting
    ``# Parameters``. Both are empty outside IPython.
    """
    if shell is None:
        try:
            from IPython import get_ipython
        except ImportError:  # pragma: no cover
            return {}, {}
        shell = get_ipython()
    history = [src for src in (shell.user_ns.get("In", []) if shell is not None else []) if isinstance(src, str)]
    injected_cells = [src for src in history if src.lstrip().startswith("# Parameters\n")]
    injected = _assigned_names(injected_cells[-1]) if injected_cells else {}
    for src in history:
        names = _assigned_names(src)
        if src not in injected_cells and set(COMMON_PARAMETERS) <= set(names):
            return names, injected
    return {}, injected

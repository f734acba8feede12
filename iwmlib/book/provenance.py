"""What produced a page of the book: commit, date, versions and parameters.

Every chapter ends with a small table built here (through
:meth:`iwmlib.book.run.Run.provenance`): the git commit of the project and
whether its tracked files had uncommitted changes, the date the notebook was
executed, the Python and key package versions, the optimisation profile,
optimiser and seed, and every parameter that differs from the notebook's
declared default.

>>> info = provenance({"seed": 3, "profile": "quick"}, {"seed": 0, "profile": "quick"}, root=".")
>>> info["changed"]
{'seed': 3}
>>> sorted(info["packages"]) == sorted(KEY_PACKAGES)
True
"""

from __future__ import annotations

import datetime as _dt
import html
import os
import platform
import subprocess
from collections.abc import Mapping, Sequence
from importlib import metadata
from pathlib import Path
from typing import Any

__all__ = [
    "KEY_PACKAGES",
    "changed_parameters",
    "git_state",
    "package_versions",
    "provenance",
    "provenance_table",
]

#: Distributions whose versions every page states.
KEY_PACKAGES: tuple[str, ...] = ("numpy", "scipy", "numba", "pymoo", "matplotlib", "papermill", "jupyter-book")


def _git(root: Path, *args: str) -> str | None:
    try:
        proc = subprocess.run(["git", *args], check=False, cwd=str(root), capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return proc.stdout if proc.returncode == 0 else None


def git_state(root: str | os.PathLike) -> dict[str, Any]:
    """The commit checked out at ``root`` and whether tracked files differ from it.

    Returns
    -------
    dict
        ``commit`` (full hash, or None outside a git checkout) and ``dirty``
        (True if a tracked file has uncommitted changes; untracked and
        ignored files, such as the executed chapters, do not count; None if
        unknown).
    """
    root = Path(root)
    head = _git(root, "rev-parse", "HEAD")
    if head is None:
        return {"commit": None, "dirty": None}
    status = _git(root, "status", "--porcelain", "--untracked-files=no")
    return {"commit": head.strip(), "dirty": None if status is None else bool(status.strip())}


def package_versions(names: Sequence[str] = KEY_PACKAGES) -> dict[str, str]:
    """Installed version of each distribution (``"not installed"`` if absent)."""
    out = {}
    for name in names:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def _same(value: Any, default: Any) -> bool:
    """Equality that takes 60 and 60.0 (and tuples and lists) as the same."""
    if isinstance(value, bool) or isinstance(default, bool):
        return value is default
    if isinstance(value, (list, tuple)) and isinstance(default, (list, tuple)):
        return len(value) == len(default) and all(_same(a, b) for a, b in zip(value, default))
    return value == default


def changed_parameters(parameters: Mapping[str, Any], defaults: Mapping[str, Any]) -> dict[str, Any]:
    """The entries of ``parameters`` that differ from ``defaults`` (in the order given)."""
    return {k: v for k, v in parameters.items() if k not in defaults or not _same(v, defaults[k])}


def provenance(
    parameters: Mapping[str, Any],
    defaults: Mapping[str, Any],
    root: str | os.PathLike | None = None,
    *,
    packages: Sequence[str] = KEY_PACKAGES,
    now: _dt.datetime | None = None,
) -> dict[str, Any]:
    """Everything the provenance table of a page shows, as a dict.

    Parameters
    ----------
    parameters : mapping
        The parameters the notebook ran with (name to value).
    defaults : mapping
        The defaults its parameters cell declares.
    root : path, optional
        The project checkout (default: found from the current directory).
    packages : sequence of str
        Distributions whose versions to record.
    now : datetime, optional
        The build time (default: now, UTC).

    Returns
    -------
    dict
        ``commit``, ``dirty``, ``built`` (ISO 8601, UTC), ``python``,
        ``packages`` (name to version), ``profile``, ``method``, ``seed``
        and ``changed`` (parameters that differ from their default).
    """
    if root is None:
        from .chapters import project_root

        try:
            root = project_root()
        except ValueError:
            root = Path.cwd()
    now = now or _dt.datetime.now(_dt.UTC)
    merged = {**defaults, **parameters}
    return {
        **git_state(root),
        "built": now.astimezone(_dt.UTC).isoformat(timespec="seconds"),
        "python": platform.python_version(),
        "packages": package_versions(packages),
        "profile": merged.get("profile"),
        "method": merged.get("method"),
        "seed": merged.get("seed"),
        "changed": changed_parameters(parameters, defaults),
    }


def _code(text: Any) -> str:
    return f"<code>{html.escape(str(text))}</code>"


def _commit_text(info: Mapping[str, Any]) -> str:
    if not info.get("commit"):
        return "unknown (not a git checkout)"
    state = {True: "with uncommitted changes", False: "clean tree", None: "tree state unknown"}[info.get("dirty")]
    return f"{_code(info['commit'])} ({state})"


def provenance_table(info: Mapping[str, Any], caption: str = "Provenance of this page"):
    """A :class:`~iwmlib.tables.Table` of :func:`provenance`'s result."""
    from .tables import Table

    rows = [
        ["commit", _commit_text(info)],
        ["executed (UTC)", html.escape(str(info.get("built", "")).replace("T", " ").replace("+00:00", ""))],
        ["Python", html.escape(str(info.get("python")))],
    ]
    rows += [[html.escape(name), html.escape(version)] for name, version in info.get("packages", {}).items()]
    rows += [
        ["profile", html.escape(str(info.get("profile")))],
        ["optimiser, seed", f"{html.escape(str(info.get('method')))}, {html.escape(str(info.get('seed')))}"],
    ]
    changed = info.get("changed") or {}
    if not changed:
        rows.append(["parameters changed from the notebook's defaults", "none"])
    for name, value in changed.items():
        rows.append([f"parameter {_code(name)}", _code(repr(value))])
    return Table(["what", "value"], rows, caption=caption, align="ll")

"""Run the book's notebooks with papermill and build the book: ``iwm reproduce``.

The chapters of the book are the notebooks in ``notebooks/``, one per section
of the paper. :func:`reproduce` executes them with papermill, in dependency
order (the study results they compute are cached in the results directory,
so a later chapter reuses what an earlier one computed), writes the executed
notebooks to ``book/chapters/`` where the book reads them, and builds the
book with Jupyter Book (with execution off: papermill already ran them)::

    iwm reproduce                                  # everything, full profile
    iwm reproduce --profile quick                  # fast, smaller optimisation budgets
    iwm reproduce --only strut -p speed_kmh=90     # one chapter, new parameters
    iwm reproduce --only 01,04 --no-build

A parameter that the selected notebooks do not declare is an error (exit
status 2, one line naming the declared parameters): papermill itself only
warns. The notebooks also check this themselves when run by plain
``papermill`` (:func:`check_parameters`), and validate the values
(:class:`Run`).
"""

from __future__ import annotations

import argparse
import ast
import json
import math
import os
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping, Sequence

__all__ = [
    "Chapter",
    "CHAPTERS",
    "PROFILES",
    "COMMON_PARAMETERS",
    "project_root",
    "resolve_chapters",
    "declared_parameters",
    "parse_parameter",
    "check_parameters",
    "notebook_parameters",
    "validate_parameters",
    "Run",
    "reproduce",
    "glue",
    "resolve_results_dir",
]

#: Optimisation profiles a notebook accepts.
PROFILES = ("quick", "full")

#: Parameters every notebook declares, with their defaults.
COMMON_PARAMETERS: dict[str, Any] = {
    "profile": "quick",
    "speed_kmh": 60.0,
    "kappa": 5e-7,
    "params": {},
    "method": "fast",
    "seed": 0,
    "results_dir": "results",
}


@dataclass(frozen=True)
class Chapter:
    """One notebook of the book.

    Attributes
    ----------
    short : str
        Short name used by ``--only`` (e.g. ``strut``).
    stem : str
        File name without ``.ipynb`` (e.g. ``04_strut_optimisation``).
    title : str
        What the chapter reproduces.
    studies : tuple of str
        Studies of :mod:`iwmlib.studies` it runs or reads (informative; the
        studies module resolves its own dependencies).
    """

    short: str
    stem: str
    title: str
    studies: tuple = ()

    @property
    def number(self) -> str:
        """Two-digit number of the chapter (``"04"``)."""
        return self.stem[:2]

    @property
    def filename(self) -> str:
        return self.stem + ".ipynb"


#: The chapters in dependency order.
CHAPTERS: tuple[Chapter, ...] = (
    Chapter("model", "01_model_and_benchmark", "model, Table 1, layouts, Eq. 7, Figure 3"),
    Chapter("bushes", "02_bush_optimisation", "bush optimisation, Tables 2 and 3, Figure 4", ("bushes",)),
    Chapter("jm_all", "03_all_parameters_jm", "all parameters for Jm, Table 4", ("bushes", "jm_all")),
    Chapter("strut", "04_strut_optimisation", "strut optimisation, Table 5", ("strut",)),
    Chapter("relaxation", "05_jm_relaxation", "relaxing the Jm constraint, Figure 5", ("relaxation",)),
    Chapter("all", "06_all_parameters_j1_j3", "all parameters for J1 and J3, Table 6", ("all",)),
    Chapter("sensitivity", "07_sensitivity", "sensitivity, Figures 6 and 7", ("bushes", "all", "sensitivity")),
    Chapter("road", "08_road_simulation", "time-domain road simulation and PSDs", ("bushes",)),
    Chapter("explorer", "09_explorer", "interactive explorer"),
)

_ALIASES = {"benchmark": "model", "bush": "bushes", "all_jm": "jm_all", "simulation": "road", "sensitivities": "sensitivity"}


def project_root(start: str | os.PathLike | None = None) -> Path:
    """The repository root: the nearest parent holding ``notebooks/`` and ``_toc.yml``.

    Falls back to the parent of the installed package (an editable install).
    """
    here = Path(start or Path.cwd()).resolve()
    for candidate in (here, *here.parents):
        if (candidate / "_toc.yml").is_file() and (candidate / "notebooks").is_dir():
            return candidate
    package_parent = Path(__file__).resolve().parent.parent
    if (package_parent / "notebooks").is_dir():
        return package_parent
    raise ValueError(f"cannot find the iwm-inerter project (a folder with notebooks/ and _toc.yml) above {here}")


def resolve_chapters(names: str | Sequence[str] | None) -> list[Chapter]:
    """Chapters for ``--only``: short names, numbers or stems, comma-separated.

    Returned in dependency order (the order of :data:`CHAPTERS`), whatever
    the order asked.

    Raises
    ------
    ValueError
        For a name that is not a chapter.
    """
    if names is None:
        return list(CHAPTERS)
    if isinstance(names, str):
        names = [names]
    wanted = set()
    for item in names:
        for name in filter(None, (part.strip() for part in item.split(","))):
            key = _ALIASES.get(name.lower(), name.lower()).removesuffix(".ipynb")
            match = [
                ch
                for ch in CHAPTERS
                if key in (ch.short, ch.stem, ch.number, ch.number.lstrip("0"), ch.stem[3:])
            ]
            if not match:
                known = ", ".join(f"{ch.short} ({ch.number})" for ch in CHAPTERS)
                raise ValueError(f"unknown chapter {name!r}; chapters: {known}")
            wanted.add(match[0].short)
    if not wanted:
        raise ValueError("--only needs at least one chapter name")
    return [ch for ch in CHAPTERS if ch.short in wanted]


# --------------------------------------------------------------------------
# parameters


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
    injected_at = [i for i, src in enumerate(history) if isinstance(src, str) and src.lstrip().startswith("# Parameters\n")]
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


# --------------------------------------------------------------------------
# what a notebook uses: the parameters of one run, validated


@dataclass
class Run:
    """The validated common parameters of one notebook run.

    Build it with :meth:`from_namespace` in the cell after the parameters
    cell (it calls :func:`check_parameters` first).

    Attributes
    ----------
    profile : str
        ``"quick"`` or ``"full"`` (optimisation budgets of the studies).
    speed_kmh : float
        Vehicle speed [km/h].
    kappa : float
        Road roughness [m^3/cycle].
    params : dict
        Overrides of :class:`~iwmlib.parameters.VehicleParameters` fields.
    method : str
        Optimiser method (see :mod:`iwmlib.optimise`).
    seed : int
        Seed of the optimiser and of random roads.
    results_dir : Path
        Where study results are cached.
    """

    profile: str = "quick"
    speed_kmh: float = 60.0
    kappa: float = 5e-7
    params: dict = field(default_factory=dict)
    method: str = "fast"
    seed: int = 0
    results_dir: Path = Path("results")
    extra: dict = field(default_factory=dict)

    def __post_init__(self) -> None:
        from .parameters import Road, VehicleParameters

        if self.profile not in PROFILES:
            raise ValueError(f"profile must be one of {', '.join(PROFILES)}, got {self.profile!r}")
        if not isinstance(self.params, Mapping):
            raise ValueError(f"params must be a dict of vehicle parameter overrides, got {self.params!r}")
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise ValueError(f"seed must be a non-negative integer, got {self.seed!r}")
        if not isinstance(self.method, str):
            raise ValueError(f"method must be a string, got {self.method!r}")
        self.params = dict(self.params)
        self.vehicle = VehicleParameters().with_overrides(self.params)
        self.road = Road.from_kmh(self.speed_kmh, self.kappa)
        self.results_dir = resolve_results_dir(self.results_dir)

    @classmethod
    def from_namespace(cls, namespace: Mapping[str, Any], check: bool = True) -> "Run":
        """Read the common parameters from a notebook's globals (after checking them)."""
        if check:
            check_parameters()
        values = {name: namespace.get(name, default) for name, default in COMMON_PARAMETERS.items()}
        if isinstance(values["speed_kmh"], bool) or not isinstance(values["speed_kmh"], (int, float)):
            raise ValueError(f"speed_kmh must be a number [km/h], got {values['speed_kmh']!r}")
        if isinstance(values["kappa"], bool) or not isinstance(values["kappa"], (int, float)):
            raise ValueError(f"kappa must be a number [m^3/cycle], got {values['kappa']!r}")
        return cls(**values)

    @property
    def model(self):
        """The five-mass IWM model with the (overridden) vehicle parameters."""
        from .model import iwm_model

        return iwm_model(self.vehicle)

    @property
    def is_default(self) -> bool:
        """True if vehicle, speed and roughness are the paper's (so the paper's values apply)."""
        from .parameters import VehicleParameters

        return self.vehicle == VehicleParameters() and math.isclose(self.speed_kmh, 60.0) and math.isclose(self.kappa, 5e-7)

    def paper(self, name: str, key: str = "change_percent"):
        """A number the paper reports (:data:`iwmlib.paper.PAPER_RESULTS`), or None.

        None also when this run's vehicle, speed or roughness differ from the
        paper's: then the paper's numbers do not apply.
        """
        from .paper import PAPER_RESULTS

        if not self.is_default:
            return None
        try:
            entry = PAPER_RESULTS[name]
        except KeyError:
            raise ValueError(f"unknown paper result {name!r}") from None
        return entry.get(key)

    def paper_text(self, name: str, key: str = "change_percent", unit_scale: float = 1.0, unit: str = "%") -> str:
        """:meth:`paper` as text for the prose (``−82.5 %``), or a phrase if it does not apply."""
        value = self.paper(name, key)
        if value is None:
            return "not comparable with this run" if not self.is_default else "not reported"
        value *= unit_scale
        text = f"{value:+.3g}" if unit == "%" else f"{value:.4g}"
        return f"{text} {unit}".replace("-", "−")

    @property
    def paper_note(self) -> str:
        """A sentence for table notes saying whether the paper's values apply to this run."""
        if not self.is_default:
            return "This run's vehicle, speed or roughness differ from the paper's, so the paper's values are not shown."
        if self.profile == "quick":
            return ("Quick profile: small optimisation budgets and a subset of the layouts, so the results are rougher "
                    "than the full profile's and may miss the paper's optimum.")
        return "Paper values as reported in its text (its tables are lost)."

    def study(self, name: str, **kwargs):
        """Run (or load from the cache) a study of :mod:`iwmlib.studies` with these parameters."""
        from . import studies

        options = dict(
            profile=self.profile,
            params=self.vehicle,
            road=self.road,
            method=self.method,
            seed=self.seed,
            results_dir=self.results_dir,
            progress=False,
        )
        options.update(kwargs)
        return studies.run_study(name, **options)

    def provenance(self, glue_as: str | None = "provenance"):
        """The provenance table of this page (:func:`iwmlib.provenance.provenance_table`).

        Commit, date, versions, profile, optimiser and seed, and every
        parameter papermill set to something other than the notebook's
        default. With ``glue_as``, the commit (``<glue_as>_commit``), the
        numpy version (``<glue_as>_numpy``) and the table itself are glued
        for other pages.
        """
        from .provenance import provenance, provenance_table

        defaults, injected = notebook_parameters()
        if not defaults:  # not run in IPython: this run's own values are all there is
            defaults = dict(COMMON_PARAMETERS)
        values = {**defaults, **injected}
        same_dir = "results_dir" in values and "results_dir" in defaults and (
            resolve_results_dir(values["results_dir"]) == resolve_results_dir(defaults["results_dir"])
        )
        if same_dir:  # the absolute path iwm reproduce passes for the default folder
            values["results_dir"] = defaults["results_dir"]
        info = provenance(values, defaults)
        table = provenance_table(info)
        if glue_as:
            glue(f"{glue_as}_commit", info["commit"] or "unknown")
            dirty = {True: "with uncommitted changes", False: "clean tree", None: "tree state unknown"}[info["dirty"]]
            glue(f"{glue_as}_dirty", dirty)
            glue(f"{glue_as}_numpy", info["packages"].get("numpy", "unknown"))
            glue(glue_as, table)
        return table

    def summary(self):
        """A :class:`~iwmlib.tables.Table` of the parameters of this run."""
        from .tables import Table

        rows = [
            ["optimisation profile", self.profile],
            ["vehicle speed V [km/h]", f"{self.speed_kmh:g}"],
            ["road roughness κ [m³/cycle]", f"{self.kappa:g}"],
            ["vehicle parameter overrides", ", ".join(f"{k} = {v:g}" for k, v in self.params.items()) or "none (Table 1)"],
            ["optimiser method, seed", f"{self.method}, {self.seed}"],
        ]
        for key, value in self.extra.items():
            rows.append([key, str(value)])
        return Table(["parameter of this run", "value"], rows, align="ll")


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


def resolve_results_dir(path: str | os.PathLike) -> Path:
    """An absolute results directory: relative paths are taken from the project root.

    Outside the project (e.g. a copy of a notebook elsewhere) a relative path
    is taken from the current directory.
    """
    path = Path(path).expanduser()
    if path.is_absolute():
        return path
    try:
        return project_root() / path
    except ValueError:
        return Path.cwd() / path


# --------------------------------------------------------------------------
# running the notebooks and building the book

_BOOK_FILES = ("_config.yml", "_toc.yml")


def _prepare_book_dir(root: Path, book_dir: Path) -> None:
    """Copy the book's sources (config, toc, Markdown pages) into ``book_dir``."""
    if book_dir == root:
        return
    book_dir.mkdir(parents=True, exist_ok=True)
    for name in _BOOK_FILES:
        shutil.copy2(root / name, book_dir / name)
    src = root / "book"
    for path in src.rglob("*"):
        rel = path.relative_to(src)
        if rel.parts[0] == "chapters" or any(part.startswith(".") for part in rel.parts):
            continue
        target = book_dir / "book" / rel
        if path.is_dir():
            target.mkdir(parents=True, exist_ok=True)
        else:
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(path, target)


def execute_chapter(
    chapter: Chapter,
    output: Path,
    parameters: Mapping[str, Any],
    *,
    root: Path,
    timeout: float | None,
    log=print,
) -> float:
    """Execute one notebook with papermill (kernel ``python3``, cwd = project root).

    Returns the wall time [s].
    """
    import logging

    import papermill

    # papermill's parameter inspection cannot parse string defaults such as
    # "I-1:c=5000" and logs a warning per line; the check here is stricter anyway
    logging.getLogger("papermill.translators").setLevel(logging.ERROR)
    source = root / "notebooks" / chapter.filename
    output.parent.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    shown = ", ".join(f"{k}={v!r}" for k, v in parameters.items() if k != "results_dir")
    log(f"[iwm reproduce] {chapter.stem}: running ({shown})")
    papermill.execute_notebook(
        str(source),
        str(output),
        parameters=dict(parameters),
        kernel_name="python3",
        cwd=str(root),
        progress_bar=False,
        log_output=False,
        execution_timeout=timeout,
        report_mode=False,
    )
    elapsed = time.perf_counter() - start
    log(f"[iwm reproduce] {chapter.stem}: done in {elapsed:.1f} s")
    return elapsed


def build_book(book_dir: Path, log=print, builder: str = "html") -> None:
    """``jupyter-book build -W -n --keep-going`` in ``book_dir`` (no execution).

    The book's MathJax and widget renderer are put in place first
    (:func:`iwmlib.book_assets.prepare`; CDNs if they cannot be had).
    """
    from . import book_assets

    book_assets.prepare(Path(book_dir) / book_assets.ASSETS_DIR, log=log)
    exe = Path(sys.executable).with_name("jupyter-book")
    command = [str(exe) if exe.exists() else (shutil.which("jupyter-book") or "jupyter-book")]
    command += ["build", "-W", "-n", "--keep-going", "--builder", builder, str(book_dir)]
    log(f"[iwm reproduce] building the book: {' '.join(command)}")
    proc = subprocess.run(command, cwd=str(book_dir), capture_output=True, text=True)
    if proc.returncode != 0:
        sys.stderr.write(proc.stdout[-6000:])
        sys.stderr.write(proc.stderr[-6000:])
        raise RuntimeError(f"jupyter-book build failed (exit status {proc.returncode}); see the messages above")
    log(f"[iwm reproduce] book built: {book_dir / '_build' / builder}")


def reproduce(
    profile: str = "full",
    only: str | Sequence[str] | None = None,
    parameters: Mapping[str, Any] | None = None,
    *,
    build: bool = True,
    results_dir: str | os.PathLike | None = None,
    book_dir: str | os.PathLike | None = None,
    root: str | os.PathLike | None = None,
    timeout: float | None = None,
    log=print,
) -> dict[str, float]:
    """Execute the chapters with papermill and build the book.

    Parameters
    ----------
    profile : {"quick", "full"}
        Optimisation profile passed to every notebook.
    only : str or list of str, optional
        Chapters to (re)run (short names, numbers or stems). Chapters not
        selected are run with default parameters only if their executed
        notebook is missing and the book is to be built.
    parameters : mapping, optional
        Parameters for the notebooks. Each must be declared by at least one
        selected notebook; it is passed to those that declare it.
    build : bool
        Build the book afterwards.
    results_dir : path, optional
        Study cache (default ``results/`` in the project).
    book_dir : path, optional
        Build the book here instead of in the project root (the book's
        sources are copied there first); executed notebooks go to
        ``book_dir/book/chapters``.
    root : path, optional
        Project root (default: found from the current directory).
    timeout : float, optional
        Per-cell execution timeout [s] (default: 600 s for quick, none for full).

    Returns
    -------
    dict
        Wall time [s] per executed chapter stem.
    """
    if profile not in PROFILES:
        raise ValueError(f"profile must be one of {', '.join(PROFILES)}, got {profile!r}")
    root = Path(root).resolve() if root else project_root()
    book_dir = Path(book_dir).resolve() if book_dir else root
    results = Path(results_dir).expanduser().resolve() if results_dir else root / "results"
    selected = resolve_chapters(only)
    parameters = dict(parameters or {})
    for reserved in ("profile", "results_dir"):
        if reserved in parameters:
            raise ValueError(f"set {reserved} with --{reserved.replace('_', '-')}, not as a parameter")
    declared = {ch.stem: declared_parameters(root / "notebooks" / ch.filename) for ch in CHAPTERS}
    union: list[str] = []
    for ch in selected:
        union += [name for name in declared[ch.stem] if name not in union]
    for key in parameters:
        if not any(key in declared[ch.stem] for ch in selected):
            where = selected[0].stem if len(selected) == 1 else "the selected notebooks"
            raise ValueError(f"unknown parameter {key!r} for {where}; parameters: {', '.join(union)}")
    per_chapter = {}
    for ch in selected:
        mine = {k: v for k, v in parameters.items() if k in declared[ch.stem]}
        per_chapter[ch.stem] = validate_parameters(mine, declared[ch.stem], ch.stem)
    if timeout is None:
        timeout = 600.0 if profile == "quick" else None
    chapters_dir = book_dir / "book" / "chapters"
    _prepare_book_dir(root, book_dir)
    # chapters needed for the book but never executed: run them with defaults
    todo = list(selected)
    if build:
        missing = [ch for ch in CHAPTERS if ch not in selected and not (chapters_dir / ch.filename).exists()]
        if missing:
            log(f"[iwm reproduce] also running (no executed copy yet): {', '.join(ch.short for ch in missing)}")
        todo = [ch for ch in CHAPTERS if ch in selected or ch in missing]
    times = {}
    for ch in todo:
        params = {"profile": profile, "results_dir": str(results), **per_chapter.get(ch.stem, {})}
        times[ch.stem] = execute_chapter(ch, chapters_dir / ch.filename, params, root=root, timeout=timeout, log=log)
    if build:
        build_book(book_dir, log=log)
    return times


# --------------------------------------------------------------------------
# command line


def _cmd_reproduce(args: argparse.Namespace) -> int:
    parameters = dict(parse_parameter(item) for item in args.parameter)
    try:
        reproduce(
            profile=args.profile,
            only=args.only,
            parameters=parameters,
            build=not args.no_build,
            results_dir=args.results_dir,
            book_dir=args.book_dir,
        )
    except RuntimeError as exc:
        print(f"iwm: error: {exc}", file=sys.stderr)
        return 1
    except Exception as exc:  # papermill's execution error: show the cell's error, one line first
        name = type(exc).__name__
        if name == "PapermillExecutionError":
            print(f"iwm: error: a notebook failed: {exc.ename}: {exc.evalue}", file=sys.stderr)
            return 1
        raise
    return 0


def _setup_reproduce(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "reproduce",
        help="run the notebooks (papermill) and build the book",
        description="Run the book's notebooks with papermill in dependency order and build the book with Jupyter Book.",
    )
    p.add_argument("--profile", choices=PROFILES, default="full", help="optimisation profile (default: full)")
    p.add_argument(
        "--only",
        action="append",
        metavar="NAME[,NAME]",
        help="run only these chapters: " + ", ".join(f"{ch.short} ({ch.number})" for ch in CHAPTERS),
    )
    p.add_argument(
        "-p",
        "--parameter",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="notebook parameter, value read as YAML (e.g. speed_kmh=90, 'params={m2: 380}'); repeatable",
    )
    p.add_argument("--no-build", action="store_true", help="execute the notebooks but do not build the book")
    p.add_argument("--results-dir", default=None, metavar="DIR", help="study result cache (default: results/)")
    p.add_argument(
        "--book-dir",
        default=None,
        metavar="DIR",
        help="build the book in DIR (sources copied there) instead of the project root",
    )
    p.set_defaults(func=_cmd_reproduce)


def _register() -> None:
    from . import cli

    cli.SUBCOMMANDS["reproduce"] = _setup_reproduce



def glue(name: str, value: Any, display: bool = False) -> None:
    """``myst_nb.glue`` with numpy scalars turned into Python numbers.

    (The book's ``{glue:text}`` role reads the plain-text form back as a
    Python literal, which ``np.float64(1.5)`` is not.)
    """
    from myst_nb import glue as _glue

    try:
        import numpy as np

        if isinstance(value, np.generic):
            value = value.item()
    except ImportError:  # pragma: no cover
        pass
    _glue(name, value, display=display)


_register()

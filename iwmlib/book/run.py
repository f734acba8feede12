"""What a chapter notebook uses: its validated parameters (:class:`Run`), set up in one call.

Every chapter starts with::

    from iwmlib.book import setup
    run = setup(globals())

which refuses parameters the notebook does not declare, validates the
common ones (profile, speed, roughness, vehicle overrides, optimiser method
and seed, results directory), sets the book's figure style and returns the
:class:`Run`.
"""

from __future__ import annotations

import dataclasses
import math
import os
import warnings
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, cast

import numpy as np

from .. import studies
from .._validation import check_seed
from ..model import LumpedModel, iwm_model
from ..networks import LAYOUTS
from ..optimise.problem import METHODS
from ..paper import PAPER_RESULTS
from ..parameters import VehicleParameters
from ..quantities import DEFAULT_KAPPA, DEFAULT_SPEED_KMH
from ..road import Road
from ..studies.engine import merge_warnings, one_line_warning
from .chapters import project_root
from .numbers import Glue
from .parameters import COMMON_PARAMETERS, check_parameters, notebook_parameters
from .plots.style import use_book_style
from .provenance import provenance, provenance_table
from .tables import Table

__all__ = [
    "PROFILES",
    "Run",
    "setup",
    "one_blas_thread",
    "resolve_results_dir",
    "glue",
    "glue_all",
    "check_layouts",
]

#: Optimisation profiles a notebook accepts.
PROFILES = studies.PROFILES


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
    speed_kmh: float = DEFAULT_SPEED_KMH
    kappa: float = DEFAULT_KAPPA
    params: dict = field(default_factory=dict)
    method: str = "fast"
    seed: int = 0
    results_dir: Path = Path("results")
    extra: dict = field(default_factory=dict)
    layouts: tuple | None = None
    result_files: list = field(default_factory=list)
    notes: list = field(default_factory=list)

    def __post_init__(self) -> None:
        if self.profile not in PROFILES:
            raise ValueError(f"profile must be one of {', '.join(PROFILES)}, got {self.profile!r}")
        if not isinstance(self.params, Mapping):
            raise ValueError(f"params must be a dict of vehicle parameter overrides, got {self.params!r}")
        self.seed = check_seed(self.seed)
        if self.method not in METHODS:
            raise ValueError(f"method must be one of {', '.join(METHODS)}, got {self.method!r}")
        self.params = dict(self.params)
        self.vehicle = VehicleParameters().with_overrides(self.params)
        self.road = Road.from_kmh(self.speed_kmh, self.kappa)
        self.results_dir = resolve_results_dir(self.results_dir)

    @classmethod
    def from_namespace(cls, namespace: Mapping[str, Any], check: bool = True) -> Run:
        """Read the common parameters from a notebook's globals (after checking them)."""
        if check:
            check_parameters()
        values = {name: namespace.get(name, default) for name, default in COMMON_PARAMETERS.items()}
        if isinstance(values["speed_kmh"], bool) or not isinstance(values["speed_kmh"], (int, float)):
            raise ValueError(f"speed_kmh must be a number [km/h], got {values['speed_kmh']!r}")
        if isinstance(values["kappa"], bool) or not isinstance(values["kappa"], (int, float)):
            raise ValueError(f"kappa must be a number [m^3/cycle], got {values['kappa']!r}")
        return cls(**values)

    def with_kappa(self, kappa: float) -> Run:
        """This run on a road of roughness ``kappa`` [m^3/cycle] (e.g. an ISO 8608 class)."""
        return dataclasses.replace(self, kappa=kappa, params=dict(self.params), extra=dict(self.extra))

    @property
    def model(self) -> LumpedModel:
        """The five-mass IWM model with the (overridden) vehicle parameters."""
        return iwm_model(self.vehicle)

    @property
    def is_default(self) -> bool:
        """True if vehicle, speed and roughness are the paper's (so the paper's values apply)."""
        return (
            self.vehicle == VehicleParameters()
            and math.isclose(self.speed_kmh, DEFAULT_SPEED_KMH)
            and math.isclose(self.kappa, DEFAULT_KAPPA)
        )

    def paper(self, name: str, key: str = "change_percent"):
        """A number the paper reports (:data:`iwmlib.paper.PAPER_RESULTS`), or None.

        None also when this run's vehicle, speed or roughness differ from the
        paper's: then the paper's numbers do not apply.
        """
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
            return (
                "This run's vehicle, speed or roughness differ from the paper's, so the paper's values are not shown."
            )
        if self.profile == "quick":
            return (
                "Quick profile: small optimisation budgets and a subset of the layouts, so the results are rougher "
                "than the full profile's and may miss the paper's optimum."
            )
        return "Paper values as reported in its text (its tables are lost)."

    def study(self, name: str, **kwargs):
        """Run (or load from the cache) a study of :mod:`iwmlib.studies` with these parameters."""
        options: dict[str, Any] = dict(
            profile=self.profile,
            params=self.vehicle,
            road=self.road,
            method=self.method,
            seed=self.seed,
            results_dir=self.results_dir,
            progress=False,
        )
        options.update(kwargs)
        options.setdefault("layouts", self.layouts)
        layouts = options["layouts"] or studies.PROFILE_SETTINGS[self.profile].layouts
        self.extra.setdefault("layouts tried", ", ".join(layouts))
        records = studies.run_study(name, **options)
        self._note_result_file(name, options)
        for record in records:  # what the optimisations warned about, in words on the page (numerical_note)
            merge_warnings(self.notes, cast("Mapping[str, Any]", record).get("warnings") or ())
        return records

    def capture_warnings(self, message, category, filename, lineno, file=None, line=None) -> None:
        """A :func:`warnings.showwarning` that keeps the warning for :meth:`numerical_note` instead of printing it."""
        merge_warnings(self.notes, [warnings.WarningMessage(message, category, filename, lineno)])

    def numerical_note(self, glue_as: str | None = "numerical_note"):
        """What the computations of this page warned about, once and in words (None if nothing).

        Warnings raised while the page ran (:meth:`capture_warnings`, set by
        :func:`setup`) and those kept in the records of the optimisations it
        read are merged by kind; each kind is one sentence: how many designs,
        and what it means for the numbers shown. With ``glue_as``, the
        number of designs (``<glue_as>_count``) is glued too.
        """
        from .notes import numerical_note

        count = sum(entry["count"] for entry in self.notes)
        if glue_as:
            glue(f"{glue_as}_count", count, kind="design")
        return numerical_note(self.notes) if self.notes else None

    def _note_result_file(self, name: str, options: Mapping[str, Any]) -> None:
        """Remember the stored run of study ``name`` (for the figure captions, see :meth:`summary`)."""
        kwargs = {
            k: options[k]
            for k in ("params", "road", "method", "seed", "results_dir", "layouts", "options")
            if k in options
        }
        path = studies.result_path(name, options["profile"], **kwargs)
        try:
            shown = os.path.relpath(path, project_root())
        except ValueError:  # pragma: no cover - no project root
            shown = str(path)
        if shown not in self.result_files:
            self.result_files.append(shown)

    def provenance(self, glue_as: str | None = "provenance"):
        """The provenance table of this page (:func:`iwmlib.book.provenance.provenance_table`).

        Commit, date, versions, profile, optimiser and seed, and every
        parameter papermill set to something other than the notebook's
        default. With ``glue_as``, the commit (``<glue_as>_commit``), the
        numpy version (``<glue_as>_numpy``) and the table itself are glued
        for other pages.
        """
        defaults, injected = notebook_parameters()
        if not defaults:  # not run in IPython: this run's own values are all there is
            defaults = dict(COMMON_PARAMETERS)
        values = {**defaults, **injected}
        same_dir = (
            "results_dir" in values
            and "results_dir" in defaults
            and resolve_results_dir(values["results_dir"]) == resolve_results_dir(defaults["results_dir"])
        )
        if same_dir:
            values["results_dir"] = defaults["results_dir"]
        info = provenance(values, defaults)
        table = provenance_table(info)
        note = self.numerical_note()
        if note is not None:
            from IPython.display import display

            display(note)
        if glue_as:
            glue(f"{glue_as}_commit", info["commit"] or "unknown")
            dirty = {True: "with uncommitted changes", False: "clean tree", None: "tree state unknown"}[info["dirty"]]
            glue(f"{glue_as}_dirty", dirty)
            glue(f"{glue_as}_numpy", info["packages"].get("numpy", "unknown"))
            glue(glue_as, table)
        return table

    def summary(self):
        """A :class:`~iwmlib.book.tables.Table` of the parameters of this run.

        Also glues ``source_results``: the stored study runs this chapter read
        (``results/<study>/<key>.json``, relative to the project), which the
        figure captions name.
        """
        glue("source_results", ", ".join(self.result_files) or "none (computed directly)")
        rows = [
            ["optimisation profile", self.profile],
            ["vehicle speed V [km/h]", f"{self.speed_kmh:g}"],
            ["road roughness κ [m³/cycle]", f"{self.kappa:g}"],
            [
                "vehicle parameter overrides",
                ", ".join(f"{k} = {v:g}" for k, v in self.params.items()) or "none (Table 1)",
            ],
            ["optimiser method, seed", f"{self.method}, {self.seed}"],
        ]
        for key, value in self.extra.items():
            rows.append([key, str(value)])
        return Table(["parameter of this run", "value"], rows, align="ll")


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


def glue(
    name: str,
    value: Any,
    display: bool = False,
    *,
    unit: str = "",
    kind: str | None = None,
    sense: str = "min",
    number: Any = None,
) -> None:
    """Glue ``value`` for the book's ``{glue}`` roles, and record it if it is a number.

    The output is the one of ``myst_nb.glue``, with numpy scalars turned
    into Python numbers (the book's ``{glue:text}`` role reads the
    plain-text form back as a Python literal, which ``np.float64(1.5)`` is
    not). A number is also recorded in the output's metadata with its unit
    and kind (:func:`iwmlib.book.numbers.number_metadata`), which
    ``_build/numbers.json`` collects and ``iwm numbers check`` guards.

    Parameters
    ----------
    name : str
        Glue name, unique on the page.
    value : object
        A number, text, a table or a figure.
    display : bool
        Also show it where it is glued.
    unit : str
        Unit of a number as the page shows it (``"%"``, ``"µm"``, ...).
    kind : {"fixed", "optimum", "design", "error"}, optional
        What the number is (see :mod:`iwmlib.book.numbers`); ``"fixed"`` by
        default. Text is recorded only when a kind is given.
    sense : {"min", "max"}
        Which way an ``"optimum"`` is better.
    number : float, optional
        The number behind a value glued as formatted text.
    """
    from IPython.core.formatters import format_display_data
    from IPython.display import display as ipy_display

    from .numbers import METADATA_KEY, number_metadata

    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(number, np.generic):
        number = number.item()
    record = number_metadata(value, unit, kind, sense, number)
    bundle, metadata = format_display_data(value)
    prefix = "" if display else _GLUE_PREFIX
    metadata["scrapbook"] = {"name": name, "mime_prefix": prefix}
    if record is not None:
        metadata[METADATA_KEY] = record
    ipy_display({prefix + k: v for k, v in bundle.items()}, raw=True, metadata=metadata)
    if type(value).__name__ == "Figure" and hasattr(value, "savefig"):  # a glued figure is not shown twice
        import matplotlib.pyplot as plt

        plt.close(value)


def glue_all(glues: Iterable[Glue]) -> None:
    """Glue each :class:`~iwmlib.book.numbers.Glue` of ``glues`` in turn (see :func:`glue`)."""
    for item in glues:
        glue(item.name, item.value, unit=item.unit, kind=item.kind, sense=item.sense, number=item.number)


#: MIME prefix of a glued value that is not displayed (``myst_nb.ext.glue.GLUE_PREFIX``).
_GLUE_PREFIX = "application/papermill.record/"


def check_layouts(layouts: Any) -> tuple[str, ...] | None:
    """A chapter's ``layouts`` parameter checked: layout names (None for an empty list: the profile's set).

    Raises
    ------
    ValueError
        For something other than a list of known layout names.
    """
    if layouts is None:
        return None
    if not isinstance(layouts, (list, tuple)) or not all(isinstance(name, str) for name in layouts):
        raise ValueError(f"layouts must be a list of layout names, got {layouts!r}")
    unknown = [name for name in layouts if name not in LAYOUTS]
    if unknown:
        raise ValueError(f"unknown layout {unknown[0]!r}; known: {', '.join(LAYOUTS)}")
    return tuple(layouts) or None


def one_blas_thread():
    """Hold numpy's and scipy's BLAS to one thread in this process, from now on.

    The optimisers evaluate in one BLAS thread
    (:func:`iwmlib.optimise.optimise`); a matrix product of several threads
    can round differently in the last bit (seen: Jm_H2 of a lightly damped
    design, one unit in the last place), so the pages and the book's study
    runs evaluate as they do, on every machine.

    Returns
    -------
    threadpoolctl.threadpool_limits
        The limit; as a context manager, it restores the previous limits on exit.
    """
    from threadpoolctl import threadpool_limits

    return threadpool_limits(limits=1, user_api="blas")


def setup(namespace: Mapping[str, Any], check: bool = True, **extra: Any) -> Run:
    """The one setup call of a chapter: check its parameters, set the figure style, return the :class:`Run`.

    Also validates a chapter's ``layouts`` parameter (if it declares one:
    layout names; empty for the profile's set), which :meth:`Run.study`
    then uses, and glues ``profile_note`` (:attr:`Run.paper_note`). The
    page's linear algebra runs in one BLAS thread (:func:`one_blas_thread`).

    Parameters
    ----------
    namespace : mapping
        The notebook's globals (after its parameters cell).
    check : bool
        Refuse parameters injected by papermill that the notebook does not declare.
    **extra
        Chapter-specific settings shown in the run's summary table.
    """
    run = Run.from_namespace(namespace, check=check)
    if "layouts" in namespace:
        run.layouts = check_layouts(namespace["layouts"])
    run.extra.update(extra)
    warnings.formatwarning = one_line_warning  # no file paths of this machine in the chapter
    warnings.simplefilter("always")  # every warning reaches the page's note, counted ...
    warnings.showwarning = run.capture_warnings  # ... and none is printed on the page
    one_blas_thread()
    use_book_style()
    glue("profile_note", run.paper_note)
    return run

"""The chapters of the book: one notebook per section of the paper (then "Beyond the paper"), in dependency order."""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

__all__ = ["Chapter", "CHAPTERS", "project_root", "resolve_chapters"]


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
        The studies of :mod:`iwmlib.studies` whose records it reads
        (``iwm reproduce`` computes them before the chapters run).
    options : mapping of str to tuple of str
        For a study of ``studies`` that takes options: the chapter's
        parameters that are its options (same names; a parameter set to
        None is left to the study's default).
    """

    short: str
    stem: str
    title: str
    studies: tuple[str, ...] = ()
    options: Mapping[str, tuple[str, ...]] = field(default_factory=dict, hash=False)

    @property
    def number(self) -> str:
        """Two-digit number of the chapter (``"04"``)."""
        return self.stem[:2]

    @property
    def filename(self) -> str:
        return self.stem + ".ipynb"


#: The chapters in dependency order.
CHAPTERS: tuple[Chapter, ...] = (
    Chapter("concepts", "00_concepts", "concepts: the inerter, admittances, random roads, band-limiting, PR"),
    Chapter("model", "01_model_and_benchmark", "model, Table 1, layouts, Eq. 7, Figure 3"),
    Chapter("bushes", "02_bush_optimisation", "bush optimisation, Tables 2 and 3, Figure 4", ("bushes",)),
    Chapter("jm_all", "03_all_parameters_jm", "all parameters for Jm, Table 4", ("bushes", "jm_all")),
    Chapter("strut", "04_strut_optimisation", "strut optimisation, Table 5", ("strut",)),
    Chapter("relaxation", "05_jm_relaxation", "relaxing the Jm constraint, Figure 5", ("relaxation",)),
    Chapter("all", "06_all_parameters_j1_j3", "all parameters for J1 and J3, Table 6", ("strut", "relaxation", "all")),
    Chapter(
        "sensitivity",
        "07_sensitivity",
        "sensitivity, Figures 6 and 7",
        ("sensitivity",),
        {"sensitivity": ("elements", "span")},
    ),
    Chapter("road", "08_road_simulation", "time-domain road simulation and PSDs", ("bushes",)),
    Chapter("explorer", "09_explorer", "interactive explorer"),
    Chapter("fullband", "10_fullband", "beyond the paper: the full-band gap Jm_H2", ("bushes", "jm_all", "fullband")),
    Chapter(
        "pareto",
        "11_pareto",
        "beyond the paper: J1-Jm, J3-Jm and J1-J3 trade-off fronts",
        ("strut", "relaxation", "all", "pareto"),
    ),
    Chapter(
        "passive_bound", "12_passive_bound", "beyond the paper: the passive bound of degree two", ("passive_bound",)
    ),
    Chapter(
        "robustness",
        "13_robustness",
        "beyond the paper: the headline results for vehicles drawn around Table 1",
        ("bushes", "all", "robustness"),
        {"robustness": ("vehicles", "consistent", "span", "draw_seed", "unsprung_total")},
    ),
    Chapter(
        "practical",
        "14_practical",
        "beyond the paper: buildable absorbers (ride indices, inertance caps, non-ideal inerters, transients)",
        ("bushes", "jm_all", "all", "practical"),
    ),
)

_ALIASES = {
    "benchmark": "model",
    "bush": "bushes",
    "all_jm": "jm_all",
    "simulation": "road",
    "sensitivities": "sensitivity",
}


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
            match = [ch for ch in CHAPTERS if key in (ch.short, ch.stem, ch.number, ch.number.lstrip("0"), ch.stem[3:])]
            if not match:
                known = ", ".join(f"{ch.short} ({ch.number})" for ch in CHAPTERS)
                raise ValueError(f"unknown chapter {name!r}; chapters: {known}")
            wanted.add(match[0].short)
    if not wanted:
        raise ValueError("--only needs at least one chapter name")
    return [ch for ch in CHAPTERS if ch.short in wanted]

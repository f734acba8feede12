"""Run the book's notebooks with papermill and build the book: ``iwm reproduce``.

The chapters of the book are the notebooks in ``notebooks/``, one per section
of the paper. :func:`reproduce` executes them with papermill, in dependency
order (the study results they compute are cached in the results directory,
so a later chapter reuses what an earlier one computed), writes the executed
notebooks to ``book/chapters/`` where the book reads them (each only if it
ran without error), and builds the book with Jupyter Book (with execution
off: papermill already ran them).

A parameter that the selected notebooks do not declare is an error (one
line naming the declared parameters): papermill itself only warns.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import warnings
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from .._validation import check_jobs
from . import assets as book_assets
from .chapters import CHAPTERS, Chapter, project_root, resolve_chapters
from .editions import EDITIONS, STUDENTS_HTML, students_config
from .live_explorer import export_explorer
from .numbers import collect, write_numbers
from .parameters import declared_parameters, validate_parameters
from .run import PROFILES

__all__ = [
    "BookBuildFailed",
    "ChapterFailed",
    "InputError",
    "execute_chapter",
    "build_book",
    "prepare_book_dir",
    "reproduce",
    "write_book_numbers",
    "NUMBERS_FILE",
]

#: Where the book's glued numbers are written, relative to the book directory.
NUMBERS_FILE = Path("_build") / "numbers.json"


_BOOK_FILES = ("_config.yml", "_toc.yml")


def prepare_book_dir(root: Path, book_dir: Path) -> None:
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


class ChapterFailed(RuntimeError):
    """A notebook failed; the previous chapter was kept."""


class BookBuildFailed(RuntimeError):
    """``jupyter-book build`` failed."""


class InputError(ValueError):
    """Bad input to :func:`reproduce` (unknown chapter or parameter, a value of the wrong kind)."""


def execute_chapter(
    chapter: Chapter,
    output: Path,
    parameters: Mapping[str, Any],
    *,
    root: Path,
    timeout: float | None,
    log=print,
) -> float:
    """Execute one notebook with papermill (kernel ``python3``, cwd = project root) into ``output``.

    The executed notebook replaces ``output`` only if every cell ran: it is
    written to a temporary file beside it and moved into place on success.
    A failed run leaves the previous chapter as it was and keeps the failed
    notebook in ``<chapters>/.failed/`` (outside the book's build) for
    inspection.

    Returns the wall time [s].

    Raises
    ------
    ChapterFailed
        If a cell raised; the message names the error and the kept notebook.
    """
    import logging

    import papermill

    # papermill's parameter inspection cannot parse string defaults such as
    # "I-1:c=5000" and logs a warning per line; the check here is stricter anyway
    logging.getLogger("papermill.translators").setLevel(logging.ERROR)
    source = root / "notebooks" / chapter.filename
    output.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(prefix=f".{chapter.stem}.", suffix=".ipynb", dir=output.parent)
    os.close(fd)
    tmp = Path(tmp_name)
    start = time.perf_counter()
    shown = ", ".join(f"{k}={v!r}" for k, v in parameters.items())
    log(f"[iwm reproduce] {chapter.stem}: running ({shown or 'defaults'})")
    try:
        papermill.execute_notebook(
            str(source),
            str(tmp),
            parameters=dict(parameters),
            kernel_name="python3",
            cwd=str(root),
            progress_bar=False,
            log_output=False,
            execution_timeout=timeout,
            report_mode=False,
        )
    except papermill.PapermillExecutionError as exc:
        failed = output.parent / ".failed" / chapter.filename
        failed.parent.mkdir(parents=True, exist_ok=True)
        os.replace(tmp, failed)
        kept = "the previous chapter was kept" if output.exists() else "no chapter was written"
        raise ChapterFailed(
            f"{chapter.stem} failed: {exc.ename}: {exc.evalue}; {kept}; failed notebook: {_shown_path(failed, root)}"
        ) from None
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    _relative_papermill_paths(tmp, source, output, root)
    os.chmod(tmp, 0o644)
    os.replace(tmp, output)
    elapsed = time.perf_counter() - start
    log(f"[iwm reproduce] {chapter.stem}: done in {elapsed:.1f} s")
    return elapsed


def _relative_papermill_paths(notebook: Path, source: Path, output: Path, root: Path) -> None:
    """Replace the absolute input and output paths papermill records in a notebook by project-relative ones."""
    nb = json.loads(notebook.read_text(encoding="utf-8"))
    meta = nb.get("metadata", {}).get("papermill")
    if not isinstance(meta, dict):
        return
    meta["input_path"] = _shown_path(source, root)
    meta["output_path"] = _shown_path(output, root) if _inside(output, root) else f"book/chapters/{output.name}"
    notebook.write_text(json.dumps(nb, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")


def _inside(path: Path, root: Path) -> bool:
    try:
        Path(path).resolve().relative_to(root)
    except ValueError:
        return False
    return True


def _shown_path(path: Path, root: Path) -> str:
    """``path`` relative to the project root where it is inside it, else as it is."""
    try:
        return str(Path(path).resolve().relative_to(root))
    except ValueError:
        return str(path)


def _notebook_results_dir(results: Path, root: Path) -> str:
    """The results directory as a notebook parameter: relative to the project root, never absolute."""
    return os.path.relpath(results, root)


def build_book(book_dir: Path, log=print, builder: str = "html", edition: str = "readers") -> None:
    """``jupyter-book build --all -W -n --keep-going`` in ``book_dir`` (no execution; every page rebuilt).

    Sphinx runs in two processes per core (:mod:`iwmlib.book.sphinx_jobs`).

    The book's MathJax and widget renderer are put in place first
    (:func:`iwmlib.book.assets.prepare`; CDNs if they cannot be had), and the
    data and script bundle of the live explorer page are written into the
    book's static files (:func:`iwmlib.book.live_explorer.export_explorer`).

    ``edition="students"`` builds the students' edition (every exercise, no
    solution: :mod:`iwmlib.book.editions`) from the same sources into
    ``_build/html-students``, which is replaced only when the build succeeds.
    """
    if edition not in EDITIONS:
        raise InputError(f"edition must be one of {', '.join(EDITIONS)}, got {edition!r}")
    book_assets.prepare(Path(book_dir) / book_assets.ASSETS_DIR, log=log)
    export_explorer(book_dir / "book" / "_static" / "live-explorer" / "generated" / "explorer-data.json")
    # jupyter-book's command line, Sphinx reading and writing the pages in two processes per core: Sphinx
    # splits the pages in alphabetical chunks, one per process, so smaller chunks spread the API pages
    # (about half of the reading) over both cores (measured on 2 cores: 15.7 s, against 22.2 s with 2
    # processes and 22.9 s with one; the same HTML, byte for byte)
    command = [sys.executable, "-m", "iwmlib.book.sphinx_jobs", str(2 * (os.cpu_count() or 1))]
    # --all: a page that glues numbers from chapters (the reproducibility page) does not change itself
    # when only those chapters do, so an incremental Sphinx build would keep its old numbers
    command += ["build", "--all", "-W", "-n", "--keep-going", "--builder", builder, str(book_dir)]
    work = Path(book_dir) / "_build" / ".students"
    if edition == "students":
        shutil.rmtree(work, ignore_errors=True)
        work.mkdir(parents=True)
        config = work / "_config.yml"
        config.write_text(students_config((Path(book_dir) / "_config.yml").read_text(encoding="utf-8")), "utf-8")
        command += ["--config", str(config), "--path-output", str(work)]
    log(f"[iwm reproduce] building the {edition}' edition: {' '.join(command)}")
    proc = subprocess.run(command, cwd=str(book_dir), capture_output=True, text=True)
    if proc.returncode != 0:
        sys.stderr.write(proc.stdout[-6000:])
        sys.stderr.write(proc.stderr[-6000:])
        raise BookBuildFailed(f"jupyter-book build failed (exit status {proc.returncode}); see the messages above")
    if edition == "students":
        target = Path(book_dir) / STUDENTS_HTML
        old = target.with_name(target.name + ".old")
        shutil.rmtree(old, ignore_errors=True)
        if target.exists():
            target.rename(old)
        (work / "_build" / builder).rename(target)
        shutil.rmtree(old, ignore_errors=True)
        shutil.rmtree(work, ignore_errors=True)
        log(f"[iwm reproduce] students' edition built: {target}")
        return
    log(f"[iwm reproduce] book built: {book_dir / '_build' / builder}")


def _chapter_run(chapter: Chapter, parameters: Mapping[str, Any], root: Path):
    """The :class:`~iwmlib.book.run.Run` a chapter builds from these parameters, and its study options."""
    from .run import Run, check_layouts

    values = {**declared_parameters(root / "notebooks" / chapter.filename), **parameters}
    run = Run.from_namespace(values, check=False)
    run.layouts = check_layouts(values.get("layouts"))
    options = {
        study: {name: values[name] for name in names if values.get(name) is not None}
        for study, names in chapter.options.items()
    }
    return run, options


def compute_studies(
    chapters: Sequence[Chapter], parameters: Mapping[str, Mapping], *, root: Path, jobs: int = 2, log=print
) -> None:
    """Compute the studies the chapters read, in this process and before the chapters run.

    Each study runs once, with the inputs its chapter would give it, so that
    the chapters, run side by side afterwards, only read the cache. Studies
    whose dependencies are done run ``jobs`` at a time, each in a thread of
    this process: their optimisations share joblib's pool of worker
    processes, so one study's sequential stretches (a last stage of a few
    long optimisations, its own post-processing) leave no core idle. This
    is only a head start: a study that fails here (and those that depend on
    it) is left to its chapter, which then reports the failure as its own.
    Warnings are not printed; each study logs one line (with the count of
    warnings, which its chapter's numerical note explains).
    """
    from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait

    from ..studies import CATALOGUE, study_closure
    from .run import one_blas_thread

    nodes: dict[str, tuple[str, Any, dict]] = {}  # key -> (study, run, options)
    depends: dict[str, list[str]] = {}

    def key_of(name: str, run, options: Mapping) -> str:
        inputs = (run.profile, run.vehicle, run.road, run.method, run.seed, run.results_dir, run.layouts)
        return repr((name, inputs, sorted(options.items())))

    for ch in chapters:
        try:
            run, options = _chapter_run(ch, parameters[ch.stem], root)
        except ValueError:
            continue  # bad parameters: the chapter itself refuses them
        for name in study_closure(ch.studies):
            mine = options.get(name, {}) if name in ch.studies else {}
            key = key_of(name, run, mine)
            nodes.setdefault(key, (name, run, mine))
            depends[key] = [key_of(dep, run, {}) for dep in CATALOGUE[name].depends]
    needed_by = {key: 0 for key in nodes}  # how many studies wait for each: those go first (the critical path)
    for key in nodes:
        upstream, todo = set(), list(depends[key])
        while todo:
            dep = todo.pop()
            if dep not in upstream:
                upstream.add(dep)
                todo += depends[dep]
        for dep in upstream:
            needed_by[dep] += 1
    order = sorted(nodes, key=lambda key: -needed_by[key])
    done: set[str] = set()
    failed: set[str] = set()
    running: dict = {}
    # one capture for all the threads (warnings' filters are process-wide): the pages explain them; one BLAS
    # thread, as the optimisers and the chapters evaluate (iwmlib.book.run.one_blas_thread): the same bits whatever
    # another thread's optimisation sets meanwhile
    blas = one_blas_thread()
    with warnings.catch_warnings(record=True) as caught, blas, ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        warnings.simplefilter("always")
        while len(done) + len(failed) < len(nodes):
            for key in order:
                name, run, options = nodes[key]
                if key in done or key in failed or key in running.values():
                    continue
                if any(dep in failed for dep in depends[key]):
                    failed.add(key)
                    log(f"[iwm reproduce] study {name}: not computed beforehand (a study it needs failed)")
                elif all(dep in done for dep in depends[key]) and len(running) < max(1, jobs):
                    running[pool.submit(_compute_study, name, run, options, log)] = key
            if not running:
                continue
            finished, _ = wait(running, return_when=FIRST_COMPLETED)
            for future in finished:
                key = running.pop(future)
                (done if future.result() else failed).add(key)
    if caught:
        log(f"[iwm reproduce] studies: {len(caught)} warnings in this process, explained on the chapters' pages")


def _compute_study(name: str, run, options: Mapping, log) -> bool:
    """One study of :func:`compute_studies`; False if it failed (logged)."""
    from ..studies import merge_warnings
    from ..studies.schema import WarningRecord

    started = time.perf_counter()
    try:
        records = run.study(name, options=dict(options) or None)
    except (ValueError, OSError, RuntimeError, ArithmeticError) as exc:
        log(f"[iwm reproduce] study {name}: not computed beforehand ({type(exc).__name__}: {exc}); left to its chapter")
        return False
    noted: list[WarningRecord] = []
    for record in records:
        merge_warnings(noted, record.get("warnings") or ())
    extra = f"; {sum(e['count'] for e in noted)} warnings, explained on its pages" if noted else ""
    log(f"[iwm reproduce] study {name}: {len(records)} records in {time.perf_counter() - started:.1f} s{extra}")
    return True


def execute_chapters(
    chapters: Sequence[Chapter],
    parameters: Mapping[str, Mapping],
    chapters_dir: Path,
    *,
    root: Path,
    timeout: float | None,
    jobs: int = 2,
    log=print,
) -> dict[str, float]:
    """Execute the chapters, ``jobs`` at a time (each in its own kernel); wall time [s] per chapter.

    The chapters only read study results (:func:`compute_studies` made them),
    so they are independent. Every chapter is run even if another fails;
    then the failures are raised together (each failed chapter kept its
    previous executed copy, see :func:`execute_chapter`).
    """
    from concurrent.futures import ThreadPoolExecutor

    def one(ch: Chapter) -> float:
        return execute_chapter(ch, chapters_dir / ch.filename, parameters[ch.stem], root=root, timeout=timeout, log=log)

    times: dict[str, float] = {}
    failed: list[str] = []
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        submitted = {ch.stem: pool.submit(one, ch) for ch in longest_first(chapters, chapters_dir)}
        futures = {ch.stem: submitted[ch.stem] for ch in chapters}
        for stem, future in futures.items():
            try:
                times[stem] = future.result()
            except ChapterFailed as exc:
                failed.append(str(exc))
    if failed:
        raise ChapterFailed("; ".join(failed))
    for ch in chapters:  # the notes the chapters' pages show, one line each in the log
        count = _glued_value(chapters_dir / ch.filename, "numerical_note_count")
        if count:
            log(f"[iwm reproduce] {ch.stem}: a numerical note on the page ({count} designs or messages)")
    return times


def _studies_then_chapters(
    chapters: Sequence[Chapter], parameters: Mapping[str, Mapping], chapters_dir: Path, *, jobs: int, log, **run
) -> dict[str, float]:
    """Compute the chapters' studies, then execute the chapters; wall time [s] per chapter.

    The chapters that read no study (the concepts, the model, the explorer)
    are executed one at a time beside the studies, from the start: they fill
    the core the studies leave idle while the parent compiles or loads the
    compiled loops and between studies, and the chapters' own phase then
    ends with short chapters. Every chapter is run even if another fails;
    the failures are raised together (:class:`ChapterFailed`).
    """
    from concurrent.futures import ThreadPoolExecutor

    beside = [ch for ch in chapters if not ch.studies]
    after = [ch for ch in chapters if ch.studies]
    times: dict[str, float] = {}
    failed: list[str] = []
    with ThreadPoolExecutor(max_workers=1) as pool:
        early = pool.submit(execute_chapters, beside, parameters, chapters_dir, jobs=1, log=log, **run)
        compute_studies(after, parameters, root=run["root"], jobs=jobs, log=log)
        try:
            times.update(execute_chapters(after, parameters, chapters_dir, jobs=jobs, log=log, **run))
        except ChapterFailed as exc:
            failed.append(str(exc))
        try:
            times.update(early.result())
        except ChapterFailed as exc:
            failed.append(str(exc))
    if failed:
        raise ChapterFailed("; ".join(failed))
    return {ch.stem: times[ch.stem] for ch in chapters if ch.stem in times}


def longest_first(chapters: Sequence[Chapter], chapters_dir: Path) -> list[Chapter]:
    """The chapters in the order to start them so that the last ones to finish are short ones.

    Longest first by the wall time [s] papermill recorded in each chapter's
    executed copy (``metadata.papermill.duration``); a chapter without one
    (a fresh build) counts as longer than any recorded, and among those the
    later chapters, which read more studies, go first.

    Parameters
    ----------
    chapters : sequence of Chapter
        The chapters to execute, in book order.
    chapters_dir : Path
        Where their executed copies are.

    Returns
    -------
    list of Chapter
    """

    def recorded(ch: Chapter) -> float:
        try:
            duration = json.loads((chapters_dir / ch.filename).read_text())["metadata"]["papermill"]["duration"]
        except (OSError, ValueError, KeyError, TypeError):
            return float("inf")
        return float(duration) if isinstance(duration, (int, float)) else float("inf")

    position = {ch.stem: i for i, ch in enumerate(chapters)}
    return sorted(chapters, key=lambda ch: (-recorded(ch), -position[ch.stem]))


def _glued_value(notebook: Path, name: str):
    """The recorded value of a glued number of an executed notebook (None if it has none)."""
    try:
        document = collect([("page", notebook)])
    except (OSError, ValueError):
        return None
    return next((n["value"] for n in document["numbers"] if n["name"] == name), None)


def write_book_numbers(book_dir: Path) -> Path:
    """Collect the numbers every executed chapter glues into ``<book_dir>/_build/numbers.json``.

    See :mod:`iwmlib.book.numbers`; ``iwm numbers check`` compares the file
    with ``book/numbers.expected.json``.
    """
    from ..studies import study_closure

    chapters_dir = Path(book_dir) / "book" / "chapters"
    pages = [(f"chapters/{ch.stem}", chapters_dir / ch.filename) for ch in CHAPTERS]
    follows = {}  # a page's designs follow the optima of every page that computes a study they rest on
    for ch in CHAPTERS:
        needed = set(study_closure(ch.studies))
        follows[f"chapters/{ch.stem}"] = [
            f"chapters/{q.stem}" for q in CHAPTERS if q is not ch and needed & set(q.studies)
        ]
    document = collect([(page, path) for page, path in pages if path.exists()], follows=follows)
    return write_numbers(document, book_dir / NUMBERS_FILE)


def _plan(profile, only, parameters, results_dir, book_dir, root) -> tuple[Path, Path, Path, list[Chapter], dict]:
    """Check the inputs of :func:`reproduce`: (root, book_dir, results, selected chapters, parameters per chapter)."""
    if profile not in PROFILES:
        raise ValueError(f"profile must be one of {', '.join(PROFILES)}, got {profile!r}")
    for name, value in (("results_dir", results_dir), ("book_dir", book_dir)):
        if value is not None and Path(value).exists() and not Path(value).is_dir():
            raise NotADirectoryError(f"{name} {value} is not a directory")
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
        try:  # the values a chapter's setup() would refuse: refused here, before anything runs
            _chapter_run(ch, {"profile": profile, **per_chapter[ch.stem]}, root)
        except ValueError as exc:
            raise ValueError(f"{ch.stem}: {exc.args[0] if exc.args else exc}") from None
    return root, book_dir, results, selected, per_chapter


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
    jobs: int | None = None,
    edition: str = "readers",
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
    jobs : int, optional
        Chapters executed side by side (default: the CPU count, at most 2);
        their studies are computed first (:func:`compute_studies`).
    edition : {"readers", "students"}
        ``"students"``: build the students' edition (every exercise, no
        solution) into ``_build/html-students`` from the executed chapters;
        without ``only``, only the chapters never executed are run.

    Returns
    -------
    dict
        Wall time [s] per executed chapter stem.
    """
    try:
        root, book_dir, results, selected, per_chapter = _plan(profile, only, parameters, results_dir, book_dir, root)
        jobs = min(2, os.cpu_count() or 1) if jobs is None else check_jobs(jobs)
        jobs = (os.cpu_count() or 1) if jobs == -1 else jobs
        if edition not in EDITIONS:
            raise ValueError(f"edition must be one of {', '.join(EDITIONS)}, got {edition!r}")
    except ValueError as exc:
        raise InputError(exc.args[0] if exc.args else str(exc)) from None
    if timeout is None:
        timeout = 600.0 if profile == "quick" else None
    chapters_dir = book_dir / "book" / "chapters"
    prepare_book_dir(root, book_dir)
    if edition == "students" and only is None:
        selected = []  # the readers' edition's executed chapters are the students' too
    # chapters needed for the book but never executed: run them with defaults
    todo = list(selected)
    if build:
        missing = [ch for ch in CHAPTERS if ch not in selected and not (chapters_dir / ch.filename).exists()]
        if missing:
            log(f"[iwm reproduce] also running (no executed copy yet): {', '.join(ch.short for ch in missing)}")
        todo = [ch for ch in CHAPTERS if ch in selected or ch in missing]
    location = {} if results == root / "results" else {"results_dir": _notebook_results_dir(results, root)}
    params = {ch.stem: {"profile": profile, **location, **per_chapter.get(ch.stem, {})} for ch in todo}
    times = _studies_then_chapters(todo, params, chapters_dir, root=root, timeout=timeout, jobs=jobs, log=log)
    if build and edition == "students":
        build_book(book_dir, log=log, edition=edition)
    elif build:
        build_book(book_dir, log=log)
        log(f"[iwm reproduce] glued numbers: {_shown_path(write_book_numbers(book_dir), root)}")
    return times

"""Stored runs read as they are: when a study's stored run can stand for running it again.

Running a study whose optimisations are all cached still reads and labels
every cached record, runs the studies it depends on in the same way and
redoes its own post-processing: seconds for the large studies, paid by every
chapter of the book that reads one of them. A stored run
(:mod:`~iwmlib.studies.store`) is read as it is instead when all of these
hold:

* its file's bytes are exactly those a run wrote with this code: their
  SHA-256 is in the run's trust file, made under the same
  :func:`code_fingerprint` (the sources of ``iwmlib`` the studies rest on,
  the versions of numpy and scipy);
* every cache file the run (and the studies it depends on) read is
  unchanged: each one's SHA-256, as the run verified it, is in the trust
  file too;
* its header holds exactly the inputs asked (:func:`~iwmlib.studies.store.read_run`).

Otherwise the study runs as before, verifying what it reads. What a run's
own computations warned about is kept with it as data
(:func:`iwmlib.studies.store.write_run`), so a read says the same.

The trust file of a run is ``<results_dir>/cache/runs/<study>/<key>.json``,
written atomically.
"""

from __future__ import annotations

import hashlib
import os
import warnings
from collections.abc import Callable, Mapping, Sequence
from functools import lru_cache
from pathlib import Path
from typing import cast

from ..cache import atomic_write_json, read_json
from .engine import Context, run_inputs
from .ledger import content_digest
from .schema import AnyRecord, StudyRecord
from .store import as_warning, read_stored, run_key, run_path, warning_entries, write_run

__all__ = [
    "TRUST_SCHEMA",
    "code_fingerprint",
    "trust_path",
    "record_trust",
    "trusted_cache_files",
    "read_trusted",
    "store_trusted",
    "run_or_read",
]

#: Schema of a trust file.
TRUST_SCHEMA = "iwm-run-trust-1"

#: Modules (besides ``iwmlib/book/``) above the studies, left out of :func:`code_fingerprint`.
_ABOVE_THE_STUDIES = ("cli.py", "__main__.py")


@lru_cache(maxsize=1)
def code_fingerprint() -> str:
    """SHA-256 of the ``iwmlib`` sources a study rests on, and of the numpy and scipy versions.

    Every ``.py`` file of the package (by relative path) but those of the
    layers above the studies, whose changes no record can see (the book,
    ``iwmlib.book``, and the command line; the layers are kept by
    ``tests/test_layers.py``): editing a page's code keeps its studies'
    stored runs readable. Computed once per process: a change of the code
    in a running process is not seen (restart it).

    Returns
    -------
    str
        64 hexadecimal digits.
    """
    import numpy
    import scipy

    package = Path(__file__).resolve().parent.parent
    digest = hashlib.sha256(f"numpy {numpy.__version__}; scipy {scipy.__version__}\n".encode())
    for path in sorted(package.rglob("*.py")):
        relative = path.relative_to(package)
        if relative.parts[0] == "book" or relative.as_posix() in _ABOVE_THE_STUDIES:
            continue
        digest.update(relative.as_posix().encode() + b"\0" + path.read_bytes() + b"\0")
    return digest.hexdigest()


def trust_path(results_dir: str | os.PathLike, study: str, key: str) -> Path:
    """The trust file of the stored run ``<results_dir>/<study>/<key>.json``.

    Parameters
    ----------
    results_dir : str or path
        The results directory.
    study, key : str
        The run's study and key (:func:`~iwmlib.studies.store.run_key`).

    Returns
    -------
    Path

    Examples
    --------
    >>> trust_path("results", "bushes", "abc123").as_posix()
    'results/cache/runs/bushes/abc123.json'
    """
    return run_path(Path(results_dir) / "cache" / "runs", study, key)


def record_trust(
    results_dir: str | os.PathLike, study: str, key: str, run_bytes: bytes, cache_files: Mapping[str, str]
) -> None:
    """Say that the stored run with these bytes was written by this code from these cache files.

    Not written if the trust file already says so; never raises for a
    results directory that cannot be written (the trust file is only a
    shortcut).

    Parameters
    ----------
    results_dir : str or path
        The results directory.
    study, key : str
        The run: ``<results_dir>/<study>/<key>.json``.
    run_bytes : bytes
        The run file's bytes, as written.
    cache_files : mapping of str to str
        Cache key -> SHA-256 of each cache file the run (and its
        dependencies) read or wrote.
    """
    content = {
        "schema": TRUST_SCHEMA,
        "code": code_fingerprint(),
        "run": content_digest(run_bytes),
        "cache": dict(sorted(cache_files.items())),
    }
    path = trust_path(results_dir, study, key)
    try:
        if read_json(path) != content:
            atomic_write_json(path, content)
    except OSError:
        pass


def trusted_cache_files(results_dir: str | os.PathLike, study: str, key: str, run_bytes: bytes) -> dict | None:
    """The cache files a stored run was made from, if it can be read as it is (else None).

    Parameters
    ----------
    results_dir : str or path
        The results directory.
    study, key : str
        The run: ``<results_dir>/<study>/<key>.json``.
    run_bytes : bytes
        The run file's bytes, as read now.

    Returns
    -------
    dict or None
        Cache key -> SHA-256 of every cache file the run read (each checked
        unchanged), or None if the trust file is missing, made by other
        code or for other bytes, or a cache file changed or went.
    """
    try:
        trust = read_json(trust_path(results_dir, study, key))
    except OSError:
        return None
    if not isinstance(trust, dict) or trust.get("schema") != TRUST_SCHEMA or trust.get("code") != code_fingerprint():
        return None
    cache = trust.get("cache")
    if trust.get("run") != content_digest(run_bytes) or not isinstance(cache, dict):
        return None
    folder = Path(results_dir) / "cache"
    for name, digest in cache.items():
        try:
            if content_digest((folder / f"{name}.json").read_bytes()) != digest:
                return None
        except (OSError, TypeError):
            return None
    return cache


def read_trusted(
    results_dir: str | os.PathLike, study: str, inputs: Mapping
) -> tuple[list[AnyRecord], list[Warning], dict[str, str]] | None:
    """The stored run with these inputs, if it can be read as it is: (records, warnings, cache files), else None.

    Parameters
    ----------
    results_dir : str or path
        The results directory.
    study : str
        The study's name.
    inputs : mapping
        The run's inputs (:func:`iwmlib.studies.engine.run_inputs`).

    Returns
    -------
    tuple or None
        The records (typed), what the run's own computations warned about
        (warning instances, in order) and the cache files it read (key ->
        SHA-256); None where the run must be run (see the module's
        docstring).
    """
    stored = read_stored(results_dir, study, inputs)
    if stored is None:
        return None
    records, entries, raw = stored
    used = trusted_cache_files(results_dir, study, run_key(inputs), raw)
    if used is None:
        return None
    return records, [as_warning(entry) for entry in entries], used


def store_trusted(
    results_dir: str | os.PathLike,
    study: str,
    inputs: Mapping,
    records: Sequence[AnyRecord],
    noted: Sequence[Warning],
    used: Mapping[str, str],
) -> tuple[list[AnyRecord], list[Warning], dict[str, str]]:
    """Store a run that ran (:func:`~iwmlib.studies.store.write_run`) and its trust file; as :func:`read_trusted`.

    Parameters
    ----------
    results_dir : str or path
        The results directory.
    study : str
        The study's name.
    inputs : mapping
        The run's inputs (:func:`iwmlib.studies.engine.run_inputs`).
    records : sequence of dict
        The study's records.
    noted : sequence of Warning
        What its own computations warned about, in order.
    used : mapping of str to str
        The cache files it (and its dependencies) read or wrote: key -> SHA-256.

    Returns
    -------
    tuple
        ``(records, noted, used)``, the warnings as a read of the run
        gives them (through their stored entries).
    """
    entries = warning_entries(noted)
    path = write_run(results_dir, study, inputs, records, entries)
    try:
        record_trust(results_dir, study, run_key(inputs), path.read_bytes(), used)
    except OSError:
        pass  # the trust file is only a shortcut
    return list(records), [as_warning(entry) for entry in entries], dict(used)


def run_or_read(
    ctx: Context, run: Callable, run_dependency: Callable[[str], tuple[Sequence[AnyRecord], dict[str, str]]]
) -> tuple[Sequence[AnyRecord], dict[str, str]]:
    """The records of the run ``ctx``: read as they are stored where that is allowed, else run and stored.

    Either way what the run's own computations warned about is raised
    here, in order, as the run raised it.

    Parameters
    ----------
    ctx : Context
        The run (:class:`~iwmlib.studies.engine.Context`).
    run : callable
        The study's run function, ``run(ctx, dependency) -> records``.
    run_dependency : callable
        ``run_dependency(name) -> (records, cache files)``: the run of study
        ``name`` that this one depends on, with the same inputs.

    Returns
    -------
    tuple
        The records, and the cache files the run and its dependencies read
        (key -> SHA-256).
    """
    inputs = run_inputs(ctx)
    found = read_trusted(ctx.results_dir, ctx.name, inputs)
    if found is None:
        used: dict[str, str] = {}

        def dependency(name: str) -> list[StudyRecord]:
            records, files = run_dependency(name)
            used.update(files)
            return cast("list[StudyRecord]", records)  # every dependency is a study of optimisation records

        records = run(ctx, dependency)
        ctx.record_ledger()
        ctx.report_recomputed()
        found = store_trusted(ctx.results_dir, ctx.name, inputs, records, ctx.noted, {**used, **ctx.verified})
    for warning in found[1]:
        warnings.warn(warning, stacklevel=4)
    return found[0], found[2]

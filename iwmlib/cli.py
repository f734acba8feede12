"""The ``iwm`` command line: the top floor, owning every command.

Commands::

    iwm indices --strut III-2:k=2e4,c=3000,b=150 --json   # one design
    iwm indices --strut biquadratic:num=600/13/0,den=0.11/1/0.02   # a biquadratic admittance
    iwm optimise bushes --profile full                     # one study
    iwm results                                            # the stored study runs
    iwm export-explorer data.json                          # the live explorer's data
    iwm reproduce --only strut -p speed_kmh=90             # notebooks and the book
    iwm numbers check                                      # the book's numbers against the expected ones

Exit status: 0 on success; 1 when a design is unstable (``indices``) or a
notebook or the book build failed; 2 for bad input (unknown layout or
parameter, a missing, negative, out-of-range or non-finite value, an option
given twice) and for a path that cannot be used, each with a one-line
message; 130 when interrupted (what was computed stays cached). Anything
else is a bug and raises.
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import json
import math
import sys
import time
import traceback
import warnings
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any, cast

from ._validation import check_jobs
from .model import MODELS, Design, build_model
from .networks import parse_absorber_spec
from .parameters import VehicleParameters
from .quantities import DEFAULT_KAPPA, DEFAULT_SPEED_KMH, INDICES
from .road import Road

__all__ = ["main", "build_parser", "parse_assignments", "UsageError"]


class UsageError(Exception):
    """Bad command-line input; reported as one line, exit status 2."""


class Failure(Exception):
    """A notebook or the book build failed; reported as one line, exit status 1."""


@contextlib.contextmanager
def _as_usage_error() -> Iterator[None]:
    """Report the ``ValueError`` of building inputs from the command line as bad input."""
    try:
        yield
    except ValueError as exc:
        raise UsageError(exc.args[0] if exc.args else str(exc)) from None


def parse_assignments(items: Sequence[str], what: str = "parameter") -> dict[str, float]:
    """Parse ``NAME=VALUE`` strings into a dict of finite floats; a name given twice is refused.

    Raises
    ------
    UsageError
        Naming the malformed or repeated item.
    """
    out: dict[str, float] = {}
    for item in items:
        name, eq, text = item.partition("=")
        name = name.strip()
        if not eq or not name:
            raise UsageError(f"expected {what} as NAME=VALUE, got {item!r}")
        if name in out:
            raise UsageError(f"{what} {name!r} is given twice")
        try:
            value = float(text)
        except ValueError:
            raise UsageError(f"{what} {name!r}: {text!r} is not a number") from None
        if not math.isfinite(value):
            raise UsageError(f"{what} {name!r} must be finite, got {text!r}")
        out[name] = value
    return out


class _Once(argparse.Action):
    """Store an option's value, refusing the option given twice."""

    def __call__(self, parser, namespace, values, option_string=None):
        if getattr(namespace, f"_seen_{self.dest}", False):
            parser.error(f"{option_string} is given twice")
        setattr(namespace, f"_seen_{self.dest}", True)
        setattr(namespace, self.dest, values)


def _add_vehicle_options(parser: argparse.ArgumentParser, with_model: bool = True) -> None:
    """Add --model (optional), --param, --speed-kmh and --kappa to ``parser``."""
    if with_model:
        parser.add_argument(
            "--model", choices=sorted(MODELS), default="iwm", action=_Once, help="vehicle model (default: iwm)"
        )
    parser.add_argument(
        "--param",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="override a vehicle parameter (m1, m2, m31, m32, m33 [kg]; k1, k2, k31, k32, k41, k42 [N/m]); "
        "repeatable, once per name",
    )
    parser.add_argument(
        "--speed-kmh", type=float, default=DEFAULT_SPEED_KMH, action=_Once, help="vehicle speed [km/h] (default 60)"
    )
    parser.add_argument(
        "--kappa", type=float, default=DEFAULT_KAPPA, action=_Once, help="road roughness [m^3/cycle] (default 5e-7)"
    )


def _vehicle(args: argparse.Namespace) -> tuple[VehicleParameters, Road]:
    """(vehicle, road) from the options of :func:`_add_vehicle_options`, checked."""
    overrides = parse_assignments(args.param)
    with _as_usage_error():
        return VehicleParameters().with_overrides(overrides), Road.from_kmh(args.speed_kmh, args.kappa)


def _cached_count(results_dir: str | Path) -> int:
    return sum(1 for _ in (Path(results_dir) / "cache").glob("*.json"))


# --------------------------------------------------------------------------
# iwm indices


def _cmd_indices(args: argparse.Namespace) -> int:
    params, road = _vehicle(args)
    with _as_usage_error():
        model = build_model(args.model, params)
        design = Design(
            strut=parse_absorber_spec(args.strut),
            stator_bush=parse_absorber_spec(args.stator_bush),
            rotor_bush=parse_absorber_spec(args.rotor_bush),
        )
    from .indices import evaluate  # imported per command: one design needs no optimiser and no compiled loops

    result = evaluate(design, model, road, method=args.method)
    finite = all(v is None or math.isfinite(v) for v in (result.J1, result.J3, result.Jm))
    if args.json:
        # JSON has no infinity: an unstable design prints null and exits 1
        shown = {key: getattr(result, key) for key in ("J1", "J3", "Jm", "J1_Wk", "J2")}
        print(json.dumps({k: (v if v is not None and math.isfinite(v) else None) for k, v in shown.items()}))
        return 0 if finite else 1
    print(f"model {model.name}, V = {road.speed_kmh:g} km/h, kappa = {road.kappa:g} m^3/cycle")
    for slot in model.slots:
        print(f"  {slot:<12} {design[slot].spec()}")
    names = [name for name in INDICES if getattr(result, name) is not None]
    width = max(len(INDICES[name].label) for name in names)
    for name in names:
        quantity = INDICES[name]
        value = quantity.display(getattr(result, name))
        print(f"{name:<6} {quantity.label:<{width}}  {value:12.6g} {quantity.ascii_unit}")
    return 0 if finite else 1


def _setup_indices(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("indices", help=_SUMMARIES["indices"], description="Evaluate one design.")
    _add_vehicle_options(p)
    p.add_argument(
        "--strut",
        default="I-1:c=5000",
        metavar="SPEC",
        action=_Once,
        help="strut network H, LAYOUT:k=..,c=..,b=.. or a positive-real biquadratic admittance "
        "biquadratic:num=a2/a1/a0,den=d2/d1/d0, Y = (a2 s^2 + a1 s + a0)/(d2 s^2 + d1 s + d0) [N s/m] "
        "(default I-1:c=5000)",
    )
    p.add_argument(
        "--stator-bush",
        default="I-1:c=1000",
        metavar="SPEC",
        action=_Once,
        help="stator bush network G, same forms (default I-1:c=1000)",
    )
    p.add_argument(
        "--rotor-bush",
        default="I-1:c=1000",
        metavar="SPEC",
        action=_Once,
        help="rotor bush network Y, same forms (default I-1:c=1000)",
    )
    p.add_argument(
        "--method",
        choices=("exact", "polynomial", "state-space"),
        default="exact",
        action=_Once,
        help="evaluation route: exact (rational arithmetic, the default), polynomial (the batch route the "
        "optimiser uses) or state-space (Lyapunov, a second method)",
    )
    p.add_argument(
        "--json",
        action="store_true",
        help='print {"J1": .., "J3": .., "Jm": .., "J1_Wk": .., "J2": ..} in SI units (Jm and J2 in m)',
    )
    p.set_defaults(func=_cmd_indices)


# --------------------------------------------------------------------------
# --dask (iwm optimise, iwm reproduce)


def _dask_option(value: str | None) -> str | None:
    """The checked value of ``--dask`` (None if not given); a bad one is a usage error."""
    from .studies.cluster import check_dask

    if value is None:
        return None
    with _as_usage_error():
        return check_dask(value)


def _add_dask_option(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--dask",
        default=None,
        metavar="local|tcp://HOST:PORT",
        action=_Once,
        help="run the optimisations on Dask: 'local' (a LocalCluster here) or an existing scheduler's address "
        "(the cache is still written by this process)",
    )


# --------------------------------------------------------------------------
# iwm optimise STUDY


def _cmd_optimise(args: argparse.Namespace) -> int:
    from .studies import STUDIES, format_summary, result_path, run_study, summarise

    if args.study not in STUDIES:
        raise UsageError(f"unknown study {args.study!r}; known: {', '.join(STUDIES)}")
    params, road = _vehicle(args)
    inputs = dict(params=params, road=road, method=args.method, seed=args.seed, results_dir=args.results_dir)
    with _as_usage_error():
        from .book.parameters import parse_parameter

        options: dict[str, Any] | None  # None when no -o is given
        options = {}
        for item in args.option:
            key, value = parse_parameter(item)
            if key in options:
                raise UsageError(f"option {key!r} is given twice (-o {key}=...)")
            options[key] = value
        options = options or None
        path = result_path(args.study, args.profile, options=options, **inputs)
        check_jobs(args.jobs)
        from .studies.cluster import dask_from_env

        dask = _dask_option(args.dask) if args.dask is not None else dask_from_env()
    args._results_dir = args.results_dir
    started = time.perf_counter()
    records = run_study(
        args.study,
        args.profile,
        params=params,
        road=road,
        method=args.method,
        seed=args.seed,
        n_jobs=args.jobs,
        results_dir=args.results_dir,
        progress=not args.no_progress,
        options=options,
        dask=dask,
    )
    print(
        f"study {args.study} ({args.profile} profile, method {args.method or 'fast'}): {len(records)} records -> {path}"
        f" in {time.perf_counter() - started:.1f} s"
    )
    rows = summarise(args.study, records)
    if not rows:
        print(f"no feasible optimum: every design tried breaks a constraint ({len(records)} records)")
        return 0
    print(format_summary(rows))
    return 0


def _setup_optimise(sub: argparse._SubParsersAction) -> None:
    from .studies import PROFILES, STUDIES

    p = sub.add_parser(
        "optimise",
        help=_SUMMARIES["optimise"],
        description="Run (or resume from the cache) one optimisation study and print its best results. "
        f"Studies: {', '.join(STUDIES)}.",
    )
    p.add_argument("study", metavar="STUDY", help=f"one of: {', '.join(STUDIES)}")
    p.add_argument("--profile", choices=PROFILES, default="quick", action=_Once, help="budgets (default quick)")
    from .optimise.problem import METHODS

    p.add_argument("--method", choices=METHODS, default=None, action=_Once, help="optimiser (default fast)")
    p.add_argument("--seed", type=int, default=0, action=_Once, help="random seed (default 0)")
    p.add_argument("--jobs", type=int, default=None, action=_Once, help="parallel workers (default: all CPUs)")
    _add_dask_option(p)
    p.add_argument(
        "--results-dir", default="results", action=_Once, help="where results and the cache go (default results)"
    )
    p.add_argument(
        "--option",
        "-o",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="an option of the study (repeatable; VALUE read as YAML), e.g. for sensitivity: "
        "-o elements=[k,c] -o span=0.3 -o grid=11",
    )
    _add_vehicle_options(p, with_model=False)
    p.add_argument("--no-progress", action="store_true", help="no progress bars")
    p.set_defaults(func=_cmd_optimise)


# --------------------------------------------------------------------------
# iwm results


def _cmd_results(args: argparse.Namespace) -> int:
    from .studies import list_runs

    folder = Path(args.results_dir)
    if folder.exists() and not folder.is_dir():
        raise UsageError(f"--results-dir {args.results_dir} is not a directory")
    runs = [run for run in list_runs(args.results_dir) if args.study in (None, run.study)]
    if not runs:
        print(f"no stored study runs in {args.results_dir}")
        return 0
    for run in runs:
        print(run.describe())
    return 0


def _setup_results(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("results", help=_SUMMARIES["results"], description="List the stored study runs.")
    p.add_argument("--results-dir", default="results", action=_Once, help="results directory (default results)")
    p.add_argument("--study", default=None, action=_Once, help="only this study")
    p.set_defaults(func=_cmd_results)


# --------------------------------------------------------------------------
# iwm export-explorer


def _cmd_export_explorer(args: argparse.Namespace) -> int:
    from .book.live_explorer import export_explorer

    params, road = _vehicle(args)
    with _as_usage_error():
        path = export_explorer(args.output, params=params, road=road)
    print(f"live explorer data written: {path} (and its scripts beside it)")
    return 0


def _setup_export_explorer(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "export-explorer",
        help=_SUMMARIES["export-explorer"],
        description="Write the data of the book's live explorer page for a vehicle and road.",
    )
    p.add_argument("output", metavar="OUT.json", help="the JSON file; the data script and the bundle go beside it")
    _add_vehicle_options(p, with_model=False)
    p.set_defaults(func=_cmd_export_explorer)


# --------------------------------------------------------------------------
# iwm reproduce


def _cmd_reproduce(args: argparse.Namespace) -> int:
    from .book.chapters import project_root
    from .book.parameters import parse_parameter
    from .book.pipeline import BookBuildFailed, ChapterFailed, InputError, reproduce

    parameters = {}
    with _as_usage_error():
        for item in args.parameter:
            key, value = parse_parameter(item)
            if key in parameters:
                raise UsageError(f"parameter {key!r} is given twice")
            parameters[key] = value
        root = project_root()
    args._results_dir = args.results_dir or root / "results"
    if args.jobs is not None:
        with _as_usage_error():
            check_jobs(args.jobs)
    dask = _dask_option(args.dask)
    with contextlib.ExitStack() as stack:
        if dask is not None:
            stack.enter_context(_dask_environment(dask))
        try:
            reproduce(
                profile=args.profile,
                only=args.only,
                parameters=parameters,
                build=not args.no_build,
                results_dir=args.results_dir,
                book_dir=args.book_dir,
                root=root,
                jobs=args.jobs,
                edition=args.edition,
            )
        except InputError as exc:
            raise UsageError(str(exc)) from None
        except (ChapterFailed, BookBuildFailed) as exc:
            raise Failure(str(exc)) from None
    return 0


@contextlib.contextmanager
def _dask_environment(dask: str) -> Iterator[None]:
    """Set ``IWM_DASK`` for the notebooks; ``local`` starts one LocalCluster that every chapter shares."""
    import os

    from .studies.cluster import DASK_ENV, dask_client

    address = dask
    if dask == "local":
        address = dask_client("local").scheduler.address  # tcp://127.0.0.1:PORT, reachable from the kernels
    old = os.environ.get(DASK_ENV)
    os.environ[DASK_ENV] = address
    try:
        yield
    finally:
        if old is None:
            os.environ.pop(DASK_ENV, None)
        else:
            os.environ[DASK_ENV] = old


def _setup_reproduce(sub: argparse._SubParsersAction) -> None:
    from .book.chapters import CHAPTERS
    from .book.run import PROFILES

    p = sub.add_parser(
        "reproduce",
        help=_SUMMARIES["reproduce"],
        description="Run the book's notebooks with papermill in dependency order and build the book with Jupyter Book.",
    )
    p.add_argument(
        "--profile", choices=PROFILES, default="full", action=_Once, help="optimisation profile (default full)"
    )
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
    p.add_argument(
        "--edition",
        choices=("readers", "students"),
        default="readers",
        action=_Once,
        help="readers (default: solutions folded) or students (every exercise, no solution, into "
        "_build/html-students; only chapters never executed are run unless --only is given)",
    )
    p.add_argument(
        "--jobs",
        type=int,
        default=None,
        action=_Once,
        help="chapters executed side by side (default: the CPU count, at most 2)",
    )
    _add_dask_option(p)
    p.add_argument("--results-dir", default=None, metavar="DIR", action=_Once, help="study results (default results/)")
    p.add_argument(
        "--book-dir",
        default=None,
        metavar="DIR",
        action=_Once,
        help="build the book in DIR (sources copied there) instead of the project root",
    )
    p.set_defaults(func=_cmd_reproduce)


# --------------------------------------------------------------------------
# iwm numbers check | update


def _numbers_paths(args: argparse.Namespace) -> tuple[Path, Path]:
    from .book.chapters import project_root
    from .book.pipeline import NUMBERS_FILE

    root = None
    if not args.expected or not args.built:  # as below: an empty FILE (--expected "") means the default too
        with _as_usage_error():
            root = project_root()
    expected = Path(args.expected) if args.expected else cast(Path, root) / "book" / "numbers.expected.json"
    built = Path(args.built) if args.built else cast(Path, root) / NUMBERS_FILE
    return expected, built


def _cmd_numbers(args: argparse.Namespace) -> int:
    from .book import numbers

    expected_path, built_path = _numbers_paths(args)
    with _as_usage_error():
        built = numbers.read_numbers(built_path)
        if args.action == "update":
            old = numbers.read_numbers(expected_path) if expected_path.exists() else None
            numbers.write_numbers(built, expected_path)
            if old is None:
                print(f"{expected_path}: written, {len(built['numbers'])} numbers ({built.get('profile')} profile)")
                return 0
            diff = numbers.compare(old, built)
            moved = len(diff.failures) + len(diff.improved) + len(diff.changed)
            print(f"{expected_path}: rewritten, {len(built['numbers'])} numbers, {moved} differ from the previous file")
            for line in diff.failures + diff.improved + diff.changed:
                print(f"  {line}")
            return 0
        expected = numbers.read_numbers(expected_path)
    result = numbers.compare(expected, built)
    for line in result.improved + result.changed:
        print(f"note: {line}")
    for line in result.failures:
        print(f"FAIL: {line}")
    verdict = "ok" if result.ok else f"{len(result.failures)} failed"
    print(
        f"numbers: {len(built['numbers'])} built, {result.checked} compared with {expected_path}: {verdict}"
        f" ({len(result.improved)} better optima, {len(result.changed)} moved with them)"
    )
    return 0 if result.ok else 1


def _setup_numbers(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "numbers",
        help=_SUMMARIES["numbers"],
        description="check: compare _build/numbers.json (written by make book) with the expected numbers; exit 1 "
        "and list each number outside its tolerance. update: rewrite the expected file from the build.",
    )
    p.add_argument("action", choices=("check", "update"))
    p.add_argument("--expected", default=None, metavar="FILE", action=_Once, help="default book/numbers.expected.json")
    p.add_argument("--built", default=None, metavar="FILE", action=_Once, help="default _build/numbers.json")
    p.set_defaults(func=_cmd_numbers)


# --------------------------------------------------------------------------
# entry point

_COMMANDS = (
    _setup_indices,
    _setup_optimise,
    _setup_results,
    _setup_export_explorer,
    _setup_reproduce,
    _setup_numbers,
)


#: One line per command, for ``iwm --help`` (the commands not run are not built: see :func:`build_parser`).
_SUMMARIES: dict[str, str] = {
    "indices": "evaluate J1, J3 and Jm of one design",
    "optimise": "run one of the paper's optimisation studies",
    "results": "list the stored study runs",
    "export-explorer": "write the live explorer's data (vehicle polynomials, layouts, benchmark) as JSON and scripts",
    "reproduce": "run the notebooks (papermill) and build the book",
    "numbers": "check the book's glued numbers against book/numbers.expected.json, or update that file",
}


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line, ``iwm: error: ...`` (exit status 2), like every other."""

    def error(self, message: str):
        self.exit(2, f"iwm: error: {message} (see {self.prog} -h)\n")


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The ``iwm`` argument parser.

    Parameters
    ----------
    command : str, optional
        Build only this sub-command in full (the others are listed by name),
        so that a command imports only what it needs; every one by default.
    """
    parser = _Parser(prog="iwm", description="Inerter-integrated absorbers for an in-wheel motor.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for name, setup in zip(_SUMMARIES, _COMMANDS):
        if command is None or command == name:
            setup(sub)
        else:
            sub.add_parser(name, help=_SUMMARIES[name], add_help=False)
    return parser


def _command_of(argv: Sequence[str]) -> str | None:
    """The sub-command named in ``argv`` (None if there is none or it is unknown: build them all)."""
    for item in argv:
        if not item.startswith("-"):
            return item if item in _SUMMARIES else None
    return None


def _show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    print(f"iwm: warning: {message}", file=sys.stderr)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``iwm`` console script; returns the exit status."""
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = build_parser(_command_of(argv))
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse has printed its one line (or the help)
        return int(exc.code or 0)
    try:
        with warnings.catch_warnings():
            warnings.showwarning = _show_warning
            return int(args.func(args) or 0)
    except UsageError as exc:
        print(f"iwm: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:  # a path that cannot be used: not a bug
        where = f": {exc.filename}" if exc.filename else ""
        print(f"iwm: error: {exc.strerror or exc}{where}", file=sys.stderr)
        return 2
    except Failure as exc:
        print(f"iwm: error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt as exc:
        # release the interrupted frames now, quietly: a parallel stage's abandoned result
        # generator would otherwise warn (joblib: "tasks ... have been cancelled") after the line below
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            traceback.clear_frames(exc.__traceback__)
            gc.collect()
        results_dir = getattr(args, "_results_dir", None)
        cached = f"; {_cached_count(results_dir)} results cached, rerun to resume" if results_dir else ""
        print(f"iwm: interrupted{cached}", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())

"""Wall time of every study of a profile, and optimiser throughput.

Run on demand: ``python benchmarks/bench_studies.py`` (full profile, a fresh
temporary results directory, all CPUs). Prints one JSON object:
``studies`` (per study: wall time, records, optimisations computed,
evaluations, evaluations per second of optimiser time), ``total_wall_s``,
``evaluations``, ``evaluations_per_s`` (total evaluations / total wall time
of the optimisations computed in this run) and the machine's CPU count.
Each study also lists its summary rows (``summary``: label, case, index,
value [SI], change_percent [%]), the headline optima.
Target for the full profile of the paper's six studies on a 2-core
machine: at most 3 minutes (``--studies`` adds those beyond the paper).

``--results-dir results`` keeps the results (and reuses what is already
cached there, which then is not re-timed). ``--output FILE`` also writes the
JSON object to FILE (e.g. ``results/bench/studies-full-fast.json``, which
``book/reproducibility.md`` shows through its notebook's table); ``--dask
ADDRESS`` runs the optimisations on Dask (see ``iwm optimise --dask``).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from iwmlib.book.provenance import git_state, package_versions  # noqa: E402
from iwmlib.studies import PAPER_STUDIES, PROFILES, format_summary, run_study, summarise  # noqa: E402


def _cached_keys(results_dir: Path) -> set[str]:
    cache = results_dir / "cache"
    return {p.stem for p in cache.glob("*.json")} if cache.is_dir() else set()


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--profile", choices=PROFILES, default="full")
    parser.add_argument("--method", choices=("fast", "paper"), default="fast")
    parser.add_argument("--jobs", type=int, default=None, help="parallel workers (default: all CPUs)")
    parser.add_argument("--results-dir", default=None, help="keep results here (default: a fresh temporary directory)")
    parser.add_argument(
        "--studies",
        default=",".join(PAPER_STUDIES),
        help="comma-separated studies (default: the paper's six; the studies beyond the paper also run if named)",
    )
    parser.add_argument("--summary", action="store_true", help="also print each study's summary table (to stderr)")
    parser.add_argument("--output", default=None, help="also write the JSON report to this file")
    parser.add_argument("--dask", default=None, help="run on Dask: 'local' or tcp://HOST:PORT")
    args = parser.parse_args(argv)
    names = [n.strip() for n in args.studies.split(",") if n.strip()]

    with tempfile.TemporaryDirectory(prefix="iwm-bench-") as tmp:
        results_dir = Path(args.results_dir) if args.results_dir else Path(tmp)
        report: dict = {
            "profile": args.profile,
            "method": args.method,
            "cpus": os.cpu_count(),
            "measured": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
            **git_state(Path(__file__).resolve().parent.parent),
            "versions": package_versions(),
            "load_average_at_start": list(os.getloadavg()),
            "dask": args.dask,
            "studies": {},
        }
        started = time.perf_counter()
        for name in names:
            before = _cached_keys(results_dir)
            t0 = time.perf_counter()
            records = run_study(
                name,
                args.profile,
                method=args.method,
                n_jobs=args.jobs,
                results_dir=results_dir,
                progress=False,
                dask=args.dask,
            )
            wall = time.perf_counter() - t0
            new = _cached_keys(results_dir) - before
            computed = {}
            for directory in (results_dir / "cache",):
                for key in new:
                    with open(directory / f"{key}.json", encoding="utf-8") as handle:
                        computed[key] = json.load(handle)
            evaluations = sum(rec["evaluations"] for rec in computed.values())
            cpu = sum(rec["wall_time_s"] for rec in computed.values())
            report["studies"][name] = {
                "wall_s": round(wall, 2),
                "records": len(records),
                "optimisations_computed": len(computed),
                "evaluations": evaluations,
                "optimiser_time_s": round(cpu, 2),
                "evaluations_per_optimiser_s": round(evaluations / cpu) if cpu else None,
                "summary": [
                    {key: row[key] for key in ("label", "case", "index", "value", "change_percent")}
                    for row in summarise(name, records)
                ],
            }
            if args.summary:
                print(f"== {name}\n{format_summary(summarise(name, records))}", file=sys.stderr, flush=True)
        total = time.perf_counter() - started
        evaluations = sum(s["evaluations"] for s in report["studies"].values())
        report.update(
            total_wall_s=round(total, 2),
            total_wall_min=round(total / 60, 2),
            evaluations=evaluations,
            evaluations_per_s=round(evaluations / total) if total else None,
            results_dir=str(results_dir) if args.results_dir else None,
        )
    text = json.dumps(report, indent=1)
    print(text)
    if args.output:
        out = Path(args.output)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(text + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())

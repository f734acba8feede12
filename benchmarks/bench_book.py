"""Wall time of the main job: the whole book at the full profile, from no results.

Run on demand: ``python benchmarks/bench_book.py`` (what ``make book`` runs,
``iwm reproduce --profile full``, but into a fresh temporary results and book
directory, so nothing of the project's own build is touched or reused).
Prints one JSON object: ``total_s``, the wall time of each study computed
before the chapters (``studies``; the phase until the last one,
``studies_phase_s``, with the chapters that read no study beside it), of
each chapter (``chapters``, two run side by side; the phase after the
studies, ``chapters_phase_s``) and of the Jupyter Book build (``build_s``), the load average
before and after, the CPU count, commit and versions. ``--output FILE`` also
writes it (``benchmarks/results/book-full.json``). The target of the main job
is at most 300 s on a 2-core machine once ``.venv`` exists.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from iwmlib.book.pipeline import reproduce  # noqa: E402
from iwmlib.book.provenance import git_state, package_versions  # noqa: E402

_STUDY = re.compile(r"study (\w+): (\d+) records in ([\d.]+) s")
_CHAPTER = re.compile(r"(\d\d_\w+): done in ([\d.]+) s")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--profile", choices=("quick", "full"), default="full")
    parser.add_argument("--output", default=None, help="also write the JSON report to this file")
    args = parser.parse_args(argv)
    lines: list[tuple[float, str]] = []
    started = time.perf_counter()

    def log(message: str) -> None:
        lines.append((time.perf_counter() - started, message))
        print(message, file=sys.stderr, flush=True)

    load_before = os.getloadavg()
    with tempfile.TemporaryDirectory(prefix="iwm-bench-book-") as tmp:
        reproduce(args.profile, results_dir=Path(tmp) / "results", book_dir=Path(tmp) / "book", root=ROOT, log=log)
    total = time.perf_counter() - started
    studies = {m[1]: {"records": int(m[2]), "wall_s": float(m[3])} for _, line in lines if (m := _STUDY.search(line))}
    chapters = {m[1]: float(m[2]) for _, line in lines if (m := _CHAPTER.search(line))}
    marks = {name: at for at, line in lines for name in ("' edition: ", "book built") if name in line}
    report = {
        "benchmark": "bench_book",
        "profile": args.profile,
        "total_s": total,
        # the chapters that read no study run beside the studies: the phase ends with the last study's line
        "studies_phase_s": max((at for at, line in lines if _STUDY.search(line)), default=total),
        "chapters_phase_s": marks.get("' edition: ", total)
        - max((at for at, line in lines if _STUDY.search(line)), default=total),
        "studies": studies,
        "chapters": chapters,
        "build_s": marks.get("book built", total) - marks.get("' edition: ", total),
        "load_average_before": load_before,
        "load_average_after": os.getloadavg(),
        "cpus": os.cpu_count(),
        "date": time.strftime("%Y-%m-%d %H:%M:%S %Z"),
        "git": git_state(ROOT),
        "versions": package_versions(),
    }
    text = json.dumps(report, indent=1)
    print(text)
    if args.output:
        Path(args.output).write_text(text + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())

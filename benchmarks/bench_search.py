"""Cost of one evaluation of the search, and how much of it is compiled work.

Run on demand: ``python benchmarks/bench_search.py``. Prints one JSON object
with, for batches of 1 point (an SLSQP line-search value), 2 n points (a
central-difference gradient) and 15 n points (a differential-evolution
population of the refine budget), n the number of searched variables, of a
problem of the ``all`` study (III-7 in all three locations, J1 minimised
with J3 and Jm held at the default design's):

- ``evaluate_us``: one ``_Search.evaluate`` call [us] (log10 points to
  objective and constraint values, as the optimisers call it);
- ``kernels_us``: the compiled loops alone for the same designs [us]
  (the Routh test, the H2 solve, the Jm sum; measured in this run on the
  coefficients the batch route formed);
- ``kernel_share``: their ratio, the part of an evaluation that is not
  Python and numpy calls around them;
- ``numpy_steps_us``: the same evaluation with the steps after the map
  product done by numpy calls around the loops, as before
  :func:`iwmlib.indices.kernels.search_indices` (the baseline, measured in
  this run; the same bits), and ``speedup``: its ratio to ``evaluate_us``.

Each time is the best of 7 repeats of a loop, in one process with one BLAS
thread, with the machine's load average; ``--output FILE`` also writes the
report (``benchmarks/results/search.json``). What it guides: a single design's
evaluation is mostly the Python around the kernels, which the SLSQP polish
pays at every line-search point; a population's, the kernels.
"""

from __future__ import annotations

import argparse
import json
import os
import time
import timeit
from pathlib import Path

import numpy as np
from threadpoolctl import threadpool_limits

from iwmlib.book.provenance import git_state
from iwmlib.indices.batch import _kernels, h2_squared, routh_stable
from iwmlib.optimise import Problem, _Search


def _best_us(func, number: int) -> float:
    return min(timeit.repeat(func, number=number, repeat=7)) / number * 1e6


def measure(seed: int = 0) -> dict:
    """The report of this benchmark (see the module docstring)."""
    problem = Problem("J1", {"strut": "III-7", "stator_bush": "III-7", "rotor_bush": "III-7"})
    search = _Search(problem)
    evaluator = search.evaluator
    baseline = _Search(problem)
    baseline.evaluator._fused_inputs = lambda columns: None  # the numpy steps (BatchEvaluator._rejecting_chunk)
    rng = np.random.default_rng(seed)
    low, high = search.bounds[:, 0], search.bounds[:, 1]
    sizes = {"single": 1, "gradient": 2 * search.dim, "population": 15 * search.dim}
    out = {}
    for label, size in sizes.items():
        X = low + rng.random((size, search.dim)) * (high - low)
        values = search.element_values(X)
        by_slot, count = evaluator._values_by_slot(values)
        polys = evaluator._polynomials(by_slot, count)
        den = polys["den"]
        n = den.shape[1] - 1
        num = np.zeros((count, 2, n))
        for i, name in enumerate(("acceleration", "tyre_force")):
            c = polys[name][:, :n]
            num[:, i, : c.shape[-1]] = c
        gap = polys["gap"]
        number = max(20, 2000 // size)

        def kernels(num=num, den=den, gap=gap):
            routh_stable(den)
            h2_squared(num, den)
            evaluator._jm(gap, den)

        fast, slow = search.evaluate(X), baseline.evaluate(X)
        if not all(np.array_equal(a, b) for a, b in zip(fast, slow)):
            raise AssertionError("the compiled steps and the numpy steps disagree")
        evaluate_us = _best_us(lambda X=X: search.evaluate(X), number)
        kernels_us = _best_us(kernels, number)
        numpy_us = _best_us(lambda X=X: baseline.evaluate(X), number)
        out[label] = {
            "points": size,
            "evaluate_us": round(evaluate_us, 1),
            "kernels_us": round(kernels_us, 1),
            "kernel_share": round(kernels_us / evaluate_us, 3),
            "numpy_steps_us": round(numpy_us, 1),
            "speedup": round(numpy_us / evaluate_us, 2),
        }
    return {
        "benchmark": "bench_search",
        "problem": {"objective": problem.objective, "layouts": problem.layouts, "variables": search.dim},
        "batches": out,
        "load_average": list(os.getloadavg()),
        "date": time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime()),
        "git": git_state(Path(__file__).resolve().parent.parent),
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=0, help="seed of the random points (default 0)")
    parser.add_argument("--output", default=None, help="also write the JSON report to this file")
    args = parser.parse_args(argv)
    _kernels()  # compiled (or loaded from Numba's cache) before anything is timed
    with threadpool_limits(1):
        report = measure(args.seed)
    text = json.dumps(report, indent=1)
    print(text)
    if args.output:
        with open(args.output, "w", encoding="utf-8") as handle:
            handle.write(text + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

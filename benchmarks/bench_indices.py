"""Throughput of J1 + J3 + Jm evaluation: the batch path against a baseline.

Run on demand (``make bench`` or ``python benchmarks/bench_indices.py``);
prints one JSON line with ``designs_per_s`` (the batch path as the
optimiser's search uses it, ``BatchEvaluator(fallback="reject")``),
``exact_designs_per_s`` (the default ``fallback="exact"``, which decides
and solves the designs the float route cannot certify in rational
arithmetic and checks coefficient rounding), ``baseline_designs_per_s``,
the speedups and ``max_relative_difference`` (batch path against the
baseline, over the designs both evaluate). All are measured in this run,
in one process with one BLAS thread, on random inerter designs in all three
locations (layouts drawn from III-2 ... III-7, element values log-uniform
over the optimiser's bounds), with the load average of the machine.

Baseline, per design: the state-space realisation, a dense
``numpy.linalg.solve`` of (j w I - A) x = B over the 1571-point Jm grid,
and ``scipy.linalg.solve_continuous_lyapunov`` for J1 and J3.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import time
import warnings

import numpy as np
import scipy.linalg
from threadpoolctl import threadpool_limits

from iwmlib import Design, Road, absorber, iwm_model, jm_grid, state_space
from iwmlib.indices.batch import BatchEvaluator

LAYOUTS = ["III-2", "III-3", "III-4", "III-5", "III-6", "III-7"]
BOUNDS = {"k": (3.0, 7.0), "c": (2.0, 5.0), "b": (0.0, 4.0)}  # log10 [N/m], [N s/m], [kg]


def random_problems(n_layout_sets: int, n_designs: int, seed: int, fallback: str = "exact"):
    rng = np.random.default_rng(seed)
    for _ in range(n_layout_sets):
        layouts = dict(zip(("strut", "stator_bush", "rotor_bush"), rng.choice(LAYOUTS, 3)))
        ev = BatchEvaluator(layouts=layouts, fallback=fallback)
        cols = [10 ** rng.uniform(*BOUNDS[name[-1]], n_designs) for name in ev.parameter_names]
        yield ev, np.column_stack(cols)


def baseline_indices(design: Design, road: Road, omega: np.ndarray) -> tuple[float, float, float]:
    ss = state_space(iwm_model(), design)
    n = ss.A.shape[0]
    lhs = 1j * omega[:, None, None] * np.eye(n) - ss.A
    x = np.linalg.solve(lhs, np.broadcast_to(ss.B.astype(complex), (len(omega), n, 1)))[..., 0]
    gap = x @ ss.row("gap")
    Jm = math.sqrt(2 * math.pi * road.speed * road.kappa * 0.1 * float(np.sum(np.abs(gap) ** 2)))
    P = scipy.linalg.solve_continuous_lyapunov(ss.A, -ss.B @ ss.B.T)
    J1 = road.h2_scale * math.sqrt(ss.row("acceleration") @ P @ ss.row("acceleration"))
    J3 = road.h2_scale * math.sqrt(ss.row("tyre_force") @ P @ ss.row("tyre_force"))
    return J1, J3, Jm


def design_of(ev: BatchEvaluator, row: np.ndarray) -> Design:
    by_slot: dict[str, dict[str, float]] = {}
    for value, name in zip(row, ev.parameter_names):
        slot, sym = name.split(".")
        by_slot.setdefault(slot, {})[sym] = float(value)
    return Design(**{slot: absorber(ev.layout_names[slot], **vals) for slot, vals in by_slot.items()})


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--designs", type=int, default=4000, help="designs per layout set (batch path)")
    parser.add_argument("--baseline-designs", type=int, default=60, help="designs per layout set (baseline)")
    parser.add_argument("--layout-sets", type=int, default=5)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    road = Road()
    omega = jm_grid()
    warnings.simplefilter("ignore", RuntimeWarning)  # unstable and ill-conditioned designs are expected
    load_before = os.getloadavg()[0]
    with threadpool_limits(1):
        timings = {}
        results = {}
        for fallback in ("reject", "exact"):
            problems = list(random_problems(args.layout_sets, args.designs, args.seed, fallback))
            for ev, X in problems:  # warm-up: exact precomputation, caches
                ev(X[:8])
            start = time.perf_counter()
            results[fallback] = [ev(X) for ev, X in problems]
            timings[fallback] = time.perf_counter() - start
        fast_count = sum(len(X) for _, X in problems)

        start = time.perf_counter()
        max_rel = {"reject": 0.0, "exact": 0.0}
        base_count = 0
        for k, (ev, X) in enumerate(problems):
            for i in range(args.baseline_designs):
                J1, J3, Jm = baseline_indices(design_of(ev, X[i]), road, omega)
                base_count += 1
                for fallback, res in results.items():
                    r = res[k]
                    if not all(math.isfinite(v) for v in (r.J1[i], r.J3[i], r.Jm[i], J1, J3, Jm)):
                        continue
                    diff = max(abs(r.J1[i] / J1 - 1), abs(r.J3[i] / J3 - 1), abs(r.Jm[i] / Jm - 1))
                    max_rel[fallback] = max(max_rel[fallback], diff)
        base_time = time.perf_counter() - start
    fast = fast_count / timings["reject"]
    exact = fast_count / timings["exact"]
    base = base_count / base_time
    rejected = sum(int(r.uncertified.sum()) for r in results["reject"])
    print(
        json.dumps(
            {
                "designs_per_s": round(fast, 1),
                "exact_designs_per_s": round(exact, 1),
                "baseline_designs_per_s": round(base, 1),
                "speedup": round(fast / base, 1),
                "exact_speedup": round(exact / base, 1),
                "designs": fast_count,
                "rejected_uncertified": rejected,
                "baseline_designs": base_count,
                "max_relative_difference": max_rel["reject"],
                "exact_max_relative_difference": max_rel["exact"],
                "blas_threads": 1,
                "load_average": [round(load_before, 2), round(os.getloadavg()[0], 2)],
            }
        )
    )


if __name__ == "__main__":
    main()

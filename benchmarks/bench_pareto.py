"""Pareto fronts: the epsilon-constraint method of the ``pareto`` study against NSGA-II.

Run on demand (``python benchmarks/bench_pareto.py``, after the ``pareto``
study of the chosen profile is in ``--results-dir``, or it is computed).
For each chosen front it takes the study's epsilon-constraint records
(their evaluations and optimiser time are recorded in them) and runs
pymoo's NSGA-II on the same problem (the same variables and bounds, both
indices of the front minimised, the third index held at its default) with
the same number of evaluations. The final NSGA-II population's
nondominated members are re-evaluated with :func:`iwmlib.evaluate` and
only those that hold the third index count. Prints one JSON object: per
front, for each method, the verified nondominated points, the hypervolume
of the improvements (in %, against a reference point just beyond the worst
end of both fronts; larger is better) and the time.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import warnings
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from iwmlib import evaluate  # noqa: E402
from iwmlib.optimise import Problem, _design_of, _Search  # noqa: E402
from iwmlib.studies import load_study, run_study  # noqa: E402
from iwmlib.studies.catalogue import PARETO_FREE  # noqa: E402
from iwmlib.studies.records import PARETO_FRONTS, nondominated, optimised_slots  # noqa: E402


def _improvements(points: np.ndarray, defaults: tuple[float, float]) -> np.ndarray:
    return 100.0 * (points / np.asarray(defaults) - 1.0)


def _hypervolume(points: np.ndarray, reference: np.ndarray) -> float:
    from pymoo.indicators.hv import HV

    inside = np.all(points < reference, axis=1)
    return float(HV(ref_point=reference)(points[inside])) if inside.any() else 0.0


def _nsga2(problem: Problem, y: str, held: str, evaluations: int, population: int, seed: int):
    """NSGA-II on (x, y) with ``held`` at its default; returns verified (x, y) points and the time [s]."""
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.core.problem import Problem as PymooProblem
    from pymoo.optimize import minimize

    search = _Search(problem)
    x = problem.objective
    bounds = search.bounds

    class Front(PymooProblem):
        def __init__(self):
            super().__init__(n_var=len(bounds), n_obj=2, n_ieq_constr=1, xl=bounds[:, 0], xu=bounds[:, 1])

        def _evaluate(self, X, out, *args, **kwargs):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", RuntimeWarning)
                res = search.evaluator(search.element_values(X))
            values = {"J1": res.J1, "J3": res.J3, "Jm": res.Jm}
            with np.errstate(all="ignore"):
                f = np.column_stack([np.log10(values[i] / search.default[i]) for i in (x, y)])
                g = np.log10(values[held] / search.default[held])[:, None]
            out["F"] = np.where(np.isfinite(f), f, 1e3)
            out["G"] = np.where(np.isfinite(g), g, 1e3)

    generations = max(1, evaluations // population)
    start = time.perf_counter()
    result = minimize(Front(), NSGA2(pop_size=population), ("n_gen", generations), seed=seed, verbose=False)
    elapsed = time.perf_counter() - start
    verified = []
    for row in np.atleast_2d(result.X):
        design = _design_of(search, row)
        ind = evaluate(design, problem.model(), problem.road)
        if getattr(ind, held) <= search.default[held]:
            verified.append((getattr(ind, x), getattr(ind, y)))
    return np.array(verified).reshape(-1, 2), elapsed, generations * population, search.default


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--profile", default="full")
    parser.add_argument("--results-dir", default="results")
    parser.add_argument("--fronts", default="J1-Jm,J3-Jm,J1-J3")
    parser.add_argument("--design-set", default="all parameters")
    parser.add_argument("--population", type=int, default=100)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    try:
        records = load_study("pareto", args.profile, results_dir=args.results_dir)
    except FileNotFoundError:
        records = run_study("pareto", args.profile, results_dir=args.results_dir, progress=False)
    report = {"profile": args.profile, "design_set": args.design_set, "population": args.population, "fronts": {}}
    for front in [f.strip() for f in args.fronts.split(",") if f.strip()]:
        x, y, held = PARETO_FRONTS[front]
        recs = [r for r in records if r.get("front") == front and r.get("design_set") == args.design_set]
        computed = [r for r in recs if r.get("end") != "source"]
        evaluations = int(sum(r["evaluations"] for r in computed))
        eps_time = float(sum(r["wall_time_s"] for r in computed))
        good = [r for r in recs if r["feasible"] and r["fallback"] is None]
        eps_points = np.array([(r[x], r[y]) for r in good]).reshape(-1, 2)
        eps_points = eps_points[nondominated(eps_points)] if len(eps_points) else eps_points
        source = good[0]
        lay = {slot: source[slot]["layout"] for slot in optimised_slots(source)}
        problem = Problem(x, lay, 0.0, limit_factors={y: PARETO_FREE})
        nsga, nsga_time, nsga_evals, default = _nsga2(problem, y, held, evaluations, args.population, args.seed)
        nsga = nsga[nondominated(nsga)] if len(nsga) else nsga
        defaults = (default[x], default[y])
        eps_imp, nsga_imp = _improvements(eps_points, defaults), _improvements(nsga, defaults)
        both = np.vstack([eps_imp, nsga_imp])
        reference = both.max(axis=0) + 0.01 * np.ptp(both, axis=0) + 1e-9
        report["fronts"][front] = {
            "layouts": lay,
            "epsilon_constraint": {
                "nondominated": len(eps_points),
                "hypervolume": _hypervolume(eps_imp, reference),
                "evaluations": evaluations,
                "optimiser_time_s": round(eps_time, 2),
                "range_percent": {
                    x: [float(eps_imp[:, 0].min()), float(eps_imp[:, 0].max())],
                    y: [float(eps_imp[:, 1].min()), float(eps_imp[:, 1].max())],
                },
            },
            "nsga2": {
                "nondominated_verified": len(nsga),
                "hypervolume": _hypervolume(nsga_imp, reference) if len(nsga) else 0.0,
                "evaluations": nsga_evals,
                "time_s": round(nsga_time, 2),
                "range_percent": {
                    x: [float(nsga_imp[:, 0].min()), float(nsga_imp[:, 0].max())],
                    y: [float(nsga_imp[:, 1].min()), float(nsga_imp[:, 1].max())],
                }
                if len(nsga)
                else None,
            },
            "reference_point_percent": reference.tolist(),
        }
        print(f"{front}: done", file=sys.stderr, flush=True)
    print(json.dumps(report, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Slider-to-redraw time of the live explorer page, measured in headless Chromium.

Run on demand (``python benchmarks/bench_live_explorer.py``; needs
/usr/bin/chromium and playwright). Prints one JSON line per layout
combination: the median, 90th percentile and maximum of the time from a
slider's ``input`` event (its ``timeStamp``, on the clock of
``performance.now()``) to the redrawn indices and plots (the page's
``data-redraw-ms``: evaluation, table and SVG updates, and a forced style
and layout), over moves of the strut damping slider, and the routes taken
(``float``, or ``exact`` for the nearly undamped designs). The page is
loaded from ``file://`` with all off-machine requests aborted.

``--agreement N`` instead evaluates N random designs (all layouts at all
three locations, element values log-uniform over the optimiser's bounds,
``--corners P``: each value at a bound with probability P) with the page's
ES modules in node, and prints the worst relative disagreement with
:func:`iwmlib.evaluate` and with exact rational H2 norms, and the designs
that disagree with iwmlib by more than 1e-10.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import subprocess
import sys
import tempfile
import warnings
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests" / "book"))  # test_live_explorer
sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))  # the helpers beside conftest.py
from live_explorer_site import CHROMIUM, CHROMIUM_ARGS, block_remote, build_site

# III-5 everywhere has degree 16 and nearly undamped k-b modes (exact fallback);
# III-2 x3 is the largest system that stays on the float route
COMBINATIONS = {
    "III-5 x3 (degree 16, exact fallback)": "?"
    + "&".join(f"{s}=III-5:k=2e4,c=1500,b=50" for s in ("strut", "stator_bush", "rotor_bush")),
    "III-2 x3 (degree 16, float)": "?"
    + "&".join(f"{s}=III-2:k=2e4,c=1500,b=5" for s in ("strut", "stator_bush", "rotor_bush")),
    "default (I-1 x3, degree 10)": "",
}
MOVE = """(value) => {
    const input = document.querySelector('.iwm-lx-slot[data-slot="strut"] input[data-control="c"]');
    input.value = String(value);
    input.dispatchEvent(new Event("input", {bubbles: true}));
    const root = document.getElementById("iwm-live-explorer");
    return [Number(root.getAttribute("data-redraw-ms")), root.getAttribute("data-route")];
}"""


def measure(page, url: str, moves: int) -> dict:
    page.goto(url)
    page.wait_for_selector('#iwm-live-explorer[data-ready="true"]')
    times, routes = [], {}
    for value in np.linspace(2.0, 4.5, moves):
        ms, route = page.evaluate(MOVE, float(value))
        times.append(ms)
        routes[route] = routes.get(route, 0) + 1
    times = times[3:]  # JIT warm-up
    return {
        "median_ms": round(statistics.median(times), 2),
        "p90_ms": round(float(np.percentile(times, 90)), 2),
        "max_ms": round(max(times), 2),
        "moves": len(times),
        "routes": routes,
    }


NODE_RUNNER = """
import { createEvaluator } from "%s";
import fs from "node:fs";
const [data, designs] = [process.argv[2], process.argv[3]].map((f) => JSON.parse(fs.readFileSync(f)));
const ev = createEvaluator(data);
const out = designs.map((d) => { const r = ev.evaluate(d); return [r.J1, r.J3, r.Jm, r.Jm_H2, r.route].map(String); });
console.log(JSON.stringify(out));
"""


def agreement(count: int, corners: float, seed: int) -> int:
    """Page (ES modules in node) against iwmlib.evaluate and exact H2 norms on random designs."""
    from test_live_explorer import exact_h2_indices, python_design

    import iwmlib as iwm
    from iwmlib.book.live_explorer import explorer_data, js_sources_dir
    from iwmlib.networks import LAYOUTS, PARALLEL_SPRING_LAYOUTS, symbols
    from iwmlib.optimise import Bounds

    rng = np.random.default_rng(seed)
    names, bounds, designs = list(LAYOUTS), Bounds(), []
    for _ in range(count):
        design = {}
        for slot in iwm.SLOTS:
            layout = names[rng.integers(len(names))]
            values = {}
            for sym in symbols(LAYOUTS[layout]):
                lo, hi = (math.log10(v) for v in getattr(bounds, sym))
                u = rng.uniform()
                u = float(round(u)) if rng.uniform() < corners else u
                values[sym] = (
                    0.0 if (sym == "k" and layout in PARALLEL_SPRING_LAYOUTS) else float(10 ** (lo + u * (hi - lo)))
                )
            design[slot] = (layout, values)
        designs.append(design)
    with tempfile.TemporaryDirectory() as tmp:
        runner, data_file, designs_file = Path(tmp) / "run.mjs", Path(tmp) / "data.json", Path(tmp) / "designs.json"
        runner.write_text(NODE_RUNNER % (js_sources_dir() / "evaluate.js").as_uri(), encoding="utf-8")
        data_file.write_text(json.dumps(explorer_data()), encoding="utf-8")
        records = [{slot: {"layout": lay, **vals} for slot, (lay, vals) in d.items()} for d in designs]
        designs_file.write_text(json.dumps(records), encoding="utf-8")
        proc = subprocess.run(
            ["node", str(runner), str(data_file), str(designs_file)], capture_output=True, text=True, check=True
        )
    results = json.loads(proc.stdout)
    worst_py = worst_exact = 0.0
    routes: dict[str, int] = {}
    for design, got in zip(designs, results):
        routes[got[4]] = routes.get(got[4], 0) + 1
        py_design = python_design(design)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            want = iwm.evaluate(py_design).as_dict()
        exact = exact_h2_indices(py_design)
        rel_py = max(abs(float(g) - want[k]) / want[k] for g, k in zip(got, ("J1", "J3", "Jm", "Jm_H2")))
        rel_exact = max(abs(float(got[i]) - exact[k]) / exact[k] for i, k in ((0, "J1"), (1, "J3"), (3, "Jm_H2")))
        py_exact = max(abs(want[k] - exact[k]) / exact[k] for k in exact)
        worst_py, worst_exact = max(worst_py, rel_py), max(worst_exact, rel_exact)
        if rel_py > 1e-10:
            print(
                json.dumps(
                    {
                        "page_vs_iwmlib": rel_py,
                        "page_vs_exact": rel_exact,
                        "iwmlib_vs_exact": py_exact,
                        "route": got[4],
                        "layouts": [lay for lay, _ in design.values()],
                    }
                )
            )
    print(
        json.dumps(
            {
                "designs": count,
                "corners": corners,
                "worst_page_vs_iwmlib": worst_py,
                "worst_page_vs_exact": worst_exact,
                "routes": routes,
            }
        )
    )
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--moves", type=int, default=60, help="slider moves per combination (default 60)")
    parser.add_argument(
        "--agreement", type=int, default=0, metavar="N", help="compare N random designs in node instead"
    )
    parser.add_argument(
        "--corners", type=float, default=0.0, metavar="P", help="probability of a value at a bound (default 0)"
    )
    parser.add_argument("--seed", type=int, default=0, help="seed of the random designs (default 0)")
    args = parser.parse_args()
    if args.agreement:
        return agreement(args.agreement, args.corners, args.seed)
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as tmp, sync_playwright() as p:
        page_file = build_site(Path(tmp))
        browser = p.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
        context = browser.new_context(viewport={"width": 1200, "height": 1100})
        blocked: list[str] = []
        block_remote(context, blocked)
        page = context.new_page()
        for name, search in COMBINATIONS.items():
            print(json.dumps({"combination": name, **measure(page, page_file.as_uri() + search, args.moves)}))
        browser.close()
    if blocked:
        print(f"blocked off-machine requests: {blocked}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

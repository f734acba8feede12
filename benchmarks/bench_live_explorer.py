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
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
from live_explorer_site import CHROMIUM, CHROMIUM_ARGS, block_remote, build_site

# III-5 everywhere has degree 16 and nearly undamped k-b modes (exact fallback);
# III-2 x3 is the largest system that stays on the float route
COMBINATIONS = {
    "III-5 x3 (degree 16, exact fallback)": "?" + "&".join(f"{s}=III-5:k=2e4,c=1500,b=50" for s in ("strut", "stator_bush", "rotor_bush")),
    "III-2 x3 (degree 16, float)": "?" + "&".join(f"{s}=III-2:k=2e4,c=1500,b=5" for s in ("strut", "stator_bush", "rotor_bush")),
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
    return {"median_ms": round(statistics.median(times), 2), "p90_ms": round(float(np.percentile(times, 90)), 2),
            "max_ms": round(max(times), 2), "moves": len(times), "routes": routes}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--moves", type=int, default=60, help="slider moves per combination (default 60)")
    args = parser.parse_args()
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

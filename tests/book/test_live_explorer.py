"""The live explorer page: the indices recomputed in the browser agree with iwmlib.

The page is loaded in headless Chromium (Playwright, the Debian chromium at
/usr/bin/chromium; skipped when it is not installed) from ``file://`` and
over http from 127.0.0.1, with every request that would leave the machine
aborted and recorded. Timings are measured and printed (``-s``), not asserted.
Set ``IWM_EXPLORER_SCREENSHOT=path.png`` to keep a screenshot.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import statistics
import subprocess
import warnings
from pathlib import Path

import numpy as np
import pytest
from live_explorer_site import CHROMIUM, CHROMIUM_ARGS, ROOT, Server, block_remote, build_site, read_indices

import iwmlib as iwm
from iwmlib.book.live_explorer import BUNDLE_NAME, SCHEMA, explorer_data, export_explorer
from iwmlib.indices import BatchEvaluator
from iwmlib.indices.rational import h2_squared_exact
from iwmlib.networks import LAYOUTS, PARALLEL_SPRING_LAYOUTS, Absorber, Inerter, Parallel, Spring, symbols
from iwmlib.optimise import Bounds
from iwmlib.quantities import SLOTS

pytestmark = pytest.mark.browser

INDEX_NAMES = ("J1", "J3", "Jm", "Jm_H2", "J1_Wk", "J2")
RTOL = 1e-9
EXAMPLE = "?strut=III-4:k=2.7e4,c=2300,b=226&stator_bush=I-1:c=1000&rotor_bush=III-3:k=1.7e5,c=570,b=1.2"
# nearly undamped designs: the float route cannot certify them (iwmlib decides them exactly)
NEARLY_UNDAMPED = [
    {
        "strut": ("III-7", {"k": 100.0, "c": 1e6, "b": 0.1}),
        "stator_bush": ("III-5", {"k": 100.0, "c": 10.0, "b": 1e5}),
        "rotor_bush": ("III-5", {"k": 100.0, "c": 10.0, "b": 1e5}),
    },  # Re p ~ -2e-14 rad/s (tests/test_exact_truth.py)
    {slot: ("III-5", {"k": 2e4, "c": 1500.0, "b": 50.0}) for slot in SLOTS},  # three k-b modes at 20 rad/s
]
# corners of the optimiser's bounds on which the float routes lose up to ~1e-9
CORNERS = [
    {
        "strut": ("III-5", {"c": 1e6, "k": 1e8, "b": 1e5}),
        "stator_bush": ("III-3", {"k": 572.7495951031244, "c": 64486.71350177848, "b": 1e5}),
        "rotor_bush": ("III-3", {"k": 100.0, "c": 8447.421254983967, "b": 1e5}),
    },
    {
        "strut": ("III-8", {"k": 0.0, "c": 4305.1918305638155, "b": 0.6245439538561546}),
        "stator_bush": ("III-7", {"k": 100.0, "c": 1e6, "b": 45692.5354051839}),
        "rotor_bush": ("III-3", {"k": 9587.607160165744, "c": 31.97528066121003, "b": 4.7361550256841065}),
    },
    {
        "strut": ("III-7", {"k": 6.1e6, "c": 35.0, "b": 4.2}),
        "stator_bush": ("III-2", {"k": 2.3e7, "c": 14.0, "b": 310.0}),
        "rotor_bush": ("III-6", {"k": 7.7e2, "c": 9.1e4, "b": 1.3}),
    },
]
REPORT: dict = {}


# ---------------------------------------------------------------- designs


def spec(layout: str, values: dict, omit_parallel_spring: bool = False) -> str:
    """``LAYOUT:k=...,c=...`` with every value at full precision (repr)."""
    items = [
        f"{sym}={values[sym]!r}"
        for sym in symbols(LAYOUTS[layout])
        if not (omit_parallel_spring and sym == "k" and layout in PARALLEL_SPRING_LAYOUTS)
    ]
    return f"{layout}:{','.join(items)}"


def query(design: dict, omit_parallel_spring: bool = False) -> str:
    return "?" + "&".join(f"{slot}={spec(lay, vals, omit_parallel_spring)}" for slot, (lay, vals) in design.items())


def python_design(design: dict) -> iwm.Design:
    return iwm.Design(**{slot: iwm.absorber(lay, **vals) for slot, (lay, vals) in design.items()})


def random_designs(count: int, seed: int = 2024) -> list[dict]:
    """Designs over all layouts at all three locations, element values log-uniform over the optimiser's bounds."""
    rng = np.random.default_rng(seed)
    bounds = Bounds()
    names = list(LAYOUTS)
    designs = []
    for i in range(count):
        design = {}
        for j, slot in enumerate(SLOTS):
            layout = names[(i + 3 * j * (1 + i // len(names))) % len(names)]
            values = {}
            for sym in symbols(LAYOUTS[layout]):
                lo, hi = getattr(bounds, sym)
                fixed = sym == "k" and layout in PARALLEL_SPRING_LAYOUTS  # the parallel-spring rule
                values[sym] = 0.0 if fixed else float(10 ** rng.uniform(math.log10(lo), math.log10(hi)))
            design[slot] = (layout, values)
        designs.append(design)
    return designs


def relative(js: str, py: float) -> float:
    return abs(float(js) - py) / abs(py)


def sequential_polynomials(ev: BatchEvaluator, values) -> dict[str, np.ndarray]:
    """D and N in the browser's float arithmetic: sum over subsets of a_S times
    the slots' P or Q, multiplied one after the other (evaluate.js
    polynomials()). iwmlib forms the same sums by one matrix product, which
    rounds differently in the last bits."""
    from iwmlib import polynomials as poly
    from iwmlib.networks import rational

    by_slot, count = ev._values_by_slot(values)
    PQ = {}
    for slot in ev._polys["slots"]:  # u = s Y = P / Q of each slot (evaluate.js slotPolynomials())
        p, q = rational(ev.trees[slot], by_slot[slot]) if slot in by_slot else ev.base[slot].rational()
        P, Q = poly.cancel_common_s(np.concatenate([np.zeros(p.shape[:-1] + (1,)), p], axis=-1), np.asarray(q))
        PQ[slot] = (np.broadcast_to(P, (count, P.shape[-1])), np.broadcast_to(Q, (count, Q.shape[-1])))
    out = {}
    for name in ("den", "acceleration", "tyre_force", "gap"):
        total = None
        for subset, coeff in zip(ev._polys["subsets"], ev._polys[name]):
            term = coeff[None, :]
            for slot in ev._polys["slots"]:
                P, Q = PQ[slot]
                term = poly.mul(term, P if slot in subset else Q)
            total = term if total is None else poly.add(total, term)
        out[name] = total
    den = out["den"]
    while den.shape[-1] > 1 and not den[:, -1].any():
        den = den[:, :-1]
    out["den"] = den
    return out


def exact_h2_indices(design: iwm.Design) -> dict[str, float]:
    """J1, J3, Jm_H2 from an exact rational solve of the browser's float polynomials."""
    ev = BatchEvaluator(layouts={slot: design[slot].tree for slot in SLOTS}, with_jm_h2=True)
    polys = sequential_polynomials(ev, {slot: design[slot].values for slot in SLOTS})
    den = polys["den"][0]
    n = len(den) - 1
    h2 = h2_squared_exact([polys[name][0, :n] for name in ("acceleration", "tyre_force", "gap")], den)
    return dict(zip(("J1", "J3", "Jm_H2"), (iwm.Road().h2_scale * math.sqrt(v) for v in h2)))


# ---------------------------------------------------------------- fixtures


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    return build_site(tmp_path_factory.mktemp("live-explorer"))


@pytest.fixture(scope="module")
def browser():
    if not CHROMIUM.exists():
        pytest.skip(f"no Chromium at {CHROMIUM} (apt-get install chromium; CI installs it)")
    sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is not installed (see requirements.txt)")
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
        yield browser
        browser.close()


@pytest.fixture()
def page(browser):
    """A fresh page; fails the test if it sent a request off the machine or raised a script error."""
    context = browser.new_context(viewport={"width": 1200, "height": 1100})
    blocked: list[str] = []
    errors: list[str] = []
    block_remote(context, blocked)
    pg = context.new_page()
    pg.on("pageerror", lambda exc: errors.append(str(exc)))
    yield pg
    context.close()
    assert not blocked, f"requests that would have left the machine: {blocked}"
    assert not errors, f"script errors: {errors}"


def design_of_link(pg) -> iwm.Design:
    """The design of the page's "link to this design" (its query string, full precision)."""
    href = pg.get_attribute(".iwm-lx-link", "href")
    specs = dict(part.split("=", 1) for part in href.lstrip("?").split("&"))
    return iwm.Design(**{slot: iwm.parse_absorber_spec(text) for slot, text in specs.items()})


def open_page(pg, url: str) -> None:
    pg.goto(url)
    pg.wait_for_selector('#iwm-live-explorer[data-ready="true"]', timeout=10_000)


# ---------------------------------------------------------------- the export (no browser)


def test_export_writes_the_data_its_script_twin_and_the_bundle(tmp_path):
    path = export_explorer(tmp_path / "generated" / "explorer-data.json")
    data = json.loads(path.read_text(encoding="utf-8"))
    assert data["schema"] == SCHEMA
    assert set(data["layouts"]) == set(LAYOUTS)
    assert data["parallel_spring_layouts"] == sorted(PARALLEL_SPRING_LAYOUTS)
    assert [s["slot"] for s in data["slots"]] == list(SLOTS)
    bench = iwm.evaluate(iwm.Design()).as_dict()
    assert data["benchmark"] == pytest.approx(bench, rel=1e-15)
    assert data["jm"]["count"] == len(iwm.jm_grid())
    assert len(data["polynomials"]["den"]) == len(data["polynomials"]["subsets"]) == 2 ** len(SLOTS)
    twin = (tmp_path / "generated" / "explorer-data.js").read_text(encoding="utf-8")
    assert twin.startswith("window.IWM_EXPLORER_DATA = ") and json.loads(twin.split(" = ", 1)[1].rstrip(";\n")) == data
    bundle = (tmp_path / "generated" / BUNDLE_NAME).read_text(encoding="utf-8")
    assert "window.IWMExplorer = {" in bundle and "\nimport " not in bundle and "\nexport " not in bundle


def test_export_follows_the_vehicle_parameters():
    heavy = explorer_data(iwm.VehicleParameters(m2=500.0))
    assert heavy["vehicle"]["m2"] == 500.0
    assert heavy["benchmark"]["J1"] != explorer_data()["benchmark"]["J1"]


def test_javascript_unit_tests_pass_in_node():
    """tests/js/*.test.mjs: the ES modules themselves (node's test runner)."""
    node = shutil.which("node")
    if node is None:
        pytest.skip("node is not installed")
    proc = subprocess.run(
        [node, "--test", "tests/js/"], cwd=ROOT, capture_output=True, text=True, timeout=120, check=False
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]


# ---------------------------------------------------------------- the page against iwmlib


def test_random_designs_agree_with_iwmlib_from_file_url(site, page):
    designs = random_designs(36)
    assert {lay for d in designs for lay, _ in d.values()} == set(LAYOUTS)
    for slot in SLOTS:
        assert {d[slot][0] for d in designs} == set(LAYOUTS), slot
    worst, where, worst_exact = 0.0, None, 0.0
    routes = {}
    for i, design in enumerate(designs):
        open_page(page, site.as_uri() + query(design, omit_parallel_spring=i % 2 == 0))
        got = read_indices(page)
        route = page.get_attribute("#iwm-live-explorer", "data-route")
        routes[route] = routes.get(route, 0) + 1
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            want = iwm.evaluate(python_design(design)).as_dict()
        for key in INDEX_NAMES:
            rel = relative(got[key], want[key])
            if rel > worst:
                worst, where = rel, (key, {slot: lay for slot, (lay, _) in design.items()})
            assert rel <= RTOL, (key, design, got[key], want[key])
        exact = exact_h2_indices(python_design(design))
        worst_exact = max(worst_exact, *(relative(got[key], exact[key]) for key in exact))
    REPORT["random"] = {
        "designs": len(designs),
        "worst": worst,
        "where": where,
        "routes": routes,
        "worst_exact": worst_exact,
    }
    print(
        f"\n[live explorer] {len(designs)} random designs: worst relative disagreement with iwmlib {worst:.2e} "
        f"at {where}; "
        f"with exact rational H2 norms {worst_exact:.2e}; routes {routes}"
    )
    assert worst_exact <= 1e-12


@pytest.mark.parametrize(
    "design", NEARLY_UNDAMPED + CORNERS, ids=["undamped-1", "undamped-2", "corner-1", "corner-2", "corner-3"]
)
def test_hard_designs_are_exact_and_labelled(site, page, design):
    open_page(page, site.as_uri() + query(design))
    got = read_indices(page)
    py_design = python_design(design)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        want = iwm.evaluate(py_design).as_dict()
    exact = exact_h2_indices(py_design)
    route = page.get_attribute("#iwm-live-explorer", "data-route")
    status = page.inner_text(".iwm-lx-status")
    if design in NEARLY_UNDAMPED:
        assert route == "exact" and "Nearly undamped" in status
    rel_py = max(relative(got[key], want[key]) for key in INDEX_NAMES)
    rel_exact = max(relative(got[key], exact[key]) for key in exact)
    py_exact = max(abs(want[key] - exact[key]) / exact[key] for key in exact)
    REPORT.setdefault("hard", []).append((route, rel_py, rel_exact, py_exact))
    print(
        f"\n[live explorer] hard design ({route} route): page vs iwmlib {rel_py:.2e}, page vs exact {rel_exact:.2e}, "
        f"iwmlib vs exact {py_exact:.2e}"
    )
    assert rel_exact <= 1e-12
    # iwmlib's own float route may be up to ~1e-9 off the exact value here (it rounds w0**i);
    # the page, exact to rounding, can then be no closer to iwmlib than that
    assert rel_py <= max(RTOL, py_exact + 1e-12)


def test_unstable_design_is_labelled_not_evaluated(site, page):
    """A design with no damper at all (custom k || b networks) is not asymptotically stable."""
    open_page(page, site.as_uri())
    tree = {"type": "parallel", "children": [{"type": "spring", "symbol": "k"}, {"type": "inerter", "symbol": "b"}]}
    page.evaluate(
        """([tree, search]) => {
            const data = structuredClone(window.IWM_EXPLORER_DATA);
            data.layouts["k||b"] = {description: "k ‖ b (no damper)", tree, symbols: ["k", "b"], removable: ["k"]};
            window.IWMExplorer.mountExplorer(document.getElementById("iwm-live-explorer"), data, search);
        }""",
        [tree, "?strut=k||b:k=1e3,b=5&stator_bush=k||b:k=2e3,b=3&rotor_bush=k||b:k=4e3,b=2"],
    )
    got = read_indices(page)
    assert got == dict.fromkeys(INDEX_NAMES, "unstable")
    assert "not asymptotically stable" in page.inner_text(".iwm-lx-status")
    cells = [page.inner_text(f'[data-index="{key}"]') for key in INDEX_NAMES]
    assert cells == ["unstable"] * len(INDEX_NAMES)
    tree_py = Parallel(Spring("k"), Inerter("b"))
    undamped = [Absorber("custom", tree_py, {"k": k, "b": b}) for k, b in ((1e3, 5.0), (2e3, 3.0), (4e3, 2.0))]
    with pytest.warns(RuntimeWarning, match="not asymptotically stable"):
        want = iwm.evaluate(iwm.Design(*undamped))
    assert math.isinf(want.J1)


@pytest.mark.parametrize(
    ("search", "named"),
    [
        ("?strut=III-4:k=abc,c=2300,b=226", "'abc'"),
        ("?strut=III-9:c=1", "'III-9'"),
        ("?strut=III-4:k=2.7e4,c=2300", "'b'"),
        ("?stator_bush=I-1:c=-5", "-5"),
        ("?rotor_bush=I-1:k=5,c=1000", "'k'"),
        ("?rotor_bush=I-1:c=1e400", "finite"),
        ("?suspension=I-1:c=1", "'suspension'"),
    ],
)
def test_bad_query_value_gives_a_one_line_message_and_the_default_design(site, page, search, named):
    open_page(page, site.as_uri() + search)
    message = page.locator(".iwm-lx-message")
    assert message.is_visible()
    text = message.inner_text()
    assert named in text and "\n" not in text.strip()
    box = message.bounding_box()
    line = page.evaluate(
        "() => parseFloat(getComputedStyle(document.querySelector('.iwm-lx-message')).lineHeight) || 20"
    )
    assert box["height"] < 2.5 * line + 12  # one line (plus padding)
    bench = iwm.evaluate(iwm.Design()).as_dict()
    for key, value in read_indices(page).items():
        assert relative(value, bench[key]) <= RTOL


def test_example_address_over_http(site, page):
    with Server(site.parent.parent) as server:  # the site root: book/ and _static/
        open_page(page, f"{server.url}/book/live-explorer.html{EXAMPLE}")
        got = read_indices(page)
    assert not page.locator(".iwm-lx-message").is_visible()
    design = iwm.Design(
        strut=iwm.parse_absorber_spec("III-4:k=2.7e4,c=2300,b=226"),
        rotor_bush=iwm.parse_absorber_spec("III-3:k=1.7e5,c=570,b=1.2"),
    )
    want = iwm.evaluate(design).as_dict()
    for key in INDEX_NAMES:
        assert relative(got[key], want[key]) <= RTOL
    assert page.get_attribute(".iwm-lx-slot[data-slot=stator_bush] input[data-control=k]", "disabled") is not None


MOVE = """([slot, sym, value]) => {
    const input = document.querySelector(`.iwm-lx-slot[data-slot="${slot}"] input[data-control="${sym}"]`);
    input.value = String(value);
    input.dispatchEvent(new Event("input", {bubbles: true}));
    return [Number(document.getElementById("iwm-live-explorer").getAttribute("data-redraw-ms")), Number(input.value)];
}"""


def test_slider_moves_redraw_the_indices_and_plots(site, page):
    """The hardest combination: III-5 everywhere (degree 16, nearly undamped k-b modes, exact fallback)."""
    design = dict(NEARLY_UNDAMPED[1])
    open_page(page, site.as_uri() + query(design))
    paths_before = page.evaluate(
        "() => [...document.querySelectorAll('path[data-curve=design]')].map(p => p.getAttribute('d'))"
    )
    times, routes = [], set()
    positions = np.linspace(2.0, 4.0, 31)
    for pos in positions:
        ms, _ = page.evaluate(MOVE, ["strut", "c", float(pos)])
        times.append(ms)
        routes.add(page.get_attribute("#iwm-live-explorer", "data-route"))
    paths_after = page.evaluate(
        "() => [...document.querySelectorAll('path[data-curve=design]')].map(p => p.getAttribute('d'))"
    )
    assert len(paths_after) == 3 and paths_after != paths_before
    got = read_indices(page)
    shown = design_of_link(page)
    assert shown.strut.values["c"] == pytest.approx(10 ** positions[-1], rel=1e-12)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # iwmlib flags this design ill-conditioned
        want = iwm.evaluate(shown).as_dict()
    # the H2 norms of this design depend on the last bits of the coefficients, which
    # iwmlib rounds differently (one matrix product): hold the page to the exact H2
    # norms of its own coefficients instead, and Jm to iwmlib
    exact = exact_h2_indices(shown)
    for key in INDEX_NAMES:
        assert relative(got[key], exact.get(key, want[key])) <= (1e-12 if key in exact else RTOL), key
    REPORT["slider_ms"] = {"median": statistics.median(times[1:]), "max": max(times[1:]), "routes": sorted(routes)}
    print(
        f"\n[live explorer] slider to redrawn indices and plots (III-5 x3): "
        f"median {statistics.median(times[1:]):.2f} ms, "
        f"max {max(times[1:]):.2f} ms over {len(times) - 1} moves; routes {sorted(routes)}"
    )
    shot = os.environ.get("IWM_EXPLORER_SCREENSHOT")
    if shot:
        page.screenshot(path=shot, full_page=True)


def test_layout_menu_greys_out_unused_sliders_and_applies_the_parallel_spring_rule(site, page):
    open_page(page, site.as_uri())
    page.select_option(".iwm-lx-slot[data-slot=strut] select", "III-1")
    slider = ".iwm-lx-slot[data-slot=strut] input[data-control={}]"
    assert page.get_attribute(slider.format("k"), "disabled") is not None  # fixed to 0
    assert page.get_attribute(slider.format("c"), "disabled") is None
    assert "parallel spring removed" in page.inner_text(".iwm-lx-slot[data-slot=strut]")
    shown = design_of_link(page)
    assert shown.strut.name == "III-1" and shown.strut.values["k"] == 0.0
    want = iwm.evaluate(shown).as_dict()
    for key, value in read_indices(page).items():
        assert relative(value, want[key]) <= RTOL
    page.select_option(".iwm-lx-slot[data-slot=strut] select", "I-1")
    assert page.get_attribute(slider.format("k"), "disabled") is not None
    assert page.get_attribute(slider.format("b"), "disabled") is not None


def test_a_pinned_design_stays_beside_the_current_one_and_reset_restores_the_default(site, page):
    open_page(page, site.as_uri() + EXAMPLE)
    first = design_of_link(page)
    assert page.get_attribute('[data-pinned="J1"]', "data-value") == ""  # nothing pinned yet
    page.click("button[data-action=pin]")
    page.evaluate(MOVE, ["strut", "c", 3.0])  # change the current design
    pinned = {key: page.get_attribute(f'[data-pinned="{key}"]', "data-value") for key in INDEX_NAMES}
    want_pinned, want_now = iwm.evaluate(first).as_dict(), iwm.evaluate(design_of_link(page)).as_dict()
    for key in INDEX_NAMES:
        assert relative(pinned[key], want_pinned[key]) <= RTOL, key
        assert relative(read_indices(page)[key], want_now[key]) <= RTOL, key
    assert page.is_visible("th.iwm-lx-pinned-col")
    curves = page.evaluate(
        "() => [...document.querySelectorAll('path[data-curve=pinned]')].filter(p => p.getAttribute('d')).length"
    )
    assert curves == 3  # one pinned curve per response plot
    page.click("button[data-action=reset]")
    assert design_of_link(page) == iwm.Design()  # the default design, the pin kept
    default = iwm.default_indices().as_dict()
    for key in INDEX_NAMES:
        assert relative(read_indices(page)[key], default[key]) <= RTOL, key
    assert page.get_attribute('[data-pinned="J1"]', "data-value") == pinned["J1"]
    page.click("button[data-action=unpin]")
    assert not page.is_visible("th.iwm-lx-pinned-col")


# ---------------------------------------------------------------- the real book page


@pytest.mark.slow
def test_the_built_book_has_the_page_and_it_runs(browser, built_book):
    """The built book (the quick profile's, or ``$IWM_BUILT_BOOK``) has _build/html/book/live-explorer.html."""
    html = built_book
    page_file = html / "book" / "live-explorer.html"
    assert page_file.is_file()
    assert (html / "_static" / "live-explorer" / "generated" / BUNDLE_NAME).is_file()
    for linking in ("book/intro.html", "book/chapters/09_explorer.html"):
        assert "live-explorer.html" in (html / linking).read_text(encoding="utf-8"), linking
    context = browser.new_context()
    blocked: list[str] = []
    block_remote(context, blocked)
    pg = context.new_page()
    open_page(pg, page_file.as_uri() + EXAMPLE)
    got = read_indices(pg)
    context.close()
    # the book's theme may ask a CDN for MathJax (every page); the explorer itself asks for nothing remote
    assert not [url for url in blocked if "live-explorer" in url]
    design = iwm.Design(
        strut=iwm.parse_absorber_spec("III-4:k=2.7e4,c=2300,b=226"),
        rotor_bush=iwm.parse_absorber_spec("III-3:k=1.7e5,c=570,b=1.2"),
    )
    want = iwm.evaluate(design).as_dict()
    for key in INDEX_NAMES:
        assert relative(got[key], want[key]) <= RTOL

"""Data and script bundle of the book's live explorer (indices in the reader's browser).

The page ``live-explorer`` of the book evaluates J1, J3, Jm and Jm,H2 of a
design in JavaScript, with no kernel and no server: the same polynomial route
as :class:`iwmlib.indices.batch.BatchEvaluator` (float64, the same scaling,
equilibration and refined solve; designs the float route cannot certify are
decided and solved exactly, in BigInt rational arithmetic). What the browser
cannot compute cheaply, the vehicle polynomials (exact, multilinear in the
three admittances, :func:`iwmlib.indices.rational.multilinear_transfer_polynomials`),
is precomputed here and written with the layout catalogue, the default
design and the benchmark indices as one JSON file.

Chromium refuses ``<script type="module">`` and ``fetch()`` on ``file://``
pages, so :func:`export_explorer` also writes the same data as a classic
script that sets a global (``<stem>.js``) and a classic-script bundle of the
hand-written ES modules (``explorer-bundle.js``); the page loads both with
plain ``<script src>`` and works from ``file://`` and over http alike.

JSON schema (``schema`` = :data:`SCHEMA`; every number in SI units)
--------------------------------------------------------------------
schema : str
    Format name and version.
vehicle : dict
    :class:`iwmlib.parameters.VehicleParameters` fields: masses [kg],
    stiffnesses [N/m].
road : dict
    ``speed`` [m/s], ``kappa`` [m^3/cycle], ``h2_scale`` = 2 pi sqrt(kappa V)
    [m s^-1/2].
polynomials : dict
    ``slots`` (list of str), ``subsets`` (list of lists of slots) and, for
    ``den``, ``acceleration``, ``tyre_force`` and ``gap``, one list of
    ascending coefficients a_S(s) per subset S: D(s) = sum_S a_S prod_{i in S}
    P_i prod_{i not in S} Q_i with u_i = s Y_i(s) = P_i/Q_i. Outputs are from
    road velocity [m/s] to body acceleration [m/s^2], tyre force [N] and gap
    deformation [m].
jm : dict
    The Jm sum (paper Eq. 6): ``omega_min`` [rad/s], ``step`` [rad/s],
    ``count`` (points; omega_i = omega_min + i step), ``omega_ref`` [rad/s]
    (scale of the Vandermonde evaluation, max(omega_max, 1)).
layouts : dict
    Layout name to ``{"description", "tree", "symbols", "removable"}``; a
    tree node is ``{"type": "spring"|"damper"|"inerter", "symbol": str}`` or
    ``{"type": "series"|"parallel", "children": [...]}``.
parallel_spring_layouts : list of str
    Layouts whose spring is in parallel with the whole network (fixed to 0,
    i.e. removed, by the optimisations and the explorer's sliders).
slots : list of dict
    ``{"slot", "symbol", "label"}`` for the strut H, stator bush G and rotor
    bush Y, in :data:`iwmlib.model.SLOTS` order.
default_design : dict
    Slot to ``{"layout": name, symbol: value}`` (the paper's benchmark).
benchmark : dict
    ``J1`` [m/s^2], ``J3`` [N], ``Jm`` [m], ``Jm_H2`` [m] of the default design
    (:func:`iwmlib.evaluate`, polynomial route).
weighting : dict
    ``num`` and ``den`` of ISO 2631-1 Wk (ascending, s in rad/s), for J1_Wk.
element_range : list
    The range [low, high] of an element value that ``iwm`` accepts (a
    value outside it is refused by the page too, with the same message).
bounds : dict
    Slider (and optimiser) ranges ``k`` [N/m], ``c`` [N s/m], ``b`` [kg] as
    [low, high].
response : dict
    Frequency-response grid: ``omega_min``, ``omega_max`` [rad/s], ``points``
    (log-spaced), and the Jm band edge ``band_edge`` [rad/s].
"""

from __future__ import annotations

import json
import math
import os
import re
import sys
import tempfile
from dataclasses import asdict
from pathlib import Path

from ..indices import JM_DOMEGA, JM_OMEGA_MAX, JM_OMEGA_MIN, evaluate, jm_grid
from ..indices.rational import multilinear_transfer_polynomials
from ..model import Design, iwm_model
from ..networks import (
    LAYOUT_DESCRIPTIONS,
    LAYOUTS,
    PARALLEL_SPRING_LAYOUTS,
    Parallel,
    Series,
    removable_symbols,
    symbols,
)
from ..optimise.problem import Bounds
from ..parameters import VehicleParameters
from ..quantities import ELEMENT_RANGE, SLOT_SYMBOLS, SLOTS
from ..road import Road
from ..weighting import wk_polynomials

__all__ = [
    "BUNDLE_NAME",
    "JS_MODULES",
    "SCHEMA",
    "bundle_source",
    "explorer_data",
    "export_explorer",
    "js_sources_dir",
    "main",
]

#: Name and version of the JSON format.
SCHEMA = "iwm-live-explorer-1"
#: The hand-written ES modules, in dependency order (each imports only earlier ones).
JS_MODULES: tuple[str, ...] = (
    "poly.js",
    "networks.js",
    "exact.js",
    "evaluate.js",
    "query.js",
    "plot.js",
    "explorer.js",
)
#: File name of the classic-script bundle written beside the data.
BUNDLE_NAME = "explorer-bundle.js"
#: Global variable the data script sets.
DATA_GLOBAL = "IWM_EXPLORER_DATA"
_SLOT_LABELS = {"strut": "strut", "stator_bush": "stator bush", "rotor_bush": "rotor bush"}


def _tree_record(tree) -> dict:
    """JSON form of a network tree."""
    if isinstance(tree, (Series, Parallel)):
        return {
            "type": "series" if isinstance(tree, Series) else "parallel",
            "children": [_tree_record(ch) for ch in tree.children],
        }
    return {"type": tree.kind, "symbol": tree.symbol}


def _finite(value: float | None) -> float | None:
    if value is None:
        return None
    if not math.isfinite(value):
        raise ValueError(f"benchmark index is not finite: {value!r}")
    return float(value)


def explorer_data(params: VehicleParameters | None = None, road: Road | None = None) -> dict:
    """The explorer's data as a JSON-ready dict (see the module docstring for the schema).

    Parameters
    ----------
    params : VehicleParameters, optional
        Vehicle (the reconstructed Table 1 by default).
    road : Road, optional
        Speed [m/s] and roughness [m^3/cycle] (60 km/h, 5e-7 by default).
    """
    params = params or VehicleParameters()
    road = road or Road()
    model = iwm_model(params)
    polys = multilinear_transfer_polynomials(model)
    names = ("den", "acceleration", "tyre_force", "gap", "deflection")
    grid = jm_grid()
    bench = evaluate(Design(), model, road)
    bounds = Bounds()
    return {
        "schema": SCHEMA,
        "vehicle": asdict(params),
        "road": {"speed": road.speed, "kappa": road.kappa, "h2_scale": road.h2_scale},
        "polynomials": {
            "slots": list(polys["slots"]),
            "subsets": [list(s) for s in polys["subsets"]],
            **{name: [[float(v) for v in coeffs] for coeffs in polys[name]] for name in names},
        },
        "jm": {
            "omega_min": JM_OMEGA_MIN,
            "step": JM_DOMEGA,
            "count": len(grid),
            "omega_ref": float(max(grid.max(), 1.0)),
            "omega_max": JM_OMEGA_MAX,
        },
        "layouts": {
            name: {
                "description": LAYOUT_DESCRIPTIONS[name],
                "tree": _tree_record(tree),
                "symbols": list(symbols(tree)),
                "removable": sorted(removable_symbols(tree)),
            }
            for name, tree in LAYOUTS.items()
        },
        "parallel_spring_layouts": sorted(PARALLEL_SPRING_LAYOUTS),
        "slots": [{"slot": slot, "symbol": SLOT_SYMBOLS[slot], "label": _SLOT_LABELS[slot]} for slot in SLOTS],
        "default_design": Design().as_record(),
        "benchmark": {key: _finite(value) for key, value in bench.as_dict().items()},
        "bounds": {"k": list(bounds.k), "c": list(bounds.c), "b": list(bounds.b)},
        "element_range": list(ELEMENT_RANGE),
        "weighting": dict(zip(("num", "den"), (list(c) for c in wk_polynomials()))),
        "response": {"omega_min": 0.1, "omega_max": 1000.0, "points": 400, "band_edge": JM_OMEGA_MAX},
    }


def js_sources_dir() -> Path:
    """Folder of the hand-written ES modules (``book/_static/live-explorer`` of the project)."""
    here = Path(__file__).resolve()
    for parent in here.parents:
        candidate = parent / "book" / "_static" / "live-explorer"
        if (candidate / JS_MODULES[0]).is_file():
            return candidate
    raise FileNotFoundError(f"book/_static/live-explorer/{JS_MODULES[0]} not found above {here.parent}")


_IMPORT = re.compile(r"^import\s[^;]*;\s*$", re.MULTILINE)
_EXPORT = re.compile(r"^export\s+(?=(async\s+)?function|const|let|class)", re.MULTILINE)


def bundle_source(sources: Path | None = None) -> str:
    """The ES modules as one classic script that defines ``window.IWMExplorer``.

    The modules are plain ES modules whose only ``import`` statements name
    sibling modules and whose top-level names are distinct, so the bundle is
    their concatenation, in :data:`JS_MODULES` order, without ``import``
    lines and ``export`` keywords, inside one function scope.
    """
    sources = sources or js_sources_dir()
    parts, exported = [], []
    for name in JS_MODULES:
        text = (sources / name).read_text(encoding="utf-8")
        exported += re.findall(
            r"^export\s+(?:async\s+)?(?:function\*?|const|let|class)\s+([A-Za-z_$][\w$]*)", text, re.MULTILINE
        )
        text = _EXPORT.sub("", _IMPORT.sub("", text))
        if re.search(r"^\s*(import|export)\b", text, re.MULTILINE):
            raise ValueError(
                f"{name}: only single-line 'import ... ;' and 'export function/const/let/class' are supported"
            )
        parts.append(f"// ---- {name}\n{text}")
    api = ", ".join(exported)
    return (
        "// Generated by iwmlib.book.live_explorer from book/_static/live-explorer/*.js: do not edit.\n"
        '(function () {\n"use strict";\n' + "\n".join(parts) + f"\nwindow.IWMExplorer = {{ {api} }};\n}})();\n"
    )


def _write_atomic(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.chmod(tmp, 0o644)  # mkstemp creates 0600; the book's files are world-readable
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def export_explorer(path: str | os.PathLike, params: VehicleParameters | None = None, road: Road | None = None) -> Path:
    """Write the explorer's data to ``path`` (JSON), its script twin and the script bundle.

    Parameters
    ----------
    path : path
        The JSON file to write, e.g. ``book/_static/live-explorer/generated/explorer-data.json``.
        Beside it go ``<stem>.js`` (the same data as ``window.IWM_EXPLORER_DATA``)
        and :data:`BUNDLE_NAME`. Each file is written atomically.
    params : VehicleParameters, optional
        Vehicle (the book's default, the reconstructed Table 1).
    road : Road, optional
        Speed [m/s] and roughness [m^3/cycle] of the benchmark indices.

    Returns
    -------
    Path
        The JSON file.

    Raises
    ------
    ValueError
        If ``path`` does not end in ``.json``, or its script twin would be
        the bundle.
    """
    path = Path(path)
    if path.suffix.lower() != ".json":
        raise ValueError(f"the explorer's data file must end in .json, got {str(path)!r} (its .js twin goes beside it)")
    if path.with_suffix(".js").name == BUNDLE_NAME:
        raise ValueError(
            f"{path.name} would put its data script over the script bundle {BUNDLE_NAME}: use another name"
        )
    data = explorer_data(params, road)
    text = json.dumps(data, allow_nan=False, separators=(",", ":"))
    _write_atomic(path, text + "\n")
    _write_atomic(path.with_suffix(".js"), f"window.{DATA_GLOBAL} = {text};\n")
    _write_atomic(path.with_name(BUNDLE_NAME), bundle_source())
    return path


def main(argv: list[str] | None = None) -> int:
    """``python -m iwmlib.book.live_explorer OUT.json``: write the explorer data (default vehicle and road)."""
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 1 or args[0].startswith("-"):
        print("usage: python -m iwmlib.book.live_explorer OUT.json", file=sys.stderr)
        return 2
    print(export_explorer(args[0]))
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())

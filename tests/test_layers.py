"""The package's layers: imports point down only, and there is no import cycle (imports inside functions included)."""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "iwmlib"

#: Layers, lowest first. A module may import modules of its own layer or lower ones only.
LAYERS: list[set[str]] = [
    {"_validation", "quantities", "polynomials", "cache", "paper", "weighting", "devices", "typecheck"},
    {"parameters", "road", "networks", "synthesis"},
    {"model"},
    {"realisation"},
    {"indices"},
    {"simulate", "spectra", "optimise"},
    {"studies"},
    {"book"},
    {"cli", "__main__", "__init__"},
]


def _layer(module: str) -> int:
    top = module.split(".")[0]
    for rank, names in enumerate(LAYERS):
        if top in names:
            return rank
    raise AssertionError(f"iwmlib.{module} is in no layer; add it to LAYERS in {__file__}")


def _modules() -> dict[str, Path]:
    out = {}
    for path in PACKAGE.rglob("*.py"):
        rel = path.relative_to(PACKAGE).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__" and len(parts) > 1:
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def _imports(module: str, path: Path) -> set[str]:
    """iwmlib modules imported anywhere in ``path`` (relative to the package)."""
    is_package = path.name == "__init__.py"
    base = module.split(".") if is_package else module.split(".")[:-1]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                parent = base[: len(base) - (node.level - 1)] if node.level > 1 else base
                target = ".".join(filter(None, [*parent, node.module or ""]))
                names = [target] if node.module else [".".join(filter(None, [*parent, a.name])) for a in node.names]
            elif node.module and (node.module == "iwmlib" or node.module.startswith("iwmlib.")):
                target = node.module.removeprefix("iwmlib").lstrip(".")
                names = [target] if target else [a.name for a in node.names]
            else:
                continue
            found.update(n for n in names if n)
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("iwmlib."):
                    found.add(alias.name.removeprefix("iwmlib."))
    return found


def _resolve(name: str, modules: dict[str, Path]) -> str | None:
    while name and name not in modules:
        name = name.rpartition(".")[0]
    return name or None


def test_imports_point_down_only():
    modules = _modules()
    wrong = []
    for module, path in modules.items():
        for target in _imports(module, path):
            target = _resolve(target, modules)
            if target is None or target == module or module == "__init__":
                continue
            if _layer(target) > _layer(module):
                wrong.append(f"iwmlib.{module} imports iwmlib.{target}, a higher layer")
    assert not wrong, "\n".join(wrong)


def test_no_import_cycle():
    modules = _modules()
    graph = {
        m: {t for t in map(lambda n: _resolve(n, modules), _imports(m, p)) if t and t != m} for m, p in modules.items()
    }
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(node: str) -> None:
        state[node] = 1
        stack.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                cycle = stack[stack.index(nxt) :] + [nxt]
                pytest.fail("import cycle: " + " -> ".join(f"iwmlib.{c}" for c in cycle))
            if nxt not in state:
                visit(nxt)
        stack.pop()
        state[node] = 2

    for node in sorted(graph):
        if node not in state and node != "__init__":
            visit(node)


def test_every_module_is_in_a_layer():
    for module in _modules():
        _layer(module)

"""The tests mirror the package: ``iwmlib/<package>/<module>.py`` has ``tests/<package>/test_<module>.py``.

Feature tests (a behaviour across modules: the routes, hostile inputs, the
book as a reader sees it) stay beside them at the top of ``tests/``.
"""

from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGE, TESTS = ROOT / "iwmlib", ROOT / "tests"

#: Modules without a mirrored test file, and why (at most a tenth of the package).
UNMIRRORED: dict[str, str] = {}


def _mirror(module: Path) -> Path:
    rel = module.relative_to(PACKAGE)
    return TESTS.joinpath(*rel.parts[:-1], f"test_{rel.stem.strip('_')}.py")


def _modules() -> list[Path]:
    return sorted(p for p in PACKAGE.rglob("*.py") if p.name != "__init__.py")


def test_nine_in_ten_modules_have_their_mirrored_test_file():
    missing = [str(m.relative_to(ROOT)) for m in _modules() if not _mirror(m).is_file()]
    unexplained = [m for m in missing if m not in UNMIRRORED]
    assert not unexplained, f"modules without tests/<package>/test_<module>.py: {unexplained}"
    assert len(missing) <= len(_modules()) // 10


def test_every_exemption_is_still_needed():
    for module in UNMIRRORED:
        assert (ROOT / module).is_file() and not _mirror(ROOT / module).is_file(), module

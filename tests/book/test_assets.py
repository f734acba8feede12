"""The book's local MathJax and widget renderer: cache, checksums, CDN fallback, Sphinx configuration."""

from __future__ import annotations

import io
import tarfile
from pathlib import Path
from types import SimpleNamespace

import pytest

from iwmlib.book import assets as ba


def _tarball(path: Path, files: dict[str, bytes]) -> Path:
    with tarfile.open(path, "w:gz") as tar:
        for name, data in files.items():
            info = tarfile.TarInfo(f"package/{name}")
            info.size = len(data)
            tar.addfile(info, io.BytesIO(data))
    return path


@pytest.fixture
def fake_packages(tmp_path):
    """Three small packages laid out like the real ones, already in a cache."""
    cache = tmp_path / "cache"
    cache.mkdir()
    layout = {
        "mathjax": {"es5/tex-mml-chtml.js": b"mj", "es5/output/chtml/fonts/a.woff": b"f", "es5/core.js": b"no"},
        "@jupyter-widgets/html-manager": {"dist/embed-amd.js": b"w", "dist/x.woff2": b"f", "dist/embed.js.map": b"no"},
        "requirejs": {"require.js": b"r", "bin/r.js": b"no"},
    }
    packages = []
    for real in ba.PACKAGES:
        stub = ba.Package(real.name, real.version, "sha512-x", real.files, real.strip, real.dest)
        tgz = _tarball(cache / stub.tarball, layout[real.name])
        packages.append(ba.Package(real.name, real.version, ba.integrity_of(tgz), real.files, real.strip, real.dest))
    return cache, packages


def test_prepare_extracts_only_the_needed_files_from_verified_tarballs(tmp_path, fake_packages):
    cache, packages = fake_packages
    dest = tmp_path / "book" / ba.ASSETS_DIR
    lines = []
    assert ba.prepare(dest, cache, packages=packages, npm="/nonexistent/npm", log=lines.append)
    vendor = dest / ba.VENDOR
    assert (vendor / "mathjax" / "tex-mml-chtml.js").read_bytes() == b"mj"
    assert (vendor / "mathjax" / "output" / "chtml" / "fonts" / "a.woff").is_file()
    assert (vendor / "html-manager" / "embed-amd.js").is_file() and (vendor / "html-manager" / "x.woff2").is_file()
    assert (vendor / "require.js").is_file() and (vendor / "widgets-paths.js").is_file()
    assert not (vendor / "mathjax" / "core.js").exists() and not list(vendor.rglob("*.map"))
    assert ba.installed(dest, packages) and len(lines) == 1
    assert [p.name for p in dest.parent.iterdir()] == ["assets"]  # no temporary folders left


def test_a_corrupt_cached_tarball_without_npm_falls_back_to_the_cdns(tmp_path, fake_packages):
    cache, packages = fake_packages
    (cache / packages[0].tarball).write_bytes(b"not the tarball")
    dest = tmp_path / ba.ASSETS_DIR
    lines = []
    assert not ba.prepare(dest, cache, packages=packages, npm="/nonexistent/npm", log=lines.append)
    assert not dest.exists() and "CDNs" in lines[-1] and len(lines[-1].splitlines()) == 1


def test_fetch_refuses_a_tarball_with_the_wrong_checksum(tmp_path, fake_packages):
    cache, packages = fake_packages
    wrong = ba.Package(packages[2].name, packages[2].version, "sha512-AAAA", packages[2].files)
    with pytest.raises(ba.AssetsUnavailable):
        ba.fetch(wrong, cache, npm="/nonexistent/npm")


def test_sphinx_configuration_only_names_files_that_exist(tmp_path, fake_packages, monkeypatch):
    cache, packages = fake_packages
    monkeypatch.setattr(ba, "PACKAGES", packages)
    config = SimpleNamespace(html_static_path=["book/_static"], mathjax_path="cdn", nb_ipywidgets_js={"cdn": {}})
    app = SimpleNamespace(confdir=str(tmp_path))
    ba.configure(app, config)  # nothing there: CDN defaults stay
    assert config.mathjax_path == "cdn" and config.html_static_path == ["book/_static"]
    ba.prepare(tmp_path / ba.ASSETS_DIR, cache, packages=packages, npm="/nonexistent/npm", log=lambda *_: None)
    ba.configure(app, config)
    assert config.mathjax_path == ba.MATHJAX_PATH and config.html_static_path[-1] == ba.ASSETS_DIR
    assert list(config.nb_ipywidgets_js) == list(ba.IPYWIDGETS_JS)
    for rel in [config.mathjax_path, *config.nb_ipywidgets_js]:
        assert (tmp_path / ba.ASSETS_DIR / rel).is_file()


def test_the_pins_are_the_ones_the_issue_asks_for():
    assert [p.spec for p in ba.PACKAGES] == ["mathjax@3.2.2", "@jupyter-widgets/html-manager@1.0.15", "requirejs@2.3.8"]
    assert all(p.integrity.startswith("sha512-") for p in ba.PACKAGES)

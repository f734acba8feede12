"""Serve MathJax and the ipywidgets renderer from the book itself, not from CDNs.

Opened without internet, a Jupyter Book page shows raw TeX and no widget
controls, because Sphinx loads MathJax and myst-nb loads require.js and the
ipywidgets HTML manager from CDNs. This module fetches pinned copies with
``npm pack`` (a registry download of the published tarball; no install
scripts run), keeps the tarballs in a cache keyed by ``name@version``,
checks each against the SHA-512 integrity recorded here, and extracts only
the files a page needs into the book's asset directory
(``<book>/_build/assets``, see :data:`ASSETS_DIR`), which is a Sphinx
``html_static_path`` and so ends up under ``_build/html/_static/vendor/``::

    python -m iwmlib.book.assets _build/assets      # what `make book` does before the build

The files are build outputs, never committed. Where npm is missing or the
registry cannot be reached, one line says so and the book falls back to the
CDNs (it still builds).

The same module is the Sphinx extension (``sphinx: extra_extensions`` in
``_config.yml``) that chooses, when the build starts, between the local copies
and the CDN defaults: it points ``mathjax_path`` and myst-nb's
``nb_ipywidgets_js`` at the local files only if :func:`installed` finds a
complete set, so the configuration never names a file that is not there.
"""

from __future__ import annotations

import argparse
import base64
import fnmatch
import hashlib
import json
import os
import shutil
import subprocess
import sys
import tarfile
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO, cast

__all__ = [
    "ASSETS_DIR",
    "IPYWIDGETS_JS",
    "MATHJAX_PATH",
    "PACKAGES",
    "VENDOR",
    "AssetsUnavailable",
    "Package",
    "configure",
    "default_cache_dir",
    "extract",
    "fetch",
    "installed",
    "integrity_of",
    "main",
    "prepare",
    "setup",
    "verify",
]


@dataclass(frozen=True)
class Package:
    """One pinned npm package and the files the book takes from it.

    Attributes
    ----------
    name, version : str
        The npm package and its exact version.
    integrity : str
        The registry's Subresource Integrity string of the tarball
        (``sha512-<base64>``), as ``npm pack --json`` reports it.
    files : tuple of str
        Glob patterns (``fnmatch``, ``*`` crosses ``/``) of the tarball's
        files, relative to its ``package/`` folder.
    strip : str
        Leading folder removed from a matching path before it is written.
    dest : str
        Folder below :data:`VENDOR` the files go to.
    """

    name: str
    version: str
    integrity: str
    files: tuple[str, ...]
    strip: str = ""
    dest: str = ""

    @property
    def spec(self) -> str:
        """``name@version``, as npm takes it."""
        return f"{self.name}@{self.version}"

    @property
    def tarball(self) -> str:
        """File name of the cached tarball (``/`` of a scoped name replaced)."""
        return self.spec.replace("/", "+") + ".tgz"


#: The pinned packages. MathJax 3.2.2 is the last MathJax 3 (Sphinx 7.4's
#: default is ``mathjax@3`` from a CDN, so the rendering is the same).
PACKAGES: tuple[Package, ...] = (
    Package(
        "mathjax",
        "3.2.2",
        "sha512-Bt+SSVU8eBG27zChVewOicYs7Xsdt40qm4+UpHyX7k0/O9NliPc+x77k1/FEsPsjKPZGJvtRZM1vO+geW0OhGw==",
        (
            "LICENSE",
            "es5/tex-mml-chtml.js",
            "es5/output/chtml/*",
            "es5/input/tex/extensions/*",
            "es5/input/mml/*",
            "es5/ui/*",
            "es5/a11y/*",
            "es5/sre/*",
        ),
        strip="es5/",
        dest="mathjax",
    ),
    Package(
        "@jupyter-widgets/html-manager",
        "1.0.15",
        "sha512-5thBIV6ymNgmPVOHvzx+gGy8ZSKmSazhtGw4/c4xJDVzRhG9PTeQsRjF3FUTopvFi//SABeNz1yp47bCrJ3CQA==",
        ("dist/embed-amd.js", "dist/*.woff", "dist/*.woff2", "dist/*.ttf", "dist/*.eot", "dist/*.svg"),
        strip="dist/",
        dest="html-manager",
    ),
    Package(
        "requirejs",
        "2.3.8",
        "sha512-7/cTSLOdYkNBNJcDMWf+luFvMriVm7eYxp4BcFCsAX0wF421Vyce5SXP17c+Jd5otXKGNehIonFlyQXSowL6Mw==",
        ("require.js",),
    ),
)

#: The asset directory, relative to the book directory (a Sphinx ``html_static_path``).
ASSETS_DIR = "_build/assets"
#: Folder inside it (and so inside ``_build/html/_static/``) holding the files.
VENDOR = "vendor"
#: Sphinx ``mathjax_path`` of the local MathJax (relative: resolved under ``_static/``).
MATHJAX_PATH = f"{VENDOR}/mathjax/tex-mml-chtml.js"
#: myst-nb ``nb_ipywidgets_js`` of the local widget renderer, in loading order.
IPYWIDGETS_JS: dict[str, dict[str, str]] = {
    f"{VENDOR}/require.js": {},
    f"{VENDOR}/widgets-paths.js": {},
    f"{VENDOR}/html-manager/embed-amd.js": {},
}

# require.js maps the bundle's module names (@jupyter-widgets/base, ...) to the
# folder beside this script; the bundle finds its icon fonts from those names.
_WIDGETS_PATHS_JS = """\
// Written by iwmlib.book.assets: the widget bundle's modules and icon fonts load from this book.
(function () {
  var here = document.currentScript.src, dir = here.slice(0, here.lastIndexOf("/") + 1) + "html-manager";
  window.require.config({paths: {"@jupyter-widgets": dir, "@jupyter-widgets/html-manager/dist": dir}});
})();
"""

_MANIFEST = "manifest.json"


class AssetsUnavailable(RuntimeError):
    """The pinned tarballs could not be had (no npm, no registry, bad checksum)."""


def integrity_of(path: str | os.PathLike, algorithm: str = "sha512") -> str:
    """Subresource Integrity string (``sha512-<base64>``) of a file."""
    digest = hashlib.new(algorithm)
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return f"{algorithm}-{base64.b64encode(digest.digest()).decode('ascii')}"


def verify(path: str | os.PathLike, integrity: str) -> bool:
    """True if the file at ``path`` exists and has the given integrity string."""
    algorithm = integrity.split("-", 1)[0]
    return Path(path).is_file() and integrity_of(path, algorithm) == integrity


def default_cache_dir() -> Path:
    """Where tarballs are cached: ``$IWM_ASSET_CACHE``, else ``.cache/book-assets`` of the project."""
    if os.environ.get("IWM_ASSET_CACHE"):
        return Path(os.environ["IWM_ASSET_CACHE"]).expanduser()
    from .chapters import project_root

    try:
        return project_root() / ".cache" / "book-assets"
    except ValueError:
        return Path.home() / ".cache" / "iwm-inerter" / "book-assets"


def _npm_pack(package: Package, npm: str, into: Path, timeout: float) -> Path:
    """``npm pack name@version`` into ``into``; the path of the tarball written."""
    command = [
        npm,
        "pack",
        package.spec,
        "--json",
        "--ignore-scripts",
        "--prefer-offline",
        "--fetch-retries=1",
        "--fetch-timeout=60000",
        "--pack-destination",
        str(into),
    ]
    try:
        proc = subprocess.run(command, check=False, capture_output=True, text=True, timeout=timeout, cwd=str(into))
    except subprocess.TimeoutExpired:
        raise AssetsUnavailable(f"npm pack {package.spec} timed out after {timeout:.0f} s") from None
    if proc.returncode != 0:
        last = (proc.stderr.strip().splitlines() or ["no message"])[-1]
        raise AssetsUnavailable(f"npm pack {package.spec} failed: {last}")
    written = sorted(into.glob("*.tgz"))
    if len(written) != 1:
        raise AssetsUnavailable(f"npm pack {package.spec} wrote {len(written)} tarballs")
    return written[0]


def fetch(package: Package, cache_dir: str | os.PathLike, *, npm: str | None = None, timeout: float = 180.0) -> Path:
    """The verified tarball of ``package``, from the cache or else fetched with ``npm pack``.

    Parameters
    ----------
    package : Package
        What to fetch.
    cache_dir : path
        Cache folder; the tarball is stored there as :attr:`Package.tarball`
        (moved in atomically, only once verified).
    npm : str, optional
        The npm executable (default: ``npm`` on the ``PATH``).
    timeout : float
        Limit for the ``npm pack`` call [s].

    Raises
    ------
    AssetsUnavailable
        If npm is missing or fails, or the tarball does not match
        :attr:`Package.integrity`.
    """
    cache = Path(cache_dir)
    cached = cache / package.tarball
    if verify(cached, package.integrity):
        return cached
    npm = shutil.which(npm or "npm")
    if not npm:
        raise AssetsUnavailable("npm is not installed")
    cache.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=cache, prefix=".fetch-") as tmp:
        tarball = _npm_pack(package, npm, Path(tmp), timeout)
        got = integrity_of(tarball, package.integrity.split("-", 1)[0])
        if got != package.integrity:
            raise AssetsUnavailable(f"{package.spec}: checksum mismatch (expected {package.integrity}, got {got})")
        os.replace(tarball, cached)
    return cached


def _members(tar: tarfile.TarFile, package: Package):
    """(member, relative destination) of the files of ``package`` in its tarball."""
    for member in tar.getmembers():
        if not member.isfile() or not member.name.startswith("package/"):
            continue
        path = member.name[len("package/") :]
        if ".." in Path(path).parts or not any(fnmatch.fnmatch(path, pattern) for pattern in package.files):
            continue
        rel = path[len(package.strip) :] if package.strip and path.startswith(package.strip) else path
        yield member, Path(VENDOR, package.dest, rel)


def extract(package: Package, tarball: str | os.PathLike, dest: str | os.PathLike) -> int:
    """Write the files of ``package`` from its tarball below ``dest/vendor``; their number."""
    count = 0
    with tarfile.open(tarball, "r:gz") as tar:
        for member, rel in _members(tar, package):
            target = Path(dest, rel)
            target.parent.mkdir(parents=True, exist_ok=True)
            src_file = cast(IO[bytes], tar.extractfile(member))  # not None: _members yields regular files only
            with src_file as src, open(target, "wb") as out:
                shutil.copyfileobj(src, out)
            count += 1
    if not count:
        raise AssetsUnavailable(f"{package.spec}: none of its expected files is in the tarball")
    return count


def _fingerprint(packages: Sequence[Package]) -> list[str]:
    return [f"{p.spec} {p.integrity}" for p in packages]


def installed(dest: str | os.PathLike, packages: Sequence[Package] | None = None) -> bool:
    """True if ``dest`` holds a complete set of these packages' files (default :data:`PACKAGES`)."""
    dest = Path(dest)
    packages = PACKAGES if packages is None else packages
    try:
        manifest = json.loads((dest / _MANIFEST).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return False
    if manifest.get("packages") != _fingerprint(packages):
        return False
    needed = [MATHJAX_PATH, *IPYWIDGETS_JS]
    return all((dest / rel).is_file() for rel in needed) and all(
        (dest / rel).is_file() for rel in manifest.get("files", [])
    )


def _write_tree(dest: Path, tarballs: Sequence[tuple[Package, Path]]) -> None:
    """Build the asset tree in a temporary folder beside ``dest``, then swap it in."""
    dest.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=dest.parent, prefix=f".{dest.name}-"))
    try:
        for package, tarball in tarballs:
            extract(package, tarball, tmp)
        (tmp / VENDOR / "widgets-paths.js").write_text(_WIDGETS_PATHS_JS, encoding="utf-8")
        files = sorted(str(p.relative_to(tmp)) for p in tmp.rglob("*") if p.is_file())
        manifest = {"packages": _fingerprint([p for p, _ in tarballs]), "files": files}
        (tmp / _MANIFEST).write_text(json.dumps(manifest, indent=1) + "\n", encoding="utf-8")
        old = None
        if dest.exists():
            old = dest.with_name(f".{dest.name}-old-{os.getpid()}")
            os.replace(dest, old)
        os.replace(tmp, dest)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def prepare(
    dest: str | os.PathLike,
    cache_dir: str | os.PathLike | None = None,
    *,
    packages: Sequence[Package] | None = None,
    npm: str | None = None,
    log: Callable[[str], None] = print,
) -> bool:
    """Make ``dest`` hold the book's local assets; False (and one line) if they cannot be had.

    Nothing is done if ``dest`` already holds them. Otherwise the tarballs
    are taken from the cache (or fetched, see :func:`fetch`), verified, and
    the needed files extracted into a fresh tree that replaces ``dest``
    atomically. On failure a stale ``dest`` is removed, so the build uses
    the CDNs rather than a partial set.

    Returns
    -------
    bool
        True if the book will load its assets locally.
    """
    dest = Path(dest)
    packages = PACKAGES if packages is None else packages
    if installed(dest, packages):
        return True
    cache = Path(cache_dir) if cache_dir else default_cache_dir()
    try:
        tarballs = [(p, fetch(p, cache, npm=npm)) for p in packages]
        _write_tree(dest, tarballs)
    except (AssetsUnavailable, OSError, tarfile.TarError) as exc:
        shutil.rmtree(dest, ignore_errors=True)
        log(f"[book assets] {exc}: MathJax and the widget renderer will load from CDNs (pages need internet)")
        return False
    log(f"[book assets] {', '.join(p.spec for p in packages)} ready in {dest}")
    return True


# --------------------------------------------------------------------------
# Sphinx extension: use the local assets where they are present


def configure(app, config) -> None:
    """``config-inited`` handler: local MathJax and widget renderer if :func:`installed`."""
    dest = Path(app.confdir) / ASSETS_DIR
    if not installed(dest):
        from sphinx.util import logging

        logging.getLogger(__name__).info(
            "[book assets] none in %s: MathJax and the widget renderer load from CDNs", dest
        )
        return
    config.html_static_path = [*config.html_static_path, ASSETS_DIR]
    config.mathjax_path = MATHJAX_PATH
    config.nb_ipywidgets_js = dict(IPYWIDGETS_JS)


def setup(app) -> dict:
    """Register :func:`configure` (after the configuration is read)."""
    app.connect("config-inited", configure, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m iwmlib.book.assets DEST [--cache DIR]``: exit 0 also on the CDN fallback."""
    parser = argparse.ArgumentParser(prog="python -m iwmlib.book.assets", description=__doc__.splitlines()[0])
    parser.add_argument("dest", nargs="?", default=ASSETS_DIR, help=f"asset directory (default: {ASSETS_DIR})")
    parser.add_argument("--cache", default=None, help="tarball cache (default: .cache/book-assets of the project)")
    parser.add_argument("--strict", action="store_true", help="exit 1 if the assets cannot be had")
    args = parser.parse_args(argv)
    ok = prepare(args.dest, args.cache)
    return 1 if args.strict and not ok else 0


if __name__ == "__main__":
    sys.exit(main())

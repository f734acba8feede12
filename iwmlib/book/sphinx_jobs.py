"""``jupyter-book`` with Sphinx's parallel build: ``python -m iwmlib.book.sphinx_jobs JOBS ARGUMENTS...``.

jupyter-book 1's command line has no option for Sphinx's ``-j``, though
its ``build_sphinx`` takes one (``jobs``). This runs the command line
(``ARGUMENTS`` as for ``jupyter-book``) with ``jobs=JOBS``, so that Sphinx
reads and writes the pages ``JOBS`` at a time: the book's build is
otherwise one process on one core, the last step of ``make book``.

Sphinx reads in parallel only if every extension declares itself safe for
it (else it warns, an error under ``-W``, and reads serially). All the
book's do but ``sphinx_multitoc_numbering``, which jupyter-book's table of
contents (``sphinx_external_toc``) always loads. That one only replaces
the method that numbers the sections, which Sphinx runs in the main
process once the pages read in parallel are merged, so it is safe; this
module, loaded as an extension too (``_config.yml``), declares that for it
(:func:`setup`).
"""

from __future__ import annotations

import sys

__all__ = ["main", "setup"]


def main(argv: list[str] | None = None) -> int:
    """Run ``jupyter-book ARGUMENTS`` with Sphinx's ``jobs`` set; the exit status.

    Parameters
    ----------
    argv : list of str, optional
        ``[JOBS, *ARGUMENTS]`` (default: ``sys.argv[1:]``); ``JOBS`` a
        positive integer.

    Returns
    -------
    int
        jupyter-book's exit status (2 for a bad ``JOBS``).
    """
    argv = sys.argv[1:] if argv is None else list(argv)
    if not argv or not argv[0].isdigit() or int(argv[0]) < 1:
        print("usage: python -m iwmlib.book.sphinx_jobs JOBS ARGUMENTS... (JOBS a positive integer)", file=sys.stderr)
        return 2
    jobs, arguments = int(argv[0]), argv[1:]
    import jupyter_book.sphinx
    from jupyter_book.cli.main import main as jupyter_book_main

    build_sphinx = jupyter_book.sphinx.build_sphinx

    def with_jobs(*args, **kwargs):
        kwargs["jobs"] = jobs
        return build_sphinx(*args, **kwargs)

    jupyter_book.sphinx.build_sphinx = with_jobs  # the command imports it from there when it runs
    try:
        jupyter_book_main(arguments, standalone_mode=False)
    except SystemExit as exc:  # the command exits with its status
        return exc.code if isinstance(exc.code, int) else 1
    return 0


#: Extensions the book loads that do not declare their parallel safety, and are safe (see the module's notes).
SAFE_UNDECLARED = ("sphinx_multitoc_numbering",)


def setup(app) -> dict:
    """Sphinx extension: declare :data:`SAFE_UNDECLARED` safe for parallel reading and writing.

    Parameters
    ----------
    app : sphinx.application.Sphinx
        The application; list this module after ``sphinx_external_toc``
        (``extra_extensions`` come after jupyter-book's own).

    Returns
    -------
    dict
        This extension's own metadata (parallel-safe).
    """
    for name in SAFE_UNDECLARED:
        extension = app.extensions.get(name)
        if extension is not None and extension.parallel_read_safe is None:
            extension.parallel_read_safe = True
            extension.parallel_write_safe = True
    return {"parallel_read_safe": True, "parallel_write_safe": True}


if __name__ == "__main__":
    sys.exit(main())

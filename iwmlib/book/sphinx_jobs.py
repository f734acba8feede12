"""``jupyter-book`` with Sphinx's parallel build: ``python -m iwmlib.book.sphinx_jobs JOBS ARGUMENTS...``.

jupyter-book 1's command line has no option for Sphinx's ``-j``, though
its ``build_sphinx`` takes one (``jobs``). This runs the command line
(``ARGUMENTS`` as for ``jupyter-book``) with ``jobs=JOBS``, so that Sphinx
reads and writes the pages ``JOBS`` at a time: the book's build is
otherwise one process on one core, the last step of ``make book``. Every
extension the book loads declares itself safe for that (a Sphinx warning,
an error under ``-W``, would say if one did not; the book's ``_config.yml``
leaves out jupyter-book's ``sphinx_multitoc_numbering``, which does not
declare it and numbers nothing in a book whose table of contents is not
numbered).
"""

from __future__ import annotations

import sys

__all__ = ["main"]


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


if __name__ == "__main__":
    sys.exit(main())

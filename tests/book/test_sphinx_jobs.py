"""iwmlib.book.sphinx_jobs: jupyter-book's command line with Sphinx's parallel build."""

import jupyter_book.cli.main
import jupyter_book.sphinx
import pytest
import yaml

from iwmlib.book import chapters, sphinx_jobs


def test_the_command_runs_with_sphinxs_jobs_set(monkeypatch):
    seen = {}

    def fake_build_sphinx(*args, **kwargs):
        seen.update(kwargs)
        return 0

    def fake_main(arguments, standalone_mode=True):  # what jupyter-book's build does: import, then call
        from jupyter_book.sphinx import build_sphinx

        seen["arguments"] = arguments
        build_sphinx("src", "out", jobs=None)
        raise SystemExit(0)

    monkeypatch.setattr(jupyter_book.sphinx, "build_sphinx", fake_build_sphinx)
    monkeypatch.setattr(jupyter_book.cli.main, "main", fake_main)
    assert sphinx_jobs.main(["2", "build", "--all", "book"]) == 0
    assert seen["jobs"] == 2 and seen["arguments"] == ["build", "--all", "book"]


@pytest.mark.parametrize("argv", [[], ["0", "build"], ["two", "build"]])
def test_a_bad_job_count_is_refused(argv, capsys):
    assert sphinx_jobs.main(argv) == 2
    assert "JOBS a positive integer" in capsys.readouterr().err


def test_the_extension_declares_multitoc_numbering_safe_and_the_book_loads_it():
    class Extension:
        parallel_read_safe = None
        parallel_write_safe = True

    class App:
        extensions = {"sphinx_multitoc_numbering": Extension()}

    app = App()
    assert sphinx_jobs.setup(app) == {"parallel_read_safe": True, "parallel_write_safe": True}
    assert app.extensions["sphinx_multitoc_numbering"].parallel_read_safe is True
    config = yaml.safe_load((chapters.project_root() / "_config.yml").read_text(encoding="utf-8"))
    assert "iwmlib.book.sphinx_jobs" in config["sphinx"]["extra_extensions"]
    toc = yaml.safe_load((chapters.project_root() / "_toc.yml").read_text(encoding="utf-8"))
    assert all(part.get("numbered", False) is False for part in toc["parts"])  # it numbers nothing here

# iwm-inerter: `make book` builds the book, `make test` runs the tests.
# Both create .venv from the pinned requirements.txt first if needed.

# Python used to create the venv: python3.11 if present, else python3.
PYTHON ?= $(shell command -v python3.11 2>/dev/null || command -v python3)
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

# Numba keeps the compiled loops of iwmlib here, in the environment: they are compiled once, when the
# environment is made (iwmlib.optimise.warm), not by every fresh clone's first build (about 15 s).
# Numba recompiles a loop whose source changed.
export NUMBA_CACHE_DIR := $(CURDIR)/$(VENV)/numba-cache

PYTEST_ARGS ?=
# two pytest-xdist workers; the modules that share a session object stay together (tests/conftest.py)
PYTEST_JOBS ?= -n 2 --dist loadgroup
BOOK_CMD    ?= $(BIN)/iwm reproduce --profile full
PDF_CMD     ?= $(BIN)/python -m iwmlib.book.pdf --profile full

.PHONY: all venv test lint book book-students pdf assets bench bench-studies bench-methods clean

all: test book

venv: $(STAMP)

$(STAMP): requirements.txt pyproject.toml
	@test -n "$(PYTHON)" || { echo "error: no python3.11 or python3 found; run make PYTHON=/path/to/python3.11" >&2; exit 1; }
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install -r requirements.txt
	$(BIN)/pip install --no-deps -e .
	$(BIN)/python -c "from iwmlib.optimise.warm import compile_loops; compile_loops()"
	touch $@

test: $(STAMP)
	$(BIN)/python -m pytest $(PYTEST_JOBS) $(PYTEST_ARGS)

lint: $(STAMP)
	$(BIN)/ruff check iwmlib tests benchmarks
	$(BIN)/ruff format --check iwmlib tests benchmarks
	$(BIN)/mypy

book: $(STAMP)
	$(BOOK_CMD)
	@test -f _build/html/index.html || { echo "error: _build/html/index.html was not built" >&2; exit 1; }
	@echo "Book built: _build/html/index.html"

# The students' edition: every exercise, no solution (from the chapters `make book` executed,
# or executing them first on a fresh clone).
book-students: $(STAMP)
	$(BIN)/iwm reproduce --profile full --edition students
	@test -f _build/html-students/index.html || { echo "error: _build/html-students/index.html was not built" >&2; exit 1; }
	@echo "Students' edition built: _build/html-students/index.html"

# The whole book as one PDF (_build/pdf/book.pdf), printed by Debian's headless
# Chromium from the executed chapters (only missing chapters are run first).
pdf: $(STAMP)
	$(PDF_CMD)

# MathJax, require.js and the widget renderer for the book (also done by `make book`).
assets: $(STAMP)
	$(BIN)/python -m iwmlib.book.assets _build/assets

bench: $(STAMP)
	$(BIN)/python benchmarks/bench_indices.py

bench-studies: $(STAMP)
	$(BIN)/python benchmarks/bench_studies.py

# both optimisers at full profile, recorded for the reproducibility page (about an hour)
bench-methods: $(STAMP)
	$(BIN)/python benchmarks/bench_studies.py --method fast --output benchmarks/results/studies-full-fast.json
	$(BIN)/python benchmarks/bench_studies.py --method paper --output benchmarks/results/studies-full-paper.json

clean:
	rm -rf _build

# Jupyter Book 1 configuration for iwm-inerter.
# Notebooks are executed beforehand (papermill), never by the book build,
# and everything must build offline with `jupyter-book build -W -n --keep-going .`.

title: "iwm-inerter: inerter-integrated absorbers for an in-wheel motor"
author: "iwm-inerter contributors"
copyright: "2024"
logo: ""

# Build only the files listed in _toc.yml, and keep stray files (caches,
# scratch outputs, the venv, the library and test sources) out of the build.
only_build_toc_files: true
exclude_patterns:
  - "**/.*"
  - ".*"
  - ".venv"
  - ".pytest_cache"
  - "_build"
  - "**/.ipynb_checkpoints"
  - "results"
  - "benchmarks"
  - "tests"
  - "iwmlib"
  - "README.md"
  - "build"
  - "*.egg-info"
  - "notebooks"
  - "book/chapters/*.papermill.ipynb"

execute:
  execute_notebooks: "off"

# References: sphinxcontrib-bibtex (pinned with jupyter-book 1).
bibtex_bibfiles:
  - book/references.bib

parse:
  myst_enable_extensions:
    - dollarmath
    - amsmath
    - colon_fence

# The PDF is printed by Chromium from the HTML pages (make pdf), not by LaTeX: no sphinx_jupyterbook_latex,
# which also does not declare itself safe for Sphinx's parallel build (iwmlib.book.sphinx_jobs)
latex:
  use_jupyterbook_latex: false

html:
  use_edit_page_button: false
  use_repository_button: false
  use_issues_button: false
  home_page_in_navbar: true

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  colab_url: ""
  deepnote_url: ""
  thebe: false

# No repository links: leave the URL empty rather than a placeholder.
repository:
  url: ""
  path_to_book: ""
  branch: main

sphinx:
  # Serves MathJax and the widget renderer from _static/vendor when the build
  # fetched them (iwmlib.book.assets, run by `iwm reproduce` before the build);
  # otherwise leaves Sphinx's and myst-nb's CDN defaults.
  # sphinx_exercise: exercises and solutions (gated, so solutions hold executed code);
  # iwmlib.book.editions drops the solutions in the students' edition (make book-students).
  # sphinx.ext.autodoc + numpydoc + iwmlib.book.apidoc: the API reference (the part "Library").
  # iwmlib.book.sphinx_jobs: Sphinx builds on both cores (see that module)
  extra_extensions:
    - iwmlib.book.sphinx_jobs
    - iwmlib.book.assets
    - sphinx_exercise
    - iwmlib.book.editions
    - sphinx.ext.autodoc
    - numpydoc
    - iwmlib.book.apidoc
  config:
    suppress_warnings: []
    autodoc_typehints: none
    autodoc_member_order: bysource
    add_module_names: false
    numpydoc_show_class_members: false
    numpydoc_xref_param_type: false
    # Markdown that a cell displays is read as MyST (dollar maths in chapter 0's table of admittances)
    nb_render_markdown_format: myst
    bibtex_reference_style: author_year
    # figure captions name the paper's figure; iwm.css hides Sphinx's running number
    html_static_path: ["book/_static"]
    html_css_files: ["iwm.css"]

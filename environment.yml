# conda / Binder environment for iwm-inerter.
# The exact pins live in requirements.txt; this file only provides Python and pip.
name: iwm-inerter
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -r requirements.txt
      - -e .

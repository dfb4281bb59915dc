# Software of every rule (used with --use-conda; the README's pip install gives the same).
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -e ../..

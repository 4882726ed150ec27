# The software of every rule: Python 3.11 and the pinned packages of environment.lock.
# The default run uses the environment you installed from environment.lock (README quick start);
# `snakemake --use-conda` builds this one instead.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -r ../../environment.lock

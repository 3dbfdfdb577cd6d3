# The student environment for conda / mamba and for Binder (which reads this file at the root):
# what running and presenting the course needs, nothing of the tests, CI or website.
#   conda env create -f environment.yml && conda activate rotations-quaternions
# The same packages and ranges as pyproject.toml's dependencies and its `course` extra
# (tests/test_packaging.py keeps them in step). The test tools stay in pyproject's extras:
# `python course.py test` installs them into .venv. On a JupyterHub or Binder, repo2docker's own
# base environment brings jupyterhub-singleuser.
name: rotations-quaternions
channels:
  - conda-forge
dependencies:
  - python=3.12  # one version: repo2docker (Binder) reads it only in this form
  - pip
  # rotlib's runtime
  - numpy>=2.0
  - sympy>=1.13
  - matplotlib>=3.11.2
  # the course
  - jupyterlab>=4.6,<5
  - ipykernel>=6.29
  - ipywidgets>=8.1
  - scipy>=1.17.1
  - pip:
      - jupyterlab-rise>=0.43
      - nbgitpuller>=1.3
      - -e .

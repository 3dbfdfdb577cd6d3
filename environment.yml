# The course environment for conda / mamba and for Binder (which reads this file at the root).
#   conda env create -f environment.yml && conda activate rotations-quaternions
# Same packages and version ranges as pyproject.toml (tests/test_packaging.py keeps them in step).
name: rotations-quaternions
channels:
  - conda-forge
dependencies:
  - python=3.12  # one version: repo2docker (Binder) reads it only in this form
  - pip
  # rotlib's runtime
  - numpy>=1.26,<3
  - sympy>=1.13,<2
  - matplotlib>=3.10.8,<4
  # the course
  - jupyterlab>=4.6,<5
  - ipykernel>=7.4,<8
  - ipywidgets>=8.1,<9
  # the tests
  - pytest>=8.0,<10
  - hypothesis>=6.100,<7
  - scipy>=1.17,<2
  - ruff>=0.17,<0.18
  - nbformat>=5.11,<6
  - nbclient>=0.11,<0.12
  - check-jsonschema>=0.39,<0.40
  - pypdf>=6.1,<7
  - pip:
      - jupyterlab-rise>=0.43,<1
      - jupyter-server-mathjax>=0.2.6,<0.3
      - nbgitpuller>=1.3,<2
      - playwright>=1.65,<2
      - jupyterhub>=6.1,<7
      - nbval>=0.11,<0.12
      - -e .

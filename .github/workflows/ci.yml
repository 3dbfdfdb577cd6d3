# CI for the course and its forks: on every push and pull request, a clean checkout runs
# .ci/run, which installs what the tests need and runs exactly the README's test command
# (`python3 course.py test`), the same script the project's own CI runs.
name: CI

on:
  push:
  pull_request:

permissions:
  contents: read

jobs:
  test:
    runs-on: ubuntu-latest
    timeout-minutes: 60
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: Set up and run the whole test suite (.ci/run)
        run: bash .ci/run

  # The course on the oldest versions pyproject.toml admits (.ci/minimum-versions.txt): rotlib's
  # unit tests and strict nbval of the notebooks that found the raised bounds.
  minimum-versions:
    runs-on: ubuntu-latest
    timeout-minutes: 20
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: Unit tests and notebooks on the minimum versions (.ci/minimum-versions)
        run: bash .ci/minimum-versions

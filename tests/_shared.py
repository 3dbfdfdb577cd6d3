"""What the tests of one run build once and share, and how the run is spread over processes.

``course.py test`` runs pytest on two pytest-xdist workers (``--dist loadgroup``). Each worker is a
process of its own, so a session fixture would be built once per worker: ``once`` makes an
expensive, read-only build (the editions, the exports) once per run instead, in a folder both
workers see, under a file lock. Without xdist it is an ordinary build into the session's
temporary folder.

The work is spread in units (``unit``): every test of a module in one unit, so that a module's
fixtures (a JupyterLab server, a Chromium) start once on one worker, and a notebook's strict-nbval
cells, which share one kernel, in one unit. A test that is a unit of its own says so with
``pytest.mark.xdist_group`` (each notebook of the browser test, say). ``order`` puts the long
units first, the longest-processing-time rule: the two workers then finish at about the same time.
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Callable
from pathlib import Path

try:
    import fcntl
except ImportError:  # Windows: no lock, so no sharing; each worker builds its own
    fcntl = None

# Rough seconds a unit takes on 2 busy cores (a full run's --junitxml, summed per unit); only the
# order of the work depends on them (a wrong figure makes a run slower, never wrong). Units not
# named take about DEFAULT_S per test.
UNIT_S = {
    "tests/test_site.py": 180.0,
    "tests/test_hub.py": 80.0,
    "tests/test_handouts.py": 75.0,
    "tests/test_plot_demos.py": 45.0,
    "tests/test_editions.py": 30.0,
    "tests/test_release.py": 25.0,
    "tests/test_refresh.py": 10.0,
}
PREFIX_S = {  # units named by their first words: {prefix: seconds}
    "browser ": 110.0,
    "student nbval ": 15.0,
    "notebooks/": 10.0,
}
DEFAULT_S = 0.05


def workers_share(tmp_path_factory) -> Path:
    """The folder every worker of this run sees (the session's own without xdist)."""
    base = tmp_path_factory.getbasetemp()
    return base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base


def once(tmp_path_factory, name: str, build: Callable[[Path], object]) -> Path:
    """``build(folder)`` once per run into ``<shared>/<name>``, whichever worker asks first; the
    others wait for it and get the same folder. A build that failed is tried again by the next
    worker that asks (and fails there too, with its own error)."""
    share = workers_share(tmp_path_factory)
    folder = share / name
    done = share / f"{name}.done"
    if fcntl is None and os.environ.get("PYTEST_XDIST_WORKER"):
        folder = tmp_path_factory.getbasetemp() / name  # this worker's own build
        done = folder.with_suffix(".done")
    with open(share / f"{name}.lock", "w") as lock:
        if fcntl is not None:
            fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file is closed
        if not done.exists():
            if folder.exists():
                shutil.rmtree(folder)  # what a failed build left
            folder.mkdir(parents=True)
            build(folder)
            done.touch()
    return folder


def unit(nodeid: str) -> str:
    """The unit of work of a test without an xdist_group mark: its file."""
    return nodeid.split("::", 1)[0]


def unit_seconds(name: str, tests: int) -> float:
    if name in UNIT_S:
        return UNIT_S[name]
    for prefix, seconds in PREFIX_S.items():
        if name.startswith(prefix):
            return seconds
    return DEFAULT_S * tests


def order(groups: list[str]) -> list[int]:
    """The indices of the tests (given by their unit's name, in collection order) with the units
    in decreasing estimated time, each unit's tests kept together in their order."""
    first: dict[str, int] = {}
    counts: dict[str, int] = {}
    for i, g in enumerate(groups):
        first.setdefault(g, i)
        counts[g] = counts.get(g, 0) + 1
    rank = {g: (-unit_seconds(g, counts[g]), first[g]) for g in first}
    return sorted(range(len(groups)), key=lambda i: (rank[groups[i]], i))

"""Fixtures and the hypothesis profile for rotlib's tests.

The helpers and strategies live in ``_reference.py`` (imported by the test files); here are the
seeded fixtures and the deterministic hypothesis profile.

* ``HYPOTHESIS_PROFILE=ci`` (default): derandomized, no deadline, no example database, so every
  run tests the same examples;
* ``HYPOTHESIS_PROFILE=dev``: random examples, 500 per test, for hunting bugs locally.
"""

from __future__ import annotations

import os
from pathlib import Path

import _shared
import numpy as np
import pytest
from _reference import EDGE_ROTVECS, N_RANDOM, SEED, scipy_random
from hypothesis import settings
from scipy.spatial.transform import Rotation

settings.register_profile("ci", derandomize=True, deadline=None, database=None, print_blob=True)
settings.register_profile("dev", deadline=None, max_examples=500)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


# --- fixtures -----------------------------------------------------------------------------------


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(SEED)


@pytest.fixture(scope="session")
def sp_random() -> Rotation:
    """N_RANDOM seeded random rotations from scipy (the oracle's own sampler)."""
    return scipy_random(N_RANDOM, SEED)


@pytest.fixture(scope="session")
def sp_edges() -> Rotation:
    return Rotation.from_rotvec(EDGE_ROTVECS)


@pytest.fixture(scope="session")
def sp_all(sp_random, sp_edges) -> Rotation:
    """The random rotations followed by the edge cases."""
    return Rotation.concatenate([sp_random, sp_edges])


# --- the editions (tools/editions.py), built once for every test that reads them ----------------


@pytest.fixture(scope="session")
def editions(tmp_path_factory) -> dict[str, Path]:
    """One full `course.py build` (student, site, instructor) into a temporary folder, with a
    repository and a hub given (so that the site has its launch links), once per run however
    many workers ask (tests/_shared.py; the tests only read it): {edition: folder}.
    ROTLIB_EDITIONS=student,instructor builds only those (for a quick local run)."""
    import _editions

    only = tuple(os.environ.get("ROTLIB_EDITIONS", ",".join(_editions.ed.EDITIONS)).split(","))
    folder = _shared.once(
        tmp_path_factory, "editions-" + "-".join(only), lambda out: _editions.build(out, only)
    )
    return {e: folder / e for e in _editions.ed.EDITIONS if (folder / e).is_dir()}


# --- spreading the run over pytest-xdist's workers (tests/_shared.py) ---------------------------


def pytest_collection_modifyitems(config, items):
    """With ``--dist loadgroup``: every test without an xdist_group mark joins its file's unit,
    and the units go longest first."""
    # (on a worker, xdist has set dist to "no" and says loadgroup apart)
    if not getattr(config.option, "loadgroup", False):
        return
    groups = []
    for item in items:
        marks = [m.args[0] for m in item.iter_markers("xdist_group") if m.args]
        if not marks:
            marks = [_shared.unit(item.nodeid)]
            item.add_marker(pytest.mark.xdist_group(marks[0]))
        groups.append("_".join(sorted(marks)))
    items[:] = [items[i] for i in _shared.order(groups)]

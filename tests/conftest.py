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
    repository and a hub given (so that the site has its launch links): {edition: folder}.
    ROTLIB_EDITIONS=student,instructor builds only those (for a quick local run)."""
    import _editions

    only = tuple(os.environ.get("ROTLIB_EDITIONS", ",".join(_editions.ed.EDITIONS)).split(","))
    return _editions.build(tmp_path_factory.mktemp("editions"), only)

"""One build of the course's editions for the tests (tools/editions.py), with a repository and a
hub given so that the site has its launch links."""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))
import editions as ed  # noqa: E402

SITE_REPO = "https://github.com/example-org/rotations-course"
SITE_HUB = "https://hub.example.edu/"


def build(out: Path, only: tuple[str, ...] = ed.EDITIONS) -> dict[str, Path]:
    """`course.py build --repo SITE_REPO --hub SITE_HUB` into ``out``: {edition: folder}."""
    return ed.build(out, only, repo=SITE_REPO, hub=SITE_HUB, progress=lambda line: None)

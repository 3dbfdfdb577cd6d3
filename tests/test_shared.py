"""tests/_shared.py: one build per run for both workers, and the longest units first."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import _shared
import pytest

HERE = Path(__file__).resolve().parent


class Factory:
    """What ``once`` reads of pytest's tmp_path_factory: the session's own temporary folder."""

    def __init__(self, base: Path):
        base.mkdir(parents=True, exist_ok=True)
        self.base = base

    def getbasetemp(self) -> Path:
        return self.base


WORKER = textwrap.dedent(
    """
    import sys, time
    from pathlib import Path
    sys.path.insert(0, {here!r})
    import _shared

    class Factory:
        def getbasetemp(self):
            base = Path({base!r}) / sys.argv[1]
            base.mkdir(parents=True, exist_ok=True)
            return base

    def build(out):
        with open(Path({base!r}) / "builds.txt", "a") as log:
            log.write(sys.argv[1] + "\\n")
        time.sleep(1.0)  # long enough for the other worker to ask meanwhile
        (out / "made-by").write_text(sys.argv[1])

    print(_shared.once(Factory(), "thing", build))
    """
)


@pytest.mark.skipif(_shared.fcntl is None, reason="no file lock on this system")
def test_two_workers_asking_at_once_get_one_build(tmp_path):
    script = tmp_path / "worker.py"
    script.write_text(WORKER.format(here=str(HERE), base=str(tmp_path)))
    procs = [
        subprocess.Popen(
            [sys.executable, str(script), gw],
            stdout=subprocess.PIPE,
            text=True,
            env={**os.environ, "PYTEST_XDIST_WORKER": gw},
        )
        for gw in ("gw0", "gw1")
    ]
    folders = [p.communicate(timeout=60)[0].strip() for p in procs]
    assert [p.returncode for p in procs] == [0, 0]
    assert folders[0] == folders[1] == str(tmp_path / "thing")  # the run's shared folder
    builds = (tmp_path / "builds.txt").read_text().split()
    assert len(builds) == 1, builds
    assert (tmp_path / "thing" / "made-by").read_text() == builds[0]


def test_without_xdist_the_build_is_the_sessions_own_and_runs_once(tmp_path, monkeypatch):
    monkeypatch.delenv("PYTEST_XDIST_WORKER", raising=False)
    calls = []
    factory = Factory(tmp_path / "session")
    first = _shared.once(factory, "thing", calls.append)
    again = _shared.once(factory, "thing", calls.append)
    assert first == again == tmp_path / "session" / "thing"
    assert calls == [first]


def test_a_failed_build_is_built_again_from_nothing(tmp_path, monkeypatch):
    monkeypatch.delenv("PYTEST_XDIST_WORKER", raising=False)
    factory = Factory(tmp_path)

    def broken(out: Path) -> None:
        (out / "half").write_text("left by a failed build")
        raise RuntimeError("the build broke")

    with pytest.raises(RuntimeError, match="the build broke"):
        _shared.once(factory, "thing", broken)
    seen = []
    folder = _shared.once(factory, "thing", lambda out: seen.append(sorted(out.iterdir())))
    assert seen == [[]], "the second build starts from an empty folder"
    assert folder.is_dir()


def test_units_go_longest_first_and_keep_their_tests_together_in_order():
    groups = [
        "tests/test_sym.py",
        "notebooks/05_quaternion_algebra.ipynb",
        "tests/test_sym.py",
        "browser 00_index.ipynb",
        "notebooks/05_quaternion_algebra.ipynb",
        "tests/test_site.py",
        "tests/test_sym.py",
    ]
    order = _shared.order(groups)
    assert sorted(order) == list(range(len(groups)))
    assert [groups[i] for i in order] == [
        "tests/test_site.py",  # 180 s
        "browser 00_index.ipynb",  # 110 s
        "notebooks/05_quaternion_algebra.ipynb",  # 10 s
        "notebooks/05_quaternion_algebra.ipynb",
        "tests/test_sym.py",  # 3 tests, a few tenths of a second
        "tests/test_sym.py",
        "tests/test_sym.py",
    ]
    # within a unit, the tests keep the order pytest collected them in
    sym = [i for i in order if groups[i] == "tests/test_sym.py"]
    assert sym == [0, 2, 6]


def test_a_unit_without_an_estimate_counts_its_tests():
    assert _shared.unit_seconds("tests/test_x.py", 40) == pytest.approx(40 * _shared.DEFAULT_S)
    assert _shared.unit_seconds("tests/test_x.py", 40) > _shared.unit_seconds("tests/test_y.py", 3)
    assert _shared.unit("tests/test_x.py::test_a[1]") == "tests/test_x.py"
    assert _shared.unit("notebooks/05_quaternion_algebra.ipynb::Cell 3") == (
        "notebooks/05_quaternion_algebra.ipynb"
    )

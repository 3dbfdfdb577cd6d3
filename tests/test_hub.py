"""The course on a real JupyterHub: five students, one nbgitpuller link, their own kernels.

A throw-away JupyterHub on 127.0.0.1 (tools/hub_test_config.py: DummyAuthenticator,
SimpleLocalProcessSpawner with the students' homes under a temporary folder,
configurable-http-proxy in front) and a bare git repository standing in for GitHub: the
instructor's checkout (this checkout's files, tests/_git_course.py) runs ``course.py release``
and pushes main and the branch ``student`` to it. The test, as a class would use the hub:

1. creates five students through the hub's REST API and starts their servers (timed);
2. each student logs in (DummyAuthenticator's form) and follows the link that
   ``tools/hub_link.py`` builds for the branch ``student``: the hub sends them to their own
   server, nbgitpuller's page there starts the clone (the page's script calls ``git-pull/api``
   and streams its progress; the test does the same) and then sends them on to ``urlpath``, the
   index notebook in JupyterLab; the course must be in the student's home, ``urlpath`` must
   name that notebook, and nothing the student received (every notebook's cells, every text
   file in their home, their clone's git objects) may hold a worked solution or a speaker note;
3. all five run the heaviest notebook at once, each on a kernel of their own server (started
   through the server's sessions API, driven over its kernel websocket, as JupyterLab does), and
   the outputs are compared with the stored ones by strict nbval's own comparison (text outputs
   equal after the sanitizers in tools/nbval_sanitize.cfg; images not compared); each kernel
   must import rotlib from that student's own copy of the course;
4. the memory (RSS from /proc) of each student's server and kernel after that notebook, and the
   kernel's CPU time for it, are measured;
5. one student edits a notebook and saves it, the instructor commits a change to the same
   notebook and a new notebook (with a solution and a speaker note) to main, releases and
   pushes the branch, the student follows the link again: the update arrived, the student's
   edit is still there (nbgitpuller commits the student's changes and merges the instructor's
   with ``-Xours``), and the new solution and note did not;
6. the numbers go to build/hub_results.md (a report; nothing is asserted about time). The
   figures recorded in the repository, benchmarks/hub_results.md, are refreshed on purpose:
   ``ROTLIB_HUB_REPORT=benchmarks/hub_results.md python3 course.py test tests/test_hub.py``
   (a test run leaves the tracked files as they were).

The machinery (the hub, a student's browser session, a kernel over its websocket, the /proc
readings) is tests/_hub.py; the output comparison tests/_outputs.py (tests/test_outputs.py).
Every process the test starts is stopped by its process id whatever happens: the hub's process
group, then every process still carrying this hub's marker in its environment (the proxy, the
single-user servers, their kernels). Every wait has a timeout, and the whole test a budget
(SIGALRM). Skipped, with the reason, only when configurable-http-proxy (npm) is not installed;
.ci/run installs it.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import nbformat
import pytest
from _git_course import git, leaks
from _hub import (
    PULL_S,
    Hub,
    RemoteKernel,
    Student,
    cpu_seconds,
    disk_mb,
    hub_link,
    proc_status,
    release,
    write_report,
)
from _outputs import run_notebook, source

ROOT = Path(__file__).resolve().parent.parent
# where the report goes (relative to the repository); build/ is git-ignored
RESULTS = ROOT / os.environ.get("ROTLIB_HUB_REPORT", "build/hub_results.md")

STUDENTS = [f"student{n}" for n in range(1, 6)]
COURSE = "rotations-course"  # the remote's name, so the folder each student gets
INDEX = "notebooks/00_index.ipynb"
# the heaviest notebook: the largest kernel after a run (each notebook on a fresh kernel, RSS:
# 04 about 200 MB, 09 200, 08 190, 06 180, 02 and 03 170, 07 170, 01 160, 05 160, 00 65), so the
# sizing numbers are the worst case of a class that works through the course in step
HEAVIEST = "notebooks/04_axis_angle.ipynb"
EDITED = "notebooks/01_rotation_matrix.ipynb"
WEEK2 = "notebooks/10_week_2.ipynb"  # the instructor's update adds it
NOTE = "My note: R.T undoes R, so the inverse of a rotation is free."
ANSWERS = "exercise 3: 90 degrees\n"
TEST_BUDGET_S = 420  # the whole test body (about a minute on 2 cores)

needs_proxy = pytest.mark.skipif(
    shutil.which("configurable-http-proxy") is None,
    reason="configurable-http-proxy is not installed (npm install -g configurable-http-proxy; "
    ".ci/run does this): the hub test needs JupyterHub's proxy",
)


@pytest.fixture(scope="module")
def hub(tmp_path_factory):
    h = Hub.start(tmp_path_factory.mktemp("hub"), COURSE)
    try:
        yield h
    finally:
        h.stop()


@pytest.fixture
def budget():
    """A cap on the whole test body (each step has its own, smaller timeouts)."""

    def expired(signum, frame):
        raise TimeoutError(f"the hub test ran over its {TEST_BUDGET_S} s budget")

    previous = signal.signal(signal.SIGALRM, expired)
    signal.alarm(TEST_BUDGET_S)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


def first_click(student: Student, link: str) -> dict:
    student.login()
    result = student.follow(link)
    index = student.hub.home(student.name) / COURSE / INDEX
    deadline = time.monotonic() + PULL_S
    while not index.exists():  # the stream said 'finished': the clone must be complete
        assert time.monotonic() < deadline, f"{index} did not appear"
        time.sleep(0.2)
    return result


def heaviest_notebook(student: Student) -> dict:
    """Run HEAVIEST on the student's own kernel; compare outputs; measure the processes."""
    path = f"{COURSE}/{HEAVIEST}"
    nb = student.get(f"api/contents/{path}", params={"content": "1"})["content"]
    kernel = RemoteKernel(student, path)
    try:
        kpid = kernel.pid()
        cpu0, t0 = cpu_seconds(kpid), time.monotonic()
        problems = run_notebook(kernel.execute, nb)
        wall, cpu = time.monotonic() - t0, cpu_seconds(kpid) - cpu0
        where, _ = kernel.execute("import rotlib\nprint(rotlib.__file__)")
        return {
            "problems": problems,
            "wall_s": wall,
            "kernel_cpu_s": cpu,
            "kernel": proc_status(kpid),
            "server": proc_status(student.hub.server_pid(student.name)),
            "rotlib": "".join(o.get("text", "") for o in where).strip(),
            "reconnects": kernel.reconnects,
        }
    finally:
        kernel.close()


def student_edits(student: Student) -> None:
    """A cell of their own at the end of EDITED, saved as JupyterLab saves it, and a file."""
    nb = student.get(f"api/contents/{COURSE}/{EDITED}", params={"content": "1"})["content"]
    nb["cells"].append(
        {"cell_type": "markdown", "id": "student-note", "metadata": {}, "source": NOTE}
    )
    student.send(
        "PUT",
        f"api/contents/{COURSE}/{EDITED}",
        json={"type": "notebook", "format": "json", "content": nb},
    )
    student.send(
        "PUT",
        f"api/contents/{COURSE}/my_answers.txt",
        json={"type": "file", "format": "text", "content": ANSWERS},
    )


def instructor_updates(hub: Hub) -> str:
    """A clarified title in EDITED and a new notebook (a solution, a speaker note), committed,
    released and pushed; the new title."""
    work = hub.instructor
    text = (work / EDITED).read_text(encoding="utf-8")
    title = json.loads(text)["cells"][0]["source"][0]  # '# 01 · The rotation matrix\n'
    encoded = json.dumps(title, ensure_ascii=False)[1:-1]
    assert encoded in text
    new_title = title.rstrip("\n") + " (revised)\n"
    text = text.replace(encoded, json.dumps(new_title, ensure_ascii=False)[1:-1], 1)
    (work / EDITED).write_text(text, encoding="utf-8")
    v4 = nbformat.v4
    week2 = v4.new_notebook(
        cells=[
            v4.new_markdown_cell("# 10 · Week 2\n\nExercise 4 is due on Friday."),
            v4.new_code_cell("# Worked solution\nanswer = 4", metadata={"tags": ["solution"]}),
            v4.new_markdown_cell(
                "Say: 4 is the one they ask about.", metadata={"slideshow": {"slide_type": "notes"}}
            ),
        ],
        metadata={"course": {"summary": "What is due in week 2.", "minutes": 5}},
    )
    nbformat.write(week2, work / WEEK2)
    git(work, "add", "-A", env=hub.git_env)
    git(work, "commit", "-q", "-m", "Week 2: title, announcement", env=hub.git_env)
    release(work, hub.git_env)
    return new_title.rstrip("\n")


def check_first_clicks(hub: Hub, students: list[Student], clicks: list[dict]) -> None:
    tracked = git(hub.remote, "ls-tree", "-r", "--name-only", "student", env=hub.git_env).split()
    assert INDEX in tracked and HEAVIEST in tracked and EDITED in tracked
    want = git(hub.remote, "rev-parse", "student", env=hub.git_env)
    for student, click in zip(students, clicks, strict=True):
        course = hub.home(student.name) / COURSE
        assert click["targetpath"] == COURSE, f"the link clones into {click['targetpath']}"
        assert click["branch"] == "student", f"the link asks for branch {click['branch']}"
        assert click["repo"] == hub.remote_url
        head = git(course, "rev-parse", "HEAD", env=hub.git_env)
        assert head == want, f"{student.name} has {head}, the remote's student is {want}"
        missing = [f for f in tracked if not (course / f).is_file()]
        assert not missing, f"{student.name}'s copy lacks {missing[:10]}"
        # the student edition, and nothing of the answer key
        assert len(list((course / "notebooks").glob("*.ipynb"))) >= 10
        found = leaks(hub.home(student.name), hub.instructor, hub.git_env)
        assert not found, f"{student.name} received:\n" + "\n".join(found[:20])
        # the link opens the index notebook of the clone, in JupyterLab
        assert click["path"] == f"lab/tree/{COURSE}/{INDEX}", click["path"]
        assert click["landing"].status_code == 200, click["landing"].url
        assert "JupyterLab" in click["landing"].text
        opened = click["path"].removeprefix("lab/tree/")
        index = student.get(f"api/contents/{opened}", params={"content": "0"})
        assert index["type"] == "notebook", index


@needs_proxy
def test_course_on_a_hub(hub, budget):
    t_start = time.monotonic()
    ready, start_cpu = hub.start_servers(STUDENTS)
    link = hub_link(
        hub.url, repo=hub.remote_url, branch="student", root=hub.instructor, allow_local_repo=True
    )
    students = [Student(hub, name) for name in STUDENTS]
    try:
        # every student clicks the link (at the same time, as at the start of a class)
        with ThreadPoolExecutor(len(students)) as pool:
            clicks = list(pool.map(lambda s: first_click(s, link), students))
        check_first_clicks(hub, students, clicks)
        # every student runs the heaviest notebook on their own kernel, all at once
        t_nb = time.monotonic()
        with ThreadPoolExecutor(len(students)) as pool:
            runs = list(pool.map(heaviest_notebook, students))
        concurrent_wall = time.monotonic() - t_nb
        for student, run in zip(students, runs, strict=True):
            problems = "\n".join(run["problems"])
            assert not problems, f"{student.name}, {HEAVIEST}:\n{problems}"
            own = str(hub.home(student.name) / COURSE / "rotlib")
            assert run["rotlib"].startswith(own), (
                f"{student.name}'s kernel imports rotlib from {run['rotlib']}, not from {own}"
            )
        fixed = hub.fixed_rss()  # hub and proxy: the fixed cost
        # one student edits, the instructor updates, the student clicks again
        first = students[0]
        course = hub.home(first.name) / COURSE
        student_edits(first)
        new_title = instructor_updates(hub)
        result = first.follow(link)
        merged = json.loads((course / EDITED).read_text(encoding="utf-8"))
        title = source(merged["cells"][0]).splitlines()[0]
        assert title == new_title, (
            f"the instructor's update did not arrive: title {title!r}\n" + result["output"][-2000:]
        )
        assert (course / WEEK2).is_file(), "the instructor's new notebook did not arrive"
        found = leaks(hub.home(first.name), hub.instructor, hub.git_env)
        assert not found, "after the update:\n" + "\n".join(found[:20])
        assert any(source(c) == NOTE for c in merged["cells"]), "the student's cell was lost"
        answers = course / "my_answers.txt"
        assert answers.is_file() and answers.read_text() == ANSWERS, "the student's file changed"
        log = git(course, "log", "--format=%an: %s", "-5", env=hub.git_env)
        assert "nbgitpuller: Automatic commit by nbgitpuller" in log, log
        nbformat.validate(nbformat.from_dict(merged))  # the merged notebook is still valid
    finally:
        for student in students:
            student.close()
    measured = {
        "ready": ready,
        "start_cpu": start_cpu,
        "runs": runs,
        "disk": {name: disk_mb(hub.home(name)) for name in STUDENTS},
        "concurrent_wall": concurrent_wall,
        "fixed": fixed,
        "total_s": time.monotonic() - t_start,
    }
    write_report(RESULTS, HEAVIEST, measured)
